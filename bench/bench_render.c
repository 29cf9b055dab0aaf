/* bench_render — what the film costs to draw and to prepare on the current
   GL (llvmpipe on a machine without a GPU):
     - precalc total, and each object's precalc time and triangle count;
     - the frame time of the middle of every shot of the story's camera
       keys (the median of a few frames each) at 640x360 and 1280x720, in
       one process so the two sizes compare directly;
     - for every shot of an outdoor beat (prologue to memory), the grass
       tufts, bushes and snowflakes drawn in view within 60 m of the camera,
       so thinning for speed cannot quietly lose the thin features.
   MM_BENCH_QUICK=1 times fewer frames. Prints a table; exits 1 only if no
   GL context can be had. */
#include "bench_util.h"
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "frame/frame.h"
#include "sys/headless/offscreen.h"

/* The intro never waits for the GPU, so gl_functions.h has no glFinish:
 * the benchmark looks it up itself. */
static void (*bench_finish)(void);
#define glFinish() bench_finish()

#define WARMUP_FRAMES 1
#define TIMED_FRAMES 5
#define QUICK_TIMED_FRAMES 3
#define MAX_SHOTS 64

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* CPU seconds of the whole process (every llvmpipe thread): on a shared
 * machine the work a frame costs, where wall time also counts the wait
 * for a core. */
static double cpu_seconds_now(void)
{
    struct timespec now;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return (double)now.tv_sec + (double)now.tv_nsec * 1e-9;
}

/* The median frame time in ms (wall clock, and CPU in *cpu_ms), and what
 * the last frame drew. */
static double frame_ms(const film_gpu *gpu, film_world *world, double film_seconds, int width, int height,
                       int frames, film_census *census, double *cpu_ms)
{
    gfx_target target;
    if (!gfx_target_create(&target, width, height))
        return -1;
    int64_t t_us = (int64_t)(film_seconds * 1e6);
    film_world_advance(world, t_us);
    for (int i = 0; i < WARMUP_FRAMES; i++)
        frame_draw(gpu, world, t_us, width, height);
    glFinish();
    double times[TIMED_FRAMES], cpu[TIMED_FRAMES];
    for (int i = 0; i < frames; i++) {
        film_census_take();
        double start = bench_seconds_now(), cpu_start = cpu_seconds_now();
        frame_draw(gpu, world, t_us, width, height);
        glFinish();
        times[i] = bench_seconds_now() - start;
        cpu[i] = cpu_seconds_now() - cpu_start;
        *census = film_census_take();
    }
    gfx_target_free(&target);
    qsort(times, (size_t)frames, sizeof times[0], compare_doubles);
    qsort(cpu, (size_t)frames, sizeof cpu[0], compare_doubles);
    *cpu_ms = cpu[frames / 2] * 1e3;
    return times[frames / 2] * 1e3;
}

/* The middle of every shot: from a key marked STORY_CUT to the next. */
static int shot_middles(double *seconds)
{
    int count = 0;
    for (int k = 0; k < story_camera_key_count && count < MAX_SHOTS; k++) {
        if (!(story_camera_keys[k].cut & STORY_CUT))
            continue;
        float end = STORY_END_BAR;
        for (int next = k + 1; next < story_camera_key_count; next++)
            if (story_camera_keys[next].cut & STORY_CUT) {
                end = story_camera_keys[next].bar;
                break;
            }
        seconds[count++] = STORY_BAR_SECONDS(0.5 * (story_camera_keys[k].bar + end));
    }
    return count;
}

int main(void)
{
    if (!offscreen_open() || !gl_load(offscreen_gl_proc)) {
        fprintf(stderr, "bench_render: no headless OpenGL 3.3 context\n");
        return 1;
    }
    bench_finish = (void (*)(void))offscreen_gl_proc("glFinish");
    const char *quick = getenv("MM_BENCH_QUICK");
    int frames = quick && quick[0] == '1' ? QUICK_TIMED_FRAMES : TIMED_FRAMES;
    static film_gpu gpu;
    static film_world world;
    double start = bench_seconds_now();
    frame_precalc(&gpu);
    glFinish();
    printf("precalc total: %.1f ms\n", (bench_seconds_now() - start) * 1e3);
    printf("%-22s %10s %12s\n", "object", "precalc", "triangles");
    for (int i = 0; i < FILM_OBJECT_COUNT; i++)
        printf("%-22s %7.2f ms %12d\n", film_object_name(i), gpu.build_seconds[i] * 1e3,
               gpu.meshes[i].index_count / 3);

    double middles[MAX_SHOTS];
    int shots = shot_middles(middles);
    printf("\nframe time, median of %d, at the middle of every shot; drawn in view within %.0f m\n", frames,
           FILM_CENSUS_RADIUS_M);
    printf("%8s  %-13s %12s %8s %12s %8s %7s %7s %7s\n", "film s", "beat", "640x360 ms", "CPU ms", "1280x720 ms",
           "CPU ms", "tufts", "bushes", "flakes");
    for (int i = 0; i < shots; i++) {
        film_census census;
        double small_cpu, large_cpu;
        double small = frame_ms(&gpu, &world, middles[i], 640, 360, frames, &census, &small_cpu);
        double large = frame_ms(&gpu, &world, middles[i], 1280, 720, frames, &census, &large_cpu);
        int beat = story_beat_at((float)middles[i]);
        printf("%8.2f  %-13s %12.2f %8.1f %12.2f %8.1f", middles[i], story_beats[beat].id, small, small_cpu, large,
               large_cpu);
        if (beat <= BEAT_MEMORY)
            printf(" %7d %7d %7d", census.grass_tufts, census.bushes, census.snowflakes);
        printf("\n");
    }
    frame_free(&gpu);
    offscreen_close();
    return 0;
}
