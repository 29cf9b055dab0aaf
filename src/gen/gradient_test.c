/* Unit tests of gradient_sample on hand-built gradients. The comparison
   with GIMP itself, file by file, is in tools/ggr2c/ggr_test.c. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include "gen/gradient.h"

/* float arithmetic against the exact curves: a few float ulps. */
#define CLOSE 2e-6
#define BLEND_COUNT 6
#define STEPS 1000
#define TEST_PI 3.14159265358979323846

static const float black[4] = { 0, 0, 0, 1 };
static const float white[4] = { 1, 1, 1, 1 };
static const float red[4] = { 1, 0, 0, 1 };
static const float blue[4] = { 0, 0, 1, 1 };

static uint16_t to_u16(float v, unsigned one)
{
    return (uint16_t)(v * (float)one + 0.5f);
}

static gradient_segment segment(float right, float middle, const float left_rgba[4],
                                const float right_rgba[4], int blend, int coloring)
{
    gradient_segment s = { right, 0.0f, to_u16(middle, GRADIENT_MIDDLE_ONE), { { 0 } },
                           (uint8_t)blend, (uint8_t)coloring };
    for (int i = 0; i < 4; i++) {
        s.rgba[0][i] = to_u16(left_rgba[i], GRADIENT_COLOR_ONE);
        s.rgba[1][i] = to_u16(right_rgba[i], GRADIENT_COLOR_ONE);
    }
    return s;
}

/* How far along from black to white x is, read off the red channel. */
static float factor_at(int blend, float middle, float x)
{
    gradient_segment s = segment(1.0f, middle, black, white, blend, GRADIENT_RGB);
    gradient g = { &s, 1 };
    float rgba[4];
    gradient_sample(&g, x, rgba);
    return rgba[0];
}

static void assert_rgba_near(const float got[4], float r, float g, float b, float a, double tolerance)
{
    const float want[4] = { r, g, b, a };
    for (int i = 0; i < 4; i++)
        if (fabs((double)got[i] - want[i]) > tolerance) {
            print_error("channel %d: got %.7f, want %.7f\n", i, (double)got[i], (double)want[i]);
            fail();
        }
}

static void gradient_linear_runs_between_the_end_colours(void **state)
{
    gradient_segment s = segment(1.0f, 0.5f, (const float[4]){ 0.2f, 0.4f, 1.0f, 0.0f },
                                 (const float[4]){ 1.0f, 0.0f, 0.6f, 1.0f }, GRADIENT_LINEAR,
                                 GRADIENT_RGB);
    gradient g = { &s, 1 };
    float rgba[4];
    gradient_sample(&g, 0.0f, rgba);
    assert_rgba_near(rgba, 0.2f, 0.4f, 1.0f, 0.0f, 1e-4);
    gradient_sample(&g, 1.0f, rgba);
    assert_rgba_near(rgba, 1.0f, 0.0f, 0.6f, 1.0f, 1e-4);
    gradient_sample(&g, 0.25f, rgba);
    assert_rgba_near(rgba, 0.4f, 0.3f, 0.9f, 0.25f, 1e-4);
}

static void gradient_clamps_positions_outside_the_unit_range(void **state)
{
    gradient_segment s = segment(1.0f, 0.3f, red, blue, GRADIENT_SINE, GRADIENT_HSV_CCW);
    gradient g = { &s, 1 };
    float inside[4], outside[4];
    gradient_sample(&g, 0.0f, inside);
    gradient_sample(&g, -3.0f, outside);
    assert_memory_equal(inside, outside, sizeof inside);
    gradient_sample(&g, NAN, outside);
    assert_memory_equal(inside, outside, sizeof inside);
    gradient_sample(&g, 1.0f, inside);
    gradient_sample(&g, 7.0f, outside);
    assert_memory_equal(inside, outside, sizeof inside);
}

static void gradient_handle_gets_the_half_way_colour(void **state)
{
    const float middles[] = { 0.2f, 0.5f, 0.8f };
    /* At the handle the straight line is half-way, so the quarter circles
       stand at sqrt(1 - 1/4) and 1 - sqrt(1 - 1/4). */
    double circle = sqrt(0.75);
    for (int m = 0; m < 3; m++) {
        float middle = middles[m];
        assert_true(fabs(factor_at(GRADIENT_LINEAR, middle, middle) - 0.5) < CLOSE);
        assert_true(fabs(factor_at(GRADIENT_CURVED, middle, middle) - 0.5) < CLOSE);
        assert_true(fabs(factor_at(GRADIENT_SINE, middle, middle) - 0.5) < CLOSE);
        assert_true(fabs(factor_at(GRADIENT_SPHERE_INCREASING, middle, middle) - circle) < CLOSE);
        assert_true(fabs(factor_at(GRADIENT_SPHERE_DECREASING, middle, middle) - (1 - circle)) <
                    CLOSE);
    }
}

static void gradient_blends_rise_from_the_left_to_the_right_colour(void **state)
{
    const float middles[] = { 0.1f, 0.5f, 0.9f };
    for (int blend = 0; blend < BLEND_COUNT; blend++)
        for (int m = 0; m < 3; m++) {
            float previous = factor_at(blend, middles[m], 0.0f);
            if (blend != GRADIENT_STEP)
                assert_true(previous < CLOSE);
            for (int i = 1; i <= STEPS; i++) {
                float f = factor_at(blend, middles[m], (float)i / STEPS);
                if (f < previous - CLOSE) {
                    print_error("blend %d middle %.1f falls at x=%.3f\n", blend,
                                (double)middles[m], (double)i / STEPS);
                    fail();
                }
                previous = f;
            }
            assert_true(previous > 1.0f - CLOSE);
        }
}

/* GIMP: pos^(ln 0.5 / ln middle); the runtime has its own log2 and exp2. */
static void gradient_curved_follows_gimps_power_law(void **state)
{
    const double middles[] = { 1.0 / 65520, 0.001, 0.1, 0.3, 0.5, 0.7, 0.95, 65519.0 / 65520 };
    const double positions[] = { 1e-38, 1e-30, 1e-9, 1e-4, 0.01, 0.1, 0.25, 0.5,
                                 0.6,   0.77,  0.9,  0.99, 0.999999 };
    for (size_t m = 0; m < sizeof middles / sizeof *middles; m++)
        for (size_t p = 0; p < sizeof positions / sizeof *positions; p++) {
            /* the middle the segment really stores */
            double middle = to_u16((float)middles[m], GRADIENT_MIDDLE_ONE) / (double)GRADIENT_MIDDLE_ONE;
            double want = pow((float)positions[p], log(0.5) / log(middle));
            double got = factor_at(GRADIENT_CURVED, (float)middle, (float)positions[p]);
            if (fabs(got - want) > CLOSE) {
                print_error("middle %g pos %g: got %.9g, want %.9g\n", middle, positions[p], got,
                            want);
                fail();
            }
        }
}

/* GIMP: (sin(-pi/2 + pi l) + 1) / 2 of the straight factor l. */
static void gradient_sine_follows_gimps_half_wave(void **state)
{
    for (int i = 0; i <= STEPS; i++) {
        float x = (float)i / STEPS;
        double want = (sin(-TEST_PI / 2 + TEST_PI * x) + 1) / 2;
        double got = factor_at(GRADIENT_SINE, 0.5f, x);
        if (fabs(got - want) > CLOSE) {
            print_error("x %g: got %.9g, want %.9g\n", (double)x, got, want);
            fail();
        }
    }
}

static void gradient_step_jumps_at_the_handle(void **state)
{
    assert_true(factor_at(GRADIENT_STEP, 0.25f, 0.0f) == 0.0f);
    assert_true(factor_at(GRADIENT_STEP, 0.25f, nextafterf(0.25f, 0.0f)) == 0.0f);
    assert_true(factor_at(GRADIENT_STEP, 0.25f, 0.25f) == 1.0f);
    assert_true(factor_at(GRADIENT_STEP, 0.25f, 0.9f) == 1.0f);
}

static void gradient_joint_belongs_to_the_right_segment(void **state)
{
    gradient_segment s[2] = { segment(0.5f, 0.5f, red, red, GRADIENT_LINEAR, GRADIENT_RGB),
                              segment(1.0f, 0.5f, blue, blue, GRADIENT_LINEAR, GRADIENT_RGB) };
    gradient g = { s, 2 };
    float rgba[4];
    gradient_sample(&g, nextafterf(0.5f, 0.0f), rgba);
    assert_rgba_near(rgba, 1, 0, 0, 1, 0);
    gradient_sample(&g, 0.5f, rgba);
    assert_rgba_near(rgba, 0, 0, 1, 1, 0);
}

static void gradient_hsv_ccw_turns_the_hue_up_and_cw_down(void **state)
{
    /* Red is hue 0, blue 2/3: up goes through green (1/3), down through
       magenta (5/6). */
    gradient_segment s = segment(1.0f, 0.5f, red, blue, GRADIENT_LINEAR, GRADIENT_HSV_CCW);
    gradient g = { &s, 1 };
    float rgba[4];
    gradient_sample(&g, 0.5f, rgba);
    assert_rgba_near(rgba, 0, 1, 0, 1, 1e-4);
    s.coloring = GRADIENT_HSV_CW;
    gradient_sample(&g, 0.5f, rgba);
    assert_rgba_near(rgba, 1, 0, 1, 1, 1e-4);
}

static void gradient_hsv_equal_hues_make_a_full_turn(void **state)
{
    gradient_segment s = segment(1.0f, 0.5f, red, red, GRADIENT_LINEAR, GRADIENT_HSV_CCW);
    gradient g = { &s, 1 };
    float rgba[4];
    gradient_sample(&g, 0.5f, rgba);
    assert_rgba_near(rgba, 0, 1, 1, 1, 1e-4); /* cyan, opposite red */
    gradient_sample(&g, 1.0f / 6, rgba);
    assert_rgba_near(rgba, 1, 1, 0, 1, 1e-4); /* yellow, a sixth round */
}

static void gradient_alpha_blends_straight_in_hsv_too(void **state)
{
    gradient_segment s = segment(1.0f, 0.5f, (const float[4]){ 1, 0, 0, 0 },
                                 (const float[4]){ 0, 0, 1, 1 }, GRADIENT_LINEAR, GRADIENT_HSV_CW);
    gradient g = { &s, 1 };
    float rgba[4];
    gradient_sample(&g, 0.25f, rgba);
    assert_true(fabs(rgba[3] - 0.25) < 1e-4);
}

static void gradient_zero_width_last_segment_gives_its_mid_colour(void **state)
{
    gradient_segment s[2] = { segment(1.0f, 0.5f, red, red, GRADIENT_LINEAR, GRADIENT_RGB),
                              segment(1.0f, 0.9f, black, white, GRADIENT_LINEAR, GRADIENT_RGB) };
    gradient g = { s, 2 };
    float rgba[4];
    gradient_sample(&g, 1.0f, rgba);
    assert_rgba_near(rgba, 0.5f, 0.5f, 0.5f, 1, 1e-4);
}

static void gradient_u8_rounds_to_the_nearest_level(void **state)
{
    gradient_segment s = segment(1.0f, 0.5f, (const float[4]){ 0, 0, 0, 0 }, white, GRADIENT_LINEAR,
                                 GRADIENT_RGB);
    gradient g = { &s, 1 };
    uint8_t texel[4];
    gradient_sample_u8(&g, 1.0f, texel);
    assert_int_equal(texel[0], 255);
    gradient_sample_u8(&g, 0.2f, texel);
    assert_int_equal(texel[0], 51);
    gradient_sample_u8(&g, 127.6f / 255, texel);
    assert_int_equal(texel[0], 128);
    gradient_sample_u8(&g, 127.4f / 255, texel);
    assert_int_equal(texel[0], 127);
    for (int i = 0; i <= STEPS; i++) {
        float rgba[4], x = (float)i / STEPS;
        gradient_sample(&g, x, rgba);
        gradient_sample_u8(&g, x, texel);
        for (int c = 0; c < 4; c++)
            assert_true(fabs(texel[c] - rgba[c] * 255.0) <= 0.5 + 1e-4);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(gradient_linear_runs_between_the_end_colours),
        cmocka_unit_test(gradient_clamps_positions_outside_the_unit_range),
        cmocka_unit_test(gradient_handle_gets_the_half_way_colour),
        cmocka_unit_test(gradient_blends_rise_from_the_left_to_the_right_colour),
        cmocka_unit_test(gradient_curved_follows_gimps_power_law),
        cmocka_unit_test(gradient_sine_follows_gimps_half_wave),
        cmocka_unit_test(gradient_step_jumps_at_the_handle),
        cmocka_unit_test(gradient_joint_belongs_to_the_right_segment),
        cmocka_unit_test(gradient_hsv_ccw_turns_the_hue_up_and_cw_down),
        cmocka_unit_test(gradient_hsv_equal_hues_make_a_full_turn),
        cmocka_unit_test(gradient_alpha_blends_straight_in_hsv_too),
        cmocka_unit_test(gradient_zero_width_last_segment_gives_its_mid_colour),
        cmocka_unit_test(gradient_u8_rounds_to_the_nearest_level),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
