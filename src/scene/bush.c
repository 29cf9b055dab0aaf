/* Bush skeletons and their tubes: see bush.h for the manual. */
#include "scene/bush.h"

#include "gen/noise.h"
#include "gen/random.h"

/* ---------------------------------------------------------------- tuning */
#define BUSH_DEFAULT_BRANCHES 24
#define BUSH_DEFAULT_JOINTS 8
#define BUSH_DEFAULT_SPREAD_M 0.7f
#define BUSH_DEFAULT_RADIUS 0.12f  /* fraction of the segment length */
#define BUSH_DEFAULT_GRAVITY 0.15f /* metres of sag at one metre along */
#define BUSH_DEFAULT_THICKNESS_M 0.025f
#define BUSH_MIN_JOINTS 3

/* How a branch chooses its direction: a blend of its parent's direction,
   the desc's growth direction and a random one. */
#define BUSH_FOLLOW_PARENT 0.6f
#define BUSH_FOLLOW_GROWTH 0.5f
#define BUSH_RANDOM_TURN 1.0f
#define BUSH_TRUNK_WOBBLE 0.3f
/* Each generation is this much shorter than the one it grows on, and
   individual branches vary by the random factor below. */
#define BUSH_GENERATION_LENGTH 0.72f
#define BUSH_LENGTH_MIN_FACTOR 0.6f
#define BUSH_LENGTH_MAX_FACTOR 1.0f
/* Joint noise: 1-D midpoint displacement, rough enough to kink twigs. The
   angle around the segment sweeps at most this far along a branch: a full
   turn makes corkscrews, half a turn reads as a twig. */
#define BUSH_NOISE_SMOOTHING 1.7f
#define BUSH_ANGLE_SPAN MM_PI
/* Tube radius: a child starts at this fraction of its parent's radius at
   the joint it grows from and thins to BUSH_TIP_THICKNESS of that. */
#define BUSH_CHILD_THICKNESS 0.7f
#define BUSH_TIP_THICKNESS 0.25f

/* Colours (linear RGBA): bark, and the frost it turns into on top. */
static const float bush_bark_color[4] = {0.15f, 0.11f, 0.09f, 1.0f};
static const float bush_frost_color[4] = {0.86f, 0.90f, 0.95f, 1.0f};
#define BUSH_FROST_ON_TOP 0.7f  /* frost on a face pointing straight up */
#define BUSH_FROST_AT_TIP 0.6f /* extra frost at a branch's tip */

#define BUSH_TWO_PI (2.0f * MM_PI)

/* ---------------------------------------------------------------- math */

/* sin(x) from a polynomial, so that skeletons are bit-identical on every
   C library (sinf is not). Taylor to x^9 after reduction to
   [-pi/2, pi/2]: error below 4e-6, far below what a twig shows. */
static float bush_sin(float x)
{
    float turns = x * (1.0f / BUSH_TWO_PI);
    turns -= (float)(int)(turns + (turns >= 0 ? 0.5f : -0.5f));
    x = turns * BUSH_TWO_PI;
    if (x > 0.5f * MM_PI)
        x = MM_PI - x;
    else if (x < -0.5f * MM_PI)
        x = -MM_PI - x;
    float x2 = x * x;
    return x * (1 + x2 * (-1.0f / 6 + x2 * (1.0f / 120 + x2 * (-1.0f / 5040 + x2 * (1.0f / 362880)))));
}

static float bush_cos(float x)
{
    return bush_sin(x + 0.5f * MM_PI);
}

/* Two unit vectors perpendicular to axis (unit) and to each other. */
static void bush_perpendicular_basis(vec3 axis, vec3 *u, vec3 *v)
{
    vec3 helper = fabsf(axis.y) < 0.9f ? vec3_make(0, 1, 0) : vec3_make(1, 0, 0);
    *u = vec3_normalize(vec3_cross(axis, helper));
    *v = vec3_cross(axis, *u);
}

/* A uniformly distributed random direction (rejection from the cube). */
static vec3 bush_random_direction(rng_state *rng)
{
    for (;;) {
        /* One draw a statement: the order of a call's arguments is the
         * compiler's choice (GCC's was z, y, x; Clang's is x, y, z). */
        float z = rng_float(rng, -1, 1), y = rng_float(rng, -1, 1), x = rng_float(rng, -1, 1);
        vec3 p = vec3_make(x, y, z);
        float length_squared = vec3_dot(p, p);
        if (length_squared > 0.01f && length_squared <= 1)
            return vec3_normalize(p);
    }
}

static uint64_t bush_next_seed(rng_state *rng)
{
    uint64_t high = rng_next_u32(rng);
    return high << 32 | rng_next_u32(rng);
}

/* ---------------------------------------------------------------- skeleton */

/* Places the joints of one branch between start and target (thesis 4.5). */
static void bush_lay_joints(bush_branch *branch, int joint_count, vec3 start, float start_radius,
                            float wander, float gravity, rng_state *rng)
{
    float distance_noise[BUSH_MAX_JOINTS], angle_noise[BUSH_MAX_JOINTS];
    noise_desc noise = {.dims = 1, .size = {joint_count}, .smoothing = BUSH_NOISE_SMOOTHING};
    noise.seed = bush_next_seed(rng);
    noise_generate(&noise, distance_noise);
    noise_normalize(distance_noise, (size_t)joint_count, 0, 1);
    noise.seed = bush_next_seed(rng);
    noise_generate(&noise, angle_noise);
    noise_normalize(angle_noise, (size_t)joint_count, 0, BUSH_ANGLE_SPAN);

    vec3 segment = vec3_sub(branch->target, start);
    float length = vec3_length(segment);
    vec3 axis = vec3_scale(segment, 1.0f / length), u, v;
    bush_perpendicular_basis(axis, &u, &v);

    branch->joints[0] = start;
    branch->joint_radius[0] = start_radius;
    for (int k = 1; k < joint_count; k++) {
        float t = (float)k / (float)(joint_count - 1);
        /* 4t(1-t) keeps both ends on the segment, so the branch leaves its
           parent exactly at the joint and reaches its target. */
        float distance = wander * length * distance_noise[k] * 4 * t * (1 - t);
        float angle = angle_noise[k];
        vec3 around = vec3_add(vec3_scale(u, bush_cos(angle)), vec3_scale(v, bush_sin(angle)));
        vec3 joint = vec3_add(vec3_lerp(start, branch->target, t), vec3_scale(around, distance));
        float along = t * length;
        joint.y -= gravity * along * along;
        branch->joints[k] = joint;
        branch->joint_radius[k] = start_radius * (1 - (1 - BUSH_TIP_THICKNESS) * t);
    }
}

void bush_generate(const bush_desc *desc, bush *out)
{
    int branch_count = desc->branch_count > 0 ? desc->branch_count : BUSH_DEFAULT_BRANCHES;
    if (branch_count > BUSH_MAX_BRANCHES)
        branch_count = BUSH_MAX_BRANCHES;
    int joint_count = desc->joint_count > 0 ? desc->joint_count : BUSH_DEFAULT_JOINTS;
    if (joint_count < BUSH_MIN_JOINTS)
        joint_count = BUSH_MIN_JOINTS;
    if (joint_count > BUSH_MAX_JOINTS)
        joint_count = BUSH_MAX_JOINTS;
    float spread = desc->spread > 0 ? desc->spread : BUSH_DEFAULT_SPREAD_M;
    float wander = desc->radius > 0 ? desc->radius : BUSH_DEFAULT_RADIUS;
    float gravity = desc->gravity > 0 ? desc->gravity : desc->gravity < 0 ? 0 : BUSH_DEFAULT_GRAVITY;
    float thickness = desc->thickness > 0 ? desc->thickness : BUSH_DEFAULT_THICKNESS_M;
    vec3 growth =
        vec3_dot(desc->direction, desc->direction) > 0 ? vec3_normalize(desc->direction) : vec3_make(0, 1, 0);

    rng_state rng;
    rng_seed(&rng, desc->seed);
    out->branch_count = branch_count;
    out->joint_count = joint_count;

    bush_branch *trunk = &out->branches[0];
    trunk->parent = -1;
    trunk->parent_joint = 0;
    trunk->depth = 0;
    vec3 trunk_direction =
        vec3_normalize(vec3_add(growth, vec3_scale(bush_random_direction(&rng), BUSH_TRUNK_WOBBLE)));
    trunk->target = vec3_scale(trunk_direction, spread);
    bush_lay_joints(trunk, joint_count, vec3_make(0, 0, 0), thickness, wander, gravity, &rng);

    for (int b = 1; b < branch_count; b++) {
        bush_branch *branch = &out->branches[b];
        int parent = (int)(rng_next_u32(&rng) % (uint32_t)b);
        const bush_branch *from = &out->branches[parent];
        /* Side branches leave anywhere but the very tip; the trunk may
           also sprout at its root, which makes a shrub of several stems. */
        int joint = parent == 0 ? (int)(rng_next_u32(&rng) % (uint32_t)(joint_count - 1))
                                : 1 + (int)(rng_next_u32(&rng) % (uint32_t)(joint_count - 2));
        branch->parent = parent;
        branch->parent_joint = joint;
        branch->depth = from->depth + 1;

        /* Directions come from the targets, not the sagging joints, so
           gravity bends a bush without changing which way it grows. */
        vec3 parent_axis = vec3_normalize(vec3_sub(from->target, from->joints[0]));
        vec3 direction =
            vec3_add(vec3_scale(parent_axis, BUSH_FOLLOW_PARENT), vec3_scale(growth, BUSH_FOLLOW_GROWTH));
        direction = vec3_add(direction, vec3_scale(bush_random_direction(&rng), BUSH_RANDOM_TURN));
        /* Never against the growth direction: a shrub's twigs do not dig
           into the ground, a bolt's strokes do not climb back up. */
        float against = vec3_dot(direction, growth);
        if (against < 0)
            direction = vec3_sub(direction, vec3_scale(growth, 2 * against));
        if (vec3_dot(direction, direction) < 1e-6f)
            direction = growth;
        direction = vec3_normalize(direction);

        float length = spread * rng_float(&rng, BUSH_LENGTH_MIN_FACTOR, BUSH_LENGTH_MAX_FACTOR);
        for (int generation = 0; generation < branch->depth; generation++)
            length *= BUSH_GENERATION_LENGTH;

        vec3 start = from->joints[joint];
        branch->target = vec3_add(start, vec3_scale(direction, length));
        bush_lay_joints(branch, joint_count, start, from->joint_radius[joint] * BUSH_CHILD_THICKNESS, wander,
                        gravity, &rng);
    }
}

/* ---------------------------------------------------------------- tubes */

static void bush_frosted_color(vec3 normal, float along, float out[4])
{
    float frost = (normal.y > 0 ? normal.y * BUSH_FROST_ON_TOP : 0) + along * BUSH_FROST_AT_TIP;
    if (frost > 1)
        frost = 1;
    for (int c = 0; c < 4; c++)
        out[c] = bush_bark_color[c] + (bush_frost_color[c] - bush_bark_color[c]) * frost;
}

static void bush_build_branch(const bush_branch *branch, int joint_count, geometry *g)
{
    const vec3 *joints = branch->joints;
    int ring_count = joint_count - 1; /* the last joint is the tip's apex */
    uint32_t first = (uint32_t)g->vertex_count;
    vec3 tangent = vec3_normalize(vec3_sub(joints[1], joints[0])), normal, binormal;
    bush_perpendicular_basis(tangent, &normal, &binormal);
    float color[4];

    for (int k = 0; k < ring_count; k++) {
        tangent = vec3_normalize(vec3_sub(joints[k + 1], joints[k > 0 ? k - 1 : 0]));
        /* Parallel transport: carry the previous frame's normal over, so
           the rings do not twist around the branch. */
        vec3 carried = vec3_sub(normal, vec3_scale(tangent, vec3_dot(normal, tangent)));
        if (vec3_dot(carried, carried) > 1e-6f)
            normal = vec3_normalize(carried);
        else
            bush_perpendicular_basis(tangent, &normal, &binormal); /* the branch doubled back */
        binormal = vec3_cross(tangent, normal);
        float along = (float)k / (float)(joint_count - 1);
        for (int side = 0; side < BUSH_TUBE_SIDES; side++) {
            float angle = BUSH_TWO_PI * (float)side / BUSH_TUBE_SIDES;
            vec3 out = vec3_add(vec3_scale(normal, bush_cos(angle)), vec3_scale(binormal, bush_sin(angle)));
            bush_frosted_color(out, along, color);
            geometry_vertex(g, vec3_add(joints[k], vec3_scale(out, branch->joint_radius[k])), out, color);
        }
    }
    vec3 tip_direction = vec3_normalize(vec3_sub(joints[joint_count - 1], joints[joint_count - 2]));
    bush_frosted_color(tip_direction, 1, color);
    uint32_t apex = geometry_vertex(g, joints[joint_count - 1], tip_direction, color);

    for (int k = 0; k + 1 < ring_count; k++)
        for (int side = 0; side < BUSH_TUBE_SIDES; side++) {
            int next = (side + 1) % BUSH_TUBE_SIDES;
            uint32_t a = first + (uint32_t)(k * BUSH_TUBE_SIDES + side);
            uint32_t b = first + (uint32_t)(k * BUSH_TUBE_SIDES + next);
            uint32_t c = b + BUSH_TUBE_SIDES, d = a + BUSH_TUBE_SIDES;
            geometry_triangle(g, a, b, c);
            geometry_triangle(g, a, c, d);
        }
    uint32_t last_ring = first + (uint32_t)((ring_count - 1) * BUSH_TUBE_SIDES);
    for (int side = 0; side < BUSH_TUBE_SIDES; side++)
        geometry_triangle(g, last_ring + (uint32_t)side, last_ring + (uint32_t)((side + 1) % BUSH_TUBE_SIDES),
                          apex);
}

void bush_build_geometry(const bush *shrub, geometry *g)
{
    for (int b = 0; b < shrub->branch_count; b++)
        bush_build_branch(&shrub->branches[b], shrub->joint_count, g);
}
