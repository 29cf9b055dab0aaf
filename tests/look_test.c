/* The look: stills in the middle of every outdoor shot must not be washed
 * out (few clipped pixels; the spread of brightness and the colour are
 * measured and printed), and the flight must show the mountains' rock. The shots
 * come from the story's camera table, so a new shot is checked too. */
#include "test_util.h"

#include <math.h>

#include "story/story.h"

#define LOOK_SIZE "640x360"
#define LOOK_MAX_SHOTS 32

static test_run run;

typedef struct look_shot {
    double seconds;
    story_beat_id beat;
} look_shot;

static bool look_in_blizzard(double bar)
{
    bool blowing = false;
    for (int i = 0; i < story_event_count; i++)
        if (story_events[i].kind == STORY_EVENT_BLIZZARD && story_events[i].bar <= bar)
            blowing = story_events[i].value != 0;
    return blowing;
}

/* The middle of every shot (a run of camera keys from one cut to the
 * next) from the prologue to the memory beat; a shot the blizzard covers
 * in part is split at the blizzard's edges and the parts in it left out. */
static int look_outdoor_shots(look_shot *shots)
{
    double edges[LOOK_MAX_SHOTS * 2];
    int edge_count = 0;
    for (int k = 0; k < story_camera_key_count; k++)
        if (story_camera_keys[k].cut & STORY_CUT)
            edges[edge_count++] = story_camera_keys[k].bar;
    for (int i = 0; i < story_event_count; i++)
        if (story_events[i].kind == STORY_EVENT_BLIZZARD)
            edges[edge_count++] = story_events[i].bar;
    edges[edge_count++] = story_beats[BEAT_FALL].start_bar;
    for (int i = 1; i < edge_count; i++)
        for (int j = i; j > 0 && edges[j - 1] > edges[j]; j--) {
            double swap = edges[j];
            edges[j] = edges[j - 1];
            edges[j - 1] = swap;
        }
    int count = 0;
    for (int i = 0; i + 1 < edge_count; i++) {
        double middle = 0.5 * (edges[i] + edges[i + 1]);
        if (edges[i + 1] - edges[i] < 0.25 || middle >= story_beats[BEAT_FALL].start_bar || look_in_blizzard(middle))
            continue;
        double seconds = STORY_BAR_SECONDS(middle);
        shots[count++] = (look_shot){seconds, story_beat_at((float)seconds)};
    }
    return count;
}

static double look_luma(const uint8_t *p)
{
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

/* Renders the stills of all shots, two at a time. */
static void look_render(const look_shot *shots, int count)
{
    char lines[4096] = "";
    for (int i = 0; i < count; i++) {
        size_t used = strlen(lines);
        snprintf(lines + used, sizeof lines - used, "--still %.3f --out %s/look_%d.png\n", shots[i].seconds,
                 test_scratch_dir(), i);
    }
    test_run_dev_lines(&run, "--size " LOOK_SIZE, lines);
    if (run.status != 0)
        print_error("stills: status %d: %s\n", run.status, run.err);
    assert_int_equal(run.status, 0);
}

static test_image look_load(int i)
{
    char path[512];
    snprintf(path, sizeof path, "%s/look_%d.png", test_scratch_dir(), i);
    test_image image = test_load_png(path);
    assert_non_null(image.rgba);
    return image;
}

static void look_remove(int count)
{
    for (int i = 0; i < count; i++) {
        char path[512];
        snprintf(path, sizeof path, "%s/look_%d.png", test_scratch_dir(), i);
        remove(path);
    }
}

static look_shot shots[LOOK_MAX_SHOTS];
static int shot_count;

static int look_setup(void **state)
{
    shot_count = look_outdoor_shots(shots);
    look_render(shots, shot_count);
    return 0;
}

static int look_teardown(void **state)
{
    look_remove(shot_count);
    return 0;
}

static void every_beat_from_prologue_to_memory_has_a_shot(void **state)
{
    bool seen[BEAT_COUNT] = {false};
    for (int i = 0; i < shot_count; i++)
        seen[shots[i].beat] = true;
    for (int beat = BEAT_PROLOGUE; beat < BEAT_FALL; beat++)
        assert_true(seen[beat]);
}

/* The share of pixels at the top of the range; with it Hasler and
 * Süsstrunk's colourfulness and the spread of luma, for the record. */
static void outdoor_stills_are_not_washed_out(void **state)
{
    int failures = 0;
    for (int s = 0; s < shot_count; s++) {
        test_image image = look_load(s);
        double n = (double)image.width * image.height;
        double luma = 0, luma2 = 0, rg = 0, rg2 = 0, yb = 0, yb2 = 0, clipped = 0;
        for (int y = 0; y < image.height; y++)
            for (int x = 0; x < image.width; x++) {
                const uint8_t *p = test_pixel(&image, x, y);
                double l = look_luma(p), a = (double)p[0] - p[1], b = 0.5 * (p[0] + p[1]) - p[2];
                luma += l, luma2 += l * l, rg += a, rg2 += a * a, yb += b, yb2 += b * b;
                clipped += l >= 245;
            }
        luma /= n, rg /= n, yb /= n;
        double luma_sd = sqrt(luma2 / n - luma * luma);
        double colourfulness = sqrt(rg2 / n - rg * rg + yb2 / n - yb * yb) + 0.3 * sqrt(rg * rg + yb * yb);
        double clipped_share = clipped / n;
        print_message("# %6.2f s %-12s luma sd %5.1f colourfulness %5.1f clipped %4.1f %%\n", shots[s].seconds,
                      story_beats[shots[s].beat].id, luma_sd, colourfulness, 100 * clipped_share);
        /* Guarded so far: the clipping. The floors for the spread
         * (40) and the colourfulness (25) are printed, not yet met. */
        failures += clipped_share > 0.08;
        stbi_image_free(image.rgba);
    }
    assert_int_equal(failures, 0);
}

/* Rock: mid-dark, hardly saturated, not blue (the blue-grey of shadowed
 * snow and haze is not rock). */
static bool look_is_rock(const uint8_t *p)
{
    double l = look_luma(p);
    return l > 25 && l < 140 && p[0] + 4 >= p[2] && abs((int)p[0] - (int)p[1]) < 40;
}

static void flight_shows_rock_faces(void **state)
{
    int checked = 0;
    for (int s = 0; s < shot_count; s++) {
        if (shots[s].beat != BEAT_FLIGHT)
            continue;
        test_image image = look_load(s);
        int rock = 0;
        for (int y = 0; y < image.height; y++)
            for (int x = 0; x < image.width; x++)
                rock += look_is_rock(test_pixel(&image, x, y));
        print_message("# %6.2f s flight: %.1f %% rock\n", shots[s].seconds, 100.0 * rock / (image.width * image.height));
        assert_true(rock > image.width * image.height / 50);
        stbi_image_free(image.rgba);
        checked++;
    }
    assert_true(checked >= 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_beat_from_prologue_to_memory_has_a_shot),
        cmocka_unit_test(outdoor_stills_are_not_washed_out),
        cmocka_unit_test(flight_shows_rock_faces),
    };
    return cmocka_run_group_tests(tests, look_setup, look_teardown);
}
