/* font.c — see font.h. Runtime code of the 64 KiB intro: kept small, no
 * allocation, no state. */
#include "text/font.h"

#include <stddef.h>

#include "config.h"

#define FONT_DATA_IMPLEMENTATION
#include "font_data.h"

_Static_assert(FONT_DATA_CELL_W == FONT_CELL_W && FONT_DATA_CELL_H == FONT_CELL_H &&
                   FONT_DATA_INK_W == FONT_INK_W,
               "tools/font2c and font.h disagree about the glyph cell");

/* ---------------------------------------------------------------- glyphs */

int font_glyph_index(uint32_t codepoint)
{
    /* Codepoints are stored as steps from one sorted glyph to the next. */
    uint32_t glyph_codepoint = 0;
    for (int glyph = 0; glyph < FONT_GLYPH_COUNT; glyph++) {
        glyph_codepoint += font_data_codepoint_steps[glyph];
        if (glyph_codepoint == codepoint)
            return glyph;
    }
    return -1;
}

int font_glyph_pixel(int glyph, int x, int y)
{
    if ((unsigned)glyph >= FONT_GLYPH_COUNT || (unsigned)x >= FONT_CELL_W || (unsigned)y >= FONT_CELL_H)
        return 0;
    return font_data_rows[glyph * FONT_CELL_H + y] >> x & 1;
}

/* ---------------------------------------------------------------- UTF-8 */

const char *font_utf8_next(const char *s, uint32_t *codepoint)
{
    const unsigned char *bytes = (const unsigned char *)s;
    uint32_t value = bytes[0];
    /* The release's texts are ASCII (the build's font2c --release-check
     * makes sure) and so are its glyphs: a byte is a character. */
    if (value < 0x80 || !MM_DEV) {
        *codepoint = value;
        return value ? s + 1 : s;
    }
    /* 110xxxxx starts 1 continuation byte, 1110xxxx starts 2; a stray
     * continuation byte (10xxxxxx) or a 4-byte lead is malformed here. */
    int continuation = value >= 0xE0 ? 2 : 1;
    *codepoint = FONT_INVALID_CODEPOINT;
    if (value < 0xC0 || value >= 0xF0)
        return s + 1;
    value &= 0x3Fu >> continuation;
    for (int i = 1; i <= continuation; i++) {
        if ((bytes[i] & 0xC0) != 0x80)
            return s + 1;
        value = value << 6 | (bytes[i] & 0x3Fu);
    }
    uint32_t smallest = continuation == 2 ? 0x800 : 0x80; /* shorter form exists: overlong */
    if (value < smallest || (value >= 0xD800 && value <= 0xDFFF))
        return s + 1;
    *codepoint = value;
    return s + 1 + continuation;
}

/* ---------------------------------------------------------------- layout */

/* Counts the characters up to the end of the line; returns where it ends
 * (at its '\n' or the string's terminating NUL). */
static const char *font_line_end(const char *s, int *characters)
{
    uint32_t codepoint;
    *characters = 0;
    while (*s && *s != '\n') {
        s = font_utf8_next(s, &codepoint);
        ++*characters;
    }
    return s;
}

static float font_line_width(int characters)
{
    return characters ? (float)(characters * FONT_CELL_W - FONT_GAP) : 0.0f;
}

void font_measure(const char *utf8, float scale, float *width, float *height)
{
    int lines = 1, characters;
    float widest = 0;
    for (const char *s = font_line_end(utf8, &characters);; s = font_line_end(s + 1, &characters)) {
        float line_width = font_line_width(characters);
        if (line_width > widest)
            widest = line_width;
        if (!*s)
            break;
        lines++;
    }
    *width = widest * scale;
    *height = (float)(lines * FONT_LINE_ADVANCE - FONT_LINE_GAP) * scale;
}

int font_layout(const char *utf8, float x, float y, float scale, int align_flags, font_quad *out,
                int max_quads)
{
    float width, height;
    font_measure(utf8, scale, &width, &height);
    float top = align_flags & FONT_ALIGN_CENTER_Y ? y - height * 0.5f : y;
    int visible = 0, characters;
    const char *s = utf8;
    for (int line = 0;; line++) {
        const char *end = font_line_end(s, &characters);
        float left = x;
        if (align_flags & FONT_ALIGN_CENTER_X)
            left -= font_line_width(characters) * scale * 0.5f;
        float y0 = top + (float)(line * FONT_LINE_ADVANCE) * scale;
        /* Each position is computed from its column rather than summed, so
         * that no rounding error accumulates along a line. */
        for (int column = 0; s < end; column++) {
            uint32_t codepoint;
            s = font_utf8_next(s, &codepoint);
            int glyph = font_glyph_index(codepoint);
            if (glyph < 0 || codepoint == ' ')
                continue;
            if (visible < max_quads) {
                font_quad *quad = &out[visible];
                quad->x0 = left + (float)(column * FONT_CELL_W) * scale;
                quad->x1 = quad->x0 + (float)FONT_INK_W * scale;
                quad->y0 = y0;
                quad->y1 = y0 + (float)FONT_CELL_H * scale;
                quad->u0 = (float)(glyph * FONT_CELL_W) / (float)FONT_ATLAS_W;
                quad->u1 = (float)(glyph * FONT_CELL_W + FONT_INK_W) / (float)FONT_ATLAS_W;
                quad->v0 = 0.0f;
                quad->v1 = 1.0f;
                quad->glyph = glyph;
            }
            visible++;
        }
        if (!*s)
            break;
        s++; /* the '\n' */
    }
    return visible;
}

/* ---------------------------------------------------------------- atlas */

void font_build_atlas(uint8_t *out, int *width, int *height)
{
    if (width)
        *width = FONT_ATLAS_W;
    if (height)
        *height = FONT_ATLAS_H;
    if (!out)
        return;
    for (int y = 0; y < FONT_ATLAS_H; y++)
        for (int x = 0; x < FONT_ATLAS_W; x++)
            out[y * FONT_ATLAS_W + x] =
                (uint8_t)(font_glyph_pixel(x / FONT_CELL_W, x % FONT_CELL_W, y) * 255);
}
