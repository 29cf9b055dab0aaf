/* sys_sdl_quit.c — quit requests: events, signals and the release's fast exit. */
#include "sys/sdl/sys_sdl_quit.h"
#include "sys/sdl/sys_sdl_imports.h"

#include <signal.h>
#include <unistd.h>

#include "config.h"
#include "sys/sys.h"

/* How long the watcher waits before looking again: another thread (the
 * one swapping buffers) may move an event into Xlib's queue without waking
 * the watcher's wait on the connection. */
#define SYS_QUIT_WATCH_MS 5

static volatile sig_atomic_t sys_quit_caught_signal;

static void sys_quit_on_signal(int signal_number)
{
#if MM_DEV
    sys_quit_caught_signal = signal_number;
#else
    _exit(128 + signal_number);
#endif
}

void sys_quit_catch_signals(void)
{
    struct sigaction action = {0};
    action.sa_handler = sys_quit_on_signal;
    sigaction(SIGTERM, &action, 0);
    sigaction(SIGINT, &action, 0);
    /* A program started in the background by a non-interactive shell
     * inherits SIGINT and SIGQUIT ignored; Ctrl-\ must still end it. */
    signal(SIGQUIT, SIG_DFL);
}

int sys_quit_signal(void)
{
    return sys_quit_caught_signal;
}

int sys_quit_status(void)
{
    return sys_quit_caught_signal ? 128 + sys_quit_caught_signal : 0;
}

bool sys_quit_is_event(const SDL_Event *event)
{
    if (event->type == SDL_QUIT)
        return true;  /* a window close request, or Alt-F4 through the window manager */
    if (event->type != SDL_KEYDOWN)
        return false;
    /* Alt-F4 is checked here too: a fullscreen window may not have a
     * window manager that turns it into a close request. */
    SDL_Keycode code = event->key.keysym.sym;
    return code == SDLK_ESCAPE || (code == SDLK_F4 && (event->key.keysym.mod & KMOD_ALT));
}

#if MM_DEV
bool sys_quit_watch_start(void)
{
    return false;
}
#else
/* SDL opens its X11 connection with XInitThreads, so this thread may wait
 * for events while the main thread draws; the release reacts to nothing
 * but quitting, so the watcher may take every event off the queue. */
static int SDLCALL sys_quit_watch(void *unused)
{
    SDL_Event event;
    for (;;)
        if (SDL_WaitEventTimeout(&event, SYS_QUIT_WATCH_MS) && sys_quit_is_event(&event))
            _exit(0);
    return 0;
}

bool sys_quit_watch_start(void)
{
    return SDL_CreateThread(sys_quit_watch, "quit", 0) != 0;
}
#endif
