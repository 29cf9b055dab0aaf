/* state.h — the types of the film's world (world/world.h says how it
 * runs): the objects' and textures' ids, the simulated state, the GPU
 * resources. Types only, so every layer of world/ can share them. */
#ifndef MM_WORLD_STATE_H
#define MM_WORLD_STATE_H

#include <stdbool.h>
#include <stdint.h>

#include "config.h"
#include "core/calendar.h"
#include "core/clock.h"
#include "gfx/gfx.h"
#include "scene/binary_rain.h"
#include "scene/flag.h"
#include "scene/model.h"
#include "scene/smoke.h"
#include "scene/snow.h"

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
    FILM_OBJECT_SIGNPOST,       /* CHALET ->, where the narrator comes down */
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

#if MM_DEV
/* What the colour passes drew in view within FILM_CENSUS_RADIUS_M of the
 * camera: the thin features whose thinning or culling must not show
 * (film_census_take, world.h). */
#define FILM_CENSUS_RADIUS_M 60.0f
typedef struct film_census {
    int grass_tufts, bushes, snowflakes;
} film_census;
#endif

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

#endif
