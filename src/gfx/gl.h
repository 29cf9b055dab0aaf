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

#include "config.h"

typedef void *(*gl_proc_lookup)(const char *name);

#ifdef __EMSCRIPTEN__
/* The browser: WebGL2 is OpenGL ES 3.0, and Emscripten already defines
 * every glX as a function of its own (our pointers of the same names would
 * collide with them), so the calls go to those directly and gl_load only
 * checks the context. The differences from 3.3 core are all here. */
#include <GLES3/gl3.h>
/* ES has no switch for it: gl_PointSize is always honoured. */
#define GL_PROGRAM_POINT_SIZE 0x8642
#define glEnable(cap) ((cap) == GL_PROGRAM_POINT_SIZE ? (void)0 : (glEnable)(cap))
#define glDisable(cap) ((cap) == GL_PROGRAM_POINT_SIZE ? (void)0 : (glDisable)(cap))
/* Float precision as on the desktop; sampler3D and sampler2DShadow have no
 * default precision in ES. */
#define GL_SHADER_PRELUDE "#version 300 es\nprecision highp float;precision highp int;" \
    "precision highp sampler3D;precision highp sampler2DShadow;\n"
#else
#include <GL/glcorearb.h>
#define GL_SHADER_PRELUDE "#version 330 core\n"

#define GL_FUNCTION(type, name) extern type name;
#define GL_DEV_FUNCTION(type, name) extern type name;
#include "gfx/gl_functions.h"
#undef GL_FUNCTION
#undef GL_DEV_FUNCTION
#endif

/* Loads every entry point and checks the context is at least 3.3 (ES 3.0
 * in a browser). Returns false if a function is missing or the version is
 * older. */
bool gl_load(gl_proc_lookup get_proc);

#endif
