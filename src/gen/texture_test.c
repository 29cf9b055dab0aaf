#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>

#include "gen/texture.h"

/* Two hard colours: left half black, right half white, a step at 0.5. */
static const gradient_segment step_segments[] = {
    {.right = 1.0f,
     .middle = GRADIENT_MIDDLE_ONE / 2,
     .rgba = {{0, 0, 0, GRADIENT_COLOR_ONE},
              {GRADIENT_COLOR_ONE, GRADIENT_COLOR_ONE, GRADIENT_COLOR_ONE, GRADIENT_COLOR_ONE}},
     .blend = GRADIENT_STEP,
     .coloring = GRADIENT_RGB},
};
static const gradient black_white_step = {step_segments, 1};

/* A smooth ramp from pure red to pure blue. */
static const gradient_segment ramp_segments[] = {
    {.right = 1.0f,
     .middle = GRADIENT_MIDDLE_ONE / 2,
     .rgba = {{GRADIENT_COLOR_ONE, 0, 0, GRADIENT_COLOR_ONE}, {0, 0, GRADIENT_COLOR_ONE, GRADIENT_COLOR_ONE}},
     .blend = GRADIENT_LINEAR,
     .coloring = GRADIENT_RGB},
};
static const gradient red_blue = {ramp_segments, 1};

static uint8_t *make(const texture_desc *desc)
{
    uint8_t *rgba = malloc(texture_bytes(desc));
    float *scratch = malloc(texture_scratch_bytes(desc));
    texture_generate(desc, rgba, scratch);
    free(scratch);
    return rgba;
}

static void texels_take_only_gradient_colours(void **state)
{
    texture_desc desc = {.noise = {.dims = 2, .size = {33, 20}, .seed = 3}, .gradient = &black_white_step};
    uint8_t *rgba = make(&desc);
    int black = 0, white = 0;
    for (size_t i = 0; i < texture_texel_count(&desc); i++) {
        const uint8_t *t = rgba + i * 4;
        assert_int_equal(t[3], 255);
        assert_true(t[0] == t[1] && t[1] == t[2]);
        assert_true(t[0] == 0 || t[0] == 255);
        black += t[0] == 0;
        white += t[0] == 255;
    }
    /* Normalised noise spans 0..1, so both sides of the step show. */
    assert_true(black > 0 && white > 0);
    free(rgba);
}

static void normalised_field_reaches_both_gradient_ends(void **state)
{
    texture_desc desc = {.noise = {.dims = 3, .size = {16, 16, 16}, .wrap = {1, 1, 1}, .seed = 11},
                         .gradient = &red_blue};
    uint8_t *rgba = make(&desc);
    int reddest = 0, bluest = 0;
    for (size_t i = 0; i < texture_texel_count(&desc); i++) {
        if (rgba[i * 4] == 255 && rgba[i * 4 + 2] == 0)
            reddest++;
        if (rgba[i * 4] == 0 && rgba[i * 4 + 2] == 255)
            bluest++;
    }
    assert_true(reddest >= 1);
    assert_true(bluest >= 1);
    free(rgba);
}

static void same_desc_gives_the_same_texels_and_seeds_differ(void **state)
{
    texture_desc desc = {.noise = {.dims = 3, .size = {8, 8, 8}, .wrap = {1, 1, 1}, .seed = 5},
                         .gradient = &red_blue};
    uint8_t *a = make(&desc), *b = make(&desc);
    assert_memory_equal(a, b, texture_bytes(&desc));
    desc.noise.seed = 6;
    uint8_t *c = make(&desc);
    assert_memory_not_equal(a, c, texture_bytes(&desc));
    free(a);
    free(b);
    free(c);
}

static void contrast_pushes_texels_towards_the_gradient_ends(void **state)
{
    texture_desc desc = {.noise = {.dims = 2, .size = {64, 64}, .seed = 9}, .gradient = &red_blue};
    uint8_t *plain = make(&desc);
    desc.contrast = 3;
    uint8_t *strong = make(&desc);
    int plain_ends = 0, strong_ends = 0;
    for (size_t i = 0; i < texture_texel_count(&desc); i++) {
        plain_ends += plain[i * 4] == 255 || plain[i * 4] == 0;
        strong_ends += strong[i * 4] == 255 || strong[i * 4] == 0;
    }
    assert_true(strong_ends > plain_ends * 4);
    free(plain);
    free(strong);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(texels_take_only_gradient_colours),
        cmocka_unit_test(normalised_field_reaches_both_gradient_ends),
        cmocka_unit_test(same_desc_gives_the_same_texels_and_seeds_differ),
        cmocka_unit_test(contrast_pushes_texels_towards_the_gradient_ends),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
