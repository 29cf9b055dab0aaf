/* Draws text through OpenGL on the headless context and reads it back:
 * every glyph the font has must come out pixel for pixel as its bitmap,
 * at an integer scale, where the layout says. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>

#include "gfx/gfx.h"
#include "sys/headless/offscreen.h"
#include "render/text.h"

#define SCALE 3

static text_renderer text;

static int setup(void **state)
{
    if (!offscreen_open() || !gl_load(offscreen_gl_proc) || !text_init(&text))
        return -1;
    return 0;
}

static int teardown(void **state)
{
    text_free(&text);
    offscreen_close();
    return 0;
}

static size_t utf8_encode(uint32_t cp, char *out)
{
    if (cp < 0x80) {
        out[0] = (char)cp;
        return 1;
    }
    if (cp < 0x800) {
        out[0] = (char)(0xC0 | (cp >> 6));
        out[1] = (char)(0x80 | (cp & 0x3F));
        return 2;
    }
    out[0] = (char)(0xE0 | (cp >> 12));
    out[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
    out[2] = (char)(0x80 | (cp & 0x3F));
    return 3;
}

/* Renders utf8 white on black into a fresh target and returns RGBA rows. */
static uint8_t *render(const char *utf8, float x, float y, int align, int width, int height)
{
    gfx_target target;
    assert_true(gfx_target_create(&target, width, height));
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const float white[4] = {1, 1, 1, 1};
    text_draw(&text, utf8, x, y, SCALE, align, white, (gfx_viewport){0, 0, width, height});
    uint8_t *pixels = malloc((size_t)width * height * 4);
    gfx_target_read(&target, pixels);
    gfx_target_free(&target);
    return pixels;
}

static void every_glyph_renders_as_its_bitmap(void **state)
{
    /* Every character the font has, found by asking it, in one line. */
    static char line[1024];
    static int glyphs[FONT_GLYPH_COUNT];
    size_t length = 0;
    int count = 0;
    for (uint32_t cp = 0x20; cp < 0x3000 && count < FONT_GLYPH_COUNT; cp++) {
        int glyph = font_glyph_index(cp);
        if (glyph < 0)
            continue;
        glyphs[count++] = glyph;
        length += utf8_encode(cp, line + length);
    }
    line[length] = 0;
    assert_int_equal(count, FONT_GLYPH_COUNT);

    int width = count * FONT_CELL_W * SCALE, height = FONT_CELL_H * SCALE;
    uint8_t *pixels = render(line, 0, 0, FONT_ALIGN_LEFT, width, height);
    for (int i = 0; i < count; i++)
        for (int y = 0; y < height; y++)
            for (int x = 0; x < FONT_CELL_W * SCALE; x++) {
                int screen_x = i * FONT_CELL_W * SCALE + x;
                int lit = pixels[((size_t)y * width + screen_x) * 4] > 127;
                int ink = font_glyph_pixel(glyphs[i], x / SCALE, y / SCALE);
                if (lit != ink)
                    print_error("glyph %d pixel (%d, %d): drawn %d, bitmap %d\n", i, x / SCALE, y / SCALE, lit, ink);
                assert_int_equal(lit, ink);
            }
    free(pixels);
}

static void centred_text_is_centred_in_pixels(void **state)
{
    const int width = 301, height = 121;
    uint8_t *pixels = render("H", width / 2.0f, height / 2.0f, FONT_ALIGN_CENTER_X | FONT_ALIGN_CENTER_Y, width,
                             height);
    /* The ink box of H covers its whole 5-pixel-wide ink cell, so its left
     * and right margins must match; the cell (12 rows) is centred too. */
    int min_x = width, max_x = -1;
    for (int y = 0; y < height; y++)
        for (int x = 0; x < width; x++)
            if (pixels[((size_t)y * width + x) * 4] > 127) {
                min_x = x < min_x ? x : min_x;
                max_x = x > max_x ? x : max_x;
            }
    assert_int_equal(max_x - min_x + 1, FONT_INK_W * SCALE);
    int left_margin = min_x, right_margin = width - 1 - max_x;
    assert_true(abs(left_margin - right_margin) <= 1);
    free(pixels);
}

static void caption_scale_grows_with_the_screen(void **state)
{
    assert_true(text_caption_scale(360) >= 2);
    assert_true(text_caption_scale(1080) > text_caption_scale(720));
    assert_true(text_caption_scale(720) > text_caption_scale(360));
    /* A caption of 40 characters fits every 16:9 width at its scale. */
    const int heights[] = {360, 480, 720, 1080, 1440, 2160};
    for (size_t i = 0; i < sizeof heights / sizeof heights[0]; i++) {
        int w = heights[i] * 16 / 9;
        assert_true(40 * FONT_CELL_W * text_caption_scale(heights[i]) <= w);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_glyph_renders_as_its_bitmap),
        cmocka_unit_test(centred_text_is_centred_in_pixels),
        cmocka_unit_test(caption_scale_grows_with_the_screen),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
