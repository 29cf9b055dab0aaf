/* sys.h — the whole operating-system surface of the intro.
 *
 * One window with an OpenGL 3.3 core context, the keys the film reacts to, an
 * audio device fed by a callback, and a clock. src/sys/sdl/ implements it with
 * SDL2 (Linux); a Win32 implementation goes in src/sys/win32/ behind the same
 * calls. Scene and story code never include a platform header.
 *
 *     sys_desc desc = {.width = 1280, .height = 720};   // zero = desktop size
 *     if (sys_open(&desc) != SYS_OK) ...
 *     gl_load(sys_gl_proc);
 *     while (!(input = sys_poll()).quit) { ...draw...; sys_swap(); }
 *     sys_close();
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

sys_result sys_open(const sys_desc *desc);
void sys_close(void);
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
 * what was just rendered is ahead of what is heard. */
int sys_audio_buffer_frames(void);

#endif
