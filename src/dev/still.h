/* still.h — renders frames of the film headless: the offline render loop
 * of stills, the contact sheet and capture.
 *
 * The world is brought to film time t by the same fixed steps as live
 * playback, so a frame shows exactly what a viewer sees at t. No window or
 * display is needed (see sys/headless/offscreen.h).
 *
 *     static still_session s;
 *     if (!still_open(&s, 640, 360)) return 1;        // said why on stderr
 *     for (...) {
 *         still_draw(&s, t_us, -1);                   // the film at t
 *         const uint8_t *rgba = still_read(&s);       // top-down RGBA rows
 *     }
 *     still_close(&s);
 */
#ifndef MM_DEV_STILL_H
#define MM_DEV_STILL_H

#include <stdbool.h>
#include <stdint.h>

#include "frame/frame.h"
#include "gfx/gfx.h"

typedef struct still_session {
    film_gpu gpu;
    film_world world;
    gfx_target target;
    uint8_t *pixels;
    int width, height;
    bool gl_ready, film_ready;
} still_session;

/* The headless context, the film's precalc and a width x height target.
 * Returns false after saying why on stderr; still_close undoes it either
 * way. */
bool still_open(still_session *s, int width, int height);
/* Draws film time t into the target: the film (object -1) or one object
 * alone; more may be drawn over it before still_read. */
void still_draw(still_session *s, int64_t time_us, int object);
const uint8_t *still_read(still_session *s);
void still_close(still_session *s);

/* Writes top-down RGBA rows as a PNG under a temporary name, then renames
 * it, so a failed write never leaves a truncated file under the requested
 * name. Returns 0, or 1 after saying so on stderr. */
int still_write_png(const char *path, int width, int height, const uint8_t *rgba);

/* object: -1 for the film, or a film_object_id to show that object alone.
 * Returns the process exit status: 0 written, 1 failed (said on stderr). */
int still_render(int64_t time_us, int width, int height, const char *png_path, int object);

#endif
