/* bench_render — what the film costs to draw and to prepare on the current
   GL (llvmpipe on a machine without a GPU):
     - precalc total, and each object's precalc time and triangle count;
     - the frame time at fixed film times, the middle of every shot (the
       median of a few frames each) at 640x360 and 1280x720, in one process
       so the two sizes compare directly, and the CPU time of the same frame
       at 64x36, where almost no pixel is shaded: what the geometry costs;
     - per beat, its slowest shot at 640x360, and over the outdoor beats
       (prologue to memory) their median and their maximum;
     - the primitives (triangles, points) a frame sends down the pipeline,
       both passes together, counted by a GL query;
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

#define WARMUP_FRAMES 1
#define TIMED_FRAMES 5
#define QUICK_TIMED_FRAMES 3
/* The middle of every shot of the film at 3c2756e (the camera keys marked
 * STORY_CUT, halfway to the next cut), fixed here so that timings before
 * and after a change of the story compare at the same film times. */
static const double bench_shot_seconds[] = {3.0,  10.2,  22.8,  38.4,  49.8,  56.4,  65.4,  76.8,
                                            90.0, 105.0, 112.2, 120.0, 128.4, 132.0, 139.2, 151.2};
#define BENCH_SHOTS (int)(sizeof bench_shot_seconds / sizeof bench_shot_seconds[0])
/* A viewport this small shades almost no pixel. */
#define GEOMETRY_WIDTH 64
#define GEOMETRY_HEIGHT 36

/* The query entry points only the benchmark uses, loaded here. */
static PFNGLGENQUERIESPROC gen_queries;
static PFNGLBEGINQUERYPROC begin_query;
static PFNGLENDQUERYPROC end_query;
static PFNGLGETQUERYOBJECTUIVPROC get_query_uint;
static GLuint primitives_query;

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
 * the last frame drew (the census, and its primitives in *primitives). */
static double frame_ms(const film_gpu *gpu, film_world *world, double film_seconds, int width, int height,
                       int frames, film_census *census, double *cpu_ms, unsigned *primitives)
{
    gfx_target target;
    if (!gfx_target_create(&target, width, height))
        return -1;
    int64_t t_us = (int64_t)(film_seconds * 1e6);
    film_world_advance(world, t_us);
    begin_query(GL_PRIMITIVES_GENERATED, primitives_query);
    frame_draw(gpu, world, t_us, width, height);
    end_query(GL_PRIMITIVES_GENERATED);
    get_query_uint(primitives_query, GL_QUERY_RESULT, primitives);
    for (int i = 1; i < WARMUP_FRAMES; i++)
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

/* The median of count values (sorts them). */
static double median(double *values, int count)
{
    qsort(values, (size_t)count, sizeof values[0], compare_doubles);
    return count % 2 ? values[count / 2] : 0.5 * (values[count / 2 - 1] + values[count / 2]);
}

int main(void)
{
    if (!offscreen_open() || !gl_load(offscreen_gl_proc)) {
        fprintf(stderr, "bench_render: no headless OpenGL 3.3 context\n");
        return 1;
    }
    gen_queries = (PFNGLGENQUERIESPROC)offscreen_gl_proc("glGenQueries");
    begin_query = (PFNGLBEGINQUERYPROC)offscreen_gl_proc("glBeginQuery");
    end_query = (PFNGLENDQUERYPROC)offscreen_gl_proc("glEndQuery");
    get_query_uint = (PFNGLGETQUERYOBJECTUIVPROC)offscreen_gl_proc("glGetQueryObjectuiv");
    if (!gen_queries || !begin_query || !end_query || !get_query_uint) {
        fprintf(stderr, "bench_render: no GL query functions\n");
        return 1;
    }
    gen_queries(1, &primitives_query);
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

    printf("\nframe time, median of %d, at the middle of every shot; drawn in view within %.0f m\n", frames,
           FILM_CENSUS_RADIUS_M);
    printf("%8s  %-13s %12s %8s %12s %8s %11s %11s %7s %7s %7s\n", "film s", "beat", "640x360 ms", "CPU ms",
           "1280x720 ms", "CPU ms", "64x36 CPU", "primitives", "tufts", "bushes", "flakes");
    /* Per beat, its slowest shot at 640x360 (wall, CPU). */
    double beat_wall[BEAT_COUNT] = {0}, beat_cpu[BEAT_COUNT] = {0};
    for (int i = 0; i < BENCH_SHOTS; i++) {
        film_census census, tiny_census;
        double small_cpu, large_cpu, tiny_cpu;
        unsigned primitives, tiny_primitives;
        double t = bench_shot_seconds[i];
        double small = frame_ms(&gpu, &world, t, 640, 360, frames, &census, &small_cpu, &primitives);
        double large = frame_ms(&gpu, &world, t, 1280, 720, frames, &census, &large_cpu, &primitives);
        frame_ms(&gpu, &world, t, GEOMETRY_WIDTH, GEOMETRY_HEIGHT, frames, &tiny_census, &tiny_cpu,
                 &tiny_primitives);
        int beat = story_beat_at((float)t);
        beat_wall[beat] = small > beat_wall[beat] ? small : beat_wall[beat];
        beat_cpu[beat] = small_cpu > beat_cpu[beat] ? small_cpu : beat_cpu[beat];
        printf("%8.2f  %-13s %12.2f %8.1f %12.2f %8.1f %11.1f %11u", t, story_beats[beat].id, small, small_cpu,
               large, large_cpu, tiny_cpu, primitives);
        if (beat <= BEAT_MEMORY)
            printf(" %7d %7d %7d", census.grass_tufts, census.bushes, census.snowflakes);
        printf("\n");
    }
    printf("\nper beat, its slowest shot at 640x360\n%-13s %10s %8s\n", "beat", "wall ms", "CPU ms");
    double outdoor_wall[BEAT_COUNT], outdoor_cpu[BEAT_COUNT];
    int outdoor = 0;
    for (int beat = 0; beat < BEAT_COUNT; beat++) {
        if (beat_wall[beat] <= 0)
            continue;
        printf("%-13s %10.2f %8.1f\n", story_beats[beat].id, beat_wall[beat], beat_cpu[beat]);
        if (beat <= BEAT_MEMORY) {
            outdoor_wall[outdoor] = beat_wall[beat];
            outdoor_cpu[outdoor++] = beat_cpu[beat];
        }
    }
    if (outdoor) {
        printf("outdoor median %10.2f %8.1f\n", median(outdoor_wall, outdoor), median(outdoor_cpu, outdoor));
        /* median() sorted them: the last is the largest. */
        printf("outdoor max    %10.2f %8.1f\n", outdoor_wall[outdoor - 1], outdoor_cpu[outdoor - 1]);
    }
    frame_free(&gpu);
    offscreen_close();
    return 0;
}
