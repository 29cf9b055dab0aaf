/* Frozen lakes: see ice.h for the manual. */
#include "scene/ice.h"

#include <stdlib.h>
#include <string.h>

#define ICE_DEFAULT_MIN_DEPTH_M 0.05f
#define ICE_DEFAULT_LAKE_DEPTH_M 0.5f
#define ICE_DEFAULT_MAX_DEPTH_M 5.0f
#define ICE_DEFAULT_MIN_AREA_M2 300.0f
#define ICE_DEFAULT_THICKNESS_M 0.25f
#define ICE_DEFAULT_UV_SCALE_M 96.0f

/* Label values used only while ice_find runs: a sample of the patch being
   measured, and a sample of a patch that stays dry. Both are above any
   lake number. */
#define ICE_LABEL_PENDING 254
#define ICE_LABEL_DRY 255

/* A sample in the order the flood visits them: by ground height, ties by
   index, so the order is the same with any sort. */
typedef struct ice_sample {
    float height;
    int32_t index;
} ice_sample;

/* Scratch layout, every array one entry per sample. */
typedef struct ice_scratch {
    ice_sample *order;
    int32_t *parent; /* union-find forest of the flooded patches */
    int32_t *next;   /* each patch's samples form one cycle through next */
    float *bottom;   /* at a patch's root: its lowest ground */
    float *water;    /* water level; the ground until the sample is frozen under a lake */
} ice_scratch;

/* Flags kept in the label bytes while the flood runs. */
#define ICE_FLAG_FLOODED 1 /* the rising water has reached the sample */
#define ICE_FLAG_OPEN 2    /* at a patch's root: the patch drains (no more water collects) */

size_t ice_label_bytes(const terrain *t)
{
    return (size_t)t->samples * (size_t)t->samples;
}

size_t ice_scratch_bytes(const terrain *t)
{
    return (size_t)t->samples * (size_t)t->samples *
           (sizeof(ice_sample) + 2 * sizeof(int32_t) + 2 * sizeof(float));
}

static float ice_default(float value, float fallback)
{
    return value > 0 ? value : fallback;
}

/* ------------------------------------------------------------ flood */

/* A height's bits turned into a key that sorts as the heights do: -0
   folded into +0 (they compare equal), negatives' bits reversed. */
static uint32_t ice_sort_key(float height)
{
    height += 0.0f;
    uint32_t bits;
    memcpy(&bits, &height, sizeof bits);
    return bits >> 31 ? ~bits : bits | 0x80000000u;
}

/* Samples listed in index order, sorted by height, ties by index: a
   byte-at-a-time radix sort of the keys, stable, so equal heights keep
   their index order. spare holds as many samples; after the four passes
   the result is back in order. About a third of the flood's time went to a
   qsort through a comparison function. */
static void ice_sort(ice_sample *order, ice_sample *spare, size_t count)
{
    for (int shift = 0; shift < 32; shift += 8) {
        size_t start[257] = {0};
        for (size_t s = 0; s < count; s++)
            start[(ice_sort_key(order[s].height) >> shift & 255) + 1]++;
        for (int digit = 0; digit < 256; digit++)
            start[digit + 1] += start[digit];
        for (size_t s = 0; s < count; s++)
            spare[start[ice_sort_key(order[s].height) >> shift & 255]++] = order[s];
        ice_sample *sorted = spare;
        spare = order;
        order = sorted;
    }
}

static int32_t ice_root(int32_t *parent, int32_t s)
{
    while (parent[s] != s) {
        parent[s] = parent[parent[s]]; /* path halving keeps later finds short */
        s = parent[s];
    }
    return s;
}

/* The patch of root stops collecting water: every sample of it gets level. */
static void ice_freeze(ice_scratch *m, uint8_t *flags, int32_t root, float level)
{
    int32_t s = root;
    do {
        m->water[s] = level;
        s = m->next[s];
    } while (s != root);
    flags[root] |= ICE_FLAG_OPEN;
}

/* Water rising to height meets patches a and b (roots). A patch still
   collecting water is full to the brim at this height; if the other side
   drains, it spills there and freezes at this level, the spill height. A
   patch that would grow deeper than max_depth drains instead, at its
   bottom + max_depth. Returns the root of the joined patch. */
static int32_t ice_join(ice_scratch *m, uint8_t *flags, int32_t a, int32_t b, float height, float max_depth)
{
    int32_t root[2] = {a, b};
    for (int k = 0; k < 2; k++)
        if (!(flags[root[k]] & ICE_FLAG_OPEN) && height - m->bottom[root[k]] > max_depth)
            ice_freeze(m, flags, root[k], m->bottom[root[k]] + max_depth);
    bool open = (flags[a] | flags[b]) & ICE_FLAG_OPEN;
    if (open)
        for (int k = 0; k < 2; k++)
            if (!(flags[root[k]] & ICE_FLAG_OPEN))
                ice_freeze(m, flags, root[k], height);
    m->parent[b] = a;
    int32_t after_a = m->next[a];
    m->next[a] = m->next[b];
    m->next[b] = after_a; /* two cycles become one */
    if (m->bottom[b] < m->bottom[a])
        m->bottom[a] = m->bottom[b];
    flags[a] |= open ? ICE_FLAG_OPEN : 0;
    return a;
}

/* Raises the water over the whole map, lowest ground first, keeping each
   connected flooded patch as one set. Patches touching the border drain
   off the map. The result is the priority-flood water level wherever no
   hollow is deeper than max_depth. flags: a zeroed byte per sample. */
static void ice_flood(const terrain *t, ice_scratch *m, uint8_t *flags, float max_depth)
{
    int n = t->samples;
    size_t count = (size_t)n * (size_t)n;
    for (size_t s = 0; s < count; s++)
        m->order[s] = (ice_sample){t->height[s], (int32_t)s};
    /* parent and next, not yet in use, side by side hold count samples. */
    ice_sort(m->order, (ice_sample *)m->parent, count);
    for (size_t k = 0; k < count; k++) {
        int32_t s = m->order[k].index;
        float height = m->order[k].height;
        int i = s % n, j = s / n;
        m->parent[s] = s;
        m->next[s] = s;
        m->bottom[s] = height;
        m->water[s] = height;
        flags[s] = ICE_FLAG_FLOODED | (i == 0 || j == 0 || i == n - 1 || j == n - 1 ? ICE_FLAG_OPEN : 0);
        int32_t root = s;
        const int neighbour[4] = {i > 0 ? -1 : 0, i < n - 1 ? 1 : 0, j > 0 ? -n : 0, j < n - 1 ? n : 0};
        for (int d = 0; d < 4; d++) {
            int32_t other = s + neighbour[d];
            if (other == s || !(flags[other] & ICE_FLAG_FLOODED))
                continue;
            int32_t other_root = ice_root(m->parent, other);
            if (other_root != root)
                root = ice_join(m, flags, root, other_root, height, max_depth);
        }
    }
}

/* ------------------------------------------------------------ lakes */

static bool ice_is_wet(const ice_sheet *ice, const float *water, int s)
{
    return water[s] - ice->terrain->height[s] > ice->desc.min_depth_m;
}

/* Collects the 4-connected wet patch around seed into patch[] (marking it
   pending) and measures it. Returns the number of samples. */
static int ice_measure_patch(ice_sheet *ice, const float *water, int seed, int32_t *patch, ice_lake *lake)
{
    const terrain *t = ice->terrain;
    int n = t->samples, count = 0;
    double sum_x = 0, sum_z = 0;
    int min_i = n, min_j = n, max_i = -1, max_j = -1;
    float depth = 0;
    ice->labels[seed] = ICE_LABEL_PENDING;
    patch[count++] = seed;
    for (int next = 0; next < count; next++) {
        int s = patch[next], i = s % n, j = s / n;
        sum_x += i;
        sum_z += j;
        min_i = i < min_i ? i : min_i;
        max_i = i > max_i ? i : max_i;
        min_j = j < min_j ? j : min_j;
        max_j = j > max_j ? j : max_j;
        float here = water[s] - t->height[s];
        depth = here > depth ? here : depth;
        const int neighbour[4] = {i > 0 ? -1 : 0, i < n - 1 ? 1 : 0, j > 0 ? -n : 0, j < n - 1 ? n : 0};
        for (int k = 0; k < 4; k++) {
            int other = s + neighbour[k];
            if (ice->labels[other] == 0 && ice_is_wet(ice, water, other)) {
                ice->labels[other] = ICE_LABEL_PENDING;
                patch[count++] = other;
            }
        }
    }
    float cell = t->cell_m, origin = -t->half_size_m;
    *lake = (ice_lake){
        .level_m = water[seed],
        .depth_m = depth,
        .area_m2 = (float)count * cell * cell,
        .centre_x = origin + (float)(sum_x / count) * cell,
        .centre_z = origin + (float)(sum_z / count) * cell,
        .min_x = origin + (float)min_i * cell,
        .min_z = origin + (float)min_j * cell,
        .max_x = origin + (float)max_i * cell,
        .max_z = origin + (float)max_j * cell,
    };
    return count;
}

static void ice_relabel(ice_sheet *ice, uint8_t from, uint8_t to)
{
    size_t count = ice_label_bytes(ice->terrain);
    for (size_t s = 0; s < count; s++)
        if (ice->labels[s] == from)
            ice->labels[s] = to;
}

/* Keeps a measured patch as a lake if it is large and deep enough and, once
   the list is full, larger than the smallest lake kept so far. */
static void ice_keep_or_drop(ice_sheet *ice, const ice_lake *lake, const int32_t *patch, int count)
{
    uint8_t label = ICE_LABEL_DRY;
    if (lake->area_m2 >= ice->desc.min_area_m2 && lake->depth_m >= ice->desc.lake_depth_m) {
        if (ice->lake_count < ICE_MAX_LAKES) {
            ice->lakes[ice->lake_count++] = *lake;
            label = (uint8_t)ice->lake_count;
        } else {
            int smallest = 0;
            for (int k = 1; k < ice->lake_count; k++)
                if (ice->lakes[k].area_m2 < ice->lakes[smallest].area_m2)
                    smallest = k;
            if (lake->area_m2 > ice->lakes[smallest].area_m2) {
                ice_relabel(ice, (uint8_t)(smallest + 1), ICE_LABEL_DRY);
                ice->lakes[smallest] = *lake;
                label = (uint8_t)(smallest + 1);
            }
        }
    }
    for (int k = 0; k < count; k++)
        ice->labels[patch[k]] = label;
}

/* Largest first; equal areas (rare) by position, so the order is fixed. */
static bool ice_lake_before(const ice_lake *a, const ice_lake *b)
{
    if (a->area_m2 != b->area_m2)
        return a->area_m2 > b->area_m2;
    return a->centre_z < b->centre_z || (a->centre_z == b->centre_z && a->centre_x < b->centre_x);
}

static void ice_sort_lakes(ice_sheet *ice)
{
    uint8_t order[ICE_MAX_LAKES], new_label[ICE_MAX_LAKES + 1];
    for (int k = 0; k < ice->lake_count; k++) {
        int at = k;
        while (at > 0 && ice_lake_before(&ice->lakes[k], &ice->lakes[order[at - 1]])) {
            order[at] = order[at - 1];
            at--;
        }
        order[at] = (uint8_t)k;
    }
    ice_lake sorted[ICE_MAX_LAKES];
    new_label[0] = 0;
    for (int k = 0; k < ice->lake_count; k++) {
        sorted[k] = ice->lakes[order[k]];
        new_label[order[k] + 1] = (uint8_t)(k + 1);
    }
    for (int k = 0; k < ice->lake_count; k++)
        ice->lakes[k] = sorted[k];
    size_t count = ice_label_bytes(ice->terrain);
    for (size_t s = 0; s < count; s++)
        ice->labels[s] = ice->labels[s] == ICE_LABEL_DRY ? 0 : new_label[ice->labels[s]];
}

int ice_find(ice_sheet *ice, const ice_desc *desc, const terrain *t, uint8_t *labels, void *scratch)
{
    *ice = (ice_sheet){
        .terrain = t,
        .desc = {ice_default(desc->min_depth_m, ICE_DEFAULT_MIN_DEPTH_M),
                 ice_default(desc->lake_depth_m, ICE_DEFAULT_LAKE_DEPTH_M),
                 ice_default(desc->max_depth_m, ICE_DEFAULT_MAX_DEPTH_M),
                 ice_default(desc->min_area_m2, ICE_DEFAULT_MIN_AREA_M2),
                 ice_default(desc->thickness_m, ICE_DEFAULT_THICKNESS_M),
                 ice_default(desc->uv_scale_m, ICE_DEFAULT_UV_SCALE_M)},
        .labels = labels,
    };
    size_t count = ice_label_bytes(t);
    ice_scratch m;
    m.order = scratch;
    m.parent = (int32_t *)(m.order + count);
    m.next = m.parent + count;
    m.bottom = (float *)(m.next + count);
    m.water = m.bottom + count;
    for (size_t s = 0; s < count; s++)
        labels[s] = 0;
    ice_flood(t, &m, labels, ice->desc.max_depth_m);
    for (size_t s = 0; s < count; s++)
        labels[s] = 0;

    /* The flood is over; the parent array holds the patch being measured. */
    int32_t *patch = m.parent;
    for (size_t s = 0; s < count; s++)
        if (labels[s] == 0 && ice_is_wet(ice, m.water, (int)s)) {
            ice_lake lake;
            int size = ice_measure_patch(ice, m.water, (int)s, patch, &lake);
            ice_keep_or_drop(ice, &lake, patch, size);
        }
    ice_sort_lakes(ice);
    return ice->lake_count;
}

/* ------------------------------------------------------------ queries */

/* The lake number (0: none) of grid cell (i, j): that of its first lake
   corner. Off the grid there is no ice. */
static int ice_cell_lake(const ice_sheet *ice, int i, int j)
{
    const terrain *t = ice->terrain;
    if (i < 0 || j < 0 || i >= t->desc.cells || j >= t->desc.cells)
        return 0;
    const uint8_t *corner = ice->labels + i + (size_t)j * t->samples;
    if (corner[0])
        return corner[0];
    if (corner[1])
        return corner[1];
    if (corner[t->samples])
        return corner[t->samples];
    return corner[t->samples + 1];
}

const ice_lake *ice_lake_at(const ice_sheet *ice, float x, float z)
{
    const terrain *t = ice->terrain;
    float u = (x + t->half_size_m) / t->cell_m, v = (z + t->half_size_m) / t->cell_m;
    if (u < 0 || v < 0)
        return 0;
    int lake = ice_cell_lake(ice, (int)u, (int)v);
    if (!lake)
        return 0;
    const ice_lake *found = &ice->lakes[lake - 1];
    return terrain_height_at(t, x, z) < found->level_m ? found : 0;
}

bool ice_covers(const ice_sheet *ice, float x, float z)
{
    return ice_lake_at(ice, x, z) != 0;
}

/* ------------------------------------------------------------ mesh */

static void ice_quad(geometry *g, const vec3 corner[4], vec3 normal, const float color[4], const float uv[8])
{
    uint32_t first = 0;
    for (int k = 0; k < 4; k++) {
        uint32_t index = geometry_vertex_uv(g, corner[k], normal, color, uv[2 * k], uv[2 * k + 1]);
        if (k == 0)
            first = index;
    }
    geometry_triangle(g, first, first + 1, first + 2);
    geometry_triangle(g, first, first + 2, first + 3);
}

/* The top and bottom layers over cells i0 .. i1-1 of row j. */
static void ice_layers(const ice_sheet *ice, geometry *g, int i0, int i1, int j, float top)
{
    static const float top_color[4] = {ICE_TOP_RGBA}, bottom_color[4] = {ICE_BOTTOM_RGBA};
    const terrain *t = ice->terrain;
    float cell = t->cell_m, scale = ice->desc.uv_scale_m, bottom = top - ice->desc.thickness_m;
    float x0 = -t->half_size_m + (float)i0 * cell, x1 = -t->half_size_m + (float)i1 * cell;
    float z0 = -t->half_size_m + (float)j * cell, z1 = z0 + cell;
    /* (x0,z0) -> (x0,z1) -> (x1,z1) -> (x1,z0) turns counter-clockwise from +y. */
    float uv[8] = {x0 / scale, z0 / scale, x0 / scale, z1 / scale,
                   x1 / scale, z1 / scale, x1 / scale, z0 / scale};
    vec3 up = vec3_make(0, 1, 0);
    ice_quad(g, (vec3[4]){{x0, top, z0}, {x0, top, z1}, {x1, top, z1}, {x1, top, z0}}, up, top_color, uv);
    ice_quad(g, (vec3[4]){{x0, bottom, z0}, {x0, bottom, z1}, {x1, bottom, z1}, {x1, bottom, z0}}, up,
             bottom_color, uv);
}

void ice_build_geometry(const ice_sheet *ice, geometry *g)
{
    static const float skirt_color[4] = {ICE_SKIRT_RGBA};
    /* The four sides of a cell: offset to the neighbour, and the outline
       edge's endpoints as (x, z) offsets in cells, ordered so that the
       skirt quad turns counter-clockwise seen from outside. */
    static const int side_step[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
    static const float side_edge[4][4] = {{0, 0, 0, 1}, {1, 1, 1, 0}, {1, 0, 0, 0}, {0, 1, 1, 1}};
    const terrain *t = ice->terrain;
    float cell = t->cell_m, scale = ice->desc.uv_scale_m, thickness = ice->desc.thickness_m;
    for (int j = 0; j < t->desc.cells; j++) {
        /* The layers are flat, so a row's run of cells of one lake is one quad. */
        int run_start = 0, run_lake = 0;
        for (int i = 0; i <= t->desc.cells; i++) {
            int lake = i < t->desc.cells ? ice_cell_lake(ice, i, j) : 0;
            if (lake != run_lake) {
                if (run_lake)
                    ice_layers(ice, g, run_start, i, j, ice->lakes[run_lake - 1].level_m);
                run_start = i;
                run_lake = lake;
            }
            if (!lake)
                continue;
            float top = ice->lakes[lake - 1].level_m, bottom = top - thickness;
            float x0 = -t->half_size_m + (float)i * cell, z0 = -t->half_size_m + (float)j * cell;
            for (int side = 0; side < 4; side++) {
                if (ice_cell_lake(ice, i + side_step[side][0], j + side_step[side][1]) == lake)
                    continue;
                const float *e = side_edge[side];
                float ax = x0 + e[0] * cell, az = z0 + e[1] * cell, bx = x0 + e[2] * cell,
                      bz = z0 + e[3] * cell;
                float skirt_uv[8] = {
                    0, 0, cell / scale, 0, cell / scale, thickness / scale, 0, thickness / scale};
                ice_quad(g, (vec3[4]){{ax, top, az}, {ax, bottom, az}, {bx, bottom, bz}, {bx, top, bz}},
                         vec3_make((float)side_step[side][0], 0, (float)side_step[side][1]), skirt_color,
                         skirt_uv);
            }
        }
    }
}
