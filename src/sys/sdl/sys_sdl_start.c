/* sys_sdl_start.c — the Linux release's entry point, in place of the C
 * runtime's start-up.
 *
 * glibc's __libc_start_main carries a 2.34 symbol version, which would keep
 * the intro off every distribution older than 2021; the dynamic loader has
 * already initialised libc (environment, stdio) before _start runs, so the
 * intro needs none of it. The process ends with _exit: the desktop needs
 * nothing back (borderless fullscreen changes no mode, grabs nothing and
 * leaves the gamma alone), so teardown is left to the OS. The dev build
 * keeps the C runtime's start-up (its main is main_dev.c). */
#include "config.h"

#if !MM_DEV
#include <unistd.h>

#include "sys/sdl/sys_sdl_imports.h"

#if !defined(__x86_64__)
#error "the release entry point is written for x86-64 Linux"
#endif

int main(void);

/* Not static: the assembly below calls it by this name, which link-time
 * optimisation keeps only for externally visible functions. */
__attribute__((used, noreturn)) void sys_release_start(void);
__attribute__((used, noreturn)) void sys_release_start(void)
{
    sys_sdl_import();
    _exit(main());
}

/* The kernel enters with the stack 16-byte aligned; the call keeps the
 * alignment the ABI promises sys_release_start. A naked C function rather
 * than top-level assembly: symbols defined in top-level asm are invisible to
 * link-time optimisation, so the linker could not pull _start out of the
 * library and would drop the whole program. */
__attribute__((naked, noreturn, used)) void _start(void)
{
    __asm__("xor %ebp, %ebp\n"
            "and $-16, %rsp\n"
            "call sys_release_start\n"
            "hlt\n");
}
#endif
