/* still.h — renders one frame of the film headless and writes it as PNG.
 *
 * The world is brought to film time t by the same fixed steps as live
 * playback, so a still shows exactly what a viewer sees at t. No window or
 * display is needed (see sys/headless/offscreen.h).
 */
#ifndef MM_DEV_STILL_H
#define MM_DEV_STILL_H

#include <stdint.h>

#include "film/film.h"

/* The headless context and the film's precalc, shared by everything the dev
 * build renders offline (stills, contact sheet, capture). Returns false
 * after saying why on stderr; still_close_film undoes it either way. */
bool still_open_film(film_gpu *gpu);
void still_close_film(film_gpu *gpu);

/* Writes top-down RGBA rows as a PNG under a temporary name, then renames
 * it, so a failed write never leaves a truncated file under the requested
 * name. Returns 0, or 1 after saying so on stderr. */
int still_write_png(const char *path, int width, int height, const uint8_t *rgba);

/* object: -1 for the film, or a film_object_id to show that object alone.
 * Returns the process exit status: 0 written, 1 failed (said on stderr). */
int still_render(int64_t time_us, int width, int height, const char *png_path, int object);

#endif
