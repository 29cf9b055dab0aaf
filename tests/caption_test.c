/* The caption a viewer reads: in stills of the dev build, in English and in
 * Czech (--lang cs), the caption region shows exactly the beat's line in
 * that language, not another beat's and not the other language's; and its
 * letters are ringed with dark, so they read on bright snow too.
 *
 * What is expected is drawn here from the font's own glyph bitmaps (font.h)
 * at the caption scale (text.h), with no GL: each candidate line is slid
 * over the lower half of the picture and scored by how much of its ink
 * lands on caption-white pixels and how little of its paper does. Times
 * come from the story table: well inside each beat, where any fade is
 * over. */
#include "test_util.h"

#include <math.h>

#include "story/narration.h"
#include "story/story.h"
#include "text/font.h"
#include "render/text.h"

#define WIDTH 640
#define HEIGHT 360
#define MAX_SAMPLES 8192
#define CENTRE_SLACK_PX 4       /* captions are centred; allow a little */
#define WHITE_MIN 230           /* the caption's ink is white at full opacity */
#define MATCH_MIN 0.8           /* the right line at its place scores near 1 */
#define MARGIN_MIN 0.25         /* and clearly above any other line */
#define RIM_MAX_LUMA 110        /* the paper touching a letter is this dark, */
#define RIM_MIN_SHARE 0.9       /* nearly everywhere round it */

static const char *const language_codes[NARRATION_LANGUAGE_COUNT] = {"en", "cs"};
static const char *const language_names[NARRATION_LANGUAGE_COUNT] = {"English", "Czech"};

typedef struct sample {
    short x, y;
    bool ink;
} sample;

typedef struct line_mask {
    int count, ink_count;
    sample samples[MAX_SAMPLES];
} line_mask;

/* One sample at the centre of every font pixel of every glyph cell of the
 * line, laid out centred on x = 0 with its top at y = 0. */
static void line_mask_make(line_mask *mask, const char *line, int scale)
{
    static font_quad quads[TEXT_MAX_GLYPHS];
    int n = font_layout(line, 0, 0, (float)scale, FONT_ALIGN_CENTER_X, quads, TEXT_MAX_GLYPHS);
    assert_true(n <= TEXT_MAX_GLYPHS);
    mask->count = mask->ink_count = 0;
    for (int q = 0; q < n; q++)
        for (int gy = 0; gy < FONT_CELL_H; gy++)
            for (int gx = 0; gx < FONT_INK_W; gx++) {
                assert_true(mask->count < MAX_SAMPLES);
                sample *s = &mask->samples[mask->count++];
                s->x = (short)floorf(quads[q].x0 + (gx + 0.5f) * scale);
                s->y = (short)floorf(quads[q].y0 + (gy + 0.5f) * scale);
                s->ink = font_glyph_pixel(quads[q].glyph, gx, gy);
                mask->ink_count += s->ink;
            }
    /* Ink samples first, then paper (line_mask_match relies on it). */
    int ink = 0;
    for (int i = 0; i < mask->count; i++)
        if (mask->samples[i].ink) {
            sample swap = mask->samples[ink];
            mask->samples[ink++] = mask->samples[i];
            mask->samples[i] = swap;
        }
}

static bool on_white(const uint8_t *white, int x, int y)
{
    return x >= 0 && x < WIDTH && y >= 0 && y < HEIGHT && white[y * WIDTH + x];
}

/* The best place of the line in the picture's lower half: the share of its
 * ink on white minus the share of its paper on white; where it is, in
 * *at_x, *at_y. */
static double line_mask_match_at(const line_mask *mask, const uint8_t *white, int *at_x, int *at_y)
{
    if (!mask->ink_count)
        return 0;
    double best = -1;
    int paper_count = mask->count - mask->ink_count;
    for (int oy = HEIGHT / 2; oy < HEIGHT; oy++)
        for (int ox = WIDTH / 2 - CENTRE_SLACK_PX; ox <= WIDTH / 2 + CENTRE_SLACK_PX; ox++) {
            /* Ink first (samples are sorted ink first): its share bounds
             * the score, so a place stops being counted as soon as it
             * cannot beat the best, and most need no look at the paper. */
            int ink = 0, paper = 0, seen = 0, needed = (int)(best * mask->ink_count);
            for (; seen < mask->ink_count && ink + (mask->ink_count - seen) > needed; seen++)
                ink += on_white(white, mask->samples[seen].x + ox, mask->samples[seen].y + oy);
            double ink_share = (double)ink / mask->ink_count;
            if (seen < mask->ink_count || ink_share <= best)
                continue;
            for (int i = mask->ink_count; i < mask->count; i++)
                paper += on_white(white, mask->samples[i].x + ox, mask->samples[i].y + oy);
            double score = ink_share - (paper_count ? (double)paper / paper_count : 0);
            if (score > best)
                best = score, *at_x = ox, *at_y = oy;
        }
    return best;
}

static double line_mask_match(const line_mask *mask, const uint8_t *white)
{
    int x, y;
    return line_mask_match_at(mask, white, &x, &y);
}

typedef struct shot {
    int beat, language;
    double seconds;
    char path[512];
} shot;

/* Two stills a beat: English early in it, Czech late in it, where a
 * caption mixed up with the neighbouring beat's would show. */
#define MAX_SHOTS (BEAT_COUNT * 2)
static shot shots[MAX_SHOTS];
static int shot_count;

static void add_shot(int beat, int language, double fraction)
{
    double start = story_beat_start_seconds(beat);
    double end = beat + 1 < BEAT_COUNT ? story_beat_start_seconds(beat + 1) : story_end_seconds;
    shot *s = &shots[shot_count++];
    s->beat = beat;
    s->language = language;
    s->seconds = start + (end - start) * fraction;
    snprintf(s->path, sizeof s->path, "%s/caption_%d_%s_%d.png", test_scratch_dir(), beat,
             language_codes[language], shot_count);
}

/* Renders every still at once, two at a time, before the tests look. */
static int render_shots(void **state)
{
    for (int beat = 0; beat < BEAT_COUNT; beat++) {
        if (!narration_lines[NARRATION_ENGLISH][beat][0]) {
            add_shot(beat, NARRATION_ENGLISH, 0.5);
            continue;
        }
        add_shot(beat, NARRATION_ENGLISH, 0.25);
        add_shot(beat, NARRATION_CZECH, 0.75);
    }
    static char list[65536];
    size_t used = 0;
    for (int i = 0; i < shot_count; i++)
        used += (size_t)snprintf(list + used, sizeof list - used, "--lang %s --still %.4f --out %s\n",
                                 language_codes[shots[i].language], shots[i].seconds, shots[i].path);
    static test_run run;
    char size[32];
    snprintf(size, sizeof size, "--size %dx%d", WIDTH, HEIGHT);
    test_run_dev_lines(&run, size, list);
    if (run.status) {
        fprintf(stderr, "# rendering the caption stills failed: %s\n", run.err);
        return -1;
    }
    return 0;
}

static int remove_shots(void **state)
{
    for (int i = 0; i < shot_count; i++)
        remove(shots[i].path);
    rmdir(test_scratch_dir());
    return 0;
}

static uint8_t *white_pixels(const char *path)
{
    test_image image = test_load_png(path);
    assert_non_null(image.rgba);
    assert_int_equal(image.width, WIDTH);
    assert_int_equal(image.height, HEIGHT);
    uint8_t *white = malloc((size_t)WIDTH * HEIGHT);
    assert_non_null(white);
    for (int y = 0; y < HEIGHT; y++)
        for (int x = 0; x < WIDTH; x++) {
            const uint8_t *p = test_pixel(&image, x, y);
            white[y * WIDTH + x] = p[0] >= WHITE_MIN && p[1] >= WHITE_MIN && p[2] >= WHITE_MIN;
        }
    stbi_image_free(image.rgba);
    return white;
}

static line_mask masks[NARRATION_LANGUAGE_COUNT][BEAT_COUNT];

static void make_masks(void)
{
    int scale = text_caption_scale(HEIGHT);
    for (int language = 0; language < NARRATION_LANGUAGE_COUNT; language++)
        for (int beat = 0; beat < BEAT_COUNT; beat++)
            line_mask_make(&masks[language][beat], narration_lines[language][beat], scale);
}

static void describe_line(char *out, size_t size, const shot *s, int language, int beat)
{
    if (beat == s->beat)
        snprintf(out, size, "the %s caption", language_names[language]);
    else
        snprintf(out, size, "beat '%s''s %s caption", story_beats[beat].id, language_names[language]);
}

static void each_beat_shows_its_own_caption_in_its_language(void **state)
{
    make_masks();
    for (int i = 0; i < shot_count; i++) {
        const shot *s = &shots[i];
        const char *id = story_beats[s->beat].id, *language = language_names[s->language];
        uint8_t *white = white_pixels(s->path);
        double best_other = -1;
        int other_language = 0, other_beat = 0;
        for (int l = 0; l < NARRATION_LANGUAGE_COUNT; l++)
            for (int b = 0; b < BEAT_COUNT; b++) {
                if ((l == s->language && b == s->beat) || !narration_lines[l][b][0] ||
                    !strcmp(narration_lines[l][b], narration_lines[s->language][s->beat]))
                    continue;
                double score = line_mask_match(&masks[l][b], white);
                if (score > best_other)
                    best_other = score, other_language = l, other_beat = b;
            }
        char other[128];
        describe_line(other, sizeof other, s, other_language, other_beat);
        if (!narration_lines[s->language][s->beat][0]) {
            free(white);
            if (best_other >= MATCH_MIN - MARGIN_MIN)
                fail_msg("beat '%s' at %.2f s, where the narrator is silent, shows %s", id, s->seconds, other);
            continue;
        }
        double own = line_mask_match(&masks[s->language][s->beat], white);
        free(white);
        bool other_shown = best_other >= MATCH_MIN && best_other > own - MARGIN_MIN;
        if (other_shown)
            fail_msg("beat '%s' at %.2f s shows %s in the %s build (match %.2f, its own line %.2f)", id, s->seconds,
                     other, language, best_other, own);
        if (own < MATCH_MIN)
            fail_msg("beat '%s' at %.2f s does not show its %s caption in full where captions go (match %.2f of 1)",
                     id, s->seconds, language, own);
        if (best_other > own - MARGIN_MIN)
            fail_msg("beat '%s' at %.2f s shows its %s caption, but %s fits it almost as well (%.2f against %.2f)",
                     id, s->seconds, language, other, best_other, own);
    }
}

/* Round every letter of the line at its place: the paper a font pixel
 * left, right, above or below an ink pixel. The share of it that is dark. */
static double rim_dark_share(const line_mask *mask, const char *path, int ox, int oy)
{
    static uint8_t ink[HEIGHT][WIDTH];
    memset(ink, 0, sizeof ink);
    for (int i = 0; i < mask->ink_count; i++) {
        int x = mask->samples[i].x + ox, y = mask->samples[i].y + oy;
        if (x >= 0 && x < WIDTH && y >= 0 && y < HEIGHT)
            ink[y][x] = 1;
    }
    test_image image = test_load_png(path);
    assert_non_null(image.rgba);
    int scale = text_caption_scale(HEIGHT), rim = 0, dark = 0;
    const int steps[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
    for (int i = 0; i < mask->ink_count; i++)
        for (int k = 0; k < 4; k++) {
            int x = mask->samples[i].x + ox + steps[k][0] * scale, y = mask->samples[i].y + oy + steps[k][1] * scale;
            if (x < 0 || x >= WIDTH || y < 0 || y >= HEIGHT || ink[y][x])
                continue;
            const uint8_t *p = test_pixel(&image, x, y);
            rim++;
            dark += 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2] < RIM_MAX_LUMA;
        }
    stbi_image_free(image.rgba);
    return rim ? (double)dark / rim : 0;
}

static void every_caption_is_ringed_with_dark(void **state)
{
    make_masks();
    int failures = 0;
    for (int i = 0; i < shot_count; i++) {
        const shot *s = &shots[i];
        const line_mask *mask = &masks[s->language][s->beat];
        if (!mask->ink_count)
            continue;
        uint8_t *white = white_pixels(s->path);
        int x = 0, y = 0;
        line_mask_match_at(mask, white, &x, &y);
        free(white);
        double share = rim_dark_share(mask, s->path, x, y);
        print_message("# %-12s %6.2f s: %.0f %% of the paper round the letters is dark\n", story_beats[s->beat].id,
                      s->seconds, 100 * share);
        failures += share < RIM_MIN_SHARE;
    }
    assert_int_equal(failures, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(each_beat_shows_its_own_caption_in_its_language),
        cmocka_unit_test(every_caption_is_ringed_with_dark),
    };
    return cmocka_run_group_tests(tests, render_shots, remove_shots);
}
