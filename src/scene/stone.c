/* The boulder: see stone.h for the manual. */
#include "scene/stone.h"

#include "core/mathlib.h"
#include "gen/noise.h"

/* ---------------------------------------------------------------- tuning */
#define STONE_DEFAULT_RADIUS_MIN_M 0.8f
#define STONE_DEFAULT_RADIUS_MAX_M 1.3f
#define STONE_DEFAULT_SUBDIVISIONS 3
#define STONE_DEFAULT_FLATTEN 0.35f

/* The shape field: a wrapping 16^3 noise cube (16 KiB of stack). The
   stone's directions cover STONE_FIELD_COVER of it, so a boulder shows
   about ten cells across: a few big lumps, smaller ones on them. */
#define STONE_FIELD_SIZE 16
#define STONE_FIELD_COVER 0.8f
#define STONE_FIELD_SMOOTHING 1.7f

static const float stone_color[4] = {0.8f, 0.8f, 0.8f, 1.0f};

/* ---------------------------------------------------------------- icosahedron */
#define STONE_CORNERS 12
#define STONE_FACES 20
#define STONE_EDGES 30
/* The golden ratio: icosahedron corners are (0, +-1, +-phi) rotated. */
#define STONE_PHI 1.6180339887f

/* Corner coordinates in units where 2 stands for phi. */
static const signed char stone_corner_code[STONE_CORNERS][3] = {
    {-1, 2, 0},  {1, 2, 0},  {-1, -2, 0}, {1, -2, 0}, {0, -1, 2},  {0, 1, 2},
    {0, -1, -2}, {0, 1, -2}, {2, 0, -1},  {2, 0, 1},  {-2, 0, -1}, {-2, 0, 1},
};

/* Counter-clockwise seen from outside. */
static const unsigned char stone_face_corners[STONE_FACES][3] = {
    {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1},
};

static vec3 stone_corner(int corner)
{
    float c[3];
    for (int axis = 0; axis < 3; axis++) {
        int code = stone_corner_code[corner][axis];
        c[axis] = code == 2 ? STONE_PHI : code == -2 ? -STONE_PHI : (float)code;
    }
    return vec3_normalize(vec3_make(c[0], c[1], c[2]));
}

/* The 30 edges as (lower, higher) corner pairs, in order of first use. */
typedef struct stone_edges {
    unsigned char ends[STONE_EDGES][2];
} stone_edges;

static int stone_find_edge(const stone_edges *edges, int count, int lo, int hi)
{
    for (int e = 0; e < count; e++)
        if (edges->ends[e][0] == lo && edges->ends[e][1] == hi)
            return e;
    return -1;
}

static void stone_collect_edges(stone_edges *edges)
{
    int count = 0;
    for (int f = 0; f < STONE_FACES; f++)
        for (int k = 0; k < 3; k++) {
            int a = stone_face_corners[f][k], b = stone_face_corners[f][(k + 1) % 3];
            int lo = a < b ? a : b, hi = a < b ? b : a;
            if (stone_find_edge(edges, count, lo, hi) < 0) {
                edges->ends[count][0] = (unsigned char)lo;
                edges->ends[count][1] = (unsigned char)hi;
                count++;
            }
        }
}

/* ---------------------------------------------------------------- vertex numbering
   Every vertex is stored once: the 12 corners, then the n - 1 inner points
   of each edge (counted from its lower corner), then the inner points of
   each face. A face's grid point (i, j) is corner a + i/n (b - a) +
   j/n (c - a); this maps it to that single index. */
typedef struct stone_layout {
    int n;
    int first_interior; /* index of face 0's first inner point */
    int interior_per_face;
    stone_edges edges;
} stone_layout;

static int stone_edge_point(const stone_layout *layout, int from, int to, int step)
{
    int lo = from < to ? from : to, hi = from < to ? to : from;
    int e = stone_find_edge(&layout->edges, STONE_EDGES, lo, hi);
    int from_lo = from == lo ? step : layout->n - step;
    return STONE_CORNERS + e * (layout->n - 1) + from_lo - 1;
}

static int stone_grid_index(const stone_layout *layout, int face, int i, int j)
{
    int n = layout->n;
    const unsigned char *corner = stone_face_corners[face];
    if (i == 0 && j == 0)
        return corner[0];
    if (i == n)
        return corner[1];
    if (j == n)
        return corner[2];
    if (j == 0)
        return stone_edge_point(layout, corner[0], corner[1], i);
    if (i == 0)
        return stone_edge_point(layout, corner[0], corner[2], j);
    if (i + j == n)
        return stone_edge_point(layout, corner[1], corner[2], j);
    /* Inner points run row by row: row j holds n - 1 - j of them. */
    int row_start = (j - 1) * (n - 1) - (j - 1) * j / 2;
    return layout->first_interior + face * layout->interior_per_face + row_start + i - 1;
}

/* ---------------------------------------------------------------- shape */

static float stone_smoothstep(float t)
{
    return t * t * (3 - 2 * t);
}

/* The field (normalised to 0..1) at a direction, smoothly interpolated:
   a convex blend of 0..1 values, so the result stays in 0..1. */
static float stone_field_at(const float *field, vec3 direction)
{
    float scale = 0.5f * STONE_FIELD_COVER * STONE_FIELD_SIZE;
    float p[3] = {(direction.x + 1) * scale, (direction.y + 1) * scale, (direction.z + 1) * scale};
    int cell[3];
    float weight[3];
    for (int axis = 0; axis < 3; axis++) {
        cell[axis] = (int)p[axis];
        weight[axis] = stone_smoothstep(p[axis] - (float)cell[axis]);
    }
    float sum = 0;
    for (int corner = 0; corner < 8; corner++) {
        float w = 1;
        int index = 0, stride = 1;
        for (int axis = 0; axis < 3; axis++) {
            int upper = corner >> axis & 1;
            w *= upper ? weight[axis] : 1 - weight[axis];
            index += ((cell[axis] + upper) % STONE_FIELD_SIZE) * stride;
            stride *= STONE_FIELD_SIZE;
        }
        sum += w * field[index];
    }
    return sum;
}

static void stone_add_vertex(geometry *g, const float *field, vec3 on_sphere, float radius_min,
                             float radius_span, float flatten)
{
    vec3 direction = vec3_normalize(on_sphere);
    /* 1 - y^2 is 0 at the poles and 1 round the middle: a squat stone. */
    float shape =
        (1 - flatten) * stone_field_at(field, direction) + flatten * (1 - direction.y * direction.y);
    geometry_vertex(g, vec3_scale(direction, radius_min + radius_span * shape), direction, stone_color);
}

/* Replaces the normals of vertices first.. with the area-weighted mean of
   their faces' normals. */
static void stone_smooth_normals(geometry *g, int first, int first_index)
{
    for (int v = first; v < g->vertex_count; v++)
        for (int c = 0; c < 3; c++)
            g->vertices[v].normal[c] = 0;
    for (int t = first_index; t < g->index_count; t += 3) {
        gfx_vertex *corner[3];
        vec3 p[3];
        for (int k = 0; k < 3; k++) {
            corner[k] = &g->vertices[g->indices[t + k]];
            p[k] = vec3_make(corner[k]->position[0], corner[k]->position[1], corner[k]->position[2]);
        }
        /* The cross product's length is twice the area: the weighting. */
        vec3 face = vec3_cross(vec3_sub(p[1], p[0]), vec3_sub(p[2], p[0]));
        for (int k = 0; k < 3; k++) {
            corner[k]->normal[0] += face.x;
            corner[k]->normal[1] += face.y;
            corner[k]->normal[2] += face.z;
        }
    }
    for (int v = first; v < g->vertex_count; v++) {
        float *normal = g->vertices[v].normal;
        vec3 unit = vec3_normalize(vec3_make(normal[0], normal[1], normal[2]));
        normal[0] = unit.x;
        normal[1] = unit.y;
        normal[2] = unit.z;
    }
}

void stone_build_geometry(const stone_desc *desc, geometry *g)
{
    float radius_min = desc->radius_min > 0 ? desc->radius_min : STONE_DEFAULT_RADIUS_MIN_M;
    float radius_max = desc->radius_max > 0 ? desc->radius_max : STONE_DEFAULT_RADIUS_MAX_M;
    if (radius_max < radius_min)
        radius_max = radius_min;
    int subdivisions = desc->subdivisions > 0 ? desc->subdivisions : STONE_DEFAULT_SUBDIVISIONS;
    if (subdivisions > STONE_MAX_SUBDIVISIONS)
        subdivisions = STONE_MAX_SUBDIVISIONS;
    float flatten = desc->flatten > 0 ? desc->flatten : STONE_DEFAULT_FLATTEN;
    if (flatten > 1)
        flatten = 1;

    float field[STONE_FIELD_SIZE * STONE_FIELD_SIZE * STONE_FIELD_SIZE];
    noise_desc noise = {.dims = 3,
                        .size = {STONE_FIELD_SIZE, STONE_FIELD_SIZE, STONE_FIELD_SIZE},
                        .wrap = {true, true, true},
                        .smoothing = STONE_FIELD_SMOOTHING,
                        .seed = desc->seed};
    noise_generate(&noise, field);
    noise_normalize(field, noise_count(&noise), 0, 1);

    stone_layout layout = {.n = 1 << subdivisions};
    int n = layout.n;
    layout.first_interior = STONE_CORNERS + STONE_EDGES * (n - 1);
    layout.interior_per_face = (n - 1) * (n - 2) / 2;
    stone_collect_edges(&layout.edges);

    int first = g->vertex_count, first_index = g->index_count;
    float span = radius_max - radius_min;
    vec3 corners[STONE_CORNERS];
    for (int c = 0; c < STONE_CORNERS; c++) {
        corners[c] = stone_corner(c);
        stone_add_vertex(g, field, corners[c], radius_min, span, flatten);
    }
    for (int e = 0; e < STONE_EDGES; e++)
        for (int step = 1; step < n; step++)
            stone_add_vertex(g, field,
                             vec3_lerp(corners[layout.edges.ends[e][0]], corners[layout.edges.ends[e][1]],
                                       (float)step / (float)n),
                             radius_min, span, flatten);
    for (int f = 0; f < STONE_FACES; f++) {
        vec3 a = corners[stone_face_corners[f][0]];
        vec3 along_b = vec3_sub(corners[stone_face_corners[f][1]], a);
        vec3 along_c = vec3_sub(corners[stone_face_corners[f][2]], a);
        for (int j = 1; j < n - 1; j++)
            for (int i = 1; i + j < n; i++) {
                vec3 p = vec3_add(a, vec3_add(vec3_scale(along_b, (float)i / (float)n),
                                              vec3_scale(along_c, (float)j / (float)n)));
                stone_add_vertex(g, field, p, radius_min, span, flatten);
            }
    }

    for (int f = 0; f < STONE_FACES; f++)
        for (int j = 0; j < n; j++)
            for (int i = 0; i + j < n; i++) {
                uint32_t here = (uint32_t)(first + stone_grid_index(&layout, f, i, j));
                uint32_t right = (uint32_t)(first + stone_grid_index(&layout, f, i + 1, j));
                uint32_t up = (uint32_t)(first + stone_grid_index(&layout, f, i, j + 1));
                geometry_triangle(g, here, right, up);
                if (i + j + 1 < n)
                    geometry_triangle(g, right,
                                      (uint32_t)(first + stone_grid_index(&layout, f, i + 1, j + 1)), up);
            }

    if (!g->overflow)
        stone_smooth_normals(g, first, first_index);
}
