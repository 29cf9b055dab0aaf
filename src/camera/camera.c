#include "camera/camera.h"

#include <stdbool.h>

#include "stage/flight.h"
#include "stage/land.h"
#include "stage/narrator.h"
#include "story/story.h"

static float key_seconds(int key)
{
    return STORY_BAR_SECONDS(story_camera_keys[key].bar);
}

/* A key's point: on the map, x, z and a height above the ground there; in
 * a shot that follows the plane, a point in the plane's own space. */
static vec3 key_point(const float xhz[3], bool follow)
{
    if (follow)
        return vec3_make(xhz[0], xhz[1], xhz[2]);
    /* On a frozen lake the ground to stand on is the ice, not the bed. */
    const stage_land *land = stage_land_get();
    vec3 p = terrain_ground_point(&land->ground, xhz[0], xhz[2], xhz[1]);
    const ice_lake *lake = ice_lake_at(&land->ice, xhz[0], xhz[2]);
    if (lake && lake->level_m + xhz[1] > p.y)
        p.y = lake->level_m + xhz[1];
    return p;
}

/* Tangent at key k of a shot [first, last]: the slope between its
 * neighbours over their time apart (one-sided at the shot's ends). */
static vec3 key_tangent(int k, int first, int last, int target, bool follow)
{
    int before = k > first ? k - 1 : k, after = k < last ? k + 1 : k;
    if (before == after)
        return vec3_make(0, 0, 0);
    vec3 a = key_point(target ? story_camera_keys[before].target : story_camera_keys[before].eye, follow);
    vec3 b = key_point(target ? story_camera_keys[after].target : story_camera_keys[after].eye, follow);
    return vec3_scale(vec3_sub(b, a), 1.0f / (key_seconds(after) - key_seconds(before)));
}

/* A shot that follows the plane or the narrator is carried along by its
 * pose. */
static camera_pose camera_in_world(camera_pose pose, float seconds, int space)
{
    if (!space)
        return pose;
    mat4 carrier = space & STORY_FOLLOW_PLANE ? stage_plane_matrix_at(seconds) : stage_narrator_at(seconds).carrier;
    pose.eye = mat4_transform_point(&carrier, pose.eye);
    pose.target = mat4_transform_point(&carrier, pose.target);
    return pose;
}

camera_pose camera_pose_at(float seconds)
{
    /* The shot: the last cut at or before t. */
    int first = 0;
    for (int k = 0; k < story_camera_key_count; k++)
        if (story_camera_keys[k].cut && key_seconds(k) <= seconds)
            first = k;
    int last = first;
    while (last + 1 < story_camera_key_count && !story_camera_keys[last + 1].cut)
        last++;
    /* The segment [k, k + 1] of the shot holding t (clamped to the ends). */
    int k = first;
    while (k + 1 < last && key_seconds(k + 1) <= seconds)
        k++;
    camera_pose pose = {.shot = first};
    /* Whether the shot flies with the plane or the narrator. */
    int space = story_camera_keys[first].cut & (STORY_FOLLOW_PLANE | STORY_FOLLOW_NARRATOR);
    bool follow = space != 0;
    if (k == last) {
        pose.eye = key_point(story_camera_keys[k].eye, follow);
        pose.target = key_point(story_camera_keys[k].target, follow);
        return camera_in_world(pose, seconds, space);
    }
    float t0 = key_seconds(k), t1 = key_seconds(k + 1), span = t1 - t0;
    float u = span > 0 ? (seconds - t0) / span : 0;
    u = u < 0 ? 0 : u > 1 ? 1 : u;
    const story_camera_key *a = &story_camera_keys[k], *b = &story_camera_keys[k + 1];
    pose.eye = stage_curve_point(key_point(a->eye, follow), key_tangent(k, first, last, 0, follow),
                       key_point(b->eye, follow), key_tangent(k + 1, first, last, 0, follow), u, span);
    pose.target = stage_curve_point(key_point(a->target, follow), key_tangent(k, first, last, 1, follow),
                          key_point(b->target, follow), key_tangent(k + 1, first, last, 1, follow), u, span);
    pose = camera_in_world(pose, seconds, space);
    float floor = stage_floor_height(pose.eye.x, pose.eye.z) + CAMERA_MIN_CLEARANCE_M;
    if (pose.eye.y < floor)
        pose.eye.y = floor;
    return pose;
}
