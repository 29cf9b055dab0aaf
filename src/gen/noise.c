/* N-dimensional midpoint-displacement noise: see noise.h for the manual.

   How the refinement is organised
     Along each axis the split points form a binary tree over [0, span]
     (span = length-1, or length when the axis wraps): an interval of
     width w >= 2 splits at lo + the largest power of two below w. At tree
     depth d every axis is cut into its depth-d intervals, and a block is
     one interval per axis. A non-wrapping axis also gets a zero-width
     interval at its far end, so the far faces of the array are refined by
     the same code as the near ones.

     At each depth, phase k sets, in every block, the points that lie
     midway on k of the block's splitting axes and on the block's low end
     on all others. Their 2k neighbours lie midway on k-1 axes, so they
     were set in phase k-1 of the same depth (by this block or by the
     block next to it) or, for k = 1, are block corners set earlier. No
     scratch memory is needed: a block's intervals are recomputed from the
     tree when the walk reaches it. */
#include "gen/noise.h"

#include "gen/random.h"

#define NOISE_DEFAULT_RANGE 1.0f
#define NOISE_DEFAULT_SMOOTHING 2.0f
/* Octaves of an int-sized axis: the length of the amplitude table. */
#define NOISE_MAX_OCTAVES 32

typedef struct noise_grid {
    int dims;
    int size[NOISE_MAX_DIMS];
    int span[NOISE_MAX_DIMS];           /* distance from the first point to the last, wrap point included */
    ptrdiff_t stride[NOISE_MAX_DIMS];
} noise_grid;

static void noise_resolve(const noise_desc *desc, noise_grid *grid)
{
    int dims = desc->dims;
    if (dims <= 0 || dims > NOISE_MAX_DIMS) {
        dims = 0;
        while (dims < NOISE_MAX_DIMS && desc->size[dims] > 0)
            dims++;
    }
    if (dims == 0)
        dims = 1;
    grid->dims = dims;
    ptrdiff_t stride = 1;
    for (int axis = 0; axis < dims; axis++) {
        int size = desc->size[axis] > 0 ? desc->size[axis] : 1;
        bool wrap = desc->wrap[axis];
        grid->size[axis] = size;
        grid->span[axis] = wrap ? size : size - 1;
        grid->stride[axis] = stride;
        stride *= size;
    }
}

size_t noise_count(const noise_desc *desc)
{
    noise_grid grid;
    noise_resolve(desc, &grid);
    size_t count = 1;
    for (int axis = 0; axis < grid.dims; axis++)
        count *= (size_t)grid.size[axis];
    return count;
}

/* The largest power of two strictly below width (width >= 2): smear the
   top bit of width-1 downwards, keep only that bit. */
static int noise_split(int width)
{
    unsigned bits = (unsigned)width - 1;
    bits |= bits >> 1;
    bits |= bits >> 2;
    bits |= bits >> 4;
    bits |= bits >> 8;
    bits |= bits >> 16;
    return (int)(bits - (bits >> 1));
}

/* floor(log2(distance)), distance >= 1. */
static int noise_octave(int distance)
{
    int octave = 0;
    while (distance >>= 1)
        octave++;
    return octave;
}

/* Width of the depth-`depth` intervals inside a power-of-two interval of
   width `width`: it halves per level down to 1. */
static int noise_dyadic_width(int width, int depth)
{
    int shrunk = depth < 31 ? width >> depth : 0;
    return shrunk > 1 ? shrunk : 1;
}

#if MM_DEV
/* High end of the depth-`depth` interval that starts at `low`. Only the
   uneven right-hand parts need walking: a power-of-two part halves
   regularly, so its intervals follow directly. */
static int noise_interval_end(int span, int low, int depth)
{
    if (low == span)
        return span; /* the zero-width interval at a non-wrapping far end */
    int lo = 0, hi = span;
    while (depth > 0 && hi - lo >= 2) {
        int width = hi - lo, split = noise_split(width);
        if (width == 2 * split)
            return low + noise_dyadic_width(width, depth);
        depth--;
        if (low < lo + split)
            return low + noise_dyadic_width(split, depth);
        lo += split;
    }
    return hi;
}
#endif

/* amplitude[j]: offset half-width for a point whose nearest set neighbour
   is 2^j .. 2^(j+1)-1 elements away. */
static void noise_amplitudes(const noise_grid *grid, float range, float smoothing, float *amplitude)
{
    int top_octave = 0;
    for (int axis = 0; axis < grid->dims; axis++)
        if (grid->span[axis] >= 2) {
            int octave = noise_octave(noise_split(grid->span[axis]));
            if (octave > top_octave)
                top_octave = octave;
        }
    amplitude[top_octave] = range / smoothing;
    for (int octave = top_octave; octave > 0; octave--)
        amplitude[octave - 1] = amplitude[octave] / smoothing;
}

/* How an interval of `width` >= 2 splits: where (below = its distance
   from the low end), the weights of its two ends, the octave of the
   point's offset. */
typedef struct noise_cut {
    int below;
    float weight_below, weight_above;
    int octave;
} noise_cut;

static noise_cut noise_cut_of(int width, noise_weights weights)
{
    noise_cut cut = {.below = noise_split(width)};
    int below = cut.below, above = width - below;
    if (weights == NOISE_WEIGHTS_THESIS && below != above) {
        /* Interval of width + 1 elements (see noise.h). */
        cut.weight_below = (float)above / (float)(width + 1);
        cut.weight_above = (float)(below + 1) / (float)(width + 1);
    } else if (weights == NOISE_WEIGHTS_THESIS) {
        cut.weight_below = cut.weight_above = 0.5f;
    } else {
        cut.weight_below = 1.0f / (float)below;
        cut.weight_above = 1.0f / (float)above;
    }
    cut.octave = noise_octave(below < above ? below : above);
    return cut;
}

static int noise_bit_count(unsigned bits)
{
    int count = 0;
    for (; bits; bits &= bits - 1)
        count++;
    return count;
}

/* The refinement as the manual above tells it, block by block: the
   reference the fast walk below is tested against, bit for bit, and the
   only one that reports each point (noise_generate_traced). Dev build
   only: the intro needs the fast walk alone. */
#if MM_DEV
static void noise_fill(const noise_desc *desc, float *out, noise_trace_fn trace, void *user)
{
    noise_grid grid;
    noise_resolve(desc, &grid);
    int dims = grid.dims;
    float range = desc->range > 0 ? desc->range : NOISE_DEFAULT_RANGE;
    float smoothing = desc->smoothing > 0 ? desc->smoothing : NOISE_DEFAULT_SMOOTHING;

    float amplitude[NOISE_MAX_OCTAVES];
    noise_amplitudes(&grid, range, smoothing, amplitude);

    rng_state rng;
    rng_seed(&rng, desc->seed);

    int lo[NOISE_MAX_DIMS], hi[NOISE_MAX_DIMS], mid[NOISE_MAX_DIMS], octave[NOISE_MAX_DIMS];
    float weight_below[NOISE_MAX_DIMS], weight_above[NOISE_MAX_DIMS];
    unsigned every_axis_set = (1u << dims) - 1;
    int first_phase = 0; /* phase 0, the random corners, runs once */
    for (int depth = 0;; depth++) {
        unsigned axes_split = 0;
        for (int phase = first_phase; phase <= dims; phase++) {
            for (int axis = 0; axis < dims; axis++) {
                lo[axis] = 0;
                hi[axis] = noise_interval_end(grid.span[axis], 0, depth);
            }
            for (;;) {
                unsigned splitting = 0;
                for (int axis = 0; axis < dims; axis++) {
                    int width = hi[axis] - lo[axis];
                    if (width < 2)
                        continue;
                    splitting |= 1u << axis;
                    noise_cut cut = noise_cut_of(width, desc->weights);
                    mid[axis] = lo[axis] + cut.below;
                    weight_below[axis] = cut.weight_below;
                    weight_above[axis] = cut.weight_above;
                    octave[axis] = cut.octave;
                }
                axes_split |= splitting;

                for (unsigned midway = 0; midway <= every_axis_set; midway++) {
                    if ((midway & ~splitting) || noise_bit_count(midway) != phase)
                        continue;
                    ptrdiff_t at = 0;
                    for (int axis = 0; axis < dims; axis++)
                        at += (midway >> axis & 1 ? mid[axis] : lo[axis]) * grid.stride[axis];
                    float mean = 0.0f, half_width = range;
                    if (midway) {
                        float sum = 0.0f, weight = 0.0f;
                        int nearest = NOISE_MAX_OCTAVES;
                        for (int axis = 0; axis < dims; axis++) {
                            if (!(midway >> axis & 1))
                                continue;
                            /* On a wrapping axis the high end may be the next copy's element 0. */
                            int high = hi[axis] == grid.size[axis] ? 0 : hi[axis];
                            ptrdiff_t stride = grid.stride[axis];
                            sum += out[at + (lo[axis] - mid[axis]) * stride] * weight_below[axis] +
                                   out[at + (high - mid[axis]) * stride] * weight_above[axis];
                            weight += weight_below[axis] + weight_above[axis];
                            if (octave[axis] < nearest)
                                nearest = octave[axis];
                        }
                        mean = sum / weight;
                        half_width = amplitude[nearest];
                    }
                    out[at] = mean + rng_float(&rng, -half_width, half_width);
                    if (trace)
                        trace(user, (size_t)at, mean);
                }

                /* Next block, axis 0 fastest; a zero-width interval steps past itself. */
                int axis = 0;
                for (; axis < dims; axis++) {
                    lo[axis] = hi[axis] > lo[axis] ? hi[axis] : lo[axis] + 1;
                    /* The last interval starts at size-1 either way: the far
                       end's zero-width one, or the wrapping one that ends
                       on the next copy. */
                    if (lo[axis] < grid.size[axis])
                        break;
                    lo[axis] = 0;
                    hi[axis] = noise_interval_end(grid.span[axis], 0, depth);
                }
                if (axis == dims)
                    break;
                hi[axis] = noise_interval_end(grid.span[axis], lo[axis], depth);
            }
        }
        if (!axes_split)
            break;
        first_phase = 1;
    }
}
#endif

/* ------------------------------------------------------------ the fast walk

   The same refinement in the same order, with the same float operations
   in the same order, so the arrays are bit for bit noise_fill's; only the
   bookkeeping is cheaper. At a depth an axis' intervals are a few runs of
   equal width (the regular power-of-two parts, then the uneven rest, then
   a non-wrapping axis' zero-width far end, or a wrapping axis' last
   interval, whose high end is the next copy's element 0), listed once per
   depth instead of walked per block, and how a run's intervals split is
   worked out once per run. Blocks are taken a row along axis 0 at a time:
   within a run of axis 0 a kind of point differs from block to block only
   by the run's width, so where it is, its neighbours and its weights are
   worked out once per row and run (noise_plan) and the inner loop is a
   plain walk along the row. That is what makes 2-D and 3-D grids fast:
   copies of the walk specialised per number of axes (one body inlined with
   a constant axis count) ran only 1 % (3-D) to 10 % (2-D) fewer
   instructions, for +657 packed bytes. So the intro runs this one walk for
   every number of axes; the release has no copy of noise_fill. */

/* Runs of an axis at one depth: one per level of the uneven spine, the
   rest, and the far end or the wrapping last interval. */
#define NOISE_MAX_RUNS (NOISE_MAX_OCTAVES + 3)

typedef struct noise_run {
    int lo, count, width;  /* count intervals of `width` from lo; width 0: the far end */
    bool splits;
    noise_cut cut;
    int above;             /* from a split point to its high neighbour */
} noise_run;

/* The runs of an axis at `depth`, as noise_interval_end walks them. */
static int noise_runs(int span, int size, int depth, noise_weights weights, noise_run *runs)
{
    int count = 0, lo = 0, hi = span;
    bool dyadic = false;
    while (depth > 0 && hi - lo >= 2) {
        int width = hi - lo, split = noise_split(width);
        if (width == 2 * split) {
            int step = noise_dyadic_width(width, depth);
            runs[count++] = (noise_run){.lo = lo, .count = width / step, .width = step};
            dyadic = true;
            break;
        }
        depth--;
        int step = noise_dyadic_width(split, depth);
        runs[count++] = (noise_run){.lo = lo, .count = split / step, .width = step};
        lo += split;
    }
    if (!dyadic)
        runs[count++] = (noise_run){.lo = lo, .count = 1, .width = hi - lo};
    noise_run *last = &runs[count - 1];
    if (span < size && span > 0) {
        runs[count++] = (noise_run){.lo = span, .count = 1, .width = 0};
    } else if (span == size && last->count > 1) {
        /* A wrapping axis' last interval ends on the next copy's element
           0: a run of its own, so every other run's high ends are its
           intervals' own. */
        last->count--;
        runs[count++] = (noise_run){.lo = span - last->width, .count = 1, .width = last->width};
    }
    for (int i = 0; i < count; i++) {
        noise_run *run = &runs[i];
        run->splits = run->width >= 2;
        if (run->splits) {
            run->cut = noise_cut_of(run->width, weights);
            run->above = run->lo + run->width == size ? -run->lo - run->cut.below : run->width - run->cut.below;
        }
    }
    return count;
}

/* One kind of point of a row of blocks along axis 0: midway on the axes of
   `midway` and at the blocks' low end on the others (midway 0: a random
   corner). In the run's first block it is at `at`; the pairs of neighbours
   it averages, the sum of their weights and its offset's half-width are
   the same in every block of the run, in noise_fill's order of operations. */
typedef struct noise_plan {
    ptrdiff_t at;
    int pairs;
    ptrdiff_t below[NOISE_MAX_DIMS], above[NOISE_MAX_DIMS]; /* from the point */
    float weight_below[NOISE_MAX_DIMS], weight_above[NOISE_MAX_DIMS];
    float weight, half_width;
} noise_plan;

/* The plan of a kind of point in the block made of interval lo[axis] of
   run[axis] on every axis. */
static noise_plan noise_plan_of(unsigned midway, const int *lo, const noise_run *const *run, const ptrdiff_t *stride,
                                const float *amplitude)
{
    noise_plan plan = {0};
    int nearest = NOISE_MAX_OCTAVES;
    for (int axis = 0; axis < NOISE_MAX_DIMS; axis++) {
        plan.at += lo[axis] * stride[axis];
        if (!(midway >> axis & 1))
            continue;
        const noise_cut *cut = &run[axis]->cut;
        plan.at += cut->below * stride[axis];
        plan.below[plan.pairs] = -cut->below * stride[axis];
        plan.above[plan.pairs] = run[axis]->above * stride[axis];
        plan.weight_below[plan.pairs] = cut->weight_below;
        plan.weight_above[plan.pairs] = cut->weight_above;
        plan.pairs++;
        plan.weight += cut->weight_below + cut->weight_above;
        if (cut->octave < nearest)
            nearest = cut->octave;
    }
    plan.half_width = amplitude[nearest];
    /* A corner's mean is then 0 / 1, the 0 noise_fill gives it. */
    if (!midway)
        plan.weight = 1.0f;
    return plan;
}

/* Sets the plan's point `step` elements along the row, exactly as
   noise_fill does. */
static void noise_set_point(float *out, const noise_plan *plan, ptrdiff_t step, rng_state *rng)
{
    ptrdiff_t at = plan->at + step;
    float sum = 0.0f;
    for (int pair = 0; pair < plan->pairs; pair++)
        sum += out[at + plan->below[pair]] * plan->weight_below[pair] +
               out[at + plan->above[pair]] * plan->weight_above[pair];
    out[at] = sum / plan->weight + rng_float(rng, -plan->half_width, plan->half_width);
}

static void noise_walk(const noise_desc *desc, float *out)
{
    noise_grid grid;
    noise_resolve(desc, &grid);
    int dims = grid.dims;
    unsigned every_axis_set = (1u << dims) - 1;
    /* Axes past the last are one element long: they never split, so they
       add no point, and every loop below has a fixed length. */
    for (int axis = dims; axis < NOISE_MAX_DIMS; axis++) {
        grid.size[axis] = 1;
        grid.span[axis] = 0;
        grid.stride[axis] = grid.stride[axis - 1] * grid.size[axis - 1];
    }
    float range = desc->range > 0 ? desc->range : NOISE_DEFAULT_RANGE;
    float smoothing = desc->smoothing > 0 ? desc->smoothing : NOISE_DEFAULT_SMOOTHING;
    /* One past the octaves: a random corner's, the plain range. */
    float amplitude[NOISE_MAX_OCTAVES + 1];
    noise_amplitudes(&grid, range, smoothing, amplitude);
    amplitude[NOISE_MAX_OCTAVES] = range;
    rng_state rng;
    rng_seed(&rng, desc->seed);

    noise_run runs[NOISE_MAX_DIMS][NOISE_MAX_RUNS];
    int run_count[NOISE_MAX_DIMS];
    for (int depth = 0;; depth++) {
        bool any_split = false;
        for (int axis = 0; axis < NOISE_MAX_DIMS; axis++) {
            run_count[axis] = noise_runs(grid.span[axis], grid.size[axis], depth, desc->weights, runs[axis]);
            for (int r = 0; r < run_count[axis]; r++)
                any_split |= runs[axis][r].splits;
        }
        /* Phase 0, the random corners, once: at depth 0 every run is one
           interval, so the blocks' low ends are the run starts. */
        for (int phase = depth ? 1 : 0; phase <= dims; phase++) {
            /* Every block, axis 0 fastest: run r[axis], interval i[axis]
               of that run (every run has at least one), a row of blocks
               along axis 0 at a time (r[0] and i[0] stay 0). */
            int r[NOISE_MAX_DIMS] = {0}, i[NOISE_MAX_DIMS] = {0}, lo[NOISE_MAX_DIMS];
            const noise_run *run[NOISE_MAX_DIMS];
            for (;;) {
                unsigned splitting = 0;
                for (int axis = 1; axis < NOISE_MAX_DIMS; axis++) {
                    run[axis] = &runs[axis][r[axis]];
                    lo[axis] = run[axis]->lo + i[axis] * run[axis]->width;
                    splitting |= (unsigned)run[axis]->splits << axis;
                }
                for (int row = 0; row < run_count[0]; row++) {
                    run[0] = &runs[0][row];
                    lo[0] = run[0]->lo;
                    unsigned row_splitting = splitting | run[0]->splits;
                    /* The phase's kinds of point this row's blocks split
                       for, in noise_fill's order (ascending). */
                    noise_plan plans[1u << NOISE_MAX_DIMS];
                    int plan_count = 0;
                    for (unsigned midway = 0; midway <= every_axis_set; midway++)
                        if (noise_bit_count(midway) == phase && !(midway & ~row_splitting))
                            plans[plan_count++] = noise_plan_of(midway, lo, run, grid.stride, amplitude);
                    for (int block = 0; plan_count && block < run[0]->count; block++)
                        for (int plan = 0; plan < plan_count; plan++)
                            noise_set_point(out, &plans[plan], (ptrdiff_t)block * run[0]->width, &rng);
                }
                int axis = 1;
                for (; axis < NOISE_MAX_DIMS; axis++) {
                    if (++i[axis] < runs[axis][r[axis]].count)
                        break;
                    i[axis] = 0;
                    if (++r[axis] < run_count[axis])
                        break;
                    r[axis] = 0;
                }
                if (axis == NOISE_MAX_DIMS)
                    break;
            }
        }
        if (!any_split)
            break;
    }
}

void noise_generate(const noise_desc *desc, float *out)
{
    noise_walk(desc, out);
}

#if MM_DEV
void noise_generate_nd(const noise_desc *desc, float *out)
{
    noise_fill(desc, out, 0, 0);
}

void noise_generate_traced(const noise_desc *desc, float *out, noise_trace_fn trace, void *user)
{
    noise_fill(desc, out, trace, user);
}
#endif

void noise_normalize(float *values, size_t count, float lo, float hi)
{
    if (!count)
        return;
    float min = values[0], max = values[0];
    for (size_t i = 1; i < count; i++) {
        if (values[i] < min)
            min = values[i];
        if (values[i] > max)
            max = values[i];
    }
    float extent = max - min;
    for (size_t i = 0; i < count; i++) {
        /* t is exactly 0 at min and exactly 1 at max (x / x == 1), and the
           two-product form then yields exactly lo and hi. */
        float t = extent > 0 ? (values[i] - min) / extent : 0.0f;
        values[i] = lo * (1.0f - t) + hi * t;
    }
}
