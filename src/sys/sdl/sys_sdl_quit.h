/* sys_sdl_quit.h — how the SDL platform layer sees a request to quit.
 *
 * Escape, Alt-F4 and a window close request are quit events; SIGTERM and
 * SIGINT are caught here too, so the exit status can say which signal ended
 * the program (128 + N, as shells report it). The release quits the moment
 * any of them arrives: a watcher thread waits for the events, and the
 * signal handler ends the process itself, so a frame being drawn never
 * delays the exit. The dev build reports them through sys_poll and tears
 * down in order.
 */
#ifndef MM_SYS_SDL_QUIT_H
#define MM_SYS_SDL_QUIT_H

#include <stdbool.h>

#include <SDL.h>

/* Before SDL_Init: SDL leaves a handler that is already installed alone. */
void sys_quit_catch_signals(void);
/* Release: after the window exists; true when the watcher runs, and then
 * sys_poll leaves the event queue to it. */
bool sys_quit_watch_start(void);
bool sys_quit_is_event(const SDL_Event *event);
/* Dev build: the signal caught so far, 0 for none. */
int sys_quit_signal(void);

#endif
