/* capture.h — the film to a video file, frame-exact, with its soundtrack.
 *
 *     capture_desc desc = {.path = "film.mp4", .width = 1920, .height = 1080,
 *                          .fps = 60, .from_us = 0, .to_us = end};
 *     int status = capture_run(&desc);
 *
 * Renders offline (no display, any speed): frame k shows film time
 * from + k / fps, exactly as --still shows it. Frames go through a pipe to
 * ffmpeg, never to files; the soundtrack for exactly the same span is
 * rendered first and muxed in. ".mp4" gives H.264 (yuv420p) + AAC; ".mkv"
 * gives lossless FFV1 + FLAC, which the tests compare pixel for pixel.
 * The file appears under its name only when complete: until then it is
 * PATH.part, removed on failure or on SIGINT / SIGTERM.
 */
#ifndef MM_DEV_CAPTURE_H
#define MM_DEV_CAPTURE_H

#include <stdint.h>

/* Where a capture's time went, in seconds over all frames, as the render
 * loop sees it: drawing (the simulation and making the frame's commands),
 * starting the frame's read-back (the renderer finishing it, where the
 * driver does that before the call returns), collecting the frame before
 * (waiting for its read-back and copying it out), handing it over (waiting
 * for the writer thread to take it: ffmpeg slower than the renderer). */
typedef struct capture_timing {
    int64_t frames;
    double drawing_s, starting_s, collecting_s, handing_s, total_s;
} capture_timing;

typedef struct capture_desc {
    const char *path;       /* ends in .mp4 or .mkv */
    int width, height;
    int fps;
    int64_t from_us, to_us;
    capture_timing *timing; /* 0, or filled in when the capture ends */
} capture_desc;

/* Returns the process exit status: 0 done, 1 failed (said on stderr),
 * 128 + signal when interrupted. */
int capture_run(const capture_desc *desc);

#endif
