/* bench_capture — how fast --capture films the intro on the current GL
   (llvmpipe on a machine without a GPU): film seconds per wall-clock second
   at 640x360 and 1280x720, H.264 as the party version, 30 fps, over the
   same span of the film (30-90 s: wilderness, the journey and its blizzard,
   the placeholder), in one process, and where the time goes, in ms per
   frame as the render loop sees it (capture.h's capture_timing): drawing
   (simulation and the frame's commands), the read-back's start (where the
   driver finishes the frame before it returns: llvmpipe does), collecting
   the frame before, handing it to the writer thread that feeds ffmpeg (0
   when the encoder keeps up), and the rest (precalc, the soundtrack, start
   and finish of ffmpeg). MM_BENCH_QUICK=1 films only its first 6 s.
   Skips (exit 0) without ffmpeg. */
#include "bench_util.h"
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "dev/capture.h"

#define SPAN_FROM_S 30.0
#define SPAN_S 60.0
#define QUICK_SPAN_S 6.0

int main(void)
{
    if (system("command -v ffmpeg >/dev/null") != 0) {
        puts("bench_capture: ffmpeg not installed, skipped");
        return 0;
    }
    static const int sizes[2][2] = {{640, 360}, {1280, 720}};
    const char *quick = getenv("MM_BENCH_QUICK");
    double span = quick && quick[0] == '1' ? QUICK_SPAN_S : SPAN_S;
    printf("capture %.0f-%.0f s, H.264, 30 fps\n", SPAN_FROM_S, SPAN_FROM_S + span);
    char path[64];
    snprintf(path, sizeof path, "/tmp/missing-mesh-bench-%d.mp4", (int)getpid());
    printf("%-10s %8s %10s   %s\n", "size", "wall s", "film s/s",
           "ms per frame: drawing  finishing  collecting  handing  (rest of the run, s)");
    for (int i = 0; i < 2; i++) {
        capture_desc desc = {.path = path,
                             .width = sizes[i][0],
                             .height = sizes[i][1],
                             .fps = 30,
                             .from_us = (int64_t)(SPAN_FROM_S * 1e6),
                             .to_us = (int64_t)((SPAN_FROM_S + span) * 1e6)};
        capture_timing timing = {0};
        desc.timing = &timing;
        double start = bench_seconds_now();
        int status = capture_run(&desc);
        double wall = bench_seconds_now() - start;
        remove(path);
        if (status != 0)
            return 1;
        double per_frame = timing.frames ? 1e3 / (double)timing.frames : 0;
        printf("%4dx%-5d %8.2f %10.3f   %21.1f %10.1f %11.1f %8.1f  (%.1f)\n", sizes[i][0], sizes[i][1], wall,
               span / wall, timing.drawing_s * per_frame, timing.starting_s * per_frame,
               timing.collecting_s * per_frame, timing.handing_s * per_frame,
               wall - timing.drawing_s - timing.starting_s - timing.collecting_s - timing.handing_s);
    }
    return 0;
}
