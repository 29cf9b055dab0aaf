/* bench_render — what the film costs to draw and to prepare on the current
   GL (llvmpipe on a machine without a GPU):
     - frame time of the film's world view at 1280x720 and 640x360, at a few
       film times, in one process so the two sizes compare directly;
     - precalc time and triangle count of every object.
   Prints a table; exits 1 only if no GL context can be had. */
#include "bench_util.h"
#include <stdio.h>
#include <time.h>

#include "frame/frame.h"
#include "sys/headless/offscreen.h"

#define WARMUP_FRAMES 2
#define TIMED_FRAMES 12

static double frame_ms(const film_gpu *gpu, film_world *world, double film_seconds, int width, int height)
{
    gfx_target target;
    if (!gfx_target_create(&target, width, height))
        return -1;
    int64_t t_us = (int64_t)(film_seconds * 1e6);
    film_world_advance(world, t_us);
    for (int i = 0; i < WARMUP_FRAMES; i++)
        frame_draw(gpu, world, t_us, width, height);
    glFinish();
    double start = bench_seconds_now();
    for (int i = 0; i < TIMED_FRAMES; i++)
        frame_draw(gpu, world, t_us, width, height);
    glFinish();
    double elapsed = bench_seconds_now() - start;
    gfx_target_free(&target);
    return elapsed * 1e3 / TIMED_FRAMES;
}

int main(void)
{
    if (!offscreen_open() || !gl_load(offscreen_gl_proc)) {
        fprintf(stderr, "bench_render: no headless OpenGL 3.3 context\n");
        return 1;
    }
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

    film_world_advance(&world, (int64_t)(60.0 * 1e6));
    printf("particles at 60 s: %d snowflakes drawn (up to %d in the blizzard), %d glyphs in the fall, "
           "flag %dx%d cells\n", world.snow.active, SNOW_BLIZZARD_COUNT, world.rain.count, world.flag.columns,
           world.flag.rows);

    static const double times[] = {20.0, 60.0, 100.0, 120.0};
    printf("\n%-10s %14s %14s %8s\n", "film time", "1280x720 ms", "640x360 ms", "ratio");
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++) {
        double large = frame_ms(&gpu, &world, times[i], 1280, 720);
        double small = frame_ms(&gpu, &world, times[i], 640, 360);
        printf("%8.1f s %14.2f %14.2f %8.2f\n", times[i], large, small, large / small);
    }
    frame_free(&gpu);
    offscreen_close();
    return 0;
}
