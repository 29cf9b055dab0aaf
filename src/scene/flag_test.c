/* Tests for the flag (flag.h). The thesis' flag oscillated and tore with
   bad parameters; these run every shipped preset for ten minutes of gusting
   wind and watch for what a viewer would see: a cloth that explodes, tears
   (springs stretched far past their rest length), creeps off its pole,
   keeps gaining energy, or freezes. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "scene/flag.h"

#define TEST_DT 0.01f
#define STEPS_PER_MINUTE 6000
#define TEST_MINUTES 10
#define GRAVITY 9.81f
/* The promise checked on every spring after every step of the shipped
 * presets: none shorter than 0.7 or longer than 1.25 times its rest
 * length. The strain limiter aims at 0.8..1.1 and repeats until a pass
 * moves no spring by more than a tenth of its rest length; ten-minute
 * runs over several seeds stay within 0.74..1.19. A torn cloth shows as a
 * spring at several times its length. */
#define SHORTEST_STRAIN 0.7f
#define LONGEST_STRAIN 1.25f
/* Weather far beyond the presets (a feather-light cloth dragged through a
 * shredding 5 Hz gale) may fold and stretch the cloth more, but must not
 * tear it. */
#define SHORTEST_STRAIN_ANY_WEATHER 0.5f
#define LONGEST_STRAIN_ANY_WEATHER 1.5f
/* "Does not grow": the last minute's mean kinetic energy may exceed the
 * first minute's by gust-to-gust variation, not by a trend. */
#define ENERGY_GROWTH_ALLOWED 1.5f
/* "Not frozen": the free bottom corner keeps travelling in the last minute. */
#define LAST_MINUTE_MIN_TRAVEL 1.0f /* m */

static flag_state flag_a, flag_b;

static float kinetic_energy(const flag_state *f)
{
    double energy = 0;
    float cell_mass = f->params.mass / (float)(f->columns * f->rows);
    for (int i = 0; i < f->columns * f->rows; i++)
        energy += 0.5 * cell_mass * vec3_dot(f->velocity[i], f->velocity[i]);
    return (float)energy;
}

/* The bound proved in flag.h: only gravity and the air add speed, so no
 * cell outruns the fixed point of "keep (v (1 - drag * skin friction) +
 * drag * fastest air + g dt)". */
static float kinetic_energy_bound(const flag_state *f)
{
    const flag_params *p = &f->params;
    float fastest_air = vec3_length(p->wind) * (1 + p->gust) * (1 + FLAG_CELL_VARIATION) *
                        sqrtf(1 + FLAG_GUST_SWIRL * FLAG_GUST_SWIRL);
    float drag = fminf(1, p->wind_drag * TEST_DT), keep = fmaxf(0, 1 - p->damping * TEST_DT);
    float speed =
        keep * (drag * fastest_air + GRAVITY * TEST_DT) / (1 - keep * (1 - drag * FLAG_SKIN_FRICTION));
    return 0.5f * p->mass * speed * speed;
}

/* Every pair of 8-neighbours, enumerated here rather than taken from the
 * flag's own spring list, so a spring the solver forgot still counts. */
static void assert_springs_within(const flag_state *f, int step, float shortest, float longest)
{
    static const int offsets[4][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}};
    float rest[4] = {f->rest_across, f->rest_down, f->rest_diagonal, f->rest_diagonal};
    for (int row = 0; row < f->rows; row++)
        for (int column = 0; column < f->columns; column++)
            for (int k = 0; k < 4; k++) {
                int c = column + offsets[k][0], r = row + offsets[k][1];
                if (c < 0 || c >= f->columns || r >= f->rows)
                    continue;
                vec3 d = vec3_sub(f->position[flag_cell(f, c, r)], f->position[flag_cell(f, column, row)]);
                float squared = vec3_dot(d, d), low = shortest * rest[k], high = longest * rest[k];
                if (!(squared >= low * low && squared <= high * high))
                    fail_msg("step %d: spring (%d,%d)-(%d,%d) at %.3f of its rest length", step, column, row,
                             c, r, sqrtf(squared) / rest[k]);
            }
}

static void assert_finite(const flag_state *f, int step)
{
    for (int i = 0; i < f->columns * f->rows; i++) {
        vec3 p = f->position[i], v = f->velocity[i];
        if (!(isfinite(p.x) && isfinite(p.y) && isfinite(p.z) && isfinite(v.x) && isfinite(v.y) &&
              isfinite(v.z)))
            fail_msg("step %d: cell %d is not finite", step, i);
    }
}

static void assert_anchors_unmoved(const flag_state *f, const vec3 *start, int step)
{
    for (int row = 0; row < f->rows; row++) {
        int cell = flag_cell(f, 0, row);
        assert_true(f->anchored[cell]);
        if (memcmp(&f->position[cell], &start[cell], sizeof(vec3)) != 0)
            fail_msg("step %d: anchored cell on row %d moved", step, row);
    }
}

static void flag_survives_ten_gusting_minutes(flag_preset preset)
{
    flag_state *f = &flag_a;
    flag_init(f, &(flag_desc){.preset = preset, .seed = 21});
    vec3 start[FLAG_MAX_CELLS];
    memcpy(start, f->position, sizeof start);
    float bound = kinetic_energy_bound(f);
    double first_minute = 0, last_minute = 0, last_minute_travel = 0;
    int corner = flag_cell(f, f->columns - 1, f->rows - 1);
    for (int step = 0; step < TEST_MINUTES * STEPS_PER_MINUTE; step++) {
        vec3 corner_before = f->position[corner];
        flag_step(f, TEST_DT);
        assert_finite(f, step);
        assert_anchors_unmoved(f, start, step);
        assert_springs_within(f, step, SHORTEST_STRAIN, LONGEST_STRAIN);
        float energy = kinetic_energy(f);
        if (!(energy < bound))
            fail_msg("step %d: kinetic energy %g J above the bound %g J", step, energy, bound);
        if (step < STEPS_PER_MINUTE)
            first_minute += energy;
        if (step >= (TEST_MINUTES - 1) * STEPS_PER_MINUTE) {
            last_minute += energy;
            last_minute_travel += vec3_length(vec3_sub(f->position[corner], corner_before));
        }
    }
    print_message("preset %d: mean kinetic energy %.4f J first minute, %.4f J last (bound %.1f J); "
                  "corner travelled %.1f m in the last minute\n",
                  preset, first_minute / STEPS_PER_MINUTE, last_minute / STEPS_PER_MINUTE, bound,
                  last_minute_travel);
    assert_true(last_minute <= first_minute * ENERGY_GROWTH_ALLOWED);
    assert_true(last_minute_travel > LAST_MINUTE_MIN_TRAVEL);
}

static void flag_calm_survives_ten_gusting_minutes(void **unused)
{
    flag_survives_ten_gusting_minutes(FLAG_PRESET_CALM);
}

static void flag_windy_survives_ten_gusting_minutes(void **unused)
{
    flag_survives_ten_gusting_minutes(FLAG_PRESET_WINDY);
}

static void flag_storm_survives_ten_gusting_minutes(void **unused)
{
    flag_survives_ten_gusting_minutes(FLAG_PRESET_STORM);
}

/* The story changes the weather while the flag flies; parameters far from
 * the presets (rubbery, rigid, undamped, a hurricane, a heavy or a feather
 * light cloth) must stay whole too. */
static void flag_stays_whole_whatever_the_weather(void **unused)
{
    flag_state *f = &flag_a;
    flag_init(f, &(flag_desc){.preset = FLAG_PRESET_CALM, .seed = 5});
    vec3 start[FLAG_MAX_CELLS];
    memcpy(start, f->position, sizeof start);
    flag_params weathers[] = {
        flag_preset_params(FLAG_PRESET_STORM),
        flag_preset_params(FLAG_PRESET_CALM),
        {.mass = 0.2f,
         .elasticity = 50.0f,
         .damping = 0,
         .wind_drag = 3,
         .wind = {10, 0, 0},
         .gust = 1,
         .gust_frequency = 2},
        {.mass = 0.2f,
         .elasticity = 0,
         .damping = 0,
         .wind_drag = 10,
         .wind = {40, 5, -10},
         .gust = 1,
         .gust_frequency = 3},
        {.mass = 5.0f,
         .elasticity = 0.001f,
         .damping = 1,
         .wind_drag = 1,
         .wind = {6, 0, 0},
         .gust = 0.5f,
         .gust_frequency = 0.5f},
        {.mass = 0.01f,
         .elasticity = 0.5f,
         .damping = 0,
         .wind_drag = 100,
         .wind = {-8, -8, 8},
         .gust = 1,
         .gust_frequency = 5},
        {.mass = 0.2f,
         .elasticity = 0.01f,
         .damping = 0,
         .wind_drag = 30,
         .wind = {25, 0, 0},
         .gust = 1,
         .gust_frequency = 2},
        flag_preset_params(FLAG_PRESET_WINDY),
    };
    int count = (int)(sizeof weathers / sizeof weathers[0]);
    for (int step = 0; step < count * 500; step++) {
        if (step % 500 == 0)
            flag_set_params(f, &weathers[step / 500]);
        flag_step(f, TEST_DT);
        assert_finite(f, step);
        assert_anchors_unmoved(f, start, step);
        assert_springs_within(f, step, SHORTEST_STRAIN_ANY_WEATHER, LONGEST_STRAIN_ANY_WEATHER);
    }
}

/* The thesis' losses: when the wind drops the flag comes to rest, hanging
 * down from its pole. */
static void flag_comes_to_rest_when_the_wind_drops(void **unused)
{
    flag_state *f = &flag_a;
    flag_init(f, &(flag_desc){.preset = FLAG_PRESET_CALM, .seed = 2});
    for (int step = 0; step < 5 * 100; step++)
        flag_step(f, TEST_DT);
    flag_params still = f->params;
    still.wind = vec3_make(0, 0, 0);
    flag_set_params(f, &still);
    for (int step = 0; step < 30 * 100; step++)
        flag_step(f, TEST_DT);
    int free_corner = flag_cell(f, f->columns - 1, 0);
    print_message("still air: kinetic energy %g J, top free corner at %.3f m\n", kinetic_energy(f),
                  f->position[free_corner].y);
    assert_true(kinetic_energy(f) < 1e-4f);
    /* The top free corner, level with the top of the pole in flight, has
     * sunk by more than half the flag's height. */
    assert_true(f->position[free_corner].y < -0.5f * (float)(f->rows - 1) * f->rest_down);
}

/* Mean height of the free edge over a stretch of flying: the stronger the
 * wind, the higher the flag stands out. */
static float mean_free_edge_height(flag_preset preset)
{
    flag_state *f = &flag_a;
    flag_init(f, &(flag_desc){.preset = preset, .seed = 8});
    double sum = 0;
    int samples = 0;
    for (int step = 0; step < 20 * 100; step++) {
        flag_step(f, TEST_DT);
        if (step >= 500)
            for (int row = 0; row < f->rows; row++, samples++)
                sum += f->position[flag_cell(f, f->columns - 1, row)].y;
    }
    return (float)(sum / samples);
}

static void flag_stands_out_further_in_stronger_wind(void **unused)
{
    float calm = mean_free_edge_height(FLAG_PRESET_CALM);
    float windy = mean_free_edge_height(FLAG_PRESET_WINDY);
    float storm = mean_free_edge_height(FLAG_PRESET_STORM);
    assert_true(calm < windy - 0.1f);
    assert_true(windy < storm - 0.05f);
}

/* How much the free edge's mean height swings (its standard deviation)
 * over 15 s of the windy preset, with its gusts scaled by gust_scale. */
static float free_edge_swing(float gust_scale)
{
    flag_state *f = &flag_a;
    flag_init(f, &(flag_desc){.preset = FLAG_PRESET_WINDY, .seed = 6});
    flag_params params = f->params;
    params.gust *= gust_scale;
    flag_set_params(f, &params);
    double sum = 0, sum_squared = 0;
    int samples = 0;
    for (int step = 0; step < 20 * 100; step++) {
        flag_step(f, TEST_DT);
        if (step < 500)
            continue;
        float height = 0;
        for (int row = 0; row < f->rows; row++)
            height += f->position[flag_cell(f, f->columns - 1, row)].y / (float)f->rows;
        sum += height, sum_squared += height * height, samples++;
    }
    double mean = sum / samples;
    return (float)sqrt(sum_squared / samples - mean * mean);
}

/* Gusts lift and drop the flag; a steady wind only makes it flutter. */
static void flag_gusts_lift_and_drop_it(void **unused)
{
    float steady = free_edge_swing(0), gusty = free_edge_swing(1);
    print_message("free edge height swings by %.3f m in steady wind, %.3f m with gusts\n", steady, gusty);
    assert_true(gusty > 1.5f * steady);
}

static void flag_is_deterministic(void **unused)
{
    flag_desc desc = {.preset = FLAG_PRESET_STORM, .seed = 77};
    flag_init(&flag_a, &desc);
    flag_init(&flag_b, &desc);
    for (int step = 0; step < 1000; step++) {
        flag_step(&flag_a, TEST_DT);
        flag_step(&flag_b, TEST_DT);
    }
    assert_memory_equal(flag_a.position, flag_b.position, sizeof flag_a.position);
    assert_memory_equal(flag_a.velocity, flag_b.velocity, sizeof flag_a.velocity);

    /* A reset replays the flight from the start. */
    flag_reset(&flag_a);
    flag_init(&flag_b, &desc);
    for (int step = 0; step < 500; step++) {
        flag_step(&flag_a, TEST_DT);
        flag_step(&flag_b, TEST_DT);
    }
    assert_memory_equal(flag_a.position, flag_b.position, sizeof flag_a.position);

    /* The seed varies the wind over the cloth: another seed, another flight. */
    desc.seed++;
    flag_init(&flag_b, &desc);
    for (int step = 0; step < 500; step++)
        flag_step(&flag_b, TEST_DT);
    assert_true(memcmp(flag_a.position, flag_b.position, sizeof flag_a.position) != 0);
}

static void flag_geometry_covers_the_cloth(void **unused)
{
    flag_state *f = &flag_a;
    flag_init(f, &(flag_desc){.columns = 9, .rows = 6, .width = 2, .seed = 1});
    geometry dry = geometry_make(0, 0, 0, 0);
    flag_build_geometry(f, &dry);
    assert_int_equal(dry.vertex_count, 9 * 6);
    assert_int_equal(dry.index_count, 8 * 5 * 6);
    assert_true(dry.overflow);

    static gfx_vertex vertices[FLAG_MAX_CELLS];
    static uint32_t indices[FLAG_MAX_INDICES];
    geometry g = geometry_make(vertices, FLAG_MAX_CELLS, indices, FLAG_MAX_INDICES);
    flag_build_geometry(f, &g);
    assert_false(g.overflow);
    float u_min = 1, u_max = 0, v_min = 1, v_max = 0;
    for (int i = 0; i < g.vertex_count; i++) {
        const gfx_vertex *v = &vertices[i];
        u_min = fminf(u_min, v->uv[0]), u_max = fmaxf(u_max, v->uv[0]);
        v_min = fminf(v_min, v->uv[1]), v_max = fmaxf(v_max, v->uv[1]);
        /* Flat at rest: every normal is the front, +z. */
        assert_float_equal(v->normal[2], 1, 1e-6);
    }
    assert_float_equal(u_min, 0, 0), assert_float_equal(u_max, 1, 0);
    assert_float_equal(v_min, 0, 0), assert_float_equal(v_max, 1, 0);
    /* The texture's u runs away from the pole and v up the cloth. */
    const gfx_vertex *top_left = &vertices[flag_cell(f, 0, 0)], *top_right = &vertices[flag_cell(f, 8, 0)];
    const gfx_vertex *bottom_left = &vertices[flag_cell(f, 0, 5)];
    assert_float_equal(top_left->uv[0], 0, 0), assert_float_equal(top_left->uv[1], 1, 0);
    assert_float_equal(top_right->uv[0], 1, 0), assert_float_equal(bottom_left->uv[1], 0, 0);
    assert_true(top_right->position[0] > top_left->position[0]);
    assert_true(bottom_left->position[1] < top_left->position[1]);
    /* Every triangle faces the front (counter-clockwise seen from +z) and
     * together they cover the cloth's area exactly once. */
    double area = 0;
    for (int t = 0; t < g.index_count; t += 3) {
        const float *a = vertices[indices[t]].position, *b = vertices[indices[t + 1]].position,
                    *c = vertices[indices[t + 2]].position;
        float signed_area = 0.5f * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
        assert_true(signed_area > 0);
        area += signed_area;
    }
    float width = 8 * f->rest_across, height = 5 * f->rest_down;
    assert_float_equal(area, width * height, 1e-4);
    assert_float_equal(width, 2, 1e-5);
    /* Square cells by default. */
    assert_float_equal(f->rest_across, f->rest_down, 1e-6);
}

static void flag_vertices_follow_the_cloth(void **unused)
{
    flag_state *f = &flag_a;
    flag_init(f, &(flag_desc){.preset = FLAG_PRESET_WINDY, .seed = 4});
    static gfx_vertex vertices[FLAG_MAX_CELLS], built[FLAG_MAX_CELLS];
    static uint32_t indices[FLAG_MAX_INDICES];
    geometry g = geometry_make(vertices, FLAG_MAX_CELLS, indices, FLAG_MAX_INDICES);
    flag_build_geometry(f, &g);
    memcpy(built, vertices, sizeof built);
    for (int step = 0; step < 500; step++)
        flag_step(f, TEST_DT);
    flag_update_vertices(f, vertices);
    for (int i = 0; i < g.vertex_count; i++) {
        assert_memory_equal(vertices[i].position, &f->position[i], sizeof(vec3));
        float n = sqrtf(vertices[i].normal[0] * vertices[i].normal[0] +
                        vertices[i].normal[1] * vertices[i].normal[1] +
                        vertices[i].normal[2] * vertices[i].normal[2]);
        assert_float_equal(n, 1, 1e-4);
        /* Colour and texture coordinates are the builder's, untouched. */
        assert_memory_equal(vertices[i].uv, built[i].uv, sizeof built[i].uv);
        assert_memory_equal(vertices[i].color, built[i].color, sizeof built[i].color);
    }
    /* The cloth moved, so the normals are no longer all +z. */
    int turned = 0;
    for (int i = 0; i < g.vertex_count; i++)
        turned += vertices[i].normal[2] < 0.9f;
    assert_true(turned > g.vertex_count / 4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(flag_calm_survives_ten_gusting_minutes),
        cmocka_unit_test(flag_windy_survives_ten_gusting_minutes),
        cmocka_unit_test(flag_storm_survives_ten_gusting_minutes),
        cmocka_unit_test(flag_stays_whole_whatever_the_weather),
        cmocka_unit_test(flag_comes_to_rest_when_the_wind_drops),
        cmocka_unit_test(flag_stands_out_further_in_stronger_wind),
        cmocka_unit_test(flag_gusts_lift_and_drop_it),
        cmocka_unit_test(flag_is_deterministic),
        cmocka_unit_test(flag_geometry_covers_the_cloth),
        cmocka_unit_test(flag_vertices_follow_the_cloth),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
