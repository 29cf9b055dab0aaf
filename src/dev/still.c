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

/* Whether still_open_film got as far as the film's precalc, so closing
 * frees only what exists (GL itself may not be loaded). */
static bool still_film_ready;

bool still_open_film(film_gpu *gpu)
{
    if (!offscreen_open() || !gl_load(offscreen_gl_proc)) {
        player_say("no headless OpenGL 3.3 core context (is Mesa's EGL installed?)");
        return false;
    }
    if (!film_gpu_init(gpu, 0, 0)) {
        player_say("the graphics driver rejected a shader");
        return false;
    }
    still_film_ready = true;
    return true;
}

void still_close_film(film_gpu *gpu)
{
    if (still_film_ready)
        film_gpu_free(gpu);
    still_film_ready = false;
    offscreen_close();
}

int still_write_png(const char *path, int width, int height, const uint8_t *rgba)
{
    char temporary[4096];
    snprintf(temporary, sizeof temporary, "%s.part", path);
    if (stbi_write_png(temporary, width, height, 4, rgba, width * 4) && !rename(temporary, path))
        return 0;
    remove(temporary);
    fprintf(stderr, MM_ERROR_PREFIX "cannot write %s\n", path);
    return 1;
}

int still_render(int64_t time_us, int width, int height, const char *png_path, int object)
{
    static film_gpu gpu;
    static film_world world;
    gfx_target target;
    int status = 1;
    uint8_t *pixels = malloc((size_t)width * height * 4);
    if (!still_open_film(&gpu)) {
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
        status = still_write_png(png_path, width, height, pixels);
    }
    free(pixels);
    still_close_film(&gpu);
    return status;
}
#endif
