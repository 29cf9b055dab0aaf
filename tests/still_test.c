/* Headless stills: the dev build renders the frame at a film time to a PNG
 * with no display, at the requested size, the same bytes every time. */
#include "test_util.h"

#include <math.h>

static test_run run;

/* Renders with no display variables at all, as on a CI machine. */
static int render(double seconds, const char *size, const char *name, char *path, size_t path_size)
{
    snprintf(path, path_size, "%s/%s", test_scratch_dir(), name);
    test_run_command(&run, "env -u DISPLAY -u WAYLAND_DISPLAY %s/missing-mesh-dev --still %g --size %s --out %s",
                     test_build_dir(), seconds, size, path);
    if (run.status != 0)
        print_error("still %g %s: status %d: %s\n", seconds, size, run.status, run.err);
    return run.status;
}

static double luminance(const uint8_t *p)
{
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

static void still_is_a_png_of_the_requested_size_and_not_blank(void **state)
{
    char path[512];
    assert_int_equal(render(20, "320x180", "a.png", path, sizeof path), 0);
    test_image image = test_load_png(path);
    assert_non_null(image.rgba);
    assert_int_equal(image.width, 320);
    assert_int_equal(image.height, 180);
    double sum = 0, sum_squares = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            double l = luminance(test_pixel(&image, x, y));
            sum += l;
            sum_squares += l * l;
        }
    double n = (double)image.width * image.height, mean = sum / n;
    double deviation = sqrt(sum_squares / n - mean * mean);
    /* A blank or single-colour frame has no spread of brightness. */
    assert_true(deviation > 10.0);
    assert_true(mean > 20.0 && mean < 240.0);
    stbi_image_free(image.rgba);
    remove(path);
}

static void two_renders_of_the_same_time_are_byte_identical(void **state)
{
    char first[512], second[512];
    assert_int_equal(render(47.5, "320x180", "first.png", first, sizeof first), 0);
    assert_int_equal(render(47.5, "320x180", "second.png", second, sizeof second), 0);
    assert_true(test_files_equal(first, second));
    remove(first);
    remove(second);
}

static void different_times_give_different_frames(void **state)
{
    char first[512], second[512];
    assert_int_equal(render(47.5, "320x180", "first.png", first, sizeof first), 0);
    assert_int_equal(render(48.0, "320x180", "second.png", second, sizeof second), 0);
    assert_false(test_files_equal(first, second));
    remove(first);
    remove(second);
}

static void four_by_three_still_is_letterboxed(void **state)
{
    char path[512];
    assert_int_equal(render(20, "320x240", "boxed.png", path, sizeof path), 0);
    test_image image = test_load_png(path);
    assert_non_null(image.rgba);
    /* 320 wide at 16:9 is 180 high: 30 black rows above and below. */
    for (int x = 0; x < image.width; x += 7) {
        assert_true(luminance(test_pixel(&image, x, 0)) < 1);
        assert_true(luminance(test_pixel(&image, x, 29)) < 1);
        assert_true(luminance(test_pixel(&image, x, 210)) < 1);
        assert_true(luminance(test_pixel(&image, x, 239)) < 1);
        assert_true(luminance(test_pixel(&image, x, 31)) > 20);
    }
    stbi_image_free(image.rgba);
    remove(path);
}

static void outdoor_still_has_sky_above_and_snow_below(void **state)
{
    char path[512];
    assert_int_equal(render(35, "320x180", "outdoor.png", path, sizeof path), 0);
    test_image image = test_load_png(path);
    assert_non_null(image.rgba);
    /* Blue sky in the top rows (mountains may cover part of them), pale
     * snow across the bottom rows. */
    int sky = 0, snow = 0, top = 0, bottom = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            const uint8_t *p = test_pixel(&image, x, y);
            if (y < image.height / 10) {
                top++;
                sky += p[2] > p[0] + 20 && p[2] > 120;
            } else if (y > image.height * 8 / 10) {
                bottom++;
                snow += p[0] > 150 && p[1] > 150 && p[2] > 150;
            }
        }
    assert_true(sky > top / 4);
    assert_true(snow > bottom / 2);
    stbi_image_free(image.rgba);
    remove(path);
}

static void unwritable_output_fails_without_leaving_a_file(void **state)
{
    test_run_command(&run, "%s/missing-mesh-dev --still 3 --size 64x36 --out /nonexistent/dir/x.png",
                     test_build_dir());
    assert_int_equal(run.status, 1);
    assert_non_null(strstr(run.err, "/nonexistent/dir/x.png"));
    assert_int_equal(test_count_lines(run.err), 1);
    assert_int_equal(access("/nonexistent/dir/x.png.part", F_OK), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(still_is_a_png_of_the_requested_size_and_not_blank),
        cmocka_unit_test(two_renders_of_the_same_time_are_byte_identical),
        cmocka_unit_test(different_times_give_different_frames),
        cmocka_unit_test(four_by_three_still_is_letterboxed),
        cmocka_unit_test(outdoor_still_has_sky_above_and_snow_below),
        cmocka_unit_test(unwritable_output_fails_without_leaving_a_file),
    };
    int failed = cmocka_run_group_tests(tests, 0, 0);
    rmdir(test_scratch_dir());
    return failed;
}
