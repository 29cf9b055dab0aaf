/* random.h — the intro's own pseudo-random number generator (prefix rng_).

   What it does
     PCG32 (O'Neill, "PCG: A Family of Simple Fast Space-Efficient
     Statistically Good Algorithms for Random Number Generation", 2014;
     the XSH-RR output function over a 64-bit LCG). Integer arithmetic
     only, so a seed gives the same sequence on every platform, compiler
     and optimisation level; the C library's rand() does not (the thesis
     dropped it for exactly that reason, SPEC 3.1).

   How to use
     rng_state rng;                       // caller-owned, 16 bytes
     rng_seed(&rng, 1234);                // always seed explicitly
     uint32_t bits = rng_next_u32(&rng);  // 32 uniform bits
     float x = rng_float(&rng, -1, 1);    // uniform in [-1, 1)

     The state is plain data: copy it to fork a sequence, store it to
     replay one. There is no global generator.

   Typical values
     Any 64-bit seed is fine, 0 included. One generator per generator
     call (noise_generate seeds its own from its description).

   Notes
     rng_float uses the top 24 bits of one draw, the precision of a float
     mantissa, so every value is an exact multiple of (max-min)/2^24 before
     rounding; no libm function is involved. It requires min < max. */
#ifndef MM_GEN_RANDOM_H
#define MM_GEN_RANDOM_H

#include <stdint.h>

typedef struct rng_state {
    uint64_t state;
    uint64_t increment; /* odd; selects one of the 2^63 PCG streams */
} rng_state;

/* Starts the sequence for seed. */
void rng_seed(rng_state *rng, uint64_t seed);

/* The next 32 uniformly distributed bits. */
uint32_t rng_next_u32(rng_state *rng);

/* A uniform float in [min, max); consumes one draw. */
float rng_float(rng_state *rng, float min, float max);

#endif
