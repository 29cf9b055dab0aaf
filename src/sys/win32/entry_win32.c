/* entry_win32.c — the release's process entry point. mingw's start-up code
 * (argument parsing, TLS callbacks, atexit tables, pseudo-relocations)
 * costs kilobytes the intro does not use: the release links without it
 * (-nostartfiles) and starts here. The dev build keeps mingw's start-up. */
#include "config.h"

#if !MM_DEV
#undef APIENTRY
#define WIN32_LEAN_AND_MEAN
#include <windows.h>

int main(void);

/* gcc calls __main at the top of main to run static constructors, which
 * the C intro has none of. */
void __main(void)
{
}

/* Every square root compiles to one instruction (-fno-math-errno), but
 * the link-time objects still name sqrtf and sqrt, so the linker pulls
 * mingwex's versions in, and their unwind tables (.pdata, which the PE
 * linker keeps whole) keep 624 bytes of code that nothing calls. These
 * definitions answer the names instead and go with the unused code. */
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

void win32_entry(void)
{
    ExitProcess((UINT)main());
}
#endif
