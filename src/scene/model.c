#include "scene/model.h"

model model_make(const model_class *kind, model_bounds bounds)
{
    return (model){.kind = kind, .scale = 1, .draw_enabled = true, .step_enabled = true,
                   .bounds = bounds};
}

void model_place(model *m, vec3 position)
{
    m->position = position;
}

void model_move(model *m, vec3 delta)
{
    m->position = vec3_add(m->position, delta);
}

void model_rotate(model *m, float yaw, float pitch)
{
    m->yaw += yaw;
    m->pitch += pitch;
}

void model_set_scale(model *m, float scale)
{
    m->scale = scale;
}

mat4 model_matrix(const model *m)
{
    return mat4_placement(m->position, m->yaw, m->pitch, m->scale);
}

model_bounds model_world_bounds(const model *m)
{
    mat4 t = model_matrix(m);
    model_bounds world = {{1e30f, 1e30f, 1e30f}, {-1e30f, -1e30f, -1e30f}};
    for (int corner = 0; corner < 8; corner++) {
        vec3 p = vec3_make(corner & 1 ? m->bounds.max.x : m->bounds.min.x,
                           corner & 2 ? m->bounds.max.y : m->bounds.min.y,
                           corner & 4 ? m->bounds.max.z : m->bounds.min.z);
        vec3 w = mat4_transform_point(&t, p);
        world.min = vec3_make(fminf(world.min.x, w.x), fminf(world.min.y, w.y), fminf(world.min.z, w.z));
        world.max = vec3_make(fmaxf(world.max.x, w.x), fmaxf(world.max.y, w.y), fmaxf(world.max.z, w.z));
    }
    return world;
}

bool model_bounds_visible(model_bounds world, const mat4 *view_projection)
{
    /* Clip space: a point is inside when -w <= x, y, z <= w. The box is
     * outside when all 8 corners fail the same one of those 6 tests. */
    const float *a = view_projection->m;
    unsigned outside_all = 0x3f;
    for (int corner = 0; corner < 8; corner++) {
        float x = corner & 1 ? world.max.x : world.min.x;
        float y = corner & 2 ? world.max.y : world.min.y;
        float z = corner & 4 ? world.max.z : world.min.z;
        float clip[4];
        for (int row = 0; row < 4; row++)
            clip[row] = a[row] * x + a[4 + row] * y + a[8 + row] * z + a[12 + row];
        unsigned outside = 0;
        for (int axis = 0; axis < 3; axis++) {
            outside |= (clip[axis] < -clip[3]) << (axis * 2);
            outside |= (clip[axis] > clip[3]) << (axis * 2 + 1);
        }
        outside_all &= outside;
    }
    return outside_all == 0;
}

void models_reset(model *models, int count, void *world)
{
    for (int i = 0; i < count; i++)
        if (models[i].kind->reset)
            models[i].kind->reset(&models[i], world);
}

void models_step(model *models, int count, float dt, void *world)
{
    for (int i = 0; i < count; i++)
        if (models[i].step_enabled && models[i].kind->step)
            models[i].kind->step(&models[i], dt, world);
}

int models_draw(const model *models, int count, const scene_view *view, const model_frame *frame)
{
    int drawn = 0;
    for (int i = 0; i < count; i++) {
        const model *m = &models[i];
        if (!m->draw_enabled || !m->kind->draw)
            continue;
        if (!model_bounds_visible(model_world_bounds(m), &view->view_projection))
            continue;
        m->kind->draw(m, view, frame);
        drawn++;
    }
    return drawn;
}

void models_free(model *models, int count)
{
    for (int i = 0; i < count; i++)
        if (models[i].kind->free)
            models[i].kind->free(&models[i]);
}
