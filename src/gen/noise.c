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

static int noise_bit_count(unsigned bits)
{
    int count = 0;
    for (; bits; bits &= bits - 1)
        count++;
    return count;
}

static void noise_fill(const noise_desc *desc, float *out, noise_trace_fn trace, void *user)
{
    noise_grid grid;
    noise_resolve(desc, &grid);
    int dims = grid.dims;
    float range = desc->range > 0 ? desc->range : NOISE_DEFAULT_RANGE;
    float smoothing = desc->smoothing > 0 ? desc->smoothing : NOISE_DEFAULT_SMOOTHING;

    /* amplitude[j]: offset half-width for a point whose nearest set
       neighbour is 2^j .. 2^(j+1)-1 elements away. */
    int top_octave = 0;
    for (int axis = 0; axis < dims; axis++)
        if (grid.span[axis] >= 2) {
            int octave = noise_octave(noise_split(grid.span[axis]));
            if (octave > top_octave)
                top_octave = octave;
        }
    float amplitude[NOISE_MAX_OCTAVES];
    amplitude[top_octave] = range / smoothing;
    for (int octave = top_octave; octave > 0; octave--)
        amplitude[octave - 1] = amplitude[octave] / smoothing;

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
                    mid[axis] = lo[axis] + noise_split(width);
                    int below = mid[axis] - lo[axis], above = hi[axis] - mid[axis];
                    if (desc->weights == NOISE_WEIGHTS_THESIS && below != above) {
                        /* Interval of width + 1 elements (see noise.h). */
                        weight_below[axis] = (float)above / (float)(width + 1);
                        weight_above[axis] = (float)(below + 1) / (float)(width + 1);
                    } else if (desc->weights == NOISE_WEIGHTS_THESIS) {
                        weight_below[axis] = weight_above[axis] = 0.5f;
                    } else {
                        weight_below[axis] = 1.0f / (float)below;
                        weight_above[axis] = 1.0f / (float)above;
                    }
                    octave[axis] = noise_octave(below < above ? below : above);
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

void noise_generate(const noise_desc *desc, float *out)
{
    noise_fill(desc, out, 0, 0);
}

#if MM_DEV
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
