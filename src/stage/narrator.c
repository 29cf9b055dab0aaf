#include "stage/narrator.h"

#include <math.h>

#include "stage/flight.h"
#include "stage/land.h"
#include "story/story.h"

#define NARRATOR_STRIDE_HZ 0.9f         /* strides a second, each two steps */
#define NARRATOR_STRIDE_RAD 0.42f       /* a leg's swing forward and back */
#define NARRATOR_ARM_SWING_RAD 0.32f
#define NARRATOR_TUMBLE_YAW_RAD_S 0.9f  /* the narrator turns over in the memory... */
#define NARRATOR_TUMBLE_PITCH_RAD_S 2.1f
#define NARRATOR_LYING_PELVIS_M 0.13f   /* on the back: the pelvis this far up */
#define NARRATOR_SLIP_PITCH_RAD (-1.1f) /* thrown back on the ice */
#define NARRATOR_FACE_MOVING_M_S 0.4f   /* slower than this, the key's yaw holds */
#define NARRATOR_DEG_TO_RAD (MM_PI / 180.0f)

vec3 stage_curve_point(vec3 p0, vec3 m0, vec3 p1, vec3 m1, float u, float span)
{
    float u2 = u * u, u3 = u2 * u;
    float h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    return vec3_add(vec3_add(vec3_scale(p0, h00), vec3_scale(m0, h10 * span)),
                    vec3_add(vec3_scale(p1, h01), vec3_scale(m1, h11 * span)));
}

static float narrator_key_seconds(int k)
{
    return STORY_BAR_SECONDS(story_narrator_keys[k].bar);
}

static vec3 narrator_key_place(int k)
{
    const float *at = story_narrator_keys[k].at;
    return vec3_make(at[0], at[1], at[2]);
}

static vec3 narrator_key_tangent(int k, int first, int last)
{
    int before = k > first ? k - 1 : k, after = k < last ? k + 1 : k;
    if (before == after)
        return vec3_make(0, 0, 0);
    return vec3_scale(vec3_sub(narrator_key_place(after), narrator_key_place(before)),
                      1.0f / (narrator_key_seconds(after) - narrator_key_seconds(before)));
}

/* The path's point (x, height above standing, z) at t, in the run of keys
 * from the last cut, with the key in force; and the yaw of the keys. */
static vec3 narrator_path_at(float seconds, int *key, float *yaw)
{
    int first = 0, k = 0;
    while (k + 1 < story_narrator_key_count && narrator_key_seconds(k + 1) <= seconds) {
        k++;
        if (story_narrator_keys[k].cut)
            first = k;
    }
    int last = k;
    while (last + 1 < story_narrator_key_count && !story_narrator_keys[last + 1].cut)
        last++;
    *key = k;
    *yaw = story_narrator_keys[k].yaw_deg * NARRATOR_DEG_TO_RAD;
    if (k == last || seconds <= narrator_key_seconds(k))
        return narrator_key_place(k);
    float t0 = narrator_key_seconds(k), span = narrator_key_seconds(k + 1) - t0;
    float u = fminf((seconds - t0) / span, 1);
    float next_yaw = story_narrator_keys[k + 1].yaw_deg * NARRATOR_DEG_TO_RAD;
    *yaw += (next_yaw - *yaw) * u;
    return stage_curve_point(narrator_key_place(k), narrator_key_tangent(k, first, last), narrator_key_place(k + 1),
                             narrator_key_tangent(k + 1, first, last), u, span);
}

/* The figure's limbs for a pose at film time t. */
static figure_pose narrator_figure(story_pose pose, float seconds)
{
    float stride = sinf(seconds * 2 * MM_PI * NARRATOR_STRIDE_HZ);
    switch (pose) {
    case STORY_POSE_HANGING:
        return (figure_pose){.arm_spread = 2.75f, .leg_swing = 0.12f * stride, .leg_lift = 0.15f, .canopy = 1};
    case STORY_POSE_STANDING:
        return (figure_pose){.arm_spread = 0.12f};
    case STORY_POSE_WALKING:
        return (figure_pose){.arm_spread = 0.1f, .arm_swing = NARRATOR_ARM_SWING_RAD * stride,
                             .leg_swing = NARRATOR_STRIDE_RAD * stride};
    case STORY_POSE_SLIPPING:
        return (figure_pose){.arm_spread = 2.4f, .arm_lift = 0.5f, .leg_lift = 0.9f, .leg_spread = 0.25f};
    case STORY_POSE_STEPPING:
        return (figure_pose){.arm_spread = 0.5f, .leg_swing = 0.55f};
    case STORY_POSE_TUMBLING:
        return (figure_pose){.arm_spread = 1.6f + 0.5f * sinf(seconds * 3.1f), .arm_swing = 0.4f * sinf(seconds * 2.3f),
                             .leg_spread = 0.5f + 0.3f * sinf(seconds * 2.3f), .leg_swing = 0.4f * sinf(seconds * 1.7f)};
    case STORY_POSE_LYING:
        return (figure_pose){.arm_spread = 1.3f, .leg_spread = 0.3f};
    default: /* jumping and falling: spread-eagled, limbs beating in the wind */
        return (figure_pose){.arm_spread = 1.9f + 0.12f * stride, .arm_swing = 0.2f, .leg_spread = 0.45f,
                             .leg_swing = 0.15f * stride};
    }
}

stage_narrator stage_narrator_at(float seconds)
{
    int key;
    float yaw;
    vec3 path = narrator_path_at(seconds, &key, &yaw);
    story_pose pose = story_narrator_keys[key].pose;
    stage_narrator n = {.shown = pose != STORY_POSE_HIDDEN, .pose = narrator_figure(pose, seconds)};
    if (pose == STORY_POSE_JUMPING && stage_narrator_pose_at(seconds, &n.placement)) {
        vec3 at = vec3_make(n.placement.m[12], n.placement.m[13], n.placement.m[14]);
        n.carrier = mat4_placement(at, stage_plane_yaw_at(seconds), 0, 1);
        return n;
    }
    /* Moving, they face the way they go. */
    const float dt = 0.05f;
    int other_key;
    float other_yaw;
    vec3 ahead = narrator_path_at(seconds + dt, &other_key, &other_yaw);
    float dx = ahead.x - path.x, dz = ahead.z - path.z;
    if (other_key == key && sqrtf(dx * dx + dz * dz) > NARRATOR_FACE_MOVING_M_S * dt)
        yaw = atan2f(dx, dz);
    float pitch = 0;
    float pelvis = FIGURE_LEG_M;
    switch (pose) {
    case STORY_POSE_STANDING:
    case STORY_POSE_WALKING:
    case STORY_POSE_STEPPING:
        pelvis = -figure_lowest_y(&n.pose);  /* the lower foot on the ground */
        break;
    case STORY_POSE_LYING:
        pelvis = NARRATOR_LYING_PELVIS_M;
        pitch = -MM_PI * 0.5f;
        break;
    case STORY_POSE_SLIPPING:
        pitch = NARRATOR_SLIP_PITCH_RAD;
        break;
    case STORY_POSE_TUMBLING:
        yaw += seconds * NARRATOR_TUMBLE_YAW_RAD_S;
        pitch = seconds * NARRATOR_TUMBLE_PITCH_RAD_S;
        break;
    default:
        break;
    }
    vec3 at = vec3_make(path.x, stage_floor_height(path.x, path.z) + pelvis + path.y, path.z);
    n.placement = mat4_placement(at, yaw, pitch, 1);
    n.carrier = mat4_placement(vec3_make(at.x, stage_floor_height(path.x, path.z) + FIGURE_LEG_M + path.y, at.z),
                               yaw, 0, 1);
    return n;
}
