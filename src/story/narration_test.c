#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "story/narration.h"
#include "text/font.h"
#include "render/text.h"

/* The smallest picture the film promises to be readable at. */
#define SMALL_WIDTH 640
#define SMALL_HEIGHT 360
#define SIDE_MARGIN_PX 16

static void every_caption_character_is_in_the_font(void **state)
{
    for (int language = 0; language < NARRATION_LANGUAGE_COUNT; language++)
        for (int beat = 0; beat < BEAT_COUNT; beat++) {
            const char *s = narration_lines[language][beat];
            uint32_t cp = 0;
            for (s = font_utf8_next(s, &cp); cp; s = font_utf8_next(s, &cp)) {
                if (cp == '\n')
                    continue;
                if (font_glyph_index(cp) < 0)
                    print_error("language %d beat %d: U+%04X is not in the font\n", language, beat, cp);
                assert_true(font_glyph_index(cp) >= 0);
            }
        }
}

static void every_caption_fits_a_small_screen(void **state)
{
    float scale = (float)text_caption_scale(SMALL_HEIGHT);
    for (int language = 0; language < NARRATION_LANGUAGE_COUNT; language++)
        for (int beat = 0; beat < BEAT_COUNT; beat++) {
            float width, height;
            font_measure(narration_lines[language][beat], scale, &width, &height);
            if (width > SMALL_WIDTH - 2 * SIDE_MARGIN_PX)
                print_error("language %d beat %d: %.0f px wide\n", language, beat, width);
            assert_true(width <= SMALL_WIDTH - 2 * SIDE_MARGIN_PX);
            /* At most a quarter of the picture's height. */
            assert_true(height <= SMALL_HEIGHT / 4);
        }
}

static void czech_captions_are_czech(void **state)
{
    /* Not an English copy: every spoken Czech line differs from its English
     * line, and the set uses the language's own letters. */
    int diacritics = 0;
    for (int beat = 0; beat < BEAT_COUNT; beat++) {
        const char *en = narration_lines[NARRATION_ENGLISH][beat], *cs = narration_lines[NARRATION_CZECH][beat];
        if (en[0])
            assert_string_not_equal(en, cs);
        uint32_t cp = 0;
        for (const char *s = font_utf8_next(cs, &cp); cp; s = font_utf8_next(s, &cp))
            diacritics += cp > 0x7f;
    }
    assert_true(diacritics >= 10);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_caption_character_is_in_the_font),
        cmocka_unit_test(every_caption_fits_a_small_screen),
        cmocka_unit_test(czech_captions_are_czech),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
