/* offscreen.h — an OpenGL 3.3 core context with no window and no display.
 *
 * Dev build only: stills and capture render into a framebuffer object on a
 * surfaceless EGL context (Mesa's llvmpipe on a machine with no GPU), so they
 * work over ssh, in CI and in containers.
 *
 *     if (!offscreen_open()) ...;
 *     gl_load(offscreen_gl_proc);
 *     ...render into an FBO, glReadPixels...
 *     offscreen_close();
 */
#ifndef MM_SYS_OFFSCREEN_H
#define MM_SYS_OFFSCREEN_H

#include <stdbool.h>

bool offscreen_open(void);
/* The one-line error when offscreen_open fails: what this platform's
 * offscreen context needs. */
extern const char offscreen_missing[];
void *offscreen_gl_proc(const char *name);
void offscreen_close(void);

#endif
