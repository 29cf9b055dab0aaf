/* The packed Windows release under Wine, as a party organiser meets it:
 * within the size budget, imports only DLLs Windows ships, no console
 * window; fullscreen at the screen's resolution with the film letterboxed
 * to 16:9; quits at once on Escape, on Alt-F4 and when Windows asks its
 * window to close; plays silently at the film's pace to the end and exits
 * 0 when there is no audio device.
 *
 * Screens come from Xvfb; xdotool presses the keys; a small Windows program
 * (tests/windows_close_request.c, built here with mingw) sends the close
 * request; ffmpeg's x11grab takes the screenshots (kept as PNGs in
 * build/tests/ to look at). */
#include "test_util.h"

#include "windows_wine.h"

/* The native goal is 100 ms (as on Linux); Wine's own shutdown adds to it. */
#define QUIT_LIMIT_MS 200
/* Precalc and Wine's start-up are over by then on a loaded 2-core machine. */
#define SHOT_AFTER_SECONDS 8
#define BLACK_MAX 8
#define MIN_PICTURE_COLOURS 100

static test_run run;

static void packed_exe_fits_the_size_budget(void **state)
{
    long budget = test_size_budget("windows");
    assert_true(budget > 0 && budget <= 65536);
    struct stat info;
    assert_int_equal(stat(windows_exe("missing-mesh.exe"), &info), 0);
    assert_true(info.st_size <= budget);
    assert_true(info.st_size > 4096);
}

static void release_imports_only_dlls_windows_ships_and_has_no_console(void **state)
{
    /* The packed exe keeps one import per DLL; the raw one lists them all. */
    test_run_command(&run, "x86_64-w64-mingw32-objdump -p %s/win/missing-mesh.raw.exe", test_build_dir());
    assert_int_equal(run.status, 0);
    assert_non_null(strstr(run.out, "(Windows GUI)"));
    static const char *const shipped[] = {"KERNEL32.dll", "USER32.dll", "GDI32.dll", "OPENGL32.dll", "WINMM.dll",
                                          "msvcrt.dll"};
    int imports = 0;
    for (const char *at = run.out; (at = strstr(at, "DLL Name: ")); imports++) {
        at += strlen("DLL Name: ");
        bool known = false;
        for (size_t i = 0; i < sizeof shipped / sizeof shipped[0]; i++)
            known |= strncmp(at, shipped[i], strlen(shipped[i])) == 0 && at[strlen(shipped[i])] == '\n';
        if (!known)
            print_error("imports %.*s\n", (int)strcspn(at, "\n"), at);
        assert_true(known);
    }
    assert_true(imports >= 4);
}

/* Starts the full-length release on a WxH screen, takes a screenshot, then
 * presses `key` (xdotool's name): the exit status and the key-to-exit time
 * in ms come back in run.out. */
#define PLAY_LOOK_AND_PRESS(width, height, png, key)                                                      \
    test_run_command(&run,                                                                                \
                     WINE_ON_SCREEN(width, height) "wine %s & p=$!; sleep %d; "                             \
                     "ffmpeg -loglevel error -y -f x11grab -video_size " #width "x" #height " -i $DISPLAY " \
                     "-frames:v 1 %s; xdotool search --name \"^Missing Mesh$\" windowfocus --sync; "      \
                     "s=$(date +%%s%%N); xdotool key " key "; wait $p; r=$?; e=$(date +%%s%%N); "        \
                     "echo $r $(((e - s) / 1000000)); wineserver -k'",                                    \
                     windows_exe("missing-mesh.exe"), SHOT_AFTER_SECONDS, png)

static bool row_is_black(const test_image *image, int y)
{
    for (int x = 0; x < image->width; x++) {
        const uint8_t *p = test_pixel(image, x, y);
        if (p[0] > BLACK_MAX || p[1] > BLACK_MAX || p[2] > BLACK_MAX)
            return false;
    }
    return true;
}

/* A picture, not a blank or the progress bar: the number of different
 * colours (5 bits a channel) in rows top..bottom-1. */
static int colours_in_rows(const test_image *image, int top, int bottom)
{
    static uint8_t seen[1 << 15];
    memset(seen, 0, sizeof seen);
    int colours = 0;
    for (int y = top; y < bottom; y++)
        for (int x = 0; x < image->width; x++) {
            const uint8_t *p = test_pixel(image, x, y);
            int key = (p[0] >> 3) << 10 | (p[1] >> 3) << 5 | p[2] >> 3;
            colours += !seen[key];
            seen[key] = 1;
        }
    return colours;
}

/* run.out holds the release's exit status and how long it took to quit. */
static void check_quit(const char *what)
{
    int status = -1, quit_ms = -1;
    if (run.status != 0 || sscanf(run.out, "%d %d", &status, &quit_ms) != 2)
        print_error("status %d: %s %s\n", run.status, run.out, run.err);
    assert_int_equal(status, 0);
    print_message("# %s to exit under Wine: %d ms\n", what, quit_ms);
    assert_true(quit_ms >= 0 && quit_ms < QUIT_LIMIT_MS);
}

static const char *shot_path(const char *name)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/tests/%s", test_build_dir(), name);
    return path;
}

/* The screenshot, checked to be of the whole screen. */
static test_image load_shot(const char *png, int width, int height)
{
    test_image shot = test_load_png(png);
    assert_non_null(shot.rgba);
    assert_int_equal(shot.width, width);
    assert_int_equal(shot.height, height);
    return shot;
}

static void release_letterboxes_a_4_3_screen_and_quits_on_escape(void **state)
{
    const char *png = shot_path("windows_release_640x480.png");
    remove(png);
    PLAY_LOOK_AND_PRESS(640, 480, png, "Escape");
    check_quit("Escape");
    test_image shot = load_shot(png, 640, 480);
    /* 640x360 of film in the middle: 60 rows of black above and below. */
    for (int y = 0; y < 58; y++) {
        assert_true(row_is_black(&shot, y));
        assert_true(row_is_black(&shot, 479 - y));
    }
    assert_false(row_is_black(&shot, 240));
    assert_true(colours_in_rows(&shot, 60, 420) > MIN_PICTURE_COLOURS);
    free(shot.rgba);
}

static void release_fills_a_16_9_screen_and_quits_on_escape(void **state)
{
    const char *png = shot_path("windows_release_1280x720.png");
    remove(png);
    PLAY_LOOK_AND_PRESS(1280, 720, png, "Escape");
    check_quit("Escape");
    test_image shot = load_shot(png, 1280, 720);
    /* No bars: the film reaches the screen's edges. */
    assert_false(row_is_black(&shot, 1));
    assert_false(row_is_black(&shot, 718));
    assert_true(colours_in_rows(&shot, 0, 720) > MIN_PICTURE_COLOURS);
    free(shot.rgba);
}

static void release_quits_on_alt_f4_at_once(void **state)
{
    const char *png = shot_path("windows_release_alt_f4.png");
    PLAY_LOOK_AND_PRESS(640, 480, png, "alt+F4");
    check_quit("Alt-F4");
}

/* The close request as the taskbar's "Close window" sends it; the helper
 * measures, inside Wine, from the request to the process's end. */
static void release_quits_when_windows_asks_it_to_close(void **state)
{
    char helper[512];
    snprintf(helper, sizeof helper, "%s/close_request.exe", test_scratch_dir());
    test_run_command(&run, "x86_64-w64-mingw32-gcc -std=c11 -O2 -o %s tests/windows_close_request.c", helper);
    assert_int_equal(run.status, 0);
    test_run_command(&run,
                     WINE_ON_SCREEN(640, 480) "wine %s & p=$!; sleep %d; ms=$(wine %s \"Missing Mesh\" 5000); "
                     "h=$?; wait $p; r=$?; [ $h = 0 ] && echo $r $ms" WINE_DONE,
                     windows_exe("missing-mesh.exe"), SHOT_AFTER_SECONDS, helper);
    check_quit("A close request");
}

static void release_without_an_audio_device_plays_silently_to_the_end(void **state)
{
    const double film_seconds = 4.0;
    /* The release says it plays silently as its clock starts (after
     * precalc); each line of its stderr and its exit are stamped with the
     * ms they arrive at, from the start. */
    test_run_command(&run,
                     WINE_ON_SCREEN(640, 480) "s=$(date +%%s%%N); (MM_FILM_END=%g timeout 60 wine %s 2>&1 >/dev/null; "
                     "echo exit $?) | while read -r line; do echo \"$(( ($(date +%%s%%N) - s) / 1000000 )) $line\"; "
                     "done" WINE_DONE,
                     film_seconds, windows_exe("missing-mesh.exe"));
    long said_ms = -1, exit_ms = -1;
    int status = -1;
    const char *said = strstr(run.out, " missing-mesh: no audio device; playing silently");
    const char *exited = strstr(run.out, " exit ");
    if (run.status != 0 || !said || !exited)
        print_error("status %d: %s %s\n", run.status, run.out, run.err);
    assert_non_null(said);
    assert_non_null(exited);
    /* The line, once, and nothing else. */
    assert_int_equal(test_count_lines(run.out), 2);
    while (said > run.out && said[-1] != '\n')
        said--;
    while (exited > run.out && exited[-1] != '\n')
        exited--;
    assert_int_equal(sscanf(said, "%ld", &said_ms), 1);
    assert_int_equal(sscanf(exited, "%ld exit %d", &exit_ms, &status), 2);
    assert_int_equal(status, 0);
    /* The timer paces it: the film's seconds from its start to the exit,
     * neither faster (a clock that counts frames or unplayed sound) nor
     * much slower (one that stalls on slow frames). */
    double played = (double)(exit_ms - said_ms) / 1000;
    print_message("# a %.0f s film played silently in %.2f s\n", film_seconds, played);
    assert_true(played >= film_seconds * 0.75);
    assert_true(played <= film_seconds * 1.25);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(packed_exe_fits_the_size_budget),
        cmocka_unit_test(release_imports_only_dlls_windows_ships_and_has_no_console),
        cmocka_unit_test(release_letterboxes_a_4_3_screen_and_quits_on_escape),
        cmocka_unit_test(release_fills_a_16_9_screen_and_quits_on_escape),
        cmocka_unit_test(release_quits_on_alt_f4_at_once),
        cmocka_unit_test(release_quits_when_windows_asks_it_to_close),
        cmocka_unit_test(release_without_an_audio_device_plays_silently_to_the_end),
    };
    int failed = cmocka_run_group_tests(tests, wine_setup, wine_teardown);
    rmdir(test_scratch_dir());
    return failed;
}
