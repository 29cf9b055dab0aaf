/* Tests for the frozen grass (grass.h): where it may grow, and what a
   blade looks like. The rule is tested on crafted terrains where exactly
   one condition fails, then on every tuft placed on the shipped map. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scene/grass.h"

#define CRAFTED_CELLS 64
#define CRAFTED_SIZE_M 128.0f /* 2 m cells */
#define DEGREES (180.0f / MM_PI)
/* Grass wants flat ground: the smooth map under 10 degrees. A crafted
   hillside of 20 degrees is clearly too steep, yet far from rock (30). */
#define HILLSIDE_DEG 20.0f
#define CLIFF_DEG 55.0f
#define SHIPPED_TUFTS 3000

typedef struct world {
    terrain t;
    float *buffer;
    ice_sheet ice;
    uint8_t *labels;
} world;

typedef struct maps {
    float (*smooth)(float x, float z);
    float (*rough)(float x, float z);
} maps;

static float sample_x(const terrain *t, int i)
{
    return -t->half_size_m + (float)i * t->cell_m;
}

static world make_world(maps shape)
{
    world w;
    terrain_desc desc = {.cells = CRAFTED_CELLS, .size_m = CRAFTED_SIZE_M};
    w.buffer = malloc(terrain_buffer_floats(&desc) * sizeof(float));
    terrain_init(&w.t, &desc, w.buffer);
    for (int j = 0; j < w.t.samples; j++)
        for (int i = 0; i < w.t.samples; i++) {
            size_t s = i + (size_t)j * w.t.samples;
            w.t.smooth[s] = shape.smooth(sample_x(&w.t, i), sample_x(&w.t, j));
            w.t.rough[s] = shape.rough(sample_x(&w.t, i), sample_x(&w.t, j));
        }
    terrain_sum(&w.t);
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

static float level(float x, float z)
{
    return 20;
}
static float nothing(float x, float z)
{
    return 0;
}
static float hillside(float x, float z)
{
    return 20 + tanf(HILLSIDE_DEG / DEGREES) * x;
}
/* Rock ridges of the mountain map on flat smooth ground: a zigzag along x. */
static float ridges(float x, float z)
{
    return tanf(CLIFF_DEG / DEGREES) * fabsf(fmodf(x + 1000, 16) - 8);
}
/* A wide, shallow hollow in the smooth map: 2 m deep over 40 m, under 6 degrees. */
static float hollow(float x, float z)
{
    float r2 = (x * x + z * z) / (40 * 40);
    return 20 - (r2 < 1 ? 2 * (1 - r2) * (1 - r2) : 0);
}

static void grass_grows_on_flat_snowy_dry_ground(void **state)
{
    world w = make_world((maps){level, nothing});
    assert_true(grass_can_grow_at(&w.t, &w.ice, 0, 0));
    assert_true(grass_can_grow_at(&w.t, 0, 10, -20));
    /* Off the map there is no ground at all. */
    assert_false(grass_can_grow_at(&w.t, &w.ice, CRAFTED_SIZE_M, 0));
    free_world(&w);
}

static void grass_rejects_steep_ground_that_is_not_rocky(void **state)
{
    world w = make_world((maps){hillside, nothing});
    assert_float_equal(terrain_rockiness_at(&w.t, 0, 0), 0, 1e-6f); /* the premise: snow, no rock */
    assert_false(ice_covers(&w.ice, 0, 0));
    assert_false(grass_can_grow_at(&w.t, &w.ice, 0, 0));
    free_world(&w);
}

static void grass_rejects_rocky_ground_where_the_smooth_map_is_flat(void **state)
{
    world w = make_world((maps){level, ridges});
    assert_float_equal(terrain_smooth_slope_at(&w.t, 3, 0), 0, 1e-6f); /* the premise: flat smooth map */
    assert_true(terrain_rockiness_at(&w.t, 3, 0) > 0.5f);
    assert_false(ice_covers(&w.ice, 3, 0));
    assert_false(grass_can_grow_at(&w.t, &w.ice, 3, 0));
    free_world(&w);
}

static void grass_rejects_flat_ground_under_ice(void **state)
{
    world w = make_world((maps){hollow, nothing});
    assert_int_equal(w.ice.lake_count, 1);
    assert_true(terrain_smooth_slope_at(&w.t, 0, 0) < GRASS_MAX_SMOOTH_SLOPE); /* flat */
    assert_float_equal(terrain_rockiness_at(&w.t, 0, 0), 0, 1e-6f);            /* not rocky */
    assert_true(ice_covers(&w.ice, 0, 0));
    assert_false(grass_can_grow_at(&w.t, &w.ice, 0, 0));
    /* Without the ice the same spot would do, and so does the dry land
       beyond the shore. */
    assert_true(grass_can_grow_at(&w.t, 0, 0, 0));
    assert_true(grass_can_grow_at(&w.t, &w.ice, 50, 50));
    free_world(&w);
}

static void tufts_keep_off_steep_rocky_and_iced_ground_on_the_shipped_map(void **state)
{
    terrain_desc desc = {.seed = TERRAIN_SHIPPED_SEED};
    world w;
    w.buffer = malloc(terrain_buffer_floats(&desc) * sizeof(float));
    terrain_generate(&w.t, &desc, w.buffer);
    w.labels = malloc(ice_label_bytes(&w.t));
    void *scratch = malloc(ice_scratch_bytes(&w.t));
    ice_find(&w.ice, &(ice_desc){0}, &w.t, w.labels, scratch);
    free(scratch);

    vec3 *spots = malloc(sizeof *spots * SHIPPED_TUFTS), *again = malloc(sizeof *again * SHIPPED_TUFTS);
    /* Around the largest lake, where the film walks: the shore tempts. */
    const ice_lake *lake = &w.ice.lakes[0];
    grass_area area = {lake->centre_x, lake->centre_z, 300};
    int placed = grass_place(&w.t, &w.ice, 42, area, SHIPPED_TUFTS, spots);
    assert_int_equal(placed, SHIPPED_TUFTS);
    assert_int_equal(grass_place(&w.t, &w.ice, 42, area, SHIPPED_TUFTS, again), placed);
    assert_memory_equal(spots, again, sizeof *spots * placed);

    const float step = 1.0f;
    for (int k = 0; k < placed; k++) {
        vec3 p = spots[k];
        float dx = p.x - area.centre_x, dz = p.z - area.centre_z;
        assert_true(dx * dx + dz * dz <= area.radius_m * area.radius_m);
        assert_float_equal(p.y, terrain_height_at(&w.t, p.x, p.z), 1e-4f);
        /* The smooth map's slope by our own finite differences: flat. */
        float sx = (terrain_smooth_height_at(&w.t, p.x + step, p.z) -
                    terrain_smooth_height_at(&w.t, p.x - step, p.z)) /
                   (2 * step);
        float sz = (terrain_smooth_height_at(&w.t, p.x, p.z + step) -
                    terrain_smooth_height_at(&w.t, p.x, p.z - step)) /
                   (2 * step);
        assert_true(atanf(sqrtf(sx * sx + sz * sz)) * DEGREES < 12);
        assert_true(terrain_rockiness_at(&w.t, p.x, p.z) < 0.05f);
        assert_false(ice_covers(&w.ice, p.x, p.z));
        assert_null(ice_lake_at(&w.ice, p.x, p.z));
    }
    /* A different seed scatters differently. */
    grass_place(&w.t, &w.ice, 43, area, SHIPPED_TUFTS, again);
    assert_true(memcmp(spots, again, sizeof *spots * placed) != 0);
    free(spots);
    free(again);
    free_world(&w);
}

static void placement_gives_up_where_nothing_can_grow(void **state)
{
    world w = make_world((maps){hillside, nothing});
    vec3 spots[10];
    assert_int_equal(grass_place(&w.t, &w.ice, 1, (grass_area){0}, 10, spots), 0);
    free_world(&w);
}

static float luminance(const gfx_vertex *v)
{
    return (v->color[0] + v->color[1] + v->color[2]) / 3;
}
static vec3 position_of(const gfx_vertex *v)
{
    return vec3_make(v->position[0], v->position[1], v->position[2]);
}

/* Spine point k of a blade: the middle of its vertex pair, or the tip. */
static vec3 spine_point(const gfx_vertex *blade, int k)
{
    if (k == GRASS_SEGMENTS)
        return position_of(&blade[2 * GRASS_SEGMENTS]);
    return vec3_scale(vec3_add(position_of(&blade[2 * k]), position_of(&blade[2 * k + 1])), 0.5f);
}

typedef struct built {
    gfx_vertex vertices[GRASS_VERTICES_PER_TUFT];
    uint32_t indices[GRASS_TRIANGLES_PER_TUFT * 3];
    geometry g;
} built;

static void build(built *b, uint64_t seed, vec3 root)
{
    b->g = geometry_make(b->vertices, GRASS_VERTICES_PER_TUFT, b->indices, GRASS_TRIANGLES_PER_TUFT * 3);
    grass_build_tuft(seed, root, &b->g);
    assert_false(b->g.overflow);
    assert_int_equal(b->g.vertex_count, GRASS_VERTICES_PER_TUFT);
    assert_int_equal(b->g.index_count, GRASS_TRIANGLES_PER_TUFT * 3);
}

static void blades_turn_from_dark_roots_to_white_tips(void **state)
{
    built b;
    build(&b, 7, vec3_make(1, 2, 3));
    for (int blade = 0; blade < GRASS_BLADES_PER_TUFT; blade++) {
        const gfx_vertex *v = &b.vertices[blade * GRASS_VERTICES_PER_BLADE];
        assert_true(luminance(&v[0]) < 0.35f && luminance(&v[1]) < 0.35f); /* dark grey root */
        assert_true(luminance(&v[2 * GRASS_SEGMENTS]) > 0.9f);             /* white tip */
        for (int k = 1; k < GRASS_SEGMENTS; k++)
            assert_true(luminance(&v[2 * k]) > luminance(&v[2 * k - 2]));
        assert_true(luminance(&v[2 * GRASS_SEGMENTS]) > luminance(&v[2 * GRASS_SEGMENTS - 2]));
    }
}

static void blades_rise_bend_under_gravity_and_taper(void **state)
{
    vec3 root = vec3_make(1, 2, 3);
    built b;
    build(&b, 11, root);
    for (int blade = 0; blade < GRASS_BLADES_PER_TUFT; blade++) {
        const gfx_vertex *v = &b.vertices[blade * GRASS_VERTICES_PER_BLADE];
        vec3 base = spine_point(v, 0), tip = spine_point(v, GRASS_SEGMENTS);
        assert_float_equal(base.y, root.y, 1e-5f);
        assert_true(tip.y > base.y + 0.05f);
        /* A straight shot along the first segment would end higher. */
        vec3 first = vec3_sub(spine_point(v, 1), base);
        assert_true(tip.y < base.y + first.y * GRASS_SEGMENTS - 0.01f);
        for (int k = 1; k < GRASS_SEGMENTS; k++) {
            /* Gravity only: the spine bends down, never sideways. */
            vec3 bend = vec3_add(vec3_sub(spine_point(v, k + 1), vec3_scale(spine_point(v, k), 2)),
                                 spine_point(v, k - 1));
            assert_true(bend.y < 0);
            assert_float_equal(bend.x, 0, 1e-5f);
            assert_float_equal(bend.z, 0, 1e-5f);
            /* Narrower at every step towards the tip. */
            float width = vec3_length(vec3_sub(position_of(&v[2 * k + 1]), position_of(&v[2 * k])));
            float below = vec3_length(vec3_sub(position_of(&v[2 * k - 1]), position_of(&v[2 * k - 2])));
            assert_true(width < below);
        }
        for (int k = 0; k < GRASS_VERTICES_PER_BLADE; k++)
            assert_true(v[k].normal[1] > 0.7f); /* roughly up */
    }
    /* The tuft is a tuft: its blades lean different ways. */
    float min_x = INFINITY, max_x = -INFINITY;
    for (int blade = 0; blade < GRASS_BLADES_PER_TUFT; blade++) {
        float x = spine_point(&b.vertices[blade * GRASS_VERTICES_PER_BLADE], GRASS_SEGMENTS).x;
        min_x = fminf(min_x, x);
        max_x = fmaxf(max_x, x);
    }
    assert_true(max_x - min_x > 0.05f);
}

static void shoot_follows_the_ballistic_path(void **state)
{
    vec3 path[GRASS_SEGMENTS + 1];
    vec3 velocity = vec3_make(0.3f, 1.2f, -0.1f);
    grass_trace_shoot(vec3_make(0, 0, 0), velocity, path);
    float time = GRASS_SEGMENTS * GRASS_STEP_S;
    /* Horizontally unhurried; vertically below the straight shot, above the root. */
    assert_float_equal(path[GRASS_SEGMENTS].x, velocity.x * time, 1e-5f);
    assert_float_equal(path[GRASS_SEGMENTS].z, velocity.z * time, 1e-5f);
    assert_true(path[GRASS_SEGMENTS].y < velocity.y * time);
    assert_true(path[GRASS_SEGMENTS].y > 0);
}

static void tufts_are_deterministic_and_seeds_differ(void **state)
{
    built a, b, c;
    build(&a, 5, vec3_make(0, 0, 0));
    build(&b, 5, vec3_make(0, 0, 0));
    build(&c, 6, vec3_make(0, 0, 0));
    assert_memory_equal(a.vertices, b.vertices, sizeof a.vertices);
    assert_true(memcmp(a.vertices, c.vertices, sizeof a.vertices) != 0);
    /* A field is its tufts, each rooted at its spot. */
    vec3 spots[3] = {{0, 0, 0}, {5, 1, 5}, {-5, 2, 9}};
    gfx_vertex vertices[3 * GRASS_VERTICES_PER_TUFT];
    uint32_t indices[3 * GRASS_TRIANGLES_PER_TUFT * 3];
    geometry field =
        geometry_make(vertices, 3 * GRASS_VERTICES_PER_TUFT, indices, 3 * GRASS_TRIANGLES_PER_TUFT * 3);
    grass_build_field(spots, 3, 77, &field);
    assert_false(field.overflow);
    for (int t = 0; t < 3; t++)
        assert_float_equal(vertices[t * GRASS_VERTICES_PER_TUFT].position[1], spots[t].y, 1e-5f);
    for (int k = 0; k < field.index_count; k++)
        assert_true(indices[k] < (uint32_t)field.vertex_count);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(grass_grows_on_flat_snowy_dry_ground),
        cmocka_unit_test(grass_rejects_steep_ground_that_is_not_rocky),
        cmocka_unit_test(grass_rejects_rocky_ground_where_the_smooth_map_is_flat),
        cmocka_unit_test(grass_rejects_flat_ground_under_ice),
        cmocka_unit_test(tufts_keep_off_steep_rocky_and_iced_ground_on_the_shipped_map),
        cmocka_unit_test(placement_gives_up_where_nothing_can_grow),
        cmocka_unit_test(blades_turn_from_dark_roots_to_white_tips),
        cmocka_unit_test(blades_rise_bend_under_gravity_and_taper),
        cmocka_unit_test(shoot_follows_the_ballistic_path),
        cmocka_unit_test(tufts_are_deterministic_and_seeds_differ),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
