/* mesh_test_util.h — shared by the scene generators' tests (include it
 * after cmocka.h): a geometry sized exactly by a dry run, and its vertices
 * read back as vectors. Test code only; nothing here reaches the intro.
 *
 *     geometry counting = geometry_make(0, 0, 0, 0);
 *     stone_build_geometry(&desc, &counting);            // dry run
 *     test_mesh m = test_mesh_sized(&counting, 0, 0);
 *     stone_build_geometry(&desc, &m.g);
 *     test_mesh_check_filled(&m, &counting, 0, 0);
 */
#ifndef MM_SCENE_MESH_TEST_UTIL_H
#define MM_SCENE_MESH_TEST_UTIL_H

#include <stdlib.h>

#include "gfx/geometry.h"

typedef struct test_mesh {
    geometry g;
    gfx_vertex *vertices;
    uint32_t *indices;
} test_mesh;

/* Arrays for the dry run's counts plus room for `extra_vertices` and
 * `extra_indices` of something built first. */
static inline test_mesh test_mesh_sized(const geometry *counted, int extra_vertices, int extra_indices)
{
    assert_true(counted->vertex_count > 0);
    test_mesh m;
    int vertices = counted->vertex_count + extra_vertices, indices = counted->index_count + extra_indices;
    m.vertices = calloc((size_t)vertices, sizeof *m.vertices);
    m.indices = calloc((size_t)indices, sizeof *m.indices);
    assert_non_null(m.vertices);
    assert_non_null(m.indices);
    m.g = geometry_make(m.vertices, vertices, m.indices, indices);
    return m;
}

/* The fill wrote exactly what the dry run counted, and nothing spilled. */
static inline void test_mesh_check_filled(const test_mesh *m, const geometry *counted, int extra_vertices,
                                          int extra_indices)
{
    assert_false(m->g.overflow);
    assert_int_equal(m->g.vertex_count, counted->vertex_count + extra_vertices);
    assert_int_equal(m->g.index_count, counted->index_count + extra_indices);
}

static inline void test_mesh_free(test_mesh *m)
{
    free(m->vertices);
    free(m->indices);
}

static inline vec3 test_mesh_position(const test_mesh *m, uint32_t v)
{
    const float *p = m->vertices[v].position;
    return vec3_make(p[0], p[1], p[2]);
}

static inline vec3 test_mesh_normal(const test_mesh *m, uint32_t v)
{
    const float *n = m->vertices[v].normal;
    return vec3_make(n[0], n[1], n[2]);
}

#endif
