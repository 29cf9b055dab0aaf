/* objects.h — the film's objects as one table (objects.c): make their
 * models, switch them on and off by setting, build their meshes, update
 * and draw them. The objects themselves are the families' (family.h). */
#ifndef MM_WORLD_OBJECTS_H
#define MM_WORLD_OBJECTS_H

#include "story/story.h"
#include "world/state.h"

/* Builds object i's mesh (nothing for objects without one). */
void film_object_build(film_gpu *gpu, int object);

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
