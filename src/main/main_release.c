/* main_release.c — the party build: no arguments, fullscreen at the desktop
 * resolution, plays the film once and exits.
 *
 * The release has an entry point of its own instead of the C runtime's
 * start-up: glibc's __libc_start_main carries a 2.34 symbol version, which
 * would keep the intro off every distribution older than 2021, and the
 * dynamic loader has already initialised libc (environment, stdio) before
 * _start runs. The process ends with _exit: the desktop needs nothing back
 * (no mode change, no grab, no gamma), so teardown is left to the OS.
 */
#include <stdlib.h>
#include <unistd.h>

#include "film/player.h"

#if !defined(__x86_64__)
#error "the release entry point is written for x86-64 Linux"
#endif

__attribute__((used, noreturn)) static void release_start(void)
{
    /* The stub runs it once with MM_PROBE set to learn whether the
     * temporary directory allows executing files. */
    if (getenv("MM_PROBE"))
        _exit(0);
    _exit(player_run(&(player_desc){0}));
}

/* The kernel enters with the stack 16-byte aligned; the call keeps the
 * alignment the ABI promises release_start. */
__asm__(".text\n"
        ".globl _start\n"
        "_start:\n"
        "    xor %ebp, %ebp\n"
        "    and $-16, %rsp\n"
        "    call release_start\n"
        "    hlt\n");
