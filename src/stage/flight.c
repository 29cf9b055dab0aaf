#include "stage/flight.h"

#include <math.h>

#include "scene/plane.h"
#include "stage/land.h"
#include "story/story.h"

#define PLANE_ALTITUDE_M 38.0f
#define PLANE_CIRCLE_RADIUS_M 60.0f
#define PLANE_TURN_RAD_S 0.18f
#define PLANE_BANK_RAD 0.35f
#define PROPELLER_RAD_S 60.0f
#define PROPELLER_WIND_DOWN_S 1.5f  /* the dead engine's propeller stops */
#define NARRATOR_JUMP_SPEED_M_S 2.5f    /* out of the door, on top of the plane's speed */
#define NARRATOR_DRAG_S 0.9f            /* the air slows them in this long */
#define NARRATOR_SCALE 1.0f             /* the figure (scene/figure.h) is built life-size */

float stage_plane_yaw_at(float seconds)
{
    return PLANE_TURN_RAD_S * seconds + MM_PI * 0.5f;
}

/* The bank is a roll about the flight direction, applied inside. */
mat4 stage_plane_matrix_at(float seconds)
{
    float heading = PLANE_TURN_RAD_S * seconds;
    vec3 at = vec3_make(STAGE_CLEARING_X + sinf(heading) * PLANE_CIRCLE_RADIUS_M,
                        stage_ground_height(STAGE_CLEARING_X, STAGE_CLEARING_Z) + PLANE_ALTITUDE_M,
                        STAGE_CLEARING_Z + cosf(heading) * PLANE_CIRCLE_RADIUS_M);
    float c = cosf(PLANE_BANK_RAD), s = sinf(PLANE_BANK_RAD);
    const mat4 roll = {{c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
    return mat4_mul(mat4_placement(at, heading + MM_PI * 0.5f, 0, 1), roll);
}

bool stage_engine_failed_at(float seconds)
{
    return seconds >= STORY_BAR_SECONDS(STORY_ENGINE_FAILS_BAR);
}

/* Full speed until the engine fails, then winding down to a standstill:
 * the angle is the integral of that speed. */
float stage_propeller_angle_at(float seconds)
{
    float fail = STORY_BAR_SECONDS(STORY_ENGINE_FAILS_BAR);
    if (seconds <= fail)
        return PROPELLER_RAD_S * seconds;
    float after = seconds - fail;
    return PROPELLER_RAD_S * (fail + PROPELLER_WIND_DOWN_S * (1 - expf(-after / PROPELLER_WIND_DOWN_S)));
}

/* Out of the door with the plane's own velocity plus a push outwards,
 * then a free fall. */
bool stage_narrator_pose_at(float seconds, mat4 *pose)
{
    float jump = STORY_BAR_SECONDS(STORY_NARRATOR_JUMPS_BAR), since = seconds - jump;
    if (since < 0)
        return false;
    plane_anchors anchors = plane_anchor_points(&(plane_desc){0});
    mat4 at_jump = stage_plane_matrix_at(jump);
    vec3 door = mat4_transform_point(&at_jump, anchors.door);
    const float *r = at_jump.m;
    vec3 out = vec3_make(r[0] * anchors.door_outward.x + r[4] * anchors.door_outward.y + r[8] * anchors.door_outward.z,
                         r[1] * anchors.door_outward.x + r[5] * anchors.door_outward.y + r[9] * anchors.door_outward.z,
                         r[2] * anchors.door_outward.x + r[6] * anchors.door_outward.y + r[10] * anchors.door_outward.z);
    /* The plane's velocity: along its nose (+z of its space), radius
     * times turn rate. */
    vec3 forward = vec3_make(r[8], r[9], r[10]);
    vec3 velocity = vec3_add(vec3_scale(forward, PLANE_CIRCLE_RADIUS_M * PLANE_TURN_RAD_S),
                             vec3_scale(out, NARRATOR_JUMP_SPEED_M_S));
    /* The air brakes a spread-eagled body: the speed out of the door dies
     * away and the fall tends to its terminal speed (linear drag), so
     * they drop below and behind the plane, not out of the picture. */
    float slowed = NARRATOR_DRAG_S * (1 - expf(-since / NARRATOR_DRAG_S));
    vec3 p = vec3_add(door, vec3_scale(velocity, slowed));
    p.y -= 9.81f * NARRATOR_DRAG_S * (since - slowed);
    *pose = mat4_placement(p, since * 3.0f, since * 2.2f, NARRATOR_SCALE);
    return true;
}
