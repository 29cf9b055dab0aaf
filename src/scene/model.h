/* model.h — the uniform model interface (SPEC 3.12).
 *
 * Every object in a scene is a model: it can be reset to film time 0,
 * stepped by the fixed dt, drawn, placed (position, yaw, pitch, uniform
 * scale), switched on and off for drawing and for stepping, and freed; it
 * has an axis-aligned bounding box in its own space. Its behaviour lives
 * behind a `model_class` of function pointers, as in the thesis' SModel.
 *
 * Two kinds of data, kept apart so the simulated world stays plain data
 * that can be reset, compared and stepped without a GPU:
 *   world    what changes (particles, cloth, positions): passed to reset and
 *            step as the owner's world struct, which the class knows;
 *   frame    what a draw needs besides the view (the owner's world and its
 *            GPU resources): a model_frame, a struct the owner defines and
 *            scene code passes on without looking in.
 *
 *     static const model_class flag_class = {MODEL_NAME("flag") flag_reset, flag_step, flag_draw, flag_free};
 *     model flag = model_make(&flag_class, flag_bounds);
 *     model_place(&flag, vec3_make(12, 3, -40));
 *     ...
 *     models_step(scene, count, CLOCK_DT_SECONDS, &world);   // one call for the list
 *     models_draw(scene, count, &view, &frame);     // skips what the camera cannot see
 *
 * Stepping belongs to the fixed-step world: a model's state after n steps
 * from reset is the same whatever the frame rate, so stills and seeks agree.
 * Any callback may be 0 for objects that do not need it.
 */
#ifndef MM_SCENE_MODEL_H
#define MM_SCENE_MODEL_H

#include <stdbool.h>

#include "core/mathlib.h"

typedef struct model_bounds {
    vec3 min, max;
} model_bounds;

/* What a model's draw needs to know about the frame being drawn. */
typedef struct scene_view {
    mat4 view_projection;
    vec3 camera;
    vec3 sun_direction;     /* towards the sun, unit length */
    vec3 horizon;           /* fog colour: the sky at the horizon */
    float fog_density;      /* per metre */
    float time_seconds;     /* film time, for animated textures */
} scene_view;

typedef struct model model;
/* Defined by the owner of the models (world/objects.h). */
typedef struct model_frame model_frame;

/* The name is read only by the dev build's --object, so the release keeps
 * neither the texts nor the field: initialise it with MODEL_NAME("flag"). */
#if MM_DEV
#define MODEL_NAME(text) text,
#else
#define MODEL_NAME(text)
#endif

typedef struct model_class {
#if MM_DEV
    const char *name;
#endif
    void (*reset)(model *m, void *world);
    void (*step)(model *m, float dt, void *world);
    void (*draw)(const model *m, const scene_view *view, const model_frame *frame);
    void (*free)(model *m);
} model_class;

struct model {
    const model_class *kind;
    vec3 position;
    float yaw, pitch, scale;
    bool draw_enabled, step_enabled;
    model_bounds bounds;    /* in model space */
};

model model_make(const model_class *kind, model_bounds bounds);

void model_place(model *m, vec3 position);
void model_move(model *m, vec3 delta);
void model_rotate(model *m, float yaw, float pitch);
void model_set_scale(model *m, float scale);

/* Model space to world space: translate, rotate about y then x, scale. */
mat4 model_matrix(const model *m);

/* The model's box in world space (the box of its transformed corners). */
model_bounds model_world_bounds(const model *m);

/* True unless the box lies wholly outside one plane of the view frustum of
 * view_projection; conservative, so it never hides a visible object. */
bool model_bounds_visible(model_bounds world, const mat4 *view_projection);

/* The "map" functions: one operation over a list of models. */
void models_reset(model *models, int count, void *world);
void models_step(model *models, int count, float dt, void *world);
/* Returns how many were drawn (the rest were off or outside the view). */
int models_draw(const model *models, int count, const scene_view *view, const model_frame *frame);
void models_free(model *models, int count);

#endif
