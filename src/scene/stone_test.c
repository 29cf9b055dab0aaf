/* Tests for the boulder mesh (stone.h). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "scene/mesh_test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scene/stone.h"

#define RADIUS_TOLERANCE 1e-5f
#define UNIT_TOLERANCE 1e-4f
#define SEED_COUNT 6

typedef test_mesh mesh;

/* Builds desc into a geometry that already holds `already` vertices and
   triangles of something else, sized by a dry run. */
static mesh build_after(const stone_desc *desc, int already)
{
    geometry counting = geometry_make(0, 0, 0, 0);
    stone_build_geometry(desc, &counting);
    mesh m = test_mesh_sized(&counting, already, 3 * already);
    const float white[4] = {1, 1, 1, 1};
    for (int i = 0; i < already; i++) {
        uint32_t v = geometry_vertex(&m.g, vec3_make(100, 0, (float)i), vec3_make(0, 1, 0), white);
        geometry_triangle(&m.g, v, v, v);
    }
    stone_build_geometry(desc, &m.g);
    test_mesh_check_filled(&m, &counting, already, 3 * already);
    return m;
}

static mesh build(const stone_desc *desc)
{
    return build_after(desc, 0);
}

static void assert_closed_and_consistent(const mesh *m, int first_vertex, int first_index)
{
    int vertices = m->g.vertex_count - first_vertex;
    int triangles = (m->g.index_count - first_index) / 3;
    /* A dense table of directed edges: fine for a few thousand vertices. */
    unsigned char *uses = calloc((size_t)vertices * (size_t)vertices, 1);
    assert_non_null(uses);
    for (int t = 0; t < triangles; t++)
        for (int k = 0; k < 3; k++) {
            int a = (int)m->indices[first_index + 3 * t + k] - first_vertex;
            int b = (int)m->indices[first_index + 3 * t + (k + 1) % 3] - first_vertex;
            assert_in_range(a, 0, vertices - 1);
            assert_in_range(b, 0, vertices - 1);
            assert_int_not_equal(a, b);
            uses[(size_t)a * (size_t)vertices + (size_t)b]++;
        }
    int edges = 0;
    for (int a = 0; a < vertices; a++)
        for (int b = a + 1; b < vertices; b++) {
            int forward = uses[(size_t)a * (size_t)vertices + (size_t)b];
            int backward = uses[(size_t)b * (size_t)vertices + (size_t)a];
            if (forward + backward == 0)
                continue;
            /* Shared by exactly two triangles, which run it in opposite
               directions: closed and consistently wound. */
            if (forward != 1 || backward != 1)
                fail_msg("edge %d-%d is used %d times forwards and %d backwards", a, b, forward, backward);
            edges++;
        }
    /* Euler: a closed surface of a ball's shape has V - E + F = 2. */
    assert_int_equal(vertices - edges + triangles, 2);
    free(uses);
}

static void stone_mesh_is_closed(void **state)
{
    for (int subdivisions = 1; subdivisions <= 4; subdivisions++) {
        mesh m = build(&(stone_desc){.subdivisions = subdivisions, .seed = 1});
        assert_closed_and_consistent(&m, 0, 0);
        test_mesh_free(&m);
    }
}

static void stone_mesh_is_closed_after_other_geometry(void **state)
{
    mesh m = build_after(&(stone_desc){.seed = 2}, 17);
    assert_closed_and_consistent(&m, 17, 3 * 17);
    test_mesh_free(&m);
}

static void stone_normals_point_outwards(void **state)
{
    for (uint64_t seed = 0; seed < SEED_COUNT; seed++) {
        mesh m = build(&(stone_desc){.radius_min = 0.7f, .radius_max = 1.5f, .seed = seed});
        for (int v = 0; v < m.g.vertex_count; v++) {
            vec3 normal = test_mesh_normal(&m, (uint32_t)v);
            assert_float_equal(vec3_length(normal), 1.0f, UNIT_TOLERANCE);
            assert_true(vec3_dot(normal, test_mesh_position(&m, (uint32_t)v)) > 0);
        }
        /* Winding agrees: counter-clockwise seen from outside. */
        for (int t = 0; t < m.g.index_count; t += 3) {
            vec3 a = test_mesh_position(&m, m.indices[t]), b = test_mesh_position(&m, m.indices[t + 1]),
                 c = test_mesh_position(&m, m.indices[t + 2]);
            vec3 face = vec3_cross(vec3_sub(b, a), vec3_sub(c, a));
            assert_true(vec3_dot(face, vec3_add(vec3_add(a, b), c)) > 0);
        }
        test_mesh_free(&m);
    }
}

static void stone_radius_stays_within_bounds(void **state)
{
    const stone_desc descs[] = {
        {.radius_min = 0.8f, .radius_max = 1.3f, .seed = 3},
        {.radius_min = 1.0f, .radius_max = 1.5f, .seed = 4, .flatten = 0.9f},
        {.radius_min = 0.5f, .radius_max = 2.0f, .seed = 5, .flatten = 1e-6f},
    };
    for (size_t d = 0; d < sizeof descs / sizeof descs[0]; d++) {
        mesh m = build(&descs[d]);
        float nearest = INFINITY, farthest = 0;
        for (int v = 0; v < m.g.vertex_count; v++) {
            float r = vec3_length(test_mesh_position(&m, (uint32_t)v));
            assert_true(r >= descs[d].radius_min - RADIUS_TOLERANCE);
            assert_true(r <= descs[d].radius_max + RADIUS_TOLERANCE);
            nearest = fminf(nearest, r);
            farthest = fmaxf(farthest, r);
        }
        /* Lumpy, not a ball: the surface uses much of the allowed shell. */
        assert_true(farthest - nearest > 0.4f * (descs[d].radius_max - descs[d].radius_min));
        test_mesh_free(&m);
    }
}

static void stone_flattening_makes_it_squat(void **state)
{
    mesh m = build(&(stone_desc){.flatten = 0.9f, .seed = 8});
    float extent[3] = {0, 0, 0};
    for (int v = 0; v < m.g.vertex_count; v++)
        for (int c = 0; c < 3; c++)
            extent[c] = fmaxf(extent[c], fabsf(m.vertices[v].position[c]));
    assert_true(extent[1] < 0.9f * extent[0]);
    assert_true(extent[1] < 0.9f * extent[2]);
    test_mesh_free(&m);
}

static void stone_is_deterministic_and_seeded(void **state)
{
    stone_desc desc = {.seed = 0x570E};
    mesh first = build(&desc), second = build(&desc);
    assert_int_equal(first.g.vertex_count, second.g.vertex_count);
    assert_memory_equal(first.vertices, second.vertices,
                        sizeof *first.vertices * (size_t)first.g.vertex_count);
    assert_memory_equal(first.indices, second.indices, sizeof *first.indices * (size_t)first.g.index_count);

    desc.seed++;
    mesh other = build(&desc);
    float largest_move = 0;
    for (int v = 0; v < first.g.vertex_count; v++)
        largest_move =
            fmaxf(largest_move,
                  vec3_length(vec3_sub(test_mesh_position(&first, (uint32_t)v), test_mesh_position(&other, (uint32_t)v))));
    assert_true(largest_move > 0.05f);
    test_mesh_free(&first);
    test_mesh_free(&second);
    test_mesh_free(&other);
}

static void stone_subdivision_refines_the_surface(void **state)
{
    int previous_triangles = 0;
    float previous_longest = INFINITY;
    for (int subdivisions = 1; subdivisions <= 4; subdivisions++) {
        mesh m = build(&(stone_desc){.subdivisions = subdivisions, .seed = 1});
        float longest = 0;
        for (int t = 0; t < m.g.index_count; t += 3)
            for (int k = 0; k < 3; k++)
                longest = fmaxf(longest, vec3_length(vec3_sub(test_mesh_position(&m, m.indices[t + k]),
                                                              test_mesh_position(&m, m.indices[t + (k + 1) % 3]))));
        assert_true(m.g.index_count / 3 > previous_triangles);
        assert_true(longest < previous_longest);
        previous_triangles = m.g.index_count / 3;
        previous_longest = longest;
        test_mesh_free(&m);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(stone_mesh_is_closed),
        cmocka_unit_test(stone_mesh_is_closed_after_other_geometry),
        cmocka_unit_test(stone_normals_point_outwards),
        cmocka_unit_test(stone_radius_stays_within_bounds),
        cmocka_unit_test(stone_flattening_makes_it_squat),
        cmocka_unit_test(stone_is_deterministic_and_seeded),
        cmocka_unit_test(stone_subdivision_refines_the_surface),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
