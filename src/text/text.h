/* text.h — draws lines of the bitmap font with OpenGL (SPEC 3.5).
 *
 *     text_renderer text;
 *     text_init(&text);                         // uploads the glyph atlas
 *     text_draw(&text, "CHALET: MISSING MESH", 320, 300, 3,
 *               FONT_ALIGN_CENTER_X, (float[4]){1, 1, 1, 0.8f}, 640, 360);
 *
 * Positions are viewport pixels with y down, the scale is font pixels per
 * glyph pixel (integers keep glyphs crisp), alignment and measuring are
 * font.h's. Text blends over what is drawn: call it last.
 */
#ifndef MM_TEXT_H
#define MM_TEXT_H

#include <stdbool.h>

#include "gfx/gl.h"
#include "text/font.h"

/* Glyphs drawn by one text_draw call at most; longer text is cut. */
#define TEXT_MAX_GLYPHS 256

typedef struct text_renderer {
    GLuint program, atlas, vertex_array, vertex_buffer;
} text_renderer;

bool text_init(text_renderer *text);
void text_free(text_renderer *text);

void text_draw(const text_renderer *text, const char *utf8, float x, float y, float scale, int align_flags,
               const float rgba[4], int viewport_width, int viewport_height);

/* The integer scale at which captions read well on a viewport this high. */
int text_caption_scale(int viewport_height);

#endif
