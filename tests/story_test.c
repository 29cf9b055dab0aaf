/* A still from the middle of each beat shows that beat's character, judged
 * on its pixels (the timeline gives the beat times; what is checked is
 * what a viewer sees). */
#include "test_util.h"

typedef struct beat_look {
    double seconds;
    char id[32];
} beat_look;

static beat_look beats[16];
static int beat_count;

static void read_timeline(void)
{
    static test_run run;
    test_run_command(&run, "%s/missing-mesh-dev --timeline", test_build_dir());
    assert_int_equal(run.status, 0);
    const char *line = run.out;
    double previous = 0;
    char previous_id[32] = "";
    beat_count = 0;
    while (*line) {
        double t = 0;
        char id[32] = "";
        assert_int_equal(sscanf(line, "%lf %31s", &t, id), 2);
        if (previous_id[0]) {
            beats[beat_count].seconds = (previous + t) / 2;
            snprintf(beats[beat_count].id, sizeof beats[beat_count].id, "%s", previous_id);
            beat_count++;
        }
        previous = t;
        snprintf(previous_id, sizeof previous_id, "%s", id);
        line = strchr(line, '\n') + 1;
    }
}

typedef struct shares {
    double blue_screen, black, white, green, red, magenta, bright_top, pale_bottom;
} shares;

static shares look_at(double seconds)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/beat.png", test_scratch_dir());
    static test_run run;
    test_run_command(&run, "%s/missing-mesh-dev --still %g --size 320x180 --out %s", test_build_dir(), seconds, path);
    assert_int_equal(run.status, 0);
    test_image image = test_load_png(path);
    assert_non_null(image.rgba);
    shares s = {0};
    double n = (double)image.width * image.height, top = 0, bottom = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            const uint8_t *p = test_pixel(&image, x, y);
            int r = p[0], g = p[1], b = p[2];
            s.blue_screen += b > 140 && r < 40 && g < 40;
            s.black += r < 30 && g < 30 && b < 30;
            s.white += r > 200 && g > 200 && b > 200;
            s.green += g > 150 && g > r + 50 && g > b + 40;
            s.red += r > 180 && g < 90 && b < 90;
            s.magenta += r > 120 && b > 120 && g < 70;
            if (y < image.height / 5) {
                top++;
                /* Sky: bright, or clearly blue (a dusk sky is dark). */
                s.bright_top += (r + g + b) / 3 > 110 || b > r + 25;
            } else if (y > image.height * 4 / 5) {
                bottom++;
                s.pale_bottom += r > 150 && g > 150 && b > 150;
            }
        }
    s.blue_screen /= n, s.black /= n, s.white /= n, s.green /= n, s.red /= n, s.magenta /= n;
    s.bright_top /= top, s.pale_bottom /= bottom;
    stbi_image_free(image.rgba);
    remove(path);
    return s;
}

static void each_beat_looks_like_itself(void **state)
{
    read_timeline();
    assert_int_equal(beat_count, 10);
    for (int i = 0; i < beat_count; i++) {
        const char *id = beats[i].id;
        shares s = look_at(beats[i].seconds);
        print_message("%-13s %6.1f s  blue %.2f black %.2f white %.3f green %.3f red %.3f magenta %.3f top %.2f "
                      "bottom %.2f\n", id, beats[i].seconds, s.blue_screen, s.black, s.white, s.green, s.red,
                      s.magenta, s.bright_top, s.pale_bottom);
        if (!strcmp(id, "crash")) {
            assert_true(s.blue_screen > 0.7);   /* the blue of a stop screen */
            assert_true(s.white > 0.01);        /* with white text */
        } else if (!strcmp(id, "fall")) {
            assert_true(s.black > 0.6);         /* black space */
            assert_true(s.green > 0.002);       /* bright ones and zeros */
        } else if (!strcmp(id, "segfault")) {
            assert_true(s.black > 0.4);
            assert_true(s.red > 0.01);          /* SEGMENTATION FAULT */
        } else if (!strcmp(id, "credits")) {
            assert_true(s.black > 0.8);
            assert_true(s.white > 0.01);        /* lines of credits */
        } else if (!strcmp(id, "prologue")) {
            /* In the air, looking up from the bail-out: sky above, the
             * snow may be out of the picture (camera_test checks that the
             * plane and the narrator out of it are in it). */
            assert_true(s.bright_top > 0.5);
            assert_true(s.magenta < 0.001);
        } else {
            /* Outdoors: light above, snow below. */
            assert_true(s.bright_top > 0.5);
            assert_true(s.pale_bottom > 0.5);
            if (!strcmp(id, "missing-mesh"))
                assert_true(s.magenta > 0.005); /* the placeholder's colours */
            /* Before the arrival the chalet's spot is still just snow. */
            if (!strcmp(id, "wilderness") || !strcmp(id, "journey"))
                assert_true(s.magenta < 0.001);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(each_beat_looks_like_itself),
    };
    int failed = cmocka_run_group_tests(tests, 0, 0);
    rmdir(test_scratch_dir());
    return failed;
}
