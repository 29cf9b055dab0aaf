#include "config.h"

#if MM_DEV
#include "dev/still.h"

#include <stdio.h>
#include <stdlib.h>

#include "app/player.h"
#include "stb_image_write.h"
#include "sys/dev.h"
#include "sys/headless/offscreen.h"

bool still_open(still_session *s, int width, int height)
{
    s->width = width;
    s->height = height;
    if (!offscreen_open() || !gl_load(offscreen_gl_proc)) {
        player_say(offscreen_missing);
        return false;
    }
    s->gl_ready = true;
    if (!frame_precalc(&s->gpu)) {
        player_say("the graphics driver rejected a shader");
        return false;
    }
    s->film_ready = true;
    s->pixels = malloc((size_t)width * height * 4);
    if (!s->pixels || !gfx_target_create(&s->target, width, height)) {
        player_say("cannot create an offscreen framebuffer of that size");
        return false;
    }
    return true;
}

void still_draw(still_session *s, int64_t time_us, int object)
{
    film_world_advance(&s->world, time_us);
    if (object < 0)
        frame_draw(&s->gpu, &s->world, time_us, s->width, s->height);
    else
        frame_draw_object(&s->gpu, &s->world, object, time_us, s->width, s->height);
}

const uint8_t *still_read(still_session *s)
{
    gfx_target_read(&s->target, s->pixels);
    return s->pixels;
}

void still_close(still_session *s)
{
    if (s->target.framebuffer)
        gfx_target_free(&s->target);
    if (s->film_ready)
        frame_free(&s->gpu);
    free(s->pixels);
    s->pixels = 0;
    s->gl_ready = s->film_ready = false;
    offscreen_close();
}

static void still_png_bytes(void *context, void *data, int size)
{
    sys_file_write(context, data, (size_t)size);
}

int still_write_png(const char *path, int width, int height, const uint8_t *rgba)
{
    sys_file *file = sys_file_create(path);
    if (file && stbi_write_png_to_func(still_png_bytes, file, width, height, 4, rgba, width * 4) &&
        sys_file_publish(file))
        return 0;
    if (file)
        sys_file_discard(file);
    fprintf(stderr, MM_ERROR_PREFIX "cannot write %s\n", path);
    return 1;
}

int still_render(int64_t time_us, int width, int height, const char *png_path, int object)
{
    static still_session s;
    int status = 1;
    if (still_open(&s, width, height)) {
        still_draw(&s, time_us, object);
        status = still_write_png(png_path, width, height, still_read(&s));
    }
    still_close(&s);
    return status;
}
#endif
