#include "film/player.h"

#include <stdio.h>
#include <string.h>

#include "config.h"
#include "film/film.h"
#include "gfx/gl.h"
#include "sys/sys.h"

#define PLAYER_SAMPLE_RATE 44100
#define PLAYER_DEFAULT_WIDTH 1280
#define PLAYER_DEFAULT_HEIGHT 720
#if MM_DEV
#define PLAYER_SEEK_SHORT_US 5000000
#define PLAYER_SEEK_LONG_US 30000000
#endif

void player_say(const char *message)
{
    fputs("missing-mesh: ", stderr);
    fputs(message, stderr);
    fputc('\n', stderr);
}

/* The soundtrack arrives with the synthesizer; until then the device plays
 * silence, which already exercises opening it and the no-device path. */
static void player_audio(float *stereo, int frames, void *user)
{
    memset(stereo, 0, (size_t)frames * 2 * sizeof *stereo);
}

typedef struct player_precalc {
    const film_gpu *gpu;
    bool quit;
} player_precalc;

static void player_show_progress(float fraction, void *user)
{
    player_precalc *precalc = user;
    int width, height;
    sys_drawable_size(&width, &height);
    film_draw_progress(precalc->gpu, fraction, width, height);
    sys_swap();
    /* Polling keeps the window responsive and lets ESC quit during precalc. */
    if (sys_poll().quit)
        precalc->quit = true;
}

int player_run(const player_desc *desc)
{
    sys_desc window = {.fullscreen = !desc->windowed};
    if (desc->windowed) {
        window.width = desc->width > 0 ? desc->width : PLAYER_DEFAULT_WIDTH;
        window.height = desc->height > 0 ? desc->height : PLAYER_DEFAULT_HEIGHT;
    }
    sys_result opened = sys_open(&window);
    if (opened == SYS_NO_DISPLAY) {
        player_say("no display to open a window on; render stills with missing-mesh-dev --still SECONDS --out FILE.png");
        sys_close();
        return 1;
    }
    if (opened != SYS_OK || !gl_load(sys_gl_proc)) {
        player_say("OpenGL 3.3 core is required and this driver does not offer it");
        sys_close();
        return 1;
    }

    static film_gpu gpu;
    static film_world world;
    player_precalc precalc = {&gpu, false};
    if (!film_gpu_init(&gpu, player_show_progress, &precalc)) {
        player_say("the graphics driver rejected a shader");
        sys_close();
        return 1;
    }
    if (!sys_audio_start(PLAYER_SAMPLE_RATE, player_audio, 0))
        player_say("no audio device; playing silently");

    const int64_t end_us = film_end_us();
    int64_t film_us = desc->start_us;
    uint64_t previous_us = sys_time_us();
    bool quit = precalc.quit;
#if MM_DEV
    bool paused = false;
#endif
    while (!quit && film_us < end_us) {
        sys_input input = sys_poll();
        quit = input.quit;
        uint64_t now_us = sys_time_us();
        int64_t elapsed_us = (int64_t)(now_us - previous_us);
        previous_us = now_us;
#if MM_DEV
        for (int i = 0; i < input.key_count; i++) {
            switch (input.keys[i]) {
            case SYS_KEY_SPACE: paused = !paused; break;
            case SYS_KEY_LEFT: film_us -= PLAYER_SEEK_SHORT_US; break;
            case SYS_KEY_RIGHT: film_us += PLAYER_SEEK_SHORT_US; break;
            case SYS_KEY_DOWN: film_us -= PLAYER_SEEK_LONG_US; break;
            case SYS_KEY_UP: film_us += PLAYER_SEEK_LONG_US; break;
            case SYS_KEY_HOME: film_us = 0; break;
            default: break;
            }
        }
        if (film_us < 0)
            film_us = 0;
        if (paused)
            elapsed_us = 0;
#endif
        film_us += elapsed_us;
        film_world_advance(&world, film_us);
        int width, height;
        sys_drawable_size(&width, &height);
#if MM_DEV
        if (desc->object >= 0)
            film_draw_object(&gpu, &world, desc->object, film_us, width, height);
        else
#endif
            film_draw(&gpu, &world, film_us, width, height);
        sys_swap();
    }
    film_gpu_free(&gpu);
    sys_close();
    return 0;
}
