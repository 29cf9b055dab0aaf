#include "config.h"

#if MM_DEV
#include "dev/capture.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/soundtrack.h"
#include "dev/still.h"
#include "sys/dev.h"

#define CAPTURE_AUDIO_CHUNK 4096
#define CAPTURE_PROGRESS_INTERVAL_S 0.25

static double seconds_now(void)
{
    return (double)sys_clock_us() * 1e-6;
}

static int capture_fail(const char *what, const char *detail)
{
    fprintf(stderr, MM_ERROR_PREFIX "%s%s%s\n", what, detail ? ": " : "", detail ? detail : "");
    return 1;
}

/* The soundtrack of the span as raw 32-bit float stereo, which ffmpeg reads
 * as its second input. Returns 0 on success. */
static int write_audio(const char *path, int64_t first_frame, int64_t frames)
{
    sys_file *f = sys_file_create(path);
    if (!f)
        return -1;
    static soundtrack track;
    static float chunk[CAPTURE_AUDIO_CHUNK * 2];
    soundtrack_seek(&track, first_frame);
    for (int64_t done = 0; done < frames && !sys_interrupted();) {
        int n = frames - done < CAPTURE_AUDIO_CHUNK ? (int)(frames - done) : CAPTURE_AUDIO_CHUNK;
        soundtrack_render(&track, chunk, n);
        if (!sys_file_write(f, chunk, sizeof(float) * 2 * (size_t)n))
            break;
        done += n;
        if (done == frames)
            return sys_file_publish(f) ? 0 : -1;
    }
    sys_file_discard(f);
    return -1;
}

static sys_process *spawn_ffmpeg(const capture_desc *desc, const char *audio_path, const char *out_path)
{
    char size[32], rate[16], audio_rate[16];
    snprintf(size, sizeof size, "%dx%d", desc->width, desc->height);
    snprintf(rate, sizeof rate, "%d", desc->fps);
    snprintf(audio_rate, sizeof audio_rate, "%d", SOUNDTRACK_SAMPLE_RATE);
    size_t n = strlen(desc->path);
    int lossless = n > 4 && strcmp(desc->path + n - 4, ".mkv") == 0;
    /* The .part name hides the format from ffmpeg, so name it. x264's
     * superfast preset: on a machine without a GPU the encoder shares the
     * cores with the software renderer, and veryfast took 1.4 times its CPU
     * (1280x720 over 30-90 s: 0.46 -> 0.51 film seconds a second; CRF 18
     * keeps the picture). */
    char *const lossy[] = {"-c:v", "libx264", "-preset", "superfast", "-crf", "18", "-pix_fmt", "yuv420p",
                           "-c:a", "aac", "-b:a", "192k", "-movflags", "+faststart", "-f", "mp4", 0};
    char *const exact[] = {"-c:v", "ffv1", "-pix_fmt", "bgr0", "-c:a", "flac", "-f", "matroska", 0};
    /* rgb0: the fourth byte of a pixel is padding (see gfx_readback_collect). */
    char *argv[64] = {"ffmpeg", "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                      "-f", "rawvideo", "-pix_fmt", "rgb0", "-s", size, "-r", rate, "-i", "pipe:0",
                      "-f", "f32le", "-ar", audio_rate, "-ac", "2", "-i", (char *)audio_path,
                      "-map", "0:v", "-map", "1:a"};
    int argc = 28;
    for (char *const *a = lossless ? exact : lossy; *a; a++)
        argv[argc++] = *a;
    argv[argc++] = (char *)out_path;
    argv[argc] = 0;

    return sys_process_start(argv);
}

static void show_progress(int64_t done, int64_t total, double started, int final)
{
    double elapsed = seconds_now() - started, speed = elapsed > 0 ? done / elapsed : 0;
    double left = speed > 0 ? (total - done) / speed : 0;
    fprintf(stderr, "\rcapture: frame %lld/%lld (%3d%%)  %.1f frames/s  %d:%02d left ", (long long)done,
            (long long)total, total ? (int)(done * 100 / total) : 100, speed, (int)left / 60, (int)left % 60);
    if (final)
        fputc('\n', stderr);
}

int capture_run(const capture_desc *desc)
{
    if (!sys_program_on_path("ffmpeg"))
        return capture_fail("ffmpeg not found on PATH; install it with: sudo apt-get install ffmpeg", 0);

    char part_path[4096], audio_path[4096];
    snprintf(part_path, sizeof part_path, "%s.part", desc->path);
    if (!sys_temp_file(desc->path, audio_path, sizeof audio_path))
        return capture_fail("cannot create a file next to", desc->path);
    sys_interrupts_watch(true);

    int64_t span_us = desc->to_us - desc->from_us;
    int64_t frames = span_us * desc->fps / 1000000;
    int64_t first_audio = soundtrack_frame_at(desc->from_us);
    int64_t audio_frames = frames * SOUNDTRACK_SAMPLE_RATE / desc->fps;
    int status = 1;
    static still_session session;
    static gfx_readback readback;
    bool reading = false;
    sys_process *ffmpeg = 0;
    size_t frame_bytes = (size_t)desc->width * (size_t)desc->height * 4;
    uint8_t *staging = 0;

    if (write_audio(audio_path, first_audio, audio_frames) != 0) {
        capture_fail("cannot write the soundtrack next to", desc->path);
    } else if (!still_open(&session, desc->width, desc->height)) {
    } else if (!(ffmpeg = spawn_ffmpeg(desc, audio_path, part_path))) {
        capture_fail("cannot start ffmpeg", strerror(errno));
    } else if (!(staging = malloc(2 * frame_bytes))) {
        capture_fail("out of memory for", desc->path);
        sys_process_finish(ffmpeg, true);
    } else {
        /* Three stages overlap: frame k is drawn while the renderer still
         * finishes frame k-1 (read back through a pixel-pack buffer) and a
         * writer thread feeds frame k-2 to ffmpeg; the two staging buffers
         * take turns. */
        gfx_readback_create(&readback, desc->width, desc->height);
        reading = true;
        capture_timing timing = {0};
        double started = seconds_now(), shown = 0;
        int64_t written = 0; /* frames handed to the writer */
        bool handed = true;
        for (int64_t k = 0; k <= frames && handed && !sys_interrupted(); k++) {
            double at = seconds_now();
            if (k < frames) {
                /* Exact film time of frame k, in whole microseconds as
                 * --still rounds it. */
                int64_t t_us = desc->from_us + (int64_t)((double)k * 1e6 / desc->fps + 0.5);
                still_draw(&session, t_us, -1);
                double commands = seconds_now();
                timing.drawing_s += commands - at;
                gfx_readback_start(&readback, &session.target);
                at = seconds_now();
                timing.starting_s += at - commands;
            }
            double drawn = at;
            if (k == 0)
                continue;
            uint8_t *frame = staging + (size_t)(k & 1) * frame_bytes;
            gfx_readback_collect(&readback, frame);
            double collected = seconds_now();
            handed = sys_process_write_async(ffmpeg, frame, frame_bytes);
            written += handed;
            timing.collecting_s += collected - drawn;
            timing.handing_s += seconds_now() - collected;
            if (seconds_now() - shown > CAPTURE_PROGRESS_INTERVAL_S) {
                show_progress(k, frames, started, 0);
                shown = seconds_now();
            }
        }
        double flushing = seconds_now();
        if (!sys_process_flush(ffmpeg) && written == frames)
            written--;
        timing.handing_s += seconds_now() - flushing;
        int ffmpeg_status = sys_process_finish(ffmpeg, sys_interrupted() || written < frames);
        show_progress(written, frames, started, 1);
        timing.frames = written;
        timing.total_s = seconds_now() - started;
        fprintf(stderr,
                "capture: %.1f s drawing, %.1f s starting read-backs, %.1f s collecting frames, %.1f s handing them "
                "to ffmpeg\n",
                timing.drawing_s, timing.starting_s, timing.collecting_s, timing.handing_s);
        if (desc->timing)
            *desc->timing = timing;
        if (sys_interrupted()) {
            status = 128 + sys_interrupted();
            fprintf(stderr, MM_ERROR_PREFIX "capture interrupted; nothing written to %s\n", desc->path);
        } else if (written < frames || ffmpeg_status != 0) {
            capture_fail("ffmpeg failed; nothing written to", desc->path);
        } else if (!sys_file_rename(part_path, desc->path)) {
            capture_fail("cannot rename the finished capture to", desc->path);
        } else {
            status = 0;
        }
    }
    if (reading)
        gfx_readback_free(&readback);
    free(staging);
    if (status != 0)
        sys_file_remove(part_path);
    sys_file_remove(audio_path);
    still_close(&session);
    sys_interrupts_watch(false);
    return status;
}
#endif
