/* sys.h — the whole operating-system surface of the intro.
 *
 * One window with an OpenGL 3.3 core context, the keys the film reacts to, an
 * audio device fed by a callback, and a clock. The platform owns the main
 * loop (as sokol_app does): sys_run opens the window, calls the app's init,
 * then its frame once per display frame with the input since the last one,
 * then its cleanup. The app never blocks or loops itself, so the same app
 * runs under SDL's loop, a Win32 message pump or a browser's animation
 * frames. src/sys/sdl/ implements it with SDL2 (Linux); src/sys/win32/ and
 * src/sys/web/ go behind the same calls; the Makefile's PLATFORM picks one.
 * No file outside src/sys/ includes a platform header or calls the OS.
 *
 *     static bool frame(const sys_input *input, void *user) { ...draw...; return !input->quit; }
 *     sys_app_desc app = {.window = {.width = 1280, .height = 720}, .init = init,
 *                         .frame = frame, .cleanup = cleanup, .user = &state};
 *     if (sys_run(&app) != SYS_OK) ...   // no window or no GL 3.3
 *
 * Headless rendering (stills, capture) does not use this layer: see
 * sys/headless/offscreen.h.
 */
#ifndef MM_SYS_H
#define MM_SYS_H

#include <stdbool.h>
#include <stdint.h>

typedef struct sys_desc {
    int width, height;  /* window size in pixels; 0 = desktop resolution */
    bool fullscreen;    /* borderless fullscreen at the desktop resolution */
    const char *title;  /* 0 = "Missing Mesh" */
} sys_desc;

typedef enum sys_result {
    SYS_OK = 0,
    SYS_NO_DISPLAY,     /* no X11/Wayland display to open a window on */
    SYS_NO_GL,          /* the driver has no OpenGL 3.3 core context */
} sys_result;

/* Keys the dev build binds (space, arrows, ...). The release only quits. */
typedef enum sys_key {
    SYS_KEY_NONE = 0,
    SYS_KEY_SPACE,
    SYS_KEY_LEFT,
    SYS_KEY_RIGHT,
    SYS_KEY_UP,
    SYS_KEY_DOWN,
    SYS_KEY_HOME,
    SYS_KEY_BRACKET_LEFT,
    SYS_KEY_BRACKET_RIGHT,
    SYS_KEY_T,
} sys_key;

#define SYS_MAX_KEYS_PER_POLL 8

typedef struct sys_input {
    bool quit;          /* ESC, Alt-F4, window close, SIGTERM or SIGINT */
    int key_count;
    sys_key keys[SYS_MAX_KEYS_PER_POLL];  /* presses since the last poll */
} sys_input;

/* The app the platform runs. init runs once the window and its GL context
 * exist (false: stop, cleanup still runs); frame draws one display frame
 * and returns false when the app is done (the platform swaps after each);
 * cleanup runs last, before the window closes. */
typedef struct sys_app_desc {
    sys_desc window;
    bool (*init)(void *user);
    bool (*frame)(const sys_input *input, void *user);
    void (*cleanup)(void *user);
    void *user;
} sys_app_desc;

/* Runs the app to its end; SYS_OK, or why no window could be had (the app
 * was not started then). */
sys_result sys_run(const sys_app_desc *app);

/* The pieces sys_run is made of, for the backends and for tests that
 * drive the platform directly. */
sys_result sys_open(const sys_desc *desc);
/* The release leaves the teardown to the OS (the process ends right after;
 * the desktop's mode, input and gamma were never changed): a no-op there. */
void sys_close(void);
/* The process exit status a quit asks for: 128 + N after signal N
 * (SIGTERM, SIGINT), 0 otherwise. The release exits on a signal at once. */
int sys_quit_status(void);
void *sys_gl_proc(const char *name);
void sys_drawable_size(int *width, int *height);
void sys_swap(void);
sys_input sys_poll(void);

/* Monotonic time in microseconds since sys_open. */
uint64_t sys_time_us(void);

/* An environment variable's value, or 0 (test hooks such as MM_FILM_END). */
const char *sys_getenv(const char *name);

/* Audio: the callback fills `frames` interleaved stereo float frames. It runs
 * on the audio thread. Returns false (and the film plays silently) when no
 * device can be opened. */
typedef void (*sys_audio_callback)(float *stereo, int frames, void *user);
bool sys_audio_start(int sample_rate, sys_audio_callback callback, void *user);
void sys_audio_stop(void);
/* While locked the callback does not run: the main thread may change what
 * it reads (seek the soundtrack, read its position). */
void sys_audio_lock(void);
void sys_audio_unlock(void);
void sys_audio_pause(bool paused);
/* Frames the device holds between the callback and the speaker: how far
 * what was just rendered is ahead of what is heard. Read each frame: in a
 * browser the queue's length changes with the frame time. */
int sys_audio_buffer_frames(void);

#endif
