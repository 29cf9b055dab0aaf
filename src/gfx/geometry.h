/* geometry.h — triangle meshes on the CPU, before they reach the GPU.
 *
 * Generators (terrain, bushes, grass, ...) write vertices and triangles into
 * a geometry whose arrays the caller owns; gfx_mesh_upload sends it to GL.
 * No GL here, so generators and their tests run without a context.
 *
 *     gfx_vertex vertices[4096];
 *     uint32_t indices[8192];
 *     geometry g = geometry_make(vertices, 4096, indices, 8192);
 *     uint32_t a = geometry_vertex(&g, position, normal, color);
 *     ...
 *     geometry_triangle(&g, a, b, c);      // counter-clockwise = front
 *     if (g.overflow) ...                  // capacity was too small
 *
 * Adding past the capacity sets `overflow` and drops the element instead of
 * writing out of bounds, so a generator can be sized by a dry run with
 * capacity 0: the counts still add up.
 */
#ifndef MM_GFX_GEOMETRY_H
#define MM_GFX_GEOMETRY_H

#include <stdbool.h>
#include <stdint.h>

#include "core/mathlib.h"

typedef struct gfx_vertex {
    float position[3];
    float normal[3];
    float color[4];
    float uv[2];    /* 2-D texture coordinates where an object has them */
} gfx_vertex;

typedef struct geometry {
    gfx_vertex *vertices;
    uint32_t *indices;
    int vertex_capacity, index_capacity;
    int vertex_count, index_count;  /* counted even past the capacity */
    bool overflow;
} geometry;

geometry geometry_make(gfx_vertex *vertices, int vertex_capacity, uint32_t *indices, int index_capacity);

/* Adds a vertex and returns its index. color is RGBA; uv is 0, 0. */
uint32_t geometry_vertex(geometry *g, vec3 position, vec3 normal, const float color[4]);
/* The same with texture coordinates. */
uint32_t geometry_vertex_uv(geometry *g, vec3 position, vec3 normal, const float color[4], float u, float v);
void geometry_triangle(geometry *g, uint32_t a, uint32_t b, uint32_t c);

/* Moves the vertices from first_vertex on by a placement (rotation and
 * uniform scale, no shear): how one generator's output is put at several
 * places in one mesh. */
void geometry_transform(geometry *g, int first_vertex, const mat4 *placement);

#endif
