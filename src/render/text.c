#include "render/text.h"

#include "shaders.h"

/* One quad is two triangles of (x, y, u, v) vertices. */
#define TEXT_FLOATS_PER_GLYPH (6 * 4)
/* Caption glyphs are about 1/20 of the picture height, rounded to whole
 * font pixels: scale 2 at 360 lines, 3 at 720, 5 at 1080. */
#define TEXT_CAPTION_LINES_PER_SCALE 240

bool text_init(text_renderer *text)
{
    static uint8_t atlas[FONT_ATLAS_W * FONT_ATLAS_H];
    font_build_atlas(atlas, 0, 0);
    text->atlas = gfx_texture_2d_r8_nearest(FONT_ATLAS_W, FONT_ATLAS_H, atlas);
    text->program = gfx_program(shader_text_vs, shader_text_fs);
    glGenVertexArrays(1, &text->vertex_array);
    glBindVertexArray(text->vertex_array);
    glGenBuffers(1, &text->vertex_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, text->vertex_buffer);
    glBufferData(GL_ARRAY_BUFFER, TEXT_MAX_GLYPHS * TEXT_FLOATS_PER_GLYPH * sizeof(float), 0, GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 4 * sizeof(float), 0);
    glBindVertexArray(0);
    text->atlas_unit = glGetUniformLocation(text->program, "u_atlas");
    text->viewport = glGetUniformLocation(text->program, "u_viewport");
    text->color = glGetUniformLocation(text->program, "u_color");
    return text->program != 0;
}

void text_free(text_renderer *text)
{
    glDeleteProgram(text->program);
    glDeleteTextures(1, &text->atlas);
    glDeleteBuffers(1, &text->vertex_buffer);
    glDeleteVertexArrays(1, &text->vertex_array);
}

void text_draw(const text_renderer *text, const char *utf8, float x, float y, float scale, int align_flags,
               const float rgba[4], gfx_viewport view)
{
    static font_quad quads[TEXT_MAX_GLYPHS];
    static float vertices[TEXT_MAX_GLYPHS * TEXT_FLOATS_PER_GLYPH];
    int count = font_layout(utf8, x, y, scale, align_flags, quads, TEXT_MAX_GLYPHS);
    if (count > TEXT_MAX_GLYPHS)
        count = TEXT_MAX_GLYPHS;
    float *v = vertices;
    for (int i = 0; i < count; i++) {
        const font_quad *q = &quads[i];
        const float corners[6][4] = {
            {q->x0, q->y0, q->u0, q->v0}, {q->x1, q->y0, q->u1, q->v0}, {q->x1, q->y1, q->u1, q->v1},
            {q->x0, q->y0, q->u0, q->v0}, {q->x1, q->y1, q->u1, q->v1}, {q->x0, q->y1, q->u0, q->v1},
        };
        for (int c = 0; c < 6; c++)
            for (int k = 0; k < 4; k++)
                *v++ = corners[c][k];
    }
    glViewport(view.x, view.y, view.width, view.height);
    glBindVertexArray(text->vertex_array);
    glBindBuffer(GL_ARRAY_BUFFER, text->vertex_buffer);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)((v - vertices) * sizeof(float)), vertices, GL_STREAM_DRAW);
    glUseProgram(text->program);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, text->atlas);
    glUniform1i(text->atlas_unit, 0);
    glUniform2f(text->viewport, (float)view.width, (float)view.height);
    glUniform4f(text->color, rgba[0], rgba[1], rgba[2], rgba[3]);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDrawArrays(GL_TRIANGLES, 0, count * 6);
    glDisable(GL_BLEND);
}

void text_draw_ringed(const text_renderer *text, const char *utf8, float x, float y, float scale, int align_flags,
                      const float ink[4], const float ring[4], float width, gfx_viewport view)
{
    for (int i = 0; i < 9; i++)
        text_draw(text, utf8, x + width * (float)(i % 3 - 1), y + width * (float)(i / 3 - 1), scale, align_flags, ring,
                  view);
    text_draw(text, utf8, x, y, scale, align_flags, ink, view);
}

int text_caption_scale(int viewport_height)
{
    int scale = (viewport_height + TEXT_CAPTION_LINES_PER_SCALE / 2) / TEXT_CAPTION_LINES_PER_SCALE;
    return scale > 0 ? scale : 1;
}
