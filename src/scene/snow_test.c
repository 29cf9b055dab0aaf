/* Tests for the snowfall (snow.h): what a viewer would notice — flakes that
   escape the box, pile up, vanish, stop falling or differ between runs. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "scene/snow.h"

#define TEST_CAPACITY 2000
#define TEST_DT 0.01f
#define STEPS_PER_SECOND 100
/* A fall of the whole default box height (12 m) at ~1 m/s, plus margin. */
#define SECONDS_TO_CYCLE_EVERY_FLAKE 20
#define SENTINEL_BYTE 0x5a

static snow_flake flakes_a[TEST_CAPACITY], flakes_b[TEST_CAPACITY];

static snow_desc test_desc(void)
{
    return (snow_desc){.box_size = {20, 10, 16}, .centre = {3, 50, -7}, .seed = 1234};
}

static void assert_inside_box(const snow_state *s, vec3 centre, vec3 size)
{
    vec3 low = vec3_sub(centre, vec3_scale(size, 0.5f));
    vec3 high = vec3_add(centre, vec3_scale(size, 0.5f));
    for (int i = 0; i < s->active; i++) {
        vec3 p = s->flakes[i].position;
        if (!(p.x >= low.x && p.x <= high.x && p.y >= low.y && p.y <= high.y && p.z >= low.z &&
              p.z <= high.z))
            fail_msg("flake %d at (%g, %g, %g) outside box (%g..%g, %g..%g, %g..%g)", i, p.x, p.y, p.z, low.x,
                     high.x, low.y, high.y, low.z, high.z);
    }
}

static float mean_velocity_axis(const snow_state *s, int axis)
{
    double sum = 0;
    for (int i = 0; i < s->active; i++) {
        vec3 v = s->flakes[i].velocity;
        sum += axis == 0 ? v.x : axis == 1 ? v.y : v.z;
    }
    return (float)(sum / s->active);
}

static void snow_keeps_its_flake_count(void **unused)
{
    snow_state s;
    snow_desc desc = test_desc();
    desc.active = 1500;
    snow_init(&s, &desc, flakes_a, TEST_CAPACITY);
    for (int step = 0; step < 30 * STEPS_PER_SECOND; step++) {
        snow_step(&s, TEST_DT, desc.centre);
        assert_int_equal(s.active, 1500);
        assert_int_equal(s.capacity, TEST_CAPACITY);
    }
}

static void snow_stays_inside_a_still_box(void **unused)
{
    snow_state s;
    snow_desc desc = test_desc();
    snow_init(&s, &desc, flakes_a, TEST_CAPACITY);
    assert_inside_box(&s, desc.centre, desc.box_size);
    for (int step = 0; step < 30 * STEPS_PER_SECOND; step++) {
        snow_step(&s, TEST_DT, desc.centre);
        assert_inside_box(&s, desc.centre, desc.box_size);
    }
}

/* The camera path: a fast sweep, a climb and a descent, and one jump (a
 * cut or a seek) far away. */
static vec3 camera_path(vec3 start, int step)
{
    float t = (float)step * TEST_DT;
    vec3 p = vec3_add(start, vec3_make(25.0f * t, 0, -9.0f * t));
    p.y += step % 800 < 400 ? 3.0f * (float)(step % 400) * TEST_DT : -3.0f * (float)(step % 400) * TEST_DT;
    if (step >= 1500)
        p = vec3_add(p, vec3_make(-1000, 200, 333));
    return p;
}

static void snow_stays_inside_a_moving_box_in_wind(void **unused)
{
    snow_state s;
    snow_desc desc = test_desc();
    desc.wind = vec3_make(12, 0, 5);
    desc.gust_speed = 6;
    snow_init(&s, &desc, flakes_a, TEST_CAPACITY);
    for (int step = 0; step < 30 * STEPS_PER_SECOND; step++) {
        vec3 centre = camera_path(desc.centre, step);
        snow_step(&s, TEST_DT, centre);
        assert_inside_box(&s, centre, desc.box_size);
        if (step == 2000)
            snow_set_wind(&s, vec3_make(-30, 4, -30), 10); /* an updraft storm */
    }
}

static void snow_is_deterministic(void **unused)
{
    snow_state a, b;
    snow_desc desc = test_desc();
    desc.wind = vec3_make(3, 0, 1);
    desc.gust_speed = 2;
    snow_init(&a, &desc, flakes_a, TEST_CAPACITY);
    snow_init(&b, &desc, flakes_b, TEST_CAPACITY);
    for (int step = 0; step < 20 * STEPS_PER_SECOND; step++) {
        vec3 centre = camera_path(desc.centre, step);
        snow_step(&a, TEST_DT, centre);
        snow_step(&b, TEST_DT, centre);
    }
    assert_memory_equal(flakes_a, flakes_b, sizeof flakes_a);

    /* A reset replays the same film. */
    snow_reset(&a);
    snow_init(&b, &desc, flakes_b, TEST_CAPACITY);
    assert_memory_equal(flakes_a, flakes_b, sizeof flakes_a);

    /* And another seed is another snowfall. */
    desc.seed++;
    snow_init(&b, &desc, flakes_b, TEST_CAPACITY);
    assert_true(memcmp(flakes_a, flakes_b, sizeof flakes_a) != 0);
}

static void snow_falls_at_about_a_metre_a_second(void **unused)
{
    snow_state s;
    snow_desc desc = test_desc();
    snow_init(&s, &desc, flakes_a, TEST_CAPACITY);
    float lowest_mean = 0;
    for (int step = 0; step < 60 * STEPS_PER_SECOND; step++) {
        snow_step(&s, TEST_DT, desc.centre);
        float mean = mean_velocity_axis(&s, 1);
        assert_true(mean < 0);
        if (mean < lowest_mean)
            lowest_mean = mean;
    }
    /* It settled: no acceleration without bound, no hovering. */
    assert_true(lowest_mean > -1.5f);
    assert_true(mean_velocity_axis(&s, 1) < -0.6f);
}

/* In still air flakes do not fall as straight lines (the thesis' reason
 * for the random velocity), yet they do not buzz about either. */
static void snow_sways_gently_in_still_air(void **unused)
{
    snow_state s;
    snow_desc desc = test_desc();
    snow_init(&s, &desc, flakes_a, TEST_CAPACITY);
    for (int step = 0; step < 5 * STEPS_PER_SECOND; step++)
        snow_step(&s, TEST_DT, desc.centre);
    double speed_squared = 0;
    for (int i = 0; i < s.active; i++)
        speed_squared +=
            s.flakes[i].velocity.x * s.flakes[i].velocity.x + s.flakes[i].velocity.z * s.flakes[i].velocity.z;
    float rms_horizontal_speed = sqrtf((float)(speed_squared / s.active));
    assert_true(rms_horizontal_speed > 0.1f);
    assert_true(rms_horizontal_speed < 0.8f);
}

static void snow_drifts_with_the_wind(void **unused)
{
    snow_state s;
    snow_desc desc = test_desc();
    desc.wind = vec3_make(4, 0, -2);
    snow_init(&s, &desc, flakes_a, TEST_CAPACITY);
    for (int step = 0; step < 10 * STEPS_PER_SECOND; step++)
        snow_step(&s, TEST_DT, desc.centre);
    assert_float_equal(mean_velocity_axis(&s, 0), 4, 0.5);
    assert_float_equal(mean_velocity_axis(&s, 2), -2, 0.5);

    /* Changing the weather changes the drift. */
    snow_set_wind(&s, vec3_make(-6, 0, 0), 0);
    for (int step = 0; step < 5 * STEPS_PER_SECOND; step++)
        snow_step(&s, TEST_DT, desc.centre);
    assert_float_equal(mean_velocity_axis(&s, 0), -6, 0.5);
}

static void snow_reemits_fallen_flakes_at_the_top(void **unused)
{
    snow_state s;
    snow_desc desc = test_desc();
    snow_init(&s, &desc, flakes_a, TEST_CAPACITY);
    float top = desc.centre.y + 0.5f * desc.box_size.y;
    int reappeared = 0;
    for (int step = 0; step < SECONDS_TO_CYCLE_EVERY_FLAKE * STEPS_PER_SECOND; step++) {
        float before[TEST_CAPACITY];
        for (int i = 0; i < s.active; i++)
            before[i] = s.flakes[i].position.y;
        snow_step(&s, TEST_DT, desc.centre);
        for (int i = 0; i < s.active; i++)
            if (s.flakes[i].position.y > before[i] + 0.5f * desc.box_size.y) {
                /* It jumped up: it must be a fresh flake near the top. */
                assert_true(s.flakes[i].position.y > top - 0.1f);
                reappeared++;
            }
    }
    /* Every flake has fallen through the 10 m box at least once. */
    assert_true(reappeared >= s.active);
    assert_true(s.reemitted >= (uint32_t)reappeared);
}

/* A small emitter disc makes a column of snow: fallen flakes come back
 * inside the disc, wherever the sway had carried them. */
static void snow_reemits_on_the_emitter_disc(void **unused)
{
    snow_state s;
    snow_desc desc = test_desc();
    desc.emitter_radius = 2;
    snow_init(&s, &desc, flakes_a, TEST_CAPACITY);
    int reappeared = 0;
    for (int step = 0; step < SECONDS_TO_CYCLE_EVERY_FLAKE * STEPS_PER_SECOND; step++) {
        float before[TEST_CAPACITY];
        for (int i = 0; i < s.active; i++)
            before[i] = s.flakes[i].position.y;
        snow_step(&s, TEST_DT, desc.centre);
        for (int i = 0; i < s.active; i++)
            if (s.flakes[i].position.y > before[i] + 0.5f * desc.box_size.y) {
                float dx = s.flakes[i].position.x - desc.centre.x,
                      dz = s.flakes[i].position.z - desc.centre.z;
                assert_true(dx * dx + dz * dz <= desc.emitter_radius * desc.emitter_radius * 1.0001f);
                reappeared++;
            }
    }
    assert_true(reappeared >= s.active);
}

/* The box sweeps along x faster than the snow drifts; the flakes must stay
 * spread through the box, not gather at the face the box moves away from. */
static void snow_stays_even_when_the_box_moves(void **unused)
{
    snow_state s;
    snow_desc desc = test_desc();
    snow_init(&s, &desc, flakes_a, TEST_CAPACITY);
    vec3 centre = desc.centre;
    for (int step = 0; step < 5 * STEPS_PER_SECOND; step++) {
        centre.x += 15.0f * TEST_DT;
        snow_step(&s, TEST_DT, centre);
    }
    int quarter[4] = {0};
    for (int i = 0; i < s.active; i++) {
        float fraction = (s.flakes[i].position.x - (centre.x - 0.5f * desc.box_size.x)) / desc.box_size.x;
        int index = (int)(fraction * 4);
        quarter[index > 3 ? 3 : index]++;
    }
    for (int q = 0; q < 4; q++)
        assert_in_range(quarter[q], s.active / 4 * 8 / 10, s.active / 4 * 12 / 10);
}

static void snow_blizzard_ramps_up_within_the_capacity(void **unused)
{
    snow_state s;
    snow_desc desc = test_desc();
    desc.active = 200;
    memset(flakes_a, SENTINEL_BYTE, sizeof flakes_a);
    snow_init(&s, &desc, flakes_a, TEST_CAPACITY - 100);
    snow_set_wind(&s, vec3_make(12, 0, 4), 4);
    int previous = s.active;
    for (int step = 0; step < 10 * STEPS_PER_SECOND; step++) {
        snow_set_active(&s, 200 + step * 2);
        snow_step(&s, TEST_DT, desc.centre);
        assert_true(s.active >= previous);
        assert_inside_box(&s, desc.centre, desc.box_size);
        previous = s.active;
    }
    assert_int_equal(s.active, TEST_CAPACITY - 100);
    /* Flakes past the capacity the caller gave were never written. */
    const unsigned char *tail = (const unsigned char *)&flakes_a[TEST_CAPACITY - 100];
    for (size_t i = 0; i < 100 * sizeof(snow_flake); i++)
        assert_int_equal(tail[i], SENTINEL_BYTE);

    /* And it dies down again. */
    snow_set_active(&s, 300);
    snow_step(&s, TEST_DT, desc.centre);
    assert_int_equal(s.active, 300);
}

/* Flakes switched on fill the box at once rather than arriving as a layer
 * from the top. */
static void snow_new_flakes_fill_the_whole_height(void **unused)
{
    snow_state s;
    snow_desc desc = test_desc();
    desc.active = 1;
    snow_init(&s, &desc, flakes_a, TEST_CAPACITY);
    snow_set_active(&s, TEST_CAPACITY);
    int lower_half = 0;
    for (int i = 0; i < s.active; i++)
        lower_half += s.flakes[i].position.y < desc.centre.y;
    assert_in_range(lower_half, TEST_CAPACITY * 4 / 10, TEST_CAPACITY * 6 / 10);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(snow_keeps_its_flake_count),
        cmocka_unit_test(snow_stays_inside_a_still_box),
        cmocka_unit_test(snow_stays_inside_a_moving_box_in_wind),
        cmocka_unit_test(snow_is_deterministic),
        cmocka_unit_test(snow_falls_at_about_a_metre_a_second),
        cmocka_unit_test(snow_sways_gently_in_still_air),
        cmocka_unit_test(snow_drifts_with_the_wind),
        cmocka_unit_test(snow_reemits_fallen_flakes_at_the_top),
        cmocka_unit_test(snow_reemits_on_the_emitter_disc),
        cmocka_unit_test(snow_stays_even_when_the_box_moves),
        cmocka_unit_test(snow_blizzard_ramps_up_within_the_capacity),
        cmocka_unit_test(snow_new_flakes_fill_the_whole_height),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
