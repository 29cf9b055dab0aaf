/* film.h — the film: what is simulated, what is drawn, at any film time.
 *
 * Two halves, so the simulation can be tested without a GPU:
 *   film_world  plain data stepped at the fixed rate (copyable, comparable);
 *   film_gpu    the GL resources made once at start-up ("precalc").
 *
 *     film_gpu gpu; film_world world;
 *     film_gpu_init(&gpu, show_progress, 0);   // precalc with a progress bar
 *     film_world_advance(&world, t_us);         // steps from 0 on first use
 *     film_draw(&gpu, &world, t_us, width, height);
 */
#ifndef MM_FILM_H
#define MM_FILM_H

#include <stdbool.h>
#include <stdint.h>

#include "config.h"
#include "core/calendar.h"
#include "core/clock.h"
#include "gen/texture.h"
#include "gfx/gfx.h"
#include "text/text.h"

typedef struct film_world {
    bool started;
    sim_clock clock;
    calendar events;
    int beat;
    /* The placeholder subject: the engine's missing-model cube, thrown up
     * by calendar events and falling back under gravity. */
    float cube_position[3];
    float cube_velocity[3];
    float cube_yaw, cube_spin;
} film_world;

/* Every texture the film generates at start-up, described as data: the
 * benchmark builds the same table. */
typedef enum film_texture_id {
    FILM_TEXTURE_ROCK,      /* 3-D rock and snow, sampled at world position */
    FILM_TEXTURE_COUNT
} film_texture_id;
extern const texture_desc film_textures[FILM_TEXTURE_COUNT];
#if MM_DEV
extern const char *const film_texture_names[FILM_TEXTURE_COUNT];
#endif

typedef struct film_gpu {
    GLuint overlay_program;
    GLuint empty_vertex_array;
    gfx_mesh ground, cube;
    GLuint textures[FILM_TEXTURE_COUNT];
    text_renderer text;
} film_gpu;

/* Called between precalc stages with the fraction done (0..1]. */
typedef void (*film_progress_fn)(float fraction, void *user);

bool film_gpu_init(film_gpu *gpu, film_progress_fn progress, void *user);
void film_gpu_free(film_gpu *gpu);

/* Brings the world to film time t by fixed steps; a time before the
 * world's own restarts it from 0, so the result never depends on the path. */
void film_world_advance(film_world *world, int64_t time_us);

/* Draws the frame at film time t into the bound framebuffer, letterboxed. */
void film_draw(const film_gpu *gpu, const film_world *world, int64_t time_us, int width, int height);

/* A progress bar for precalc, drawn over a black screen. */
void film_draw_progress(const film_gpu *gpu, float fraction, int width, int height);

/* Film length in microseconds; MM_FILM_END in the environment shortens it
 * (tests of the release play a short film to the end). */
int64_t film_end_us(void);

#endif
