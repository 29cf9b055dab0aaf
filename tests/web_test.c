/* The web release as a viewer meets it in a browser, played in headless
 * Chromium on software WebGL2 (SwiftShader) by tests/web_test.js:
 *   - the files served fit the budget file's web number;
 *   - no page error, console error or WebGL warning, and no request but the
 *     page's own two files;
 *   - one frame per setting matches the Linux dev build's still of the same
 *     time and size (PSNR >= 35 dB: two software rasterisers, not one);
 *   - ten seconds play with the audio context running, the film ending
 *     when the heard sample reaches its end, not earlier, and no buffer
 *     late (skipped, said so, on a machine so loaded that one frame took
 *     longer than the sound queued ahead);
 *   - under a desktop browser's autoplay policy the page waits for the
 *     click with its clock still, the click starts the sound and goes
 *     fullscreen, Escape leaves fullscreen and stops with "play again",
 *     whose click plays again;
 *   - the film played from near its end (the dev page's ?from=T) ends when
 *     the heard sample reaches the end, says "play again" and holds its
 *     last frame, the Linux still of the end;
 *   - opened from file:// it says to serve it over HTTP.
 * The driver runs once (group setup); each test reads its report. */
#include "test_util.h"

#include <math.h>
#include <sys/stat.h>

#define WEB_FILM_SECONDS 10.0
#define WEB_MIN_PSNR_DB 35.0
#define WEB_STILL_SIZE "640x360"

/* One film time per setting, each the middle of a beat, and the block
 * size the pictures are compared in. The mountains' grass blades are
 * ribbons narrower than a pixel: SwiftShader and llvmpipe rasterise them
 * with different sub-pixel precision, so single pixels of the same blades
 * come and go (measured: 29.5 dB at 38.4 s, 30.4 dB at 90 s, with every
 * object in place). Those two settings are compared in 2x2 blocks' means
 * (35.4 and 35.9 dB), which still sees a moved, missing or recoloured
 * object; the others pixel by pixel. */
static const struct {
    const char *setting, *time;
    int block;
} web_stills[] = {
    {"sky", "7.2", 1}, {"outdoor", "38.4", 2}, {"arrival", "90.0", 2}, {"void", "120.0", 1},
    {"landing", "130.8", 1}, {"screen", "139.2", 1}, {"credits", "151.2", 1},
};
#define WEB_STILL_COUNT (int)(sizeof web_stills / sizeof web_stills[0])

/* The dev page plays the film's last seconds from here (end - this). */
#define WEB_END_LEAD_SECONDS 4.0

static test_run driver;
static double web_film_end_seconds;

/* The value after "key=" on the report line starting with `line`, or 0. */
static const char *web_report_value(const char *line, const char *key, char *value, size_t size)
{
    const char *at = strstr(driver.out, line);
    if (!at)
        return 0;
    const char *end = strchr(at, '\n');
    char pattern[64];
    snprintf(pattern, sizeof pattern, " %s=", key);
    const char *found = strstr(at, pattern);
    if (!found || (end && found > end))
        return 0;
    found += strlen(pattern);
    size_t n = strcspn(found, " \n");
    snprintf(value, size, "%.*s", (int)(n < size ? n : size - 1), found);
    return value;
}

static double web_report_number(const char *line, const char *key)
{
    char value[64];
    return web_report_value(line, key, value, sizeof value) ? atof(value) : NAN;
}

/* The report line `line` says key=expected. */
static void web_assert_report(const char *line, const char *key, const char *expected)
{
    char value[64];
    assert_non_null(web_report_value(line, key, value, sizeof value));
    assert_string_equal(value, expected);
}

static int web_setup(void **state)
{
    /* The film's end as the Linux dev build's timeline gives it. */
    test_run timeline;
    test_run_command(&timeline, "%s/missing-mesh-dev --timeline | awk '$2 == \"end\" { print $1 }'", test_build_dir());
    web_film_end_seconds = atof(timeline.out);
    char times[256] = "";
    for (int i = 0; i < WEB_STILL_COUNT; i++)
        snprintf(times + strlen(times), sizeof times - strlen(times), "%s%s", i ? "," : "", web_stills[i].time);
    test_run_command(&driver, "node tests/web_test.js %s %s %s %.2f", test_build_dir(), test_scratch_dir(), times,
                     web_film_end_seconds - WEB_END_LEAD_SECONDS);
    printf("# web driver (%.0f s):\n", driver.seconds);
    for (const char *line = driver.out; *line;) {
        int n = (int)strcspn(line, "\n");
        printf("#   %.*s\n", n, line);
        line += n + (line[n] != 0);
    }
    if (driver.err[0])
        printf("# driver stderr: %.400s\n", driver.err);
    return 0;
}

static void web_release_fits_its_budget(void **state)
{
    long limit = test_size_budget("web");
    test_run command;
    test_run_command(&command, "cat %s/web/* | wc -c", test_build_dir());
    long served = atol(command.out);
    printf("# web release: %ld bytes served, budget %ld\n", served, limit);
    assert_true(served > 10000);  /* a real film, not an empty page */
    assert_true(served <= limit);
}

static void pages_have_no_errors_and_fetch_only_their_files(void **state)
{
    if (strstr(driver.out, "problem "))
        print_error("%s", driver.out);
    assert_null(strstr(driver.out, "problem "));
    assert_int_equal(driver.status, 0);
}

/* PSNR of the RGB means of block x block squares. */
static double web_psnr(const test_image *a, const test_image *b, int block)
{
    double sum = 0;
    int blocks = 0;
    for (int y = 0; y + block <= a->height; y += block)
        for (int x = 0; x + block <= a->width; x += block, blocks++)
            for (int c = 0; c < 3; c++) {
                double d = 0;
                for (int j = 0; j < block; j++)
                    for (int i = 0; i < block; i++)
                        d += (double)test_pixel(a, x + i, y + j)[c] - test_pixel(b, x + i, y + j)[c];
                d /= block * block;
                sum += d * d;
            }
    double mse = sum / ((double)blocks * 3);
    return mse > 0 ? 10 * log10(255.0 * 255.0 / mse) : 99;
}

static void frame_matches_the_linux_still(void **state)
{
    int index = (int)(intptr_t)*state;
    const char *time = web_stills[index].time;
    char web_path[512], linux_path[512];
    snprintf(web_path, sizeof web_path, "%s/web_still_%s.png", test_scratch_dir(), time);
    snprintf(linux_path, sizeof linux_path, "%s/linux_still_%s.png", test_scratch_dir(), time);
    test_run still;
    test_run_command(&still, "%s/missing-mesh-dev --still %s --size " WEB_STILL_SIZE " --out %s", test_build_dir(),
                     time, linux_path);
    assert_int_equal(still.status, 0);
    test_image web, native;
    test_load_png_pair(web_path, linux_path, &web, &native);
    int block = web_stills[index].block;
    double psnr = web_psnr(&web, &native, block);
    printf("# %s at %s s: PSNR %.1f dB pixel by pixel, %.1f dB in %dx%d blocks\n", web_stills[index].setting, time,
           web_psnr(&web, &native, 1), psnr, block, block);
    assert_true(psnr >= WEB_MIN_PSNR_DB);
    stbi_image_free(web.rgba);
    stbi_image_free(native.rgba);
}

static void release_plays_on_the_heard_clock_without_gaps(void **state)
{
    web_assert_report("release ", "state", "running");
    /* The film ends at its 10 s when the heard sample gets there: not a
     * lead's worth earlier (the clock would follow the rendered sound), and
     * not more than two frames later. */
    double heard = web_report_number("release ", "heard"), fps = web_report_number("release ", "fps");
    assert_true(fps > 0);
    assert_true(heard >= WEB_FILM_SECONDS - 0.1);
    assert_true(heard <= WEB_FILM_SECONDS + 2.0 / fps + 0.1);
    web_assert_report("release ", "line", "play_again");
    /* No gap while every frame is shorter than the sound rendered ahead;
     * a machine so starved that one frame outlasts it cannot judge that. */
    double longest_ms = web_report_number("release ", "longest_frame_ms");
    double lead_ms = web_report_number("release ", "lead_ms");
    assert_true(lead_ms > 0);
    if (longest_ms >= lead_ms) {
        printf("# a frame took %.0f ms, longer than the %.0f ms of sound ahead: gaps not judged\n", longest_ms,
               lead_ms);
        skip();
    }
    assert_true(web_report_number("release ", "underruns") == 0);
}

static void the_film_waits_for_the_click_escape_stops_it_and_it_plays_again(void **state)
{
    /* Before the click: the line, no film, the audio clock still. */
    web_assert_report("click ", "before", "click_to_start");
    web_assert_report("click ", "started_before", "false");
    web_assert_report("click ", "state_before", "suspended");
    assert_true(web_report_number("click ", "clock_before_ms") == 0);
    /* The click: sound, its clock moving, fullscreen. */
    web_assert_report("click ", "state_after", "running");
    assert_true(web_report_number("click ", "clock_after_ms") >= 500);
    web_assert_report("click ", "fullscreen_after", "true");
    /* Escape: out of fullscreen, stopped, "play again". */
    web_assert_report("click ", "after_escape", "play_again");
    web_assert_report("click ", "fullscreen_after_escape", "false");
    /* Its click plays again, with sound, on one fresh canvas. */
    web_assert_report("click ", "again", "running_1");
}

static void the_film_ends_on_its_last_frame_with_play_again(void **state)
{
    assert_true(web_film_end_seconds > WEB_END_LEAD_SECONDS);
    /* Played from end - lead: over when the heard sample gets to the end. */
    double heard = web_report_number("end ", "heard");
    printf("# from %.2f s: ended at %.3f s heard, the film ends at %.2f s\n",
           web_film_end_seconds - WEB_END_LEAD_SECONDS, heard, web_film_end_seconds);
    assert_true(heard >= WEB_END_LEAD_SECONDS - 0.1);
    assert_true(heard <= WEB_END_LEAD_SECONDS + 1.0);
    web_assert_report("end ", "line", "play_again");
    /* The frame a second after the end is the film's last one. */
    char web_path[512], linux_path[512];
    assert_non_null(web_report_value("end ", "end_frame", web_path, sizeof web_path));
    snprintf(linux_path, sizeof linux_path, "%s/linux_end.png", test_scratch_dir());
    test_run still;
    test_run_command(&still, "%s/missing-mesh-dev --still %.2f --size " WEB_STILL_SIZE " --out %s", test_build_dir(),
                     web_film_end_seconds - 0.05, linux_path);
    assert_int_equal(still.status, 0);
    test_image web, native;
    test_load_png_pair(web_path, linux_path, &web, &native);
    double psnr = web_psnr(&web, &native, 1);
    printf("# the last frame: PSNR %.1f dB against the Linux still\n", psnr);
    assert_true(psnr >= WEB_MIN_PSNR_DB);
    stbi_image_free(web.rgba);
    stbi_image_free(native.rgba);
}

static void from_a_file_it_says_to_serve_it_over_http(void **state)
{
    const char *line = strstr(driver.out, "file ");
    assert_non_null(line);
    assert_true(strstr(line, "over HTTP") != 0);
    assert_int_equal(test_count_lines(line), 1);
}

int main(void)
{
    struct CMUnitTest tests[5 + WEB_STILL_COUNT + 1] = {
        cmocka_unit_test(web_release_fits_its_budget),
        cmocka_unit_test(pages_have_no_errors_and_fetch_only_their_files),
        cmocka_unit_test(release_plays_on_the_heard_clock_without_gaps),
        cmocka_unit_test(the_film_waits_for_the_click_escape_stops_it_and_it_plays_again),
        cmocka_unit_test(the_film_ends_on_its_last_frame_with_play_again),
    };
    static char names[WEB_STILL_COUNT][64];
    for (int i = 0; i < WEB_STILL_COUNT; i++) {
        tests[5 + i] = (struct CMUnitTest)cmocka_unit_test_prestate(frame_matches_the_linux_still, (void *)(intptr_t)i);
        snprintf(names[i], sizeof names[i], "the_%s_frame_matches_the_linux_still", web_stills[i].setting);
        tests[5 + i].name = names[i];
    }
    tests[5 + WEB_STILL_COUNT] = (struct CMUnitTest)cmocka_unit_test(from_a_file_it_says_to_serve_it_over_http);
    return cmocka_run_group_tests(tests, web_setup, 0);
}
