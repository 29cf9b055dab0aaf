/* sys_sdl.c — the platform layer on SDL2 (Linux, and anywhere SDL runs). */
#include "sys/sys.h"

#include <SDL.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "config.h"
#include "sys/sdl/sys_sdl_imports.h"
#include "sys/sdl/sys_sdl_quit.h"

static struct {
    SDL_Window *window;
    SDL_GLContext context;
    SDL_AudioDeviceID audio;
    int audio_buffer_frames;
    sys_audio_callback audio_callback;
    void *audio_user;
    uint64_t start_counter;
    uint64_t counter_hz;
    bool quit_watched;  /* the release's watcher thread owns the event queue */
} sys;

#if !MM_DEV
sys_sdl_table sys_sdl_imported;

void sys_sdl_import(void)
{
#define SYS_SDL_NAME(name) #name "\0"
    static const char names[] = SYS_SDL_IMPORTS(SYS_SDL_NAME);
#undef SYS_SDL_NAME
    /* The libraries the program is linked with, so each is loaded already;
     * a name is looked up in each in turn. */
    static const char *const libraries[] = {"libSDL2-2.0.so.0", "libm.so.6", "libc.so.6"};
    void *handles[3];
    for (int i = 0; i < 3; i++)
        handles[i] = SDL_LoadObject(libraries[i]);
    void **slot = sys_sdl_imported.slot;
    for (const char *name = names; *name; name += strlen(name) + 1, slot++) {
        for (int i = 0; i < 3 && !*slot; i++)
            *slot = handles[i] ? SDL_LoadFunction(handles[i], name) : 0;
        if (!*slot) {
            fputs("missing-mesh: needs SDL 2.0.8 or later\n", stderr);
            _exit(1);
        }
    }
}
#endif

static bool sys_has_display(void)
{
    /* SDL would otherwise try each video driver and fail with a long
     * message; the common case deserves a plain answer. */
    const char *driver = SDL_getenv("SDL_VIDEODRIVER");
    if (driver && driver[0])
        return true;
    return SDL_getenv("DISPLAY") || SDL_getenv("WAYLAND_DISPLAY");
}

/* SDL falls back to drivers that show nothing on a screen when the named
 * display cannot be reached (DISPLAY=:77 with no server): unless the user
 * asked for one of them by name, that is no display. */
static bool sys_driver_shows_nothing(bool named)
{
    const char *driver = SDL_GetCurrentVideoDriver();
    return !named &&
           (!driver || !strcmp(driver, "offscreen") || !strcmp(driver, "dummy") || !strcmp(driver, "evdev"));
}

sys_result sys_open(const sys_desc *desc)
{
    sys_quit_catch_signals();
    const char *named = SDL_getenv("SDL_VIDEODRIVER");
    bool driver_named = named && named[0];
    /* DISPLAY names an X server: use it or nothing. Going on to Wayland
     * after a dead X server makes libwayland print a line of its own. */
    if (!driver_named && SDL_getenv("DISPLAY"))
        SDL_setenv("SDL_VIDEODRIVER", "x11", 1);
    if (!sys_has_display() || SDL_Init(SDL_INIT_VIDEO | SDL_INIT_EVENTS) != 0 ||
        sys_driver_shows_nothing(driver_named))
        return SYS_NO_DISPLAY;

    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);

    int width = desc->width, height = desc->height;
    SDL_DisplayMode mode;
    if ((width <= 0 || height <= 0) && SDL_GetDesktopDisplayMode(0, &mode) == 0) {
        width = mode.w;
        height = mode.h;
    }
    Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_ALLOW_HIGHDPI;
    if (desc->fullscreen)
        flags |= SDL_WINDOW_FULLSCREEN_DESKTOP;
    sys.window = SDL_CreateWindow(desc->title ? desc->title : "Missing Mesh",
                                  SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                  width, height, flags);
    if (!sys.window)
        return SYS_NO_DISPLAY;
    sys.context = SDL_GL_CreateContext(sys.window);
    if (!sys.context)
        return SYS_NO_GL;
    /* Adaptive vsync where the driver has it, plain vsync otherwise. */
    if (SDL_GL_SetSwapInterval(-1) != 0)
        SDL_GL_SetSwapInterval(1);
    if (desc->fullscreen)
        SDL_ShowCursor(SDL_DISABLE);
    sys.counter_hz = SDL_GetPerformanceFrequency();
    sys.start_counter = SDL_GetPerformanceCounter();
    sys.quit_watched = sys_quit_watch_start();
    return SYS_OK;
}

void sys_close(void)
{
    if (!MM_DEV)
        return;
    sys_audio_stop();
    if (sys.context)
        SDL_GL_DeleteContext(sys.context);
    if (sys.window)
        SDL_DestroyWindow(sys.window);
    SDL_Quit();
    sys.context = 0;
    sys.window = 0;
}

void *sys_gl_proc(const char *name)
{
    return SDL_GL_GetProcAddress(name);
}

void sys_drawable_size(int *width, int *height)
{
    SDL_GL_GetDrawableSize(sys.window, width, height);
}

void sys_swap(void)
{
    SDL_GL_SwapWindow(sys.window);
}

#if MM_DEV
static sys_key sys_key_from_sdl(SDL_Keycode code)
{
    switch (code) {
    case SDLK_SPACE: return SYS_KEY_SPACE;
    case SDLK_LEFT: return SYS_KEY_LEFT;
    case SDLK_RIGHT: return SYS_KEY_RIGHT;
    case SDLK_UP: return SYS_KEY_UP;
    case SDLK_DOWN: return SYS_KEY_DOWN;
    case SDLK_HOME: return SYS_KEY_HOME;
    case SDLK_LEFTBRACKET: return SYS_KEY_BRACKET_LEFT;
    case SDLK_RIGHTBRACKET: return SYS_KEY_BRACKET_RIGHT;
    case SDLK_t: return SYS_KEY_T;
    default: return SYS_KEY_NONE;
    }
}
#endif

sys_input sys_poll(void)
{
    sys_input input = {.quit = sys_quit_signal() != 0};
    SDL_Event event;
    while (!sys.quit_watched && SDL_PollEvent(&event)) {
        if (sys_quit_is_event(&event))
            input.quit = true;
#if MM_DEV
        /* The release reacts to no key but those that quit. */
        if (event.type != SDL_KEYDOWN)
            continue;
        sys_key key = sys_key_from_sdl(event.key.keysym.sym);
        if (key != SYS_KEY_NONE && input.key_count < SYS_MAX_KEYS_PER_POLL)
            input.keys[input.key_count++] = key;
#endif
    }
    return input;
}

uint64_t sys_time_us(void)
{
    uint64_t ticks = SDL_GetPerformanceCounter() - sys.start_counter;
    return ticks / sys.counter_hz * 1000000u + ticks % sys.counter_hz * 1000000u / sys.counter_hz;
}

const char *sys_getenv(const char *name)
{
    return SDL_getenv(name);
}

static void SDLCALL sys_audio_trampoline(void *user, Uint8 *stream, int bytes)
{
    (void)user;
    sys.audio_callback((float *)stream, bytes / (int)(2 * sizeof(float)), sys.audio_user);
}

bool sys_audio_start(int sample_rate, sys_audio_callback callback, void *user)
{
    if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0)
        return false;
    SDL_AudioSpec want = {0}, have;
    want.freq = sample_rate;
    want.format = AUDIO_F32SYS;
    want.channels = 2;
    want.samples = 1024;
    want.callback = sys_audio_trampoline;
    sys.audio_callback = callback;
    sys.audio_user = user;
    /* No allowed changes: SDL converts, so the callback always sees the
     * rate and format the synth renders. */
    sys.audio = SDL_OpenAudioDevice(0, 0, &want, &have, 0);
    if (!sys.audio)
        return false;
    sys.audio_buffer_frames = have.samples;
    SDL_PauseAudioDevice(sys.audio, 0);
    return true;
}

void sys_audio_lock(void)
{
    if (sys.audio)
        SDL_LockAudioDevice(sys.audio);
}

void sys_audio_unlock(void)
{
    if (sys.audio)
        SDL_UnlockAudioDevice(sys.audio);
}

void sys_audio_pause(bool paused)
{
    if (sys.audio)
        SDL_PauseAudioDevice(sys.audio, paused);
}

int sys_audio_buffer_frames(void)
{
    return sys.audio_buffer_frames;
}

void sys_audio_stop(void)
{
    if (sys.audio)
        SDL_CloseAudioDevice(sys.audio);
    sys.audio = 0;
}
