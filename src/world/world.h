/* world.h — the film's world: what is simulated at any film time, and the
 * GPU resources its objects draw with.
 *
 * Two halves, so the simulation can be tested without a GPU:
 *   film_world  plain data stepped at the fixed rate (copyable, comparable):
 *               the clock, the calendar, the beat, every object's model
 *               (placement, on/off) and every simulated object's state;
 *   film_gpu    the meshes and textures made once at start-up (precalc,
 *               driven by frame/frame.h).
 *
 *     film_world world;
 *     film_world_advance(&world, t_us);         // steps from 0 on first use
 *     film_objects_draw(&world, &gpu, &view);   // in each of the renderer's passes
 *
 * Inside, lowest first: state.h (the types), family.h and one file per
 * object family (land_objects.c, flight_objects.c, weather_objects.c,
 * flag_objects.c, sign_objects.c), objects.c (the table of every object
 * with the settings each shows in), world.c (the story's calendar run
 * over them, and the textures).
 */
#ifndef MM_WORLD_H
#define MM_WORLD_H

#include "gen/texture.h"
#include "world/objects.h"
#include "world/state.h"

/* Every texture the film generates at start-up, described as data: the
 * benchmark builds the same table. */
extern const texture_desc film_textures[FILM_TEXTURE_COUNT];
#if MM_DEV
extern const char *const film_texture_names[FILM_TEXTURE_COUNT];
#endif

/* Brings the world to film time t by fixed steps; a time before the
 * world's own restarts it from 0, so the result never depends on the path. */
void film_world_advance(film_world *world, int64_t time_us);

#if MM_DEV
/* What the colour passes drew near the camera since the last call
 * (film_census, state.h), for the benchmark; starts the next count. */
film_census film_census_take(void);
#endif

/* ---- precalc, one slice at a time (frame/frame.h drives it) */

/* Generates texture i and uploads it. */
void film_texture_build(film_gpu *gpu, int texture);
void film_world_gpu_free(film_gpu *gpu);

#endif
