/* sys_web.c — the platform layer in a browser (Emscripten, WebGL2, Web Audio).
 *
 * The page (web/page.html) owns the canvas, the click that starts sound,
 * fullscreen and the "play again" line; it hands this file an AudioContext
 * that already runs (Module.audio) and calls main. sys_run then returns at
 * once: the browser's animation frames call the app's frame, as the other
 * platforms' loops do, and Module.onEnd tells the page when the app is done.
 *
 * Sound: the page's main thread is the only thread, and a slow frame
 * (software WebGL: ~200 ms) blocks it. So each frame first renders the
 * synth ahead into AudioBuffers scheduled back to back on the audio clock,
 * until SYS_WEB_AUDIO_LEAD_S seconds are queued; a frame shorter than the
 * lead cannot starve the speaker. Where one does, the next buffer starts
 * late, Module.underruns counts it and Module.audioGaps sums the silence
 * (seconds of audio clock that carried no soundtrack).
 */
#include "sys/sys.h"

#include <emscripten/emscripten.h>
#include <emscripten/html5.h>

#define SYS_WEB_AUDIO_CHUNK_FRAMES 4096
#define SYS_WEB_AUDIO_LEAD_S 2.0
#define SYS_WEB_GETENV_MAX 256

static struct {
    sys_app_desc app;
    EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context;
    double start_ms;
    bool audio;
    int audio_rate;
    int audio_lead_frames;      /* queued beyond the heard sample at the last callback */
    sys_audio_callback audio_callback;
    void *audio_user;
    float audio_chunk[2 * SYS_WEB_AUDIO_CHUNK_FRAMES];
} sys;

/* Sizes the canvas's pixels to its letterboxed CSS box (the page's style
 * keeps 16:9), unless the page fixed them (?size=WxH). */
EM_JS(void, sys_web_fit_canvas, (void), {
    var canvas = Module.canvas;
    if (Module.fixedSize)
        return;
    var ratio = window.devicePixelRatio || 1;
    var width = Math.round(canvas.clientWidth * ratio), height = Math.round(canvas.clientHeight * ratio);
    if (width > 0 && canvas.width != width)
        canvas.width = width;
    if (height > 0 && canvas.height != height)
        canvas.height = height;
});

EM_JS(int, sys_web_quit_requested, (void), { return Module.quit ? 1 : 0; });

EM_JS(void, sys_web_ended, (void), { if (Module.onEnd) Module.onEnd(); });

/* A URL query parameter stands for an environment variable (?MM_FILM_END=10). */
EM_JS(int, sys_web_query, (const char *name, char *value, int size), {
    var found = new URLSearchParams(location.search).get(UTF8ToString(name));
    if (found === null)
        return 0;
    stringToUTF8(found, value, size);
    return 1;
});

sys_result sys_open(const sys_desc *desc)
{
    (void)desc;
    sys_web_fit_canvas();
    EmscriptenWebGLContextAttributes attributes;
    emscripten_webgl_init_context_attributes(&attributes);
    attributes.majorVersion = 2;
    attributes.minorVersion = 0;
    attributes.alpha = false;
    attributes.depth = true;
    attributes.stencil = false;
    attributes.antialias = false;
    attributes.premultipliedAlpha = false;
    /* The last frame stays on the canvas when the film ends. */
    attributes.preserveDrawingBuffer = true;
    sys.context = emscripten_webgl_create_context("#canvas", &attributes);
    if (sys.context <= 0)
        return SYS_NO_GL;
    emscripten_webgl_make_context_current(sys.context);
    sys.start_ms = emscripten_get_now();
    return SYS_OK;
}

/* The context stays: the last frame holds on the canvas after the film,
 * and the page gives the next play a canvas of its own. */
void sys_close(void)
{
    sys_audio_stop();
}

/* A page has no signals: a quit is Escape or leaving fullscreen, and the
 * page's status is always 0. */
int sys_quit_status(void)
{
    return 0;
}

void *sys_gl_proc(const char *name)
{
    /* Never asked: gfx/gl.h calls Emscripten's GL functions directly. */
    (void)name;
    return 0;
}

void sys_drawable_size(int *width, int *height)
{
    emscripten_webgl_get_drawing_buffer_size(sys.context, width, height);
}

void sys_swap(void)
{
    /* The browser presents the canvas when the animation frame returns. */
}

sys_input sys_poll(void)
{
    sys_input input = {0};
    /* Escape, or leaving fullscreen (which is how a browser takes Escape). */
    input.quit = sys_web_quit_requested();
    return input;
}

uint64_t sys_time_us(void)
{
    return (uint64_t)((emscripten_get_now() - sys.start_ms) * 1000.0);
}

const char *sys_getenv(const char *name)
{
    static char value[SYS_WEB_GETENV_MAX];
    return sys_web_query(name, value, sizeof value) ? value : 0;
}

/* ---------------------------------------------------------------- audio */

/* Seconds queued beyond the sample being heard now: the audio clock's time
 * less the output's latency is the heard sample. */
EM_JS(double, sys_web_audio_ahead, (void), {
    var a = Module.audio;
    return Module.audioNext - (a.currentTime - (a.outputLatency || 0));
});

/* Plays `frames` interleaved stereo frames right after the ones queued. */
EM_JS(void, sys_web_audio_queue, (const float *stereo, int frames, int rate), {
    var a = Module.audio, buffer = a.createBuffer(2, frames, rate);
    var left = buffer.getChannelData(0), right = buffer.getChannelData(1), at = stereo >> 2;
    for (var i = 0; i < frames; i++) {
        left[i] = HEAPF32[at + 2 * i];
        right[i] = HEAPF32[at + 2 * i + 1];
    }
    var source = a.createBufferSource();
    source.buffer = buffer;
    source.connect(Module.audioOut);
    /* Behind the clock: the speaker ran dry before this buffer came. */
    if (Module.audioNext < a.currentTime) {
        Module.underruns++;
        Module.audioGaps += a.currentTime + 0.05 - Module.audioNext;
        Module.audioNext = a.currentTime + 0.05;
    }
    source.start(Module.audioNext);
    Module.audioNext += frames / rate;
});

EM_JS(int, sys_web_audio_open, (double lead), {
    var a = Module.audio;
    if (!a || a.state != "running")
        return 0;
    Module.audioLead = lead;
    Module.audioOut = a.createGain();
    Module.audioOut.connect(a.destination);
    Module.audioNext = Module.audioStart = a.currentTime + 0.05;
    Module.underruns = Module.audioGaps = 0;
    return 1;
});

EM_JS(void, sys_web_audio_close, (void), {
    if (Module.audioOut)
        Module.audioOut.disconnect();
    Module.audioOut = 0;
});

EM_JS(void, sys_web_audio_suspend, (int paused), {
    if (paused)
        Module.audio.suspend();
    else
        Module.audio.resume();
});

/* Renders until the lead is queued. The player reads the lead as two
 * device buffers (the chunk just rendered and the one before it, as SDL
 * queues them), so sys_audio_buffer_frames is half of it. */
static void sys_web_audio_pump(void)
{
    if (!sys.audio)
        return;
    double ahead;
    while ((ahead = sys_web_audio_ahead()) < SYS_WEB_AUDIO_LEAD_S) {
        sys.audio_callback(sys.audio_chunk, SYS_WEB_AUDIO_CHUNK_FRAMES, sys.audio_user);
        sys_web_audio_queue(sys.audio_chunk, SYS_WEB_AUDIO_CHUNK_FRAMES, sys.audio_rate);
        sys.audio_lead_frames = (int)(sys_web_audio_ahead() * sys.audio_rate);
    }
}

bool sys_audio_start(int sample_rate, sys_audio_callback callback, void *user)
{
    if (!sys_web_audio_open(SYS_WEB_AUDIO_LEAD_S))
        return false;
    sys.audio_rate = sample_rate;
    sys.audio_callback = callback;
    sys.audio_user = user;
    /* The first buffers go out on the next frame, after the player has
     * moved the soundtrack to the film's start. */
    sys.audio = true;
    return true;
}

void sys_audio_stop(void)
{
    if (sys.audio)
        sys_web_audio_close();
    sys.audio = false;
}

/* One thread: the callback runs only inside sys_web_audio_pump. */
void sys_audio_lock(void)
{
}

void sys_audio_unlock(void)
{
}

void sys_audio_pause(bool paused)
{
    if (sys.audio)
        sys_web_audio_suspend(paused);
}

int sys_audio_buffer_frames(void)
{
    return sys.audio_lead_frames / 2;
}

/* ---------------------------------------------------------------- the loop */

static EM_BOOL sys_web_frame(double time_ms, void *user)
{
    (void)time_ms;
    (void)user;
    sys_web_fit_canvas();
    sys_web_audio_pump();
    sys_input input = sys_poll();
    if (sys.app.frame(&input, sys.app.user))
        return EM_TRUE;
    sys.app.cleanup(sys.app.user);
    sys_close();
    sys_web_ended();
    return EM_FALSE;
}

sys_result sys_run(const sys_app_desc *app)
{
    sys_result opened = sys_open(&app->window);
    if (opened != SYS_OK) {
        sys_close();
        return opened;
    }
    /* The caller's description lives on its stack, which is gone by the
     * first animation frame. */
    sys.app = *app;
    if (!app->init(app->user)) {
        app->cleanup(app->user);
        sys_close();
        sys_web_ended();
        return SYS_OK;
    }
    emscripten_request_animation_frame_loop(sys_web_frame, 0);
    return SYS_OK;
}
