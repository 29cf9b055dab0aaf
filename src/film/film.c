#include "film/film.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "core/mathlib.h"
#include "gen/texture.h"
#include "gradients.h"
#include "render/render.h"
#include "shaders.h"
#include "story/narration.h"
#include "story/story.h"

/* Placeholder scene constants, with units. */
#define GROUND_CELLS 96
#define GROUND_SIZE_M 240.0f
#define CUBE_HALF_SIZE_M 1.0f
#define CUBE_CHECKER_CELLS 4
#define GRAVITY_M_S2 9.81f
#define CUBE_RESTITUTION 0.55f
#define CUBE_SPIN_DAMPING_PER_S 0.6f
#define CUBE_THROW_SPEED_M_S 7.0f
#define CUBE_THROW_SPIN_RAD_S 4.0f
#define CUBE_REPEAT_THROW_MS 3500
#define FOG_DENSITY_PER_M 0.006f
#define CAMERA_ORBIT_RADIUS_M 9.0f
#define CAMERA_ORBIT_RAD_S 0.12f
#define CAMERA_FOV_Y_RAD 0.9f
#define ROCK_TEXTURE_SIDE 64        /* texels per side of the 3-D texture (thesis: 64) */
#define ROCK_TEXTURE_SEED 0x524f434bu
#define ROCK_TEXTURE_SMOOTHING 1.7f
#define ROCK_TEXTURE_PER_M (1.0f / 24.0f)  /* texture repeats every 24 m */
#define CAPTION_FADE_S 0.8f
#define CAPTION_BOTTOM_MARGIN 0.08f /* of the picture height */

/* ------------------------------------------------------------ simulation */

static float ground_height(float x, float z)
{
    /* Gentle hills from a few sines: a stand-in until the terrain
     * generator lands; the cube's spot (the origin) stays flat. */
    float d = sqrtf(x * x + z * z);
    float hills = 2.5f * sinf(x * 0.045f) * cosf(z * 0.038f) + 1.2f * sinf((x + z) * 0.09f);
    return hills * (1.0f - expf(-d * d / 400.0f));
}

static void film_on_throw(void *context, int argument);

/* A beat begins: remember it, throw the cube, and book the next throw.
 * The action adds an event, as SPEC 3.13 allows. */
static void film_on_beat(void *context, int beat)
{
    film_world *world = context;
    world->beat = beat;
    film_on_throw(context, beat);
}

static void film_on_throw(void *context, int beat)
{
    film_world *world = context;
    if (beat != world->beat)
        return;
    world->cube_velocity[1] = CUBE_THROW_SPEED_M_S;
    world->cube_spin = CUBE_THROW_SPIN_RAD_S * (beat % 2 ? -1.0f : 1.0f);
    int32_t now_ms = (int32_t)(world->clock.steps * MM_STEP_MS);
    calendar_add(&world->events, now_ms + CUBE_REPEAT_THROW_MS, film_on_throw, beat);
}

static void film_world_reset(film_world *world)
{
    memset(world, 0, sizeof *world);
    world->started = true;
    world->cube_position[1] = CUBE_HALF_SIZE_M;
    for (int beat = 0; beat < BEAT_COUNT; beat++)
        calendar_add(&world->events, (int32_t)(story_beat_start_seconds(beat) * 1000.0f + 0.5f),
                     film_on_beat, beat);
}

static void film_world_step(void *context, int64_t step_index)
{
    film_world *world = context;
    calendar_run_due(&world->events, (int32_t)(step_index * MM_STEP_MS), world);
    const float dt = CLOCK_DT_SECONDS;
    world->cube_velocity[1] -= GRAVITY_M_S2 * dt;
    world->cube_position[1] += world->cube_velocity[1] * dt;
    if (world->cube_position[1] < CUBE_HALF_SIZE_M) {
        world->cube_position[1] = CUBE_HALF_SIZE_M;
        world->cube_velocity[1] = -world->cube_velocity[1] * CUBE_RESTITUTION;
    }
    world->cube_yaw += world->cube_spin * dt;
    world->cube_spin -= world->cube_spin * CUBE_SPIN_DAMPING_PER_S * dt;
}

void film_world_advance(film_world *world, int64_t time_us)
{
    if (!world->started || clock_steps_at(time_us) < world->clock.steps)
        film_world_reset(world);
    clock_advance(&world->clock, time_us, film_world_step, world);
}

int64_t film_end_us(void)
{
    const char *override = getenv("MM_FILM_END");
    double seconds = override ? atof(override) : 0;
    if (!(seconds > 0))
        seconds = story_end_seconds;
    return (int64_t)(seconds * 1e6);
}

/* ------------------------------------------------------------ precalc */

static void ground_vertex(gfx_vertex *v, float x, float z)
{
    const float e = 0.5f;
    float h = ground_height(x, z);
    vec3 normal = vec3_normalize(vec3_make(ground_height(x - e, z) - ground_height(x + e, z), 2 * e,
                                           ground_height(x, z - e) - ground_height(x, z + e)));
    /* Snow on the flats, grey rock where it is steep. */
    float rock = fminf(fmaxf((0.93f - normal.y) * 8.0f, 0.0f), 1.0f);
    vec3 color = vec3_lerp(vec3_make(0.92f, 0.95f, 1.0f), vec3_make(0.42f, 0.42f, 0.45f), rock);
    *v = (gfx_vertex){{x, h, z}, {normal.x, normal.y, normal.z}, {color.x, color.y, color.z, 1}, {0, 0}};
}

static gfx_mesh build_ground(void)
{
    enum { SIDE = GROUND_CELLS + 1 };
    gfx_vertex *vertices = malloc(sizeof *vertices * SIDE * SIDE);
    uint32_t *indices = malloc(sizeof *indices * GROUND_CELLS * GROUND_CELLS * 6);
    for (int j = 0; j < SIDE; j++)
        for (int i = 0; i < SIDE; i++)
            ground_vertex(&vertices[j * SIDE + i], (i / (float)GROUND_CELLS - 0.5f) * GROUND_SIZE_M,
                          (j / (float)GROUND_CELLS - 0.5f) * GROUND_SIZE_M);
    uint32_t *index = indices;
    for (int j = 0; j < GROUND_CELLS; j++)
        for (int i = 0; i < GROUND_CELLS; i++) {
            uint32_t a = (uint32_t)(j * SIDE + i), b = a + 1, c = a + SIDE, d = c + 1;
            *index++ = a, *index++ = c, *index++ = b;
            *index++ = b, *index++ = c, *index++ = d;
        }
    gfx_mesh mesh = gfx_mesh_upload(vertices, SIDE * SIDE, indices, GROUND_CELLS * GROUND_CELLS * 6);
    free(vertices);
    free(indices);
    return mesh;
}

/* The "missing model" look every game engine has: a magenta and black
 * checkered cube. */
static gfx_mesh build_cube(void)
{
    enum { CELLS = CUBE_CHECKER_CELLS, QUADS = 6 * CELLS * CELLS };
    gfx_vertex vertices[QUADS * 4];
    uint32_t indices[QUADS * 6];
    int quad = 0;
    for (int face = 0; face < 6; face++) {
        int axis = face >> 1;
        float sign = face & 1 ? -1.0f : 1.0f;
        float normal[3] = {0, 0, 0};
        normal[axis] = sign;
        int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
        for (int cv = 0; cv < CELLS; cv++)
            for (int cu = 0; cu < CELLS; cu++, quad++) {
                float magenta = (cu + cv + face) & 1 ? 1.0f : 0.04f;
                for (int corner = 0; corner < 4; corner++) {
                    /* Corner order 0,1,3,2 around the quad; the winding is
                     * flipped on negative faces to stay counter-clockwise. */
                    int du = corner & 1, dv = corner >> 1;
                    float p[3];
                    p[axis] = sign * CUBE_HALF_SIZE_M;
                    p[u_axis] = ((cu + du) / (float)CELLS * 2 - 1) * CUBE_HALF_SIZE_M;
                    p[v_axis] = ((cv + dv) / (float)CELLS * 2 - 1) * CUBE_HALF_SIZE_M;
                    vertices[quad * 4 + corner] = (gfx_vertex){
                        {p[0], p[1], p[2]}, {normal[0], normal[1], normal[2]},
                        {magenta, 0.04f, magenta, 1}, {0, 0}};
                }
                uint32_t base = (uint32_t)quad * 4;
                uint32_t *tri = &indices[quad * 6];
                if (sign > 0) {
                    tri[0] = base, tri[1] = base + 1, tri[2] = base + 3;
                    tri[3] = base, tri[4] = base + 3, tri[5] = base + 2;
                } else {
                    tri[0] = base, tri[1] = base + 3, tri[2] = base + 1;
                    tri[3] = base, tri[4] = base + 2, tri[5] = base + 3;
                }
            }
    }
    return gfx_mesh_upload(vertices, QUADS * 4, indices, QUADS * 6);
}

const texture_desc film_textures[FILM_TEXTURE_COUNT] = {
    [FILM_TEXTURE_ROCK] = {
        .noise = {.dims = 3,
                  .size = {ROCK_TEXTURE_SIDE, ROCK_TEXTURE_SIDE, ROCK_TEXTURE_SIDE},
                  .wrap = {true, true, true},
                  .smoothing = ROCK_TEXTURE_SMOOTHING,
                  .seed = ROCK_TEXTURE_SEED},
        .gradient = &gradient_terrain_rock_snow,
    },
};

#if MM_DEV
const char *const film_texture_names[FILM_TEXTURE_COUNT] = {
    [FILM_TEXTURE_ROCK] = "rock",
};
#endif

static GLuint build_texture(const texture_desc *desc)
{
    uint8_t *texels = malloc(texture_bytes(desc));
    float *scratch = malloc(texture_scratch_bytes(desc));
    texture_generate(desc, texels, scratch);
    const int *size = desc->noise.size;
    GLuint texture = desc->noise.dims == 3 ? gfx_texture_3d(size[0], size[1], size[2], texels)
                                           : gfx_texture_2d(size[0], size[1], texels);
    free(texels);
    free(scratch);
    return texture;
}

bool film_gpu_init(film_gpu *gpu, film_progress_fn progress, void *user)
{
    memset(gpu, 0, sizeof *gpu);
    glGenVertexArrays(1, &gpu->empty_vertex_array);
    gpu->overlay_program = gfx_program(shader_overlay_vs, shader_overlay_fs);
    if (!gpu->overlay_program)
        return false;
    if (progress)
        progress(0.1f, user);
    if (!render_init())
        return false;
    if (progress)
        progress(0.4f, user);
    if (!text_init(&gpu->text))
        return false;
    for (int i = 0; i < FILM_TEXTURE_COUNT; i++)
        gpu->textures[i] = build_texture(&film_textures[i]);
    if (progress)
        progress(0.7f, user);
    gpu->ground = build_ground();
    if (progress)
        progress(0.9f, user);
    gpu->cube = build_cube();
    if (progress)
        progress(1.0f, user);
    return true;
}

void film_gpu_free(film_gpu *gpu)
{
    gfx_mesh_free(&gpu->ground);
    gfx_mesh_free(&gpu->cube);
    render_free();
    glDeleteProgram(gpu->overlay_program);
    glDeleteTextures(FILM_TEXTURE_COUNT, gpu->textures);
    text_free(&gpu->text);
    glDeleteVertexArrays(1, &gpu->empty_vertex_array);
}

/* ------------------------------------------------------------ drawing */

/* The beat's caption near the bottom, fading in after the beat starts and
 * out before it ends. */
static void draw_caption(const film_gpu *gpu, int beat, float t, gfx_viewport view)
{
    const char *line = narration_lines[beat];
    if (!line[0])
        return;
    float start = story_beat_start_seconds(beat);
    float end = beat + 1 < BEAT_COUNT ? story_beat_start_seconds(beat + 1) : story_end_seconds;
    float fade_in = (t - start) / CAPTION_FADE_S, fade_out = (end - t) / CAPTION_FADE_S;
    float alpha = fminf(fminf(fade_in, fade_out), 1.0f);
    if (alpha <= 0)
        return;
    float scale = (float)text_caption_scale(view.height);
    float width, height;
    font_measure(line, scale, &width, &height);
    float y = view.height * (1.0f - CAPTION_BOTTOM_MARGIN) - height;
    /* A dark copy one pixel down-right keeps white text legible on snow. */
    const float shadow[4] = {0.02f, 0.03f, 0.06f, alpha * 0.8f}, ink[4] = {1, 1, 1, alpha};
    text_draw(&gpu->text, line, view.width * 0.5f + scale, y + scale, scale, FONT_ALIGN_CENTER_X, shadow,
              view.width, view.height);
    text_draw(&gpu->text, line, view.width * 0.5f, y, scale, FONT_ALIGN_CENTER_X, ink, view.width, view.height);
}


void film_draw(const film_gpu *gpu, const film_world *world, int64_t time_us, int width, int height)
{
    const story_beat *beat = &story_beats[world->beat];
    float t = (float)((double)time_us * 1e-6);
    gfx_viewport view = gfx_letterbox(width, height);

    /* Black bars first; the renderer then draws inside the picture only. */
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, width, height);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    float orbit = t * CAMERA_ORBIT_RAD_S;
    vec3 eye = vec3_make(sinf(orbit) * CAMERA_ORBIT_RADIUS_M, 3.2f, cosf(orbit) * CAMERA_ORBIT_RADIUS_M);
    eye.y += ground_height(eye.x, eye.z);
    render_frame frame = {
        .eye = eye,
        .target = vec3_make(0, 1.6f, 0),
        .fov_y = CAMERA_FOV_Y_RAD,
        .sun_direction = vec3_normalize(vec3_make(-0.45f, 0.45f, -0.80f)),
        .zenith = vec3_make(beat->sky_zenith[0], beat->sky_zenith[1], beat->sky_zenith[2]),
        .horizon = vec3_make(beat->sky_horizon[0], beat->sky_horizon[1], beat->sky_horizon[2]),
        .fog_density = FOG_DENSITY_PER_M,
        .sky = true,
        .viewport = view,
    };
    const render_material ground = {
        .tint = {1, 1, 1, 1},
        .detail_texture = gpu->textures[FILM_TEXTURE_ROCK],
        .detail_per_m = ROCK_TEXTURE_PER_M,
        .detail_amount = 1,
        .detail_steep_only = true,
    };
    const render_material cube = {
        .tint = {beat->object_tint[0], beat->object_tint[1], beat->object_tint[2], 1},
    };
    vec3 cube_at = vec3_make(world->cube_position[0], world->cube_position[1], world->cube_position[2]);
    mat4 placement = mat4_placement(cube_at, world->cube_yaw, world->cube_yaw * 0.3f, 1.0f);
    mat4 identity = mat4_identity();

    render_begin(&frame);
    for (int pass = RENDER_PASS_SHADOW; pass <= RENDER_PASS_COLOR; pass++) {
        if (pass == RENDER_PASS_SHADOW)
            render_shadow_pass();
        else
            render_color_pass();
        render_mesh(&gpu->ground, &identity, &ground);
        render_mesh(&gpu->cube, &placement, &cube);
    }
    render_end();
    glViewport(view.x, view.y, view.width, view.height);
    draw_caption(gpu, world->beat, t, view);
}

static void draw_rect(GLuint program, float x, float y, float w, float h, float r, float g, float b)
{
    glUniform4f(glGetUniformLocation(program, "u_rect"), x, y, w, h);
    glUniform4f(glGetUniformLocation(program, "u_color"), r, g, b, 1);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void film_draw_progress(const film_gpu *gpu, float fraction, int width, int height)
{
    gfx_viewport view = gfx_letterbox(width, height);
    glViewport(0, 0, width, height);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(view.x, view.y, view.width, view.height);
    glUseProgram(gpu->overlay_program);
    glBindVertexArray(gpu->empty_vertex_array);
    /* A thin frame and a fill, centred low on the screen: the classic
     * precalc bar. Coordinates are normalised device units. */
    const float x = -0.5f, y = -0.32f, w = 1.0f, h = 0.035f, border = 0.006f;
    draw_rect(gpu->overlay_program, x - border, y - border * 1.8f, w + 2 * border, h + 3.6f * border,
              0.55f, 0.6f, 0.7f);
    draw_rect(gpu->overlay_program, x, y, w, h, 0, 0, 0);
    draw_rect(gpu->overlay_program, x, y, w * fraction, h, 0.92f, 0.95f, 1.0f);
}
