/* text.h — draws lines of the bitmap font on the screen (SPEC 3.5).
 *
 * The renderer's own text pass: render.h's render_screen_text calls it
 * with the renderer's text_renderer; the font's layout is text/font.h's.
 *
 *     text_renderer text;
 *     text_init(&text);                         // uploads the glyph atlas
 *     text_draw(&text, "CHALET: MISSING MESH", 320, 300, 3,
 *               FONT_ALIGN_CENTER_X, (float[4]){1, 1, 1, 0.8f}, (gfx_viewport){0, 0, 640, 360});
 *
 * Positions are pixels of the viewport with y down, the scale is font
 * pixels per glyph pixel (integers keep glyphs crisp), alignment and
 * measuring are font.h's. Text blends over what is drawn: call it last.
 */
#ifndef MM_RENDER_TEXT_H
#define MM_RENDER_TEXT_H

#include <stdbool.h>

#include "gfx/gfx.h"
#include "text/font.h"

/* Glyphs drawn by one text_draw call at most; longer text is cut. */
#define TEXT_MAX_GLYPHS 256

typedef struct text_renderer {
    GLuint program, atlas, vertex_array, vertex_buffer;
    GLint atlas_unit, viewport, color;      /* uniform locations */
} text_renderer;

bool text_init(text_renderer *text);
void text_free(text_renderer *text);

void text_draw(const text_renderer *text, const char *utf8, float x, float y, float scale, int align_flags,
               const float rgba[4], gfx_viewport view);

/* The same in ink over a ring of another colour `width` pixels wide all
 * round every letter: dark round white keeps a caption legible on bright
 * snow as well as on a dark sky. */
void text_draw_ringed(const text_renderer *text, const char *utf8, float x, float y, float scale, int align_flags,
                      const float ink[4], const float ring[4], float width, gfx_viewport view);

/* The integer scale at which captions read well on a viewport this high. */
int text_caption_scale(int viewport_height);

#endif
