/* Tests for the PCG32 generator (random.h). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "gen/random.h"

#define UNIFORMITY_BINS 64
#define UNIFORMITY_DRAWS (UNIFORMITY_BINS * 1000)
/* Chi-square with 63 degrees of freedom: mean 63, sd 11.2. Above 110
   happens by chance with p < 0.0002; below 30 means the draws are
   suspiciously even (a counter, not a random source), p < 0.0001. */
#define CHI_SQUARE_MAX 110.0
#define CHI_SQUARE_MIN 30.0

static void rng_matches_pcg32_reference_vectors(void **state)
{
    /* The published output of the PCG reference demo (pcg32-demo, seed 42,
       sequence 54), re-derived before writing this test with an
       independent Python transcription of pcg32_srandom_r and
       pcg32_random_r. */
    static const uint32_t expected[] = {
        0xa15c02b7u, 0x7b47f409u, 0xba1d3330u, 0x83d2f293u, 0xbfa4784bu, 0xcbed606eu,
    };
    rng_state rng;
    rng_seed(&rng, 42);
    for (size_t i = 0; i < sizeof expected / sizeof expected[0]; i++)
        assert_int_equal(rng_next_u32(&rng), expected[i]);
}

static void rng_copied_state_replays_the_sequence(void **state)
{
    rng_state original;
    rng_seed(&original, 99);
    rng_next_u32(&original);
    rng_state copy = original;
    for (int i = 0; i < 100; i++)
        assert_int_equal(rng_next_u32(&original), rng_next_u32(&copy));
}

static void rng_different_seeds_give_different_sequences(void **state)
{
    enum { SEEDS = 200, PREFIX = 4 };
    uint32_t prefixes[SEEDS][PREFIX];
    for (int seed = 0; seed < SEEDS; seed++) {
        rng_state rng;
        rng_seed(&rng, (uint64_t)seed);
        for (int i = 0; i < PREFIX; i++)
            prefixes[seed][i] = rng_next_u32(&rng);
    }
    for (int a = 0; a < SEEDS; a++)
        for (int b = a + 1; b < SEEDS; b++)
            assert_true(memcmp(prefixes[a], prefixes[b], sizeof prefixes[a]) != 0);
}

static void rng_float_stays_in_its_half_open_range(void **state)
{
    /* [1, 2) and [-1e-3, 1e-3) are where rounding to max is most likely. */
    static const float ranges[][2] = {
        { 0.0f, 1.0f }, { 1.0f, 2.0f }, { -3.0f, 5.0f }, { -1e-3f, 1e-3f }, { 100.0f, 100.5f },
    };
    rng_state rng;
    rng_seed(&rng, 7);
    for (size_t r = 0; r < sizeof ranges / sizeof ranges[0]; r++) {
        float min = ranges[r][0], max = ranges[r][1];
        float lowest = max, highest = min;
        for (int i = 0; i < 200000; i++) {
            float x = rng_float(&rng, min, max);
            assert_true(x >= min);
            assert_true(x < max);
            if (x < lowest)
                lowest = x;
            if (x > highest)
                highest = x;
        }
        /* The draws must also reach both ends, not just stay inside. */
        float extent = max - min;
        assert_true(lowest < min + extent * 0.001f);
        assert_true(highest > max - extent * 0.001f);
    }
}

static void rng_float_never_returns_max_even_where_rounding_reaches_it(void **state)
{
    /* Floats near 2^24 are 2 apart, so min + t * (max - min) rounds up to
       max for about half of all t; the result must still be below max. */
    const float min = 16777216.0f, max = 16777218.0f;
    rng_state rng;
    rng_seed(&rng, 11);
    for (int i = 0; i < 1000; i++)
        assert_true(rng_float(&rng, min, max) < max);
}

static double chi_square(const int *bins, int bin_count, int draws)
{
    double expected = (double)draws / bin_count, sum = 0;
    for (int i = 0; i < bin_count; i++)
        sum += (bins[i] - expected) * (bins[i] - expected) / expected;
    return sum;
}

static void rng_float_is_roughly_uniform(void **state)
{
    int bins[UNIFORMITY_BINS] = { 0 };
    rng_state rng;
    rng_seed(&rng, 2024);
    for (int i = 0; i < UNIFORMITY_DRAWS; i++) {
        int bin = (int)(rng_float(&rng, 0.0f, 1.0f) * UNIFORMITY_BINS);
        assert_in_range(bin, 0, UNIFORMITY_BINS - 1);
        bins[bin]++;
    }
    double chi = chi_square(bins, UNIFORMITY_BINS, UNIFORMITY_DRAWS);
    assert_true(chi < CHI_SQUARE_MAX);
    assert_true(chi > CHI_SQUARE_MIN);
}

static void rng_low_bits_are_roughly_uniform(void **state)
{
    /* A bare LCG fails this: its low bits cycle with a short period. */
    int bins[UNIFORMITY_BINS] = { 0 };
    rng_state rng;
    rng_seed(&rng, 5);
    for (int i = 0; i < UNIFORMITY_DRAWS; i++)
        bins[rng_next_u32(&rng) % UNIFORMITY_BINS]++;
    double chi = chi_square(bins, UNIFORMITY_BINS, UNIFORMITY_DRAWS);
    assert_true(chi < CHI_SQUARE_MAX);
    assert_true(chi > CHI_SQUARE_MIN);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(rng_matches_pcg32_reference_vectors),
        cmocka_unit_test(rng_copied_state_replays_the_sequence),
        cmocka_unit_test(rng_different_seeds_give_different_sequences),
        cmocka_unit_test(rng_float_stays_in_its_half_open_range),
        cmocka_unit_test(rng_float_never_returns_max_even_where_rounding_reaches_it),
        cmocka_unit_test(rng_float_is_roughly_uniform),
        cmocka_unit_test(rng_low_bits_are_roughly_uniform),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
