/* gfx.h — thin helpers over OpenGL 3.3 core: programs, meshes, targets.
 *
 *     GLuint program = gfx_program(shader_sky_vs, shader_sky_fs);  // 0 = failed
 *     gfx_mesh mesh = gfx_mesh_upload(vertices, vertex_count, indices, index_count);
 *     gfx_mesh_draw(&mesh);
 *
 * Vertices are gfx_vertex (position, normal, colour; gfx/geometry.h) for
 * every mesh, which keeps one vertex layout and one upload path for the
 * whole intro. Shader
 * sources carry no #version line: gfx_program prepends the desktop one, and
 * the test suite validates the same sources as GLSL ES 3.00.
 */
#ifndef MM_GFX_H
#define MM_GFX_H

#include <stdbool.h>
#include <stdint.h>

#include "gfx/geometry.h"
#include "gfx/gl.h"

typedef struct gfx_mesh {
    GLuint vertex_array, vertex_buffer, index_buffer;
    int index_count;
} gfx_mesh;

/* Compiles and links; returns 0 (and logs the driver's message in the dev
 * build) when either stage fails. */
GLuint gfx_program(const char *vertex_source, const char *fragment_source);

gfx_mesh gfx_mesh_upload(const gfx_vertex *vertices, int vertex_count, const uint32_t *indices,
                         int index_count);
/* Uploads a CPU geometry (see geometry.h). */
gfx_mesh gfx_mesh_from_geometry(const geometry *g);
/* Replaces the vertices of a mesh made from the same number of vertices:
 * the per-frame path for simulated meshes such as the flag. */
void gfx_mesh_update_vertices(const gfx_mesh *mesh, const gfx_vertex *vertices, int vertex_count);
void gfx_mesh_draw(const gfx_mesh *mesh);
/* Draws `count` runs of the mesh's indices in one call: run r is
 * index_counts[r] indices from index firsts[r]. */
void gfx_mesh_draw_runs(const gfx_mesh *mesh, const int *firsts, const int *index_counts, int count);
void gfx_mesh_free(gfx_mesh *mesh);

/* The picture keeps MM_ASPECT_W:MM_ASPECT_H inside any framebuffer: the
 * largest centred rectangle of that shape, the rest black bars. */
typedef struct gfx_viewport {
    int x, y, width, height;
} gfx_viewport;
gfx_viewport gfx_letterbox(int framebuffer_width, int framebuffer_height);

/* A texture from caller-owned RGBA8 texels (x fastest), whose sides are
 * powers of two. Mipmapped (the levels are made on the CPU, over the
 * texels: they are left holding the smaller levels), trilinear and
 * repeating: every generated texture tiles. A 2-D one is made as depth 1
 * (see lit.fs.glsl's u_surface). */
GLuint gfx_texture_3d(int width, int height, int depth, uint8_t *rgba);
/* One 8-bit channel, nearest filtering, no mipmaps: crisp bitmap glyphs at
 * any integer scale. */
GLuint gfx_texture_2d_r8_nearest(int width, int height, const uint8_t *texels);
void gfx_textures_free(int count, const GLuint *textures);

/* An offscreen colour + depth framebuffer for stills and capture. */
typedef struct gfx_target {
    GLuint framebuffer, color, depth;
    int width, height;
} gfx_target;
bool gfx_target_create(gfx_target *target, int width, int height);
/* Reads the target as top-down RGBA rows (width * height * 4 bytes),
 * alpha 255 everywhere: a film frame is opaque. */
void gfx_target_read(const gfx_target *target, uint8_t *rgba);
void gfx_target_free(gfx_target *target);

#if MM_DEV
/* Reading a target back without waiting for it (capture, dev build only):
 * a read started after frame k is drawn lands in one of a ring of
 * pixel-pack buffers and is collected after frame k+1 has been drawn, so
 * the renderer finishes frame k while the next frame's commands are made
 * (where glReadPixels into a buffer returns at once: a GPU; llvmpipe
 * finishes the frame first).
 *
 *     gfx_readback_create(&r, target.width, target.height);
 *     draw 0; gfx_readback_start(&r, &target);
 *     draw 1; gfx_readback_start(&r, &target); gfx_readback_collect(&r, rgba);  // frame 0
 *     ...     gfx_readback_collect(&r, rgba);                                   // the last
 *     gfx_readback_free(&r);
 */
#define GFX_READBACK_RING 2
typedef struct gfx_readback {
    GLuint buffers[GFX_READBACK_RING];
    int width, height;
    unsigned started, collected;
} gfx_readback;
void gfx_readback_create(gfx_readback *readback, int width, int height);
/* Starts reading the target; at most GFX_READBACK_RING reads may be
 * waiting to be collected. */
void gfx_readback_start(gfx_readback *readback, const gfx_target *target);
/* The oldest read not yet collected, as top-down rows of 4 bytes a pixel:
 * red, green, blue and a byte to ignore (alpha as blending left it, which
 * ffmpeg's rgb0 reads as padding). Waits for it if it has not landed. */
void gfx_readback_collect(gfx_readback *readback, uint8_t *rgb0);
void gfx_readback_free(gfx_readback *readback);
#endif

#endif
