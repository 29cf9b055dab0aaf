/* family.h — what the world's object families share (world/ only).
 *
 * Each family file (land_objects.c, flight_objects.c, weather_objects.c,
 * flag_objects.c, sign_objects.c) describes its objects as
 * world_object_descs; objects.c puts them in the one table, in drawing
 * order, with the settings each shows in. A family never calls the table.
 *
 * A draw function gets the model, the frame's view and the model_frame:
 * the world being drawn and its GPU resources, typed.
 */
#ifndef MM_WORLD_FAMILY_H
#define MM_WORLD_FAMILY_H

#include "render/render.h"
#include "world/state.h"

struct model_frame {
    const film_world *world;
    const film_gpu *gpu;
};

typedef struct world_object_desc {
    const model_class *kind;
    void (*build)(geometry *g);
    model_bounds bounds;
    /* A mesh the simulation moves: rewritten once per frame, before the
     * shadow and the colour pass draw it. 0 for still meshes. */
    void (*update)(const film_world *world, const film_gpu *gpu);
#if MM_DEV
    /* What --object frames, where that is not the whole bounding box (one
     * bush of the ring, say); a zero box means the bounds. Its heights are
     * metres above the ground at the box's centre. */
    model_bounds showcase;
#endif
} world_object_desc;

/* The showcase box only exists where --object does. */
#if MM_DEV
#define WORLD_SHOWCASE(...) .showcase = __VA_ARGS__
#else
#define WORLD_SHOWCASE(...)
#endif

extern const world_object_desc world_terrain_object, world_ice_object, world_grass_object, world_bushes_object,
    world_stone_object, world_plane_object, world_propeller_object, world_smoke_object, world_narrator_object,
    world_cube_object, world_memory_marker_object, world_signpost_object, world_flag_pole_object, world_flag_object,
    world_binary_rain_object, world_digit_two_object, world_snow_object;

/* Film time of the step being taken. */
static inline float world_step_seconds(const film_world *world)
{
    return (float)(world->clock.steps * MM_STEP_MS) * 0.001f;
}

/* Draws object's mesh at the model's placement. */
static inline void world_draw_mesh(const model *m, const model_frame *frame, int object,
                                   const render_material *material)
{
    mat4 placement = model_matrix(m);
    render_mesh(&frame->gpu->meshes[object], &placement, material);
}

/* The yaw that turns a label at `at` to face the camera, like an editor's
 * gizmo. */
float world_label_yaw(vec3 at, const scene_view *view);

#if MM_DEV
/* Counts one thing at `at` the colour pass draws, when it is in view and
 * near the camera (film_census_take, objects.h). */
void world_census_count(int *counter, vec3 at, const scene_view *view);
extern film_census world_census;
#else
#define world_census_count(counter, at, view) ((void)0)
#endif

/* The ones and zeros stream at this speed while the narrator falls. */
#define WORLD_RAIN_FALL_SPEED_M_S 12.0f

#endif
