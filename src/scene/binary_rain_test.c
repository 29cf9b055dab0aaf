/* Tests for the falling ones and zeros (binary_rain.h): glyphs that leave
   the box, drift sideways, jump in rotation, or differ between runs would
   all show on screen. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "scene/binary_rain.h"

#define TEST_COUNT 600
#define TEST_DT 0.01f
#define STEPS_PER_SECOND 100
/* Float rounding allowed in a per-step rotation near 2 pi. */
#define ANGLE_TOLERANCE 1e-5f

static binary_rain_glyph glyphs_a[TEST_COUNT], glyphs_b[TEST_COUNT];

static binary_rain_desc test_desc(void)
{
    return (binary_rain_desc){.box_size = {10, 20, 8}, .seed = 99};
}

static void assert_inside_box(const binary_rain_state *r, vec3 size)
{
    vec3 half = vec3_scale(size, 0.5f);
    for (int i = 0; i < r->count; i++) {
        vec3 p = r->glyphs[i].position;
        if (!(p.x >= -half.x && p.x <= half.x && p.y >= -half.y && p.y <= half.y && p.z >= -half.z &&
              p.z <= half.z))
            fail_msg("glyph %d at (%g, %g, %g) outside the box", i, p.x, p.y, p.z);
    }
}

/* The story's fall: hovering, a plunge, a rise, and a few absurdly fast
 * steps (a seek with a huge stream speed). */
static float stream_at(int step)
{
    if (step < 1000)
        return 0;
    if (step < 3000)
        return 12;
    if (step < 4000)
        return -8;
    if (step < 4010)
        return 5000;
    return 40;
}

static void binary_rain_never_leaves_its_box(void **unused)
{
    binary_rain_state r;
    binary_rain_desc desc = test_desc();
    binary_rain_init(&r, &desc, glyphs_a, TEST_COUNT);
    assert_inside_box(&r, desc.box_size);
    for (int step = 0; step < 60 * STEPS_PER_SECOND; step++) {
        binary_rain_set_stream(&r, stream_at(step));
        binary_rain_step(&r, TEST_DT);
        assert_inside_box(&r, desc.box_size);
    }
}

static void binary_rain_falls_straight(void **unused)
{
    binary_rain_state r;
    binary_rain_desc desc = test_desc();
    binary_rain_init(&r, &desc, glyphs_a, TEST_COUNT);
    binary_rain_glyph start[TEST_COUNT];
    memcpy(start, glyphs_a, sizeof start);
    for (int step = 0; step < 60 * STEPS_PER_SECOND; step++) {
        float before[TEST_COUNT];
        for (int i = 0; i < TEST_COUNT; i++)
            before[i] = r.glyphs[i].position.y;
        binary_rain_set_stream(&r, stream_at(step));
        binary_rain_step(&r, TEST_DT);
        for (int i = 0; i < TEST_COUNT; i++) {
            /* Bit-identical x and z, wraps included. */
            assert_memory_equal(&r.glyphs[i].position.x, &start[i].position.x, sizeof(float));
            assert_memory_equal(&r.glyphs[i].position.z, &start[i].position.z, sizeof(float));
            /* With the camera still, every glyph only goes down, but for
             * the wrap back up. */
            float y = r.glyphs[i].position.y;
            if (step < 1000)
                assert_true(y < before[i] || y > before[i] + 0.5f * desc.box_size.y);
        }
    }
}

static void binary_rain_comes_back_at_the_far_end(void **unused)
{
    binary_rain_state r;
    binary_rain_desc desc = test_desc();
    binary_rain_init(&r, &desc, glyphs_a, TEST_COUNT);
    float half = 0.5f * desc.box_size.y;
    int came_back_at_top = 0, came_back_at_bottom = 0;
    for (int step = 0; step < 20 * STEPS_PER_SECOND; step++) {
        float before[TEST_COUNT];
        for (int i = 0; i < TEST_COUNT; i++)
            before[i] = r.glyphs[i].position.y;
        /* First ten seconds the glyphs fall, then the camera outfalls them. */
        binary_rain_set_stream(&r, step < 1000 ? 0 : 30);
        binary_rain_step(&r, TEST_DT);
        for (int i = 0; i < TEST_COUNT; i++) {
            float y = r.glyphs[i].position.y;
            /* A wrap moves a glyph by the box height, less one step. */
            float one_step = 0.5f;
            if (y > before[i] + half) {
                assert_true(y > half - one_step);
                came_back_at_top++;
            } else if (y < before[i] - half) {
                assert_true(y < -half + one_step);
                came_back_at_bottom++;
            }
        }
    }
    /* 20 m at 2..6 m/s in 10 s: every glyph wraps at least once each way. */
    assert_true(came_back_at_top >= TEST_COUNT);
    assert_true(came_back_at_bottom >= TEST_COUNT);
    assert_int_equal(r.wraps, (uint32_t)(came_back_at_top + came_back_at_bottom));
}

static void binary_rain_spins_steadily(void **unused)
{
    binary_rain_state r;
    binary_rain_desc desc = test_desc();
    binary_rain_init(&r, &desc, glyphs_a, TEST_COUNT);
    int clockwise = 0;
    for (int i = 0; i < TEST_COUNT; i++)
        clockwise += r.glyphs[i].spin < 0;
    assert_in_range(clockwise, TEST_COUNT * 4 / 10, TEST_COUNT * 6 / 10);
    for (int step = 0; step < 30 * STEPS_PER_SECOND; step++) {
        float before[TEST_COUNT];
        for (int i = 0; i < TEST_COUNT; i++)
            before[i] = r.glyphs[i].angle;
        binary_rain_step(&r, TEST_DT);
        for (int i = 0; i < TEST_COUNT; i++) {
            float angle = r.glyphs[i].angle;
            assert_true(angle >= 0 && angle < 2 * MM_PI);
            float turned = angle - before[i];
            if (turned > MM_PI)
                turned -= 2 * MM_PI;
            if (turned < -MM_PI)
                turned += 2 * MM_PI;
            /* No jump: the same small turn every step, never none. */
            assert_float_equal(turned, r.glyphs[i].spin * TEST_DT, ANGLE_TOLERANCE);
            assert_true(turned != 0);
        }
    }
}

static void binary_rain_streams_past_a_falling_camera(void **unused)
{
    binary_rain_state r;
    binary_rain_desc desc = test_desc();
    binary_rain_init(&r, &desc, glyphs_a, TEST_COUNT);
    binary_rain_set_stream(&r, 20);
    float before = r.glyphs[0].position.y;
    binary_rain_step(&r, TEST_DT);
    /* The camera falls faster than any glyph: they rise past it. */
    assert_true(r.glyphs[0].position.y > before);

    /* Falling exactly with a glyph, it hangs still in front of the eye. */
    binary_rain_set_stream(&r, r.glyphs[1].speed);
    before = r.glyphs[1].position.y;
    for (int step = 0; step < 100; step++)
        binary_rain_step(&r, TEST_DT);
    assert_float_equal(r.glyphs[1].position.y, before, 0.01f);
}

static void binary_rain_mixes_ones_and_zeros_at_many_speeds(void **unused)
{
    binary_rain_state r;
    binary_rain_desc desc = test_desc();
    binary_rain_init(&r, &desc, glyphs_a, TEST_COUNT);
    int ones = 0;
    float slowest = 1e9f, fastest = 0;
    for (int i = 0; i < TEST_COUNT; i++) {
        assert_true(r.glyphs[i].digit == 0 || r.glyphs[i].digit == 1);
        ones += r.glyphs[i].digit;
        if (r.glyphs[i].speed < slowest)
            slowest = r.glyphs[i].speed;
        if (r.glyphs[i].speed > fastest)
            fastest = r.glyphs[i].speed;
    }
    assert_in_range(ones, TEST_COUNT * 4 / 10, TEST_COUNT * 6 / 10);
    /* Glyphs overtake one another, and fall steadily from the start. */
    assert_true(fastest > 2 * slowest);
    for (int step = 0; step < 10 * STEPS_PER_SECOND; step++)
        binary_rain_step(&r, TEST_DT);
    for (int i = 0; i < TEST_COUNT; i++)
        assert_float_equal(r.glyphs[i].speed, glyphs_a[i].terminal, 1e-3f * glyphs_a[i].terminal);
}

static void binary_rain_is_deterministic(void **unused)
{
    binary_rain_state a, b;
    binary_rain_desc desc = test_desc();
    binary_rain_init(&a, &desc, glyphs_a, TEST_COUNT);
    binary_rain_init(&b, &desc, glyphs_b, TEST_COUNT);
    for (int step = 0; step < 30 * STEPS_PER_SECOND; step++) {
        binary_rain_set_stream(&a, stream_at(step));
        binary_rain_set_stream(&b, stream_at(step));
        binary_rain_step(&a, TEST_DT);
        binary_rain_step(&b, TEST_DT);
    }
    assert_memory_equal(glyphs_a, glyphs_b, sizeof glyphs_a);

    binary_rain_reset(&a);
    binary_rain_init(&b, &desc, glyphs_b, TEST_COUNT);
    assert_memory_equal(glyphs_a, glyphs_b, sizeof glyphs_a);

    desc.seed++;
    binary_rain_init(&b, &desc, glyphs_b, TEST_COUNT);
    assert_true(memcmp(glyphs_a, glyphs_b, sizeof glyphs_a) != 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(binary_rain_never_leaves_its_box),
        cmocka_unit_test(binary_rain_falls_straight),
        cmocka_unit_test(binary_rain_comes_back_at_the_far_end),
        cmocka_unit_test(binary_rain_spins_steadily),
        cmocka_unit_test(binary_rain_streams_past_a_falling_camera),
        cmocka_unit_test(binary_rain_mixes_ones_and_zeros_at_many_speeds),
        cmocka_unit_test(binary_rain_is_deterministic),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
