/* The terrain's shadow (terrain_bake_shadow, render_terrain_shadow) is in
 * the picture: at the middle of shots that look across the valley at the
 * mountains, the film drawn with it and without it (MM_NO_TERRAIN_SHADOW,
 * dev build only) differ where ridges hide slopes from the low sun, and
 * there the picture is darker and bluer (the sky's light), never
 * brighter. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>

#include "dev/still.h"

#define WIDTH 640
#define HEIGHT 360
#define PIXELS (WIDTH * HEIGHT)
/* A pixel is in the terrain's shadow when its luma falls this much. */
#define SHADOWED_LEVELS 12
/* The share of each picture that must fall into the shadow (the shots
 * show 3-38 %), and the share that may get brighter (rounding where a
 * shadow's soft edge crosses a blended snowflake). */
#define MIN_SHADOWED_SHARE 0.01
#define MAX_BRIGHTER_SHARE 0.001
/* The flight's canopy where a ridge's shadow crosses the valley (a third
 * of the picture), and further on over the valley (a tenth), and the
 * memory beat looking across the plain at the ridges. */
static const double shot_seconds[] = {18.0, 22.8, 105.0};
#define SHOTS (int)(sizeof shot_seconds / sizeof shot_seconds[0])

static still_session session;
static uint8_t *with_shadow, *without_shadow;

static int setup(void **state)
{
    with_shadow = malloc((size_t)PIXELS * 4);
    without_shadow = malloc((size_t)PIXELS * 4);
    return with_shadow && without_shadow && still_open(&session, WIDTH, HEIGHT) ? 0 : -1;
}

static int teardown(void **state)
{
    free(with_shadow);
    free(without_shadow);
    still_close(&session);
    return 0;
}

static void draw(double t, bool terrain_shadow, uint8_t *out)
{
    if (!terrain_shadow)
        setenv("MM_NO_TERRAIN_SHADOW", "1", 1);
    still_draw(&session, (int64_t)(t * 1e6), -1);
    memcpy(out, still_read(&session), (size_t)PIXELS * 4);
    unsetenv("MM_NO_TERRAIN_SHADOW");
}

static double luma(const uint8_t *p)
{
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

/* Blue's share of the light, summed over the pixels where mask is set. */
static double blue_share(const uint8_t *image, const bool *mask)
{
    double blue = 0, all = 0;
    for (int i = 0; i < PIXELS; i++)
        if (mask[i]) {
            blue += image[i * 4 + 2];
            all += image[i * 4] + image[i * 4 + 1] + image[i * 4 + 2] + 1e-9;
        }
    return all > 0 ? blue / all : 0;
}

static void ridges_shade_the_slopes_behind_them_sky_blue(void **state)
{
    static bool shadowed[PIXELS];
    for (int s = 0; s < SHOTS; s++) {
        draw(shot_seconds[s], true, with_shadow);
        draw(shot_seconds[s], false, without_shadow);
        int count = 0, brighter = 0;
        for (int i = 0; i < PIXELS; i++) {
            double fall = luma(without_shadow + i * 4) - luma(with_shadow + i * 4);
            shadowed[i] = fall >= SHADOWED_LEVELS;
            count += shadowed[i];
            brighter += fall <= -SHADOWED_LEVELS;
        }
        double lit_blue = blue_share(without_shadow, shadowed), shade_blue = blue_share(with_shadow, shadowed);
        print_message("# %6.2f s: %.1f %% in the terrain's shadow, %.2f %% brighter; blue share %.3f lit, "
                      "%.3f shadowed\n",
                      shot_seconds[s], 100.0 * count / PIXELS, 100.0 * brighter / PIXELS, lit_blue, shade_blue);
        assert_true(count >= MIN_SHADOWED_SHARE * PIXELS);
        assert_true(brighter <= MAX_BRIGHTER_SHARE * PIXELS);
        assert_true(shade_blue > lit_blue + 0.01);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ridges_shade_the_slopes_behind_them_sky_blue),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
