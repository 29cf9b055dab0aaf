#include "config.h"

#if MM_DEV
#include "sys/headless/offscreen.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <string.h>

static struct {
    EGLDisplay display;
    EGLContext context;
} offscreen;

/* Surfaceless first: it needs neither X11 nor a GPU device node. The default
 * display is the fallback for EGL implementations without the extension. */
static EGLDisplay offscreen_display(void)
{
    const char *extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (extensions && strstr(extensions, "EGL_MESA_platform_surfaceless") && get_platform_display) {
        EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, 0);
        if (display != EGL_NO_DISPLAY)
            return display;
    }
    return eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

const char offscreen_missing[] = "no headless OpenGL 3.3 core context (is Mesa's EGL installed?)";

bool offscreen_open(void)
{
    offscreen.display = offscreen_display();
    if (offscreen.display == EGL_NO_DISPLAY || !eglInitialize(offscreen.display, 0, 0)) {
        MM_LOG("EGL: no display for offscreen rendering");
        return false;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        MM_LOG("EGL: desktop OpenGL is not available");
        return false;
    }
    static const EGLint config_attribs[] = {
        EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLConfig config = 0;
    EGLint config_count = 0;
    /* A surfaceless context may be created without a config where the
     * driver has EGL_KHR_no_config_context; ask for one anyway. */
    eglChooseConfig(offscreen.display, config_attribs, &config, 1, &config_count);
    static const EGLint context_attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    offscreen.context = eglCreateContext(offscreen.display, config_count ? config : EGL_NO_CONFIG_KHR,
                                         EGL_NO_CONTEXT, context_attribs);
    if (offscreen.context == EGL_NO_CONTEXT) {
        MM_LOG("EGL: no OpenGL 3.3 core context (error 0x%x)", eglGetError());
        return false;
    }
    if (!eglMakeCurrent(offscreen.display, EGL_NO_SURFACE, EGL_NO_SURFACE, offscreen.context)) {
        MM_LOG("EGL: cannot make the context current without a surface");
        return false;
    }
    return true;
}

void *offscreen_gl_proc(const char *name)
{
    return (void *)eglGetProcAddress(name);
}

void offscreen_close(void)
{
    if (offscreen.display != EGL_NO_DISPLAY) {
        eglMakeCurrent(offscreen.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (offscreen.context != EGL_NO_CONTEXT)
            eglDestroyContext(offscreen.display, offscreen.context);
        eglTerminate(offscreen.display);
    }
    offscreen.display = EGL_NO_DISPLAY;
    offscreen.context = EGL_NO_CONTEXT;
}
#endif
