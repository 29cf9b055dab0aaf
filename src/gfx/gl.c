#include "gfx/gl.h"

#include "config.h"

#ifdef __EMSCRIPTEN__
bool gl_load(gl_proc_lookup get_proc)
{
    (void)get_proc;
    GLint major = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    return major >= 3;
}
#else

/* The dev-only entry points are the others' in the dev build and absent
 * from the release (see gl_functions.h). */
#if MM_DEV
#define GL_DEV_FUNCTION(type, name) GL_FUNCTION(type, name)
#else
#define GL_DEV_FUNCTION(type, name)
#endif

#define GL_FUNCTION(type, name) type name;
#include "gfx/gl_functions.h"
#undef GL_FUNCTION

/* Names and pointer slots side by side in the order of gl_functions.h; the
 * names are one string so the release binary carries no pointer table for
 * them. */
static const char gl_function_names[] =
#define GL_FUNCTION(type, name) #name "\0"
#include "gfx/gl_functions.h"
#undef GL_FUNCTION
    ;

bool gl_load(gl_proc_lookup get_proc)
{
    void **slots[] = {
#define GL_FUNCTION(type, name) (void **)&name,
#include "gfx/gl_functions.h"
#undef GL_FUNCTION
    };
    const char *name = gl_function_names;
    for (unsigned i = 0; i < sizeof slots / sizeof slots[0]; i++) {
        *slots[i] = get_proc(name);
        if (!*slots[i]) {
            MM_LOG("OpenGL function %s is missing", name);
            return false;
        }
        while (*name++) {
        }
    }
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    return major > 3 || (major == 3 && minor >= 3);
}
#endif
