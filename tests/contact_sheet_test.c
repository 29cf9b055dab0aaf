/* The contact sheet as a reader meets it: every tile's label sits in a band
 * above its picture, so the film's own text (the crash screen, the credits)
 * shows whole. Each tile's picture is compared with the --still of the same
 * film time. */
#include "test_util.h"

#include <math.h>

#include "dev/contact_sheet.h"

#define MAX_BEATS 32
/* Mean difference per channel that rendering the same frame twice stays
 * well under; a label over the picture is far above it. */
#define SAME_PICTURE_MEAN_DIFFERENCE 2.0

static test_run run;

typedef struct sheet_place {
    int index;       /* tile number, in film order */
    double seconds;  /* film time of its still */
} sheet_place;

/* The sheet's plan as its header describes it: a beat gets one tile per
 * started CONTACT_SHEET_SECONDS_PER_TILE, each at the middle of its part. */
static sheet_place place_of_beat(const char *beat_id)
{
    test_run_command(&run, "%s/missing-mesh-dev --timeline", test_build_dir());
    double starts[MAX_BEATS + 1];
    char ids[MAX_BEATS + 1][64];
    int beats = 0;
    for (const char *line = run.out; *line && beats <= MAX_BEATS; beats++) {
        assert_int_equal(sscanf(line, "%lf %63s", &starts[beats], ids[beats]), 2);
        line = strchr(line, '\n') + 1;
    }
    int index = 0;
    for (int beat = 0; beat + 1 < beats; beat++) {
        double length = starts[beat + 1] - starts[beat];
        int parts = (int)ceil(length / CONTACT_SHEET_SECONDS_PER_TILE);
        if (!strcmp(ids[beat], beat_id)) {
            assert_int_equal(parts, 1);  /* short beats: one tile at the middle */
            return (sheet_place){index, starts[beat] + length / 2};
        }
        index += parts;
    }
    fail_msg("no beat %s in the timeline", beat_id);
    return (sheet_place){0};
}

static double mean_difference(const test_image *sheet, int x0, int y0, int rows, const test_image *still)
{
    double sum = 0;
    for (int y = 0; y < rows; y++)
        for (int x = 0; x < CONTACT_SHEET_TILE_WIDTH; x++)
            for (int c = 0; c < 3; c++)
                sum += fabs((double)test_pixel(sheet, x0 + x, y0 + y)[c] - test_pixel(still, x, y)[c]);
    return sum / (3.0 * rows * CONTACT_SHEET_TILE_WIDTH);
}

static void labels_leave_the_text_of_the_crash_and_credits_tiles_whole(void **state)
{
    char sheet_path[512], still_path[512];
    snprintf(sheet_path, sizeof sheet_path, "%s/sheet.png", test_scratch_dir());
    snprintf(still_path, sizeof still_path, "%s/still.png", test_scratch_dir());
    test_run_command(&run, "env -u DISPLAY -u WAYLAND_DISPLAY %s/missing-mesh-dev --contact-sheet %s",
                     test_build_dir(), sheet_path);
    assert_int_equal(run.status, 0);
    test_image sheet = test_load_png(sheet_path);
    assert_non_null(sheet.rgba);
    static const char *const beats[] = {"crash", "credits"};
    for (size_t i = 0; i < sizeof beats / sizeof beats[0]; i++) {
        sheet_place place = place_of_beat(beats[i]);
        test_run_command(&run,
                         "env -u DISPLAY -u WAYLAND_DISPLAY %s/missing-mesh-dev --still %.3f --size %dx%d --out %s",
                         test_build_dir(), place.seconds, CONTACT_SHEET_TILE_WIDTH, CONTACT_SHEET_TILE_HEIGHT,
                         still_path);
        assert_int_equal(run.status, 0);
        test_image still = test_load_png(still_path);
        assert_non_null(still.rgba);
        int column = place.index % CONTACT_SHEET_COLUMNS, row = place.index / CONTACT_SHEET_COLUMNS;
        int x0 = CONTACT_SHEET_MARGIN + column * (CONTACT_SHEET_TILE_WIDTH + CONTACT_SHEET_MARGIN);
        int cell_height = CONTACT_SHEET_LABEL_HEIGHT + CONTACT_SHEET_TILE_HEIGHT;
        int y0 = CONTACT_SHEET_MARGIN + row * (cell_height + CONTACT_SHEET_MARGIN) + CONTACT_SHEET_LABEL_HEIGHT;
        assert_true(y0 + CONTACT_SHEET_TILE_HEIGHT <= sheet.height);
        /* The top strip, where a label would sit, and the whole picture. */
        double top = mean_difference(&sheet, x0, y0, CONTACT_SHEET_LABEL_HEIGHT, &still);
        double whole = mean_difference(&sheet, x0, y0, CONTACT_SHEET_TILE_HEIGHT, &still);
        if (top >= SAME_PICTURE_MEAN_DIFFERENCE || whole >= SAME_PICTURE_MEAN_DIFFERENCE)
            print_error("%s tile: mean difference %.2f in the top strip, %.2f overall\n", beats[i], top,
                        whole);
        assert_true(top < SAME_PICTURE_MEAN_DIFFERENCE);
        assert_true(whole < SAME_PICTURE_MEAN_DIFFERENCE);
        stbi_image_free(still.rgba);
    }
    stbi_image_free(sheet.rgba);
    remove(sheet_path);
    remove(still_path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(labels_leave_the_text_of_the_crash_and_credits_tiles_whole),
    };
    int failed = cmocka_run_group_tests(tests, 0, 0);
    rmdir(test_scratch_dir());
    return failed;
}
