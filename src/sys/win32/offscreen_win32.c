/* offscreen_win32.c — sys/headless/offscreen.h on Windows: WGL has no
 * surfaceless context, so the context lives on a window that is never
 * shown; stills render into the app's framebuffer object as on Linux. */
#include "config.h"

#if MM_DEV
#include "sys/headless/offscreen.h"

#include "sys/win32/wgl_win32.h"

static LRESULT CALLBACK offscreen_window_proc(HWND window, UINT message, WPARAM wparam, LPARAM lparam)
{
    return DefWindowProcA(window, message, wparam, lparam);
}

const char offscreen_missing[] = "no OpenGL 3.3 core context on a hidden window (does the graphics driver "
                                  "offer OpenGL 3.3?)";

bool offscreen_open(void)
{
    HWND window = wgl_window_create(WS_OVERLAPPEDWINDOW, 0, 0, 64, 64, "Missing Mesh (offscreen)",
                                    offscreen_window_proc, 0);
    if (!window) {
        MM_LOG("WGL: cannot create the hidden window for offscreen rendering");
        return false;
    }
    if (!wgl_context_create(GetDC(window))) {
        MM_LOG("WGL: no OpenGL 3.3 core context");
        return false;
    }
    return true;
}

void *offscreen_gl_proc(const char *name)
{
    return wgl_proc(name);
}

/* The window and its context go with the process: destroying them costs
 * seconds under Wine without a window manager. */
void offscreen_close(void)
{
    wglMakeCurrent(0, 0);
}
#endif
