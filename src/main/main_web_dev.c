/* main_web_dev.c — the web dev page (build/web-dev/): the release's film,
 * and with ?t=SECONDS one still: precalc, then the frame at that film time,
 * drawn once and held, so a test can compare it with the Linux dev build's
 * --still of the same time (the page's ?size=WxH fixes the canvas); with
 * ?from=SECONDS the film from that time. */
#include <stdlib.h>

#include "app/player.h"
#include "frame/frame.h"
#include "gfx/gl.h"
#include "sys/sys.h"

static struct {
    film_gpu gpu;
    film_world world;
    int slices;
    int64_t time_us;
} web_still;

static bool web_still_init(void *user)
{
    (void)user;
    return gl_load(sys_gl_proc);
}

static bool web_still_frame(const sys_input *input, void *user)
{
    (void)user;
    int width, height;
    sys_drawable_size(&width, &height);
    if (input->quit)
        return false;
    if (web_still.slices < FRAME_PRECALC_SLICES) {
        if (!frame_precalc_slice(&web_still.gpu, web_still.slices)) {
            player_say("the graphics driver rejected a shader");
            return false;
        }
        web_still.slices++;
        return true;
    }
    film_world_advance(&web_still.world, web_still.time_us);
    frame_draw(&web_still.gpu, &web_still.world, web_still.time_us, width, height);
    return false;
}

static void web_still_cleanup(void *user)
{
    (void)user;
}

int main(void)
{
    const char *t = sys_getenv("t");
    if (!t) {
        /* ?from=SECONDS plays from there: the tests see the film's end
         * without playing all of it. */
        const char *from = sys_getenv("from");
        /* Static: the player reads it on every animation frame, long after
         * main has returned to the browser. */
        static player_desc film;
        film.start_us = from ? (int64_t)(atof(from) * 1e6) : 0;
        return player_run(&film);
    }
    web_still.time_us = (int64_t)(atof(t) * 1e6);
    sys_app_desc app = {.init = web_still_init, .frame = web_still_frame, .cleanup = web_still_cleanup};
    return sys_run(&app) == SYS_OK ? 0 : 1;
}
