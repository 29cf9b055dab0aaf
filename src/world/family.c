/* family.c — the drawing helpers every object family uses. */
#include "world/family.h"

#include <math.h>

void world_draw_mesh(const model *m, const model_frame *frame, int object, const render_material *material)
{
    mat4 placement = model_matrix(m);
    render_mesh(&frame->gpu->meshes[object], &placement, material);
}

float world_label_yaw(vec3 at, const scene_view *view)
{
    return atan2f(view->camera.x - at.x, view->camera.z - at.z);
}
