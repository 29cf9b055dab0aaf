/* wgl_win32.h — the OpenGL 3.3 core context on a Win32 window, shared by
 * the window backend (sys_win32.c) and the dev build's hidden-window
 * offscreen context (offscreen_win32.c).
 *
 *     HDC dc = GetDC(window);
 *     HGLRC context = wgl_context_create(dc);   // 0: no GL 3.3 core
 *     gl_load(wgl_proc);
 */
#ifndef MM_SYS_WGL_WIN32_H
#define MM_SYS_WGL_WIN32_H

/* The Makefile sets APIENTRY for glcorearb.h; windows.h sets its own. */
#undef APIENTRY
#define WIN32_LEAN_AND_MEAN
#include <windows.h>

/* Sets a double-buffered RGBA/depth pixel format on dc and makes a 3.3
 * core context current on it; 0 when the driver offers none. */
HGLRC wgl_context_create(HDC dc);
/* The GL entry point: wglGetProcAddress knows only what is newer than
 * GL 1.1, opengl32.dll exports the rest. */
void *wgl_proc(const char *name);
/* Registers (once) and creates a window of the class both users share. */
HWND wgl_window_create(DWORD style, int x, int y, int width, int height, const char *title, WNDPROC proc,
                       HCURSOR cursor);

#endif
