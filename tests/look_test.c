/* The look: stills in the middle of every outdoor shot must not be washed
 * out (spread of brightness, colour, few clipped pixels), the winter light
 * must read (sky, sunlit snow and shadowed snow of distinct hue, the
 * shadows bluer), and the flight must show the mountains' rock. The shots
 * come from the story's camera table, so a new shot is checked too. The
 * blizzard is the one whiteout: it covers the journey from end to end,
 * and the wilderness before it is clear. */
#include "test_util.h"

#include <math.h>

#include "story/story.h"

#define LOOK_SIZE "640x360"
#define LOOK_MAX_SHOTS 32
#define LOOK_WEATHER_POINTS 5           /* stills across each of the two beats */
#define LOOK_MAX_STILLS (LOOK_MAX_SHOTS + 2 * LOOK_WEATHER_POINTS)
#define LOOK_WHITEOUT_PALE_SHARE 0.65   /* of the upper half: storm haze, little land or sky (a clear shot: 20-40 %) */

static test_run run;

typedef struct look_shot {
    double seconds;
    story_beat_id beat;
    bool blizzard;      /* a whiteout: not held to the guards of the light */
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
 * in part is split at the blizzard's edges, and the parts in it marked;
 * then points across the wilderness and the journey. */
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
        if (edges[i + 1] - edges[i] < 0.25 || middle >= story_beats[BEAT_FALL].start_bar)
            continue;
        double seconds = STORY_BAR_SECONDS(middle);
        shots[count++] = (look_shot){seconds, story_beat_at((float)seconds), look_in_blizzard(middle)};
    }
    return count;
}

static int look_weather_points(look_shot *points)
{
    const story_beat_id beats[2] = {BEAT_WILDERNESS, BEAT_JOURNEY};
    int count = 0;
    for (int b = 0; b < 2; b++) {
        double start = story_beat_start_seconds(beats[b]), end = story_beat_end_seconds(beats[b]);
        for (int i = 0; i < LOOK_WEATHER_POINTS; i++) {
            double seconds = start + (end - start) * (0.1 + 0.8 * i / (LOOK_WEATHER_POINTS - 1));
            points[count++] = (look_shot){seconds, beats[b], false};
        }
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
    double seconds[LOOK_MAX_STILLS];
    for (int i = 0; i < count; i++)
        seconds[i] = shots[i].seconds;
    test_render_stills(&run, LOOK_SIZE, "look", seconds, count);
    if (run.status != 0)
        print_error("stills: status %d: %s\n", run.status, run.err);
    assert_int_equal(run.status, 0);
}

static test_image look_load(int i)
{
    test_image image = test_load_png(test_still_path("look", i));
    assert_non_null(image.rgba);
    return image;
}

static void look_remove(int count)
{
    test_remove_stills("look", count);
}

/* The shots' stills first, then the weather's points. */
static look_shot shots[LOOK_MAX_STILLS];
static int shot_count, weather_count;

static int look_setup(void **state)
{
    shot_count = look_outdoor_shots(shots);
    weather_count = look_weather_points(shots + shot_count);
    look_render(shots, shot_count + weather_count);
    return 0;
}

static int look_teardown(void **state)
{
    look_remove(shot_count + weather_count);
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

/* Hasler and Süsstrunk's colourfulness, the spread of luma, and the share
 * of pixels at the top of the range. */
static void outdoor_stills_are_not_washed_out(void **state)
{
    int failures = 0;
    for (int s = 0; s < shot_count; s++) {
        if (shots[s].blizzard)
            continue;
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
        failures += luma_sd < 40 || colourfulness < 25 || clipped_share > 0.08;
        stbi_image_free(image.rgba);
    }
    assert_int_equal(failures, 0);
}

typedef struct look_hue {
    double r, g, b;
    int count;
} look_hue;

static void look_add(look_hue *h, const uint8_t *p)
{
    h->r += p[0], h->g += p[1], h->b += p[2];
    h->count++;
}

/* Blue's share of the colour: how cold a set of pixels looks. */
static double look_blueness(const look_hue *h)
{
    return h->b / (h->r + h->g + h->b + 1e-9);
}

/* Snow: ground pixels (between the middle and the caption band), bright,
 * and either hardly saturated or blue (snow in the sky's light). */
static bool look_is_snow(const uint8_t *p)
{
    int lo = p[0] < p[1] ? p[0] : p[1], hi = p[0] > p[1] ? p[0] : p[1];
    lo = lo < p[2] ? lo : p[2];
    hi = hi > p[2] ? hi : p[2];
    return look_luma(p) > 70 && (hi - lo < 60 || p[2] == hi);
}

/* The brightest quarter of the snow is the sunlit snow, the darkest
 * quarter the shadowed; the sky is the top rows. */
static void outdoor_light_has_warm_sun_and_blue_shadows(void **state)
{
    int checked = 0, failures = 0;
    for (int s = 0; s < shot_count; s++) {
        story_setting setting = story_beats[shots[s].beat].setting;
        if ((setting != STORY_OUTDOOR && setting != STORY_ARRIVAL) || shots[s].blizzard)
            continue;
        test_image image = look_load(s);
        int histogram[256] = {0}, snow = 0, top = image.height / 2, bottom = image.height * 3 / 4;
        look_hue sky = {0}, lit = {0}, shadow = {0};
        for (int y = 0; y < image.height / 10; y++)
            for (int x = 0; x < image.width; x++)
                look_add(&sky, test_pixel(&image, x, y));
        for (int y = top; y < bottom; y++)
            for (int x = 0; x < image.width; x++)
                if (look_is_snow(test_pixel(&image, x, y)))
                    histogram[(int)look_luma(test_pixel(&image, x, y))]++, snow++;
        int dark = 0, bright = 255;
        for (int seen = 0; dark < 255 && seen + histogram[dark] < snow / 4; dark++)
            seen += histogram[dark];
        for (int seen = 0; bright > 0 && seen + histogram[bright] < snow / 4; bright--)
            seen += histogram[bright];
        for (int y = top; y < bottom; y++)
            for (int x = 0; x < image.width; x++) {
                const uint8_t *p = test_pixel(&image, x, y);
                if (look_is_snow(p) && look_luma(p) >= bright)
                    look_add(&lit, p);
                else if (look_is_snow(p) && look_luma(p) <= dark)
                    look_add(&shadow, p);
            }
        double sky_blue = look_blueness(&sky), lit_blue = look_blueness(&lit), shadow_blue = look_blueness(&shadow);
        print_message("# %6.2f s blue share: sky %.3f, sunlit snow %.3f, shadowed snow %.3f\n", shots[s].seconds,
                      sky_blue, lit_blue, shadow_blue);
        /* The shadows take the blue sky's light, the sunlit snow the warm
         * sun's: a viewer sees two colours of snow, not two greys, and a
         * sky of a third. */
        failures += snow < image.width * (bottom - top) / 8 || shadow_blue < lit_blue + 0.015 ||
                    fabs(sky_blue - lit_blue) < 0.015;
        stbi_image_free(image.rgba);
        checked++;
    }
    assert_true(checked >= 3);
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

/* The share of the upper half that is light, greyish haze: a blizzard
 * leaves no dark mountain, no blue sky, no sunlit rock there, only the
 * storm's blue-grey air and its flakes. */
static double look_pale_share(int i)
{
    test_image image = look_load(i);
    int pale = 0;
    for (int y = 0; y < image.height / 2; y++)
        for (int x = 0; x < image.width; x++) {
            const uint8_t *p = test_pixel(&image, x, y);
            int hi = p[0] > p[1] ? p[0] : p[1], lo = p[0] < p[1] ? p[0] : p[1];
            hi = hi > p[2] ? hi : p[2];
            lo = lo < p[2] ? lo : p[2];
            pale += look_luma(p) > 140 && hi - lo < 50;
        }
    stbi_image_free(image.rgba);
    return pale / (image.width * image.height / 2.0);
}

/* Any still of the journey is in the blizzard; no still of the
 * wilderness is (a viewer told the two apart by the weather alone). */
static void the_blizzard_covers_the_journey_and_not_the_wilderness(void **state)
{
    int failures = 0;
    for (int s = shot_count; s < shot_count + weather_count; s++) {
        double pale = look_pale_share(s);
        bool whiteout = pale >= LOOK_WHITEOUT_PALE_SHARE;
        print_message("# %6.2f s %-12s upper half %.0f %% pale: %s\n", shots[s].seconds, story_beats[shots[s].beat].id,
                      100 * pale, whiteout ? "a whiteout" : "clear");
        failures += whiteout != (shots[s].beat == BEAT_JOURNEY);
    }
    assert_int_equal(failures, 0);
}

/* ---- the bloom (render.c's scene target and post.fs.glsl) */

#define BLOOM_SWITCH_OFF "MM_NO_BLOOM"
#define BLOOM_SWITCH_EVERYWHERE "MM_BLOOM_EVERYWHERE"
#define BLOOM_BRIGHT_LUMA 245       /* a light the bloom may glow around */
#define BLOOM_REACH_PX 40           /* how far from it the glow may go */
#define BLOOM_LIT_LEVELS 12         /* a pixel the glow brightens visibly */
#define BLOOM_MIN_LIT_PIXELS 400    /* around the sun */
#define BLOOM_ROUNDING_LEVELS 2     /* what is blended rounds either way */

/* Stills at `count` times, NAME_I.png, with a dev switch (if any) set in
 * the environment the dev build runs in. */
static void bloom_render_at(const char *name, const char *dev_switch, const double *seconds, int count)
{
    if (dev_switch)
        setenv(dev_switch, "1", 1);
    test_render_stills(&run, LOOK_SIZE, name, seconds, count);
    if (dev_switch)
        unsetenv(dev_switch);
    if (run.status != 0)
        print_error("%s stills: status %d: %s\n", name, run.status, run.err);
    assert_int_equal(run.status, 0);
}

/* The stills of every shot, NAME_I.png, with a dev switch set. */
static void bloom_render(const char *name, const char *dev_switch)
{
    double seconds[LOOK_MAX_SHOTS];
    for (int i = 0; i < shot_count; i++)
        seconds[i] = shots[i].seconds;
    bloom_render_at(name, dev_switch, seconds, shot_count);
}

static test_image bloom_load(const char *name, int i)
{
    test_image image = test_load_png(test_still_path(name, i));
    assert_non_null(image.rgba);
    return image;
}

/* Bright pixels of the image in a summed-area table: how many lie within
 * reach of (x, y) is four lookups. */
static void bloom_bright_table(const test_image *image, int *table)
{
    int w = image->width + 1;
    for (int x = 0; x < w; x++)
        table[x] = 0;
    for (int y = 0; y < image->height; y++) {
        int row = 0;
        table[(y + 1) * w] = 0;
        for (int x = 0; x < image->width; x++) {
            row += look_luma(test_pixel(image, x, y)) >= BLOOM_BRIGHT_LUMA;
            table[(y + 1) * w + x + 1] = table[y * w + x + 1] + row;
        }
    }
}

static bool bloom_near_bright(const test_image *image, const int *table, int x, int y)
{
    int w = image->width + 1, r = BLOOM_REACH_PX;
    int x0 = x - r < 0 ? 0 : x - r, y0 = y - r < 0 ? 0 : y - r;
    int x1 = x + r + 1 > image->width ? image->width : x + r + 1;
    int y1 = y + r + 1 > image->height ? image->height : y + r + 1;
    return table[y1 * w + x1] - table[y0 * w + x1] - table[y1 * w + x0] + table[y0 * w + x0] > 0;
}

/* With the bloom switched off, each outdoor still is the same picture
 * without the glow: the bloom only adds light, only within reach of what
 * is white already, and around the sun it adds much. */
static void bloom_glows_around_the_sun_and_nowhere_else(void **state)
{
    static int table[(640 + 1) * (360 + 1)];
    int most_lit = 0, far_changed = 0, darker = 0;
    bloom_render("bloom_off", BLOOM_SWITCH_OFF);
    for (int s = 0; s < shot_count; s++) {
        test_image off = bloom_load("bloom_off", s), on = look_load(s);
        assert_int_equal(off.width, on.width);
        assert_int_equal(off.height, on.height);
        assert_true((off.width + 1) * (off.height + 1) <= (int)(sizeof table / sizeof table[0]));
        bloom_bright_table(&off, table);
        int lit = 0, far = far_changed;
        for (int y = 0; y < off.height; y++)
            for (int x = 0; x < off.width; x++) {
                double gain = look_luma(test_pixel(&on, x, y)) - look_luma(test_pixel(&off, x, y));
                darker += gain < -BLOOM_ROUNDING_LEVELS;
                lit += gain >= BLOOM_LIT_LEVELS;
                far_changed += fabs(gain) > BLOOM_ROUNDING_LEVELS && !bloom_near_bright(&off, table, x, y);
            }
        print_message("# %6.2f s bloom: %d pixels %d levels brighter, %d changed far from white\n", shots[s].seconds,
                      lit, BLOOM_LIT_LEVELS, far_changed - far);
        most_lit = lit > most_lit ? lit : most_lit;
        stbi_image_free(off.rgba);
        stbi_image_free(on.rgba);
    }
    assert_int_equal(darker, 0);
    assert_int_equal(far_changed, 0);
    assert_true(most_lit >= BLOOM_MIN_LIT_PIXELS);
    test_remove_stills("bloom_off", shot_count);
}

static double bloom_beat_middle(story_beat_id beat)
{
    return 0.5 * (story_beat_start_seconds(beat) + story_beat_end_seconds(beat));
}

/* A frame without the sun's disc in view draws straight into the picture,
 * not through the bloom's pass (render.c). Drawn through it in every
 * frame instead, no outdoor still, nor the fall's or the landing's,
 * changes visibly: what the shortcut leaves out is the glints' own faint
 * glow. */
static void bloom_shortcut_changes_nothing_visible(void **state)
{
    double seconds[LOOK_MAX_STILLS + 2];
    int outdoor = shot_count + weather_count, count = outdoor;
    for (int i = 0; i < outdoor; i++)
        seconds[i] = shots[i].seconds;
    seconds[count++] = bloom_beat_middle(BEAT_FALL);
    seconds[count++] = bloom_beat_middle(BEAT_SEGFAULT);
    bloom_render_at("bloom_everywhere", BLOOM_SWITCH_EVERYWHERE, seconds, count);
    bloom_render_at("bloom_indoor", 0, seconds + outdoor, count - outdoor);
    int most_changed = 0;
    for (int s = 0; s < count; s++) {
        test_image everywhere = bloom_load("bloom_everywhere", s);
        test_image shortcut = s < outdoor ? look_load(s) : bloom_load("bloom_indoor", s - outdoor);
        assert_int_equal(everywhere.width, shortcut.width);
        assert_int_equal(everywhere.height, shortcut.height);
        int changed = 0;
        for (int i = 0; i < everywhere.width * everywhere.height * 4; i++) {
            int gap = abs(everywhere.rgba[i] - shortcut.rgba[i]);
            changed = gap > changed ? gap : changed;
        }
        print_message("# %6.2f s: through the bloom everywhere, %d levels at most change\n", seconds[s], changed);
        most_changed = changed > most_changed ? changed : most_changed;
        stbi_image_free(everywhere.rgba);
        stbi_image_free(shortcut.rgba);
    }
    assert_true(most_changed < BLOOM_LIT_LEVELS);
    test_remove_stills("bloom_everywhere", count);
    test_remove_stills("bloom_indoor", count - outdoor);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_beat_from_prologue_to_memory_has_a_shot),
        cmocka_unit_test(outdoor_stills_are_not_washed_out),
        cmocka_unit_test(outdoor_light_has_warm_sun_and_blue_shadows),
        cmocka_unit_test(flight_shows_rock_faces),
        cmocka_unit_test(the_blizzard_covers_the_journey_and_not_the_wilderness),
        cmocka_unit_test(bloom_glows_around_the_sun_and_nowhere_else),
        cmocka_unit_test(bloom_shortcut_changes_nothing_visible),
    };
    return cmocka_run_group_tests(tests, look_setup, look_teardown);
}
