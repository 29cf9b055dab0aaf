#include "film/film.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "film/camera.h"
#include "gradients.h"
#include "render/render.h"
#include "shaders.h"
#include "story/narration.h"
#include "story/story.h"

/* Camera and light, with units. */
#define FOG_DENSITY_PER_M 0.0022f
#define CAMERA_ORBIT_RAD_S 0.12f      /* the --object studio camera */
#define CAMERA_FOV_Y_RAD 0.9f
#define SUN_DIRECTION vec3_make(-0.45f, 0.45f, -0.80f)
#define BLIZZARD_FOG_COLOR vec3_make(0.86f, 0.88f, 0.91f)
#define BLIZZARD_FOG_FACTOR 14.0f


#define ROCK_TEXTURE_SIDE 64        /* texels per side of the 3-D texture (thesis: 64) */
#define ROCK_TEXTURE_SEED 0x524f434bu
#define ROCK_TEXTURE_SMOOTHING 1.7f
#define STONE_TEXTURE_SIDE 32
#define STONE_TEXTURE_SEED 0x53544f4eu
#define FLAG_TEXTURE_WIDTH 128
#define FLAG_TEXTURE_HEIGHT 64
#define FLAG_TEXTURE_SEED 0x464c4147u

#define CAPTION_FADE_S 0.8f
#define BLUE_SCREEN_COLUMNS 56      /* characters across the blue screen */
#define BLUE_SCREEN_LINES_PER_S 12.0f
#define SEGFAULT_TITLE_DELAY_S 2.4f /* a bar after the landing */
#define CREDITS_HOLD_S 3.0f         /* THE END stays still this long */
#define CAPTION_BOTTOM_MARGIN 0.08f /* of the picture height */

/* ------------------------------------------------------------ simulation */

/* A beat begins: remember it and switch its setting's objects on. */
static void film_on_beat(void *context, int beat)
{
    film_world *world = context;
    world->beat = beat;
    film_objects_set_scene(world, story_beats[beat].setting);
}

static void film_on_blizzard(void *context, int value)
{
    ((film_world *)context)->blizzard_target = value ? 1.0f : 0.0f;
}

static int32_t bar_ms(float bar)
{
    return (int32_t)(STORY_BAR_SECONDS(bar) * 1000.0f + 0.5f);
}


static void film_world_reset(film_world *world)
{
    memset(world, 0, sizeof *world);
    world->started = true;
    film_objects_reset(world);
    for (int beat = 0; beat < BEAT_COUNT; beat++)
        calendar_add(&world->events, bar_ms((float)story_beats[beat].start_bar), film_on_beat, beat);
    for (int i = 0; i < story_event_count; i++)
        if (story_events[i].kind == STORY_EVENT_BLIZZARD)
            calendar_add(&world->events, bar_ms(story_events[i].bar), film_on_blizzard, story_events[i].value);
}

static void film_world_step(void *context, int64_t step_index)
{
    film_world *world = context;
    calendar_run_due(&world->events, (int32_t)(step_index * MM_STEP_MS), world);
    film_weather_step(world, CLOCK_DT_SECONDS);
    models_step(world->models, FILM_OBJECT_COUNT, CLOCK_DT_SECONDS, world);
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

const texture_desc film_textures[FILM_TEXTURE_COUNT] = {
    [FILM_TEXTURE_ROCK] = {
        .noise = {.dims = 3,
                  .size = {ROCK_TEXTURE_SIDE, ROCK_TEXTURE_SIDE, ROCK_TEXTURE_SIDE},
                  .wrap = {true, true, true},
                  .smoothing = ROCK_TEXTURE_SMOOTHING,
                  .seed = ROCK_TEXTURE_SEED},
        .gradient = &gradient_terrain_rock_snow,
    },
    [FILM_TEXTURE_STONE] = {
        .noise = {.dims = 3,
                  .size = {STONE_TEXTURE_SIDE, STONE_TEXTURE_SIDE, STONE_TEXTURE_SIDE},
                  .wrap = {true, true, true},
                  .smoothing = 1.5f,
                  .seed = STONE_TEXTURE_SEED},
        .gradient = &gradient_stone,
    },
    /* Stretched along the cloth: a woven, weathered banner. */
    [FILM_TEXTURE_FLAG] = {
        .noise = {.dims = 2,
                  .size = {FLAG_TEXTURE_WIDTH, FLAG_TEXTURE_HEIGHT},
                  .wrap = {true, true},
                  .smoothing = 2.2f,
                  .seed = FLAG_TEXTURE_SEED},
        .gradient = &gradient_flag,
    },
};

#if MM_DEV
const char *const film_texture_names[FILM_TEXTURE_COUNT] = {
    [FILM_TEXTURE_ROCK] = "rock",
    [FILM_TEXTURE_STONE] = "stone",
    [FILM_TEXTURE_FLAG] = "flag",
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
        progress(0.05f, user);
    if (!render_init() || !text_init(&gpu->text))
        return false;
    render_set_glyph_atlas(gpu->text.atlas);
    if (progress)
        progress(0.2f, user);
    for (int i = 0; i < FILM_TEXTURE_COUNT; i++) {
        gpu->textures[i] = build_texture(&film_textures[i]);
        if (progress)
            progress(0.2f + 0.4f * (float)(i + 1) / FILM_TEXTURE_COUNT, user);
    }
    film_objects_build(gpu, progress, user, 0.6f, 1.0f);
    return true;
}

void film_gpu_free(film_gpu *gpu)
{
    for (int i = 0; i < FILM_OBJECT_COUNT; i++)
        gfx_mesh_free(&gpu->meshes[i]);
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
    const char *line = narration_line(beat);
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
    glViewport(view.x, view.y, view.width, view.height);
    text_draw(&gpu->text, line, view.width * 0.5f + scale, y + scale, scale, FONT_ALIGN_CENTER_X, shadow,
              view.width, view.height);
    text_draw(&gpu->text, line, view.width * 0.5f, y, scale, FONT_ALIGN_CENTER_X, ink, view.width, view.height);
}

static void clear_to_black(int width, int height)
{
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, width, height);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* Shadow pass and colour pass over the objects, as the frame describes. */
static void draw_world(const film_gpu *gpu, const film_world *world, const render_frame *frame, float t)
{
    scene_view view = {.camera = frame->eye,
                       .sun_direction = frame->sun_direction,
                       .horizon = frame->horizon,
                       .fog_density = frame->fog_density,
                       .time_seconds = t,
                       .world = world,
                       .assets = gpu};
    render_begin(frame);
    render_shadow_pass();
    view.view_projection = render_view_projection();
    film_objects_draw(world, &view);
    render_color_pass();
    view.view_projection = render_view_projection();
    film_objects_draw(world, &view);
    render_end();
}

/* Lines of text in the picture, `scale` font pixels each, from (x, y). */
static void draw_lines(const film_gpu *gpu, const char *const *lines, int count, float x, float y, float scale,
                       int align, const float rgba[4], gfx_viewport view)
{
    glViewport(view.x, view.y, view.width, view.height);
    for (int i = 0; i < count; i++, y += FONT_LINE_ADVANCE * scale)
        if (lines[i][0] && y > -FONT_LINE_ADVANCE * scale && y < view.height)
            text_draw(&gpu->text, lines[i], x, y, scale, align, rgba, view.width, view.height);
}

static void fill_picture(gfx_viewport view, float r, float g, float b)
{
    glEnable(GL_SCISSOR_TEST);
    glScissor(view.x, view.y, view.width, view.height);
    glClearColor(r, g, b, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

/* The fake system crash: the blue of a stop screen, its text typed out a
 * line at a time, then a dump of "physical memory" counting up. */
static void draw_blue_screen(const film_gpu *gpu, float seconds_in, gfx_viewport view)
{
    fill_picture(view, 0.0f, 0.0f, 0.667f);
    float scale = (float)(view.width / (BLUE_SCREEN_COLUMNS * FONT_CELL_W));
    scale = scale < 1 ? 1 : scale;
    int shown = (int)(seconds_in * BLUE_SCREEN_LINES_PER_S) + 1;
    shown = shown < story_crash_line_count ? shown : story_crash_line_count;
    const float white[4] = {1, 1, 1, 1};
    float x = view.width * 0.04f, y = view.height * 0.06f;
    draw_lines(gpu, story_crash_lines, shown, x, y, scale, FONT_ALIGN_LEFT, white, view);
    if (shown < story_crash_line_count)
        return;
    char dump[64];
    int percent = (int)((seconds_in - story_crash_line_count / BLUE_SCREEN_LINES_PER_S) * 35.0f);
    snprintf(dump, sizeof dump, "DUMPING PHYSICAL MEMORY TO DISK: %d", percent > 100 ? 100 : percent);
    const char *line = dump;
    draw_lines(gpu, &line, 1, x, y + (story_crash_line_count + 1) * FONT_LINE_ADVANCE * scale, scale,
               FONT_ALIGN_LEFT, white, view);
}

/* Credits rise from the bottom of a black picture and stop with the last
 * line, THE END, in the middle for the closing seconds. */
static void draw_credits(const film_gpu *gpu, float seconds_in, float length, gfx_viewport view)
{
    fill_picture(view, 0, 0, 0);
    float scale = (float)text_caption_scale(view.height), advance = FONT_LINE_ADVANCE * scale;
    /* The title line is twice as tall as the others. */
    float block = (float)(story_credits_line_count + 1) * advance;
    float stop = view.height * 0.5f - block + advance * 0.5f;
    float progress = seconds_in / (length - CREDITS_HOLD_S);
    progress = progress > 1 ? 1 : progress;
    float y = view.height + (stop - view.height) * progress;
    const float ink[4] = {0.92f, 0.94f, 1.0f, 1};
    draw_lines(gpu, story_credits_lines, 1, view.width * 0.5f, y, scale * 2, FONT_ALIGN_CENTER_X, ink, view);
    draw_lines(gpu, story_credits_lines + 1, story_credits_line_count - 1, view.width * 0.5f, y + 2 * advance, scale,
               FONT_ALIGN_CENTER_X, ink, view);
}

/* Where the fall ends: SEGMENTATION FAULT over the digit. */
static void draw_segfault(const film_gpu *gpu, float seconds_in, gfx_viewport view)
{
    if (seconds_in < SEGFAULT_TITLE_DELAY_S)
        return;
    float scale = (float)text_caption_scale(view.height) * 2;
    const float red[4] = {1.0f, 0.2f, 0.15f, 1};
    const char *const lines[] = {"SEGMENTATION FAULT", "(CORE DUMPED)"};
    draw_lines(gpu, lines, 1, view.width * 0.5f, view.height * 0.2f, scale, FONT_ALIGN_CENTER_X, red, view);
    draw_lines(gpu, lines + 1, 1, view.width * 0.5f, view.height * 0.2f + FONT_LINE_ADVANCE * scale * 1.2f,
               scale * 0.5f, FONT_ALIGN_CENTER_X, red, view);
}

void film_draw(const film_gpu *gpu, const film_world *world, int64_t time_us, int width, int height)
{
    const story_beat *beat = &story_beats[world->beat];
    float t = (float)((double)time_us * 1e-6);
    clear_to_black(width, height);
    camera_pose camera = camera_pose_at(t);
    /* A blizzard is a whiteout: thick fog the colour of driven snow. */
    vec3 horizon = vec3_make(beat->sky_horizon[0], beat->sky_horizon[1], beat->sky_horizon[2]);
    horizon = vec3_lerp(horizon, BLIZZARD_FOG_COLOR, world->blizzard);
    render_frame frame = {
        .eye = camera.eye,
        .target = camera.target,
        .fov_y = CAMERA_FOV_Y_RAD,
        .sun_direction = vec3_normalize(SUN_DIRECTION),
        .zenith = vec3_lerp(vec3_make(beat->sky_zenith[0], beat->sky_zenith[1], beat->sky_zenith[2]), horizon,
                            world->blizzard * 0.8f),
        .horizon = horizon,
        .fog_density = FOG_DENSITY_PER_M * (1 + BLIZZARD_FOG_FACTOR * world->blizzard),
        .sky = true,
        .viewport = gfx_letterbox(width, height),
    };
    float start = story_beat_start_seconds(world->beat);
    float end = world->beat + 1 < BEAT_COUNT ? story_beat_start_seconds(world->beat + 1) : story_end_seconds;
    switch (beat->setting) {
    case STORY_SCREEN:
        draw_blue_screen(gpu, t - start, frame.viewport);
        return;
    case STORY_CREDITS:
        draw_credits(gpu, t - start, end - start, frame.viewport);
        break;
    default:
        draw_world(gpu, world, &frame, t);
        if (beat->setting == STORY_LANDING)
            draw_segfault(gpu, t - start, frame.viewport);
        break;
    }
    draw_caption(gpu, world->beat, t, frame.viewport);
}

#if MM_DEV
void film_draw_object(const film_gpu *gpu, const film_world *world, int object, int64_t time_us, int width,
                      int height)
{
    /* Only the one object is on; the others keep their state but hide. */
    static film_world alone;
    alone = *world;
    for (int i = 0; i < FILM_OBJECT_COUNT; i++)
        alone.models[i].draw_enabled = i == object;
    float t = (float)((double)time_us * 1e-6);
    model_bounds box = film_object_showcase_bounds(&alone, object);
    vec3 centre = vec3_scale(vec3_add(box.min, box.max), 0.5f);
    float radius = 0.5f * vec3_length(vec3_sub(box.max, box.min));
    float orbit = 0.6f + t * CAMERA_ORBIT_RAD_S;
    /* Close enough that the box fills most of the frame. */
    float distance = radius / tanf(CAMERA_FOV_Y_RAD * 0.5f) * 0.85f;
    clear_to_black(width, height);
    render_frame frame = {
        .eye = vec3_add(centre, vec3_make(sinf(orbit) * distance * 0.9f, distance * 0.45f, cosf(orbit) * distance * 0.9f)),
        .target = centre,
        .fov_y = CAMERA_FOV_Y_RAD,
        /* Key light from above and to the left of the camera, so the side
         * the camera sees is lit wherever it is on its circle. */
        .sun_direction = vec3_normalize(vec3_make(sinf(orbit - 0.7f), 1.1f, cosf(orbit - 0.7f))),
        /* A neutral studio: grey above, lighter grey at the horizon, and
         * no fog to tint the object. */
        .zenith = vec3_make(0.32f, 0.33f, 0.35f),
        .horizon = vec3_make(0.62f, 0.63f, 0.65f),
        .fog_density = 0,
        .sky = true,
        .viewport = gfx_letterbox(width, height),
    };
    draw_world(gpu, &alone, &frame, t);
}
#endif

static void draw_rect(GLuint program, float x, float y, float w, float h, float r, float g, float b)
{
    glUniform4f(glGetUniformLocation(program, "u_rect"), x, y, w, h);
    glUniform4f(glGetUniformLocation(program, "u_color"), r, g, b, 1);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void film_draw_progress(const film_gpu *gpu, float fraction, int width, int height)
{
    gfx_viewport view = gfx_letterbox(width, height);
    clear_to_black(width, height);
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
