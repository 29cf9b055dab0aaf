/* objects.c — the table of every object of the film: which family
 * describes it, and in which settings of the story it shows. Objects reach
 * the GPU only through the renderer (render_mesh, render_points, ...) and,
 * for meshes the simulation moves, through their update once a frame. */
#include "world/objects.h"

#include <stdlib.h>
#include <string.h>

#include "stage/land.h"
#include "world/family.h"

/* The settings an object shows in, as bits of story_setting. */
#define IN(setting) (1u << (setting))
#define IN_MOUNTAINS (IN(STORY_OUTDOOR) | IN(STORY_SKY) | IN(STORY_ARRIVAL))

typedef struct world_object_row {
    const world_object_desc *desc;
    unsigned shown_in;
} world_object_row;

static const world_object_row film_objects[FILM_OBJECT_COUNT] = {
    [FILM_OBJECT_TERRAIN] = {&world_terrain_object, IN_MOUNTAINS},
    [FILM_OBJECT_GRASS] = {&world_grass_object, IN_MOUNTAINS},
    [FILM_OBJECT_BUSHES] = {&world_bushes_object, IN_MOUNTAINS},
    [FILM_OBJECT_STONE] = {&world_stone_object, IN_MOUNTAINS},
    [FILM_OBJECT_PLANE] = {&world_plane_object, IN(STORY_SKY)},
    [FILM_OBJECT_PROPELLER] = {&world_propeller_object, IN(STORY_SKY)},
    [FILM_OBJECT_SMOKE] = {&world_smoke_object, IN(STORY_SKY)},
    [FILM_OBJECT_NARRATOR] = {&world_narrator_object, IN_MOUNTAINS | IN(STORY_VOID) | IN(STORY_LANDING)},
    [FILM_OBJECT_CUBE] = {&world_cube_object, IN(STORY_ARRIVAL)},
    [FILM_OBJECT_MEMORY_MARKER] = {&world_memory_marker_object, IN_MOUNTAINS},
    [FILM_OBJECT_SIGNPOST] = {&world_signpost_object, IN(STORY_OUTDOOR)},
    [FILM_OBJECT_FLAG_POLE] = {&world_flag_pole_object, IN_MOUNTAINS},
    [FILM_OBJECT_FLAG] = {&world_flag_object, IN_MOUNTAINS},
    [FILM_OBJECT_BINARY_RAIN] = {&world_binary_rain_object, IN(STORY_VOID) | IN(STORY_LANDING)},
    [FILM_OBJECT_DIGIT_TWO] = {&world_digit_two_object, IN(STORY_LANDING)},
    [FILM_OBJECT_ICE] = {&world_ice_object, IN_MOUNTAINS},
    [FILM_OBJECT_SNOW] = {&world_snow_object, IN_MOUNTAINS},
};

void film_objects_reset(film_world *world)
{
    for (int i = 0; i < FILM_OBJECT_COUNT; i++)
        world->models[i] = model_make(film_objects[i].desc->kind, film_objects[i].desc->bounds);
    models_reset(world->models, FILM_OBJECT_COUNT, world);
}

void film_object_build(film_gpu *gpu, int object)
{
    const world_object_desc *desc = film_objects[object].desc;
    if (!desc->build)
        return;
    /* A dry run counts the geometry; the second run fills it. */
    geometry count = geometry_make(0, 0, 0, 0);
    desc->build(&count);
    gfx_vertex *vertices = malloc(sizeof *vertices * (size_t)count.vertex_count);
    uint32_t *indices = malloc(sizeof *indices * (size_t)count.index_count);
    geometry g = geometry_make(vertices, count.vertex_count, indices, count.index_count);
    desc->build(&g);
    gpu->meshes[object] = gfx_mesh_from_geometry(&g);
    free(indices);
    if (desc->update)
        gpu->dynamic[object] = (film_dynamic_mesh){vertices, g.vertex_count};
    else
        free(vertices);
}

void film_objects_set_scene(film_world *world, story_setting setting)
{
    for (int i = 0; i < FILM_OBJECT_COUNT; i++) {
        bool on = film_objects[i].shown_in & IN(setting);
        world->models[i].draw_enabled = on;
        world->models[i].step_enabled = on;
    }
    /* On the landing the glyphs stop streaming past: the fall is over. */
    binary_rain_set_stream(&world->rain, setting == STORY_LANDING ? 0 : WORLD_RAIN_FALL_SPEED_M_S);
}

void film_objects_update(const film_world *world, const film_gpu *gpu)
{
    for (int i = 0; i < FILM_OBJECT_COUNT; i++)
        if (film_objects[i].desc->update && world->models[i].draw_enabled)
            film_objects[i].desc->update(world, gpu);
}

void film_objects_draw(const film_world *world, const film_gpu *gpu, const scene_view *view)
{
    const model_frame frame = {world, gpu};
    models_draw(world->models, FILM_OBJECT_COUNT, view, &frame);
}

#if MM_DEV
int film_object_find(const char *name)
{
    for (int i = 0; i < FILM_OBJECT_COUNT; i++)
        if (strcmp(film_objects[i].desc->kind->name, name) == 0)
            return i;
    return -1;
}

const char *film_object_name(int object)
{
    return film_objects[object].desc->kind->name;
}

model_bounds film_object_showcase_bounds(const film_world *world, int object)
{
    model_bounds box = film_objects[object].desc->showcase;
    bool unset = box.min.x == 0 && box.min.y == 0 && box.min.z == 0 && box.max.x == 0 && box.max.y == 0 &&
                 box.max.z == 0;
    if (unset)
        return model_world_bounds(&world->models[object]);
    float ground = stage_ground_height((box.min.x + box.max.x) * 0.5f, (box.min.z + box.max.z) * 0.5f);
    box.min.y += ground;
    box.max.y += ground;
    return box;
}
#endif
