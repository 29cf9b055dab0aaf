/* bench_noise — how long the midpoint-displacement noise takes on the
   grids the intro generates, next to stb_perlin's fBm on the same grids.

   Prints one table row per grid: best-of-N milliseconds of this thread's
   CPU time (steadier than the wall clock on a loaded machine) for
   noise_generate (its specialised 2-D and 3-D walks), for the general N-D
   refinement they are checked against bit for bit (noise_generate_nd), and
   for stb_perlin_fbm_noise3 (6 octaves, lacunarity 2, gain 0.5); the ratio
   ours/stb, how many times faster than stb (issue 15's goal: 10), and the
   cost per element. One thread; every call computes its grid from scratch.
   Always exits 0. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "stb_perlin.h"

#include "gen/noise.h"

#define REPETITIONS 5
#define FBM_OCTAVES 6
#define FBM_LACUNARITY 2.0f
#define FBM_GAIN 0.5f
/* Grid cells per Perlin lattice cell: the base octave spans 16 elements. */
#define FBM_CELLS_PER_LATTICE 16.0f

/* CPU seconds this thread has run: a call's cost without the time other
   processes take the core away. */
static double thread_seconds_now(void)
{
    struct timespec now;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return (double)now.tv_sec + (double)now.tv_nsec * 1e-9;
}

typedef struct bench_grid {
    const char *name;
    noise_desc desc;
} bench_grid;

/* Fills the same grid with stb fBm; returns a checksum so the work stays. */
static float fill_with_stb_fbm(const noise_desc *desc, float *out)
{
    int width = desc->size[0], height = desc->size[1], depth = desc->size[2] > 0 ? desc->size[2] : 1;
    float checksum = 0;
    size_t at = 0;
    for (int z = 0; z < depth; z++)
        for (int y = 0; y < height; y++)
            for (int x = 0; x < width; x++) {
                out[at] = stb_perlin_fbm_noise3((float)x / FBM_CELLS_PER_LATTICE, (float)y / FBM_CELLS_PER_LATTICE,
                                                (float)z / FBM_CELLS_PER_LATTICE, FBM_LACUNARITY, FBM_GAIN, FBM_OCTAVES);
                checksum += out[at++];
            }
    return checksum;
}

int main(void)
{
    const bench_grid grids[] = {
        { "3-D 64x64x64 wrapping", { .size = { 64, 64, 64 }, .wrap = { true, true, true }, .seed = 1 } },
        { "2-D 1024x1024 heightmap", { .size = { 1024, 1024 }, .seed = 2 } },
    };
    printf("%-26s %10s %10s %10s %8s %8s %12s %12s\n", "grid (CPU, best of 5)", "ours ms", "N-D ms", "stb ms",
           "ours/stb", "stb/ours", "ours ns/elt", "stb ns/elt");
    float checksum = 0;
    for (size_t g = 0; g < sizeof grids / sizeof grids[0]; g++) {
        const noise_desc *desc = &grids[g].desc;
        size_t count = noise_count(desc);
        float *values = malloc(count * sizeof *values);
        if (!values) {
            printf("%-26s out of memory\n", grids[g].name);
            continue;
        }
        double best_ours = 1e30, best_general = 1e30, best_stb = 1e30;
        for (int rep = 0; rep < REPETITIONS; rep++) {
            double start = thread_seconds_now();
            noise_generate(desc, values);
            double ours = thread_seconds_now() - start;
            checksum += values[count / 2];
            start = thread_seconds_now();
            noise_generate_nd(desc, values);
            double general = thread_seconds_now() - start;
            checksum += values[count / 2];
            start = thread_seconds_now();
            checksum += fill_with_stb_fbm(desc, values);
            double stb = thread_seconds_now() - start;
            best_ours = ours < best_ours ? ours : best_ours;
            best_stb = stb < best_stb ? stb : best_stb;
            best_general = general < best_general ? general : best_general;
        }
        printf("%-26s %10.2f %10.2f %10.2f %8.3f %8.1f %12.1f %12.1f\n", grids[g].name, best_ours * 1e3,
               best_general * 1e3, best_stb * 1e3, best_ours / best_stb, best_stb / best_ours,
               best_ours * 1e9 / (double)count, best_stb * 1e9 / (double)count);
        free(values);
    }
    printf("stb/ours: how many times faster than stb_perlin (goal: at least 10)\n(checksum %g)\n", (double)checksum);
    return 0;
}
