/* gl.h — OpenGL 3.3 core for the whole intro, loaded at run time.
 *
 * Usage:
 *     if (!gl_load(get_proc)) fail("OpenGL 3.3 core is required");
 *     glClear(GL_COLOR_BUFFER_BIT);   // then call GL as usual
 *
 * get_proc is the platform's lookup (SDL_GL_GetProcAddress, eglGetProcAddress).
 * The function list lives in gl_functions.h. Names are the usual GL names, but
 * they are our own pointers: nothing links libGL, which keeps the release's
 * dynamic imports down to SDL2, libc and libm.
 */
#ifndef MM_GFX_GL_H
#define MM_GFX_GL_H

#include <stdbool.h>
#include <GL/glcorearb.h>

#include "config.h"

typedef void *(*gl_proc_lookup)(const char *name);

#define GL_FUNCTION(type, name) extern type name;
#include "gfx/gl_functions.h"
#undef GL_FUNCTION

/* Loads every entry point and checks the context is at least 3.3. Returns
 * false if a function is missing or the version is older. */
bool gl_load(gl_proc_lookup get_proc);

#endif
