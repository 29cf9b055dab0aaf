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
 * The objects, one file per family (land_objects.c, flight_objects.c,
 * weather_objects.c, flag_objects.c, sign_objects.c), are listed in the
 * table of objects.c with the settings each shows in; world.c runs the
 * story's calendar over them.
 */
#ifndef MM_WORLD_H
#define MM_WORLD_H

#include <stdbool.h>
#include <stdint.h>

#include "config.h"
#include "core/calendar.h"
#include "core/clock.h"
#include "gen/texture.h"
#include "gfx/gfx.h"
#include "scene/binary_rain.h"
#include "scene/flag.h"
#include "scene/model.h"
#include "scene/smoke.h"
#include "scene/snow.h"
#include "story/story.h"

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

/* The CPU copy of a mesh the simulation moves (the flag's cloth): kept
 * from precalc with its uv and colours, its positions rewritten and
 * uploaded once a frame. */
typedef struct film_dynamic_mesh {
    gfx_vertex *vertices;
    int vertex_count;
} film_dynamic_mesh;

typedef struct film_gpu {
    gfx_mesh meshes[FILM_OBJECT_COUNT];
    film_dynamic_mesh dynamic[FILM_OBJECT_COUNT];
    GLuint textures[FILM_TEXTURE_COUNT];
#if MM_DEV
    double build_seconds[FILM_OBJECT_COUNT];    /* precalc time per object */
#endif
} film_gpu;

/* Brings the world to film time t by fixed steps; a time before the
 * world's own restarts it from 0, so the result never depends on the path. */
void film_world_advance(film_world *world, int64_t time_us);

/* ---- precalc, one slice at a time (frame/frame.h drives it) */

/* Generates texture i and uploads it. */
void film_texture_build(film_gpu *gpu, int texture);
/* Builds object i's mesh (nothing for objects without one). */
void film_object_build(film_gpu *gpu, int object);
void film_world_gpu_free(film_gpu *gpu);

/* ---- objects (world/objects.c) */

/* Makes every object's model and resets its state: film time 0. */
void film_objects_reset(film_world *world);
/* Switches the objects of a setting on and the others off (a story beat
 * begins). */
void film_objects_set_scene(film_world *world, story_setting setting);
/* Eases the weather one step towards its target: snow, wind, the flag. */
void film_weather_step(film_world *world, float dt);
/* Rewrites the meshes the simulation moves; once per frame, before the
 * passes. */
void film_objects_update(const film_world *world, const film_gpu *gpu);
/* Draws the objects that are on, through the renderer's current pass. */
void film_objects_draw(const film_world *world, const film_gpu *gpu, const scene_view *view);

#if MM_DEV
/* --object NAME: the index of the object called name, or -1. */
int film_object_find(const char *name);
const char *film_object_name(int object);
/* The world box --object frames for this object. */
model_bounds film_object_showcase_bounds(const film_world *world, int object);
#endif

#endif
