/* Tests for the frozen lakes (ice.h). Water levels are checked against an
   independent brute force: relax "level = max(ground, lowest neighbour
   level)" from the border until nothing changes, which is the definition
   of the spill height, computed the slow way. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scene/ice.h"

#define SYNTHETIC_CELLS 64
#define SYNTHETIC_SIZE_M 64.0f /* 1 m cells */
/* The synthetic ground tilts down towards +x, so water drains that way. */
#define TILT_TOP_M 10.0f
#define TILT_PER_M 0.05f

/* The shipped map must offer the stone a stage: at least two lakes tens
   of metres across (20 m both ways) within 300 m of the centre, where the
   journey passes. */
#define SHIPPED_MIN_LAKES 2
#define SHIPPED_LAKE_SPAN_M 20.0f
#define SHIPPED_NEAR_CENTRE_M 300.0f

typedef struct world {
    terrain t;
    float *buffer;
    ice_sheet ice;
    uint8_t *labels;
} world;

typedef float (*ground_fn)(float x, float z);

static float sample_x(const terrain *t, int i)
{
    return -t->half_size_m + (float)i * t->cell_m;
}

/* Builds a synthetic terrain of ground(x, z) (all in the smooth map) and
   freezes it with desc. */
static world make_world(ground_fn ground, int cells, float size_m, ice_desc desc)
{
    world w;
    terrain_desc shape = {.cells = cells, .size_m = size_m};
    w.buffer = malloc(terrain_buffer_floats(&shape) * sizeof(float));
    assert_non_null(w.buffer);
    terrain_init(&w.t, &shape, w.buffer);
    for (int j = 0; j < w.t.samples; j++)
        for (int i = 0; i < w.t.samples; i++) {
            size_t s = i + (size_t)j * w.t.samples;
            w.t.smooth[s] = ground(sample_x(&w.t, i), sample_x(&w.t, j));
            w.t.rough[s] = 0;
        }
    terrain_sum(&w.t);
    w.labels = malloc(ice_label_bytes(&w.t));
    void *scratch = malloc(ice_scratch_bytes(&w.t));
    assert_non_null(w.labels);
    assert_non_null(scratch);
    ice_find(&w.ice, &desc, &w.t, w.labels, scratch);
    free(scratch);
    return w;
}

static world make_shipped(void)
{
    world w;
    terrain_desc desc = {.seed = TERRAIN_SHIPPED_SEED};
    w.buffer = malloc(terrain_buffer_floats(&desc) * sizeof(float));
    terrain_generate(&w.t, &desc, w.buffer);
    w.labels = malloc(ice_label_bytes(&w.t));
    void *scratch = malloc(ice_scratch_bytes(&w.t));
    ice_find(&w.ice, &(ice_desc){0}, &w.t, w.labels, scratch);
    free(scratch);
    return w;
}

static void free_world(world *w)
{
    free(w->buffer);
    free(w->labels);
}

/* The slow, obviously correct spill height of every sample. */
static float *brute_force_water(const terrain *t)
{
    int n = t->samples;
    float *water = malloc(sizeof(float) * n * n);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
            water[i + j * n] =
                (i == 0 || j == 0 || i == n - 1 || j == n - 1) ? t->height[i + j * n] : INFINITY;
    for (bool changed = true; changed;) {
        changed = false;
        for (int j = 1; j < n - 1; j++)
            for (int i = 1; i < n - 1; i++) {
                int s = i + j * n;
                float lowest = fminf(fminf(water[s - 1], water[s + 1]), fminf(water[s - n], water[s + n]));
                float level = fmaxf(t->height[s], lowest);
                if (level < water[s]) {
                    water[s] = level;
                    changed = true;
                }
            }
    }
    return water;
}

/* A bowl of the given depth and radius pressed into the ground. */
static float bowl(float x, float z, float cx, float cz, float radius, float depth)
{
    float r2 = ((x - cx) * (x - cx) + (z - cz) * (z - cz)) / (radius * radius);
    return r2 < 1 ? -depth * (1 - r2) : 0;
}

static float tilt(float x)
{
    return TILT_TOP_M - TILT_PER_M * x;
}

static float two_bowls_on_a_slope(float x, float z)
{
    return tilt(x) + bowl(x, z, -14, -10, 8, 2) + bowl(x, z, 10, 12, 10, 3);
}

/* The bowls are a few metres across: smaller than the default minimum
   lake, so the tests that want them frozen lower it. */
static const ice_desc bowls_desc = {.min_area_m2 = 20};

static void lakes_fill_the_hollows_to_their_spill_height(void **state)
{
    world w = make_world(two_bowls_on_a_slope, SYNTHETIC_CELLS, SYNTHETIC_SIZE_M, bowls_desc);
    assert_int_equal(w.ice.lake_count, 2);
    float *water = brute_force_water(&w.t);
    int n = w.t.samples, wet[2] = {0, 0};
    for (int s = 0; s < n * n; s++) {
        bool should_be_wet = water[s] - w.t.height[s] > w.ice.desc.min_depth_m;
        assert_int_equal(w.labels[s] != 0, should_be_wet);
        if (!w.labels[s])
            continue;
        const ice_lake *lake = &w.ice.lakes[w.labels[s] - 1];
        assert_true(w.t.height[s] < lake->level_m);
        assert_float_equal(lake->level_m, water[s], 0); /* the spill height, exactly */
        wet[w.labels[s] - 1]++;
    }
    /* Each bowl spills over the lowest point of its rim, downhill (+x). */
    const ice_lake *big = &w.ice.lakes[0], *small = &w.ice.lakes[1];
    assert_true(big->area_m2 > small->area_m2);
    assert_float_equal(big->level_m, tilt(10 + 10), 0.1f);
    assert_float_equal(small->level_m, tilt(-14 + 8), 0.1f);
    assert_float_equal(big->centre_x, 10, 2.5f);
    assert_float_equal(big->centre_z, 12, 1.0f);
    assert_float_equal(small->centre_x, -14, 2.5f);
    assert_float_equal(small->centre_z, -10, 1.0f);
    assert_true(wet[0] > 0 && wet[1] > 0);
    free(water);
    free_world(&w);
}

static float monotonic_slope(float x, float z)
{
    return 20 - 0.1f * x - 0.002f * (z + 40) * (z + 40);
}

static void no_ice_on_a_slope_without_hollows(void **state)
{
    world w = make_world(monotonic_slope, SYNTHETIC_CELLS, SYNTHETIC_SIZE_M, (ice_desc){0});
    assert_int_equal(w.ice.lake_count, 0);
    for (int s = 0; s < w.t.samples * w.t.samples; s++)
        assert_int_equal(w.labels[s], 0);
    assert_false(ice_covers(&w.ice, 0, 0));
    geometry g = geometry_make(0, 0, 0, 0);
    ice_build_geometry(&w.ice, &g);
    assert_int_equal(g.vertex_count, 0);
    free_world(&w);
}

static float pit_on_a_slope(float x, float z)
{
    return tilt(x) + bowl(x, z, 0, 0, 2.5f, 1.5f);
}

static void tiny_hollows_stay_dry(void **state)
{
    /* The same 5 m pit: too small for the default 300 m^2, a lake once the
       minimum area drops below it. */
    world dry = make_world(pit_on_a_slope, SYNTHETIC_CELLS, SYNTHETIC_SIZE_M, (ice_desc){0});
    assert_int_equal(dry.ice.lake_count, 0);
    world wet = make_world(pit_on_a_slope, SYNTHETIC_CELLS, SYNTHETIC_SIZE_M, (ice_desc){.min_area_m2 = 5});
    assert_int_equal(wet.ice.lake_count, 1);
    assert_true(ice_covers(&wet.ice, 0, 0));
    assert_false(ice_covers(&dry.ice, 0, 0));
    /* And a wide hollow too shallow to hold a lake_depth_m of water. */
    world shallow = make_world(pit_on_a_slope, SYNTHETIC_CELLS, SYNTHETIC_SIZE_M,
                               (ice_desc){.min_area_m2 = 5, .lake_depth_m = 2});
    assert_int_equal(shallow.ice.lake_count, 0);
    free_world(&dry);
    free_world(&wet);
    free_world(&shallow);
}

static float crater(float x, float z)
{
    return tilt(x) + bowl(x, z, 0, 0, 20, 12);
}

static void hollows_deeper_than_the_limit_drain_down_to_it(void **state)
{
    ice_desc desc = {.max_depth_m = 4};
    world w = make_world(crater, SYNTHETIC_CELLS, SYNTHETIC_SIZE_M, desc);
    assert_int_equal(w.ice.lake_count, 1);
    float bottom = INFINITY;
    for (int s = 0; s < w.t.samples * w.t.samples; s++)
        bottom = fminf(bottom, w.t.height[s]);
    assert_float_equal(w.ice.lakes[0].level_m, bottom + desc.max_depth_m, 1e-4f);
    assert_float_equal(w.ice.lakes[0].depth_m, desc.max_depth_m, 1e-4f);
    /* Without the limit it fills to its rim like any other hollow. */
    world full = make_world(crater, SYNTHETIC_CELLS, SYNTHETIC_SIZE_M, (ice_desc){.max_depth_m = 100});
    float *water = brute_force_water(&full.t);
    assert_int_equal(full.ice.lake_count, 1);
    assert_float_equal(full.ice.lakes[0].level_m, water[full.t.samples / 2 * (full.t.samples + 1)], 0);
    free(water);
    free_world(&w);
    free_world(&full);
}

static void covered_points_lie_under_a_flat_lake(void **state)
{
    world w = make_shipped();
    int n = w.t.samples;
    for (int s = 0; s < n * n; s++) {
        if (!w.labels[s])
            continue;
        const ice_lake *lake = &w.ice.lakes[w.labels[s] - 1];
        float x = sample_x(&w.t, s % n), z = sample_x(&w.t, s / n);
        assert_true(w.t.height[s] < lake->level_m);
        assert_true(x >= lake->min_x && x <= lake->max_x && z >= lake->min_z && z <= lake->max_z);
        assert_ptr_equal(ice_lake_at(&w.ice, x, z), lake);
    }
    /* Dry land next to the lake is not covered: the highest point of the
       map, and any point above every lake level. */
    float top = -INFINITY;
    int top_sample = 0;
    for (int s = 0; s < n * n; s++)
        if (w.t.height[s] > top)
            top = w.t.height[s], top_sample = s;
    assert_false(ice_covers(&w.ice, sample_x(&w.t, top_sample % n), sample_x(&w.t, top_sample / n)));
    free_world(&w);
}

static void shipped_map_has_lakes_near_the_middle(void **state)
{
    world w = make_shipped();
    int near = 0;
    for (int k = 0; k < w.ice.lake_count; k++) {
        const ice_lake *l = &w.ice.lakes[k];
        bool is_near =
            fabsf(l->centre_x) < SHIPPED_NEAR_CENTRE_M && fabsf(l->centre_z) < SHIPPED_NEAR_CENTRE_M &&
            l->max_x - l->min_x >= SHIPPED_LAKE_SPAN_M && l->max_z - l->min_z >= SHIPPED_LAKE_SPAN_M;
        near += is_near;
        print_message(
            "lake %2d: centre (%6.1f, %6.1f) m, level %5.1f m, depth %3.1f m, %7.0f m^2, %3.0f x %3.0f m%s\n",
            k, l->centre_x, l->centre_z, l->level_m, l->depth_m, l->area_m2, l->max_x - l->min_x,
            l->max_z - l->min_z, is_near ? " (near the middle)" : "");
        if (k > 0)
            assert_true(l->area_m2 <= w.ice.lakes[k - 1].area_m2);
    }
    assert_true(near >= SHIPPED_MIN_LAKES);
    free_world(&w);
}

static vec3 position_of(const gfx_vertex *v)
{
    return vec3_make(v->position[0], v->position[1], v->position[2]);
}

static void geometry_has_two_translucent_layers_and_outward_skirts(void **state)
{
    world w = make_world(two_bowls_on_a_slope, SYNTHETIC_CELLS, SYNTHETIC_SIZE_M, bowls_desc);
    geometry dry = geometry_make(0, 0, 0, 0);
    ice_build_geometry(&w.ice, &dry);
    assert_true(dry.vertex_count > 0);
    gfx_vertex *vertices = malloc(sizeof *vertices * dry.vertex_count);
    uint32_t *indices = malloc(sizeof *indices * dry.index_count);
    geometry g = geometry_make(vertices, dry.vertex_count, indices, dry.index_count);
    ice_build_geometry(&w.ice, &g);
    assert_false(g.overflow);
    assert_int_equal(g.index_count, dry.index_count);

    float thickness = w.ice.desc.thickness_m;
    int top = 0, bottom = 0, skirt = 0;
    for (int k = 0; k < g.index_count; k += 3) {
        const gfx_vertex *a = &vertices[indices[k]], *b = &vertices[indices[k + 1]],
                         *c = &vertices[indices[k + 2]];
        vec3 face =
            vec3_cross(vec3_sub(position_of(b), position_of(a)), vec3_sub(position_of(c), position_of(a)));
        vec3 stored = vec3_make(a->normal[0], a->normal[1], a->normal[2]);
        assert_true(vec3_dot(face, stored) > 0); /* counter-clockwise on the side the normal shows */
        if (stored.y > 0.99f) {
            /* A horizontal layer: flat, at one lake's level or thickness below. */
            assert_float_equal(a->position[1], b->position[1], 0);
            assert_float_equal(a->position[1], c->position[1], 0);
            bool is_top = false, is_bottom = false;
            for (int l = 0; l < w.ice.lake_count; l++) {
                is_top |= a->position[1] == w.ice.lakes[l].level_m;
                is_bottom |= fabsf(a->position[1] - (w.ice.lakes[l].level_m - thickness)) < 1e-4f;
            }
            assert_true(is_top != is_bottom);
            if (is_top) {
                top++;
                assert_true(a->color[3] > 0.5f && a->color[3] < 0.6f);
                assert_float_equal(a->uv[0] * w.ice.desc.uv_scale_m, a->position[0], 1e-3f);
            } else {
                bottom++;
                assert_true(a->color[3] > 0.3f && a->color[3] < 0.4f);
            }
        } else {
            /* A skirt: vertical, facing away from the lake's centre. */
            assert_float_equal(stored.y, 0, 1e-6f);
            skirt++;
            float cx = 0, cz = 0, best = INFINITY;
            for (int l = 0; l < w.ice.lake_count; l++) {
                float dx = a->position[0] - w.ice.lakes[l].centre_x,
                      dz = a->position[2] - w.ice.lakes[l].centre_z;
                if (dx * dx + dz * dz < best)
                    best = dx * dx + dz * dz, cx = w.ice.lakes[l].centre_x, cz = w.ice.lakes[l].centre_z;
            }
            vec3 outward = vec3_make(a->position[0] - cx, 0, a->position[2] - cz);
            assert_true(vec3_dot(outward, stored) >= 0);
        }
    }
    assert_int_equal(top, bottom);
    assert_true(skirt > 0);
    free(vertices);
    free(indices);
    free_world(&w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(lakes_fill_the_hollows_to_their_spill_height),
        cmocka_unit_test(no_ice_on_a_slope_without_hollows),
        cmocka_unit_test(tiny_hollows_stay_dry),
        cmocka_unit_test(hollows_deeper_than_the_limit_drain_down_to_it),
        cmocka_unit_test(covered_points_lie_under_a_flat_lake),
        cmocka_unit_test(shipped_map_has_lakes_near_the_middle),
        cmocka_unit_test(geometry_has_two_translucent_layers_and_outward_skirts),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
