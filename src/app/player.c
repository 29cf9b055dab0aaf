#include "app/player.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/soundtrack.h"
#include "config.h"
#include "frame/frame.h"
#include "render/render.h"
#include "story/story.h"
#include "sys/sys.h"

#define PLAYER_DEFAULT_WIDTH 1280
#define PLAYER_DEFAULT_HEIGHT 720
#if MM_DEV
#define PLAYER_SEEK_SHORT_US 5000000
#define PLAYER_SEEK_LONG_US 30000000
#define PLAYER_FRAME_STEP_US (1000000 / 60)
#define PLAYER_OVERLAY_SCALE 2
#endif

void player_say(const char *message)
{
    fputs(MM_ERROR_PREFIX, stderr);
    fputs(message, stderr);
    fputc('\n', stderr);
}

/* The film's clock. With an audio device the sound is the master: the
 * film time is the position of the sample being heard, so the picture stays
 * on the beat on any machine and across the device's latency. Without one a
 * timer runs the film at the same pace. */
typedef struct player_clock {
    bool audio;
    /* Written by the audio callback, read under the audio lock. */
    soundtrack track;
    int64_t rendered_frame;     /* first frame not yet rendered */
    uint64_t rendered_at_us;    /* when the callback rendered it */
    /* Main thread. */
    int64_t film_us;            /* never runs backwards except on a seek */
    uint64_t previous_us;
} player_clock;

static void player_audio(float *stereo, int frames, void *user)
{
    player_clock *clock = user;
    soundtrack_render(&clock->track, stereo, frames);
    clock->rendered_frame = clock->track.frame;
    clock->rendered_at_us = sys_time_us();
}

/* Moves the clock (and the sound) to film time t. */
static void player_clock_seek(player_clock *clock, int64_t film_us)
{
    sys_audio_lock();
    soundtrack_seek(&clock->track, soundtrack_frame_at(film_us));
    clock->rendered_frame = clock->track.frame;
    clock->rendered_at_us = sys_time_us();
    sys_audio_unlock();
    clock->film_us = film_us;
    clock->previous_us = sys_time_us();
}

static int64_t player_clock_now(player_clock *clock, bool paused)
{
    uint64_t now_us = sys_time_us();
    int64_t elapsed_us = (int64_t)(now_us - clock->previous_us);
    clock->previous_us = now_us;
    if (paused)
        return clock->film_us;
    if (!clock->audio) {
        clock->film_us += elapsed_us;
        return clock->film_us;
    }
    sys_audio_lock();
    int64_t rendered = clock->rendered_frame;
    uint64_t rendered_at = clock->rendered_at_us;
    int64_t buffer_frames = sys_audio_buffer_frames();
    sys_audio_unlock();
    /* The chunk just rendered and the one before it are still queued in
     * the device; between callbacks the timer carries the position on. A
     * browser's queue changes length, so it is read each frame. */
    int64_t queued = 2 * buffer_frames;
    int64_t heard = rendered - queued + (int64_t)(now_us - rendered_at) * SOUNDTRACK_SAMPLE_RATE / 1000000;
    if (heard > rendered - buffer_frames)
        heard = rendered - buffer_frames;
    int64_t film_us = heard * 1000000 / SOUNDTRACK_SAMPLE_RATE;
    if (film_us > clock->film_us)
        clock->film_us = film_us;
    return clock->film_us;
}

int64_t player_end_us(void)
{
    const char *override = sys_getenv("MM_FILM_END");
    double seconds = override ? atof(override) : 0;
    if (!(seconds > 0))
        seconds = story_end_seconds;
    return (int64_t)(seconds * 1e6);
}

#if MM_DEV
/* The T overlay: film time, beat and the last frame's time. */
static void player_draw_overlay(const film_world *world, int64_t film_us, double frame_ms, int width,
                                int height)
{
    char line[128];
    int n = snprintf(line, sizeof line, "%.2f S  BAR %d  ", (double)film_us * 1e-6,
                     (int)((double)film_us * 1e-6 / STORY_SECONDS_PER_BAR) + 1);
    for (const char *id = story_beats[world->beat].id; *id && n < 96; id++)
        line[n++] = (char)toupper((unsigned char)*id);
    snprintf(line + n, sizeof line - (size_t)n, "  FRAME %.1f MS", frame_ms);
    const float shadow[4] = {0, 0, 0, 0.8f}, ink[4] = {1, 1, 0.6f, 1};
    render_screen_text_shadowed(line, 10, 10, PLAYER_OVERLAY_SCALE, FONT_ALIGN_LEFT, ink, shadow, 1,
                                (gfx_viewport){0, 0, width, height});
}
#endif

/* Everything the player keeps between the platform's calls. */
typedef struct player {
    const player_desc *desc;
    film_gpu gpu;
    film_world world;
    player_clock clock;
    int precalc_slices;         /* done so far; the film plays once all are */
    int64_t end_us;
    bool paused;
    int status;                 /* the process exit status */
#if MM_DEV
    bool overlay;
    double frame_ms;
    uint64_t frame_started_us;
#endif
} player;

static player the_player;

static bool player_init(void *user)
{
    player *p = &the_player;
    if (!gl_load(sys_gl_proc)) {
        player_say("OpenGL 3.3 core is required and this driver does not offer it");
        p->status = 1;
        return false;
    }
    p->end_us = player_end_us();
    return true;
}

/* The clock starts after precalc, so the film begins at its first frame
 * however long the preparation took. */
static void player_start(player *p)
{
    player_clock *clock = &p->clock;
    player_clock_seek(clock, p->desc->start_us);
#if MM_DEV
    bool mute = p->desc->mute;
#else
    const bool mute = false;
#endif
    clock->audio = !mute && sys_audio_start(SOUNDTRACK_SAMPLE_RATE, player_audio, clock);
    if (!clock->audio && !mute)
        player_say("no audio device; playing silently");
    player_clock_seek(clock, p->desc->start_us);
#if MM_DEV
    p->frame_started_us = sys_time_us();
#endif
}

/* One slice of precalc, then the progress bar. */
static bool player_precalc(player *p, int width, int height)
{
    if (!frame_precalc_slice(&p->gpu, p->precalc_slices)) {
        player_say("the graphics driver rejected a shader");
        p->status = 1;
        return false;
    }
    frame_draw_progress(frame_precalc_done(p->precalc_slices), width, height);
    if (++p->precalc_slices == FRAME_PRECALC_SLICES)
        player_start(p);
    return true;
}

#if MM_DEV
/* The developer's keys: pause, seek, step, the overlay. */
static void player_keys(player *p, const sys_input *input)
{
    int64_t seek_to = -1;
    for (int i = 0; i < input->key_count; i++) {
        int64_t t = seek_to >= 0 ? seek_to : p->clock.film_us;
        switch (input->keys[i]) {
        case SYS_KEY_SPACE:
            p->paused = !p->paused;
            /* Resume exactly where the picture stopped. */
            seek_to = t;
            sys_audio_pause(p->paused);
            break;
        case SYS_KEY_LEFT: seek_to = t - PLAYER_SEEK_SHORT_US; break;
        case SYS_KEY_RIGHT: seek_to = t + PLAYER_SEEK_SHORT_US; break;
        case SYS_KEY_DOWN: seek_to = t - PLAYER_SEEK_LONG_US; break;
        case SYS_KEY_UP: seek_to = t + PLAYER_SEEK_LONG_US; break;
        case SYS_KEY_HOME: seek_to = 0; break;
        case SYS_KEY_BRACKET_LEFT: seek_to = p->paused ? t - PLAYER_FRAME_STEP_US : -1; break;
        case SYS_KEY_BRACKET_RIGHT: seek_to = p->paused ? t + PLAYER_FRAME_STEP_US : -1; break;
        case SYS_KEY_T: p->overlay = !p->overlay; break;
        default: break;
        }
    }
    if (seek_to >= 0)
        player_clock_seek(&p->clock, seek_to < p->end_us ? seek_to : p->end_us);
}
#endif

/* One display frame: precalc while it lasts, then the film. False ends
 * the run: the viewer quit, the film ended or precalc failed. */
static bool player_frame(const sys_input *input, void *user)
{
    player *p = &the_player;
    if (input->quit)
        return false;
    int width, height;
    sys_drawable_size(&width, &height);
    if (p->precalc_slices < FRAME_PRECALC_SLICES)
        return player_precalc(p, width, height);
#if MM_DEV
    player_keys(p, input);
#endif
    int64_t film_us = player_clock_now(&p->clock, p->paused);
    if (film_us >= p->end_us)
        return false;
    film_world_advance(&p->world, film_us);
#if MM_DEV
    if (p->desc->object >= 0)
        frame_draw_object(&p->gpu, &p->world, p->desc->object, film_us, width, height);
    else
#endif
        frame_draw(&p->gpu, &p->world, film_us, width, height);
#if MM_DEV
    if (p->overlay)
        player_draw_overlay(&p->world, film_us, p->frame_ms, width, height);
    uint64_t now_us = sys_time_us();
    p->frame_ms = (double)(now_us - p->frame_started_us) * 1e-3;
    p->frame_started_us = now_us;
#endif
    return true;
}

/* The release leaves the GPU's resources to the process's exit; the dev
 * build frees them, so leak checkers see a clean end. */
static void player_cleanup(void *user)
{
    sys_audio_stop();
#if MM_DEV
    if (the_player.precalc_slices > 0)
        frame_free(&the_player.gpu);
#endif
}

int player_run(const player_desc *desc)
{
    player *p = &the_player;
    p->desc = desc;
    sys_app_desc app = {
        .window = {.fullscreen = !desc->windowed},
        .init = player_init,
        .frame = player_frame,
        .cleanup = player_cleanup,
        .user = p,
    };
    if (desc->windowed) {
        app.window.width = desc->width > 0 ? desc->width : PLAYER_DEFAULT_WIDTH;
        app.window.height = desc->height > 0 ? desc->height : PLAYER_DEFAULT_HEIGHT;
    }
    sys_result opened = sys_run(&app);
    if (opened == SYS_NO_DISPLAY) {
        player_say("no display to open a window on; render stills with missing-mesh-dev --still SECONDS --out FILE.png");
        return 1;
    }
    if (opened != SYS_OK) {
        player_say("OpenGL 3.3 core is required and this driver does not offer it");
        return 1;
    }
    /* A dev build stopped by SIGTERM or SIGINT ends with 128+N, as shells
     * report it; the release's signal handler has already exited so. */
    return p->status ? p->status : sys_quit_status();
}
