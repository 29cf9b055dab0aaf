/* The narrator's figure: see figure.h for the manual. */
#include "scene/figure.h"

#include <math.h>

/* Proportions (metres, half extents of the boxes). */
#define FIGURE_TORSO_TOP_M 0.6f
#define FIGURE_HEAD_HALF 0.11f
#define FIGURE_NECK_M 0.06f
#define FIGURE_CAP_HALF_M 0.05f
#define FIGURE_SHOULDER vec3_make(0.25f, 0.54f, 0)
#define FIGURE_HAND_M 0.12f
#define FIGURE_ARM_HALF_M 0.055f
#define FIGURE_HIP vec3_make(0.1f, 0, 0)
#define FIGURE_LEG_HALF_M 0.075f
#define FIGURE_BOOT_M 0.14f
/* The parachute: a curved wing of cells across the figure's left-right,
 * packed into a box on the back until it opens. */
#define FIGURE_CANOPY_RADIUS_M 3.0f
#define FIGURE_CANOPY_HALF_ANGLE_RAD 1.0f
#define FIGURE_CANOPY_CHORD_HALF_M 1.0f
#define FIGURE_CANOPY_THICK_HALF_M 0.08f
#define FIGURE_PACK_CENTRE vec3_make(0, 0.34f, -0.17f)
#define FIGURE_PACK_HALF vec3_make(0.15f, 0.2f, 0.07f)
#define FIGURE_LINE_HALF_M 0.012f

static const float figure_jacket[4] = {FIGURE_JACKET_R, FIGURE_JACKET_G, FIGURE_JACKET_B, 1};
static const float figure_trousers[4] = {0.13f, 0.14f, 0.19f, 1};
static const float figure_black[4] = {0.05f, 0.05f, 0.06f, 1};
static const float figure_skin[4] = {0.82f, 0.62f, 0.5f, 1};
/* Canopy cells in yellow and white: far from the jacket's hue. */
static const float figure_canopy_colors[2][4] = {{0.95f, 0.78f, 0.12f, 1}, {0.92f, 0.92f, 0.88f, 1}};
static const float figure_line[4] = {0.3f, 0.3f, 0.32f, 1};

/* A box: its centre, orthonormal axes and half extents along them. */
typedef struct figure_box_frame {
    vec3 centre, axes[3], half;
} figure_box_frame;

static void figure_box(geometry *g, const figure_box_frame *box, const float color[4])
{
    const float extent[3] = {box->half.x, box->half.y, box->half.z};
    for (int i = 0; i < 3; i++)
        for (int sign = -1; sign <= 1; sign += 2) {
            vec3 n = vec3_scale(box->axes[i], (float)sign);
            vec3 u = vec3_scale(box->axes[(i + 1) % 3], extent[(i + 1) % 3]);
            vec3 v = vec3_scale(box->axes[(i + 2) % 3], extent[(i + 2) % 3]);
            vec3 face = vec3_add(box->centre, vec3_scale(n, extent[i]));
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

static figure_box_frame figure_upright(vec3 centre, vec3 half)
{
    return (figure_box_frame){centre, {vec3_make(1, 0, 0), vec3_make(0, 1, 0), vec3_make(0, 0, 1)}, half};
}

void figure_block(geometry *g, vec3 centre, vec3 half, const float color[4])
{
    figure_box_frame box = figure_upright(centre, half);
    figure_box(g, &box, color);
}

/* A box from a to b (its length axis), half_width across. */
static figure_box_frame figure_segment(vec3 a, vec3 b, float half_width)
{
    vec3 along = vec3_sub(b, a);
    float length = vec3_length(along);
    figure_box_frame box;
    box.centre = vec3_scale(vec3_add(a, b), 0.5f);
    box.half = vec3_make(half_width, length * 0.5f, half_width);
    box.axes[1] = length > 1e-6f ? vec3_scale(along, 1.0f / length) : vec3_make(0, 1, 0);
    vec3 across = vec3_cross(vec3_make(0, 0, 1), box.axes[1]);
    box.axes[0] = vec3_length(across) > 1e-3f ? vec3_normalize(across) : vec3_make(1, 0, 0);
    box.axes[2] = vec3_cross(box.axes[0], box.axes[1]);
    return box;
}

/* A limb from its joint to its end: the sleeve or trouser leg, then a
 * dark end (glove or boot) of end_m. */
static void figure_limb_boxes(vec3 joint, vec3 end, float half_width, float end_m, figure_box_frame out[2])
{
    float length = vec3_length(vec3_sub(end, joint));
    vec3 wrist = vec3_lerp(joint, end, (length - end_m) / length);
    out[0] = figure_segment(joint, wrist, half_width);
    out[1] = figure_segment(wrist, end, half_width * 1.1f);
}

/* Pointing down, turned sideways by spread (towards +x for side +1) and
 * forwards by swing. */
static vec3 figure_direction(float side, float spread, float swing)
{
    return vec3_make(side * sinf(spread), -cosf(spread) * cosf(swing), cosf(spread) * sinf(swing));
}

figure_skeleton figure_skeleton_of(const figure_pose *pose)
{
    figure_skeleton s;
    for (int k = 0; k < 2; k++) {
        float side = k == 0 ? 1.0f : -1.0f;
        s.shoulder[k] = FIGURE_SHOULDER, s.hip[k] = FIGURE_HIP;
        s.shoulder[k].x *= side;
        s.hip[k].x *= side;
        vec3 arm = figure_direction(side, pose->arm_spread, pose->arm_lift + side * pose->arm_swing);
        vec3 leg = figure_direction(side, pose->leg_spread, pose->leg_lift - side * pose->leg_swing);
        s.hand[k] = vec3_add(s.shoulder[k], vec3_scale(arm, FIGURE_ARM_M));
        s.sole[k] = vec3_add(s.hip[k], vec3_scale(leg, FIGURE_LEG_M));
    }
    return s;
}

/* The four limbs' boxes: arms (sleeve, glove) then legs (trousers, boot). */
static void figure_limbs(const figure_skeleton *s, figure_box_frame boxes[8])
{
    for (int k = 0; k < 2; k++) {
        figure_limb_boxes(s->shoulder[k], s->hand[k], FIGURE_ARM_HALF_M, FIGURE_HAND_M, boxes + 2 * k);
        figure_limb_boxes(s->hip[k], s->sole[k], FIGURE_LEG_HALF_M, FIGURE_BOOT_M, boxes + 4 + 2 * k);
    }
}

/* The parts that never turn: torso, head, cap and the collar that joins
 * head and torso (centre y and half extents, metres). */
static const struct {
    float y, half[3];
    const float *color;
} figure_trunk[] = {
    {FIGURE_TORSO_TOP_M - 0.3f, {0.19f, 0.3f, 0.11f}, figure_jacket},
    {FIGURE_TORSO_TOP_M + FIGURE_NECK_M + FIGURE_HEAD_HALF, {FIGURE_HEAD_HALF, FIGURE_HEAD_HALF, FIGURE_HEAD_HALF},
     figure_skin},
    {FIGURE_HEIGHT_M - FIGURE_LEG_M - FIGURE_CAP_HALF_M,
     {FIGURE_HEAD_HALF * 1.05f, FIGURE_CAP_HALF_M, FIGURE_HEAD_HALF * 1.05f}, figure_black},
    {FIGURE_TORSO_TOP_M + FIGURE_NECK_M * 0.5f, {0.07f, FIGURE_NECK_M * 0.5f, 0.07f}, figure_jacket},
};

void figure_build_geometry(const figure_pose *pose, geometry *g)
{
    figure_box_frame box;
    for (int i = 0; i < 4; i++) {
        const float *half = figure_trunk[i].half;
        box = figure_upright(vec3_make(0, figure_trunk[i].y, 0), vec3_make(half[0], half[1], half[2]));
        figure_box(g, &box, figure_trunk[i].color);
    }
    figure_skeleton s = figure_skeleton_of(pose);
    figure_box_frame limbs[8];
    figure_limbs(&s, limbs);
    for (int i = 0; i < 8; i++)
        figure_box(g, &limbs[i], i & 1 ? figure_black : i < 4 ? figure_jacket : figure_trousers);
    /* The lines run from the shoulders to the underside of the canopy's
     * end cells (packed: the pack's straps); the right end is cell 0. */
    vec3 ends[FIGURE_CANOPY_LINES];
    /* Open, the cells follow an arc across the figure's left and right,
     * each turned to its own angle on it: the angles step by a constant
     * rotation (c, s), so no trigonometry runs. Packed, every cell is the
     * pack. */
    const float da = 2 * FIGURE_CANOPY_HALF_ANGLE_RAD / FIGURE_CANOPY_CELLS;
    float c = cosf(-FIGURE_CANOPY_HALF_ANGLE_RAD + 0.5f * da), sn = sinf(-FIGURE_CANOPY_HALF_ANGLE_RAD + 0.5f * da);
    for (int i = 0; i < FIGURE_CANOPY_CELLS; i++) {
        box = (figure_box_frame){vec3_make(FIGURE_CANOPY_RADIUS_M * sn, FIGURE_CANOPY_M - FIGURE_CANOPY_RADIUS_M * (1 - c), 0),
                                 {vec3_make(c, -sn, 0), vec3_make(sn, c, 0), vec3_make(0, 0, 1)},
                                 vec3_make(FIGURE_CANOPY_RADIUS_M * da * 0.5f, FIGURE_CANOPY_THICK_HALF_M,
                                           FIGURE_CANOPY_CHORD_HALF_M)};
        if (pose->canopy <= 0)
            box = figure_upright(FIGURE_PACK_CENTRE, FIGURE_PACK_HALF);
        figure_box(g, &box, figure_canopy_colors[i & 1]);
        ends[i == 0] = vec3_sub(box.centre, vec3_make(0, box.half.y, 0));
        float turned = c * cosf(da) - sn * sinf(da);
        sn = sn * cosf(da) + c * sinf(da);
        c = turned;
    }
    for (int line = 0; line < FIGURE_CANOPY_LINES; line++) {
        box = figure_segment(s.shoulder[line], ends[line], FIGURE_LINE_HALF_M);
        figure_box(g, &box, figure_line);
    }
}
