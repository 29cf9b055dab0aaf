/* Tests for the midpoint-displacement noise (noise.h). The orders of
   generation come from the thesis' worked examples (chapter 3, methods
   1, 2 and 4), worked out by hand from its text and figures. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gen/noise.h"

#define TRACE_CAPACITY 4096
#define GUARD_ELEMENTS 8
#define STATISTICS_SEEDS 400
/* Float rounding allowed when re-deriving a weighted mean in the test. */
#define MEAN_TOLERANCE 1e-5f

typedef struct trace_log {
    size_t count;
    size_t index[TRACE_CAPACITY];
    float mean[TRACE_CAPACITY];
} trace_log;

static void record(void *user, size_t index, float neighbour_mean)
{
    trace_log *log = user;
    assert_true(log->count < TRACE_CAPACITY);
    log->index[log->count] = index;
    log->mean[log->count] = neighbour_mean;
    log->count++;
}

static float mean_recorded_for(const trace_log *log, size_t index)
{
    for (size_t i = 0; i < log->count; i++)
        if (log->index[i] == index)
            return log->mean[i];
    fail_msg("element %zu was never set", index);
    return 0;
}

static void assert_order_starts_with(const trace_log *log, const size_t *expected, size_t count)
{
    assert_true(log->count >= count);
    for (size_t i = 0; i < count; i++)
        if (log->index[i] != expected[i])
            fail_msg("step %zu set element %zu, expected %zu", i, log->index[i], expected[i]);
}

/* Generates into a NaN-filled buffer with NaN guards on both sides, so a
   read of an element not yet set, an element never set, or a write out of
   bounds all show up. */
static void assert_fills_exactly(const noise_desc *desc)
{
    size_t count = noise_count(desc);
    float *buffer = malloc((count + 2 * GUARD_ELEMENTS) * sizeof *buffer);
    assert_non_null(buffer);
    for (size_t i = 0; i < count + 2 * GUARD_ELEMENTS; i++)
        buffer[i] = NAN;
    trace_log *log = calloc(1, sizeof *log);
    assert_non_null(log);
    int *times_set = calloc(count, sizeof *times_set);
    assert_non_null(times_set);

    noise_generate_traced(desc, buffer + GUARD_ELEMENTS, record, log);

    for (size_t i = 0; i < GUARD_ELEMENTS; i++) {
        assert_true(isnan(buffer[i]));
        assert_true(isnan(buffer[GUARD_ELEMENTS + count + i]));
    }
    for (size_t i = 0; i < count; i++)
        if (!isfinite(buffer[GUARD_ELEMENTS + i]))
            fail_msg("element %zu of %zu is not a finite value", i, count);
    assert_int_equal(log->count, count);
    for (size_t i = 0; i < log->count; i++) {
        assert_true(log->index[i] < count);
        times_set[log->index[i]]++;
    }
    for (size_t i = 0; i < count; i++)
        assert_int_equal(times_set[i], 1);
    free(times_set);
    free(log);
    free(buffer);
}

static void noise_is_deterministic_per_seed(void **state)
{
    noise_desc desc = { .size = { 33, 17 }, .wrap = { true, false }, .seed = 12345 };
    size_t count = noise_count(&desc);
    float *first = malloc(count * sizeof *first), *second = malloc(count * sizeof *second);
    noise_generate(&desc, first);
    noise_generate(&desc, second);
    assert_memory_equal(first, second, count * sizeof *first);
    free(first);
    free(second);
}

static void noise_differs_between_seeds(void **state)
{
    noise_desc desc = { .size = { 33, 17 }, .seed = 1 };
    size_t count = noise_count(&desc);
    float *first = malloc(count * sizeof *first), *second = malloc(count * sizeof *second);
    noise_generate(&desc, first);
    desc.seed = 2;
    noise_generate(&desc, second);
    size_t same = 0;
    for (size_t i = 0; i < count; i++)
        same += first[i] == second[i];
    assert_true(same < count / 100);
    free(first);
    free(second);
}

static void noise_count_applies_defaults(void **state)
{
    noise_desc shape_3d = { .size = { 7, 3, 5 } };
    assert_int_equal(noise_count(&shape_3d), 7 * 3 * 5);
    noise_desc explicit_2d = { .dims = 2, .size = { 7, 0, 5 } };
    assert_int_equal(noise_count(&explicit_2d), 7);
    noise_desc empty = { 0 };
    assert_int_equal(noise_count(&empty), 1);
}

static void noise_fills_every_1d_size_from_1_to_70(void **state)
{
    for (int size = 1; size <= 70; size++)
        for (int wrap = 0; wrap <= 1; wrap++) {
            noise_desc desc = { .size = { size }, .wrap = { wrap }, .seed = (uint64_t)size };
            assert_fills_exactly(&desc);
        }
}

static void noise_fills_odd_shapes_in_2d_3d_and_4d(void **state)
{
    static const int shapes[][NOISE_MAX_DIMS] = {
        { 5, 4 },       { 4, 5 },    { 1, 7 },    { 7, 1 },       { 2, 2 },    { 70, 3 },
        { 7, 3, 5 },    { 4, 4, 4 }, { 9, 1, 2 }, { 1, 1, 1 },    { 3, 3, 3, 3 }, { 2, 5, 1, 3 },
        { 6, 6, 6, 6 }, { 17, 2, 3, 2 },
    };
    for (size_t s = 0; s < sizeof shapes / sizeof shapes[0]; s++)
        for (unsigned wrap_mask = 0; wrap_mask < 1u << NOISE_MAX_DIMS; wrap_mask++) {
            noise_desc desc = { .seed = s * 31 + wrap_mask };
            memcpy(desc.size, shapes[s], sizeof desc.size);
            for (int axis = 0; axis < NOISE_MAX_DIMS; axis++)
                desc.wrap[axis] = wrap_mask >> axis & 1;
            assert_fills_exactly(&desc);
        }
}

/* noise_generate's walk against the general N-D refinement, in 1 to 4
   dimensions: every shape, wrap setting, seed and weighting must give the
   same floats, bit for bit (memcmp, not a tolerance). */
static void noise_fast_walk_matches_the_general_one_bit_for_bit(void **state)
{
    static const int shapes[][NOISE_MAX_DIMS] = {
        { 1 },         { 2 },        { 3 },        { 16 },        { 17 },       { 70 },      { 257 },
        { 3, 4, 5, 2 }, { 2, 2, 2, 2 }, { 5, 1, 3, 4 }, { 9, 3, 2, 5 },
        { 2, 2 },      { 5, 4 },     { 1, 7 },     { 7, 1 },      { 16, 16 },   { 17, 33 },  { 100, 3 },
        { 257, 65 },   { 1000, 3 },  { 64, 48 },   { 4, 4, 4 },   { 7, 3, 5 },  { 9, 1, 2 }, { 1, 1, 1 },
        { 16, 17, 5 }, { 33, 6, 12 }, { 64, 64, 8 }, { 1, 30, 30 },
    };
    for (size_t s = 0; s < sizeof shapes / sizeof shapes[0]; s++) {
        noise_desc desc = { .range = 0 };
        memcpy(desc.size, shapes[s], sizeof desc.size);
        size_t count = noise_count(&desc);
        /* Guards on both sides catch a write out of bounds. */
        float *guarded = malloc((count + 2 * GUARD_ELEMENTS) * sizeof *guarded);
        float *fast = guarded + GUARD_ELEMENTS, *general = malloc(count * sizeof *general);
        assert_non_null(guarded);
        assert_non_null(general);
        for (size_t i = 0; i < count + 2 * GUARD_ELEMENTS; i++)
            guarded[i] = NAN;
        for (unsigned wrap_mask = 0; wrap_mask < 16; wrap_mask++)
            for (int variant = 0; variant < 4; variant++) {
                for (int axis = 0; axis < NOISE_MAX_DIMS; axis++)
                    desc.wrap[axis] = wrap_mask >> axis & 1;
                desc.seed = (uint64_t)(s * 977 + wrap_mask * 13 + (unsigned)variant);
                desc.weights = variant & 1 ? NOISE_WEIGHTS_THESIS : NOISE_WEIGHTS_DISTANCE;
                desc.smoothing = variant & 2 ? 1.6f : 0.0f;
                desc.range = variant & 2 ? 3.5f : 0.0f;
                noise_generate(&desc, fast);
                noise_generate_nd(&desc, general);
                if (memcmp(fast, general, count * sizeof *fast) != 0)
                    fail_msg("shape %zu (%dx%dx%dx%d) wrap %u variant %d differs", s, shapes[s][0], shapes[s][1],
                             shapes[s][2], shapes[s][3], wrap_mask, variant);
            }
        for (size_t i = 0; i < GUARD_ELEMENTS; i++) {
            assert_true(isnan(guarded[i]));
            assert_true(isnan(fast[count + i]));
        }
        free(guarded);
        free(general);
    }
}

/* The same check on the grids the intro fills (the rock texture's wrapping
   64^3, the stone's 32^3, the flag's 128x64, a 1024^2 heightmap, a bush's
   joints) and on shapes whose axes of one element sit between longer ones
   or whose dims is set below the count of sizes given. */
static void noise_fast_walk_matches_the_general_one_on_the_intros_grids(void **state)
{
    static const noise_desc descs[] = {
        { .size = { 64, 64, 64 }, .wrap = { true, true, true }, .smoothing = 1.7f, .seed = 11 },
        { .dims = 3, .size = { 32, 32, 32 }, .seed = 12 },
        { .size = { 128, 64 }, .wrap = { true, false }, .seed = 13 },
        { .dims = 2, .size = { 1024, 1024 }, .smoothing = 2.4f, .seed = 14 },
        { .dims = 2, .size = { 513, 513 }, .smoothing = 1.4f, .range = 6.0f, .seed = 15 },
        { .dims = 1, .size = { 24 }, .seed = 16 },
        { .size = { 33, 1, 17 }, .wrap = { true, false, true }, .seed = 17 },
        { .size = { 1, 65, 1, 9 }, .wrap = { false, true, false, true }, .seed = 18 },
        { .dims = 2, .size = { 40, 24, 7 }, .seed = 19 },
        { .size = { 2, 1025 }, .wrap = { true, true }, .seed = 20 },
    };
    for (size_t d = 0; d < sizeof descs / sizeof descs[0]; d++) {
        size_t count = noise_count(&descs[d]);
        float *fast = malloc(count * sizeof *fast), *general = malloc(count * sizeof *general);
        assert_non_null(fast);
        assert_non_null(general);
        noise_generate(&descs[d], fast);
        noise_generate_nd(&descs[d], general);
        if (memcmp(fast, general, count * sizeof *fast) != 0)
            fail_msg("grid %zu (%dx%dx%dx%d) differs", d, descs[d].size[0], descs[d].size[1], descs[d].size[2],
                     descs[d].size[3]);
        free(fast);
        free(general);
    }
}

/* Mean |difference| across the x edge (last column to first) divided by
   the mean |difference| between x neighbours inside, over many seeds. */
static double edge_to_inner_ratio(int width, int height, bool wrap)
{
    noise_desc desc = { .size = { width, height }, .wrap = { wrap, wrap } };
    size_t count = noise_count(&desc);
    float *values = malloc(count * sizeof *values);
    double edge = 0, inner = 0;
    long edge_pairs = 0, inner_pairs = 0;
    for (int seed = 0; seed < STATISTICS_SEEDS; seed++) {
        desc.seed = (uint64_t)seed;
        noise_generate(&desc, values);
        for (int y = 0; y < height; y++) {
            const float *row = values + (size_t)y * width;
            edge += fabsf(row[width - 1] - row[0]);
            edge_pairs++;
            for (int x = 0; x + 1 < width; x++) {
                inner += fabsf(row[x + 1] - row[x]);
                inner_pairs++;
            }
        }
    }
    free(values);
    return (edge / edge_pairs) / (inner / inner_pairs);
}

static void noise_tiles_seamlessly(void **state)
{
    /* Wrapped, the step from the last element to the first is an ordinary
       neighbour step; unwrapped, the two ends are unrelated values. */
    double wrapped_1d = edge_to_inner_ratio(64, 1, true);
    double wrapped_2d = edge_to_inner_ratio(32, 32, true);
    double wrapped_odd = edge_to_inner_ratio(24, 9, true);
    double open_1d = edge_to_inner_ratio(64, 1, false);
    double open_2d = edge_to_inner_ratio(32, 32, false);
    print_message("edge/inner step ratio: wrapped 1-D %.2f 2-D %.2f 24x9 %.2f, open 1-D %.2f 2-D %.2f\n",
                  wrapped_1d, wrapped_2d, wrapped_odd, open_1d, open_2d);
    assert_true(wrapped_1d > 0.8 && wrapped_1d < 1.25);
    assert_true(wrapped_2d > 0.8 && wrapped_2d < 1.25);
    assert_true(wrapped_odd > 0.6 && wrapped_odd < 1.6);
    assert_true(open_1d > 3.0);
    assert_true(open_2d > 3.0);
}

/* Mean neighbour step of the field normalised to [0, 1], over many seeds. */
static double roughness(float smoothing)
{
    noise_desc desc = { .size = { 65, 65 }, .smoothing = smoothing };
    size_t count = noise_count(&desc);
    float *values = malloc(count * sizeof *values);
    double steps = 0;
    for (int seed = 0; seed < STATISTICS_SEEDS / 4; seed++) {
        desc.seed = (uint64_t)seed;
        noise_generate(&desc, values);
        noise_normalize(values, count, 0.0f, 1.0f);
        for (int y = 0; y < 65; y++)
            for (int x = 0; x + 1 < 65; x++)
                steps += fabsf(values[y * 65 + x + 1] - values[y * 65 + x]);
    }
    free(values);
    return steps / (STATISTICS_SEEDS / 4);
}

static void noise_larger_smoothing_is_smoother(void **state)
{
    double rocky = roughness(1.2f), medium = roughness(2.0f), rolling = roughness(3.5f);
    print_message("mean step sum: smoothing 1.2 %.1f, 2.0 %.1f, 3.5 %.1f\n", rocky, medium, rolling);
    assert_true(rocky > 1.5 * medium);
    assert_true(medium > 1.5 * rolling);
}

static void noise_range_scales_the_values(void **state)
{
    noise_desc narrow = { .size = { 40, 40 }, .range = 0.5f, .seed = 3 };
    noise_desc wide = narrow;
    wide.range = 8.0f;
    size_t count = noise_count(&narrow);
    float *a = malloc(count * sizeof *a), *b = malloc(count * sizeof *b);
    noise_generate(&narrow, a);
    noise_generate(&wide, b);
    for (size_t i = 0; i < count; i++)
        assert_float_equal(b[i], a[i] * 16.0f, 1e-4f * (1.0f + fabsf(b[i])));
    free(a);
    free(b);
}

/* Mean step between the last two elements over the mean step inside. */
static double last_step_to_inner_ratio(int size)
{
    noise_desc desc = { .size = { size } };
    float *values = malloc((size_t)size * sizeof *values);
    double last = 0, inner = 0;
    for (int seed = 0; seed < STATISTICS_SEEDS; seed++) {
        desc.seed = (uint64_t)seed;
        noise_generate(&desc, values);
        last += fabsf(values[size - 1] - values[size - 2]);
        for (int i = 0; i + 2 < size; i++)
            inner += fabsf(values[i + 1] - values[i]);
    }
    free(values);
    return (last / STATISTICS_SEEDS) / (inner / STATISTICS_SEEDS / (size - 2));
}

static void noise_has_no_cliff_beside_an_uneven_split(void **state)
{
    /* Length 34 splits at 32, one step from the end at 33. That point's
       offset must be sized for its one-step neighbour, not for the 32-step
       half, or the array ends in a cliff. */
    double uneven = last_step_to_inner_ratio(34), even = last_step_to_inner_ratio(33);
    print_message("last step / inner step: length 34 %.2f, length 33 %.2f\n", uneven, even);
    assert_true(uneven < 2.0);
    assert_true(even < 2.0);
}

static void noise_normalize_hits_the_range_exactly(void **state)
{
    static const float ranges[][2] = { { 0.0f, 1.0f }, { -1.0f, 1.0f }, { 0.1f, 0.7f }, { 3.3f, 1000.1f } };
    noise_desc desc = { .size = { 50, 30 }, .range = 7.0f };
    size_t count = noise_count(&desc);
    float *values = malloc(count * sizeof *values);
    for (size_t r = 0; r < sizeof ranges / sizeof ranges[0]; r++)
        for (uint64_t seed = 0; seed < 20; seed++) {
            float lo = ranges[r][0], hi = ranges[r][1];
            desc.seed = seed;
            noise_generate(&desc, values);
            noise_normalize(values, count, lo, hi);
            float min = values[0], max = values[0];
            for (size_t i = 0; i < count; i++) {
                min = values[i] < min ? values[i] : min;
                max = values[i] > max ? values[i] : max;
            }
            assert_true(min == lo);
            assert_true(max == hi);
        }
    free(values);
}

static void noise_normalize_maps_a_constant_array_to_lo(void **state)
{
    float values[5] = { 2.5f, 2.5f, 2.5f, 2.5f, 2.5f };
    noise_normalize(values, 5, -1.0f, 1.0f);
    for (int i = 0; i < 5; i++)
        assert_true(values[i] == -1.0f);
}

static void noise_method1_orders_nine_elements(void **state)
{
    /* Thesis figs. 3.3-3.7: both ends, the middle P4, the middles P2 and
       P6 of the halves, then the four remaining middles. */
    static const size_t expected[] = { 0, 8, 4, 2, 6, 1, 3, 5, 7 };
    noise_desc desc = { .size = { 9 }, .seed = 4 };
    float values[9];
    trace_log log = { 0 };
    noise_generate_traced(&desc, values, record, &log);
    assert_int_equal(log.count, 9);
    assert_order_starts_with(&log, expected, 9);
    /* "the mean of the end elements" */
    assert_float_equal(mean_recorded_for(&log, 4), (values[0] + values[8]) / 2, MEAN_TOLERANCE);
    assert_float_equal(mean_recorded_for(&log, 2), (values[0] + values[4]) / 2, MEAN_TOLERANCE);
}

static void noise_method2_splits_sixteen_at_powers_of_two(void **state)
{
    /* Thesis figs. 3.8-3.11: 0 and 15, then 8 (the largest power of two
       below the length), 12 (8 + 4) in the part 8-15, 14 (12 + 2) in the
       part 12-15; the parts 0-8, 8-12, 12-14 are 2^n+1 arrays (method 1). */
    static const size_t expected[] = { 0, 15, 8, 4, 12, 2, 6, 10, 14, 1, 3, 5, 7, 9, 11, 13 };
    noise_desc desc = { .size = { 16 }, .seed = 9 };
    float v[16];
    trace_log log = { 0 };
    noise_generate_traced(&desc, v, record, &log);
    assert_int_equal(log.count, 16);
    assert_order_starts_with(&log, expected, 16);
    /* Distance weights: P8 is 8 from P0 and 7 from P15, so P15 weighs 8/15.
       The thesis' own 7/16 and 9/16 are NOISE_WEIGHTS_THESIS, tested
       below. */
    assert_float_equal(mean_recorded_for(&log, 8), (7 * v[0] + 8 * v[15]) / 15, MEAN_TOLERANCE);
    assert_float_equal(mean_recorded_for(&log, 12), (3 * v[8] + 4 * v[15]) / 7, MEAN_TOLERANCE);
    assert_float_equal(mean_recorded_for(&log, 14), (1 * v[12] + 2 * v[15]) / 3, MEAN_TOLERANCE);
}

static void noise_thesis_weights_give_the_worked_sixteen(void **state)
{
    /* Thesis 3.3, in its own numbers: P8 = 7/16 P0 + 9/16 P15 ("the
       length of B over the length of the array" and "of A"), then
       P12 = 3/8 P8 + 5/8 P15; the 2^n+1 part 0-8 takes plain means. */
    noise_desc desc = { .size = { 16 }, .seed = 9, .weights = NOISE_WEIGHTS_THESIS };
    float v[16];
    trace_log log = { 0 };
    noise_generate_traced(&desc, v, record, &log);
    assert_int_equal(log.count, 16);
    assert_float_equal(mean_recorded_for(&log, 8), 7.0f / 16 * v[0] + 9.0f / 16 * v[15], MEAN_TOLERANCE);
    assert_float_equal(mean_recorded_for(&log, 12), 3.0f / 8 * v[8] + 5.0f / 8 * v[15], MEAN_TOLERANCE);
    assert_float_equal(mean_recorded_for(&log, 4), (v[0] + v[8]) / 2, MEAN_TOLERANCE);
    /* The two weightings really differ on the uneven split. */
    noise_desc distance = desc;
    distance.weights = NOISE_WEIGHTS_DISTANCE;
    float w[16];
    noise_generate(&distance, w);
    assert_true(v[8] != w[8]);
}

static void noise_without_offsets_is_the_straight_line_between_the_ends(void **state)
{
    /* Each point is a distance-weighted mean of two points on one line, so
       with the offsets smoothed away every length gives a straight line. */
    for (int size = 2; size <= 70; size++) {
        noise_desc desc = { .size = { size }, .smoothing = 1e30f, .seed = (uint64_t)size };
        float v[70];
        noise_generate(&desc, v);
        for (int i = 0; i < size; i++) {
            float line = v[0] + (v[size - 1] - v[0]) * (float)i / (float)(size - 1);
            assert_float_equal(v[i], line, 1e-5f);
        }
    }
}

static void noise_method4_orders_a_5x4_wrapping_grid(void **state)
{
    /* Thesis figs. 3.14-3.18: P0, the middle of the first row, the middle
       of the first column, the centre from those four neighbours; then the
       same for the four sub-blocks A B C D: first rows and columns of all
       of them, then their centres. The thesis draws the row middle at x=3;
       by its own rule (the largest power of two below the length, here 5
       intervals when wrapping) it is x=4, which is what SPEC asks for. So:
       P4 and P10, centre P14; blocks A=[0,4]x[0,2] B=[4,5]x[0,2]
       C=[0,4]x[2,4] D=[4,5]x[2,4] (B and D are one wide in x). */
    static const size_t expected[] = {
        0, 4, 10, 14,                   /* whole grid */
        2, 5, 9, 12, 15, 19,            /* A: row, column; B: column; C: row, column; D: column */
        7, 17,                          /* centres of A and C */
        1, 3, 6, 8, 11, 13, 16, 18,     /* last row middles, x fastest */
    };
    noise_desc desc = { .size = { 5, 4 }, .wrap = { true, true }, .seed = 5 };
    float v[20];
    trace_log log = { 0 };
    noise_generate_traced(&desc, v, record, &log);
    assert_int_equal(log.count, 20);
    assert_order_starts_with(&log, expected, 20);
    /* The centre's neighbours are P10 twice (4 left, 1 right via the wrap)
       and P4 twice (2 up, 2 down), weighted by inverse distance. */
    float weight_p10 = 1.0f / 4 + 1.0f / 1, weight_p4 = 1.0f / 2 + 1.0f / 2;
    assert_float_equal(mean_recorded_for(&log, 14),
                       (weight_p10 * v[10] + weight_p4 * v[4]) / (weight_p10 + weight_p4), MEAN_TOLERANCE);
}

static void noise_method4_orders_a_4x4x4_wrapping_cube(void **state)
{
    /* Thesis figs. 3.19-3.22: P0; the axis middles P2 P8 P32; the face
       centres P10 (xy) P34 (xz) P40 (yz); the cube centre P42, the plain
       mean of its six neighbours P10 P34 P40 (each twice, by wrapping). */
    static const size_t expected[] = { 0, 2, 8, 32, 10, 34, 40, 42 };
    noise_desc desc = { .size = { 4, 4, 4 }, .wrap = { true, true, true }, .seed = 6 };
    float v[64];
    trace_log log = { 0 };
    noise_generate_traced(&desc, v, record, &log);
    assert_int_equal(log.count, 64);
    assert_order_starts_with(&log, expected, 8);
    assert_float_equal(mean_recorded_for(&log, 42), (v[10] + v[34] + v[40]) / 3, MEAN_TOLERANCE);
    assert_float_equal(mean_recorded_for(&log, 10), (v[2] + v[8]) / 2, MEAN_TOLERANCE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(noise_is_deterministic_per_seed),
        cmocka_unit_test(noise_differs_between_seeds),
        cmocka_unit_test(noise_count_applies_defaults),
        cmocka_unit_test(noise_fills_every_1d_size_from_1_to_70),
        cmocka_unit_test(noise_fills_odd_shapes_in_2d_3d_and_4d),
        cmocka_unit_test(noise_fast_walk_matches_the_general_one_bit_for_bit),
        cmocka_unit_test(noise_fast_walk_matches_the_general_one_on_the_intros_grids),
        cmocka_unit_test(noise_tiles_seamlessly),
        cmocka_unit_test(noise_larger_smoothing_is_smoother),
        cmocka_unit_test(noise_range_scales_the_values),
        cmocka_unit_test(noise_has_no_cliff_beside_an_uneven_split),
        cmocka_unit_test(noise_normalize_hits_the_range_exactly),
        cmocka_unit_test(noise_normalize_maps_a_constant_array_to_lo),
        cmocka_unit_test(noise_method1_orders_nine_elements),
        cmocka_unit_test(noise_method2_splits_sixteen_at_powers_of_two),
        cmocka_unit_test(noise_thesis_weights_give_the_worked_sixteen),
        cmocka_unit_test(noise_without_offsets_is_the_straight_line_between_the_ends),
        cmocka_unit_test(noise_method4_orders_a_5x4_wrapping_grid),
        cmocka_unit_test(noise_method4_orders_a_4x4x4_wrapping_cube),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
