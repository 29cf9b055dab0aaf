/* Tests for the aircraft (plane.h). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "scene/mesh_test_util.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "scene/plane.h"

#define MIRROR_TOLERANCE 1e-5f
#define UNIT_TOLERANCE 1e-4f
/* Smallest triangle worth drawing: 1 cm^2. */
#define SMALLEST_AREA_M2 1e-4f
/* A light aircraft, as the story's prologue shows it. */
#define SPAN_MIN_M 8.0f
#define SPAN_MAX_M 10.0f

typedef test_mesh mesh;

typedef void (*build_fn)(const plane_desc *desc, geometry *g);

static mesh build(build_fn builder, const plane_desc *desc)
{
    geometry counting = geometry_make(0, 0, 0, 0);
    builder(desc, &counting);
    mesh m = test_mesh_sized(&counting, 0, 0);
    builder(desc, &m.g);
    test_mesh_check_filled(&m, &counting, 0, 0);
    return m;
}

static void extent(const mesh *m, int axis, float *lo, float *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    for (int v = 0; v < m->g.vertex_count; v++) {
        *lo = fminf(*lo, m->vertices[v].position[axis]);
        *hi = fmaxf(*hi, m->vertices[v].position[axis]);
    }
}

static void plane_body_is_symmetric_about_x_zero(void **state)
{
    mesh m = build(plane_build_geometry, &(plane_desc){0});
    for (int v = 0; v < m.g.vertex_count; v++) {
        vec3 p = test_mesh_position(&m, (uint32_t)v), n = test_mesh_normal(&m, (uint32_t)v);
        vec3 mirrored_p = vec3_make(-p.x, p.y, p.z), mirrored_n = vec3_make(-n.x, n.y, n.z);
        bool found = false;
        for (int w = 0; w < m.g.vertex_count && !found; w++)
            found = vec3_length(vec3_sub(test_mesh_position(&m, (uint32_t)w), mirrored_p)) < MIRROR_TOLERANCE &&
                    vec3_length(vec3_sub(test_mesh_normal(&m, (uint32_t)w), mirrored_n)) < UNIT_TOLERANCE;
        if (!found)
            fail_msg("vertex %d at (%g, %g, %g) has no mirror twin", v, p.x, p.y, p.z);
    }
    test_mesh_free(&m);
}

static void plane_wingspan_is_a_light_aircraft(void **state)
{
    mesh m = build(plane_build_geometry, &(plane_desc){0});
    float left, right, back, front, bottom, top;
    extent(&m, 0, &left, &right);
    extent(&m, 2, &back, &front);
    extent(&m, 1, &bottom, &top);
    assert_true(right - left >= SPAN_MIN_M && right - left <= SPAN_MAX_M);
    /* Longer across than nose to tail, and much lower than long. */
    assert_true(front - back < right - left);
    assert_true(top - bottom < 0.5f * (front - back));
    test_mesh_free(&m);

    mesh big = build(plane_build_geometry, &(plane_desc){.wingspan = 11});
    extent(&big, 0, &left, &right);
    assert_float_equal(right - left, 11.0f, 0.01f);
    test_mesh_free(&big);
}

static void plane_nose_is_the_front_most_point(void **state)
{
    mesh m = build(plane_build_geometry, &(plane_desc){0});
    int front = 0;
    for (int v = 1; v < m.g.vertex_count; v++)
        if (m.vertices[v].position[2] > m.vertices[front].position[2])
            front = v;
    vec3 nose = test_mesh_position(&m, (uint32_t)front);
    assert_true(nose.z > 1.0f);
    assert_float_equal(nose.x, 0.0f, MIRROR_TOLERANCE);
    float back, ahead;
    extent(&m, 2, &back, &ahead);
    /* Nose ahead, tail behind: the aircraft straddles its centre of mass. */
    assert_true(back < -1.0f);

    /* The propeller sits on the nose and lies ahead of its pivot. */
    plane_anchors at = plane_anchor_points(&(plane_desc){0});
    assert_true(vec3_length(vec3_sub(at.propeller_pivot, nose)) < 0.1f);
    mesh prop = build(plane_build_propeller, &(plane_desc){0});
    float prop_back, prop_front;
    extent(&prop, 2, &prop_back, &prop_front);
    assert_true(at.propeller_pivot.z + prop_front > nose.z);
    test_mesh_free(&prop);
    test_mesh_free(&m);
}

static void assert_clean_triangles(const mesh *m)
{
    for (int t = 0; t < m->g.index_count; t += 3) {
        uint32_t i[3] = {m->indices[t], m->indices[t + 1], m->indices[t + 2]};
        for (int k = 0; k < 3; k++) {
            assert_true(i[k] < (uint32_t)m->g.vertex_count);
            assert_float_equal(vec3_length(test_mesh_normal(m, i[k])), 1.0f, UNIT_TOLERANCE);
        }
        vec3 a = test_mesh_position(m, i[0]), b = test_mesh_position(m, i[1]), c = test_mesh_position(m, i[2]);
        vec3 face = vec3_cross(vec3_sub(b, a), vec3_sub(c, a));
        float area = 0.5f * vec3_length(face);
        if (!(area > SMALLEST_AREA_M2))
            fail_msg("triangle %d has area %g m^2", t / 3, area);
        /* The stored normal is the winding's: counter-clockwise = front. */
        for (int k = 0; k < 3; k++)
            assert_true(vec3_dot(face, test_mesh_normal(m, i[k])) > 0);
    }
}

static void plane_has_no_degenerate_triangles(void **state)
{
    mesh body = build(plane_build_geometry, &(plane_desc){0});
    assert_clean_triangles(&body);
    test_mesh_free(&body);
    mesh prop = build(plane_build_propeller, &(plane_desc){0});
    assert_clean_triangles(&prop);
    test_mesh_free(&prop);
}

/* Signed volume by the divergence theorem: positive when the faces are
   wound outwards (and about the real volume for a closed surface). */
static float signed_volume(const mesh *m)
{
    double volume = 0;
    for (int t = 0; t < m->g.index_count; t += 3) {
        vec3 a = test_mesh_position(m, m->indices[t]), b = test_mesh_position(m, m->indices[t + 1]),
             c = test_mesh_position(m, m->indices[t + 2]);
        volume += vec3_dot(a, vec3_cross(b, c)) / 6.0;
    }
    return (float)volume;
}

static void plane_faces_point_outwards(void **state)
{
    mesh body = build(plane_build_geometry, &(plane_desc){0});
    /* A fuselage about 1 m wide and 6 m long holds a few cubic metres. */
    float volume = signed_volume(&body);
    assert_true(volume > 2.0f && volume < 12.0f);
    test_mesh_free(&body);

    mesh prop = build(plane_build_propeller, &(plane_desc){0});
    assert_true(signed_volume(&prop) > 0);
    test_mesh_free(&prop);
}

static void plane_propeller_is_balanced(void **state)
{
    mesh prop = build(plane_build_propeller, &(plane_desc){0});
    vec3 centroid = {0, 0, 0};
    double total_area = 0;
    float reach = 0;
    for (int t = 0; t < prop.g.index_count; t += 3) {
        vec3 a = test_mesh_position(&prop, prop.indices[t]), b = test_mesh_position(&prop, prop.indices[t + 1]),
             c = test_mesh_position(&prop, prop.indices[t + 2]);
        float area = 0.5f * vec3_length(vec3_cross(vec3_sub(b, a), vec3_sub(c, a)));
        centroid = vec3_add(centroid, vec3_scale(vec3_add(vec3_add(a, b), c), area / 3));
        total_area += area;
        for (int k = 0; k < 3; k++) {
            vec3 p = test_mesh_position(&prop, prop.indices[t + k]);
            reach = fmaxf(reach, sqrtf(p.x * p.x + p.y * p.y));
        }
    }
    centroid = vec3_scale(centroid, (float)(1 / total_area));
    /* Spinning about +z must not wobble: the mass sits on the axis. */
    assert_float_equal(centroid.x, 0.0f, 0.005f);
    assert_float_equal(centroid.y, 0.0f, 0.005f);
    /* Blades long enough to read as a propeller, short enough to clear the
       ground beneath the wheels. */
    assert_true(reach > 0.7f && reach < 1.2f);
    test_mesh_free(&prop);
}

static void plane_anchors_sit_where_the_story_needs_them(void **state)
{
    plane_desc desc = {0};
    plane_anchors at = plane_anchor_points(&desc);
    mesh body = build(plane_build_geometry, &desc);
    float back, front, bottom, top;
    extent(&body, 2, &back, &front);
    extent(&body, 1, &bottom, &top);
    /* Smoke starts at the engine, well ahead of the middle. */
    assert_true(at.engine.z > 0.5f * front);
    /* The door opens sideways out of the cabin's skin: a body vertex lies
       near it and none lies just outside it. */
    assert_float_equal(vec3_length(at.door_outward), 1.0f, UNIT_TOLERANCE);
    assert_true(fabsf(at.door_outward.y) < 0.5f);
    float nearest = INFINITY;
    for (int v = 0; v < body.g.vertex_count; v++) {
        vec3 p = test_mesh_position(&body, (uint32_t)v);
        nearest = fminf(nearest, vec3_length(vec3_sub(p, at.door)));
        vec3 outside = vec3_add(at.door, vec3_scale(at.door_outward, 0.3f));
        assert_true(vec3_length(vec3_sub(p, outside)) > 0.2f);
    }
    assert_true(nearest < 0.7f);
    assert_true(at.door.y > bottom && at.door.y < top);
    test_mesh_free(&body);

    /* Anchors scale with the aircraft. */
    plane_anchors big = plane_anchor_points(&(plane_desc){.wingspan = 18});
    assert_float_equal(big.door.x, 2 * at.door.x, 1e-5f);
    assert_float_equal(big.propeller_pivot.z, 2 * at.propeller_pivot.z, 1e-5f);
}

static void plane_livery_shows_paint_and_glass(void **state)
{
    const float red[4] = {1, 0, 0, 1}, white[4] = {1, 1, 1, 1};
    mesh m =
        build(plane_build_geometry, &(plane_desc){.body_color = {1, 1, 1, 1}, .stripe_color = {1, 0, 0, 1}});
    float painted = 0, striped = 0, other = 0;
    for (int t = 0; t < m.g.index_count; t += 3) {
        vec3 a = test_mesh_position(&m, m.indices[t]), b = test_mesh_position(&m, m.indices[t + 1]),
             c = test_mesh_position(&m, m.indices[t + 2]);
        float area = 0.5f * vec3_length(vec3_cross(vec3_sub(b, a), vec3_sub(c, a)));
        const float *color = m.vertices[m.indices[t]].color;
        if (memcmp(color, white, sizeof white) == 0)
            painted += area;
        else if (memcmp(color, red, sizeof red) == 0)
            striped += area;
        else
            other += area;
    }
    /* By area, as a viewer sees it: mostly the paint asked for, a visible
       stripe, and some glass (neither colour asked for). */
    float total = painted + striped + other;
    assert_true(painted > 0.6f * total);
    assert_true(striped > 0.05f * total);
    assert_true(other > 0.01f * total);
    test_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(plane_body_is_symmetric_about_x_zero),
        cmocka_unit_test(plane_wingspan_is_a_light_aircraft),
        cmocka_unit_test(plane_nose_is_the_front_most_point),
        cmocka_unit_test(plane_has_no_degenerate_triangles),
        cmocka_unit_test(plane_faces_point_outwards),
        cmocka_unit_test(plane_propeller_is_balanced),
        cmocka_unit_test(plane_anchors_sit_where_the_story_needs_them),
        cmocka_unit_test(plane_livery_shows_paint_and_glass),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
