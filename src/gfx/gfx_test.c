#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>

#include "gen/random.h"
#include "gfx/gfx.h"
#include "sys/headless/offscreen.h"

static void exact_16_by_9_fills_the_screen(void **state)
{
    gfx_viewport v = gfx_letterbox(1920, 1080);
    assert_int_equal(v.x, 0);
    assert_int_equal(v.y, 0);
    assert_int_equal(v.width, 1920);
    assert_int_equal(v.height, 1080);
}

static void four_by_three_gets_bars_above_and_below(void **state)
{
    gfx_viewport v = gfx_letterbox(1024, 768);
    assert_int_equal(v.width, 1024);
    assert_int_equal(v.height, 576);  /* 1024 * 9 / 16 */
    assert_int_equal(v.x, 0);
    assert_int_equal(v.y, (768 - 576) / 2);
}

static void ultrawide_gets_bars_left_and_right(void **state)
{
    gfx_viewport v = gfx_letterbox(3440, 1440);
    assert_int_equal(v.height, 1440);
    assert_int_equal(v.width, 2560);  /* 1440 * 16 / 9 */
    assert_int_equal(v.x, (3440 - 2560) / 2);
    assert_int_equal(v.y, 0);
}

static void letterbox_never_exceeds_the_framebuffer(void **state)
{
    for (int w = 16; w < 700; w += 37)
        for (int h = 16; h < 700; h += 29) {
            gfx_viewport v = gfx_letterbox(w, h);
            assert_true(v.x >= 0 && v.y >= 0);
            assert_true(v.x + v.width <= w && v.y + v.height <= h);
            /* One side always touches the edges. */
            assert_true(v.width == w || v.height == h);
        }
}

/* Entry points the film no longer calls, looked up for this test alone. */
typedef const GLubyte *(*get_string_fn)(GLenum name);
typedef void (*generate_mipmap_fn)(GLenum target);
typedef void (*get_tex_image_fn)(GLenum target, GLint level, GLenum format, GLenum type, void *pixels);

/* gfx_texture_3d makes the mipmap levels on the CPU, to spare llvmpipe the
   blit programs glGenerateMipmap compiles: every level must be the one
   llvmpipe's glGenerateMipmap makes from the same texels, bit for bit, or
   the film would look different. Random texels (every rounding case), a
   cube, a 2-D texture of one layer and a shape with a side of one. Skipped
   without a headless context or on another driver, which may round its
   own way. */
static void cpu_mipmaps_equal_llvmpipes_generated_ones(void **state)
{
    if (!offscreen_open() || !gl_load(offscreen_gl_proc))
        skip();
    get_string_fn get_string = (get_string_fn)offscreen_gl_proc("glGetString");
    generate_mipmap_fn generate_mipmap = (generate_mipmap_fn)offscreen_gl_proc("glGenerateMipmap");
    get_tex_image_fn get_tex_image = (get_tex_image_fn)offscreen_gl_proc("glGetTexImage");
    assert_non_null(get_string);
    const char *renderer = (const char *)get_string(GL_RENDERER);
    if (!renderer || !strstr(renderer, "llvmpipe")) {
        offscreen_close();
        skip();
    }
    static const int shapes[][3] = {{16, 8, 4}, {32, 16, 1}, {1, 8, 2}, {64, 64, 64}};
    rng_state rng;
    rng_seed(&rng, 5);
    for (size_t s = 0; s < sizeof shapes / sizeof shapes[0]; s++) {
        const int *size = shapes[s];
        size_t bytes = (size_t)size[0] * (size_t)size[1] * (size_t)size[2] * 4;
        uint8_t *texels = malloc(bytes), *driver_texels = malloc(bytes), *ours = malloc(bytes),
                *drivers = malloc(bytes);
        assert_non_null(texels && driver_texels && ours && drivers);
        for (size_t i = 0; i < bytes; i++)
            texels[i] = (uint8_t)rng_next_u32(&rng);
        memcpy(driver_texels, texels, bytes);

        GLuint cpu_made = gfx_texture_3d(size[0], size[1], size[2], texels);
        GLuint driver_made = 0;
        glGenTextures(1, &driver_made);
        glBindTexture(GL_TEXTURE_3D, driver_made);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, size[0], size[1], size[2], 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     driver_texels);
        generate_mipmap(GL_TEXTURE_3D);

        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        int w = size[0], h = size[1], d = size[2];
        for (int level = 0;; level++) {
            size_t level_bytes = (size_t)w * (size_t)h * (size_t)d * 4;
            glBindTexture(GL_TEXTURE_3D, cpu_made);
            get_tex_image(GL_TEXTURE_3D, level, GL_RGBA, GL_UNSIGNED_BYTE, ours);
            glBindTexture(GL_TEXTURE_3D, driver_made);
            get_tex_image(GL_TEXTURE_3D, level, GL_RGBA, GL_UNSIGNED_BYTE, drivers);
            if (memcmp(ours, drivers, level_bytes) != 0)
                fail_msg("%dx%dx%d: level %d (%dx%dx%d) differs from glGenerateMipmap's", size[0], size[1], size[2],
                         level, w, h, d);
            if (w * h * d == 1)
                break;
            w = w > 1 ? w / 2 : 1;
            h = h > 1 ? h / 2 : 1;
            d = d > 1 ? d / 2 : 1;
        }
        glDeleteTextures(1, &cpu_made);
        glDeleteTextures(1, &driver_made);
        free(texels);
        free(driver_texels);
        free(ours);
        free(drivers);
    }
    offscreen_close();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(exact_16_by_9_fills_the_screen),
        cmocka_unit_test(four_by_three_gets_bars_above_and_below),
        cmocka_unit_test(ultrawide_gets_bars_left_and_right),
        cmocka_unit_test(letterbox_never_exceeds_the_framebuffer),
        cmocka_unit_test(cpu_mipmaps_equal_llvmpipes_generated_ones),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
