/* The Windows dev program under Wine renders the same film as the Linux
 * one: a still per setting matches the Linux dev build's still of the same
 * time and size (both on Mesa's llvmpipe), the timeline is the same, and
 * bad arguments get the same one-line error and exit status 2. */
#include "test_util.h"

#include <math.h>

#include "windows_wine.h"

#define STILL_SIZE "640x360"
#define MIN_PSNR_DB 40.0

static test_run run;

/* Peak signal-to-noise ratio of the RGB channels, in dB (infinite when the
 * pictures are the same). */
static double psnr_db(const test_image *a, const test_image *b)
{
    double squared = 0;
    size_t pixels = (size_t)a->width * a->height;
    for (size_t i = 0; i < pixels; i++)
        for (int c = 0; c < 3; c++) {
            double d = (double)a->rgba[i * 4 + c] - b->rgba[i * 4 + c];
            squared += d * d;
        }
    double mean = squared / (double)(pixels * 3);
    return mean == 0 ? INFINITY : 10 * log10(255.0 * 255.0 / mean);
}

static void still_matches_linux(double seconds, const char *setting)
{
    char windows_png[600], linux_png[600];
    snprintf(windows_png, sizeof windows_png, "%s/windows-%s.png", test_scratch_dir(), setting);
    snprintf(linux_png, sizeof linux_png, "%s/linux-%s.png", test_scratch_dir(), setting);
    test_run_command(&run, WINE_ON_SCREEN(640, 480) "wine %s --still %g --size " STILL_SIZE " --out %s" WINE_DONE,
                     windows_exe("missing-mesh-dev.exe"), seconds, windows_png);
    if (run.status != 0)
        print_error("windows still at %g: status %d: %s\n", seconds, run.status, run.err);
    assert_int_equal(run.status, 0);
    test_run_command(&run, "%s/missing-mesh-dev --still %g --size " STILL_SIZE " --out %s", test_build_dir(), seconds,
                     linux_png);
    assert_int_equal(run.status, 0);
    test_image windows = test_load_png(windows_png), linux = test_load_png(linux_png);
    assert_non_null(windows.rgba);
    assert_non_null(linux.rgba);
    assert_int_equal(windows.width, linux.width);
    assert_int_equal(windows.height, linux.height);
    double psnr = psnr_db(&windows, &linux);
    print_message("# %s at %g s: PSNR %.1f dB\n", setting, seconds, psnr);
    assert_true(psnr >= MIN_PSNR_DB);
    free(windows.rgba);
    free(linux.rgba);
    remove(windows_png);
    remove(linux_png);
}

/* One time in the middle of a beat of each setting. */
static void sky_still_matches_linux(void **state) { still_matches_linux(7.2, "sky"); }
static void outdoor_still_matches_linux(void **state) { still_matches_linux(38.4, "outdoor"); }
static void arrival_still_matches_linux(void **state) { still_matches_linux(90.0, "arrival"); }
static void void_still_matches_linux(void **state) { still_matches_linux(120.0, "void"); }
static void landing_still_matches_linux(void **state) { still_matches_linux(130.8, "landing"); }
static void screen_still_matches_linux(void **state) { still_matches_linux(139.2, "screen"); }
static void credits_still_matches_linux(void **state) { still_matches_linux(151.2, "credits"); }

static void timeline_is_the_same_as_on_linux(void **state)
{
    static test_run linux;
    test_run_command(&linux, "%s/missing-mesh-dev --timeline", test_build_dir());
    test_run_command(&run, "wine %s --timeline | tr -d '\\r'; wineserver -k", windows_exe("missing-mesh-dev.exe"));
    assert_int_equal(run.status, 0);
    assert_true(test_count_lines(linux.out) > 5);
    assert_string_equal(run.out, linux.out);
}

static void help_says_what_is_linux_only(void **state)
{
    test_run_command(&run, "wine %s --help; r=$?; wineserver -k; exit $r", windows_exe("missing-mesh-dev.exe"));
    assert_int_equal(run.status, 0);
    assert_non_null(strstr(run.out, "--still SECONDS"));
    assert_non_null(strstr(run.out, "--capture is not available (Linux only)"));
}

static void bad_arguments_fail_as_on_linux(void **state)
{
    static const char *const bad[] = {"--bogus", "--still", "--still abc", "--size 0x5 --still 3",
                                      "--still 1 --out"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        static test_run linux;
        char linux_line[512], windows_line[512];
        test_run_command(&linux, "%s/missing-mesh-dev %s", test_build_dir(), bad[i]);
        test_run_command(&run, "wine %s %s; r=$?; wineserver -k; exit $r", windows_exe("missing-mesh-dev.exe"),
                         bad[i]);
        wine_first_line(linux.err, linux_line, sizeof linux_line);
        wine_first_line(run.err, windows_line, sizeof windows_line);
        assert_int_equal(linux.status, 2);
        assert_int_equal(run.status, 2);
        assert_true(linux_line[0] != 0);
        assert_string_equal(windows_line, linux_line);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(help_says_what_is_linux_only),
        cmocka_unit_test(timeline_is_the_same_as_on_linux),
        cmocka_unit_test(bad_arguments_fail_as_on_linux),
        cmocka_unit_test(sky_still_matches_linux),
        cmocka_unit_test(outdoor_still_matches_linux),
        cmocka_unit_test(arrival_still_matches_linux),
        cmocka_unit_test(void_still_matches_linux),
        cmocka_unit_test(landing_still_matches_linux),
        cmocka_unit_test(screen_still_matches_linux),
        cmocka_unit_test(credits_still_matches_linux),
    };
    int failed = cmocka_run_group_tests(tests, wine_setup, wine_teardown);
    rmdir(test_scratch_dir());
    return failed;
}
