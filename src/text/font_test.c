/* font_test.c — the font as a reader sees it (every character there, legible,
 * accents on top) and the layout as the renderer uses it (exact sizes,
 * centring, atlas coordinates). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "text/font.h"

#define FONT_TEST_MAX_CHARSET 512

/* ---------------------------------------------------------------- helpers */

/* A file of the repository. make test runs the tests from its root, which
 * this file's own path names (the build compiles src/text/font_test.c); run
 * from elsewhere, the executable's place in build/tests/ gives the root. */
static void font_test_repository_path(char *out, size_t size, const char *relative)
{
    const char *self = __FILE__;
    const char *tail = strstr(self, "src/text/font_test.c");
    snprintf(out, size, "%.*s%s", tail ? (int)(tail - self) : 0, self, relative);
    if (access(out, R_OK) == 0)
        return;
    char executable[256];
    ssize_t length = readlink("/proc/self/exe", executable, sizeof executable - 1);
    if (length <= 0)
        return;
    executable[length] = '\0';
    char *build = strstr(executable, "/build/tests/");
    if (build) {
        *build = '\0';
        snprintf(out, size, "%s/%s", executable, relative);
    }
}

/* The characters assets/font/charset.txt lists: the rows between bars. */
static int font_test_read_charset(uint32_t *codepoints, int max)
{
    char path[512];
    font_test_repository_path(path, sizeof path, "assets/font/charset.txt");
    FILE *file = fopen(path, "rb");
    if (!file)
        fail_msg("cannot open %s", path);
    int count = 0;
    char line[1024];
    while (fgets(line, sizeof line, file)) {
        if (line[0] != '|')
            continue;
        char *close = strrchr(line, '|');
        assert_true(close > line);
        *close = '\0';
        for (const char *s = line + 1; *s && count < max;)
            s = font_utf8_next(s, &codepoints[count++]);
    }
    fclose(file);
    return count;
}

static int font_test_glyph_of(const char *utf8)
{
    uint32_t codepoint;
    font_utf8_next(utf8, &codepoint);
    int glyph = font_glyph_index(codepoint);
    if (glyph < 0)
        fail_msg("the font has no glyph for \"%s\"", utf8);
    return glyph;
}

static int font_test_ink_in_rows(int glyph, int first_row, int last_row)
{
    int ink = 0;
    for (int y = first_row; y <= last_row; y++)
        for (int x = 0; x < FONT_CELL_W; x++)
            ink += font_glyph_pixel(glyph, x, y);
    return ink;
}

static int font_test_same_pixels(int a, int b)
{
    for (int y = 0; y < FONT_CELL_H; y++)
        for (int x = 0; x < FONT_CELL_W; x++)
            if (font_glyph_pixel(a, x, y) != font_glyph_pixel(b, x, y))
                return 0;
    return 1;
}

/* ---------------------------------------------------------------- glyphs */

static void font_has_a_glyph_for_every_charset_character(void **state)
{
    uint32_t codepoints[FONT_TEST_MAX_CHARSET];
    int count = font_test_read_charset(codepoints, FONT_TEST_MAX_CHARSET);
    assert_int_equal(count, FONT_GLYPH_COUNT);
    int seen[FONT_TEST_MAX_CHARSET] = {0};
    for (int i = 0; i < count; i++) {
        int glyph = font_glyph_index(codepoints[i]);
        if (glyph < 0 || glyph >= FONT_GLYPH_COUNT)
            fail_msg("U+%04X has no glyph", (unsigned)codepoints[i]);
        if (seen[glyph]++)
            fail_msg("U+%04X shares glyph %d with another character", (unsigned)codepoints[i], glyph);
        int ink = font_test_ink_in_rows(glyph, 0, FONT_CELL_H - 1);
        if (codepoints[i] == ' ')
            assert_int_equal(ink, 0);
        else if (ink == 0)
            fail_msg("glyph of U+%04X is empty", (unsigned)codepoints[i]);
    }
}

static void font_lacks_characters_outside_the_charset(void **state)
{
    assert_int_equal(font_glyph_index('a'), -1);
    assert_int_equal(font_glyph_index(0x17E /* ž */), -1);
    assert_int_equal(font_glyph_index('\n'), -1);
    assert_int_equal(font_glyph_index(0), -1);
    assert_int_equal(font_glyph_index(0xFFFD), -1);
}

static void font_glyphs_are_all_distinct(void **state)
{
    for (int a = 0; a < FONT_GLYPH_COUNT; a++)
        for (int b = a + 1; b < FONT_GLYPH_COUNT; b++)
            if (font_test_same_pixels(a, b))
                fail_msg("glyphs %d and %d look the same", a, b);
}

static void font_glyphs_never_touch_their_neighbours(void **state)
{
    /* The last column is the gap between one cell and the next. */
    for (int glyph = 0; glyph < FONT_GLYPH_COUNT; glyph++)
        for (int y = 0; y < FONT_CELL_H; y++)
            if (font_glyph_pixel(glyph, FONT_CELL_W - 1, y))
                fail_msg("glyph %d has ink in its gap column (row %d)", glyph, y);
}

static void font_capitals_and_digits_share_cap_height_and_baseline(void **state)
{
    const char *const letters = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    for (const char *c = letters; *c; c++) {
        char one[2] = {*c, 0};
        int glyph = font_test_glyph_of(one);
        if (font_test_ink_in_rows(glyph, FONT_CAP_TOP, FONT_CAP_TOP) == 0 ||
            font_test_ink_in_rows(glyph, FONT_BASELINE, FONT_BASELINE) == 0)
            fail_msg("'%c' does not reach from the cap height to the baseline", *c);
        if (font_test_ink_in_rows(glyph, 0, FONT_CAP_TOP - 1) != 0 ||
            font_test_ink_in_rows(glyph, FONT_BASELINE + 1, FONT_CELL_H - 1) != 0)
            fail_msg("'%c' has ink outside the cap height", *c);
    }
}

static void font_accented_capitals_are_their_base_letter_with_an_accent_on_top(void **state)
{
    static const char *const pairs[][2] = {
        {"Á", "A"}, {"Č", "C"}, {"Ď", "D"}, {"É", "E"}, {"Ě", "E"}, {"Í", "I"}, {"Ň", "N"}, {"Ó", "O"},
        {"Ř", "R"}, {"Š", "S"}, {"Ť", "T"}, {"Ú", "U"}, {"Ů", "U"}, {"Ý", "Y"}, {"Ž", "Z"},
    };
    for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
        int accented = font_test_glyph_of(pairs[i][0]);
        int base = font_test_glyph_of(pairs[i][1]);
        for (int y = FONT_CAP_TOP; y < FONT_CELL_H; y++)
            for (int x = 0; x < FONT_CELL_W; x++)
                if (font_glyph_pixel(accented, x, y) != font_glyph_pixel(base, x, y))
                    fail_msg("%s differs from %s at (%d, %d), below the accent zone", pairs[i][0],
                             pairs[i][1], x, y);
        if (font_test_ink_in_rows(accented, 0, FONT_CAP_TOP - 1) == 0)
            fail_msg("%s has no accent", pairs[i][0]);
        /* The accent must not touch the letter, or it would read as a blob. */
        if (font_test_ink_in_rows(accented, FONT_CAP_TOP - 1, FONT_CAP_TOP - 1) != 0)
            for (int x = 0; x < FONT_CELL_W; x++)
                for (int dx = -1; dx <= 1; dx++)
                    if (font_glyph_pixel(accented, x, FONT_CAP_TOP - 1) &&
                        font_glyph_pixel(accented, x + dx, FONT_CAP_TOP))
                        fail_msg("the accent of %s touches the letter", pairs[i][0]);
    }
    /* Acute, caron and ring are three different marks. */
    assert_false(font_test_same_pixels(font_test_glyph_of("É"), font_test_glyph_of("Ě")));
    assert_false(font_test_same_pixels(font_test_glyph_of("Ú"), font_test_glyph_of("Ů")));
}

static void font_glyph_pixel_is_blank_outside_the_cell(void **state)
{
    int glyph = font_test_glyph_of("#");
    assert_int_equal(font_glyph_pixel(glyph, -1, 5), 0);
    assert_int_equal(font_glyph_pixel(glyph, FONT_CELL_W, 5), 0);
    assert_int_equal(font_glyph_pixel(glyph, 2, -1), 0);
    assert_int_equal(font_glyph_pixel(glyph, 2, FONT_CELL_H), 0);
    assert_int_equal(font_glyph_pixel(-1, 2, 5), 0);
    assert_int_equal(font_glyph_pixel(FONT_GLYPH_COUNT, 2, 5), 0);
}

/* ---------------------------------------------------------------- UTF-8 */

static void font_utf8_decodes_one_to_three_byte_sequences(void **state)
{
    static const struct {
        const char *text;
        uint32_t codepoint;
        int length;
    } cases[] = {
        {"A", 'A', 1},
        {"\x7F", 0x7F, 1},
        {"\xC2\x80", 0x80, 2},
        {"\xC3\x81", 0xC1, 2},  /* Á */
        {"\xC5\xBD", 0x17D, 2}, /* Ž */
        {"\xDF\xBF", 0x7FF, 2},
        {"\xE0\xA0\x80", 0x800, 3},
        {"\xE2\x82\xAC", 0x20AC, 3}, /* € */
        {"\xEF\xBF\xBF", 0xFFFF, 3},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        uint32_t codepoint = 0;
        const char *next = font_utf8_next(cases[i].text, &codepoint);
        assert_int_equal(codepoint, cases[i].codepoint);
        assert_ptr_equal(next, cases[i].text + cases[i].length);
    }
    uint32_t codepoint = 1;
    const char *empty = "";
    assert_ptr_equal(font_utf8_next(empty, &codepoint), empty);
    assert_int_equal(codepoint, 0);
}

static void font_utf8_rejects_malformed_sequences_one_byte_at_a_time(void **state)
{
    static const char *const malformed[] = {
        "\x80Z", /* a continuation byte with no lead */
        "\xBFZ",
        "\xC3Z",             /* lead byte, then no continuation */
        "\xC3",              /* cut short by the end of the string */
        "\xE2\x82Z",         /* 3-byte sequence cut short */
        "\xC0\x80Z",         /* overlong NUL */
        "\xC1\xBFZ",         /* overlong 0x7F */
        "\xE0\x9F\xBFZ",     /* overlong 0x7FF */
        "\xED\xA0\x80Z",     /* UTF-16 surrogate */
        "\xF0\x9F\x98\x80Z", /* 4 bytes: beyond what the font covers */
        "\xF4\x80\x80\x80Z",
        "\xFFZ",
    };
    for (size_t i = 0; i < sizeof malformed / sizeof malformed[0]; i++) {
        uint32_t codepoint = 0;
        const char *next = font_utf8_next(malformed[i], &codepoint);
        if (codepoint != FONT_INVALID_CODEPOINT || next != malformed[i] + 1)
            fail_msg("case %d: got U+%04X after %d bytes", (int)i, (unsigned)codepoint,
                     (int)(next - malformed[i]));
    }
    /* Decoding resumes right after the bad byte. */
    uint32_t codepoint;
    const char *s = font_utf8_next("\xC3Z", &codepoint);
    font_utf8_next(s, &codepoint);
    assert_int_equal(codepoint, 'Z');
}

/* ---------------------------------------------------------------- measure */

static void font_measure_is_exact_in_pixels(void **state)
{
    float width, height;
    /* n characters: n cells, minus the gap after the last one. */
    font_measure("AB", 2, &width, &height);
    assert_true(width == (2 * FONT_CELL_W - FONT_GAP) * 2.0f);
    assert_true(height == FONT_CELL_H * 2.0f);

    /* Characters, not bytes: Czech capitals take two bytes each. */
    font_measure("ŽÁBA", 1, &width, &height);
    assert_true(width == 4 * FONT_CELL_W - FONT_GAP);

    /* Spaces are characters too, leading and trailing ones included. */
    font_measure(" A ", 3, &width, &height);
    assert_true(width == (3 * FONT_CELL_W - FONT_GAP) * 3.0f);

    /* Several lines: the widest line; every line a cell high, with the line
     * gap between lines but not after the last. */
    font_measure("AB\nCDEF\n", 0.5f, &width, &height);
    assert_true(width == (4 * FONT_CELL_W - FONT_GAP) * 0.5f);
    assert_true(height == (3 * FONT_CELL_H + 2 * FONT_LINE_GAP) * 0.5f);

    font_measure("", 4, &width, &height);
    assert_true(width == 0.0f);
    assert_true(height == FONT_CELL_H * 4.0f);
}

static void font_unknown_characters_take_a_cell_but_draw_nothing(void **state)
{
    float width, height;
    font_measure("AßB", 1, &width, &height);
    assert_true(width == 3 * FONT_CELL_W - FONT_GAP);
    font_quad quads[4];
    assert_int_equal(font_layout("AßB", 0, 0, 1, FONT_ALIGN_LEFT, quads, 4), 2);
    assert_true(quads[1].x0 == 2 * FONT_CELL_W);
    assert_int_equal(quads[1].glyph, font_test_glyph_of("B"));
}

/* ---------------------------------------------------------------- layout */

static void font_layout_places_one_quad_per_visible_glyph_on_the_cell_grid(void **state)
{
    font_quad quads[8];
    const float x = 10, y = 20, scale = 2;
    int count = font_layout("A B\nC", x, y, scale, FONT_ALIGN_LEFT, quads, 8);
    assert_int_equal(count, 3); /* the space draws nothing */
    const int expected_column[] = {0, 2, 0}, expected_line[] = {0, 0, 1};
    const char *const expected_glyph[] = {"A", "B", "C"};
    for (int i = 0; i < count; i++) {
        assert_true(quads[i].x0 == x + expected_column[i] * FONT_CELL_W * scale);
        assert_true(quads[i].x1 - quads[i].x0 == FONT_INK_W * scale);
        float line_advance = (FONT_CELL_H + FONT_LINE_GAP) * scale;
        assert_true(quads[i].y0 == y + expected_line[i] * line_advance);
        assert_true(quads[i].y1 - quads[i].y0 == FONT_CELL_H * scale);
        assert_int_equal(quads[i].glyph, font_test_glyph_of(expected_glyph[i]));
    }
}

static void font_layout_centres_a_line_symmetrically_around_the_point(void **state)
{
    font_quad quads[32];
    const float x = 100.5f, y = 40, scale = 3;
    int count =
        font_layout("SEGMENTATION FAULT", x, y, scale, FONT_ALIGN_CENTER_X | FONT_ALIGN_CENTER_Y, quads, 32);
    assert_int_equal(count, 17);
    float left = quads[0].x0, right = quads[0].x1, top = quads[0].y0, bottom = quads[0].y1;
    for (int i = 1; i < count; i++) {
        left = quads[i].x0 < left ? quads[i].x0 : left;
        right = quads[i].x1 > right ? quads[i].x1 : right;
        top = quads[i].y0 < top ? quads[i].y0 : top;
        bottom = quads[i].y1 > bottom ? quads[i].y1 : bottom;
    }
    assert_true(x - left == right - x);
    assert_true(y - top == bottom - y);
    /* And the ink spans exactly what measuring reports. */
    float width, height;
    font_measure("SEGMENTATION FAULT", scale, &width, &height);
    assert_true(right - left == width);
    assert_true(bottom - top == height);
}

static void font_layout_centres_every_line_on_its_own(void **state)
{
    font_quad quads[16];
    const float x = 50, y = 0;
    int count = font_layout("AB\nCDEF", x, y, 1, FONT_ALIGN_CENTER_X, quads, 16);
    assert_int_equal(count, 6);
    /* Line 1: quads 0..1; line 2: quads 2..5. */
    assert_true(x - quads[0].x0 == quads[1].x1 - x);
    assert_true(x - quads[2].x0 == quads[5].x1 - x);
    /* Without CENTER_Y, y is the top of the first line. */
    assert_true(quads[0].y0 == y);
}

static void font_layout_centres_a_block_of_lines_vertically(void **state)
{
    font_quad quads[16];
    const float x = 0, y = 300, scale = 4;
    int count = font_layout("THE\nEND\n.", x, y, scale, FONT_ALIGN_CENTER_Y, quads, 16);
    assert_int_equal(count, 7);
    assert_true(y - quads[0].y0 == quads[6].y1 - y);
    /* Lines stay left-aligned on x without CENTER_X. */
    assert_true(quads[0].x0 == x && quads[3].x0 == x && quads[6].x0 == x);
}

static void font_layout_counts_past_a_full_buffer_without_writing_it(void **state)
{
    font_quad quads[3];
    memset(quads, 0, sizeof quads);
    quads[2].glyph = 12345;
    assert_int_equal(font_layout("ABCD", 0, 0, 1, FONT_ALIGN_LEFT, quads, 2), 4);
    assert_int_equal(quads[2].glyph, 12345);
    assert_int_equal(font_layout("A B", 0, 0, 1, FONT_ALIGN_LEFT, NULL, 0), 2);
}

/* ---------------------------------------------------------------- atlas */

static void font_atlas_shows_each_quads_glyph_at_its_coordinates(void **state)
{
    static uint8_t atlas[FONT_ATLAS_W * FONT_ATLAS_H];
    int width = 0, height = 0;
    memset(atlas, 7, sizeof atlas); /* neither 0 nor 255: every byte must be written */
    font_build_atlas(atlas, &width, &height);
    assert_int_equal(width * height, (int)sizeof atlas);

    font_quad quads[FONT_GLYPH_COUNT];
    uint32_t codepoints[FONT_TEST_MAX_CHARSET];
    int characters = font_test_read_charset(codepoints, FONT_TEST_MAX_CHARSET);
    for (int c = 0; c < characters; c++) {
        char utf8[4] = {0};
        if (codepoints[c] < 0x80) {
            utf8[0] = (char)codepoints[c];
        } else {
            utf8[0] = (char)(0xC0 | codepoints[c] >> 6);
            utf8[1] = (char)(0x80 | (codepoints[c] & 0x3F));
        }
        if (codepoints[c] == ' ')
            continue;
        assert_int_equal(font_layout(utf8, 0, 0, 1, FONT_ALIGN_LEFT, quads, 1), 1);
        /* Texel (x, y) of the quad's atlas rectangle is pixel (x, y) of the glyph. */
        int atlas_x0 = (int)(quads[0].u0 * width + 0.5f);
        int atlas_x1 = (int)(quads[0].u1 * width + 0.5f);
        assert_int_equal(atlas_x1 - atlas_x0, FONT_INK_W);
        assert_true(quads[0].v0 == 0.0f && quads[0].v1 == 1.0f);
        for (int y = 0; y < height; y++)
            for (int x = 0; x < FONT_INK_W; x++) {
                uint8_t expected = font_glyph_pixel(quads[0].glyph, x, y) ? 255 : 0;
                if (atlas[y * width + atlas_x0 + x] != expected)
                    fail_msg("atlas differs from glyph U+%04X at (%d, %d)", (unsigned)codepoints[c], x, y);
            }
    }
    for (size_t i = 0; i < sizeof atlas; i++)
        assert_true(atlas[i] == 0 || atlas[i] == 255);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(font_has_a_glyph_for_every_charset_character),
        cmocka_unit_test(font_lacks_characters_outside_the_charset),
        cmocka_unit_test(font_glyphs_are_all_distinct),
        cmocka_unit_test(font_glyphs_never_touch_their_neighbours),
        cmocka_unit_test(font_capitals_and_digits_share_cap_height_and_baseline),
        cmocka_unit_test(font_accented_capitals_are_their_base_letter_with_an_accent_on_top),
        cmocka_unit_test(font_glyph_pixel_is_blank_outside_the_cell),
        cmocka_unit_test(font_utf8_decodes_one_to_three_byte_sequences),
        cmocka_unit_test(font_utf8_rejects_malformed_sequences_one_byte_at_a_time),
        cmocka_unit_test(font_measure_is_exact_in_pixels),
        cmocka_unit_test(font_unknown_characters_take_a_cell_but_draw_nothing),
        cmocka_unit_test(font_layout_places_one_quad_per_visible_glyph_on_the_cell_grid),
        cmocka_unit_test(font_layout_centres_a_line_symmetrically_around_the_point),
        cmocka_unit_test(font_layout_centres_every_line_on_its_own),
        cmocka_unit_test(font_layout_centres_a_block_of_lines_vertically),
        cmocka_unit_test(font_layout_counts_past_a_full_buffer_without_writing_it),
        cmocka_unit_test(font_atlas_shows_each_quads_glyph_at_its_coordinates),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
