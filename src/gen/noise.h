/* noise.h — N-dimensional midpoint-displacement noise (prefix noise_).

   What it does
     Fills a caller-owned float array of 1 to NOISE_MAX_DIMS dimensions,
     any size per axis, with fractal noise: the thesis' "method 4" in its
     general form (SPEC 3.2). The first element (and, on axes that do not
     wrap, the far ends) gets a random value; then every block is refined
     in a fixed order: the midpoints of its edges, then of its 2-D faces,
     then of its 3-D cells, ... Each new point is the weighted mean of its
     2k already-set neighbours (k = the number of axes it lies midway on)
     plus a random offset; then the block splits into 2^N sub-blocks and
     the pass repeats until every block is one element wide.

     - Any size (method 2): an axis of length L is split at the largest
       power of two below L, not at its middle, so the left part keeps the
       regular 2^n+1 structure. A 16-element array splits 0-8-15, then
       8-12-15, then 12-14-15.
     - Weights: neighbours count inversely to their distance. Along one
       axis that is linear interpolation between the two ends (element 8
       of 16 = 7/15 of element 0 + 8/15 of element 15; a 2^n+1 midpoint is
       the plain mean, as in method 1). Across axes, closer pairs count
       more; in a cube all pairs are equally far, so it is the plain mean
       of the 2k neighbours, as in the thesis. The thesis' own method-2
       weights (7/16 and 9/16 for 16 elements) are NOISE_WEIGHTS_THESIS.
     - Seamless tiling (method 3), per axis: the last element's right
       neighbour is element 0 of the next copy, so an axis of length L is
       refined over L intervals instead of L-1 and the array tiles.
     - Roughness: the offset of a point is uniform in [-a, a), where a is
       `range / smoothing` for the widest first split and is divided by
       `smoothing` again for every halving of the distance to the point's
       nearest set neighbour. For 2^n(+1) lengths that is exactly "divide
       by smoothing at every level"; for other lengths it keeps a point
       squeezed next to an existing one from getting a coarse, cliff-making
       offset.

   How to use
     noise_desc desc = { .size = { 256, 256 }, .wrap = { true, true },
                         .smoothing = 2.0f, .seed = 7 };
     float *height = caller_buffer;             // noise_count(&desc) floats
     noise_generate(&desc, height);             // row-major, x fastest
     noise_normalize(height, noise_count(&desc), 0.0f, 1.0f);

     Element (x, y, z) is at x + size[0] * (y + size[1] * z). The function
     needs no scratch memory and never allocates.

   Desc fields (zero means the default)
     dims       1..NOISE_MAX_DIMS; 0: the number of leading non-zero sizes
     size[a]    elements along axis a; 0: 1
     wrap[a]    tile seamlessly along axis a
     range      first values are uniform in [-range, range); 0: 1
     smoothing  amplitude divisor per octave; 0: 2. Typical 1.6 (rocky)
                to 3 (rolling hills); 1 keeps every octave equally strong.
     seed       any value; the same desc always gives the same array
     weights    NOISE_WEIGHTS_DISTANCE (0) or NOISE_WEIGHTS_THESIS

   Typical values
     64x64x64 wrapping for the 3-D rock/snow texture, 256x256 or larger
     for heightmaps, 1-D arrays of a few dozen for bush joints. */
#ifndef MM_GEN_NOISE_H
#define MM_GEN_NOISE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define NOISE_MAX_DIMS 4

/* How a split point averages the ends of its interval. */
typedef enum noise_weights {
    /* Inverse distance: exact linear interpolation, so a 2^n+1 midpoint is
       the plain mean (method 1) and any length without offsets is a
       straight line. The intro uses these. */
    NOISE_WEIGHTS_DISTANCE = 0,
    /* The thesis' method 2 as written: for an interval of N elements split
       at M, the left end weighs (right - M) / N and the right end
       (M - left + 1) / N (16 elements: 7/16 and 9/16); a 2^n+1 interval
       takes the plain mean as in method 1. Kept for the worked examples;
       it leans towards the right end by half an element. */
    NOISE_WEIGHTS_THESIS,
} noise_weights;

typedef struct noise_desc {
    int dims;
    int size[NOISE_MAX_DIMS];
    bool wrap[NOISE_MAX_DIMS];
    float range;
    float smoothing;
    uint64_t seed;
    noise_weights weights;
} noise_desc;

/* Number of floats noise_generate writes for desc. */
size_t noise_count(const noise_desc *desc);

/* Writes noise_count(desc) floats to out. */
void noise_generate(const noise_desc *desc, float *out);

/* Maps values linearly so that their minimum becomes exactly lo and their
   maximum exactly hi. A constant array becomes all lo. */
void noise_normalize(float *values, size_t count, float lo, float hi);

/* Called once per element in the order the elements are set, with the
   weighted mean of the neighbours the value was built from (0 for the
   random corners). For tests and inspection. */
typedef void (*noise_trace_fn)(void *user, size_t index, float neighbour_mean);

#if MM_DEV
/* The general N-dimensional refinement walked block by block, as the
   manual tells it: noise_generate's faster walk gives the same output,
   bit for bit, for every number of axes. Dev build only: for tests and
   the benchmark. */
void noise_generate_nd(const noise_desc *desc, float *out);

/* noise_generate that also reports every element it sets. Dev build only. */
void noise_generate_traced(const noise_desc *desc, float *out, noise_trace_fn trace, void *user);
#endif

#endif
