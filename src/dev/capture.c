/* pipe2 (close-on-exec pipes) is a GNU/BSD extension. */
#define _GNU_SOURCE
#include "config.h"

#if MM_DEV
#include "dev/capture.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "film/film.h"
#include "film/soundtrack.h"
#include "dev/still.h"

#define CAPTURE_AUDIO_CHUNK 4096
#define CAPTURE_PROGRESS_INTERVAL_S 0.25

extern char **environ;

static volatile sig_atomic_t capture_signal;

static void capture_on_signal(int signal_number)
{
    capture_signal = signal_number;
}

static double seconds_now(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)now.tv_sec + (double)now.tv_nsec * 1e-9;
}

static int capture_fail(const char *what, const char *detail)
{
    fprintf(stderr, MM_ERROR_PREFIX "%s%s%s\n", what, detail ? ": " : "", detail ? detail : "");
    return 1;
}

/* ffmpeg somewhere on PATH, as posix_spawnp would find it. */
static int ffmpeg_on_path(void)
{
    const char *path = getenv("PATH");
    if (!path)
        return 0;
    char candidate[4096];
    while (*path) {
        size_t n = strcspn(path, ":");
        snprintf(candidate, sizeof candidate, "%.*s/ffmpeg", (int)n, path);
        if (n && access(candidate, X_OK) == 0)
            return 1;
        path += n + (path[n] == ':');
    }
    return 0;
}

/* The soundtrack of the span as raw 32-bit float stereo, which ffmpeg reads
 * as its second input. Returns 0 on success. */
static int write_audio(const char *path, int64_t first_frame, int64_t frames)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -1;
    static soundtrack track;
    static float chunk[CAPTURE_AUDIO_CHUNK * 2];
    soundtrack_seek(&track, first_frame);
    for (int64_t done = 0; done < frames && !capture_signal;) {
        int n = frames - done < CAPTURE_AUDIO_CHUNK ? (int)(frames - done) : CAPTURE_AUDIO_CHUNK;
        soundtrack_render(&track, chunk, n);
        if (fwrite(chunk, sizeof(float) * 2, (size_t)n, f) != (size_t)n)
            break;
        done += n;
        if (done == frames)
            return fclose(f);
    }
    fclose(f);
    return -1;
}

static pid_t spawn_ffmpeg(const capture_desc *desc, const char *audio_path, const char *out_path, int *video_fd)
{
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0)
        return -1;
    char size[32], rate[16], audio_rate[16];
    snprintf(size, sizeof size, "%dx%d", desc->width, desc->height);
    snprintf(rate, sizeof rate, "%d", desc->fps);
    snprintf(audio_rate, sizeof audio_rate, "%d", SOUNDTRACK_SAMPLE_RATE);
    size_t n = strlen(desc->path);
    int lossless = n > 4 && strcmp(desc->path + n - 4, ".mkv") == 0;
    /* The .part name hides the format from ffmpeg, so name it. */
    char *const lossy[] = {"-c:v", "libx264", "-preset", "veryfast", "-crf", "18", "-pix_fmt", "yuv420p",
                           "-c:a", "aac", "-b:a", "192k", "-movflags", "+faststart", "-f", "mp4", 0};
    char *const exact[] = {"-c:v", "ffv1", "-pix_fmt", "bgr0", "-c:a", "flac", "-f", "matroska", 0};
    char *argv[64] = {"ffmpeg", "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                      "-f", "rawvideo", "-pix_fmt", "rgba", "-s", size, "-r", rate, "-i", "pipe:0",
                      "-f", "f32le", "-ar", audio_rate, "-ac", "2", "-i", (char *)audio_path,
                      "-map", "0:v", "-map", "1:a"};
    int argc = 28;
    for (char *const *a = lossless ? exact : lossy; *a; a++)
        argv[argc++] = *a;
    argv[argc++] = (char *)out_path;
    argv[argc] = 0;

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
    pid_t pid = -1;
    int error = posix_spawnp(&pid, "ffmpeg", &actions, 0, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[0]);
    if (error) {
        close(fds[1]);
        return -1;
    }
    *video_fd = fds[1];
    return pid;
}

static int write_all(int fd, const uint8_t *bytes, size_t size)
{
    while (size) {
        ssize_t n = write(fd, bytes, size);
        if (n < 0 && errno == EINTR && !capture_signal)
            continue;
        if (n <= 0)
            return -1;
        bytes += n;
        size -= (size_t)n;
    }
    return 0;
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
    if (!ffmpeg_on_path())
        return capture_fail("ffmpeg not found on PATH; install it with: sudo apt-get install ffmpeg", 0);

    char part_path[4096], audio_path[4096];
    snprintf(part_path, sizeof part_path, "%s.part", desc->path);
    snprintf(audio_path, sizeof audio_path, "%s.audio-XXXXXX", desc->path);
    int audio_fd = mkstemp(audio_path);
    if (audio_fd < 0)
        return capture_fail("cannot create a file next to", desc->path);
    close(audio_fd);

    struct sigaction action = {0}, old_int, old_term, old_pipe;
    action.sa_handler = capture_on_signal;
    sigaction(SIGINT, &action, &old_int);
    sigaction(SIGTERM, &action, &old_term);
    sigaction(SIGPIPE, &action, &old_pipe);
    capture_signal = 0;

    int64_t span_us = desc->to_us - desc->from_us;
    int64_t frames = span_us * desc->fps / 1000000;
    int64_t first_audio = soundtrack_frame_at(desc->from_us);
    int64_t audio_frames = frames * SOUNDTRACK_SAMPLE_RATE / desc->fps;
    int status = 1;
    static film_gpu gpu;
    static film_world world;
    gfx_target target = {0};
    uint8_t *pixels = malloc((size_t)desc->width * desc->height * 4);
    pid_t ffmpeg = -1;
    int video_fd = -1;

    if (write_audio(audio_path, first_audio, audio_frames) != 0) {
        capture_fail("cannot write the soundtrack next to", desc->path);
    } else if (!still_open_film(&gpu)) {
    } else if (!pixels || !gfx_target_create(&target, desc->width, desc->height)) {
        capture_fail("cannot create an offscreen framebuffer of that size", 0);
    } else if ((ffmpeg = spawn_ffmpeg(desc, audio_path, part_path, &video_fd)) < 0) {
        capture_fail("cannot start ffmpeg", strerror(errno));
    } else {
        double started = seconds_now(), shown = 0;
        int64_t k = 0;
        for (; k < frames && !capture_signal; k++) {
            /* Exact film time of frame k, in whole microseconds as --still
             * rounds it. */
            int64_t t_us = desc->from_us + (int64_t)((double)k * 1e6 / desc->fps + 0.5);
            film_world_advance(&world, t_us);
            film_draw(&gpu, &world, t_us, desc->width, desc->height);
            gfx_target_read(&target, pixels);
            glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
            if (write_all(video_fd, pixels, (size_t)desc->width * desc->height * 4) != 0)
                break;
            if (seconds_now() - shown > CAPTURE_PROGRESS_INTERVAL_S) {
                show_progress(k + 1, frames, started, 0);
                shown = seconds_now();
            }
        }
        close(video_fd);
        if (capture_signal || k < frames)
            kill(ffmpeg, SIGTERM);
        int ffmpeg_status = 0;
        while (waitpid(ffmpeg, &ffmpeg_status, 0) < 0 && errno == EINTR) {
        }
        show_progress(k, frames, started, 1);
        if (capture_signal) {
            status = 128 + capture_signal;
            fprintf(stderr, MM_ERROR_PREFIX "capture interrupted; nothing written to %s\n", desc->path);
        } else if (k < frames || !WIFEXITED(ffmpeg_status) || WEXITSTATUS(ffmpeg_status) != 0) {
            capture_fail("ffmpeg failed; nothing written to", desc->path);
        } else if (rename(part_path, desc->path) != 0) {
            capture_fail("cannot rename the finished capture to", desc->path);
        } else {
            status = 0;
        }
    }
    if (status != 0)
        remove(part_path);
    remove(audio_path);
    free(pixels);
    if (target.framebuffer)
        gfx_target_free(&target);
    still_close_film(&gpu);
    sigaction(SIGINT, &old_int, 0);
    sigaction(SIGTERM, &old_term, 0);
    sigaction(SIGPIPE, &old_pipe, 0);
    return status;
}
#endif
