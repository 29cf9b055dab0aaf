/* libc_sdl.c — the Linux release's C library and maths functions, each
 * passing the call on to the function sys_sdl_import looked up by name
 * (sys_sdl_imports.h says why): the linker takes these before libc's, so
 * the program imports none of them. A look-up by name finds each
 * function's current version (expf@GLIBC_2.27 where glibc has it), which
 * computes as the older one that release_abi.h binds the others to. */
#include "sys/sdl/sys_sdl_imports.h"

#if !MM_DEV
float floorf(float x)
{
    return sys_sdl_imported.f.floorf(x);
}

float ceilf(float x)
{
    return sys_sdl_imported.f.ceilf(x);
}

double floor(double x)
{
    return sys_sdl_imported.f.floor(x);
}

float fminf(float x, float y)
{
    return sys_sdl_imported.f.fminf(x, y);
}

float fmaxf(float x, float y)
{
    return sys_sdl_imported.f.fmaxf(x, y);
}

float sinf(float x)
{
    return sys_sdl_imported.f.sinf(x);
}

/* Used: the calls to it appear only after link-time optimisation. */
__attribute__((used)) void sincosf(float x, float *sine, float *cosine)
{
    sys_sdl_imported.f.sincosf(x, sine, cosine);
}

float tanf(float x)
{
    return sys_sdl_imported.f.tanf(x);
}

float atan2f(float y, float x)
{
    return sys_sdl_imported.f.atan2f(y, x);
}

float expf(float x)
{
    return sys_sdl_imported.f.expf(x);
}

void *malloc(size_t size)
{
    return sys_sdl_imported.f.malloc(size);
}

void free(void *block)
{
    sys_sdl_imported.f.free(block);
}

double atof(const char *text)
{
    return sys_sdl_imported.f.atof(text);
}

int strcmp(const char *a, const char *b)
{
    return sys_sdl_imported.f.strcmp(a, b);
}

int fputc(int c, FILE *stream)
{
    return sys_sdl_imported.f.fputc(c, stream);
}

int sigaction(int signal_number, const struct sigaction *action, struct sigaction *old)
{
    return sys_sdl_imported.f.sigaction(signal_number, action, old);
}
#endif
