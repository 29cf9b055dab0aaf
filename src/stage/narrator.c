#include "stage/narrator.h"

#include <math.h>
#include <string.h>

#include "stage/flight.h"
#include "stage/land.h"
#include "story/story.h"

#define NARRATOR_STRIDE_HZ 0.9f         /* strides a second, each two steps */
#define NARRATOR_STRIDE_RAD 0.42f       /* a leg's swing forward and back */
#define NARRATOR_ARM_SWING_RAD 0.32f
#define NARRATOR_TUMBLE_YAW_RAD_S 1.3f  /* the narrator turns over in the memory... */
#define NARRATOR_TUMBLE_PITCH_RAD_S 2.1f
#define NARRATOR_LYING_PELVIS_M 0.13f   /* on the back: the pelvis this far up */
#define NARRATOR_SLIP_PITCH_RAD (-1.1f) /* thrown back on the ice, */
#define NARRATOR_SLIP_PELVIS_M 0.3f     /* nearly down on it */
#define NARRATOR_FACE_MOVING_M_S 0.4f   /* faster than this, they face the way they go */
#define NARRATOR_DEG_TO_RAD (MM_PI / 180.0f)
#define NARRATOR_TURN_WINDOW_S 1.2f     /* the heading looks this far back and ahead */
#define NARRATOR_LOOK_RAD 0.9f          /* looking round: this far either way of the key's yaw, */
#define NARRATOR_LOOK_RAD_S 0.5f        /* slowly */
#define NARRATOR_BRAVING_PITCH_RAD 0.42f /* bent into the blizzard's wind */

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

/* In the air the figure flies a smooth line, not the bumps of the ground
 * below: a run of keys that starts airborne is curved through heights
 * over the sea, each key's resolved on the ground at its place. On foot
 * the figure's heights are above the ground wherever it is; the carrier a
 * camera rides on keeps to a curve through the ground at the keys, which
 * neither shakes on the terrain's facets nor dips when the figure does. */
typedef enum narrator_heights {
    NARRATOR_OVER_SEA,          /* airborne: ground at the key + the key's height */
    NARRATOR_ABOVE_GROUND,      /* on foot: the key's height, the ground added later */
    NARRATOR_CARRIER_ON_FOOT,   /* on foot: the ground at the key */
} narrator_heights;

static bool narrator_airborne(story_pose pose)
{
    return pose == STORY_POSE_HANGING || pose == STORY_POSE_FALLING || pose == STORY_POSE_TUMBLING;
}

static vec3 narrator_key_place(int k, narrator_heights heights)
{
    const float *at = story_narrator_keys[k].at;
    float floor = heights != NARRATOR_ABOVE_GROUND ? stage_floor_height(at[0], at[2]) : 0;
    return vec3_make(at[0], floor + (heights != NARRATOR_CARRIER_ON_FOOT ? at[1] : 0), at[2]);
}

/* The run of keys t falls in: from the last cut at or before t to the key
 * before the next cut; and the key in force. */
typedef struct narrator_run {
    int first, key, last;
} narrator_run;

static narrator_run narrator_run_at(float seconds)
{
    narrator_run run = {0, 0, 0};
    while (run.key + 1 < story_narrator_key_count && narrator_key_seconds(run.key + 1) <= seconds) {
        run.key++;
        if (story_narrator_keys[run.key].cut)
            run.first = run.key;
    }
    run.last = run.key;
    while (run.last + 1 < story_narrator_key_count && !story_narrator_keys[run.last + 1].cut)
        run.last++;
    return run;
}

static vec3 narrator_key_tangent(int k, const narrator_run *run, narrator_heights heights)
{
    int before = k > run->first ? k - 1 : k, after = k < run->last ? k + 1 : k;
    if (before == after)
        return vec3_make(0, 0, 0);
    return vec3_scale(vec3_sub(narrator_key_place(after, heights), narrator_key_place(before, heights)),
                      1.0f / (narrator_key_seconds(after) - narrator_key_seconds(before)));
}

/* The run's curve at t, held at its ends. */
static vec3 narrator_curve_at(const narrator_run *run, float seconds, narrator_heights heights)
{
    float t_first = narrator_key_seconds(run->first), t_last = narrator_key_seconds(run->last);
    seconds = fminf(fmaxf(seconds, t_first), t_last);
    int k = run->first;
    while (k < run->last && narrator_key_seconds(k + 1) <= seconds)
        k++;
    if (k == run->last)
        return narrator_key_place(k, heights);
    float t0 = narrator_key_seconds(k), span = narrator_key_seconds(k + 1) - t0;
    return stage_curve_point(narrator_key_place(k, heights), narrator_key_tangent(k, run, heights),
                             narrator_key_place(k + 1, heights), narrator_key_tangent(k + 1, run, heights),
                             (seconds - t0) / span, span);
}

/* Facing the way of a horizontal motion dx, dz once it is faster than
 * `brisk`; slowing to a stop, turning to the key's yaw. */
static float narrator_facing(float keys_yaw, float dx, float dz, float brisk)
{
    float moving = fminf(sqrtf(dx * dx + dz * dz) / brisk, 1);
    moving = moving * moving * (3 - 2 * moving);
    if (moving <= 0)
        return keys_yaw;
    float turn = atan2f(dx, dz) - keys_yaw;
    turn -= 2 * MM_PI * floorf((turn + MM_PI) / (2 * MM_PI));
    return keys_yaw + moving * turn;
}

/* Each pose's limbs (figure.h), and how far each limb beats to and fro
 * about them: the stride walking, the wind falling, the flailing of the
 * tumble. */
static const figure_pose narrator_poses[] = {
    [STORY_POSE_JUMPING] = {.arm_spread = 1.9f, .arm_swing = 0.2f, .leg_spread = 0.45f},
    [STORY_POSE_HANGING] = {.arm_spread = 2.75f, .leg_lift = 0.15f, .canopy = 1},
    [STORY_POSE_FALLING] = {.arm_spread = 1.9f, .arm_swing = 0.2f, .leg_spread = 0.45f},
    [STORY_POSE_STANDING] = {.arm_spread = 0.12f},
    [STORY_POSE_WALKING] = {.arm_spread = 0.1f},
    [STORY_POSE_SLIPPING] = {.arm_spread = 2.4f, .arm_lift = 0.5f, .leg_spread = 0.25f, .leg_lift = 0.9f},
    [STORY_POSE_STEPPING] = {.arm_spread = 0.5f, .leg_swing = 0.55f},
    [STORY_POSE_TUMBLING] = {.arm_spread = 1.6f, .leg_spread = 0.5f},
    [STORY_POSE_LYING] = {.arm_spread = 1.3f, .leg_spread = 0.3f},
    [STORY_POSE_SITTING] = {.arm_spread = 0.35f, .arm_lift = -0.55f, .leg_spread = 0.2f, .leg_lift = 1.45f},
    [STORY_POSE_LOOKING] = {.arm_spread = 0.3f, .arm_swing = 1.25f, .arm_lift = 1.25f},
    [STORY_POSE_BRAVING] = {.arm_spread = 0.3f, .arm_swing = 1.2f, .arm_lift = 1.1f},
};
static const figure_pose narrator_beats[] = {
    [STORY_POSE_JUMPING] = {.arm_spread = 0.12f, .leg_swing = 0.15f},
    [STORY_POSE_HANGING] = {.leg_swing = 0.12f},
    [STORY_POSE_FALLING] = {.arm_spread = 0.12f, .leg_swing = 0.15f},
    [STORY_POSE_WALKING] = {.arm_swing = NARRATOR_ARM_SWING_RAD, .leg_swing = NARRATOR_STRIDE_RAD},
    [STORY_POSE_TUMBLING] = {.arm_spread = 0.5f, .arm_swing = 0.4f, .leg_spread = 0.3f, .leg_swing = 0.4f},
    [STORY_POSE_LOOKING] = {.arm_spread = 0.25f},
    [STORY_POSE_BRAVING] = {.arm_swing = 0.15f, .leg_swing = NARRATOR_STRIDE_RAD},
};

/* The figure's limbs for a pose at film time t: every field of the
 * pose is a float (figure.h), each beating by its own amount. */
static figure_pose narrator_figure(story_pose pose, float seconds)
{
    enum { FIELDS = sizeof(figure_pose) / sizeof(float) };
    float limbs[FIELDS], swing[FIELDS] = {0};
    memcpy(limbs, &narrator_poses[pose], sizeof limbs);
    if ((size_t)pose < sizeof narrator_beats / sizeof narrator_beats[0])
        memcpy(swing, &narrator_beats[pose], sizeof swing);
    float beat = sinf(seconds * 2 * MM_PI * NARRATOR_STRIDE_HZ);
    for (int i = 0; i < FIELDS; i++)
        limbs[i] += swing[i] * beat;
    figure_pose posed;
    memcpy(&posed, limbs, sizeof posed);
    return posed;
}

stage_narrator stage_narrator_at(float seconds)
{
    narrator_run run = narrator_run_at(seconds);
    story_pose pose = story_narrator_keys[run.key].pose;
    stage_narrator n = {.shown = pose != STORY_POSE_HIDDEN,
                        .walking = pose == STORY_POSE_WALKING || pose == STORY_POSE_BRAVING,
                        .pose = narrator_figure(pose, seconds)};
    /* Out of the plane's door; a camera falling with them keeps the
     * plane's heading at the jump and leaves the tumble out. */
    if (pose == STORY_POSE_JUMPING && stage_narrator_pose_at(seconds, &n.placement)) {
        vec3 at = vec3_make(n.placement.m[12], n.placement.m[13], n.placement.m[14]);
        n.carrier = mat4_placement(at, stage_plane_yaw_at(STORY_BAR_SECONDS(STORY_NARRATOR_JUMPS_BAR)), 0, 1);
        return n;
    }
    bool airborne = narrator_airborne(story_narrator_keys[run.first].pose);
    vec3 path = narrator_curve_at(&run, seconds, airborne ? NARRATOR_OVER_SEA : NARRATOR_ABOVE_GROUND);
    /* They face the way they go over a window of time (its points far
     * apart, so float rounding cannot shake the heading), which also
     * turns them smoothly where the path's curvature changes at a key;
     * slowing to a stop, they turn to the key's yaw. */
    vec3 before = narrator_curve_at(&run, seconds - NARRATOR_TURN_WINDOW_S, NARRATOR_OVER_SEA);
    vec3 after = narrator_curve_at(&run, seconds + NARRATOR_TURN_WINDOW_S, NARRATOR_OVER_SEA);
    float yaw = narrator_facing(story_narrator_keys[run.key].yaw_deg * NARRATOR_DEG_TO_RAD, after.x - before.x,
                                after.z - before.z,
                                NARRATOR_FACE_MOVING_M_S * 2 * NARRATOR_TURN_WINDOW_S);
    float pitch = 0;
    float pelvis = FIGURE_LEG_M;
    switch (pose) {
    case STORY_POSE_LOOKING:
        yaw += NARRATOR_LOOK_RAD * sinf(seconds * NARRATOR_LOOK_RAD_S);
        pelvis = 0;
        break;
    case STORY_POSE_BRAVING:
        pitch = NARRATOR_BRAVING_PITCH_RAD;
        /* fall through */
    case STORY_POSE_STANDING:
    case STORY_POSE_WALKING:
    case STORY_POSE_STEPPING:
        pelvis = 0;     /* the lower sole on the ground, below */
        break;
    case STORY_POSE_LYING:
        pelvis = NARRATOR_LYING_PELVIS_M;
        pitch = -MM_PI * 0.5f;
        break;
    case STORY_POSE_SLIPPING:
        pelvis = NARRATOR_SLIP_PELVIS_M;
        pitch = NARRATOR_SLIP_PITCH_RAD;
        break;
    case STORY_POSE_TUMBLING:
        yaw += seconds * NARRATOR_TUMBLE_YAW_RAD_S;
        pitch = seconds * NARRATOR_TUMBLE_PITCH_RAD_S;
        break;
    default:
        break;
    }
    float base = airborne ? path.y : stage_floor_height(path.x, path.z) + path.y;
    if (pelvis == 0) {
        /* On their feet: the lower sole on the ground under it, not under
         * the pelvis, on a slope (a boot's toe or heel sinks a little into
         * the snow), bent forward or not. */
        figure_skeleton bones = figure_skeleton_of(&n.pose);
        mat4 turned = mat4_placement(vec3_make(path.x, 0, path.z), yaw, pitch, 1);
        vec3 soles[2] = {mat4_transform_point(&turned, bones.sole[0]), mat4_transform_point(&turned, bones.sole[1])};
        vec3 sole = soles[soles[1].y < soles[0].y];
        pelvis = -sole.y;
        base = stage_floor_height(sole.x, sole.z) + path.y;
    }
    n.placement = mat4_placement(vec3_make(path.x, base + pelvis, path.z), yaw, pitch, 1);
    vec3 carried = narrator_curve_at(&run, seconds, airborne ? NARRATOR_OVER_SEA : NARRATOR_CARRIER_ON_FOOT);
    n.carrier = mat4_placement(vec3_make(carried.x, carried.y + FIGURE_LEG_M, carried.z), yaw, 0, 1);
    return n;
}
