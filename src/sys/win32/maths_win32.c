/* maths_win32.c — the release's own maths functions, where mingwex's
 * cost bytes the intro does not need (an x87 detour, unwind tables, an
 * error path through errno and _matherr). Each is meant to give mingwex's
 * result bit for bit: tests/windows_maths_test.c builds this file under
 * other names beside mingwex's and compares the two under Wine on millions
 * of inputs, the edge cases among them. The dev build keeps mingwex's. */
#include "config.h"

#if !MM_DEV
/* Every square root compiles to one instruction (-fno-math-errno), but
 * the link-time objects still name sqrtf and sqrt, so the linker pulls
 * mingwex's versions in, and their unwind tables (.pdata, which the PE
 * linker keeps whole) keep 624 bytes of code that nothing calls. These
 * one-instruction definitions answer the names instead. */
float sqrtf(float x)
{
    __asm__("sqrtss %1, %0" : "=x"(x) : "x"(x));
    return x;
}

double sqrt(double x)
{
    __asm__("sqrtsd %1, %0" : "=x"(x) : "x"(x));
    return x;
}

/* mingwex's floor and floorf go through the x87 unit (432 bytes with
 * their unwind tables; measured: raw exe -512, UPX's stream -257). Truncating to an integer and stepping down where
 * that rose above x is exact in SSE2 for every |x| below 2^52 (2^23); from
 * there on every value is whole, and x itself, NaN and -0 included, is the
 * answer, as it is for any whole x. */
double floor(double x)
{
    if (!(x > -4503599627370496.0 && x < 4503599627370496.0))
        return x;
    double whole = (double)(long long)x;
    return whole == x ? x : whole > x ? whole - 1.0 : whole;
}

float floorf(float x)
{
    if (!(x > -8388608.0f && x < 8388608.0f))
        return x;
    float whole = (float)(int)x;
    return whole == x ? x : whole > x ? whole - 1.0f : whole;
}

/* mingwex's ceilf is x87 too; the mirror image of floorf is exact, and
 * keeps -0 for x in (-1, 0]. */
float ceilf(float x)
{
    return -floorf(-x);
}

/* mingwex's sin, cos and exp run on the x87 unit, and each brings an error
 * path (errno, _matherr) with msvcrt imports and mingw32's matherr hook.
 * The definitions below run the same x87 instructions on the same values
 * (so every result is the same bit for bit) and answer NaN and infinity
 * as mingwex does, without the error reporting -fno-math-errno gives up. */

/* fsin and fcos take |x| < 2^63; beyond, they set C2 and leave x alone:
 * then x is reduced modulo 2 pi by fprem1 (again while C2 says the
 * reduction is partial) and the instruction runs again. */
#define X87_REDUCED(op) \
    op "\n\t" \
    "fnstsw %%ax\n\t" \
    "testw $0x400, %%ax\n\t" \
    "jz 1f\n\t" \
    "fldpi\n\t" \
    "fadd %%st(0), %%st\n\t" \
    "fxch %%st(1)\n" \
    "2:\tfprem1\n\t" \
    "fnstsw %%ax\n\t" \
    "testw $0x400, %%ax\n\t" \
    "jnz 2b\n\t" \
    "fstp %%st(1)\n\t" \
    op "\n" \
    "1:"

/* A NaN stays itself; an infinity has no sine or cosine: a NaN. */
static double trig_of_nonfinite(double x)
{
    return __builtin_isnan(x) ? x : __builtin_nan("");
}

double sin(double x)
{
    if (!__builtin_isfinite(x))
        return trig_of_nonfinite(x);
    __asm__(X87_REDUCED("fsin") : "+t"(x) : : "ax");
    return x;
}

double cos(double x)
{
    if (!__builtin_isfinite(x))
        return trig_of_nonfinite(x);
    __asm__(X87_REDUCED("fcos") : "+t"(x) : : "ax");
    return x;
}

/* gcc turns sinf and cosf of one value into one sincosf call. mingwex's
 * runs fsincos and rounds both results straight from extended precision,
 * as the stores here do. The call appears only after link-time
 * optimisation has chosen what to keep: "used" keeps this definition. */
__attribute__((used)) void sincosf(float x, float *sine, float *cosine)
{
    float sine_x, cosine_x;
    __asm__(X87_REDUCED("fsincos") : "=t"(cosine_x), "=u"(sine_x) : "0"(x) : "ax");
    *sine = sine_x;
    *cosine = cosine_x;
}

/* e^x as 2^(x log2 e): n = x log2 e truncated, and the fraction left
 * computed in extended precision with log2 e split in a short high part
 * (whose products with whole numbers are exact) and the rest; f2xm1 and
 * fscale finish. Past the limits the double overflows (to infinity) or
 * underflows (to 0). */
static const long double exp_log2e_high = 0xb8aa000000000000p-63L;
static const long double exp_log2e_low = 0xeca5705fc2eefa20p-81L;

double exp(double x)
{
    if (x == 0.0)
        return 1.0;
    if (__builtin_isnan(x))
        return x;
    if (x > 0x1.62e42fefa39efp9)
        return __builtin_inf();
    if (x < -0x1.74910d52d3051p9)
        return 0.0;
    unsigned short control, truncating;
    __asm__("fldl2e\n\t"
            "fmul %%st(1), %%st\n\t"
            "fnstcw %[control]\n\t"
            "movzwl %[control], %%eax\n\t"
            "or $0xc, %%ah\n\t"
            "mov %%ax, %[truncating]\n\t"
            "fldcw %[truncating]\n\t"
            "frndint\n\t"
            "fld %%st(1)\n\t"
            "frndint\n\t"
            "fldcw %[control]\n\t"
            "fld %%st(1)\n\t"
            "fldt %[high]\n\t"
            "fld %%st(2)\n\t"
            "fmul %%st(1), %%st\n\t"
            "fsubp %%st, %%st(2)\n\t"
            "fld %%st(4)\n\t"
            "fsub %%st(3), %%st\n\t"
            "fmulp %%st, %%st(1)\n\t"
            "faddp %%st, %%st(1)\n\t"
            "fldt %[low]\n\t"
            "fmul %%st(4), %%st\n\t"
            "faddp %%st, %%st(1)\n\t"
            "f2xm1\n\t"
            "fld1\n\t"
            "faddp %%st, %%st(1)\n\t"
            "fstp %%st(1)\n\t"
            "fscale\n\t"
            "fstp %%st(1)\n\t"
            "fstp %%st(1)"
            : "+t"(x), [control] "=m"(control), [truncating] "=m"(truncating)
            : [high] "m"(exp_log2e_high), [low] "m"(exp_log2e_low)
            : "ax");
    return x;
}
#endif
