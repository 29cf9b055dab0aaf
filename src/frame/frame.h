/* frame.h — composes the picture at any film time: the world through the
 * renderer's passes, or a screen (the blue screen, the credits), and the
 * captions over it; and the precalc that makes what it draws with.
 *
 *     static film_gpu gpu; static film_world world;
 *     for (int slice = 0; slice < FRAME_PRECALC_SLICES; slice++) {
 *         if (!frame_precalc_slice(&gpu, slice)) ...;   // a shader was rejected
 *         frame_draw_progress(frame_precalc_done(slice), width, height);
 *     }
 *     film_world_advance(&world, t_us);
 *     frame_draw(&gpu, &world, t_us, width, height);
 *
 * Precalc comes in slices so the platform's loop can show the progress bar
 * (and stay responsive) between them: one slice per display frame.
 */
#ifndef MM_FRAME_H
#define MM_FRAME_H

#include <stdbool.h>
#include <stdint.h>

#include "config.h"
#include "world/world.h"

/* The renderer, then each texture, then each object. */
#define FRAME_PRECALC_SLICES (1 + FILM_TEXTURE_COUNT + FILM_OBJECT_COUNT)

/* Does precalc slice `slice` (0 first); false when the driver rejected a
 * shader. */
bool frame_precalc_slice(film_gpu *gpu, int slice);
/* The fraction of precalc done once slice `slice` is. */
float frame_precalc_done(int slice);
/* Every slice at once, for offline rendering (stills, capture). */
bool frame_precalc(film_gpu *gpu);
/* Frees what the slices made (all of them, or the ones done). */
void frame_free(film_gpu *gpu);

/* Draws the frame at film time t into the bound framebuffer, letterboxed. */
void frame_draw(const film_gpu *gpu, const film_world *world, int64_t time_us, int width, int height);

/* The precalc progress bar over a black screen. */
void frame_draw_progress(float fraction, int width, int height);

#if MM_DEV
/* One object alone, in a neutral grey studio light, the camera circling
 * its bounding box; the world is the film's at t. */
void frame_draw_object(const film_gpu *gpu, const film_world *world, int object, int64_t time_us, int width,
                       int height);
#endif

#endif
