/* sys_sdl_imports.h — the release reaches SDL through SDL's own loader.
 *
 * Each function the program imports costs a dynamic symbol, a relocation
 * and a version entry besides its name (48 bytes, 7 packed, measured with
 * the size report); the release imports two, SDL_LoadObject and
 * SDL_LoadFunction, and looks the others up by name before main runs
 * (sys_sdl_import, from sys_sdl_start.c); the C library's functions that
 * are neither data (stderr) nor needed to report a failed look-up go the
 * same way (libc_sdl.c). Included after <SDL.h>, this
 * header turns every call of a listed function into a call through the
 * table, so the code reads as plain SDL calls. The dev build and the tests
 * link SDL directly. tests/abi_test checks the names against SDL 2.0.8.
 */
#ifndef MM_SYS_SDL_IMPORTS_H
#define MM_SYS_SDL_IMPORTS_H

#include <SDL.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"

#if !MM_DEV
/* Every SDL function the release calls but the two that find the rest,
 * then the C library's that libc_sdl.c answers. */
#define SYS_SDL_IMPORTS(X)                                                                                  \
    X(SDL_getenv) X(SDL_setenv) X(SDL_Init) X(SDL_GetCurrentVideoDriver) X(SDL_GL_SetAttribute)             \
    X(SDL_GetDesktopDisplayMode) X(SDL_CreateWindow) X(SDL_GL_CreateContext) X(SDL_GL_SetSwapInterval)     \
    X(SDL_ShowCursor) X(SDL_GetPerformanceFrequency) X(SDL_GetPerformanceCounter) X(SDL_GL_GetProcAddress) \
    X(SDL_GL_GetDrawableSize) X(SDL_GL_SwapWindow) X(SDL_PollEvent) X(SDL_InitSubSystem)                   \
    X(SDL_OpenAudioDevice) X(SDL_PauseAudioDevice) X(SDL_LockAudioDevice) X(SDL_UnlockAudioDevice)         \
    X(SDL_CloseAudioDevice) X(SDL_CreateThread) X(SDL_WaitEventTimeout) SYS_LIBC_IMPORTS(X)
#define SYS_LIBC_IMPORTS(X)                                                                                 \
    X(floorf) X(ceilf) X(floor) X(fminf) X(fmaxf) X(sinf) X(sincosf) X(tanf) X(atan2f) X(expf) X(malloc)    \
    X(free) X(atof) X(strcmp) X(fputc) X(sigaction)

/* glibc declares it only for _GNU_SOURCE; gcc calls it for a sine and a
 * cosine of one angle. */
void sincosf(float x, float *sine, float *cosine);

#define SYS_SDL_POINTER(name) __typeof__(name) *name;
typedef union sys_sdl_table {
    struct {
        SYS_SDL_IMPORTS(SYS_SDL_POINTER)
    } f;
    void *slot[1];
} sys_sdl_table;
#undef SYS_SDL_POINTER

extern sys_sdl_table sys_sdl_imported;

/* Looks every listed function up; a library that lacks one gets a line on
 * stderr and exit status 1. */
void sys_sdl_import(void);

#define SDL_getenv (*sys_sdl_imported.f.SDL_getenv)
#define SDL_setenv (*sys_sdl_imported.f.SDL_setenv)
#define SDL_Init (*sys_sdl_imported.f.SDL_Init)
#define SDL_GetCurrentVideoDriver (*sys_sdl_imported.f.SDL_GetCurrentVideoDriver)
#define SDL_GL_SetAttribute (*sys_sdl_imported.f.SDL_GL_SetAttribute)
#define SDL_GetDesktopDisplayMode (*sys_sdl_imported.f.SDL_GetDesktopDisplayMode)
#define SDL_CreateWindow (*sys_sdl_imported.f.SDL_CreateWindow)
#define SDL_GL_CreateContext (*sys_sdl_imported.f.SDL_GL_CreateContext)
#define SDL_GL_SetSwapInterval (*sys_sdl_imported.f.SDL_GL_SetSwapInterval)
#define SDL_ShowCursor (*sys_sdl_imported.f.SDL_ShowCursor)
#define SDL_GetPerformanceFrequency (*sys_sdl_imported.f.SDL_GetPerformanceFrequency)
#define SDL_GetPerformanceCounter (*sys_sdl_imported.f.SDL_GetPerformanceCounter)
#define SDL_GL_GetProcAddress (*sys_sdl_imported.f.SDL_GL_GetProcAddress)
#define SDL_GL_GetDrawableSize (*sys_sdl_imported.f.SDL_GL_GetDrawableSize)
#define SDL_GL_SwapWindow (*sys_sdl_imported.f.SDL_GL_SwapWindow)
#define SDL_PollEvent (*sys_sdl_imported.f.SDL_PollEvent)
#define SDL_InitSubSystem (*sys_sdl_imported.f.SDL_InitSubSystem)
#define SDL_OpenAudioDevice (*sys_sdl_imported.f.SDL_OpenAudioDevice)
#define SDL_PauseAudioDevice (*sys_sdl_imported.f.SDL_PauseAudioDevice)
#define SDL_LockAudioDevice (*sys_sdl_imported.f.SDL_LockAudioDevice)
#define SDL_UnlockAudioDevice (*sys_sdl_imported.f.SDL_UnlockAudioDevice)
#define SDL_CloseAudioDevice (*sys_sdl_imported.f.SDL_CloseAudioDevice)
#define SDL_CreateThread (*sys_sdl_imported.f.SDL_CreateThread)
#define SDL_WaitEventTimeout (*sys_sdl_imported.f.SDL_WaitEventTimeout)
#endif

#endif
