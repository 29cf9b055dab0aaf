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

void win32_entry(void)
{
    ExitProcess((UINT)main());
}
#endif
