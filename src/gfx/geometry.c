#include "gfx/geometry.h"

geometry geometry_make(gfx_vertex *vertices, int vertex_capacity, uint32_t *indices, int index_capacity)
{
    return (geometry){.vertices = vertices, .indices = indices, .vertex_capacity = vertex_capacity,
                      .index_capacity = index_capacity};
}

uint32_t geometry_vertex(geometry *g, vec3 position, vec3 normal, const float color[4])
{
    return geometry_vertex_uv(g, position, normal, color, 0, 0);
}

uint32_t geometry_vertex_uv(geometry *g, vec3 position, vec3 normal, const float color[4], float u, float v)
{
    int index = g->vertex_count++;
    if (index >= g->vertex_capacity) {
        g->overflow = true;
        return (uint32_t)index;
    }
    g->vertices[index] = (gfx_vertex){{position.x, position.y, position.z},
                                      {normal.x, normal.y, normal.z},
                                      {color[0], color[1], color[2], color[3]},
                                      {u, v}};
    return (uint32_t)index;
}

void geometry_triangle(geometry *g, uint32_t a, uint32_t b, uint32_t c)
{
    if (g->index_count + 3 > g->index_capacity) {
        g->overflow = true;
        g->index_count += 3;
        return;
    }
    g->indices[g->index_count++] = a;
    g->indices[g->index_count++] = b;
    g->indices[g->index_count++] = c;
}

void geometry_transform(geometry *g, int first_vertex, const mat4 *placement)
{
    int end = g->vertex_count < g->vertex_capacity ? g->vertex_count : g->vertex_capacity;
    const float *m = placement->m;
    for (int i = first_vertex; i < end; i++) {
        float *p = g->vertices[i].position, *n = g->vertices[i].normal;
        vec3 moved = mat4_transform_point(placement, vec3_make(p[0], p[1], p[2]));
        vec3 turned = vec3_normalize(vec3_make(m[0] * n[0] + m[4] * n[1] + m[8] * n[2],
                                               m[1] * n[0] + m[5] * n[1] + m[9] * n[2],
                                               m[2] * n[0] + m[6] * n[1] + m[10] * n[2]));
        p[0] = moved.x, p[1] = moved.y, p[2] = moved.z;
        n[0] = turned.x, n[1] = turned.y, n[2] = turned.z;
    }
}
