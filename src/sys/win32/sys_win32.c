/* sys_win32.c — the platform layer on the plain Win32 API: a window, a WGL
 * context, the keys, waveOut audio and the performance counter. No SDL:
 * the release imports only DLLs every Windows ships (kernel32, user32,
 * gdi32, opengl32, winmm, msvcrt). */
#include "sys/sys.h"

#include <stdlib.h>

#include "sys/win32/wgl_win32.h"
#include <mmreg.h>
#include <mmsystem.h>

/* Two device buffers: while one plays the other waits filled, which is
 * what the player's clock assumes ("the chunk just rendered and the one
 * before it are still queued"). */
#define SYS_AUDIO_BUFFERS 2
#define SYS_AUDIO_FRAMES 2048

static struct {
    HWND window;
    HDC dc;
    sys_desc desc;
    HANDLE window_ready;        /* set by the input thread once the window exists */
    /* Written by the input thread under input_lock, read by sys_poll. */
    CRITICAL_SECTION input_lock;
    bool quit;
    int key_count;
    sys_key keys[SYS_MAX_KEYS_PER_POLL];
    LARGE_INTEGER start_counter, counter_hz;
    /* audio */
    HWAVEOUT wave;
    HANDLE wave_done;           /* signalled by the device when a buffer played */
    HANDLE wave_thread;
    volatile LONG wave_stopping;
    CRITICAL_SECTION wave_lock;
    WAVEHDR headers[SYS_AUDIO_BUFFERS];
    float samples[SYS_AUDIO_BUFFERS][SYS_AUDIO_FRAMES * 2];
    sys_audio_callback audio_callback;
    void *audio_user;
} sys;

static sys_key sys_key_from_virtual(WPARAM code)
{
    switch (code) {
    case VK_SPACE: return SYS_KEY_SPACE;
    case VK_LEFT: return SYS_KEY_LEFT;
    case VK_RIGHT: return SYS_KEY_RIGHT;
    case VK_UP: return SYS_KEY_UP;
    case VK_DOWN: return SYS_KEY_DOWN;
    case VK_HOME: return SYS_KEY_HOME;
    case VK_OEM_4: return SYS_KEY_BRACKET_LEFT;
    case VK_OEM_6: return SYS_KEY_BRACKET_RIGHT;
    case 'T': return SYS_KEY_T;
    default: return SYS_KEY_NONE;
    }
}

/* ESC, Alt-F4 or the window's close. The release ends the process here
 * and now, whatever frame the main thread is drawing (it leaves every
 * resource to the exit anyway); the dev build lets the app's cleanup run.
 * The window is never destroyed: DestroyWindow costs seconds under Wine
 * without a window manager. */
static void sys_quit(void)
{
#if !MM_DEV
    TerminateProcess(GetCurrentProcess(), 0);
#endif
    EnterCriticalSection(&sys.input_lock);
    sys.quit = true;
    LeaveCriticalSection(&sys.input_lock);
}

static LRESULT CALLBACK sys_window_proc(HWND window, UINT message, WPARAM wparam, LPARAM lparam)
{
    switch (message) {
    case WM_CLOSE:
        sys_quit();
        return 0;
    case WM_SYSKEYDOWN:
        if (wparam == VK_F4) {
            sys_quit();
            return 0;
        }
        break;
    case WM_KEYDOWN: {
        if (wparam == VK_ESCAPE)
            sys_quit();
        sys_key key = sys_key_from_virtual(wparam);
        EnterCriticalSection(&sys.input_lock);
        if (key != SYS_KEY_NONE && sys.key_count < SYS_MAX_KEYS_PER_POLL)
            sys.keys[sys.key_count++] = key;
        LeaveCriticalSection(&sys.input_lock);
        return 0;
    }
    case WM_SETCURSOR:
        if (sys.desc.fullscreen && LOWORD(lparam) == HTCLIENT) {
            SetCursor(0);
            return TRUE;
        }
        break;
    }
    return DefWindowProcA(window, message, wparam, lparam);
}

/* The input thread: it owns the window and waits for its messages, so a
 * key is seen the moment it comes, not after the frame being drawn. */
static DWORD WINAPI sys_input_thread(void *unused)
{
    const sys_desc *desc = &sys.desc;
    int width = desc->width, height = desc->height;
    if (width <= 0 || height <= 0 || desc->fullscreen) {
        width = GetSystemMetrics(SM_CXSCREEN);
        height = GetSystemMetrics(SM_CYSCREEN);
    }
    DWORD style = WS_POPUP | WS_VISIBLE;
    int x = 0, y = 0;
    if (!desc->fullscreen) {
        style = WS_OVERLAPPEDWINDOW | WS_VISIBLE;
        RECT frame = {0, 0, width, height};
        AdjustWindowRect(&frame, style, FALSE);
        width = frame.right - frame.left;
        height = frame.bottom - frame.top;
        x = y = CW_USEDEFAULT;
    }
    sys.window = wgl_window_create(style, x, y, width, height, desc->title ? desc->title : "Missing Mesh",
                                   sys_window_proc, desc->fullscreen ? 0 : LoadCursorA(0, (LPCSTR)IDC_ARROW));
    if (sys.window) {
        if (desc->fullscreen)
            ShowCursor(FALSE);
        SetForegroundWindow(sys.window);
    }
    SetEvent(sys.window_ready);
    MSG message;
    while (sys.window && GetMessageA(&message, 0, 0, 0) > 0) {
        TranslateMessage(&message);
        DispatchMessageA(&message);
    }
    return 0;
}

sys_result sys_open(const sys_desc *desc)
{
    /* Without this Windows scales the window and reports a smaller
     * desktop on high-DPI screens. */
    SetProcessDPIAware();
    sys.desc = *desc;
    InitializeCriticalSection(&sys.input_lock);
    sys.window_ready = CreateEventA(0, TRUE, FALSE, 0);
    if (!CreateThread(0, 0, sys_input_thread, 0, 0, 0))
        return SYS_NO_DISPLAY;
    WaitForSingleObject(sys.window_ready, INFINITE);
    if (!sys.window)
        return SYS_NO_DISPLAY;
    /* The context is the main thread's: it draws, the input thread only
     * listens. */
    sys.dc = GetDC(sys.window);
    if (!wgl_context_create(sys.dc))
        return SYS_NO_GL;
    QueryPerformanceFrequency(&sys.counter_hz);
    QueryPerformanceCounter(&sys.start_counter);
    return SYS_OK;
}

void sys_close(void)
{
    sys_audio_stop();
    /* The context and the window go with the process (see sys_quit). */
}

/* Windows has no SIGTERM for a GUI program: a quit is a key or the close
 * button, and ends with 0 (the dev build's Ctrl-C is its own line). */
int sys_quit_status(void)
{
    return 0;
}

void *sys_gl_proc(const char *name)
{
    return wgl_proc(name);
}

void sys_drawable_size(int *width, int *height)
{
    RECT client;
    GetClientRect(sys.window, &client);
    *width = client.right;
    *height = client.bottom;
}

void sys_swap(void)
{
    SwapBuffers(sys.dc);
}

sys_input sys_poll(void)
{
    EnterCriticalSection(&sys.input_lock);
    sys_input input = {.quit = sys.quit, .key_count = sys.key_count};
    for (int i = 0; i < sys.key_count; i++)
        input.keys[i] = sys.keys[i];
    sys.key_count = 0;
    LeaveCriticalSection(&sys.input_lock);
    return input;
}

uint64_t sys_time_us(void)
{
    LARGE_INTEGER now;
    QueryPerformanceCounter(&now);
    uint64_t ticks = (uint64_t)(now.QuadPart - sys.start_counter.QuadPart);
    uint64_t hz = (uint64_t)sys.counter_hz.QuadPart;
    return ticks / hz * 1000000u + ticks % hz * 1000000u / hz;
}

const char *sys_getenv(const char *name)
{
    return getenv(name);
}

/* ------------------------------------------------------------ audio */

static void sys_audio_fill(WAVEHDR *header)
{
    EnterCriticalSection(&sys.wave_lock);
    sys.audio_callback((float *)header->lpData, SYS_AUDIO_FRAMES, sys.audio_user);
    LeaveCriticalSection(&sys.wave_lock);
    waveOutWrite(sys.wave, header, sizeof *header);
}

/* The audio thread: refills each buffer the device has finished with. */
static DWORD WINAPI sys_audio_thread(void *unused)
{
    while (!sys.wave_stopping) {
        WaitForSingleObject(sys.wave_done, INFINITE);
        for (int i = 0; i < SYS_AUDIO_BUFFERS && !sys.wave_stopping; i++)
            if (sys.headers[i].dwFlags & WHDR_DONE)
                sys_audio_fill(&sys.headers[i]);
    }
    return 0;
}

bool sys_audio_start(int sample_rate, sys_audio_callback callback, void *user)
{
    WAVEFORMATEX format = {
        .wFormatTag = WAVE_FORMAT_IEEE_FLOAT,
        .nChannels = 2,
        .nSamplesPerSec = (DWORD)sample_rate,
        .nAvgBytesPerSec = (DWORD)sample_rate * 2 * sizeof(float),
        .nBlockAlign = 2 * sizeof(float),
        .wBitsPerSample = 8 * sizeof(float),
    };
    sys.wave_done = CreateEventA(0, FALSE, FALSE, 0);
    if (waveOutOpen(&sys.wave, WAVE_MAPPER, &format, (DWORD_PTR)sys.wave_done, 0, CALLBACK_EVENT) !=
        MMSYSERR_NOERROR) {
        sys.wave = 0;
        return false;
    }
    InitializeCriticalSection(&sys.wave_lock);
    sys.audio_callback = callback;
    sys.audio_user = user;
    sys.wave_stopping = 0;
    for (int i = 0; i < SYS_AUDIO_BUFFERS; i++) {
        sys.headers[i] = (WAVEHDR){.lpData = (LPSTR)sys.samples[i], .dwBufferLength = sizeof sys.samples[i]};
        waveOutPrepareHeader(sys.wave, &sys.headers[i], sizeof sys.headers[i]);
        sys_audio_fill(&sys.headers[i]);
    }
    sys.wave_thread = CreateThread(0, 0, sys_audio_thread, 0, 0, 0);
    return true;
}

void sys_audio_lock(void)
{
    if (sys.wave)
        EnterCriticalSection(&sys.wave_lock);
}

void sys_audio_unlock(void)
{
    if (sys.wave)
        LeaveCriticalSection(&sys.wave_lock);
}

void sys_audio_pause(bool paused)
{
    if (sys.wave)
        (paused ? waveOutPause : waveOutRestart)(sys.wave);
}

int sys_audio_buffer_frames(void)
{
    return SYS_AUDIO_FRAMES;
}

void sys_audio_stop(void)
{
    if (!sys.wave)
        return;
    sys.wave_stopping = 1;
    SetEvent(sys.wave_done);
    WaitForSingleObject(sys.wave_thread, INFINITE);
    waveOutReset(sys.wave);
    waveOutClose(sys.wave);
    sys.wave = 0;
}
