#include "config.h"

#if MM_DEV
#include "dev/still.h"

#include <stdio.h>
#include <stdlib.h>

#include "film/film.h"
#include "film/player.h"
#include "gfx/gfx.h"
#include "stb_image_write.h"
#include "sys/headless/offscreen.h"

int still_render(int64_t time_us, int width, int height, const char *png_path, int object)
{
    if (!offscreen_open() || !gl_load(offscreen_gl_proc)) {
        player_say("no headless OpenGL 3.3 core context (is Mesa's EGL installed?)");
        offscreen_close();
        return 1;
    }
    static film_gpu gpu;
    static film_world world;
    gfx_target target;
    int status = 1;
    uint8_t *pixels = malloc((size_t)width * height * 4);
    if (!film_gpu_init(&gpu, 0, 0)) {
        player_say("the graphics driver rejected a shader");
    } else if (!pixels || !gfx_target_create(&target, width, height)) {
        player_say("cannot create an offscreen framebuffer of that size");
    } else {
        film_world_advance(&world, time_us);
        if (object < 0)
            film_draw(&gpu, &world, time_us, width, height);
        else
            film_draw_object(&gpu, &world, object, time_us, width, height);
        gfx_target_read(&target, pixels);
        gfx_target_free(&target);
        /* Written under a temporary name and renamed, so a failed write
         * never leaves a truncated PNG under the requested name. */
        char temporary[4096];
        snprintf(temporary, sizeof temporary, "%s.part", png_path);
        if (stbi_write_png(temporary, width, height, 4, pixels, width * 4) && !rename(temporary, png_path)) {
            status = 0;
        } else {
            remove(temporary);
            fprintf(stderr, "missing-mesh: cannot write %s\n", png_path);
        }
    }
    free(pixels);
    film_gpu_free(&gpu);
    offscreen_close();
    return status;
}
#endif
