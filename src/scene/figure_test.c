/* Tests for the narrator's figure (figure.h). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "scene/mesh_test_util.h"

#include <math.h>

#include "scene/figure.h"

static test_mesh build(const figure_pose *pose)
{
    geometry counting = geometry_make(0, 0, 0, 0);
    figure_build_geometry(pose, &counting);
    test_mesh m = test_mesh_sized(&counting, 0, 0);
    figure_build_geometry(pose, &m.g);
    test_mesh_check_filled(&m, &counting, 0, 0);
    return m;
}

typedef struct extent {
    vec3 min, max;
} extent;

static extent measure(const test_mesh *m)
{
    extent e = {vec3_make(1e9f, 1e9f, 1e9f), vec3_make(-1e9f, -1e9f, -1e9f)};
    for (int v = 0; v < m->g.vertex_count; v++) {
        vec3 p = test_mesh_position(m, (uint32_t)v);
        e.min = vec3_make(fminf(e.min.x, p.x), fminf(e.min.y, p.y), fminf(e.min.z, p.z));
        e.max = vec3_make(fmaxf(e.max.x, p.x), fmaxf(e.max.y, p.y), fmaxf(e.max.z, p.z));
    }
    return e;
}

static void standing_figure_is_a_person_tall_from_soles_to_cap(void **state)
{
    test_mesh m = build(&(figure_pose){0});
    assert_int_equal(m.g.vertex_count, FIGURE_PARTS * FIGURE_VERTICES_PER_PART);
    assert_int_equal(m.g.index_count, FIGURE_PARTS * 12 * 3);
    extent e = measure(&m);
    assert_float_equal(e.min.y, -FIGURE_LEG_M, 1e-4f);
    assert_float_equal(e.max.y - e.min.y, FIGURE_HEIGHT_M, 1e-3f);
    /* Narrower than tall, and about as wide as shoulders are. */
    assert_true(e.max.x - e.min.x > 0.45f && e.max.x - e.min.x < 0.75f);
    assert_true(e.max.x + e.min.x < 1e-4f && e.max.x + e.min.x > -1e-4f); /* left and right mirror */
    test_mesh_free(&m);
}

/* Every face's normal points away from its box's middle and the triangles
 * turn counter-clockwise seen from where the normal points. */
static void boxes_are_closed_and_wound_outwards(void **state)
{
    test_mesh m = build(&(figure_pose){.arm_spread = 1.2f, .leg_swing = 0.4f});
    for (int t = 0; t < m.g.index_count; t += 3) {
        vec3 a = test_mesh_position(&m, m.indices[t]), b = test_mesh_position(&m, m.indices[t + 1]);
        vec3 c = test_mesh_position(&m, m.indices[t + 2]);
        vec3 n = test_mesh_normal(&m, m.indices[t]);
        assert_float_equal(vec3_length(n), 1, 1e-4f);
        vec3 face = vec3_cross(vec3_sub(b, a), vec3_sub(c, a));
        assert_true(vec3_dot(face, n) > 0);
    }
    for (int part = 0; part < FIGURE_PARTS; part++) {
        vec3 middle = vec3_make(0, 0, 0);
        const int first = part * FIGURE_VERTICES_PER_PART;
        for (int v = 0; v < FIGURE_VERTICES_PER_PART; v++)
            middle = vec3_add(middle, test_mesh_position(&m, (uint32_t)(first + v)));
        middle = vec3_scale(middle, 1.0f / FIGURE_VERTICES_PER_PART);
        for (int v = 0; v < FIGURE_VERTICES_PER_PART; v++) {
            vec3 p = test_mesh_position(&m, (uint32_t)(first + v));
            assert_true(vec3_dot(vec3_sub(p, middle), test_mesh_normal(&m, (uint32_t)(first + v))) > 0);
        }
    }
    test_mesh_free(&m);
}

static void spread_arms_and_legs_widen_the_figure(void **state)
{
    test_mesh standing = build(&(figure_pose){0});
    test_mesh falling = build(&(figure_pose){.arm_spread = 1.9f, .leg_spread = 0.5f});
    extent s = measure(&standing), f = measure(&falling);
    /* Arms out: the span is about the figure's height, as with people. */
    assert_true(f.max.x - f.min.x > 1.3f);
    assert_true(f.max.x - f.min.x > 2 * (s.max.x - s.min.x));
    /* Spread-eagled, wider than tall; standing, taller than wide. */
    assert_true(f.max.x - f.min.x > f.max.y - f.min.y);
    assert_true(s.max.x - s.min.x < 0.5f * (s.max.y - s.min.y));
    test_mesh_free(&standing);
    test_mesh_free(&falling);
}

static void a_stride_moves_one_foot_forward_and_one_back(void **state)
{
    test_mesh m = build(&(figure_pose){.leg_swing = 0.4f});
    extent e = measure(&m);
    assert_true(e.max.z > 0.25f && e.min.z < -0.25f);
    test_mesh_free(&m);
}

/* The jacket is the most of the figure's colour and reads against snow:
 * clearly red, unlike white, grey or blue; trousers and boots are dark. */
static void jacket_is_warm_and_the_rest_dark(void **state)
{
    test_mesh m = build(&(figure_pose){0});
    int jacket = 0, dark = 0;
    for (int v = 0; v < m.g.vertex_count; v++) {
        const float *c = m.vertices[v].color;
        jacket += c[0] > c[2] + 0.3f && c[0] > c[1] + 0.2f;
        dark += c[0] + c[1] + c[2] < 0.6f;
    }
    assert_true(jacket >= 4 * FIGURE_VERTICES_PER_PART); /* torso, collar, two arms */
    assert_true(dark >= 5 * FIGURE_VERTICES_PER_PART);   /* legs, boots, gloves, cap */
    test_mesh_free(&m);
}

/* Poses the film uses and odd ones: striding, arms up to the lines,
 * sitting, spread-eagled. */
static const figure_pose test_poses[] = {
    {0},
    {.arm_swing = 0.3f, .leg_swing = 0.42f},
    {.arm_swing = -0.3f, .leg_swing = -0.42f},
    {.arm_spread = 2.75f, .leg_lift = 0.15f, .canopy = 1},
    {.arm_spread = 2.4f, .arm_lift = 0.5f, .leg_lift = 0.9f, .leg_spread = 0.25f},
    {.arm_spread = 1.9f, .arm_swing = 0.2f, .leg_spread = 0.45f, .leg_swing = 0.15f},
};
#define TEST_POSE_COUNT (int)(sizeof test_poses / sizeof test_poses[0])

/* Arms and legs keep their length in every pose: joints turn, bones do
 * not stretch; and every pose builds the same mesh size, so one mesh can
 * be reposed in place. */
static void limbs_keep_their_length_and_the_mesh_its_size_in_every_pose(void **state)
{
    geometry standing = geometry_make(0, 0, 0, 0);
    figure_build_geometry(&test_poses[0], &standing);
    for (int i = 0; i < TEST_POSE_COUNT; i++) {
        figure_skeleton s = figure_skeleton_of(&test_poses[i]);
        for (int side = 0; side < 2; side++) {
            assert_float_equal(vec3_length(vec3_sub(s.hand[side], s.shoulder[side])), FIGURE_ARM_M, 1e-4f);
            assert_float_equal(vec3_length(vec3_sub(s.sole[side], s.hip[side])), FIGURE_LEG_M, 1e-4f);
        }
        geometry counting = geometry_make(0, 0, 0, 0);
        figure_build_geometry(&test_poses[i], &counting);
        assert_int_equal(counting.vertex_count, standing.vertex_count);
        assert_int_equal(counting.index_count, standing.index_count);
    }
}

/* A stride's soles are where its boots end: the lowest of the mesh is the
 * lower sole, give or take the corner of a tilted boot; and striding, the
 * soles are nearer the hips than standing, as the feet reach forward. */
static void the_soles_are_where_the_boots_end(void **state)
{
    for (int i = 0; i < 3; i++) {
        test_mesh m = build(&test_poses[i]);
        figure_skeleton s = figure_skeleton_of(&test_poses[i]);
        float sole = fminf(s.sole[0].y, s.sole[1].y);
        assert_true(measure(&m).min.y <= sole + 1e-4f && measure(&m).min.y > sole - 0.05f);
        test_mesh_free(&m);
    }
    figure_skeleton standing = figure_skeleton_of(&test_poses[0]), striding = figure_skeleton_of(&test_poses[1]);
    assert_true(fminf(striding.sole[0].y, striding.sole[1].y) > standing.sole[0].y + 0.02f);
}

/* Open, the canopy spans wider than a person is tall, high overhead;
 * packed, nothing of it rises above the cap or spreads past the
 * shoulders. */
static void the_canopy_opens_overhead_and_packs_on_the_back(void **state)
{
    test_mesh open = build(&(figure_pose){.arm_spread = 2.75f, .canopy = 1});
    extent o = measure(&open);
    assert_true(o.max.y > FIGURE_CANOPY_M - 0.2f && o.max.y < FIGURE_CANOPY_M + 0.3f);
    assert_true(o.max.x - o.min.x > 4.0f);
    test_mesh packed = build(&(figure_pose){0});
    extent p = measure(&packed);
    assert_true(p.max.y <= FIGURE_HEIGHT_M - FIGURE_LEG_M + 1e-4f);
    assert_true(p.max.x - p.min.x < 0.75f);
    /* The pack sits behind the torso (the figure faces +z). */
    assert_true(p.min.z < -0.2f);
    test_mesh_free(&open);
    test_mesh_free(&packed);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(standing_figure_is_a_person_tall_from_soles_to_cap),
        cmocka_unit_test(boxes_are_closed_and_wound_outwards),
        cmocka_unit_test(spread_arms_and_legs_widen_the_figure),
        cmocka_unit_test(a_stride_moves_one_foot_forward_and_one_back),
        cmocka_unit_test(jacket_is_warm_and_the_rest_dark),
        cmocka_unit_test(limbs_keep_their_length_and_the_mesh_its_size_in_every_pose),
        cmocka_unit_test(the_soles_are_where_the_boots_end),
        cmocka_unit_test(the_canopy_opens_overhead_and_packs_on_the_back),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
