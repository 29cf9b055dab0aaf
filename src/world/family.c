/* family.c — the drawing helpers every object family uses. */
#include "world/family.h"

#include <math.h>

float world_label_yaw(vec3 at, const scene_view *view)
{
    return atan2f(view->camera.x - at.x, view->camera.z - at.z);
}
