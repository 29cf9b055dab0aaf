/* windows_maths_check.c — a Windows console program the maths test builds
 * with mingw: src/sys/win32/maths_win32.c compiled under other names
 * (mm_sin for sin, ...) beside mingwex's own functions, both called on the
 * same inputs, every result compared bit for bit (any NaN equals any NaN:
 * the intro never looks inside one). sqrt is the exception: mingwex's
 * rounds twice (to the x87 unit's 64 bits, then to 53) and misses by an ulp
 * on about one input in 8,000, where SSE2's sqrtsd, which the compiler
 * inlines everywhere else, and glibc's sqrt round once, correctly; so each
 * sqrt result is checked against the exact square root in integers.
 * Prints a line per function and exits 0 only if no result is wrong. The
 * inputs come from a fixed-seed xorshift: every run checks the same ones. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* The release's functions, renamed at their compilation. */
float mm_sqrtf(float x);
double mm_sqrt(double x);
double mm_floor(double x);
float mm_floorf(float x);
float mm_ceilf(float x);
double mm_sin(double x);
double mm_cos(double x);
void mm_sincosf(float x, float *sine, float *cosine);
double mm_exp(double x);
/* mingwex has it; math.h declares it only for GNU C. */
void sincosf(float x, float *sine, float *cosine);

#define INPUTS_PER_KIND (1 << 20)

static uint64_t state = 0x9e3779b97f4a7c15ull;

static uint64_t next_bits(void)
{
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
}

static double bits_to_double(uint64_t bits)
{
    double x;
    memcpy(&x, &bits, sizeof x);
    return x;
}

static float bits_to_float(uint32_t bits)
{
    float x;
    memcpy(&x, &bits, sizeof x);
    return x;
}

static int same_double(double a, double b)
{
    return (isnan(a) && isnan(b)) || memcmp(&a, &b, sizeof a) == 0;
}

static int same_float(float a, float b)
{
    return (isnan(a) && isnan(b)) || memcmp(&a, &b, sizeof a) == 0;
}

/* Whether r is x's square root rounded to nearest: for positive finite x,
 * r's two neighbouring midpoints squared (exact in 128-bit integers, with
 * x scaled by the same power of two) lie on either side of x (a root is
 * never a midpoint). Below a
 * power of two the lower neighbour is half an ulp nearer. */
static int is_rounded_sqrt(double r, double x)
{
    if (!(x > 0) || isinf(x))
        return same_double(r, x < 0 ? NAN : x);
    if (!(r > 0) || isinf(r))
        return 0;
    uint64_t xb, rb;
    memcpy(&xb, &x, 8);
    memcpy(&rb, &r, 8);
    int x_exp = (int)(xb >> 52), r_exp = (int)(rb >> 52);
    uint64_t x_man = (xb & ((1ull << 52) - 1)) | (x_exp ? 1ull << 52 : 0);
    uint64_t r_man = (rb & ((1ull << 52) - 1)) | (1ull << 52); /* r is normal */
    x_exp = (x_exp ? x_exp : 1) - 1075;
    while (x_man < 1ull << 52) { /* a subnormal x, normalised */
        x_man <<= 1;
        x_exp--;
    }
    r_exp -= 1075;
    /* Midpoints (4 r_man -+ 2 or 1) 2^(r_exp - 2), squared: 2^(2 r_exp - 4). */
    int shift = x_exp - (2 * r_exp - 4);
    if (shift < 0 || shift > 126 - 53)
        return 0;
    unsigned __int128 scaled_x = (unsigned __int128)x_man << shift;
    unsigned __int128 below = 4 * (unsigned __int128)r_man - (r_man == 1ull << 52 ? 1 : 2);
    unsigned __int128 above = 4 * (unsigned __int128)r_man + 2;
    return below * below < scaled_x && scaled_x < above * above;
}

/* Inputs of one kind: k-th of a sweep. Doubles: any bit pattern (every
 * magnitude, NaNs and infinities), a uniform spread over [-range, range],
 * and values a whole number and a hair off it. */
enum { ANY_BITS, SPREAD, NEAR_WHOLE, KINDS };

static double double_input(int kind, double range)
{
    uint64_t bits = next_bits();
    double unit = (double)(bits >> 11) * 0x1p-53 * 2.0 - 1.0; /* [-1, 1) */
    switch (kind) {
    case ANY_BITS:
        return bits_to_double(bits);
    case SPREAD:
        return unit * range;
    default:
        return nextafter(floor(unit * range), (bits & 1) ? INFINITY : -INFINITY);
    }
}

static float float_input(int kind, float range)
{
    uint64_t bits = next_bits();
    float unit = (float)(bits >> 40) * 0x1p-24f * 2.0f - 1.0f;
    switch (kind) {
    case ANY_BITS:
        return bits_to_float((uint32_t)bits);
    case SPREAD:
        return unit * range;
    default:
        return nextafterf(floorf(unit * range), (bits & 1) ? INFINITY : -INFINITY);
    }
}

static const double special_doubles[] = {0.0,    -0.0,      1.0,      -1.0,    0.5,     -0.5,    INFINITY,
                                         -INFINITY, NAN,    DBL_MAX, -DBL_MAX, 1e300, -1e300,  0x1p63,  -0x1p63,
                                         0x1p64, 0x1p52,    -0x1p52,  0x1p53,  709.78,  -745.13, 4.9e-324,
                                         -4.9e-324, 2.2250738585072014e-308, 3.141592653589793, 0x1.62e42fefa39efp9,
                                         -0x1.74910d52d3051p9, 0x1.62e42fefa39f0p9, -0x1.74910d52d3052p9};
static const float special_floats[] = {0.0f,     -0.0f,  1.0f,      -1.0f,   0.5f,     -0.5f, INFINITY, -INFINITY,
                                       NAN,      3e38f,  -3e38f,    8388608.0f, -8388608.0f, 8388607.5f, -8388607.5f,
                                       1e-45f,   -1e-45f, 1.17549435e-38f, 3.14159265f, 1e10f, -1e10f, 0x1p63f};

#define COUNT(a) (int)(sizeof(a) / sizeof(a)[0])

typedef struct {
    const char *name;
    long long inputs, differences;
} tally;

static void note(tally *t, int same, double x)
{
    t->inputs++;
    if (!same && t->differences++ < 3)
        printf("maths: %s differs at %a\n", t->name, x);
}

static long long report(const tally *t)
{
    printf("maths: %-8s %lld inputs, %lld wrong\n", t->name, t->inputs, t->differences);
    return t->differences;
}

/* check_doubles and check_floats: one function over the specials and
 * every kind of input; ok says whether its result at x is right. */
#define CHECK_OVER(type)                                                              \
    static long long check_##type##s(const char *name, int (*ok)(type), type range) \
    {                                                                                 \
        tally t = {name, 0, 0};                                                       \
        for (int i = 0; i < COUNT(special_##type##s); i++)                            \
            note(&t, ok(special_##type##s[i]), special_##type##s[i]);                 \
        for (int kind = 0; kind < KINDS; kind++)                                      \
            for (int i = 0; i < INPUTS_PER_KIND; i++) {                               \
                type x = type##_input(kind, range);                                   \
                note(&t, ok(x), x);                                                   \
            }                                                                         \
        return report(&t);                                                            \
    }
CHECK_OVER(double)
CHECK_OVER(float)

/* The release's function gives mingwex's result. */
#define SAME_AS_MINGWEX(fn, type) \
    static int fn##_ok(type x) { return same_##type(mm_##fn(x), fn(x)); }
SAME_AS_MINGWEX(sqrtf, float)
SAME_AS_MINGWEX(floor, double)
SAME_AS_MINGWEX(floorf, float)
SAME_AS_MINGWEX(ceilf, float)
SAME_AS_MINGWEX(sin, double)
SAME_AS_MINGWEX(cos, double)
SAME_AS_MINGWEX(exp, double)

static int sincosf_ok(float x)
{
    float s0, c0, s1, c1;
    mm_sincosf(x, &s0, &c0);
    sincosf(x, &s1, &c1);
    return same_float(s0, s1) && same_float(c0, c1);
}

static int sqrt_ok(double x)
{
    return is_rounded_sqrt(mm_sqrt(x), x);
}

int main(void)
{
    long long wrong = check_doubles("sqrt", sqrt_ok, 1e6) + check_floats("sqrtf", sqrtf_ok, 1e6f) +
                      check_doubles("floor", floor_ok, 1e7) + check_floats("floorf", floorf_ok, 1e5f) +
                      check_floats("ceilf", ceilf_ok, 1e5f) +
                      /* The film's angles are small; the rest checks the reduction. */
                      check_doubles("sin", sin_ok, 100.0) + check_doubles("cos", cos_ok, 100.0) +
                      check_floats("sincosf", sincosf_ok, 100.0f) + check_doubles("exp", exp_ok, 750.0);
    printf("maths: %lld wrong\n", wrong);
    return wrong != 0;
}
