/* narrator.h — where the narrator is and how they hold themselves, as a
 * function of film time over the story's narrator keys (story/story.h).
 *
 * The figure glides through the keys' places on a cubic Hermite curve
 * (the camera's, camera.h), its heights above the snow or the ice
 * resolved on the film's terrain wherever it is, so a walker's feet stay
 * on the ground between keys; it faces the way it moves. The pose of the
 * key in force shapes the figure (scene/figure.h), animated in time: a
 * stride, the tumble. Before the flight the path is the jump from the
 * plane (stage/flight.h).
 *
 *     stage_narrator n = stage_narrator_at(t);
 *     if (n.shown) draw the figure posed n.pose at n.placement;
 *     // a camera riding along: n.carrier (no tumble in it)
 */
#ifndef MM_STAGE_NARRATOR_H
#define MM_STAGE_NARRATOR_H

#include <stdbool.h>

#include "core/mathlib.h"
#include "scene/figure.h"

typedef struct stage_narrator {
    bool shown;
    bool walking;       /* on foot and moving: leaving footprints */
    figure_pose pose;
    mat4 placement;     /* figure space to the map, tumble and fall included */
    mat4 carrier;       /* the pelvis and the heading only: x left, y up, z ahead */
} stage_narrator;

stage_narrator stage_narrator_at(float seconds);

/* The cubic Hermite curve from p0 (tangent m0, per second) to p1 (m1)
 * over span seconds, at u in 0..1: the curve camera and narrator share. */
vec3 stage_curve_point(vec3 p0, vec3 m0, vec3 p1, vec3 m1, float u, float span);

#endif
