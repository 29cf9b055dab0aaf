#include "render/render.h"

#include <string.h>

#include "shaders.h"
#include "sys/sys.h"
#include "text/font.h"

#define RENDER_SHADOW_DEPTH_M 600.0f   /* sun-space depth range of the map */
#define RENDER_NEAR_M 0.1f
#define RENDER_FAR_M 6000.0f

/* One glyph quad: two triangles of position + atlas uv. */
#define RENDER_FLOATS_PER_GLYPH (6 * 5)

/* The dev build draws without the bloom where MM_NO_BLOOM=1 is in the
 * environment, and through the bloom's pass in every frame, the sun in
 * view or not, where MM_BLOOM_EVERYWHERE=1 is (the tests compare). */
#if MM_DEV
#define RENDER_NO_BLOOM (sys_getenv("MM_NO_BLOOM") != 0)
#define RENDER_BLOOM_EVERYWHERE (sys_getenv("MM_BLOOM_EVERYWHERE") != 0)
#else
#define RENDER_NO_BLOOM false
#define RENDER_BLOOM_EVERYWHERE false
#endif

/* The sun's disc (sky.fs.glsl: a cosine of 0.9994 from its centre),
 * rounded up: the one light bright enough to bloom. */
#define RENDER_SUN_DISC_RAD 0.04f

typedef struct render_lit_uniforms {
    GLint view_projection, model, shadow_matrix, sun_direction, camera, horizon, tint, fog_density, unlit,
        detail, detail_per_m, detail_amount, detail_offset, surface, shadow_map, grade, sun_color,
        terrain_shadow, terrain_shadow_scale;
} render_lit_uniforms;

/* The lit shader's three programs (lit.fs.glsl): a software rasteriser
 * runs both sides of a branch, so each surface gets the program that has
 * only what it needs. */
typedef enum render_lit_kind {
    RENDER_LIT_PLAIN,           /* vertex colour only: grass, bushes, the plane */
    RENDER_LIT_TEXTURED,        /* the 3-D detail and the 2-D surface texture */
    RENDER_LIT_TERRAIN,         /* rock and snow at two scales, glints */
    RENDER_LIT_KINDS
} render_lit_kind;

static const char *const render_lit_defines[RENDER_LIT_KINDS] = {"", "#define LIT_TEXTURED\n",
                                                                 "#define LIT_TERRAIN\n"};

typedef struct render_sky_uniforms {
    GLint ray_forward, ray_right, ray_up, sun_direction, zenith, horizon, grade, sun_color;
} render_sky_uniforms;

/* What the points and the glyphs share, first in both: the camera, the
 * fog and the colour. */
typedef struct render_fog_uniforms {
    GLint view_projection, camera, horizon, fog_density, color;
} render_fog_uniforms;

typedef struct render_points_uniforms {
    render_fog_uniforms fog;
    GLint pixels_per_metre_at_1m;
} render_points_uniforms;

typedef struct render_glyph_uniforms {
    render_fog_uniforms fog;
    GLint atlas;
} render_glyph_uniforms;

typedef struct render_overlay_uniforms {
    GLint rect, color;
} render_overlay_uniforms;

static struct {
    GLuint lit_programs[RENDER_LIT_KINDS], lit_program /* the one in use */, depth_program, sky_program, points_program, glyph_program, overlay_program, post_program;
    GLuint glyph_vertex_array, glyph_buffer;
    render_lit_uniforms lits[RENDER_LIT_KINDS];
    render_sky_uniforms sky;
    render_points_uniforms points;
    render_glyph_uniforms glyph;
    render_overlay_uniforms overlay;
    GLint depth_view_projection, depth_model;
    text_renderer text;
    GLuint shadow_framebuffer, shadow_texture;
    GLuint terrain_shadow_texture;
    float terrain_shadow_per_m;         /* its texture units per metre; 0: none this frame */
    GLuint scene_framebuffer, scene_color, scene_depth;
    int scene_width, scene_height;
    GLuint empty_vertex_array, points_vertex_array, points_buffer;
    GLuint white_texture_3d;
    render_frame frame;
    render_pass pass;
    bool sky_pending;                   /* the colour pass' sky is still to draw */
    bool bloom;                         /* this frame draws into the scene target and blooms */
    mat4 view_projection, sun_view_projection, shadow_matrix;
    GLint target_framebuffer;
} render;

/* Each uniforms struct is GLint fields in the order of its names below
 * (NUL-separated): one loop looks them all up, once, at precalc. */
#define RENDER_LIT_NAMES                                                                                          \
    "u_view_projection\0u_model\0u_shadow_matrix\0u_sun_direction\0u_camera\0u_horizon\0u_tint\0"              \
    "u_fog_density\0u_unlit\0u_detail\0u_detail_per_m\0u_detail_amount\0u_detail_offset\0u_surface\0"          \
    "u_shadow_map\0u_grade\0u_sun_color\0u_terrain_shadow\0u_terrain_shadow_scale"
#define RENDER_SKY_NAMES "u_ray_forward\0u_ray_right\0u_ray_up\0u_sun_direction\0u_zenith\0u_horizon\0u_grade\0u_sun_color"
#define RENDER_POINTS_NAMES \
    "u_view_projection\0u_camera\0u_horizon\0u_fog_density\0u_color\0u_pixels_per_metre_at_1m"
#define RENDER_GLYPH_NAMES "u_view_projection\0u_camera\0u_horizon\0u_fog_density\0u_color\0u_atlas"
#define RENDER_OVERLAY_NAMES "u_rect\0u_color"

static void render_locate(GLuint program, const char *names, GLint *locations, size_t bytes)
{
    for (size_t i = 0; i < bytes / sizeof(GLint); i++, names += strlen(names) + 1)
        locations[i] = glGetUniformLocation(program, names);
}

#define RENDER_LOCATE(program, names, uniforms) render_locate(program, names, (GLint *)&(uniforms), sizeof(uniforms))

static void render_locations(void)
{
    for (int kind = 0; kind < RENDER_LIT_KINDS; kind++)
        RENDER_LOCATE(render.lit_programs[kind], RENDER_LIT_NAMES, render.lits[kind]);
    RENDER_LOCATE(render.sky_program, RENDER_SKY_NAMES, render.sky);
    RENDER_LOCATE(render.points_program, RENDER_POINTS_NAMES, render.points);
    RENDER_LOCATE(render.glyph_program, RENDER_GLYPH_NAMES, render.glyph);
    RENDER_LOCATE(render.overlay_program, RENDER_OVERLAY_NAMES, render.overlay);
}

/* The lit program of one kind: its define, then the shared source (gfx
 * puts the #version line before both). */
#define RENDER_LIT_SOURCE_BYTES 8192
static GLuint render_lit_program(int kind)
{
    static char source[RENDER_LIT_SOURCE_BYTES];
    size_t define = strlen(render_lit_defines[kind]), body = strlen(shader_lit_fs);
    if (define + body >= sizeof source)
        return 0;
    memcpy(source, render_lit_defines[kind], define);
    memcpy(source + define, shader_lit_fs, body + 1);
    return gfx_program(shader_lit_vs, source);
}

/* A texture for a framebuffer to draw into, left bound: filtered, and
 * clamped at its edges (the bloom must not wrap round the picture). */
static GLuint render_target_texture(GLint min_filter)
{
    GLuint texture;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return texture;
}

static void render_depth_image(int width, int height)
{
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, width, height, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 0);
}

/* A framebuffer drawing into `texture`, left bound. */
static GLuint render_framebuffer(GLenum attachment, GLuint texture)
{
    GLuint framebuffer;
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, texture, 0);
    return framebuffer;
}

/* The terrain's shadow heights into the bound texture: half floats are
 * filtered everywhere (GL 3.3, ES 3.0), to a quarter of a metre at 500 m. */
static void render_terrain_shadow_image(int samples, const float *heights)
{
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R16F, samples, samples, 0, GL_RED, GL_FLOAT, heights);
}

bool render_init(void)
{
    memset(&render, 0, sizeof render);
    bool lit = true;
    for (int kind = 0; kind < RENDER_LIT_KINDS; kind++)
        lit = (render.lit_programs[kind] = render_lit_program(kind)) && lit;
    render.depth_program = gfx_program(shader_depth_vs, shader_depth_fs);
    render.sky_program = gfx_program(shader_sky_vs, shader_sky_fs);
    render.points_program = gfx_program(shader_points_vs, shader_points_fs);
    render.glyph_program = gfx_program(shader_glyph_vs, shader_glyph_fs);
    render.overlay_program = gfx_program(shader_overlay_vs, shader_overlay_fs);
    render.post_program = gfx_program(shader_sky_vs, shader_post_fs);
    if (!lit || !render.depth_program || !render.sky_program || !render.points_program ||
        !render.glyph_program || !render.overlay_program || !render.post_program || !text_init(&render.text))
        return false;
    render_locations();
    render.depth_view_projection = glGetUniformLocation(render.depth_program, "u_view_projection");
    render.depth_model = glGetUniformLocation(render.depth_program, "u_model");

    /* Unused samplers still need a complete texture bound: a white texel. */
    uint8_t white[4] = {255, 255, 255, 255};
    render.white_texture_3d = gfx_texture_3d(1, 1, 1, white);

    render.shadow_texture = render_target_texture(GL_LINEAR);
    render_depth_image(RENDER_SHADOW_MAP_SIZE, RENDER_SHADOW_MAP_SIZE);
    /* Hardware depth comparison: linear filtering then blends the 0/1
     * results of neighbouring texels (soft shadow edges for free). */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    render.shadow_framebuffer = render_framebuffer(GL_DEPTH_ATTACHMENT, render.shadow_texture);
    /* Complete (one texel) until the terrain's shadow comes. */
    static const float no_height = 0;
    render.terrain_shadow_texture = render_target_texture(GL_LINEAR);
    render_terrain_shadow_image(1, &no_height);
    const GLenum none = GL_NONE;
    glDrawBuffers(1, &none);
    glReadBuffer(GL_NONE);
    bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;

    /* The scene target's images are made at the first frame's size
     * (render_scene_target). Its colour is mipmapped: the bloom's blur. */
    render.scene_depth = render_target_texture(GL_LINEAR);
    render.scene_color = render_target_texture(GL_LINEAR_MIPMAP_NEAREST);
    /* Alpha read as 0 has no light beyond white: nothing blooms. */
    if (RENDER_NO_BLOOM)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_A, GL_ZERO);
    render.scene_framebuffer = render_framebuffer(GL_COLOR_ATTACHMENT0, render.scene_color);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, render.scene_depth, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    glGenVertexArrays(1, &render.empty_vertex_array);
    glGenVertexArrays(1, &render.points_vertex_array);
    glBindVertexArray(render.points_vertex_array);
    glGenBuffers(1, &render.points_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, render.points_buffer);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 4 * sizeof(float), 0);
    glGenVertexArrays(1, &render.glyph_vertex_array);
    glBindVertexArray(render.glyph_vertex_array);
    glGenBuffers(1, &render.glyph_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, render.glyph_buffer);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), 0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float), (void *)(3 * sizeof(float)));
    glBindVertexArray(0);
    return complete;
}

void render_free(void)
{
    for (int kind = 0; kind < RENDER_LIT_KINDS; kind++)
        glDeleteProgram(render.lit_programs[kind]);
    glDeleteProgram(render.depth_program);
    glDeleteProgram(render.sky_program);
    glDeleteProgram(render.points_program);
    glDeleteProgram(render.glyph_program);
    glDeleteProgram(render.overlay_program);
    text_free(&render.text);
    glDeleteBuffers(1, &render.glyph_buffer);
    glDeleteVertexArrays(1, &render.glyph_vertex_array);
    glDeleteFramebuffers(1, &render.shadow_framebuffer);
    glDeleteTextures(1, &render.shadow_texture);
    glDeleteTextures(1, &render.terrain_shadow_texture);
    glDeleteProgram(render.post_program);
    glDeleteFramebuffers(1, &render.scene_framebuffer);
    glDeleteTextures(1, &render.scene_color);
    glDeleteTextures(1, &render.scene_depth);
    glDeleteTextures(1, &render.white_texture_3d);
    glDeleteBuffers(1, &render.points_buffer);
    glDeleteVertexArrays(1, &render.points_vertex_array);
    glDeleteVertexArrays(1, &render.empty_vertex_array);
}

render_pass render_current_pass(void)
{
    return render.pass;
}

const render_frame *render_current_frame(void)
{
    return &render.frame;
}

mat4 render_view_projection(void)
{
    return render.pass == RENDER_PASS_SHADOW ? render.sun_view_projection : render.view_projection;
}

/* The sun's orthographic view of a square of ground around the point the
 * camera looks at, snapped to whole shadow-map texels so shadows do not
 * shimmer as the camera moves. */
static void render_setup_sun(const render_frame *f)
{
    vec3 forward = vec3_normalize(vec3_sub(f->target, f->eye));
    vec3 focus = vec3_add(f->eye, vec3_scale(forward, RENDER_SHADOW_EXTENT_M * 0.35f));
    vec3 up = fabsf(f->sun_direction.y) > 0.99f ? vec3_make(0, 0, 1) : vec3_make(0, 1, 0);
    mat4 sun_view = mat4_look_at(vec3_make(0, 0, 0), vec3_scale(f->sun_direction, -1), up);
    vec3 focus_in_sun = mat4_transform_point(&sun_view, focus);
    float texel = RENDER_SHADOW_EXTENT_M / RENDER_SHADOW_MAP_SIZE;
    focus_in_sun.x = floorf(focus_in_sun.x / texel) * texel;
    focus_in_sun.y = floorf(focus_in_sun.y / texel) * texel;
    float half = RENDER_SHADOW_EXTENT_M * 0.5f;
    mat4 projection = mat4_ortho(focus_in_sun.x - half, focus_in_sun.x + half, focus_in_sun.y - half,
                                 focus_in_sun.y + half, -focus_in_sun.z - RENDER_SHADOW_DEPTH_M * 0.5f,
                                 -focus_in_sun.z + RENDER_SHADOW_DEPTH_M * 0.5f);
    render.sun_view_projection = mat4_mul(projection, sun_view);
    /* Clip space -1..1 to texture space 0..1. */
    const mat4 to_texture = {{0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0.5f, 0, 0.5f, 0.5f, 0.5f, 1}};
    render.shadow_matrix = mat4_mul(to_texture, render.sun_view_projection);
}

/* The colour pass draws into the scene target, the size of the picture,
 * and the post pass (post.fs.glsl) blooms it into the picture. The lit
 * and sky shaders grade and tone-map the light as they draw, so what is
 * see-through blends over what is behind it as it looks, and they store
 * how far the light is beyond the curve's white in alpha, which what is
 * see-through leaves alone (render_blend). 8 bits: every GL renders into
 * them (WebGL2 into floats only with EXT_color_buffer_float), and half
 * floats made llvmpipe's colour pass a third slower. */
static void render_scene_target(int width, int height)
{
    if (width == render.scene_width && height == render.scene_height)
        return;
    render.scene_width = width;
    render.scene_height = height;
    glBindTexture(GL_TEXTURE_2D, render.scene_depth);
    render_depth_image(width, height);
    glBindTexture(GL_TEXTURE_2D, render.scene_color);
    glBindFramebuffer(GL_FRAMEBUFFER, render.scene_framebuffer);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0);
}

/* The camera's forward, right and up, unit length. */
static void render_camera_axes(const render_frame *f, vec3 *forward, vec3 *right, vec3 *up)
{
    *forward = vec3_normalize(vec3_sub(f->target, f->eye));
    *right = vec3_normalize(vec3_cross(*forward, vec3_make(0, 1, 0)));
    *up = vec3_cross(*right, *forward);
}

/* Whether any of the sun's disc is in view: it is within its radius of
 * the inner side of all four of the view's side planes. Only the disc is
 * far enough beyond white to bloom visibly (the glints add at most 2
 * levels of 255, measured on the film's stills), so a frame without it
 * draws straight into the picture: the scene target's mipmaps and the
 * post pass cost llvmpipe about 6 ms a frame. */
static bool render_sun_in_view(const render_frame *f)
{
    vec3 forward, right, up;
    render_camera_axes(f, &forward, &right, &up);
    float aspect = (float)f->viewport.width / (float)(f->viewport.height > 0 ? f->viewport.height : 1);
    float tan_y = tanf(f->fov_y * 0.5f), tan_x = tan_y * aspect, reach = sinf(RENDER_SUN_DISC_RAD);
    vec3 sun = f->sun_direction;
    float ahead = vec3_dot(sun, forward);
    /* A direction at angle a outside a side plane (half-angle h) has
     * (across - ahead * tan h) * cos h = sin a, and 1 / cos h is the root. */
    return f->sky && fabsf(vec3_dot(sun, right)) - ahead * tan_x < reach * sqrtf(1 + tan_x * tan_x) &&
           fabsf(vec3_dot(sun, up)) - ahead * tan_y < reach * sqrtf(1 + tan_y * tan_y);
}

void render_begin(const render_frame *frame)
{
    render.frame = *frame;
    const gfx_viewport *v = &frame->viewport;
    float aspect = (float)v->width / (float)(v->height > 0 ? v->height : 1);
    render.view_projection = mat4_mul(mat4_perspective(frame->fov_y, aspect, RENDER_NEAR_M, RENDER_FAR_M),
                                      mat4_look_at(frame->eye, frame->target, vec3_make(0, 1, 0)));
    render_setup_sun(frame);
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &render.target_framebuffer);
    render.bloom = RENDER_BLOOM_EVERYWHERE || render_sun_in_view(frame);
    if (render.bloom)
        render_scene_target(v->width, v->height);
}

void render_shadow_pass(void)
{
    render.pass = RENDER_PASS_SHADOW;
    glBindFramebuffer(GL_FRAMEBUFFER, render.shadow_framebuffer);
    glViewport(0, 0, RENDER_SHADOW_MAP_SIZE, RENDER_SHADOW_MAP_SIZE);
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    render.terrain_shadow_per_m = 0;
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 4.0f);
    glUseProgram(render.depth_program);
    glUniformMatrix4fv(render.depth_view_projection, 1, GL_FALSE, render.sun_view_projection.m);
}

/* The dev build leaves the terrain's shadow out where
 * MM_NO_TERRAIN_SHADOW=1 is in the environment (the tests compare). */
#if MM_DEV
#define RENDER_NO_TERRAIN_SHADOW (sys_getenv("MM_NO_TERRAIN_SHADOW") != 0)
#else
#define RENDER_NO_TERRAIN_SHADOW false
#endif

void render_terrain_shadow(const float *heights, int samples, float size_m)
{
    if (heights) {
        glActiveTexture(GL_TEXTURE3);
        glBindTexture(GL_TEXTURE_2D, render.terrain_shadow_texture);
        render_terrain_shadow_image(samples, heights);
    }
    /* Texel centres: sample i of samples - 1 cells at the i-th of
     * `samples` texels, so the middle of the map is at 0.5. */
    render.terrain_shadow_per_m = RENDER_NO_TERRAIN_SHADOW ? 0 : (float)(samples - 1) / (size_m * (float)samples);
}

/* The sky goes behind what is opaque, drawn once that is in the depth
 * buffer (before the first see-through thing, or at the pass' end): its
 * pixels under the ground are then never shaded. */
static void render_draw_sky(void)
{
    const render_frame *f = &render.frame;
    if (!render.sky_pending)
        return;
    render.sky_pending = false;
    vec3 forward, right, up;
    render_camera_axes(f, &forward, &right, &up);
    float tan_y = tanf(f->fov_y * 0.5f), aspect = (float)f->viewport.width / (float)f->viewport.height;
    right = vec3_scale(right, tan_y * aspect);
    up = vec3_scale(up, tan_y);
    const render_sky_uniforms *u = &render.sky;
    glUseProgram(render.sky_program);
    glUniform3fv(u->ray_forward, 1, &forward.x);
    glUniform3fv(u->ray_right, 1, &right.x);
    glUniform3fv(u->ray_up, 1, &up.x);
    glUniform3fv(u->sun_direction, 1, &f->sun_direction.x);
    glUniform3fv(u->zenith, 1, &f->zenith.x);
    glUniform3fv(u->horizon, 1, &f->horizon.x);
    glUniform3fv(u->grade, 1, &f->grade.x);
    glUniform3fv(u->sun_color, 1, &f->sun_color.x);
    glBindVertexArray(render.empty_vertex_array);
    /* On the far plane, at the depth the buffer is cleared to. */
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_LEQUAL);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glUseProgram(render.lit_program);
}

void render_color_pass(void)
{
    const render_frame *f = &render.frame;
    render.pass = RENDER_PASS_COLOR;
    const gfx_viewport *v = &f->viewport;
    glDisable(GL_POLYGON_OFFSET_FILL);
    if (render.bloom) {
        glBindFramebuffer(GL_FRAMEBUFFER, render.scene_framebuffer);
        glViewport(0, 0, v->width, v->height);
        glDisable(GL_SCISSOR_TEST);
    } else {
        /* Straight into the picture's viewport, the scissor keeping the
         * clear and wide points in it. What lands in its alpha is never
         * shown: the screens are opaque, a readback sets it to 1. */
        glBindFramebuffer(GL_FRAMEBUFFER, (GLuint)render.target_framebuffer);
        glViewport(v->x, v->y, v->width, v->height);
        glScissor(v->x, v->y, v->width, v->height);
        glEnable(GL_SCISSOR_TEST);
    }
    glClearColor(f->horizon.x, f->horizon.y, f->horizon.z, 0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    render.sky_pending = f->sky;

    /* The frame's uniforms, in each lit program; render_mesh_runs picks. */
    for (int kind = RENDER_LIT_KINDS - 1; kind >= 0; kind--) {
        const render_lit_uniforms *u = &render.lits[kind];
        glUseProgram(render.lit_program = render.lit_programs[kind]);
        glUniformMatrix4fv(u->view_projection, 1, GL_FALSE, render.view_projection.m);
        glUniformMatrix4fv(u->shadow_matrix, 1, GL_FALSE, render.shadow_matrix.m);
        glUniform3fv(u->sun_direction, 1, &f->sun_direction.x);
        glUniform3fv(u->camera, 1, &f->eye.x);
        glUniform3fv(u->horizon, 1, &f->horizon.x);
        glUniform1f(u->fog_density, f->fog_density);
        glUniform1i(u->detail, 0);
        glUniform1i(u->surface, 1);
        glUniform1i(u->shadow_map, 2);
        glUniform1i(u->terrain_shadow, 3);
        glUniform2f(u->terrain_shadow_scale, render.terrain_shadow_per_m, render.terrain_shadow_per_m > 0 ? 0 : 1e4f);
        glUniform3fv(u->grade, 1, &f->grade.x);
        glUniform3fv(u->sun_color, 1, &f->sun_color.x);
    }
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, render.shadow_texture);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, render.terrain_shadow_texture);
}

/* The scene, bloomed, into the picture's viewport of the framebuffer
 * that was bound at render_begin (where it is not there already). */
void render_end(void)
{
    const gfx_viewport *v = &render.frame.viewport;
    render_draw_sky();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    if (!render.bloom)
        return;
    glBindFramebuffer(GL_FRAMEBUFFER, (GLuint)render.target_framebuffer);
    glViewport(v->x, v->y, v->width, v->height);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, render.scene_color);
    glGenerateMipmap(GL_TEXTURE_2D);
    glUseProgram(render.post_program);
    glBindVertexArray(render.empty_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

/* See-through things in the scene blend by their alpha and leave the
 * target's alpha, the light beyond white of what is behind them, as it
 * is. */
static void render_blend(void)
{
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
}

void render_mesh(const gfx_mesh *mesh, const mat4 *model, const render_material *material)
{
    const int first = 0;
    render_mesh_runs(mesh, &first, &mesh->index_count, 1, model, material);
}

void render_mesh_runs(const gfx_mesh *mesh, const int *firsts, const int *index_counts, int count, const mat4 *model,
                      const render_material *material)
{
    if (count <= 0)
        return;
    if (material->transparent && render.pass == RENDER_PASS_COLOR)
        render_draw_sky();
    if (material->double_sided)
        glDisable(GL_CULL_FACE);
    else
        glEnable(GL_CULL_FACE);
    if (render.pass == RENDER_PASS_SHADOW) {
        if (material->no_shadow || material->transparent)
            return;
        glUniformMatrix4fv(render.depth_model, 1, GL_FALSE, model->m);
        gfx_mesh_draw_runs(mesh, firsts, index_counts, count);
        return;
    }
    render_lit_kind kind = material->detail_terrain ? RENDER_LIT_TERRAIN
                           : material->detail_texture || material->surface_texture ? RENDER_LIT_TEXTURED
                                                                                   : RENDER_LIT_PLAIN;
    const render_lit_uniforms *u = &render.lits[kind];
    glUseProgram(render.lit_program = render.lit_programs[kind]);
    glUniformMatrix4fv(u->model, 1, GL_FALSE, model->m);
    glUniform4fv(u->tint, 1, material->tint);
    glUniform1f(u->unlit, material->unlit ? 1.0f : 0.0f);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_3D, material->detail_texture ? material->detail_texture : render.white_texture_3d);
    glUniform1f(u->detail_amount, material->detail_texture ? material->detail_amount : 0.0f);
    glUniform1f(u->detail_per_m, material->detail_per_m);
    glUniform3fv(u->detail_offset, 1, &material->detail_offset.x);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_3D, material->surface_texture ? material->surface_texture : render.white_texture_3d);
    bool blend = material->transparent;
    if (blend) {
        render_blend();
        glDepthMask(GL_FALSE);
    }
    gfx_mesh_draw_runs(mesh, firsts, index_counts, count);
    if (blend) {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }
}

static void render_fog(const render_fog_uniforms *u, const mat4 *view_projection, const float rgba[4])
{
    const render_frame *f = &render.frame;
    glUniformMatrix4fv(u->view_projection, 1, GL_FALSE, view_projection->m);
    glUniform3fv(u->camera, 1, &f->eye.x);
    glUniform3fv(u->horizon, 1, &f->horizon.x);
    glUniform1f(u->fog_density, f->fog_density);
    glUniform4fv(u->color, 1, rgba);
}

void render_points(const void *points, int stride, int count, const float rgba[4])
{
    if (render.pass != RENDER_PASS_COLOR || count <= 0)
        return;
    if (count > RENDER_MAX_POINTS)
        count = RENDER_MAX_POINTS;
    render_draw_sky();
    const render_frame *f = &render.frame;
    const render_points_uniforms *u = &render.points;
    glUseProgram(render.points_program);
    render_fog(&u->fog, &render.view_projection, rgba);
    /* A point of w metres at 1 m covers w * this many pixels. */
    float pixels_per_metre = (float)f->viewport.height / (2.0f * tanf(f->fov_y * 0.5f));
    glUniform1f(u->pixels_per_metre_at_1m, pixels_per_metre);
    glBindVertexArray(render.points_vertex_array);
    glBindBuffer(GL_ARRAY_BUFFER, render.points_buffer);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)count * stride, points, GL_STREAM_DRAW);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride, 0);
    glEnable(GL_PROGRAM_POINT_SIZE);
    render_blend();
    glDepthMask(GL_FALSE);
    glDrawArrays(GL_POINTS, 0, count);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    /* Back to the mesh program for whatever is drawn next. */
    glUseProgram(render.lit_program);
}

/* Writes the quad of one glyph: its ink cell (FONT_INK_W x FONT_CELL_H font
 * pixels) around `centre`, spanned by the unit vectors right and up. */
static float *glyph_quad(float *v, vec3 centre, vec3 right, vec3 up, float pixel_m, int glyph)
{
    float half_w = FONT_INK_W * pixel_m * 0.5f, half_h = FONT_CELL_H * pixel_m * 0.5f;
    float u0 = (float)(glyph * FONT_CELL_W) / FONT_ATLAS_W, u1 = u0 + (float)FONT_INK_W / FONT_ATLAS_W;
    const float corners[6][4] = {{-1, -1, u0, 1}, {1, -1, u1, 1}, {1, 1, u1, 0},
                                 {-1, -1, u0, 1}, {1, 1, u1, 0},  {-1, 1, u0, 0}};
    for (int c = 0; c < 6; c++) {
        vec3 p = vec3_add(centre, vec3_add(vec3_scale(right, corners[c][0] * half_w),
                                           vec3_scale(up, corners[c][1] * half_h)));
        *v++ = p.x, *v++ = p.y, *v++ = p.z, *v++ = corners[c][2], *v++ = corners[c][3];
    }
    return v;
}

static void render_glyph_buffer(const float *vertices, int glyph_count, const float rgba[4])
{
    glBindVertexArray(render.glyph_vertex_array);
    glBindBuffer(GL_ARRAY_BUFFER, render.glyph_buffer);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(glyph_count * RENDER_FLOATS_PER_GLYPH * sizeof(float)), vertices,
                 GL_STREAM_DRAW);
    glDisable(GL_CULL_FACE);
    const render_glyph_uniforms *u = &render.glyph;
    glUseProgram(render.glyph_program);
    mat4 view_projection = render_view_projection();
    render_fog(&u->fog, &view_projection, rgba);
    glUniform1i(u->atlas, 3);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, render.text.atlas);
    glDrawArrays(GL_TRIANGLES, 0, glyph_count * 6);
    /* Back to the program of the current pass. */
    glUseProgram(render.pass == RENDER_PASS_SHADOW ? render.depth_program : render.lit_program);
}

void render_glyphs(const render_glyph *glyphs, int count, const float rgba[4])
{
    static float vertices[RENDER_MAX_GLYPHS * RENDER_FLOATS_PER_GLYPH];
    if (count > RENDER_MAX_GLYPHS)
        count = RENDER_MAX_GLYPHS;
    float *v = vertices;
    for (int i = 0; i < count; i++) {
        const render_glyph *g = &glyphs[i];
        vec3 right = vec3_make(cosf(g->yaw), 0, -sinf(g->yaw));
        v = glyph_quad(v, g->centre, right, vec3_make(0, 1, 0), g->height_m / FONT_CELL_H, g->glyph);
    }
    render_glyph_buffer(vertices, count, rgba);
}

void render_text(const char *utf8, const mat4 *placement, float height_m, const float rgba[4])
{
    static font_quad quads[RENDER_MAX_GLYPHS];
    static float vertices[RENDER_MAX_GLYPHS * RENDER_FLOATS_PER_GLYPH];
    int count = font_layout(utf8, 0, 0, 1, FONT_ALIGN_CENTER_X | FONT_ALIGN_CENTER_Y, quads, RENDER_MAX_GLYPHS);
    if (count > RENDER_MAX_GLYPHS)
        count = RENDER_MAX_GLYPHS;
    const float *m = placement->m;
    vec3 right = vec3_make(m[0], m[1], m[2]), up = vec3_make(m[4], m[5], m[6]);
    float pixel_m = height_m / FONT_CELL_H;
    float *v = vertices;
    for (int i = 0; i < count; i++) {
        /* Layout is in font pixels with y down; the sign has y up. */
        float cx = (quads[i].x0 + quads[i].x1) * 0.5f * pixel_m, cy = -(quads[i].y0 + quads[i].y1) * 0.5f * pixel_m;
        vec3 centre = mat4_transform_point(placement, vec3_make(cx, cy, 0));
        v = glyph_quad(v, centre, vec3_normalize(right), vec3_normalize(up), pixel_m * vec3_length(right),
                       quads[i].glyph);
    }
    render_glyph_buffer(vertices, count, rgba);
}

/* ------------------------------------------------------------ the 2-D layer */

void render_clear(int width, int height)
{
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, width, height);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void render_fill(gfx_viewport view, float r, float g, float b)
{
    glEnable(GL_SCISSOR_TEST);
    glScissor(view.x, view.y, view.width, view.height);
    glClearColor(r, g, b, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

void render_screen_text(const char *utf8, float x, float y, float scale, int align_flags, const float rgba[4],
                        gfx_viewport view)
{
    text_draw(&render.text, utf8, x, y, scale, align_flags, rgba, view);
}

void render_screen_text_shadowed(const char *utf8, float x, float y, float scale, int align_flags,
                                 const float ink[4], const float shadow[4], float offset, gfx_viewport view)
{
    text_draw_ringed(&render.text, utf8, x, y, scale, align_flags, ink, shadow, offset, view);
}

static void render_rect(float x, float y, float w, float h, float r, float g, float b)
{
    glUniform4f(render.overlay.rect, x, y, w, h);
    glUniform4f(render.overlay.color, r, g, b, 1);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void render_screen_rect(gfx_viewport view, float x, float y, float w, float h, const float rgba[4])
{
    glViewport(view.x, view.y, view.width, view.height);
    glUseProgram(render.overlay_program);
    glBindVertexArray(render.empty_vertex_array);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    /* Pixels, y down, to normalised device units, y up. */
    float sx = 2.0f / (float)view.width, sy = 2.0f / (float)view.height;
    glUniform4f(render.overlay.rect, x * sx - 1, 1 - (y + h) * sy, w * sx, h * sy);
    glUniform4fv(render.overlay.color, 1, rgba);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisable(GL_BLEND);
}

void render_progress_bar(float fraction, int width, int height)
{
    gfx_viewport view = gfx_letterbox(width, height);
    render_clear(width, height);
    glViewport(view.x, view.y, view.width, view.height);
    glUseProgram(render.overlay_program);
    glBindVertexArray(render.empty_vertex_array);
    /* A thin frame and a fill, centred low on the screen. Coordinates are
     * normalised device units. */
    const float x = -0.5f, y = -0.32f, w = 1.0f, h = 0.035f, border = 0.006f;
    render_rect(x - border, y - border * 1.8f, w + 2 * border, h + 3.6f * border, 0.55f, 0.6f, 0.7f);
    render_rect(x, y, w, h, 0, 0, 0);
    render_rect(x, y, w * fraction, h, 0.92f, 0.95f, 1.0f);
}
