#include "gfx/gfx.h"

#include <stddef.h>
#include <string.h>

#include "config.h"

static GLuint gfx_compile(GLenum stage, const char *source)
{
    /* Every shader targets GLSL 3.30 core; the sources are written so that
     * "#version 300 es" with precision lines (gl.h's web prelude) compiles
     * them too. */
    const char *parts[2] = {GL_SHADER_PRELUDE, source};
    GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 2, parts, 0);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
#if MM_DEV
        char log[1024];
        glGetShaderInfoLog(shader, sizeof log, 0, log);
        MM_LOG("shader compile failed: %s", log);
#endif
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

GLuint gfx_program(const char *vertex_source, const char *fragment_source)
{
    GLuint vs = gfx_compile(GL_VERTEX_SHADER, vertex_source);
    GLuint fs = gfx_compile(GL_FRAGMENT_SHADER, fragment_source);
    if (!vs || !fs)
        return 0;
    GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
#if MM_DEV
        char log[1024];
        glGetProgramInfoLog(program, sizeof log, 0, log);
        MM_LOG("shader link failed: %s", log);
#endif
        glDeleteProgram(program);
        return 0;
    }
    return program;
}

gfx_mesh gfx_mesh_upload(const gfx_vertex *vertices, int vertex_count, const uint32_t *indices,
                         int index_count)
{
    gfx_mesh mesh = {0};
    glGenVertexArrays(1, &mesh.vertex_array);
    glBindVertexArray(mesh.vertex_array);
    glGenBuffers(1, &mesh.vertex_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, mesh.vertex_buffer);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(vertex_count * sizeof *vertices), vertices, GL_STATIC_DRAW);
    glGenBuffers(1, &mesh.index_buffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.index_buffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(index_count * sizeof *indices), indices,
                 GL_STATIC_DRAW);
    /* Attribute locations match the "layout(location = N)" in the shaders. */
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(gfx_vertex), (void *)offsetof(gfx_vertex, position));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(gfx_vertex), (void *)offsetof(gfx_vertex, normal));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(gfx_vertex), (void *)offsetof(gfx_vertex, color));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, sizeof(gfx_vertex), (void *)offsetof(gfx_vertex, uv));
    glBindVertexArray(0);
    mesh.index_count = index_count;
    return mesh;
}

gfx_mesh gfx_mesh_from_geometry(const geometry *g)
{
    return gfx_mesh_upload(g->vertices, g->vertex_count, g->indices, g->index_count);
}

void gfx_mesh_update_vertices(const gfx_mesh *mesh, const gfx_vertex *vertices, int vertex_count)
{
    glBindBuffer(GL_ARRAY_BUFFER, mesh->vertex_buffer);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(vertex_count * sizeof *vertices), vertices, GL_DYNAMIC_DRAW);
}

void gfx_mesh_draw(const gfx_mesh *mesh)
{
    glBindVertexArray(mesh->vertex_array);
    glDrawElements(GL_TRIANGLES, mesh->index_count, GL_UNSIGNED_INT, 0);
}

void gfx_mesh_draw_runs(const gfx_mesh *mesh, const int *firsts, const int *index_counts, int count)
{
    enum { GFX_RUNS_AT_ONCE = 64 };
    const void *offsets[GFX_RUNS_AT_ONCE];
    glBindVertexArray(mesh->vertex_array);
    for (int done = 0; done < count; done += GFX_RUNS_AT_ONCE) {
        int n = count - done < GFX_RUNS_AT_ONCE ? count - done : GFX_RUNS_AT_ONCE;
        for (int r = 0; r < n; r++)
            offsets[r] = (const void *)(sizeof(uint32_t) * (size_t)firsts[done + r]);
#ifdef __EMSCRIPTEN__
        /* WebGL2 (OpenGL ES 3.0) has no multi-draw: one draw per run. */
        for (int r = 0; r < n; r++)
            glDrawElements(GL_TRIANGLES, index_counts[done + r], GL_UNSIGNED_INT, offsets[r]);
#else
        glMultiDrawElements(GL_TRIANGLES, index_counts + done, GL_UNSIGNED_INT, offsets, n);
#endif
    }
}

void gfx_mesh_free(gfx_mesh *mesh)
{
    glDeleteBuffers(1, &mesh->vertex_buffer);
    glDeleteBuffers(1, &mesh->index_buffer);
    glDeleteVertexArrays(1, &mesh->vertex_array);
    *mesh = (gfx_mesh){0};
}

gfx_viewport gfx_letterbox(int framebuffer_width, int framebuffer_height)
{
    gfx_viewport v = {0, 0, framebuffer_width, framebuffer_height};
    /* Compare cross products in integers so exact 16:9 sizes get no bar. */
    long wide = (long)framebuffer_width * MM_ASPECT_H, tall = (long)framebuffer_height * MM_ASPECT_W;
    if (wide > tall) {
        v.width = (int)(tall / MM_ASPECT_H);
        v.x = (framebuffer_width - v.width) / 2;
    } else if (tall > wide) {
        v.height = (int)(wide / MM_ASPECT_W);
        v.y = (framebuffer_height - v.height) / 2;
    }
    return v;
}

static GLuint gfx_texture_begin(GLenum kind)
{
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(kind, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    return texture;
}

/* The next mipmap level, in place: each axis longer than one texel is
 * halved in turn (x, then y, then z), every texel becoming the rounded
 * mean (a + b + 1) / 2 of the pair it replaces; a texel written never lies
 * past the first of its pair, so nothing is overwritten before it is read.
 * That is what llvmpipe's glGenerateMipmap gives, bit for bit (gfx_test);
 * it is made here because that call first compiles a blit program for
 * each kind of texture, 0.1-0.2 s of the precalc. Halves size[] too. */
static void gfx_mipmap_halve(uint8_t *rgba, int *size)
{
    size_t bytes = (size_t)size[0] * (size_t)size[1] * (size_t)size[2] * 4, row = 4;
    for (int axis = 0; axis < 3; axis++) {
        if (size[axis] > 1) {
            const uint8_t *in = rgba;
            uint8_t *out = rgba;
            for (size_t pair = bytes / (2 * row); pair--; in += row)
                for (size_t i = row; i--; in++)
                    *out++ = (uint8_t)((in[0] + in[row] + 1) >> 1);
            size[axis] /= 2;
            bytes /= 2;
        }
        row *= (size_t)size[axis];
    }
}

GLuint gfx_texture_3d(int width, int height, int depth, uint8_t *rgba)
{
    GLuint texture = gfx_texture_begin(GL_TEXTURE_3D);
    /* Each sample from the one nearest level: trilinear filtering between
     * two 3-D levels reads 16 texels, and on llvmpipe the terrain's two
     * samples a pixel cost a frame about 4 ms more. The textures tint
     * gently, so the step between levels does not show (stills >= 54 dB
     * against trilinear). */
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);
    int size[3] = {width, height, depth};
    for (int level = 0;; level++) {
        glTexImage3D(GL_TEXTURE_3D, level, GL_RGBA8, size[0], size[1], size[2], 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        if (size[0] * size[1] * size[2] == 1)
            return texture;
        gfx_mipmap_halve(rgba, size);
    }
}

GLuint gfx_texture_2d_r8_nearest(int width, int height, const uint8_t *texels)
{
    GLuint texture = gfx_texture_begin(GL_TEXTURE_2D);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return texture;
}

void gfx_textures_free(int count, const GLuint *textures)
{
    glDeleteTextures(count, textures);
}

bool gfx_target_create(gfx_target *target, int width, int height)
{
    *target = (gfx_target){.width = width, .height = height};
    glGenFramebuffers(1, &target->framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, target->framebuffer);
    glGenRenderbuffers(1, &target->color);
    glBindRenderbuffer(GL_RENDERBUFFER, target->color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, target->color);
    glGenRenderbuffers(1, &target->depth);
    glBindRenderbuffer(GL_RENDERBUFFER, target->depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, target->depth);
    return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

void gfx_target_read(const gfx_target *target, uint8_t *rgba)
{
    glBindFramebuffer(GL_FRAMEBUFFER, target->framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    /* One read (each read waits for the GPU), then the rows are swapped:
     * GL's run bottom-up, every image file format's top-down. */
    size_t row_bytes = (size_t)target->width * 4;
    glReadPixels(0, 0, target->width, target->height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    for (int y = 0; y < target->height / 2; y++) {
        uint8_t *top = rgba + (size_t)y * row_bytes, *bottom = rgba + (size_t)(target->height - 1 - y) * row_bytes;
        for (size_t i = 0; i < row_bytes; i++) {
            uint8_t swap = top[i];
            top[i] = bottom[i];
            bottom[i] = swap;
        }
    }
    /* Blending leaves partial alpha in the framebuffer where text and
     * particles were drawn; a frame of the film is opaque everywhere. */
    for (size_t i = 3; i < row_bytes * (size_t)target->height; i += 4)
        rgba[i] = 255;
}

#if MM_DEV
void gfx_readback_create(gfx_readback *readback, int width, int height)
{
    *readback = (gfx_readback){.width = width, .height = height};
    glGenBuffers(GFX_READBACK_RING, readback->buffers);
    for (int i = 0; i < GFX_READBACK_RING; i++) {
        glBindBuffer(GL_PIXEL_PACK_BUFFER, readback->buffers[i]);
        glBufferData(GL_PIXEL_PACK_BUFFER, (GLsizeiptr)width * height * 4, 0, GL_STREAM_READ);
    }
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

void gfx_readback_start(gfx_readback *readback, const gfx_target *target)
{
    glBindFramebuffer(GL_FRAMEBUFFER, target->framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, readback->buffers[readback->started++ % GFX_READBACK_RING]);
    glReadPixels(0, 0, readback->width, readback->height, GL_RGBA, GL_UNSIGNED_BYTE, 0);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

void gfx_readback_collect(gfx_readback *readback, uint8_t *rgb0)
{
    size_t row_bytes = (size_t)readback->width * 4;
    glBindBuffer(GL_PIXEL_PACK_BUFFER, readback->buffers[readback->collected++ % GFX_READBACK_RING]);
    const uint8_t *rows = glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, (GLsizeiptr)(row_bytes * readback->height),
                                           GL_MAP_READ_BIT);
    /* GL's rows run bottom-up, every video format's top-down. */
    for (int y = 0; y < readback->height; y++)
        memcpy(rgb0 + (size_t)y * row_bytes, rows + (size_t)(readback->height - 1 - y) * row_bytes, row_bytes);
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

void gfx_readback_free(gfx_readback *readback)
{
    glDeleteBuffers(GFX_READBACK_RING, readback->buffers);
}
#endif

void gfx_target_free(gfx_target *target)
{
    glDeleteRenderbuffers(1, &target->color);
    glDeleteRenderbuffers(1, &target->depth);
    glDeleteFramebuffers(1, &target->framebuffer);
    *target = (gfx_target){0};
}
