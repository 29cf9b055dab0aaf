/* Tests for the terrain (terrain.h): what the camera, the shaders and the
   other generators rely on. Slopes are measured here with our own central
   differences on the sample grid, not with terrain_slope_at. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scene/terrain.h"

/* A small map for the tests that need many terrains. */
#define SMALL_CELLS 128
/* The shipped map, with every default. */
#define SHIPPED_SEED TERRAIN_SHIPPED_SEED

/* The journey needs plains to walk on: at least a fifth of the map under
   10 degrees (the valley floor is ~0.3 km^2 of 2.4 km^2). The mountains
   must show rock faces: at least 5% over 35 degrees, where snow no longer
   covers the rock. And they must tower over the fog: 200 m of relief at
   least (the fog hides the far side of the valley at ~500 m). */
#define FLAT_DEG 10.0f
#define STEEP_DEG 35.0f
#define MIN_FLAT_SHARE 0.20f
#define MIN_STEEP_SHARE 0.05f
#define MIN_RELIEF_M 200.0f
/* The border is a wall of mountains: its lowest sample stands this much
   above any flat ground of the inner half, so no valley runs out to the
   edge and a walker's eye (2 m) looks at mountainsides, not past them. */
#define BORDER_ABOVE_WALK_M 50.0f

#define HEIGHT_TOLERANCE_M 1e-3f
#define DEGREES (180.0f / MM_PI)

typedef struct generated {
    terrain t;
    float *buffer;
} generated;

static generated make_terrain(terrain_desc desc)
{
    generated g;
    g.buffer = malloc(terrain_buffer_floats(&desc) * sizeof(float));
    assert_non_null(g.buffer);
    terrain_generate(&g.t, &desc, g.buffer);
    return g;
}

static float sample_x(const terrain *t, int i)
{
    return -t->half_size_m + (float)i * t->cell_m;
}

static float sample_height(const terrain *t, int i, int j)
{
    return t->height[i + (size_t)j * t->samples];
}

/* Slope angle at an inner sample from central differences of the heights. */
static float grid_slope_deg(const terrain *t, int i, int j)
{
    float dx = (sample_height(t, i + 1, j) - sample_height(t, i - 1, j)) / (2 * t->cell_m);
    float dz = (sample_height(t, i, j + 1) - sample_height(t, i, j - 1)) / (2 * t->cell_m);
    return atanf(sqrtf(dx * dx + dz * dz)) * DEGREES;
}

static float angle_between_deg(vec3 a, vec3 b)
{
    float c = vec3_dot(vec3_normalize(a), vec3_normalize(b));
    return acosf(c > 1 ? 1 : c < -1 ? -1 : c) * DEGREES;
}

static void terrain_is_deterministic_per_seed_and_seeds_differ(void **state)
{
    terrain_desc desc = {.cells = SMALL_CELLS, .seed = 5};
    generated a = make_terrain(desc), b = make_terrain(desc);
    size_t floats = terrain_buffer_floats(&desc);
    assert_memory_equal(a.buffer, b.buffer, floats * sizeof(float));
    desc.seed = 6;
    generated c = make_terrain(desc);
    size_t count = (size_t)a.t.samples * a.t.samples, differing = 0;
    for (size_t s = 0; s < count; s++)
        differing += a.t.height[s] != c.t.height[s];
    /* Only the very border could agree by chance (both are mountains). */
    assert_true(differing > count * 9 / 10);
    free(a.buffer);
    free(b.buffer);
    free(c.buffer);
}

static void shipped_terrain_has_plains_and_rocky_peaks(void **state)
{
    generated g = make_terrain((terrain_desc){.seed = SHIPPED_SEED});
    const terrain *t = &g.t;
    int n = t->samples, flat = 0, steep = 0, inner = 0;
    float lowest = INFINITY, highest = -INFINITY;
    for (int j = 1; j < n - 1; j++)
        for (int i = 1; i < n - 1; i++) {
            float slope = grid_slope_deg(t, i, j);
            flat += slope < FLAT_DEG;
            steep += slope > STEEP_DEG;
            inner++;
            lowest = fminf(lowest, sample_height(t, i, j));
            highest = fmaxf(highest, sample_height(t, i, j));
        }
    print_message("flat %.1f%%, steep %.1f%%, heights %.1f..%.1f m\n", 100.0 * flat / inner,
                  100.0 * steep / inner, lowest, highest);
    assert_true(flat >= MIN_FLAT_SHARE * inner);
    assert_true(steep >= MIN_STEEP_SHARE * inner);
    assert_true(highest - lowest >= MIN_RELIEF_M);
    free(g.buffer);
}

static void border_rises_into_mountains(void **state)
{
    generated g = make_terrain((terrain_desc){.seed = SHIPPED_SEED});
    const terrain *t = &g.t;
    int n = t->samples;
    float border_low = INFINITY;
    for (int k = 0; k < n; k++) {
        border_low = fminf(border_low, fminf(sample_height(t, k, 0), sample_height(t, k, n - 1)));
        border_low = fminf(border_low, fminf(sample_height(t, 0, k), sample_height(t, n - 1, k)));
    }
    /* Where the camera can walk: flat ground in the inner half of the map. */
    float walk_high = -INFINITY;
    for (int j = n / 4; j < 3 * n / 4; j++)
        for (int i = n / 4; i < 3 * n / 4; i++)
            if (grid_slope_deg(t, i, j) < FLAT_DEG)
                walk_high = fmaxf(walk_high, sample_height(t, i, j));
    print_message("lowest border sample %.1f m, highest walkable ground %.1f m\n", border_low, walk_high);
    assert_true(border_low >= walk_high + BORDER_ABOVE_WALK_M);
    free(g.buffer);
}

static void components_add_up_to_the_height(void **state)
{
    generated g = make_terrain((terrain_desc){.cells = SMALL_CELLS, .seed = 3});
    const terrain *t = &g.t;
    float smooth_low = INFINITY, smooth_high = -INFINITY, rough_high = 0;
    for (size_t s = 0; s < (size_t)t->samples * t->samples; s++) {
        assert_float_equal(t->height[s], t->smooth[s] + t->rough[s], HEIGHT_TOLERANCE_M);
        assert_true(t->rough[s] >= 0);
        smooth_low = fminf(smooth_low, t->smooth[s]);
        smooth_high = fmaxf(smooth_high, t->smooth[s]);
        rough_high = fmaxf(rough_high, t->rough[s]);
    }
    /* The smooth map is the low one, the rough map the high one. */
    assert_true(rough_high > 2 * (smooth_high - smooth_low));
    free(g.buffer);
}

static void height_is_exact_at_samples_and_interpolates_between(void **state)
{
    generated g = make_terrain((terrain_desc){.cells = SMALL_CELLS, .seed = 9});
    const terrain *t = &g.t;
    for (int j = 0; j < t->samples; j += 7)
        for (int i = 0; i < t->samples; i += 5)
            assert_float_equal(terrain_height_at(t, sample_x(t, i), sample_x(t, j)), sample_height(t, i, j),
                               HEIGHT_TOLERANCE_M);
    /* Inside a cell: between the lowest and highest corner. Along an edge:
       the straight line between its two samples. */
    for (int k = 0; k < 200; k++) {
        int i = (k * 37) % SMALL_CELLS, j = (k * 53) % SMALL_CELLS;
        float fx = (float)((k * 7) % 10 + 0.5f) / 10, fz = (float)((k * 3) % 10 + 0.5f) / 10;
        float x = sample_x(t, i) + fx * t->cell_m, z = sample_x(t, j) + fz * t->cell_m;
        float corners[4] = {sample_height(t, i, j), sample_height(t, i + 1, j), sample_height(t, i, j + 1),
                            sample_height(t, i + 1, j + 1)};
        float low = fminf(fminf(corners[0], corners[1]), fminf(corners[2], corners[3]));
        float high = fmaxf(fmaxf(corners[0], corners[1]), fmaxf(corners[2], corners[3]));
        float h = terrain_height_at(t, x, z);
        assert_true(h >= low - HEIGHT_TOLERANCE_M && h <= high + HEIGHT_TOLERANCE_M);
        float on_edge = terrain_height_at(t, x, sample_x(t, j));
        assert_float_equal(on_edge, corners[0] + (corners[1] - corners[0]) * fx, HEIGHT_TOLERANCE_M);
    }
    free(g.buffer);
}

static void height_is_clamped_off_the_map(void **state)
{
    generated g = make_terrain((terrain_desc){.cells = SMALL_CELLS, .seed = 9});
    const terrain *t = &g.t;
    float edge = t->half_size_m, far = 10 * t->half_size_m;
    assert_float_equal(terrain_height_at(t, -far, 12), terrain_height_at(t, -edge, 12), HEIGHT_TOLERANCE_M);
    assert_float_equal(terrain_height_at(t, 40, far), terrain_height_at(t, 40, edge), HEIGHT_TOLERANCE_M);
    assert_float_equal(terrain_height_at(t, far, far), sample_height(t, SMALL_CELLS, SMALL_CELLS),
                       HEIGHT_TOLERANCE_M);
    free(g.buffer);
}

static void normals_point_up_and_match_finite_differences(void **state)
{
    generated g = make_terrain((terrain_desc){.cells = SMALL_CELLS, .seed = 11});
    const terrain *t = &g.t;
    float step = t->cell_m;
    int agreeing = 0, total = 0;
    for (int k = 0; k < 500; k++) {
        /* Inner points, away from the one-sided border differences. */
        float x =
            -t->half_size_m + 2 * step + (float)((k * 7919) % 1000) / 1000 * (t->desc.size_m - 4 * step);
        float z =
            -t->half_size_m + 2 * step + (float)((k * 104729) % 997) / 997 * (t->desc.size_m - 4 * step);
        vec3 n = terrain_normal_at(t, x, z);
        assert_float_equal(vec3_length(n), 1, 1e-4f);
        assert_true(n.y > 0);
        vec3 expected = vec3_make(
            -(terrain_height_at(t, x + step, z) - terrain_height_at(t, x - step, z)) / (2 * step), 1,
            -(terrain_height_at(t, x, z + step) - terrain_height_at(t, x, z - step)) / (2 * step));
        agreeing += angle_between_deg(n, expected) < 5;
        total++;
    }
    /* Both are smoothed estimates of the same slope; on rough peaks they
       may part a little, but almost everywhere they agree closely. */
    assert_true(agreeing >= total * 9 / 10);
    /* At a sample the interpolated normal is exactly the central difference. */
    for (int k = 1; k < SMALL_CELLS; k += 13) {
        float x = sample_x(t, k), z = sample_x(t, SMALL_CELLS - k);
        vec3 expected = vec3_make(
            -(terrain_height_at(t, x + step, z) - terrain_height_at(t, x - step, z)) / (2 * step), 1,
            -(terrain_height_at(t, x, z + step) - terrain_height_at(t, x, z - step)) / (2 * step));
        assert_true(angle_between_deg(terrain_normal_at(t, x, z), expected) < 0.1f);
        float slope = sqrtf(expected.x * expected.x + expected.z * expected.z);
        assert_float_equal(terrain_slope_at(t, x, z), slope, 1e-3f * (1 + slope));
    }
    free(g.buffer);
}

/* A crafted terrain: smooth = a plane rising along x at `smooth_slope`,
   rough = a plane rising along z at `rough_slope` (both tan). */
static generated make_planes(float smooth_slope, float rough_slope, float rough_base)
{
    terrain_desc desc = {.cells = 32, .size_m = 64};
    generated g;
    g.buffer = malloc(terrain_buffer_floats(&desc) * sizeof(float));
    terrain_init(&g.t, &desc, g.buffer);
    for (int j = 0; j < g.t.samples; j++)
        for (int i = 0; i < g.t.samples; i++) {
            size_t s = i + (size_t)j * g.t.samples;
            g.t.smooth[s] = smooth_slope * sample_x(&g.t, i);
            g.t.rough[s] = rough_base + rough_slope * sample_x(&g.t, j);
        }
    terrain_sum(&g.t);
    return g;
}

static void rock_shows_on_steep_slopes_and_high_peaks_only(void **state)
{
    generated flat = make_planes(0, 0, 0);
    assert_float_equal(terrain_rockiness_at(&flat.t, 3, 4), 0, 1e-6f);
    generated gentle = make_planes(tanf(20 / DEGREES), 0, 0);
    assert_float_equal(terrain_rockiness_at(&gentle.t, 3, 4), 0, 1e-6f);
    generated cliff = make_planes(0, tanf(55 / DEGREES), 0);
    assert_float_equal(terrain_rockiness_at(&cliff.t, 3, 4), 1, 1e-6f);
    /* A flat summit plateau of the mountain map at its full height. */
    generated summit = make_planes(0, 0, flat.t.desc.rough_height_m);
    assert_float_equal(terrain_rockiness_at(&summit.t, 3, 4), 1, 1e-6f);
    free(flat.buffer);
    free(gentle.buffer);
    free(cliff.buffer);
    free(summit.buffer);

    /* On the shipped map steep ground is rockier than flat ground. */
    generated g = make_terrain((terrain_desc){.seed = SHIPPED_SEED});
    double rock_flat = 0, rock_steep = 0;
    int flats = 0, steeps = 0;
    for (int j = 1; j < g.t.samples - 1; j += 3)
        for (int i = 1; i < g.t.samples - 1; i += 3) {
            float slope = grid_slope_deg(&g.t, i, j),
                  rock = terrain_rockiness_at(&g.t, sample_x(&g.t, i), sample_x(&g.t, j));
            assert_true(rock >= 0 && rock <= 1);
            if (slope < FLAT_DEG)
                rock_flat += rock, flats++;
            if (slope > 45)
                rock_steep += rock, steeps++;
        }
    assert_true(flats > 0 && steeps > 0);
    assert_true(rock_steep / steeps > 0.8 && rock_flat / flats < 0.2);
    free(g.buffer);
}

static void mesh_covers_the_map_faces_up_and_colours_rock(void **state)
{
    generated g = make_terrain((terrain_desc){.cells = SMALL_CELLS, .seed = 21});
    const terrain *t = &g.t;
    for (int stride = 1; stride <= 3; stride++) {
        geometry dry = geometry_make(0, 0, 0, 0);
        terrain_build_geometry(t, stride, &dry);
        int side = (SMALL_CELLS + stride - 1) / stride + 1;
        assert_int_equal(dry.vertex_count, side * side);
        assert_int_equal(dry.index_count, (side - 1) * (side - 1) * 6);
        gfx_vertex *vertices = malloc(sizeof *vertices * dry.vertex_count);
        uint32_t *indices = malloc(sizeof *indices * dry.index_count);
        geometry mesh = geometry_make(vertices, dry.vertex_count, indices, dry.index_count);
        terrain_build_geometry(t, stride, &mesh);
        assert_false(mesh.overflow);
        float min_x = INFINITY, max_x = -INFINITY;
        for (int v = 0; v < mesh.vertex_count; v++) {
            const gfx_vertex *p = &vertices[v];
            assert_float_equal(p->position[1], terrain_height_at(t, p->position[0], p->position[2]),
                               HEIGHT_TOLERANCE_M);
            assert_true(p->normal[1] > 0);
            min_x = fminf(min_x, p->position[0]);
            max_x = fmaxf(max_x, p->position[0]);
            /* Colour tells rock from snow the way the header says. */
            float rock = (TERRAIN_SNOW_R - p->color[0]) / (TERRAIN_SNOW_R - TERRAIN_ROCK_R);
            assert_float_equal(rock, terrain_rockiness_at(t, p->position[0], p->position[2]), 1e-3f);
            assert_float_equal(p->uv[0] * t->desc.uv_scale_m, p->position[0], 1e-2f);
        }
        assert_float_equal(min_x, -t->half_size_m, 1e-3f);
        assert_float_equal(max_x, t->half_size_m, 1e-3f);
        for (int k = 0; k < mesh.index_count; k += 3) {
            const float *a = vertices[indices[k]].position, *b = vertices[indices[k + 1]].position,
                        *c = vertices[indices[k + 2]].position;
            vec3 ab = vec3_make(b[0] - a[0], b[1] - a[1], b[2] - a[2]),
                 ac = vec3_make(c[0] - a[0], c[1] - a[1], c[2] - a[2]);
            assert_true(vec3_cross(ab, ac).y > 0); /* counter-clockwise seen from above */
        }
        free(vertices);
        free(indices);
    }
    free(g.buffer);
}

/* The chunks a renderer culls by: together they draw every triangle of
   the mesh once, in mesh order, and each chunk's box holds every vertex
   of its triangles, so culling by the box never hides a visible one. */
static void chunks_cover_the_mesh_once_and_bound_their_triangles(void **state)
{
    /* Cell counts that do and do not divide into whole chunks. */
    static const int cells[] = {2 * TERRAIN_CHUNK_QUADS, 2 * TERRAIN_CHUNK_QUADS + 6};
    for (size_t c = 0; c < sizeof cells / sizeof cells[0]; c++) {
        generated g = make_terrain((terrain_desc){.cells = cells[c], .seed = 5});
        const terrain *t = &g.t;
        for (int stride = 1; stride <= 2; stride++) {
            geometry dry = geometry_make(0, 0, 0, 0);
            terrain_build_geometry(t, stride, &dry);
            gfx_vertex *vertices = malloc(sizeof *vertices * dry.vertex_count);
            uint32_t *indices = malloc(sizeof *indices * dry.index_count);
            geometry mesh = geometry_make(vertices, dry.vertex_count, indices, dry.index_count);
            terrain_build_geometry(t, stride, &mesh);
            int count = terrain_chunk_count(t, stride);
            int per_side = (cells[c] / stride + TERRAIN_CHUNK_QUADS - 1) / TERRAIN_CHUNK_QUADS;
            assert_int_equal(count, per_side * per_side);
            terrain_chunk *chunks = malloc(sizeof *chunks * (size_t)count);
            terrain_chunks(t, stride, chunks);
            int next = 0;
            for (int k = 0; k < count; k++) {
                assert_int_equal(chunks[k].first_index, next);
                assert_true(chunks[k].index_count > 0);
                next += chunks[k].index_count;
                for (int i = chunks[k].first_index; i < next; i++) {
                    const float *p = vertices[indices[i]].position;
                    assert_true(p[0] >= chunks[k].min.x && p[0] <= chunks[k].max.x);
                    assert_true(p[1] >= chunks[k].min.y && p[1] <= chunks[k].max.y);
                    assert_true(p[2] >= chunks[k].min.z && p[2] <= chunks[k].max.z);
                }
            }
            assert_int_equal(next, mesh.index_count);
            free(chunks);
            free(vertices);
            free(indices);
        }
        free(g.buffer);
    }
}

static void ground_point_follows_the_ground_smoothly(void **state)
{
    generated g = make_terrain((terrain_desc){.seed = SHIPPED_SEED});
    const terrain *t = &g.t;
    const float above = 1.7f, step = 0.25f;
    /* A straight walk of 300 m across the valley and up a flank. */
    float previous[2] = {0, 0}, raw_previous[2] = {0, 0};
    double bend = 0, raw_bend = 0;
    for (int k = 0; k < 1200; k++) {
        float x = -150 + k * step, z = -100 + k * step * 0.5f;
        vec3 p = terrain_ground_point(t, x, z, above);
        float ground = terrain_height_at(t, x, z);
        assert_float_equal(p.x, x, 0);
        assert_float_equal(p.z, z, 0);
        assert_true(p.y >= ground + above * 0.5f - 1e-4f);
        if (k >= 2) {
            bend += fabsf(p.y - 2 * previous[1] + previous[0]);
            raw_bend += fabsf(ground - 2 * raw_previous[1] + raw_previous[0]);
        }
        previous[0] = previous[1], previous[1] = p.y;
        raw_previous[0] = raw_previous[1], raw_previous[1] = ground;
    }
    /* The camera bends its path less than the bare ground does. */
    print_message("summed bend: camera %.2f m, ground %.2f m\n", bend, raw_bend);
    assert_true(bend < 0.7 * raw_bend);
    /* On a plane it is exactly above_m over the ground. */
    generated plane = make_planes(0.1f, 0, 0);
    vec3 p = terrain_ground_point(&plane.t, 3, 5, above);
    assert_float_equal(p.y, terrain_height_at(&plane.t, 3, 5) + above, 1e-3f);
    vec3 path[3] = {{0, 0, 0}, {4, 99, 2}, {-8, -99, 6}}, out[3];
    terrain_ground_path(&plane.t, path, 3, above, out);
    for (int k = 0; k < 3; k++)
        assert_float_equal(out[k].y, terrain_height_at(&plane.t, path[k].x, path[k].z) + above, 1e-3f);
    free(plane.buffer);
    free(g.buffer);
}

/* ---- the sun's shadow: the bake against a plain march along each ray */

/* Suns on both sides of both axes, low and high: the sweep runs along x
   or along z, forwards or backwards, by the sun's bearing. */
static const vec3 test_suns[] = {
    {-0.50f, 0.23f, -0.82f}, {0.90f, 0.30f, 0.20f}, {0.30f, 0.40f, 0.85f}, {-0.80f, 0.25f, 0.50f}};
#define MARCH_STEP_CELLS 0.1f

/* The height below which (i, j) is in the terrain's shadow, found the
   slow way: small steps along the ray towards the sun until it leaves
   the map, the highest ground over the ray's height along the way. */
static float marched_shadow_height(const terrain *t, int i, int j, vec3 sun)
{
    float horizontal = sqrtf(sun.x * sun.x + sun.z * sun.z);
    float dx = sun.x / horizontal, dz = sun.z / horizontal, rise = sun.y / horizontal;
    float x = sample_x(t, i), z = sample_x(t, j), highest = sample_height(t, i, j);
    for (float s = MARCH_STEP_CELLS * t->cell_m;; s += MARCH_STEP_CELLS * t->cell_m) {
        float px = x + dx * s, pz = z + dz * s;
        if (fabsf(px) > t->half_size_m || fabsf(pz) > t->half_size_m)
            return highest;
        float above = terrain_height_at(t, px, pz) - rise * s;
        highest = above > highest ? above : highest;
    }
}

/* One hill of 40 m on a flat plain: the bake matches the march within
   0.75 m (2% of the hill; a sweep reading back one row at a time misses
   by 3.6 m along the shadow's crest), casts a long shadow behind the hill (away from the sun)
   and none in front of it. */
static void shadow_bake_matches_a_march_over_a_hill(void **state)
{
    (void)state;
    terrain_desc desc = {.cells = 64, .size_m = 192};
    float *buffer = malloc(terrain_buffer_floats(&desc) * sizeof(float));
    terrain t;
    terrain_init(&t, &desc, buffer);
    for (int j = 0; j < t.samples; j++)
        for (int i = 0; i < t.samples; i++) {
            float x = sample_x(&t, i), z = sample_x(&t, j);
            t.smooth[i + (size_t)j * t.samples] = 0;
            t.rough[i + (size_t)j * t.samples] = 40 * expf(-(x * x + z * z) / (2 * 15.0f * 15.0f));
        }
    terrain_sum(&t);
    float *baked = malloc((size_t)t.samples * t.samples * sizeof(float));
    for (size_t k = 0; k < sizeof test_suns / sizeof test_suns[0]; k++) {
        vec3 sun = vec3_normalize(test_suns[k]);
        terrain_bake_shadow(&t, sun, baked);
        float worst = 0;
        for (int j = 0; j < t.samples; j++)
            for (int i = 0; i < t.samples; i++) {
                float error = fabsf(baked[i + (size_t)j * t.samples] - marched_shadow_height(&t, i, j, sun));
                worst = error > worst ? error : worst;
            }
        assert_true(worst < 0.75f);
        /* 45 m from the top, away from the sun: deep in the shadow; the
           same distance towards the sun: lit. */
        float horizontal = sqrtf(sun.x * sun.x + sun.z * sun.z);
        int behind_i = (int)lroundf(32 - sun.x / horizontal * 15), behind_j = (int)lroundf(32 - sun.z / horizontal * 15);
        int front_i = (int)lroundf(32 + sun.x / horizontal * 15), front_j = (int)lroundf(32 + sun.z / horizontal * 15);
        assert_true(baked[behind_i + (size_t)behind_j * t.samples] > sample_height(&t, behind_i, behind_j) + 5);
        assert_float_equal(baked[front_i + (size_t)front_j * t.samples], sample_height(&t, front_i, front_j), 1e-4);
    }
    free(baked);
    free(buffer);
}

/* On generated mountains the bake and the march agree on which samples
   lie in shadow (more than half a metre under the shadow's height) for
   nearly all of them, and the shadow covers a fair share of the map. */
static void shadow_bake_matches_a_march_over_mountains(void **state)
{
    (void)state;
    generated g = make_terrain((terrain_desc){.cells = SMALL_CELLS, .seed = SHIPPED_SEED});
    const terrain *t = &g.t;
    float *baked = malloc((size_t)t->samples * t->samples * sizeof(float));
    for (size_t k = 0; k < sizeof test_suns / sizeof test_suns[0]; k++) {
        vec3 sun = vec3_normalize(test_suns[k]);
        terrain_bake_shadow(t, sun, baked);
        int agree = 0, shadowed = 0, count = t->samples * t->samples;
        double error = 0;
        for (int j = 0; j < t->samples; j++)
            for (int i = 0; i < t->samples; i++) {
                float ground = sample_height(t, i, j), marched = marched_shadow_height(t, i, j, sun);
                float bake = baked[i + (size_t)j * t->samples];
                agree += (bake > ground + 0.5f) == (marched > ground + 0.5f);
                shadowed += marched > ground + 0.5f;
                error += fabsf(bake - marched);
            }
        print_message("sun %zu: agree %.4f shadowed %.3f mean error %.3f m\n", k, (double)agree / count,
                      (double)shadowed / count, error / count);
        assert_true(agree > 0.99 * count);
        assert_true(shadowed > 0.05 * count);
        assert_true(error / count < 0.3);
    }
    free(baked);
    free(g.buffer);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(terrain_is_deterministic_per_seed_and_seeds_differ),
        cmocka_unit_test(shipped_terrain_has_plains_and_rocky_peaks),
        cmocka_unit_test(border_rises_into_mountains),
        cmocka_unit_test(components_add_up_to_the_height),
        cmocka_unit_test(height_is_exact_at_samples_and_interpolates_between),
        cmocka_unit_test(height_is_clamped_off_the_map),
        cmocka_unit_test(normals_point_up_and_match_finite_differences),
        cmocka_unit_test(rock_shows_on_steep_slopes_and_high_peaks_only),
        cmocka_unit_test(mesh_covers_the_map_faces_up_and_colours_rock),
        cmocka_unit_test(chunks_cover_the_mesh_once_and_bound_their_triangles),
        cmocka_unit_test(ground_point_follows_the_ground_smoothly),
        cmocka_unit_test(shadow_bake_matches_a_march_over_a_hill),
        cmocka_unit_test(shadow_bake_matches_a_march_over_mountains),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
