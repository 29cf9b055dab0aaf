/* frame.c — the picture at a film time, composed from the world, the
 * story's screens and its captions; and the precalc in slices. */
#include "frame/frame.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "camera/camera.h"
#include "frame/transition.h"
#include "render/render.h"
#include "story/narration.h"
#include "story/story.h"
#include "sys/dev.h"

/* Camera and light, with units. */
#define FOG_DENSITY_PER_M 0.0008f
#define CAMERA_ORBIT_RAD_S 0.12f      /* the --object studio camera */
#define CAMERA_FOV_Y_RAD 0.9f
/* A late-afternoon winter sun, 13 degrees up: long shadows, warm light. */
#define SUN_DIRECTION vec3_make(-0.50f, 0.23f, -0.82f)
#define SUN_COLOR vec3_make(3.2f, 2.24f, 1.34f)
/* The --object studio: a plain white key light. */
#define STUDIO_SUN_COLOR vec3_make(1.7f, 1.7f, 1.7f)
#define BLIZZARD_FOG_COLOR vec3_make(0.60f, 0.65f, 0.72f)
#define BLIZZARD_FOG_FACTOR 14.0f



#define CAPTION_FADE_S 0.8f
#define BLUE_SCREEN_COLUMNS 56      /* characters across the blue screen */
#define BLUE_SCREEN_LINES_PER_S 12.0f
#define SEGFAULT_TITLE_DELAY_S 2.4f /* a bar after the landing */
#define CREDITS_HOLD_S 3.0f         /* THE END stays still this long */
#define CAPTION_BOTTOM_MARGIN 0.08f /* of the picture height */

/* ------------------------------------------------------------ precalc */

bool frame_precalc_slice(film_gpu *gpu, int slice)
{
    if (slice == 0) {
        memset(gpu, 0, sizeof *gpu);
        return render_init();
    }
    if (slice <= FILM_TEXTURE_COUNT) {
        film_texture_build(gpu, slice - 1);
        return true;
    }
    int object = slice - 1 - FILM_TEXTURE_COUNT;
#if MM_DEV
    uint64_t start = sys_clock_us();
#endif
    film_object_build(gpu, object);
#if MM_DEV
    gpu->build_seconds[object] = (double)(sys_clock_us() - start) * 1e-6;
#endif
    return true;
}

float frame_precalc_done(int slice)
{
    return (float)(slice + 1) / FRAME_PRECALC_SLICES;
}

bool frame_precalc(film_gpu *gpu)
{
    for (int slice = 0; slice < FRAME_PRECALC_SLICES; slice++)
        if (!frame_precalc_slice(gpu, slice))
            return false;
    return true;
}

void frame_free(film_gpu *gpu)
{
    film_world_gpu_free(gpu);
    render_free();
}

/* ------------------------------------------------------------ drawing */

/* The beat's caption near the bottom, fading in after the beat starts and
 * out before it ends. */
static void draw_caption(int beat, float t, gfx_viewport view)
{
    const char *line = narration_line(beat);
    if (!line[0])
        return;
    float start = story_beat_start_seconds(beat), end = story_beat_end_seconds(beat);
    float fade_in = (t - start) / CAPTION_FADE_S, fade_out = (end - t) / CAPTION_FADE_S;
    float alpha = fminf(fminf(fade_in, fade_out), 1.0f);
    if (alpha <= 0)
        return;
    float scale = (float)text_caption_scale(view.height);
    float width, height;
    font_measure(line, scale, &width, &height);
    float y = view.height * (1.0f - CAPTION_BOTTOM_MARGIN) - height;
    /* The shadow falls one font pixel down-right. */
    const float shadow[4] = {0.02f, 0.03f, 0.06f, alpha * 0.8f}, ink[4] = {1, 1, 1, alpha};
    render_screen_text_shadowed(line, view.width * 0.5f, y, scale, FONT_ALIGN_CENTER_X, ink, shadow, scale,
                                view);
}

/* Shadow pass and colour pass over the objects, as the frame describes. */
static void draw_world(const film_gpu *gpu, const film_world *world, const render_frame *frame, float t)
{
    scene_view view = {.camera = frame->eye,
                       .sun_direction = frame->sun_direction,
                       .horizon = frame->horizon,
                       .fog_density = frame->fog_density,
                       .time_seconds = t};
    film_objects_update(world, gpu);
    render_begin(frame);
    render_shadow_pass();
    view.view_projection = render_view_projection();
    film_objects_draw(world, gpu, &view);
    render_color_pass();
    view.view_projection = render_view_projection();
    film_objects_draw(world, gpu, &view);
    render_end();
}

/* Lines of text in the picture, `scale` font pixels each, from (x, y). */
static void draw_lines(const char *const *lines, int count, float x, float y, float scale, int align,
                       const float rgba[4], gfx_viewport view)
{
    for (int i = 0; i < count; i++, y += FONT_LINE_ADVANCE * scale)
        if (lines[i][0] && y > -FONT_LINE_ADVANCE * scale && y < view.height)
            render_screen_text(lines[i], x, y, scale, align, rgba, view);
}

/* The fake system crash: the blue of a stop screen, its text typed out a
 * line at a time, then a dump of "physical memory" counting up. */
static void draw_blue_screen(float seconds_in, gfx_viewport view)
{
    render_fill(view, 0.0f, 0.0f, 0.667f);
    float scale = (float)(view.width / (BLUE_SCREEN_COLUMNS * FONT_CELL_W));
    scale = scale < 1 ? 1 : scale;
    int shown = (int)(seconds_in * BLUE_SCREEN_LINES_PER_S) + 1;
    shown = shown < story_crash_line_count ? shown : story_crash_line_count;
    const float white[4] = {1, 1, 1, 1};
    float x = view.width * 0.04f, y = view.height * 0.06f;
    draw_lines(story_crash_lines, shown, x, y, scale, FONT_ALIGN_LEFT, white, view);
    if (shown < story_crash_line_count)
        return;
    char dump[64];
    int percent = (int)((seconds_in - story_crash_line_count / BLUE_SCREEN_LINES_PER_S) * 35.0f);
    snprintf(dump, sizeof dump, "DUMPING PHYSICAL MEMORY TO DISK: %d", percent > 100 ? 100 : percent);
    const char *line = dump;
    draw_lines(&line, 1, x, y + (story_crash_line_count + 1) * FONT_LINE_ADVANCE * scale, scale,
               FONT_ALIGN_LEFT, white, view);
}

/* Credits rise from the bottom of a black picture and stop with the last
 * line, THE END, in the middle for the closing seconds. */
static void draw_credits(float seconds_in, float length, gfx_viewport view)
{
    render_fill(view, 0, 0, 0);
    float scale = (float)text_caption_scale(view.height), advance = FONT_LINE_ADVANCE * scale;
    /* The title line is twice as tall as the others. */
    float block = (float)(story_credits_line_count + 1) * advance;
    float stop = view.height * 0.5f - block + advance * 0.5f;
    float progress = seconds_in / (length - CREDITS_HOLD_S);
    progress = progress > 1 ? 1 : progress;
    float y = view.height + (stop - view.height) * progress;
    const float ink[4] = {0.92f, 0.94f, 1.0f, 1};
    draw_lines(story_credits_lines, 1, view.width * 0.5f, y, scale * 2, FONT_ALIGN_CENTER_X, ink, view);
    draw_lines(story_credits_lines + 1, story_credits_line_count - 1, view.width * 0.5f, y + 2 * advance, scale,
               FONT_ALIGN_CENTER_X, ink, view);
}

/* Where the fall ends: SEGMENTATION FAULT over the digit. */
static void draw_segfault(float seconds_in, gfx_viewport view)
{
    if (seconds_in < SEGFAULT_TITLE_DELAY_S)
        return;
    float scale = (float)text_caption_scale(view.height) * 2;
    const float red[4] = {1.0f, 0.2f, 0.15f, 1};
    const char *const lines[] = {"SEGMENTATION FAULT", "(CORE DUMPED)"};
    draw_lines(lines, 1, view.width * 0.5f, view.height * 0.2f, scale, FONT_ALIGN_CENTER_X, red, view);
    draw_lines(lines + 1, 1, view.width * 0.5f, view.height * 0.2f + FONT_LINE_ADVANCE * scale * 1.2f,
               scale * 0.5f, FONT_ALIGN_CENTER_X, red, view);
}

void frame_draw(const film_gpu *gpu, const film_world *world, int64_t time_us, int width, int height)
{
    const story_beat *beat = &story_beats[world->beat];
    float t = (float)((double)time_us * 1e-6);
    render_clear(width, height);
    camera_pose camera = camera_pose_at(t);
    /* A blizzard: thick blue-grey storm air the white flakes show against,
     * the sun dimmed behind it (a near-white fog read as plain open snow). */
    vec3 horizon = vec3_make(beat->sky_horizon[0], beat->sky_horizon[1], beat->sky_horizon[2]);
    horizon = vec3_lerp(horizon, BLIZZARD_FOG_COLOR, world->blizzard);
    render_frame frame = {
        .eye = camera.eye,
        .target = camera.target,
        .fov_y = CAMERA_FOV_Y_RAD,
        .sun_direction = vec3_normalize(SUN_DIRECTION),
        .sun_color = vec3_scale(SUN_COLOR, 1 - 0.4f * world->blizzard),
        .zenith = vec3_lerp(vec3_make(beat->sky_zenith[0], beat->sky_zenith[1], beat->sky_zenith[2]), horizon,
                            world->blizzard * 0.8f),
        .horizon = horizon,
        .fog_density = FOG_DENSITY_PER_M * (1 + BLIZZARD_FOG_FACTOR * world->blizzard),
        .grade = vec3_make(beat->grade[0], beat->grade[1], beat->grade[2]),
        /* Black space has no sky, and no sun in it. */
        .sky = beat->setting != STORY_VOID && beat->setting != STORY_LANDING,
        .viewport = gfx_letterbox(width, height),
    };
    float start = story_beat_start_seconds(world->beat), end = story_beat_end_seconds(world->beat);
    switch (beat->setting) {
    case STORY_SCREEN:
        draw_blue_screen(t - start, frame.viewport);
        transition_draw(t, frame.viewport);
        return;
    case STORY_CREDITS:
        draw_credits(t - start, end - start, frame.viewport);
        break;
    default:
        draw_world(gpu, world, &frame, t);
        if (beat->setting == STORY_LANDING)
            draw_segfault(t - start, frame.viewport);
        break;
    }
    draw_caption(world->beat, t, frame.viewport);
    transition_draw(t, frame.viewport);
}

#if MM_DEV
void frame_draw_object(const film_gpu *gpu, const film_world *world, int object, int64_t time_us, int width,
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
    render_clear(width, height);
    render_frame frame = {
        .eye = vec3_add(centre, vec3_make(sinf(orbit) * distance * 0.9f, distance * 0.45f, cosf(orbit) * distance * 0.9f)),
        .target = centre,
        .fov_y = CAMERA_FOV_Y_RAD,
        /* Key light from above and to the left of the camera, so the side
         * the camera sees is lit wherever it is on its circle. */
        .sun_direction = vec3_normalize(vec3_make(sinf(orbit - 0.7f), 1.1f, cosf(orbit - 0.7f))),
        .sun_color = STUDIO_SUN_COLOR,
        /* A neutral studio: grey above, lighter grey at the horizon, and
         * no fog to tint the object. */
        .zenith = vec3_make(0.32f, 0.33f, 0.35f),
        .horizon = vec3_make(0.62f, 0.63f, 0.65f),
        .fog_density = 0,
        .grade = vec3_make(1, 1, 1),
        .sky = true,
        .viewport = gfx_letterbox(width, height),
    };
    draw_world(gpu, &alone, &frame, t);
}
#endif

void frame_draw_progress(float fraction, int width, int height)
{
    render_progress_bar(fraction, width, height);
}
