/* What the shots tell, frame by frame: the narrator is in the picture in
 * every beat from the flight to the landing (their jacket's colour, which
 * nothing else in those beats has), the landing shows the digit 2 whole
 * and the right way up just before the impact (its shape against the
 * font's own glyph), and the cuts the story table fades through black or
 * white, or breaks with a glitch, show it on the frame before the cut.
 * Times come from the story table, so a retimed shot is checked too. */
#include "test_util.h"

#include <math.h>

#include "frame/transition.h"
#include "story/story.h"
#include "text/font.h"

#define SHOTS_SIZE "640x360"
#define SHOTS_MAX_STILLS 48
#define SHOTS_FRAME_S (1.0 / 60)
#define SHOTS_NEIGHBOUR_S 1.2         /* the frames a fade is compared with */
/* The jacket in the light: red well above green and blue. */
#define JACKET_MIN_RED 70
#define JACKET_RED_OVER_GREEN 1.7
#define JACKET_RED_OVER_BLUE 2.5
#define JACKET_MIN_PIXELS 200         /* the flag by the clearing alone makes about 90 */
#define JACKET_MIN_PIXELS_FAR 40      /* falling away onto the 2 */
#define FADE_MIN_CONTRAST 30.0        /* mean luma, 0..255 */
#define DIGIT_MIN_HEIGHT_SHARE 0.25   /* of the picture: readable */
#define DIGIT_MAX_WRONG_CELLS_SHARE 0.1
#define CAPTION_BAND_SHARE 0.8        /* rows below this are the caption's */

static test_run run;

typedef enum shots_check {
    SHOTS_JACKET,
    SHOTS_JACKET_FAR,
    SHOTS_DIGIT,
    SHOTS_FADE_BLACK,
    SHOTS_FADE_WHITE,
    SHOTS_GLITCH,
    SHOTS_NEIGHBOUR,
} shots_check;

typedef struct shots_still {
    double seconds;
    shots_check check;
    int neighbours;     /* for a transition: the index of the first of its two neighbours */
} shots_still;

static shots_still stills[SHOTS_MAX_STILLS];
static int still_count;

static int shots_add(double seconds, shots_check check)
{
    stills[still_count] = (shots_still){seconds, check, 0};
    return still_count++;
}

static double shots_beat_point(int beat, double share)
{
    double start = story_beat_start_seconds(beat), end = story_beat_end_seconds(beat);
    return start + (end - start) * share;
}

/* The impact on the 2: the first cut inside the segfault beat. */
static double shots_impact_seconds(void)
{
    for (int k = 0; k < story_camera_key_count; k++) {
        double at = STORY_BAR_SECONDS(story_camera_keys[k].bar);
        if (story_camera_keys[k].cut && at > story_beat_start_seconds(BEAT_SEGFAULT) + 0.1 &&
            at < story_beat_end_seconds(BEAT_SEGFAULT))
            return at;
    }
    return story_beat_end_seconds(BEAT_SEGFAULT);
}

static void shots_plan(void)
{
    still_count = 0;
    /* The flight three times over, then a still in the middle of each beat
     * on to the fall, and one falling onto the 2. */
    for (int i = 1; i <= 3; i++)
        shots_add(shots_beat_point(BEAT_FLIGHT, 0.25 * i), SHOTS_JACKET);
    for (int beat = BEAT_WILDERNESS; beat <= BEAT_FALL; beat++)
        shots_add(shots_beat_point(beat, 0.5), SHOTS_JACKET);
    double impact = shots_impact_seconds();
    shots_add(story_beat_start_seconds(BEAT_SEGFAULT) + 0.5, SHOTS_JACKET_FAR);
    /* The 2 just before the impact, before any veil over the cut. */
    shots_add(impact - TRANSITION_FADE_HALF_S - 0.05, SHOTS_DIGIT);
    for (int k = 0; k < story_camera_key_count && still_count + 3 <= SHOTS_MAX_STILLS; k++) {
        int flags = story_camera_keys[k].cut;
        shots_check check = flags & STORY_FADE_BLACK ? SHOTS_FADE_BLACK
                            : flags & STORY_FADE_WHITE ? SHOTS_FADE_WHITE
                            : flags & STORY_GLITCH     ? SHOTS_GLITCH
                                                       : SHOTS_NEIGHBOUR;
        if (check == SHOTS_NEIGHBOUR)
            continue;
        double cut = STORY_BAR_SECONDS(story_camera_keys[k].bar);
        int at = shots_add(cut - SHOTS_FRAME_S, check);
        stills[at].neighbours = shots_add(cut - SHOTS_NEIGHBOUR_S, SHOTS_NEIGHBOUR);
        shots_add(cut + SHOTS_NEIGHBOUR_S, SHOTS_NEIGHBOUR);
    }
}

static int shots_setup(void **state)
{
    shots_plan();
    double seconds[SHOTS_MAX_STILLS];
    for (int i = 0; i < still_count; i++)
        seconds[i] = stills[i].seconds;
    test_render_stills(&run, SHOTS_SIZE, "shot", seconds, still_count);
    if (run.status != 0)
        print_error("stills: status %d: %s\n", run.status, run.err);
    return run.status != 0;
}

static int shots_teardown(void **state)
{
    test_remove_stills("shot", still_count);
    rmdir(test_scratch_dir());
    return 0;
}

static test_image shots_load(int i)
{
    test_image image = test_load_png(test_still_path("shot", i));
    assert_non_null(image.rgba);
    return image;
}

static bool shots_is_jacket(const uint8_t *p)
{
    return p[0] >= JACKET_MIN_RED && p[0] >= JACKET_RED_OVER_GREEN * p[1] && p[0] >= JACKET_RED_OVER_BLUE * p[2];
}

static double shots_luma(const uint8_t *p)
{
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

static void the_narrator_is_in_every_beat_from_the_flight_to_the_landing(void **state)
{
    int failures = 0, checked = 0;
    for (int i = 0; i < still_count; i++) {
        if (stills[i].check != SHOTS_JACKET && stills[i].check != SHOTS_JACKET_FAR)
            continue;
        test_image image = shots_load(i);
        int jacket = 0;
        for (int y = 0; y < image.height; y++)
            for (int x = 0; x < image.width; x++)
                jacket += shots_is_jacket(test_pixel(&image, x, y));
        int needed = stills[i].check == SHOTS_JACKET ? JACKET_MIN_PIXELS : JACKET_MIN_PIXELS_FAR;
        print_message("# %7.3f s %-12s jacket pixels %d (at least %d)\n", stills[i].seconds,
                      story_beats[story_beat_at((float)stills[i].seconds)].id, jacket, needed);
        failures += jacket < needed;
        checked++;
        stbi_image_free(image.rgba);
    }
    assert_true(checked >= 8);
    assert_int_equal(failures, 0);
}

/* The digit's bone-white (not the green glyphs, not the red title). */
static bool shots_is_bone(const uint8_t *p)
{
    return p[0] >= 170 && p[1] >= 170 && p[2] >= 150 && abs((int)p[0] - (int)p[2]) < 50;
}

static void the_landing_shows_the_whole_two_before_the_impact(void **state)
{
    int at = -1;
    for (int i = 0; i < still_count; i++)
        if (stills[i].check == SHOTS_DIGIT)
            at = i;
    assert_true(at >= 0);
    test_image image = shots_load(at);
    int rows = (int)(image.height * CAPTION_BAND_SHARE);
    int x0 = image.width, y0 = rows, x1 = -1, y1 = -1;
    for (int y = 0; y < rows; y++)
        for (int x = 0; x < image.width; x++)
            if (shots_is_bone(test_pixel(&image, x, y))) {
                x0 = x < x0 ? x : x0, x1 = x > x1 ? x : x1;
                y0 = y < y0 ? y : y0, y1 = y > y1 ? y : y1;
            }
    print_message("# %.3f s: the digit's pixels span x %d..%d, y %d..%d of %dx%d\n", stills[at].seconds, x0, x1, y0,
                  y1, image.width, image.height);
    /* Whole: clear of every edge (and of the caption band); readable: a
     * good part of the picture's height. */
    assert_true(x1 > x0 && y1 > y0);
    assert_true(x0 > 2 && x1 < image.width - 3 && y0 > 2 && y1 < rows - 3);
    assert_true(y1 - y0 >= DIGIT_MIN_HEIGHT_SHARE * image.height);
    /* The glyph's ink box, cell by cell, against the picture's box cut
     * into as many cells: each cell is ink where most of it is bone. */
    int glyph = font_glyph_index('2');
    int gx0 = FONT_CELL_W, gy0 = FONT_CELL_H, gx1 = -1, gy1 = -1;
    for (int gy = 0; gy < FONT_CELL_H; gy++)
        for (int gx = 0; gx < FONT_CELL_W; gx++)
            if (font_glyph_pixel(glyph, gx, gy)) {
                gx0 = gx < gx0 ? gx : gx0, gx1 = gx > gx1 ? gx : gx1;
                gy0 = gy < gy0 ? gy : gy0, gy1 = gy > gy1 ? gy : gy1;
            }
    int columns = gx1 - gx0 + 1, lines = gy1 - gy0 + 1, wrong = 0;
    for (int gy = 0; gy < lines; gy++) {
        char row[16] = "";
        for (int gx = 0; gx < columns; gx++) {
            int left = x0 + (x1 + 1 - x0) * gx / columns, right = x0 + (x1 + 1 - x0) * (gx + 1) / columns;
            int top = y0 + (y1 + 1 - y0) * gy / lines, bottom = y0 + (y1 + 1 - y0) * (gy + 1) / lines;
            int bone = 0, all = 0;
            for (int y = top; y < bottom; y++)
                for (int x = left; x < right; x++)
                    bone += shots_is_bone(test_pixel(&image, x, y)), all++;
            bool ink = 2 * bone > all;
            row[gx] = ink ? '#' : '.';
            wrong += ink != (font_glyph_pixel(glyph, gx0 + gx, gy0 + gy) != 0);
        }
        print_message("#   %s\n", row);
    }
    stbi_image_free(image.rgba);
    assert_true(wrong <= DIGIT_MAX_WRONG_CELLS_SHARE * columns * lines);
}

static double shots_mean_luma(int i)
{
    test_image image = shots_load(i);
    double sum = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++)
            sum += shots_luma(test_pixel(&image, x, y));
    stbi_image_free(image.rgba);
    return sum / ((double)image.width * image.height);
}

static void a_fade_frame_is_darker_or_lighter_than_both_neighbours(void **state)
{
    int black = 0, white = 0, failures = 0;
    for (int i = 0; i < still_count; i++) {
        bool dark = stills[i].check == SHOTS_FADE_BLACK;
        if (!dark && stills[i].check != SHOTS_FADE_WHITE)
            continue;
        double at = shots_mean_luma(i), before = shots_mean_luma(stills[i].neighbours),
               after = shots_mean_luma(stills[i].neighbours + 1);
        print_message("# %7.3f s fade through %s: mean luma %.1f, a moment before %.1f, after %.1f\n",
                      stills[i].seconds, dark ? "black" : "white", at, before, after);
        if (dark)
            failures += at > fmin(before, after) - FADE_MIN_CONTRAST, black++;
        else
            failures += at < fmax(before, after) + FADE_MIN_CONTRAST, white++;
    }
    assert_true(black >= 2 && white >= 2);
    assert_int_equal(failures, 0);
}

/* The glitch: bands of pure magenta and green torn across the picture. */
static double shots_signal_share(int i)
{
    test_image image = shots_load(i);
    int torn = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            const uint8_t *p = test_pixel(&image, x, y);
            torn += (p[0] > 200 && p[1] < 60 && p[2] > 200) || (p[0] < 90 && p[1] > 200 && p[2] < 140);
        }
    stbi_image_free(image.rgba);
    return (double)torn / ((double)image.width * image.height);
}

static void a_glitch_tears_the_picture_at_its_cut(void **state)
{
    int glitches = 0, failures = 0;
    for (int i = 0; i < still_count; i++) {
        if (stills[i].check != SHOTS_GLITCH)
            continue;
        double at = shots_signal_share(i), before = shots_signal_share(stills[i].neighbours);
        print_message("# %7.3f s glitch: %.1f %% torn, a moment before %.1f %%\n", stills[i].seconds, 100 * at,
                      100 * before);
        failures += at < 0.05 || at < 4 * before;
        glitches++;
    }
    assert_true(glitches >= 2);
    assert_int_equal(failures, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_narrator_is_in_every_beat_from_the_flight_to_the_landing),
        cmocka_unit_test(the_landing_shows_the_whole_two_before_the_impact),
        cmocka_unit_test(a_fade_frame_is_darker_or_lighter_than_both_neighbours),
        cmocka_unit_test(a_glitch_tears_the_picture_at_its_cut),
    };
    return cmocka_run_group_tests(tests, shots_setup, shots_teardown);
}
