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

void win32_entry(void)
{
    ExitProcess((UINT)main());
}
#endif
