/* The narrator's figure: see figure.h for the manual. */
#include "scene/figure.h"

#include <math.h>

/* Proportions (metres, half extents of the boxes). */
#define FIGURE_TORSO_TOP_M 0.6f
#define FIGURE_TORSO_HALF vec3_make(0.19f, 0.3f, 0.11f)
#define FIGURE_HEAD_HALF 0.11f
#define FIGURE_NECK_M 0.06f
#define FIGURE_CAP_HALF_M 0.05f
#define FIGURE_SHOULDER vec3_make(0.25f, 0.54f, 0)
#define FIGURE_ARM_M 0.6f
#define FIGURE_ARM_HALF_M 0.055f
#define FIGURE_HAND_M 0.12f
#define FIGURE_HIP vec3_make(0.1f, 0, 0)
#define FIGURE_LEG_HALF_M 0.075f
#define FIGURE_BOOT_M 0.14f

static const float figure_jacket[4] = {FIGURE_JACKET_R, FIGURE_JACKET_G, FIGURE_JACKET_B, 1};
static const float figure_trousers[4] = {0.13f, 0.14f, 0.19f, 1};
static const float figure_black[4] = {0.05f, 0.05f, 0.06f, 1};
static const float figure_skin[4] = {0.82f, 0.62f, 0.5f, 1};

/* A box about centre along the orthonormal axes, half extents half. */
static void figure_box(geometry *g, vec3 centre, const vec3 axes[3], vec3 half, const float color[4])
{
    const float extent[3] = {half.x, half.y, half.z};
    for (int i = 0; i < 3; i++)
        for (int sign = -1; sign <= 1; sign += 2) {
            vec3 n = vec3_scale(axes[i], (float)sign);
            vec3 u = vec3_scale(axes[(i + 1) % 3], extent[(i + 1) % 3]);
            vec3 v = vec3_scale(axes[(i + 2) % 3], extent[(i + 2) % 3]);
            vec3 face = vec3_add(centre, vec3_scale(n, extent[i]));
            /* u x v points along axes[i]: this order turns counter-clockwise
               seen from outside on the + face; the - face reverses it. */
            const float corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
            uint32_t first = 0;
            for (int k = 0; k < 4; k++) {
                int at = sign > 0 ? k : 3 - k;
                vec3 p = vec3_add(face, vec3_add(vec3_scale(u, corner[at][0]), vec3_scale(v, corner[at][1])));
                uint32_t index = geometry_vertex(g, p, n, color);
                first = k == 0 ? index : first;
            }
            geometry_triangle(g, first, first + 1, first + 2);
            geometry_triangle(g, first, first + 2, first + 3);
        }
}

static void figure_upright_box(geometry *g, vec3 centre, vec3 half, const float color[4])
{
    const vec3 axes[3] = {vec3_make(1, 0, 0), vec3_make(0, 1, 0), vec3_make(0, 0, 1)};
    figure_box(g, centre, axes, half, color);
}

/* A limb from the joint: its length along the direction it points, then a
 * dark end (hand or boot) of end_m beyond it. */
static void figure_limb(geometry *g, vec3 joint, vec3 direction, float length, float half_width, float end_m,
                        const float color[4])
{
    vec3 axes[3];
    axes[1] = direction;
    vec3 across = vec3_cross(vec3_make(0, 0, 1), direction);
    axes[0] = vec3_length(across) > 1e-3f ? vec3_normalize(across) : vec3_make(1, 0, 0);
    axes[2] = vec3_cross(axes[0], axes[1]);
    figure_box(g, vec3_add(joint, vec3_scale(direction, length * 0.5f)), axes,
               vec3_make(half_width, length * 0.5f, half_width), color);
    figure_box(g, vec3_add(joint, vec3_scale(direction, length + end_m * 0.5f)), axes,
               vec3_make(half_width * 1.1f, end_m * 0.5f, half_width * 1.1f), figure_black);
}

/* Pointing down, turned sideways by spread (towards +x for side +1) and
 * forwards by swing. */
static vec3 figure_direction(float side, float spread, float swing)
{
    return vec3_make(side * sinf(spread), -cosf(spread) * cosf(swing), cosf(spread) * sinf(swing));
}

void figure_build_geometry(const figure_pose *pose, geometry *g)
{
    vec3 torso = FIGURE_TORSO_HALF;
    figure_upright_box(g, vec3_make(0, FIGURE_TORSO_TOP_M - torso.y, 0), torso, figure_jacket);
    float head_y = FIGURE_TORSO_TOP_M + FIGURE_NECK_M + FIGURE_HEAD_HALF;
    figure_upright_box(g, vec3_make(0, head_y, 0), vec3_make(FIGURE_HEAD_HALF, FIGURE_HEAD_HALF, FIGURE_HEAD_HALF),
                       figure_skin);
    float cap = FIGURE_HEIGHT_M - FIGURE_LEG_M - FIGURE_CAP_HALF_M;
    figure_upright_box(g, vec3_make(0, cap, 0),
                       vec3_make(FIGURE_HEAD_HALF * 1.05f, FIGURE_CAP_HALF_M, FIGURE_HEAD_HALF * 1.05f),
                       figure_black);
    /* A collar joins head and torso. */
    figure_upright_box(g, vec3_make(0, FIGURE_TORSO_TOP_M + FIGURE_NECK_M * 0.5f, 0),
                       vec3_make(0.07f, FIGURE_NECK_M * 0.5f, 0.07f), figure_jacket);
    for (int k = 0; k < 2; k++) {
        float side = k == 0 ? 1.0f : -1.0f;
        vec3 shoulder = FIGURE_SHOULDER, hip = FIGURE_HIP;
        shoulder.x *= side;
        hip.x *= side;
        figure_limb(g, shoulder, figure_direction(side, pose->arm_spread, side * pose->arm_swing), FIGURE_ARM_M,
                    FIGURE_ARM_HALF_M, FIGURE_HAND_M, figure_jacket);
        figure_limb(g, hip, figure_direction(side, pose->leg_spread, -side * pose->leg_swing),
                    FIGURE_LEG_M - FIGURE_BOOT_M, FIGURE_LEG_HALF_M, FIGURE_BOOT_M, figure_trousers);
    }
}
