/* release_abi.h — keeps the release runnable on any glibc since 2.17 (2012).
 *
 * The Makefile force-includes this header into every release object. glibc
 * 2.27 gave these float functions new symbol versions (new implementations
 * behind the same names); the old versions are still exported and compute
 * through the same code, so binding to them changes no result and lets the
 * intro start on distributions from before 2018. A function that is not
 * called costs nothing: .symver only renames references that exist.
 * The other half of the floor is the release's own entry point
 * (sys_sdl_start.c), which replaces __libc_start_main@GLIBC_2.34.
 * tests/abi_test.c checks the unpacked program's imports.
 */
#ifndef MM_RELEASE_ABI_H
#define MM_RELEASE_ABI_H

/* Tested without including a libc header, which would fix the feature-test
 * macros before the including file can set them. */
#if defined(__x86_64__) && defined(__linux__) && __has_include(<gnu/libc-version.h>)
__asm__(".symver expf,expf@GLIBC_2.2.5");
__asm__(".symver exp2f,exp2f@GLIBC_2.2.5");
__asm__(".symver logf,logf@GLIBC_2.2.5");
__asm__(".symver log2f,log2f@GLIBC_2.2.5");
__asm__(".symver powf,powf@GLIBC_2.2.5");
#endif

#endif
