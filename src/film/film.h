/* film.h — the film: what is simulated, what is drawn, at any film time.
 *
 * Two halves, so the simulation can be tested without a GPU:
 *   film_world  plain data stepped at the fixed rate (copyable, comparable):
 *               the clock, the calendar, the beat, every object's model
 *               (placement, on/off) and every simulated object's state;
 *   film_gpu    the GL resources made once at start-up ("precalc").
 *
 *     film_gpu gpu; film_world world;
 *     film_gpu_init(&gpu, show_progress, 0);   // precalc with a progress bar
 *     film_world_advance(&world, t_us);         // steps from 0 on first use
 *     film_draw(&gpu, &world, t_us, width, height);
 *
 * The objects themselves (their classes, meshes and showcase views) are in
 * film/objects.c; this file runs the story over them.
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
#include "scene/model.h"
#include "text/text.h"

/* Every object of the film, in drawing order (opaque first, transparent
 * last). Each is a model; --object NAME shows one alone. */
typedef enum film_object_id {
    FILM_OBJECT_TERRAIN,
    FILM_OBJECT_GRASS,
    FILM_OBJECT_BUSHES,
    FILM_OBJECT_STONE,
    FILM_OBJECT_PLANE,
    FILM_OBJECT_PROPELLER,
    FILM_OBJECT_SMOKE,          /* the failing engine's trail */
    FILM_OBJECT_NARRATOR,       /* the figure who jumps out of the plane */
    FILM_OBJECT_CUBE,
    FILM_OBJECT_MEMORY_MARKER,  /* the spot marked UNINITIALIZED MEMORY */
    FILM_OBJECT_FLAG_POLE,
    FILM_OBJECT_FLAG,
    FILM_OBJECT_BINARY_RAIN,
    FILM_OBJECT_DIGIT_TWO,      /* where the fall ends: the digit 2 */
    FILM_OBJECT_ICE,            /* transparent: drawn after everything solid */
    FILM_OBJECT_SNOW,           /* points, blended over everything */
    FILM_OBJECT_COUNT
} film_object_id;

/* The placeholder film's stage: a flat clearing beside a frozen pond near
 * the middle of the map (the story issue sets the real locations). */
#define FILM_CLEARING_X 84.0f
#define FILM_CLEARING_Z (-4.0f)

/* The land every object stands on, generated once (CPU only): the terrain
 * and the ice in its hollows. */
#include "scene/binary_rain.h"
#include "scene/flag.h"
#include "scene/ice.h"
#include "scene/smoke.h"
#include "scene/snow.h"
#include "scene/terrain.h"
typedef struct film_land {
    terrain ground;
    ice_sheet ice;
} film_land;
const film_land *film_land_get(void);

/* Every texture the film generates at start-up, described as data: the
 * benchmark builds the same table. */
typedef enum film_texture_id {
    FILM_TEXTURE_ROCK,      /* 3-D rock and snow, sampled at world position */
    FILM_TEXTURE_STONE,     /* 3-D, the animated stone's drifting surface */
    FILM_TEXTURE_FLAG,      /* 2-D cloth, through the flag's uv */
    FILM_TEXTURE_COUNT
} film_texture_id;
extern const texture_desc film_textures[FILM_TEXTURE_COUNT];
#if MM_DEV
extern const char *const film_texture_names[FILM_TEXTURE_COUNT];
#endif



#define FILM_RAIN_GLYPHS BINARY_RAIN_DEFAULT_COUNT

/* Everything that changes while the film plays. The snow and the rain keep
 * pointers to their own arrays here; film_world_advance sets them, so a
 * world is self-contained wherever it lives. */
typedef struct film_world {
    bool started;
    sim_clock clock;
    calendar events;
    int beat;
    model models[FILM_OBJECT_COUNT];
    smoke_state smoke;
    snow_state snow;
    snow_flake flakes[SNOW_BLIZZARD_COUNT];
    binary_rain_state rain;
    binary_rain_glyph rain_glyphs[FILM_RAIN_GLYPHS];
    flag_state flag;
    /* The weather: 0 calm snowfall .. 1 full blizzard, easing towards the
     * target the story's events set. */
    float blizzard, blizzard_target;
} film_world;

typedef struct film_gpu {
    GLuint overlay_program;
    GLuint empty_vertex_array;
    gfx_mesh meshes[FILM_OBJECT_COUNT];
    GLuint textures[FILM_TEXTURE_COUNT];
    text_renderer text;
#if MM_DEV
    double build_seconds[FILM_OBJECT_COUNT];    /* precalc time per object */
#endif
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

/* ---- objects (film/objects.c) */

/* Makes every object's model and resets its state: film time 0. */
void film_objects_reset(film_world *world);
/* Builds every object's mesh; progress runs from `from` to `to`. */
void film_objects_build(film_gpu *gpu, film_progress_fn progress, void *user, float from, float to);
/* Switches the objects of a setting on and the others off (a story beat
 * begins). */
#include "story/story.h"
void film_objects_set_scene(film_world *world, story_setting setting);
/* The plane's placement at film time t (it flies a fixed circle). */
mat4 film_plane_matrix_at(float seconds);

/* Eases the weather one step towards its target: snow, wind, the flag. */
void film_weather_step(film_world *world, float dt);

/* Draws the objects that are on, through the renderer's current pass. */
void film_objects_draw(const film_world *world, const scene_view *view);

#if MM_DEV
/* --object NAME: the index of the object called name, or -1. */
int film_object_find(const char *name);
const char *film_object_name(int object);
/* The world box --object frames for this object. */
model_bounds film_object_showcase_bounds(const film_world *world, int object);
/* One object alone, in a neutral grey studio light, the camera circling
 * its bounding box; steps the object's world to t like the film does. */
void film_draw_object(const film_gpu *gpu, const film_world *world, int object, int64_t time_us, int width,
                      int height);
#endif

#endif
