/* render.h — the renderer every scene object draws through.
 *
 * One frame is: render_begin (camera, sun, fog), a shadow pass in which the
 * objects that cast shadows draw themselves into the sun's depth map, then
 * the colour pass into the scene target (objects; the sky behind the opaque
 * ones once they are in the depth buffer; transparent ones last), then
 * render_end, which adds the bloom and puts the picture into the
 * framebuffer bound at render_begin (a frame without the sun in view has
 * nothing to bloom: its colour pass draws there directly), then the 2-D
 * layer (text on the screen, fills, the precalc bar). Nothing
 * outside gfx/ and render/ touches GL: objects call render_mesh /
 * render_points / render_glyphs / render_text, so the same draw function
 * serves both passes, and the frame composes its screens with the 2-D
 * calls. Meshes the simulation moves are rewritten (gfx_mesh_update_vertices)
 * once per frame, before render_begin.
 *
 *     render_begin(&frame);
 *     render_shadow_pass();     models_draw(world, n, &view, &owner);  // casters
 *     render_color_pass();      models_draw(world, n, &view, &owner);
 *     render_end();
 *     render_screen_text("CAPTION", x, y, 3, FONT_ALIGN_CENTER_X, white, viewport);
 *
 * All state is one static struct (sokol habit); render_init makes the
 * programs (their uniform locations looked up once), the shadow map, the
 * scene target (sized at the first frame) and the screen font once, at
 * precalc.
 */
#ifndef MM_RENDER_H
#define MM_RENDER_H

#include <stdbool.h>

#include "core/mathlib.h"
#include "gfx/gfx.h"
#include "render/text.h"

/* Side of the square sun depth map, and the ground it covers: 7.8 cm
 * texels. Only the objects cast into it (the terrain's shadow is baked,
 * render_terrain_shadow), and past 50 m or so their shadows are smaller
 * than a pixel; clearing and filling the 2048-texel map of 160 m that the
 * terrain needed cost llvmpipe 3-4 ms a frame more for the same picture. */
#define RENDER_SHADOW_MAP_SIZE 1024
#define RENDER_SHADOW_EXTENT_M 80.0f
#define RENDER_MAX_POINTS 16384

typedef enum render_pass {
    RENDER_PASS_SHADOW,
    RENDER_PASS_COLOR,
} render_pass;

typedef struct render_material {
    float tint[4];              /* multiplies the vertex colour */
    bool transparent;           /* blends by alpha, writes no depth, casts no shadow */
    bool unlit;                 /* emissive: ignores sun, sky and shadow */
    bool double_sided;          /* no back-face culling (leaves, cloth, ice) */
    bool no_shadow;             /* does not cast a shadow */
    GLuint detail_texture;      /* 3-D, sampled at world position; 0 = none */
    float detail_per_m;
    float detail_amount;        /* 0..1 */
    /* Terrain: rock shows on slopes and snow on the flats, and the texture
     * is sampled at two scales so its repeat never shows on a mountain. */
    bool detail_terrain;
    vec3 detail_offset;         /* moves the texture (animated surfaces) */
    GLuint surface_texture;     /* 2-D (a 3-D one of depth 1), through the vertex uv; 0 = none */
} render_material;

typedef struct render_frame {
    vec3 eye, target;
    float fov_y;                /* radians */
    vec3 sun_direction;         /* towards the sun */
    vec3 sun_color;             /* its light on a surface facing it (linear, may exceed 1) */
    vec3 zenith, horizon;       /* sky colours; the horizon is also the fog */
    float fog_density;          /* per metre */
    vec3 grade;                 /* colour grade: a gain per channel, 1 = none */
    bool sky;                   /* false: clear to the horizon colour instead */
    gfx_viewport viewport;      /* where the picture goes in the framebuffer */
} render_frame;

bool render_init(void);
void render_free(void);

void render_begin(const render_frame *frame);
void render_shadow_pass(void);
void render_color_pass(void);
void render_end(void);

/* The terrain's own shadow (terrain_bake_shadow's heights: a square of
 * samples x samples over size_m, centred on the world's origin), called
 * in the shadow pass in place of drawing the terrain into the map: every
 * lit surface of the frame is dark below those heights, as far as the
 * terrain reaches, and the map keeps the other casters. A frame without
 * the call has no terrain shadow. Null heights keep the last ones (they
 * change only with the sun). */
void render_terrain_shadow(const float *heights, int samples, float size_m);

render_pass render_current_pass(void);
const render_frame *render_current_frame(void);
mat4 render_view_projection(void);

void render_mesh(const gfx_mesh *mesh, const mat4 *model, const render_material *material);
/* Only some runs of the mesh's indices (gfx_mesh_draw_runs): the parts of
 * a large mesh that are in view. */
void render_mesh_runs(const gfx_mesh *mesh, const int *firsts, const int *index_counts, int count, const mat4 *model,
                      const render_material *material);

/* Points: each starts with four floats, xyz position and w = size in
 * metres, `stride` bytes apart; one colour; drawn in the colour pass only,
 * blended, no depth writes (the snow). */
void render_points(const void *points, int stride, int count, const float rgba[4]);

/* Glyphs of the bitmap font standing in the world, each a quad turned
 * about y (the falling ones and zeros, signs). Emissive and alpha-tested;
 * they cast shadows too. */
typedef struct render_glyph {
    vec3 centre;
    float yaw;          /* radians about y; 0 faces +z */
    float height_m;     /* height of the glyph cell */
    int glyph;          /* font glyph index */
} render_glyph;

#define RENDER_MAX_GLYPHS 4096

void render_glyphs(const render_glyph *glyphs, int count, const float rgba[4]);

/* A line of text on a sign: placed by `placement` (model space x right,
 * y up, reading towards +z), centred on the origin, glyph cells height_m
 * high. */
void render_text(const char *utf8, const mat4 *placement, float height_m, const float rgba[4]);

/* ---- the 2-D layer, over whatever is drawn */

/* The whole framebuffer black, depth cleared: where letterbox bars stay. */
void render_clear(int width, int height);
/* A flat colour over the picture's viewport (the blue screen, black). */
void render_fill(gfx_viewport view, float r, float g, float b);
/* A rectangle at pixel x, y of the viewport (y down), w by h pixels,
 * blended over the picture by its alpha (transitions between shots). */
void render_screen_rect(gfx_viewport view, float x, float y, float w, float h, const float rgba[4]);
/* A line of the bitmap font at pixel x, y of the viewport (y down),
 * `scale` screen pixels per font pixel; alignment is font.h's. */
void render_screen_text(const char *utf8, float x, float y, float scale, int align_flags, const float rgba[4],
                        gfx_viewport view);
/* The same ringed with a dark rim `offset` pixels wide, which keeps
 * light text legible on bright snow and sky. */
void render_screen_text_shadowed(const char *utf8, float x, float y, float scale, int align_flags,
                                 const float ink[4], const float shadow[4], float offset, gfx_viewport view);
/* The classic precalc bar, low on a black screen; fraction 0..1. */
void render_progress_bar(float fraction, int width, int height);

#endif
