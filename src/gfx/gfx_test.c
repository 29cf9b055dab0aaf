#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "gfx/gfx.h"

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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(exact_16_by_9_fills_the_screen),
        cmocka_unit_test(four_by_three_gets_bars_above_and_below),
        cmocka_unit_test(ultrawide_gets_bars_left_and_right),
        cmocka_unit_test(letterbox_never_exceeds_the_framebuffer),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
