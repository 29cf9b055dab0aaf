/* PCG32 (XSH-RR): see random.h for the manual. */
#include "gen/random.h"

/* The 64-bit LCG multiplier from the PCG reference implementation. */
#define RNG_MULTIPLIER 6364136223846793005ULL
/* The stream the PCG reference demo uses ("seq 54"); keeping it lets the
   published test vectors check this code. */
#define RNG_STREAM 54u
/* A float mantissa holds 24 bits, so 24 random bits convert exactly. */
#define RNG_FLOAT_BITS 24
#define RNG_FLOAT_UNIT (1.0f / (float)(1u << RNG_FLOAT_BITS))

uint32_t rng_next_u32(rng_state *rng)
{
    uint64_t old = rng->state;
    rng->state = old * RNG_MULTIPLIER + rng->increment;
    /* Output permutation: xorshift the high bits down, then rotate by the
       top five bits, which hides the LCG's weak low bits. */
    uint32_t shifted = (uint32_t)(((old >> 18) ^ old) >> 27);
    unsigned rotation = (unsigned)(old >> 59);
    return (shifted >> rotation) | (shifted << ((0u - rotation) & 31u));
}

void rng_seed(rng_state *rng, uint64_t seed)
{
    /* The reference seeding: step once before and once after adding the
       seed, so nearby seeds do not start on nearby states. */
    rng->state = 0;
    rng->increment = ((uint64_t)RNG_STREAM << 1) | 1u;
    rng_next_u32(rng);
    rng->state += seed;
    rng_next_u32(rng);
}

float rng_float(rng_state *rng, float min, float max)
{
    float unit = (float)(rng_next_u32(rng) >> (32 - RNG_FLOAT_BITS)) * RNG_FLOAT_UNIT;
    float value = min + unit * (max - min);
    /* Rounding can land a value just below max on max itself; fold that
       one-ulp sliver back to min to keep the interval half-open. */
    return value < max ? value : min;
}
