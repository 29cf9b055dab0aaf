/* The winter mountains: see terrain.h for the manual. */
#include "scene/terrain.h"

#include <math.h>
#include <stdbool.h>

#include "gen/noise.h"

#define TERRAIN_DEFAULT_CELLS 512
#define TERRAIN_DEFAULT_SIZE_M 1536.0f
#define TERRAIN_DEFAULT_SMOOTH_HEIGHT_M 50.0f
#define TERRAIN_DEFAULT_ROUGH_HEIGHT_M 320.0f
#define TERRAIN_DEFAULT_SMOOTH_SMOOTHING 2.2f
#define TERRAIN_DEFAULT_ROUGH_SMOOTHING 2.4f
#define TERRAIN_DEFAULT_PLAINS_FRACTION 0.5f
#define TERRAIN_DEFAULT_RIM_WIDTH_M 300.0f
#define TERRAIN_DEFAULT_UV_SCALE_M 24.0f

/* The rough map draws from its own stream, so changing one map's size or
   smoothing never reshuffles the other. */
#define TERRAIN_ROUGH_SEED_SALT 0x524f554748ull /* "ROUGH" */
#define TERRAIN_RIDGE_SEED_SALT 0x5249444745ull /* "RIDGE" */

/* Ridges and peaks: a finer midpoint-displacement field folded about its
   middle (1 - |2n - 1|, squared) is sharp where the fold is, so crests and
   arêtes run across the mountains; it scales the mountains' height from
   RIDGE_FLOOR (in the gullies) to RIDGE_FLOOR + RIDGE_SPAN (on a crest).
   Mountains only: the plains, where the film walks, keep their heights. */
#define TERRAIN_RIDGE_SMOOTHING 2.0f
#define TERRAIN_RIDGE_FLOOR 0.45f
#define TERRAIN_RIDGE_SPAN 0.9f

/* Passes of the crease-removing blur over the rough map (each one a 1-2-1
   filter along x, then along z). */
#define TERRAIN_ROUGH_BLUR_PASSES 2

/* At the very border the rough noise is remapped into the top
   (1 - RIM_LEVEL) of its range: mountains everywhere, still rough. */
#define TERRAIN_RIM_LEVEL 0.8f
/* The rim band is rim_width_m times MIN (where the rough noise is lowest)
   to MIN + SPREAD (where it is highest): ridges reach in from the border
   where the noise has mountains anyway, passes stay narrow. */
#define TERRAIN_RIM_WIDTH_MIN 0.3f
#define TERRAIN_RIM_WIDTH_SPREAD 1.6f

/* Rock by slope, as tan of the angle: snow starts to slide off at 30
   degrees (0.577) and none holds at 40 degrees (0.839). */
#define TERRAIN_ROCK_SLOPE_START 0.577f
#define TERRAIN_ROCK_SLOPE_FULL 0.839f
/* Rock by altitude of the mountains: the wind strips the upper peaks. As
   fractions of rough_height_m. */
#define TERRAIN_ROCK_ROUGH_START 0.45f
#define TERRAIN_ROCK_ROUGH_FULL 0.8f

/* The walking camera averages the ground over a 3x3 tent of points one
   cell apart, which irons out the creases bilinear interpolation has at
   every cell edge, but keeps at least this share of its height above the
   ground right under it. */
#define TERRAIN_WALK_MIN_CLEARANCE 0.5f

static float terrain_default(float value, float fallback)
{
    return value > 0 ? value : fallback;
}

static float terrain_clamp01(float v)
{
    return v < 0 ? 0 : v > 1 ? 1 : v;
}

/* 0 below edge0, 1 above edge1, a C1 cubic between. */
static float terrain_smoothstep(float edge0, float edge1, float v)
{
    float t = terrain_clamp01((v - edge0) / (edge1 - edge0));
    return t * t * (3 - 2 * t);
}

static terrain_desc terrain_resolve(const terrain_desc *desc)
{
    terrain_desc d = *desc;
    if (d.cells <= 0)
        d.cells = TERRAIN_DEFAULT_CELLS;
    d.size_m = terrain_default(d.size_m, TERRAIN_DEFAULT_SIZE_M);
    d.smooth_height_m = terrain_default(d.smooth_height_m, TERRAIN_DEFAULT_SMOOTH_HEIGHT_M);
    d.rough_height_m = terrain_default(d.rough_height_m, TERRAIN_DEFAULT_ROUGH_HEIGHT_M);
    d.smooth_smoothing = terrain_default(d.smooth_smoothing, TERRAIN_DEFAULT_SMOOTH_SMOOTHING);
    d.rough_smoothing = terrain_default(d.rough_smoothing, TERRAIN_DEFAULT_ROUGH_SMOOTHING);
    d.plains_fraction = terrain_default(d.plains_fraction, TERRAIN_DEFAULT_PLAINS_FRACTION);
    if (d.plains_fraction > 0.95f)
        d.plains_fraction = 0.95f;
    d.rim_width_m = terrain_default(d.rim_width_m, TERRAIN_DEFAULT_RIM_WIDTH_M);
    d.uv_scale_m = terrain_default(d.uv_scale_m, TERRAIN_DEFAULT_UV_SCALE_M);
    return d;
}

size_t terrain_buffer_floats(const terrain_desc *desc)
{
    terrain_desc d = terrain_resolve(desc);
    size_t samples = (size_t)d.cells + 1;
    return 3 * samples * samples;
}

void terrain_init(terrain *t, const terrain_desc *desc, float *buffer)
{
    t->desc = terrain_resolve(desc);
    t->samples = t->desc.cells + 1;
    t->cell_m = t->desc.size_m / (float)t->desc.cells;
    t->half_size_m = t->desc.size_m * 0.5f;
    size_t count = (size_t)t->samples * (size_t)t->samples;
    t->smooth = buffer;
    t->rough = buffer + count;
    t->height = buffer + 2 * count;
}

void terrain_sum(terrain *t)
{
    size_t count = (size_t)t->samples * (size_t)t->samples;
    for (size_t i = 0; i < count; i++)
        t->height[i] = t->smooth[i] + t->rough[i];
}

/* 0 inside, rising smoothly to 1 at the border of the map. The two axes
   combine like independent probabilities, so the corners round off
   instead of creasing along the diagonals; the band's width follows the
   rough noise (width_scale), so its inner edge wanders instead of drawing
   a square. */
static float terrain_rim(const terrain *t, int i, int j, float width_scale)
{
    int from_edge_i = i < t->desc.cells - i ? i : t->desc.cells - i;
    int from_edge_j = j < t->desc.cells - j ? j : t->desc.cells - j;
    float width = t->desc.rim_width_m * width_scale;
    float inside_i = terrain_smoothstep(0, width, (float)from_edge_i * t->cell_m);
    float inside_j = terrain_smoothstep(0, width, (float)from_edge_j * t->cell_m);
    return 1 - inside_i * inside_j;
}

/* One pass of the 1-2-1 binomial filter along count values step apart, in
   place; the ends keep their values. */
static void terrain_blur_line(float *values, int count, size_t step)
{
    float before = values[0];
    for (int k = 1; k + 1 < count; k++) {
        float here = values[k * step];
        values[k * step] = (before + 2 * here + values[(k + 1) * step]) * 0.25f;
        before = here;
    }
}

void terrain_generate(terrain *t, const terrain_desc *desc, float *buffer)
{
    terrain_init(t, desc, buffer);
    const terrain_desc *d = &t->desc;
    int n = t->samples;
    size_t count = (size_t)n * (size_t)n;

    noise_desc smooth = {.dims = 2, .size = {n, n}, .smoothing = d->smooth_smoothing, .seed = d->seed};
    noise_generate(&smooth, t->smooth);
    noise_normalize(t->smooth, count, 0, d->smooth_height_m);

    noise_desc rough = {.dims = 2,
                        .size = {n, n},
                        .smoothing = d->rough_smoothing,
                        .seed = d->seed ^ TERRAIN_ROUGH_SEED_SALT};
    noise_generate(&rough, t->rough);
    /* Midpoint displacement leaves creases along the grid axes of its
       coarse blocks; on the steep mountains they read as vertical curtains.
       A light blur irons them out and keeps the relief. */
    for (int pass = 0; pass < TERRAIN_ROUGH_BLUR_PASSES; pass++) {
        for (int row = 0; row < n; row++)
            terrain_blur_line(t->rough + (size_t)row * n, n, 1);
        for (int column = 0; column < n; column++)
            terrain_blur_line(t->rough + column, n, (size_t)n);
    }
    noise_normalize(t->rough, count, 0, 1);

    /* The height map is free until the sum: it holds the ridge field. */
    noise_desc ridge = {.dims = 2, .size = {n, n}, .smoothing = TERRAIN_RIDGE_SMOOTHING,
                        .seed = d->seed ^ TERRAIN_RIDGE_SEED_SALT};
    noise_generate(&ridge, t->height);
    noise_normalize(t->height, count, 0, 1);

    /* Mountains only where the rough noise is above the plains share; the
       square makes them rise from the plains without a crease. */
    float plains = d->plains_fraction;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            size_t at = i + (size_t)j * n;
            float r = t->rough[at];
            float rim = terrain_rim(t, i, j, TERRAIN_RIM_WIDTH_MIN + TERRAIN_RIM_WIDTH_SPREAD * r);
            float lifted = r + rim * (TERRAIN_RIM_LEVEL + (1 - TERRAIN_RIM_LEVEL) * r - r);
            float mountain = lifted > plains ? (lifted - plains) / (1 - plains) : 0;
            float fold = 1 - fabsf(2 * t->height[at] - 1);
            float crest = TERRAIN_RIDGE_FLOOR + TERRAIN_RIDGE_SPAN * fold * fold;
            /* Towards the border the full height returns: the wall closes. */
            crest += (1 - crest) * rim * rim * rim;
            t->rough[at] = d->rough_height_m * mountain * mountain * crest;
        }
    terrain_sum(t);
}

/* ------------------------------------------------------------ queries */

typedef struct terrain_spot {
    int i, j;     /* the sample at the low corner of the cell */
    float fx, fz; /* 0..1 across the cell */
} terrain_spot;

static terrain_spot terrain_locate(const terrain *t, float x, float z)
{
    float cells = (float)t->desc.cells;
    float u = (x + t->half_size_m) / t->cell_m, v = (z + t->half_size_m) / t->cell_m;
    u = u < 0 ? 0 : u > cells ? cells : u;
    v = v < 0 ? 0 : v > cells ? cells : v;
    terrain_spot s = {(int)u, (int)v, 0, 0};
    if (s.i > t->desc.cells - 1)
        s.i = t->desc.cells - 1;
    if (s.j > t->desc.cells - 1)
        s.j = t->desc.cells - 1;
    s.fx = u - (float)s.i;
    s.fz = v - (float)s.j;
    return s;
}

static float terrain_bilinear(float h00, float h10, float h01, float h11, float fx, float fz)
{
    float low = h00 + (h10 - h00) * fx, high = h01 + (h11 - h01) * fx;
    return low + (high - low) * fz;
}

static float terrain_map_at(const terrain *t, const float *map, float x, float z)
{
    terrain_spot s = terrain_locate(t, x, z);
    const float *p = map + s.i + (size_t)s.j * t->samples;
    return terrain_bilinear(p[0], p[1], p[t->samples], p[t->samples + 1], s.fx, s.fz);
}

float terrain_height_at(const terrain *t, float x, float z)
{
    return terrain_map_at(t, t->height, x, z);
}
float terrain_smooth_height_at(const terrain *t, float x, float z)
{
    return terrain_map_at(t, t->smooth, x, z);
}
float terrain_rough_height_at(const terrain *t, float x, float z)
{
    return terrain_map_at(t, t->rough, x, z);
}

static float terrain_sample(const terrain *t, const float *map, int i, int j)
{
    int last = t->desc.cells;
    i = i < 0 ? 0 : i > last ? last : i;
    j = j < 0 ? 0 : j > last ? last : j;
    return map[i + (size_t)j * t->samples];
}

/* Height change per metre at sample (i, j), measured over +-reach samples
   (one-sided at the border, where the clamped neighbour is the sample). */
static void terrain_sample_gradient(const terrain *t, const float *map, int i, int j, int reach, float *dx,
                                    float *dz)
{
    int last = t->desc.cells;
    int left = i - reach < 0 ? 0 : i - reach, right = i + reach > last ? last : i + reach;
    int near = j - reach < 0 ? 0 : j - reach, far = j + reach > last ? last : j + reach;
    *dx = (terrain_sample(t, map, right, j) - terrain_sample(t, map, left, j)) /
          ((float)(right - left) * t->cell_m);
    *dz = (terrain_sample(t, map, i, far) - terrain_sample(t, map, i, near)) /
          ((float)(far - near) * t->cell_m);
}

static void terrain_gradient_at(const terrain *t, const float *map, float x, float z, float *dx, float *dz)
{
    terrain_spot s = terrain_locate(t, x, z);
    float gx[4], gz[4];
    for (int corner = 0; corner < 4; corner++)
        terrain_sample_gradient(t, map, s.i + (corner & 1), s.j + (corner >> 1), 1, &gx[corner], &gz[corner]);
    *dx = terrain_bilinear(gx[0], gx[1], gx[2], gx[3], s.fx, s.fz);
    *dz = terrain_bilinear(gz[0], gz[1], gz[2], gz[3], s.fx, s.fz);
}

vec3 terrain_normal_at(const terrain *t, float x, float z)
{
    float dx, dz;
    terrain_gradient_at(t, t->height, x, z, &dx, &dz);
    return vec3_normalize(vec3_make(-dx, 1, -dz));
}

static float terrain_map_slope_at(const terrain *t, const float *map, float x, float z)
{
    float dx, dz;
    terrain_gradient_at(t, map, x, z, &dx, &dz);
    return sqrtf(dx * dx + dz * dz);
}

float terrain_slope_at(const terrain *t, float x, float z)
{
    return terrain_map_slope_at(t, t->height, x, z);
}

float terrain_smooth_slope_at(const terrain *t, float x, float z)
{
    return terrain_map_slope_at(t, t->smooth, x, z);
}

float terrain_rockiness_at(const terrain *t, float x, float z)
{
    float by_slope =
        terrain_smoothstep(TERRAIN_ROCK_SLOPE_START, TERRAIN_ROCK_SLOPE_FULL, terrain_slope_at(t, x, z));
    float peak = terrain_rough_height_at(t, x, z) / t->desc.rough_height_m;
    float by_altitude = terrain_smoothstep(TERRAIN_ROCK_ROUGH_START, TERRAIN_ROCK_ROUGH_FULL, peak);
    return by_slope > by_altitude ? by_slope : by_altitude;
}

vec3 terrain_ground_point(const terrain *t, float x, float z, float above_m)
{
    static const float tent[3] = {1, 2, 1};
    float sum = 0;
    for (int b = 0; b < 3; b++)
        for (int a = 0; a < 3; a++)
            sum += tent[a] * tent[b] *
                   terrain_height_at(t, x + (float)(a - 1) * t->cell_m, z + (float)(b - 1) * t->cell_m);
    float y = sum / 16 + above_m;
    float lowest = terrain_height_at(t, x, z) + above_m * TERRAIN_WALK_MIN_CLEARANCE;
    return vec3_make(x, y > lowest ? y : lowest, z);
}

void terrain_ground_path(const terrain *t, const vec3 *path, int count, float above_m, vec3 *out)
{
    for (int k = 0; k < count; k++)
        out[k] = terrain_ground_point(t, path[k].x, path[k].z, above_m);
}

/* ------------------------------------------------------------ mesh */

/* Mesh vertices per side for a stride (terrain_build_geometry). */
static int terrain_mesh_side(const terrain *t, int stride)
{
    return (t->desc.cells + stride - 1) / stride + 1;
}

/* The heightmap sample of mesh vertex `a` along an axis: every stride-th,
   the last one clamped to the map's edge. */
static int terrain_mesh_sample(int a, int stride, int cells)
{
    return a * stride < cells ? a * stride : cells;
}

void terrain_build_geometry(const terrain *t, int stride, geometry *g)
{
    if (stride < 1)
        stride = 1;
    int cells = t->desc.cells;
    /* Every stride-th sample, plus the last one when stride does not
       divide the cell count, so the mesh always covers the whole map. */
    int side = terrain_mesh_side(t, stride);
    uint32_t first = (uint32_t)g->vertex_count;
    for (int b = 0; b < side; b++)
        for (int a = 0; a < side; a++) {
            int i = terrain_mesh_sample(a, stride, cells), j = terrain_mesh_sample(b, stride, cells);
            float x = -t->half_size_m + (float)i * t->cell_m, z = -t->half_size_m + (float)j * t->cell_m;
            float dx, dz;
            terrain_sample_gradient(t, t->height, i, j, stride, &dx, &dz);
            vec3 normal = vec3_normalize(vec3_make(-dx, 1, -dz));
            float rock = terrain_rockiness_at(t, x, z);
            float color[4] = {TERRAIN_SNOW_R + (TERRAIN_ROCK_R - TERRAIN_SNOW_R) * rock,
                              TERRAIN_SNOW_G + (TERRAIN_ROCK_G - TERRAIN_SNOW_G) * rock,
                              TERRAIN_SNOW_B + (TERRAIN_ROCK_B - TERRAIN_SNOW_B) * rock, 1};
            geometry_vertex_uv(g, vec3_make(x, t->height[i + (size_t)j * t->samples], z), normal, color,
                               x / t->desc.uv_scale_m, z / t->desc.uv_scale_m);
        }
    int quads = side - 1;
    for (int chunk_b = 0; chunk_b < quads; chunk_b += TERRAIN_CHUNK_QUADS)
        for (int chunk_a = 0; chunk_a < quads; chunk_a += TERRAIN_CHUNK_QUADS)
            for (int b = chunk_b; b < quads && b < chunk_b + TERRAIN_CHUNK_QUADS; b++)
                for (int a = chunk_a; a < quads && a < chunk_a + TERRAIN_CHUNK_QUADS; a++) {
                    uint32_t v00 = first + (uint32_t)(a + b * side), v10 = v00 + 1;
                    uint32_t v01 = v00 + (uint32_t)side, v11 = v01 + 1;
                    /* (x, z) -> (x, z+1) -> (x+1, z) turns counter-clockwise seen from +y. */
                    geometry_triangle(g, v00, v01, v10);
                    geometry_triangle(g, v10, v01, v11);
                }
}

int terrain_chunk_count(const terrain *t, int stride)
{
    int per_side = (terrain_mesh_side(t, stride < 1 ? 1 : stride) - 1 + TERRAIN_CHUNK_QUADS - 1) / TERRAIN_CHUNK_QUADS;
    return per_side * per_side;
}

void terrain_chunks(const terrain *t, int stride, terrain_chunk *chunks)
{
    if (stride < 1)
        stride = 1;
    int cells = t->desc.cells, quads = terrain_mesh_side(t, stride) - 1, index = 0;
    for (int chunk_b = 0; chunk_b < quads; chunk_b += TERRAIN_CHUNK_QUADS)
        for (int chunk_a = 0; chunk_a < quads; chunk_a += TERRAIN_CHUNK_QUADS) {
            int end_a = chunk_a + TERRAIN_CHUNK_QUADS < quads ? chunk_a + TERRAIN_CHUNK_QUADS : quads;
            int end_b = chunk_b + TERRAIN_CHUNK_QUADS < quads ? chunk_b + TERRAIN_CHUNK_QUADS : quads;
            terrain_chunk *c = chunks++;
            c->first_index = index;
            c->index_count = 6 * (end_a - chunk_a) * (end_b - chunk_b);
            index += c->index_count;
            float low = INFINITY, high = -INFINITY;
            for (int b = chunk_b; b <= end_b; b++)
                for (int a = chunk_a; a <= end_a; a++) {
                    int i = terrain_mesh_sample(a, stride, cells), j = terrain_mesh_sample(b, stride, cells);
                    float y = t->height[i + (size_t)j * t->samples];
                    low = y < low ? y : low;
                    high = y > high ? y : high;
                }
            int i0 = chunk_a * stride, j0 = chunk_b * stride;
            int i1 = terrain_mesh_sample(end_a, stride, cells), j1 = terrain_mesh_sample(end_b, stride, cells);
            c->min = vec3_make(-t->half_size_m + (float)i0 * t->cell_m, low, -t->half_size_m + (float)j0 * t->cell_m);
            c->max = vec3_make(-t->half_size_m + (float)i1 * t->cell_m, high, -t->half_size_m + (float)j1 * t->cell_m);
        }
}

/* ------------------------------------------------------------ sun */

/* Rows read back by the shadow's sweep: the ground of the nearer ones
   exactly, the shadow of the last. Reading back one row only would blur
   the shadow sideways a little at every row, which over a hundred rows
   lowers the crest of a long shadow by metres. */
#define TERRAIN_SHADOW_HOP_ROWS 8

void terrain_bake_shadow(const terrain *t, vec3 sun, float *shadow_heights)
{
    int last = t->desc.cells;
    /* Rows run across the axis the sun's bearing is nearer: one row
       sunwards then moves the ray at most one sample along its row. */
    bool rows_along_x = fabsf(sun.z) >= fabsf(sun.x);
    float across = rows_along_x ? sun.x : sun.z, down = rows_along_x ? sun.z : sun.x;
    ptrdiff_t row_step = rows_along_x ? t->samples : 1, step = rows_along_x ? 1 : t->samples;
    ptrdiff_t sunward = down > 0 ? row_step : -row_step;
    float shift = across / fabsf(down);                 /* samples along the row per row sunwards */
    float drop = sun.y / fabsf(down) * t->cell_m;       /* how far the ray sinks over that row */
    for (int k = 0; k <= last; k++) {
        /* The sunward row first: nothing beyond it casts a shadow. */
        ptrdiff_t row = (down > 0 ? last - k : k) * row_step;
        float *out = shadow_heights + row;
        for (int s = 0; s <= last; s++)
            out[s * step] = t->height[row + s * step];
        int hops = k < TERRAIN_SHADOW_HOP_ROWS ? k : TERRAIN_SHADOW_HOP_ROWS;
        for (int m = 1; m <= hops; m++) {
            /* Every ray of the row crosses row m at the same fraction
               between two samples (clamped to the row's ends); on a row
               line the bilinear height is linear. */
            const float *from = (m < hops ? t->height : shadow_heights) + row + m * sunward;
            float along = shift * (float)m, whole = floorf(along), f = along - whole, sink = drop * (float)m;
            for (int s = 0; s <= last; s++) {
                int a = s + (int)whole;
                const float *p = from + (a < 0 ? 0 : a < last ? a : last) * step;
                float over = (a < 0 || a >= last ? p[0] : p[0] + (p[step] - p[0]) * f) - sink;
                out[s * step] = over > out[s * step] ? over : out[s * step];
            }
        }
    }
}
