/* family.c — the drawing helpers every object family uses. */
#include "world/family.h"

#include <math.h>

float world_label_yaw(vec3 at, const scene_view *view)
{
    return atan2f(view->camera.x - at.x, view->camera.z - at.z);
}

#if MM_DEV
film_census world_census;

void world_census_count(int *counter, vec3 at, const scene_view *view)
{
    if (render_current_pass() != RENDER_PASS_COLOR || vec3_length(vec3_sub(at, view->camera)) > FILM_CENSUS_RADIUS_M)
        return;
    if (model_bounds_visible((model_bounds){at, at}, &view->view_projection))
        (*counter)++;
}
#endif
