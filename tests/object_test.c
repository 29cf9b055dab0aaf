/* Every object of the film, rendered alone with --object in the neutral
 * studio, must show what it is: checked on the colours of its pixels, not
 * just "not empty". The studio background is grey (r = g = b within a few
 * levels, 80..170), so each object's own colours stand out. A listed object
 * with no check here fails: a new object needs a look of its own. */
#include "test_util.h"

typedef struct pixel_counts {
    double total;
    double white;       /* snow, frost, paint: every channel > 200 */
    double dark;        /* bark, rock in shade: luminance < 60 */
    double bluish;      /* ice: blue clearly above red */
    double red;         /* the plane's livery */
    double magenta;     /* the missing-mesh checker */
    double green;       /* the falling ones and zeros */
    double not_grey;    /* anything the studio background cannot be */
} pixel_counts;

static pixel_counts count_pixels(const test_image *image)
{
    pixel_counts c = {0};
    for (int y = 0; y < image->height; y++)
        for (int x = 0; x < image->width; x++) {
            const uint8_t *p = test_pixel(image, x, y);
            int r = p[0], g = p[1], b = p[2];
            double l = 0.2126 * r + 0.7152 * g + 0.0722 * b;
            c.total++;
            c.white += r > 200 && g > 200 && b > 200;
            c.dark += l < 60;
            c.bluish += b > r + 14 && b > 110;
            c.red += r > 150 && g < 90 && b < 90;
            c.magenta += r > 120 && b > 120 && g < 70;
            c.green += g > 150 && g > r + 50 && g > b + 40;
            int spread = (r > g ? r : g) > b ? (r > g ? r : g) : b;
            int low = (r < g ? r : g) < b ? (r < g ? r : g) : b;
            c.not_grey += spread - low > 16 || l < 70 || l > 180;
        }
    return c;
}

static pixel_counts render_object(const char *name, double seconds)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/%s.png", test_scratch_dir(), name);
    static test_run run;
    test_run_command(&run, "%s/missing-mesh-dev --object %s --still %g --size 320x180 --out %s", test_build_dir(), name,
                     seconds, path);
    if (run.status != 0)
        print_error("--object %s: status %d: %s\n", name, run.status, run.err);
    assert_int_equal(run.status, 0);
    test_image image = test_load_png(path);
    assert_non_null(image.rgba);
    pixel_counts counts = count_pixels(&image);
    stbi_image_free(image.rgba);
    remove(path);
    return counts;
}

#define SHARE(field) (c.field / c.total)

static void check(const char *name, pixel_counts c)
{
    print_message("%-18s white %.3f dark %.3f bluish %.3f red %.3f magenta %.3f green %.3f not-grey %.3f\n", name,
                  SHARE(white), SHARE(dark), SHARE(bluish), SHARE(red), SHARE(magenta), SHARE(green),
                  SHARE(not_grey));
    if (!strcmp(name, "terrain")) {
        assert_true(SHARE(white) > 0.08);      /* snowfields */
        assert_true(SHARE(dark) > 0.03);       /* rock */
    } else if (!strcmp(name, "ice")) {
        assert_true(SHARE(bluish) > 0.10);     /* translucent blue-grey */
        assert_true(SHARE(red) < 0.001);
    } else if (!strcmp(name, "grass")) {
        assert_true(SHARE(dark) > 0.002);      /* dark roots */
        assert_true(SHARE(white) > 0.0005);    /* frozen white tips */
    } else if (!strcmp(name, "bushes")) {
        assert_true(SHARE(dark) > 0.002);      /* thin dark bark against the grey */
        assert_true(SHARE(magenta) < 0.001);
    } else if (!strcmp(name, "stone")) {
        assert_true(SHARE(not_grey) > 0.02);   /* a boulder is there */
        assert_true(SHARE(bluish) < SHARE(not_grey));
    } else if (!strcmp(name, "plane") || !strcmp(name, "propeller")) {
        assert_true(SHARE(white) > 0.002 || !strcmp(name, "propeller"));
        assert_true(SHARE(red) > 0.0005 || !strcmp(name, "propeller"));
        assert_true(SHARE(not_grey) > 0.002);
    } else if (!strcmp(name, "snow")) {
        assert_true(SHARE(white) > 0.002);     /* white flakes on the grey */
        assert_true(SHARE(dark) < 0.001);
    } else if (!strcmp(name, "flag")) {
        assert_true(SHARE(red) > 0.003);       /* the red and gold banner */
    } else if (!strcmp(name, "flag-pole")) {
        assert_true(SHARE(not_grey) > 0.002);  /* a dark pole */
        assert_true(SHARE(red) < 0.0005);
    } else if (!strcmp(name, "binary-rain")) {
        /* Phosphor-green digits: green well above red and blue. */
        assert_true(SHARE(green) > 0.003);
    } else if (!strcmp(name, "memory-marker")) {
        assert_true(SHARE(dark) > 0.02);       /* a square of black nothing */
        assert_true(SHARE(green) > 0.0005);    /* fenced by garbage bytes */
    } else if (!strcmp(name, "smoke")) {
        assert_true(SHARE(dark) > 0.001);      /* a trail of sooty puffs */
        assert_true(SHARE(red) < 0.0005);
    } else if (!strcmp(name, "narrator")) {
        assert_true(SHARE(dark) > 0.001);      /* a dark figure, falling */
    } else if (!strcmp(name, "digit-two")) {
        assert_true(SHARE(white) > 0.005);     /* a huge bone-white 2 */
    } else if (!strcmp(name, "missing-mesh-cube")) {
        assert_true(SHARE(magenta) > 0.03);    /* the garish placeholder */
        assert_true(SHARE(dark) > 0.03);       /* its black squares */
    } else {
        fail_msg("object '%s' has no check in tests/object_test.c", name);
    }
}

static void every_object_shows_its_own_colours(void **state)
{
    static test_run list;
    test_run_command(&list, "%s/missing-mesh-dev --object list", test_build_dir());
    assert_int_equal(list.status, 0);
    static char names[TEST_OUTPUT_BYTES];
    strcpy(names, list.out);
    int count = 0;
    for (char *name = strtok(names, "\n"); name; name = strtok(0, "\n"), count++) {
        /* The engine fails at bar 2 (by 8 s the smoke has a trail); the
         * narrator jumps at bar 4.5 (10.8 s). */
        double seconds = !strcmp(name, "smoke") ? 8 : !strcmp(name, "narrator") ? 11.5 : 5;
        check(name, render_object(name, seconds));
    }
    assert_true(count >= 8);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_object_shows_its_own_colours),
    };
    int failed = cmocka_run_group_tests(tests, 0, 0);
    rmdir(test_scratch_dir());
    return failed;
}
