/* Every object of the film, rendered alone with --object in the neutral
 * studio, must show what it is: checked on the colours of its pixels, not
 * just "not empty". The studio background is grey (r = g = b within a few
 * levels, 80..170), so each object's own colours stand out. A listed object
 * with no check here fails: a new object needs a look of its own. */
#include "test_util.h"

#include <math.h>

typedef struct pixel_counts {
    double total;
    double white;       /* snow, frost, paint: every channel > 200 */
    double dark;        /* bark, rock in shade: luminance < 60 */
    double bluish;      /* ice: blue clearly above red */
    double red;         /* the plane's livery */
    double magenta;     /* the missing-mesh checker */
    double green;       /* the falling ones and zeros */
    double brown;       /* a warm brown: red well above blue */
    double not_grey;    /* anything the studio background cannot be */
    double x, y;        /* where the not-grey pixels are: their centroid, 0..1 */
    double light;       /* mean luminance of the not-grey pixels, 0..255 */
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
            c.brown += r > b + 12 && r >= g && r < 200;
            int spread = (r > g ? r : g) > b ? (r > g ? r : g) : b;
            int low = (r < g ? r : g) < b ? (r < g ? r : g) : b;
            bool object = spread - low > 16 || l < 70 || l > 180;
            c.not_grey += object;
            c.x += object * (x + 0.5) / image->width;
            c.y += object * (y + 0.5) / image->height;
            c.light += object * l;
        }
    if (c.not_grey > 0) {
        c.x /= c.not_grey;
        c.y /= c.not_grey;
        c.light /= c.not_grey;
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

/* Every object the film has, each with the time it is shown at: the
 * engine fails at bar 2 (by 8 s the smoke has a trail); the narrator jumps
 * at bar 4.5 (10.8 s); the signpost stands in the wilderness beat (31.2 to
 * 45.6 s), the memory marker shows in the memory beat (98.4 to 112.8 s). */
static const struct {
    const char *name;
    double seconds;
} film_objects[] = {
    {"terrain", 5}, {"grass", 5}, {"bushes", 5}, {"stone", 5}, {"plane", 5}, {"propeller", 5},
    {"smoke", 8}, {"narrator", 7}, {"missing-mesh-cube", 5}, {"memory-marker", 105}, {"signpost", 38}, {"flag-pole", 5},
    {"flag", 5}, {"binary-rain", 5}, {"digit-two", 5}, {"ice", 5}, {"snow", 5},
};
#define FILM_OBJECT_COUNT (int)(sizeof film_objects / sizeof film_objects[0])

/* The studio camera frames each object's box: what it shows covers its
 * share of the picture around the middle. An object drawn somewhere else
 * than its box is missing from the frame or off to a side. The shares are
 * about half of what the objects cover, so a missing, shrunk or misplaced
 * object fails, a change of its look by a few pixels does not. */
static void check_framed(const char *name, pixel_counts c, double min_share)
{
    if (SHARE(not_grey) < min_share || fabs(c.x - 0.5) > 0.3 || fabs(c.y - 0.5) > 0.3)
        print_error("%s: covers %.4f of the picture (at least %.4f) around %.2f %.2f\n", name, SHARE(not_grey),
                    min_share, c.x, c.y);
    assert_true(SHARE(not_grey) >= min_share);
    assert_true(fabs(c.x - 0.5) <= 0.3 && fabs(c.y - 0.5) <= 0.3);
}

static void check(const char *name, pixel_counts c)
{
    print_message("%-18s white %.3f dark %.3f bluish %.3f red %.3f magenta %.3f green %.3f not-grey %.3f "
                  "brown %.3f at %.2f %.2f light %.0f\n",
                  name, SHARE(white), SHARE(dark), SHARE(bluish), SHARE(red), SHARE(magenta), SHARE(green),
                  SHARE(not_grey), SHARE(brown), c.x, c.y, c.light);
    if (!strcmp(name, "terrain")) {
        check_framed(name, c, 0.3);
        assert_true(SHARE(white) > 0.15);      /* snowfields */
        assert_true(SHARE(dark) > 0.07);       /* rock */
    } else if (!strcmp(name, "ice")) {
        check_framed(name, c, 0.18);
        assert_true(SHARE(bluish) > 0.18);     /* translucent blue-grey */
        assert_true(SHARE(red) < 0.001);
    } else if (!strcmp(name, "grass")) {
        check_framed(name, c, 0.005);
        assert_true(SHARE(dark) > 0.003);      /* dark roots */
        assert_true(SHARE(white) > 0.0015);    /* frozen white tips */
    } else if (!strcmp(name, "bushes")) {
        check_framed(name, c, 0.003);
        assert_true(SHARE(dark) > 0.0025);     /* thin dark bark against the grey */
        assert_true(SHARE(magenta) < 0.001);
    } else if (!strcmp(name, "stone")) {
        check_framed(name, c, 0.05);           /* a boulder is there */
        assert_true(SHARE(dark) > 0.04);
        assert_true(SHARE(bluish) < SHARE(not_grey));
    } else if (!strcmp(name, "plane")) {
        check_framed(name, c, 0.015);
        assert_true(SHARE(white) > 0.01);      /* white paint */
        assert_true(SHARE(red) > 0.002);       /* the red livery */
    } else if (!strcmp(name, "propeller")) {
        /* Two thin dark blades: small in their box, but there and not
         * black on black nor lost in the grey. */
        check_framed(name, c, 0.003);
        assert_true(SHARE(dark) > 0.002);
    } else if (!strcmp(name, "snow")) {
        check_framed(name, c, 0.012);
        assert_true(SHARE(white) > 0.012);     /* white flakes on the grey */
        assert_true(SHARE(dark) < 0.001);
    } else if (!strcmp(name, "flag")) {
        check_framed(name, c, 0.006);
        assert_true(SHARE(red) > 0.0025);      /* the red and gold banner */
    } else if (!strcmp(name, "flag-pole")) {
        check_framed(name, c, 0.002);          /* a dark pole */
        assert_true(SHARE(red) < 0.0005);
    } else if (!strcmp(name, "binary-rain")) {
        /* Phosphor-green digits: green well above red and blue. */
        check_framed(name, c, 0.004);
        assert_true(SHARE(green) > 0.004);
    } else if (!strcmp(name, "memory-marker")) {
        check_framed(name, c, 0.04);
        assert_true(SHARE(dark) > 0.04);       /* a square of black nothing */
        assert_true(SHARE(green) > 0.001);     /* fenced by garbage bytes */
    } else if (!strcmp(name, "signpost")) {
        check_framed(name, c, 0.02);
        assert_true(SHARE(brown) > 0.01);      /* a wooden post and board */
        assert_true(SHARE(white) > 0.001);     /* painted CHALET -> */
    } else if (!strcmp(name, "smoke")) {
        check_framed(name, c, 0.0015);
        assert_true(SHARE(dark) > 0.001);      /* a trail of sooty puffs */
        assert_true(SHARE(red) < 0.0005);
    } else if (!strcmp(name, "narrator")) {
        /* A figure in a warm (red to brown) jacket, falling, in the middle
         * of its box. */
        check_framed(name, c, 0.02);
        assert_true(SHARE(brown) + SHARE(red) > 0.015);
        assert_true(SHARE(dark) > 0.012);
    } else if (!strcmp(name, "digit-two")) {
        check_framed(name, c, 0.006);
        assert_true(SHARE(white) > 0.006);     /* a huge bone-white 2 */
    } else if (!strcmp(name, "missing-mesh-cube")) {
        check_framed(name, c, 0.2);
        assert_true(SHARE(magenta) > 0.1);     /* the garish placeholder */
        assert_true(SHARE(dark) > 0.1);        /* its black squares */
    } else {
        fail_msg("object '%s' has no check in tests/object_test.c", name);
    }
}

/* The film lists exactly the objects checked here: one missing from the
 * film, or a new one without a look of its own, fails. */
static void every_object_shows_its_own_colours(void **state)
{
    static test_run list;
    test_run_command(&list, "%s/missing-mesh-dev --object list", test_build_dir());
    assert_int_equal(list.status, 0);
    static char names[TEST_OUTPUT_BYTES];
    strcpy(names, list.out);
    bool seen[FILM_OBJECT_COUNT] = {0};
    int count = 0;
    for (char *name = strtok(names, "\n"); name; name = strtok(0, "\n"), count++) {
        int known = -1;
        for (int i = 0; i < FILM_OBJECT_COUNT; i++)
            if (!strcmp(film_objects[i].name, name))
                known = i;
        if (known < 0)
            fail_msg("object '%s' has no check in tests/object_test.c", name);
        seen[known] = true;
        check(name, render_object(name, film_objects[known].seconds));
    }
    for (int i = 0; i < FILM_OBJECT_COUNT; i++)
        if (!seen[i])
            fail_msg("the film no longer lists its object '%s'", film_objects[i].name);
    assert_int_equal(count, FILM_OBJECT_COUNT);
}

/* The memory marker (its black square and garbage bytes) is the memory
 * beat's find and the signpost the wilderness beat's goal: seen in the
 * journey's frames (63 s) or the prologue's (5 s) either would be a stray
 * object that muddles which beat a frame is. */
static void beat_signs_show_only_in_their_beat(void **state)
{
    static const double elsewhere[] = {5, 63};
    for (int k = 0; k < 2; k++) {
        /* The marker's own colours (black, phosphor green), the signpost's
         * (wood brown), none of which the studio has. */
        pixel_counts c = render_object("memory-marker", elsewhere[k]);
        print_message("# memory-marker at %g s: dark %.4f green %.4f\n", elsewhere[k], SHARE(dark), SHARE(green));
        assert_true(SHARE(dark) + SHARE(green) < 0.0005);
        c = render_object("signpost", elsewhere[k]);
        print_message("# signpost at %g s: brown %.4f\n", elsewhere[k], SHARE(brown));
        assert_true(SHARE(brown) < 0.0005);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_object_shows_its_own_colours),
        cmocka_unit_test(beat_signs_show_only_in_their_beat),
    };
    int failed = cmocka_run_group_tests(tests, 0, 0);
    rmdir(test_scratch_dir());
    return failed;
}
