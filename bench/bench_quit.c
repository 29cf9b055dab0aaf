/* bench_quit — how fast the packed release ends when asked: from the event
   sent (Escape, Alt-F4, a window close request, SIGTERM, SIGINT) to the
   process gone, on Xvfb screens of 640x480, 1280x720 and 1920x1080 with no
   window manager, 3 runs per method and size; prints the median and the
   maximum. The goal is < 100 ms at every size. Skips (exit 0) without Xvfb. */
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "../tests/release_driver.h"

#define RUNS 3
#define SETTLE_S 2.0

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(void)
{
    if (system("command -v Xvfb >/dev/null") != 0) {
        puts("bench_quit: Xvfb not installed, skipped");
        return 0;
    }
    const char *build = getenv("MM_BUILD");
    char release[512], temp_dir[64];
    snprintf(release, sizeof release, "%s/missing-mesh", build && build[0] ? build : "build");
    snprintf(temp_dir, sizeof temp_dir, "/tmp/missing-mesh-bench-quit-%d", (int)getpid());
    mkdir(temp_dir, 0700);
    static const int sizes[3][2] = {{640, 480}, {1280, 720}, {1920, 1080}};
    int status = 0;
    printf("%-10s %-13s %10s %10s\n", "screen", "quit by", "median ms", "max ms");
    for (int s = 0; s < 3 && status == 0; s++) {
        driver_screen screen;
        if (!driver_screen_start(&screen, sizes[s][0], sizes[s][1])) {
            fprintf(stderr, "bench_quit: Xvfb did not start\n");
            return 1;
        }
        for (int method = 0; method < DRIVER_METHOD_COUNT && status == 0; method++) {
            double ms[RUNS];
            for (int run_index = 0; run_index < RUNS; run_index++) {
                driver_run run;
                driver_release_start(&run, &screen, release, temp_dir);
                bool started = driver_wait_for_window(&run, &screen, SETTLE_S);
                ms[run_index] = started ? driver_quit(&run, &screen, method) : -1;
                if (ms[run_index] < 0) {
                    fprintf(stderr, "bench_quit: %s did not end the release\n", driver_method_names[method]);
                    status = 1;
                    break;
                }
            }
            if (status)
                break;
            qsort(ms, RUNS, sizeof ms[0], compare_doubles);
            char screen_size[16];
            snprintf(screen_size, sizeof screen_size, "%dx%d", sizes[s][0], sizes[s][1]);
            printf("%-10s %-13s %10.1f %10.1f\n", screen_size, driver_method_names[method], ms[RUNS / 2],
                   ms[RUNS - 1]);
            fflush(stdout);
        }
        driver_screen_stop(&screen);
    }
    rmdir(temp_dir);
    return status;
}
