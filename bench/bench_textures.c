/* bench_textures — the start-up cost of every texture the film uses (the
   film_textures table), split into generating the texels on the CPU and
   uploading them with mipmaps on the current GL (llvmpipe on a machine with
   no GPU), plus the whole precalc (frame_precalc) for reference.

   Best of REPETITIONS runs each. Exits 1 only if no GL context can be had. */
#include "bench_util.h"
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "frame/frame.h"
#include "gfx/gfx.h"
#include "sys/headless/offscreen.h"

#define REPETITIONS 5

int main(void)
{
    if (!offscreen_open() || !gl_load(offscreen_gl_proc)) {
        fprintf(stderr, "bench_textures: no headless OpenGL 3.3 context\n");
        return 1;
    }
    printf("%-10s %-12s %10s %10s %10s\n", "texture", "size", "generate", "upload", "texels");
    double total_generate = 0, total_upload = 0;
    for (int i = 0; i < FILM_TEXTURE_COUNT; i++) {
        const texture_desc *desc = &film_textures[i];
        uint8_t *texels = malloc(texture_bytes(desc));
        float *scratch = malloc(texture_scratch_bytes(desc));
        double best_generate = 1e9, best_upload = 1e9;
        for (int r = 0; r < REPETITIONS; r++) {
            double t0 = bench_seconds_now();
            texture_generate(desc, texels, scratch);
            double t1 = bench_seconds_now();
            const int *s = desc->noise.size;
            GLuint texture = gfx_texture_3d(s[0], s[1], desc->noise.dims == 3 ? s[2] : 1, texels);
            glFinish();
            double t2 = bench_seconds_now();
            glDeleteTextures(1, &texture);
            best_generate = t1 - t0 < best_generate ? t1 - t0 : best_generate;
            best_upload = t2 - t1 < best_upload ? t2 - t1 : best_upload;
        }
        char size[32];
        const int *s = desc->noise.size;
        if (desc->noise.dims == 3)
            snprintf(size, sizeof size, "%dx%dx%d", s[0], s[1], s[2]);
        else
            snprintf(size, sizeof size, "%dx%d", s[0], s[1]);
        printf("%-10s %-12s %8.2f ms %8.2f ms %10zu\n", film_texture_names[i], size, best_generate * 1e3, best_upload * 1e3,
               texture_texel_count(desc));
        total_generate += best_generate;
        total_upload += best_upload;
        free(texels);
        free(scratch);
    }
    printf("%-23s %8.2f ms %8.2f ms\n", "all textures", total_generate * 1e3, total_upload * 1e3);

    double best_precalc = 1e9;
    for (int r = 0; r < REPETITIONS; r++) {
        static film_gpu gpu;
        double t0 = bench_seconds_now();
        frame_precalc(&gpu);
        glFinish();
        double t1 = bench_seconds_now();
        frame_free(&gpu);
        best_precalc = t1 - t0 < best_precalc ? t1 - t0 : best_precalc;
    }
    printf("whole precalc (shaders, textures, meshes): %.2f ms\n", best_precalc * 1e3);
    offscreen_close();
    return 0;
}
