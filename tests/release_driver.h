/* release_driver.h — runs the packed release on a private Xvfb screen (no
 * window manager) and ends it the ways a viewer does: Escape, Alt-F4, a
 * window close request, SIGTERM, SIGINT; or kills it the ways a careless
 * shell does (SIGKILL, SIGQUIT, to the process or its whole group).
 * Shared by tests/quit_test.c (the < 250 ms guard) and bench/bench_quit.c
 * (the figures). Header-only; the including program links with -lX11.
 *
 *     driver_screen screen;
 *     driver_screen_start(&screen, 1280, 720);
 *     driver_run run;
 *     driver_release_start(&run, &screen, release_path, temp_dir);
 *     driver_wait_for_window(&run, &screen);
 *     double ms = driver_quit(&run, &screen, DRIVER_ESCAPE);   // event sent -> process gone
 *     driver_screen_stop(&screen);
 */
#ifndef MM_RELEASE_DRIVER_H
#define MM_RELEASE_DRIVER_H

#include <X11/Xlib.h>
#include <X11/keysym.h>
#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define DRIVER_WINDOW_TITLE "Missing Mesh"
#define DRIVER_START_TIMEOUT_S 60.0
#define DRIVER_EXIT_TIMEOUT_S 10.0

typedef enum driver_method {
    DRIVER_ESCAPE,
    DRIVER_ALT_F4,
    DRIVER_WINDOW_CLOSE,
    DRIVER_SIGTERM,
    DRIVER_SIGINT,
    DRIVER_METHOD_COUNT
} driver_method;

static const char *const driver_method_names[DRIVER_METHOD_COUNT] = {
    "Escape", "Alt-F4", "window close", "SIGTERM", "SIGINT",
};

typedef struct driver_screen {
    pid_t server;
    char name[32];  /* ":N" */
    Display *x;
} driver_screen;

typedef struct driver_run {
    pid_t pid;      /* the stub, which execs the program: same process */
    Window window;
    int status;     /* exit status, or 128 + signal, once gone */
} driver_run;

static inline double driver_now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + t.tv_nsec * 1e-9;
}

static inline void driver_sleep_s(double seconds)
{
    struct timespec t = {(time_t)seconds, (long)((seconds - (double)(time_t)seconds) * 1e9)};
    nanosleep(&t, 0);
}

/* Xvfb picks a free display number itself and writes it to -displayfd. */
static inline bool driver_screen_start(driver_screen *screen, int width, int height)
{
    int fds[2];
    if (pipe(fds) != 0)
        return false;
    char fd_text[16], geometry[32];
    snprintf(fd_text, sizeof fd_text, "%d", fds[1]);
    snprintf(geometry, sizeof geometry, "%dx%dx24", width, height);
    fflush(0);  /* the child must not write out the parent's buffered output */
    screen->server = fork();
    if (screen->server == 0) {
        close(fds[0]);
        freopen("/dev/null", "w", stderr);
        execlp("Xvfb", "Xvfb", "-displayfd", fd_text, "-screen", "0", geometry, "-nolisten", "tcp",
               (char *)0);
        _exit(127);
    }
    close(fds[1]);
    char number[16] = {0};
    size_t length = 0;
    struct pollfd wait_for = {fds[0], POLLIN, 0};
    while (length < sizeof number - 1 && poll(&wait_for, 1, 10000) == 1) {
        if (read(fds[0], number + length, 1) != 1 || number[length] == '\n')
            break;
        length++;
    }
    close(fds[0]);
    number[length] = 0;
    snprintf(screen->name, sizeof screen->name, ":%s", number);
    screen->x = length ? XOpenDisplay(screen->name) : 0;
    return screen->x != 0;
}

static inline void driver_screen_stop(driver_screen *screen)
{
    if (screen->x)
        XCloseDisplay(screen->x);
    if (screen->server > 0) {
        kill(screen->server, SIGTERM);
        waitpid(screen->server, 0, 0);
    }
    screen->x = 0;
    screen->server = 0;
}

/* Starts `sh RELEASE` in a process group of its own, as a desktop launcher
 * would, with the stub's temporary places pointed at temp_dir. */
static inline void driver_release_start(driver_run *run, const driver_screen *screen, const char *release,
                                        const char *temp_dir)
{
    run->window = 0;
    run->status = -1;
    fflush(0);
    run->pid = fork();
    if (run->pid == 0) {
        setpgid(0, 0);
        setenv("DISPLAY", screen->name, 1);
        setenv("TMPDIR", temp_dir, 1);
        setenv("SDL_AUDIODRIVER", "dummy", 1);
        unsetenv("XDG_RUNTIME_DIR");
        unsetenv("WAYLAND_DISPLAY");
        unsetenv("SDL_VIDEODRIVER");
        freopen("/dev/null", "w", stdout);
        execl("/bin/sh", "sh", release, (char *)0);
        _exit(127);
    }
    setpgid(run->pid, run->pid);
}

static inline Window driver_find_window(Display *x)
{
    Window root = DefaultRootWindow(x), parent, *children = 0, found = 0;
    unsigned count = 0;
    if (!XQueryTree(x, root, &root, &parent, &children, &count))
        return 0;
    for (unsigned i = 0; i < count && !found; i++) {
        char *name = 0;
        XWindowAttributes attributes;
        if (XFetchName(x, children[i], &name) && name && !strcmp(name, DRIVER_WINDOW_TITLE) &&
            XGetWindowAttributes(x, children[i], &attributes) && attributes.map_state == IsViewable)
            found = children[i];
        if (name)
            XFree(name);
    }
    if (children)
        XFree(children);
    return found;
}

/* The process's end, reaped: true when it ended within timeout_s. */
static inline bool driver_wait_exit(driver_run *run, double timeout_s)
{
    double deadline = driver_now_s() + timeout_s;
    for (;;) {
        int raw = 0;
        pid_t got = waitpid(run->pid, &raw, WNOHANG);
        if (got == run->pid) {
            run->status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
            return true;
        }
        if (got < 0 || driver_now_s() > deadline)
            return false;
        driver_sleep_s(0.0005);
    }
}

/* Waits for the release's window, then lets the film run a moment so the
 * quit lands while frames are being drawn. False if it never came. */
static inline bool driver_wait_for_window(driver_run *run, const driver_screen *screen, double settle_s)
{
    double deadline = driver_now_s() + DRIVER_START_TIMEOUT_S;
    while (!(run->window = driver_find_window(screen->x))) {
        if (driver_now_s() > deadline || driver_wait_exit(run, 0))
            return false;
        driver_sleep_s(0.05);
    }
    driver_sleep_s(settle_s);
    return true;
}

static inline void driver_send_key(Display *x, Window window, KeySym key, unsigned state)
{
    XKeyEvent event = {0};
    event.type = KeyPress;
    event.display = x;
    event.window = window;
    event.root = DefaultRootWindow(x);
    event.time = CurrentTime;
    event.same_screen = True;
    event.keycode = XKeysymToKeycode(x, key);
    event.state = state;
    XSendEvent(x, window, True, KeyPressMask, (XEvent *)&event);
}

/* What a window manager sends when the close button or Alt-F4 is used. */
static inline void driver_send_close(Display *x, Window window)
{
    XEvent event = {0};
    event.xclient.type = ClientMessage;
    event.xclient.window = window;
    event.xclient.message_type = XInternAtom(x, "WM_PROTOCOLS", False);
    event.xclient.format = 32;
    event.xclient.data.l[0] = (long)XInternAtom(x, "WM_DELETE_WINDOW", False);
    event.xclient.data.l[1] = CurrentTime;
    XSendEvent(x, window, False, NoEventMask, &event);
}

/* Sends the quit and returns milliseconds from the event sent to the
 * process reaped, or a negative number if it did not end in time (then it
 * is killed). The atoms are interned before the clock starts. */
static inline double driver_quit(driver_run *run, const driver_screen *screen, driver_method method)
{
    Display *x = screen->x;
    XInternAtom(x, "WM_PROTOCOLS", False);
    XInternAtom(x, "WM_DELETE_WINDOW", False);
    if (method == DRIVER_ALT_F4) {
        /* Alt goes down first, as a hand presses it. */
        driver_send_key(x, run->window, XK_Alt_L, 0);
        XSync(x, False);
    }
    double start = driver_now_s();
    switch (method) {
    case DRIVER_ESCAPE: driver_send_key(x, run->window, XK_Escape, 0); break;
    case DRIVER_ALT_F4: driver_send_key(x, run->window, XK_F4, Mod1Mask); break;
    case DRIVER_WINDOW_CLOSE: driver_send_close(x, run->window); break;
    case DRIVER_SIGTERM: kill(run->pid, SIGTERM); break;
    case DRIVER_SIGINT: kill(run->pid, SIGINT); break;
    default: break;
    }
    XFlush(x);
    if (!driver_wait_exit(run, DRIVER_EXIT_TIMEOUT_S)) {
        kill(-run->pid, SIGKILL);
        driver_wait_exit(run, DRIVER_EXIT_TIMEOUT_S);
        return -1;
    }
    return (driver_now_s() - start) * 1e3;
}

#endif
