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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(standing_figure_is_a_person_tall_from_soles_to_cap),
        cmocka_unit_test(boxes_are_closed_and_wound_outwards),
        cmocka_unit_test(spread_arms_and_legs_widen_the_figure),
        cmocka_unit_test(a_stride_moves_one_foot_forward_and_one_back),
        cmocka_unit_test(jacket_is_warm_and_the_rest_dark),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
