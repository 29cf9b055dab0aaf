/* font2c.c — see font2c.h. A build-time tool: comfortable, strict and
 * chatty rather than small. */
#include "font2c.h"

#include "tool_text.h"

#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#define FONT2C_MAX_IMAGE_SIDE 4096
#define FONT2C_NO_CODEPOINT 0xFFFFFFFFu

/* ---------------------------------------------------------------- helpers */

/* The whole file, NUL-terminated (a NUL inside is reported by the parsers
 * as an unexpected character). */
static char *font2c_read_file(const char *path, size_t *size, FILE *err)
{
    FILE *file = fopen(path, "rb");
    if (!file) {
        fprintf(err, "%s: cannot open\n", path);
        return NULL;
    }
    size_t capacity = 4096, length = 0;
    char *text = malloc(capacity);
    size_t got;
    while (text && (got = fread(text + length, 1, capacity - length - 1, file)) > 0) {
        length += got;
        if (length + 1 == capacity) {
            char *bigger = realloc(text, capacity * 2);
            if (!bigger)
                free(text);
            text = bigger;
            capacity *= 2;
        }
    }
    bool failed = ferror(file) != 0;
    fclose(file);
    if (!text || failed) {
        fprintf(err, "%s: cannot read\n", path);
        free(text);
        return NULL;
    }
    text[length] = '\0';
    if (size)
        *size = length;
    return text;
}

/* Strict UTF-8 (1 to 4 bytes, no overlong forms, no surrogates). Returns the
 * sequence length, or 0 when the bytes at s are not valid UTF-8. */
static int font2c_utf8_decode(const unsigned char *s, size_t available, uint32_t *codepoint)
{
    static const uint32_t smallest[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (available == 0)
        return 0;
    unsigned char lead = s[0];
    int length = lead < 0x80                   ? 1
                 : lead >= 0xC0 && lead < 0xE0 ? 2
                 : lead >= 0xE0 && lead < 0xF0 ? 3
                 : lead >= 0xF0 && lead < 0xF8 ? 4
                                               : 0;
    if (length == 0 || (size_t)length > available)
        return 0;
    uint32_t value = length == 1 ? lead : lead & (0x7Fu >> length);
    for (int i = 1; i < length; i++) {
        if ((s[i] & 0xC0) != 0x80)
            return 0;
        value = value << 6 | (s[i] & 0x3Fu);
    }
    if (value < smallest[length] || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF))
        return 0;
    *codepoint = value;
    return length;
}

static int font2c_utf8_encode(uint32_t codepoint, char *out)
{
    if (codepoint < 0x80) {
        out[0] = (char)codepoint;
        return 1;
    }
    if (codepoint < 0x800) {
        out[0] = (char)(0xC0 | codepoint >> 6);
        out[1] = (char)(0x80 | (codepoint & 0x3F));
        return 2;
    }
    if (codepoint < 0x10000) {
        out[0] = (char)(0xE0 | codepoint >> 12);
        out[1] = (char)(0x80 | (codepoint >> 6 & 0x3F));
        out[2] = (char)(0x80 | (codepoint & 0x3F));
        return 3;
    }
    out[0] = (char)(0xF0 | codepoint >> 18);
    out[1] = (char)(0x80 | (codepoint >> 12 & 0x3F));
    out[2] = (char)(0x80 | (codepoint >> 6 & 0x3F));
    out[3] = (char)(0x80 | (codepoint & 0x3F));
    return 4;
}

/* "'X' (U+0058)", with control characters spelled as C escapes so that the
 * message stays on one line. */
static const char *font2c_describe(uint32_t codepoint, char *buffer, size_t size)
{
    static const char *const control_names[] = {
        ['\a'] = "\\a", ['\b'] = "\\b", ['\t'] = "\\t", ['\n'] = "\\n",
        ['\v'] = "\\v", ['\f'] = "\\f", ['\r'] = "\\r",
    };
    char shown[8] = {0};
    if (codepoint < sizeof control_names / sizeof control_names[0] && control_names[codepoint])
        strcpy(shown, control_names[codepoint]);
    else if (codepoint < 0x20 || codepoint == 0x7F)
        strcpy(shown, "?");
    else
        shown[font2c_utf8_encode(codepoint, shown)] = '\0';
    snprintf(buffer, size, "'%s' (U+%04X)", shown, (unsigned)codepoint);
    return buffer;
}

static int font2c_find_glyph(const font2c_font *font, uint32_t codepoint)
{
    for (int i = 0; i < font->glyph_count; i++)
        if (font->codepoint[i] == codepoint)
            return i;
    return -1;
}

/* The capital of a lowercase Latin letter (Basic Latin, Latin-1 and Latin
 * Extended-A, which covers Czech), or FONT2C_NO_CODEPOINT. */
static uint32_t font2c_capital_of(uint32_t c)
{
    if (c >= 'a' && c <= 'z')
        return c - 32;
    if (c >= 0xE0 && c <= 0xFE && c != 0xF7)
        return c - 32;
    /* Latin Extended-A pairs a capital with its small letter; the pairs start
     * on an even codepoint except in 0x139..0x148 and 0x179..0x17E. */
    bool odd_capitals = (c >= 0x139 && c <= 0x148) || (c >= 0x179 && c <= 0x17E);
    if (odd_capitals)
        return (c & 1) ? FONT2C_NO_CODEPOINT : c - 1;
    if (c >= 0x100 && c <= 0x177 && c != 0x138)
        return (c & 1) ? c - 1 : FONT2C_NO_CODEPOINT;
    return FONT2C_NO_CODEPOINT;
}

/* ---------------------------------------------------------------- charset */

/* Glyph indices in codepoint order. Insertion sort: 256 glyphs at most, and
 * qsort would need the font as hidden state to compare indices. */
static void font2c_sorted_order(const font2c_font *font, int *order)
{
    for (int i = 0; i < font->glyph_count; i++) {
        int j = i;
        order[i] = i;
        while (j > 0 && font->codepoint[order[j - 1]] > font->codepoint[order[j]]) {
            int swap = order[j];
            order[j] = order[j - 1];
            order[j - 1] = swap;
            j--;
        }
    }
}

/* The output stores each codepoint as a one-byte step from the previous. */
static int font2c_check_steps(const char *path, const font2c_font *font, FILE *err)
{
    int order[FONT2C_MAX_GLYPHS];
    font2c_sorted_order(font, order);
    uint32_t previous = 0;
    for (int i = 0; i < font->glyph_count; i++) {
        uint32_t codepoint = font->codepoint[order[i]];
        if (codepoint - previous > FONT2C_MAX_STEP) {
            char shown[32];
            tool_say_at(err, path, font->charset_line[order[i]],
                        "%s is %u above the next lower character; the glyph table "
                        "steps at most %d from one codepoint to the next\n",
                        font2c_describe(codepoint, shown, sizeof shown), (unsigned)(codepoint - previous),
                        FONT2C_MAX_STEP);
            return 1;
        }
        previous = codepoint;
    }
    return 0;
}

int font2c_read_charset(const char *path, font2c_font *font, FILE *err)
{
    char *text = font2c_read_file(path, NULL, err);
    if (!text)
        return 1;
    int errors = 0;
    font->glyph_count = 0;
    font->grid_columns = 0;
    font->grid_rows = 0;
    tool_lines lines = {.next = text};
    const char *start;
    size_t line_length;
    while (errors == 0 && tool_next_line(&lines, &start, &line_length)) {
        const char *end = start + line_length;
        if (end > start && end[-1] == '\r')
            end--;
        if (*start != '|')
            continue;
        const char *close = end - 1;
        if (close <= start || *close != '|') {
            tool_say_at(err, path, lines.line,
                        "a row must end with '|' (it marks where trailing spaces end)\n");
            errors++;
            break;
        }
        int columns = 0;
        for (const char *p = start + 1; p < close;) {
            uint32_t codepoint;
            int length = font2c_utf8_decode((const unsigned char *)p, (size_t)(close - p), &codepoint);
            char shown[32];
            if (length == 0) {
                tool_say_at(err, path, lines.line, "invalid UTF-8\n");
                errors++;
                break;
            }
            p += length;
            if (codepoint < 0x20 || codepoint == 0x7F) {
                tool_say_at(err, path, lines.line, "control character %s cannot be a glyph\n",
                            font2c_describe(codepoint, shown, sizeof shown));
                errors++;
                break;
            }
            if (codepoint > 0xFFFF) {
                tool_say_at(err, path, lines.line, "%s is outside the Basic Multilingual Plane, which the "
                        "runtime's UTF-8 decoder covers\n", font2c_describe(codepoint, shown, sizeof shown));
                errors++;
                break;
            }
            int twin = font2c_find_glyph(font, codepoint);
            if (twin >= 0) {
                tool_say_at(err, path, lines.line, "%s is listed twice (first on line %d)\n",
                            font2c_describe(codepoint, shown, sizeof shown), font->charset_line[twin]);
                errors++;
                break;
            }
            if (font->glyph_count == FONT2C_MAX_GLYPHS) {
                tool_say_at(err, path, lines.line, "more than %d characters\n", FONT2C_MAX_GLYPHS);
                errors++;
                break;
            }
            font->codepoint[font->glyph_count] = codepoint;
            font->charset_line[font->glyph_count] = lines.line;
            font->grid_column[font->glyph_count] = columns;
            font->grid_row[font->glyph_count] = font->grid_rows;
            font->glyph_count++;
            columns++;
        }
        if (errors == 0 && columns == 0) {
            tool_say_at(err, path, lines.line, "empty row\n");
            errors++;
        }
        if (columns > font->grid_columns)
            font->grid_columns = columns;
        font->grid_rows++;
    }
    if (errors == 0 && font->glyph_count == 0) {
        fprintf(err, "%s: no rows of characters (lines that start with '|')\n", path);
        errors++;
    }
    if (errors == 0)
        errors = font2c_check_steps(path, font, err);
    free(text);
    return errors;
}

/* ---------------------------------------------------------------- PBM */

typedef struct font2c_pbm_reader {
    const char *path;
    const char *p;
    int line;
    FILE *err;
} font2c_pbm_reader;

/* Whitespace and '#' comments may stand anywhere between tokens. */
static void font2c_pbm_skip_blank(font2c_pbm_reader *r)
{
    for (;;) {
        if (*r->p == '#') {
            while (*r->p && *r->p != '\n')
                r->p++;
        } else if (*r->p == '\n') {
            r->line++;
            r->p++;
        } else if (*r->p == ' ' || *r->p == '\t' || *r->p == '\r' || *r->p == '\v' || *r->p == '\f') {
            r->p++;
        } else {
            return;
        }
    }
}

static bool font2c_pbm_read_size(font2c_pbm_reader *r, const char *what, int *value)
{
    font2c_pbm_skip_blank(r);
    if (*r->p < '0' || *r->p > '9') {
        tool_say_at(r->err, r->path, r->line, "expected the image %s (a decimal number)\n", what);
        return false;
    }
    long number = 0;
    while (*r->p >= '0' && *r->p <= '9' && number <= FONT2C_MAX_IMAGE_SIDE)
        number = number * 10 + (*r->p++ - '0');
    if (number == 0 || number > FONT2C_MAX_IMAGE_SIDE) {
        tool_say_at(r->err, r->path, r->line, "image %s must be 1..%d\n", what, FONT2C_MAX_IMAGE_SIDE);
        return false;
    }
    *value = (int)number;
    return true;
}

/* Reads the raster into ink (1 byte a pixel) and remembers each pixel's text
 * line, so that a complaint about a glyph can point into the file. */
static int font2c_pbm_read_raster(font2c_pbm_reader *r, int width, int height, uint8_t *ink, int *pixel_line)
{
    int count = width * height;
    for (int i = 0; i < count; i++) {
        font2c_pbm_skip_blank(r);
        if (*r->p == '\0') {
            tool_say_at(r->err, r->path, r->line, "the raster ends after %d of %d pixels\n", i, count);
            return 1;
        }
        if (*r->p != '0' && *r->p != '1') {
            tool_say_at(r->err, r->path, r->line, "unexpected '%c' in the raster (only 0 and 1 may appear)\n",
                        *r->p >= 0x20 && *r->p < 0x7F ? *r->p : '?');
            return 1;
        }
        ink[i] = (uint8_t)(*r->p++ - '0');
        pixel_line[i] = r->line;
    }
    font2c_pbm_skip_blank(r);
    if (*r->p != '\0') {
        tool_say_at(r->err, r->path, r->line, "data after the last of %d pixels\n", count);
        return 1;
    }
    return 0;
}

/* Every cell the charset names becomes a glyph; the rest must stay blank. */
static int font2c_cut_glyphs(const char *path, font2c_font *font, int width, const uint8_t *ink,
                             const int *pixel_line, FILE *err)
{
    int errors = 0;
    int cells = font->grid_columns * font->grid_rows;
    int *cell_glyph = malloc((size_t)cells * sizeof *cell_glyph);
    if (!cell_glyph) {
        fprintf(err, "%s: out of memory\n", path);
        return 1;
    }
    for (int i = 0; i < cells; i++)
        cell_glyph[i] = -1;
    for (int g = 0; g < font->glyph_count; g++)
        cell_glyph[font->grid_row[g] * font->grid_columns + font->grid_column[g]] = g;

    char shown[32];
    for (int cell = 0; cell < cells; cell++) {
        int column = cell % font->grid_columns, row = cell / font->grid_columns;
        int g = cell_glyph[cell];
        bool any_ink = false;
        for (int y = 0; y < FONT2C_CELL_H; y++) {
            uint8_t bits = 0;
            for (int x = 0; x < FONT2C_CELL_W; x++) {
                int pixel = (row * FONT2C_CELL_H + y) * width + column * FONT2C_CELL_W + x;
                if (!ink[pixel])
                    continue;
                any_ink = true;
                if (g < 0) {
                    tool_say_at(err, path, pixel_line[pixel],
                                "pixel (%d, %d) is inked in cell (column %d, row %d), "
                                "which the charset leaves empty\n",
                            column * FONT2C_CELL_W + x, row * FONT2C_CELL_H + y, column, row);
                    free(cell_glyph);
                    return errors + 1;
                }
                if (x >= FONT2C_INK_W) {
                    tool_say_at(err, path, pixel_line[pixel],
                                "glyph %s draws in column %d of its cell (pixel %d, %d); "
                            "that column is the letter gap and must stay blank\n",
                            font2c_describe(font->codepoint[g], shown, sizeof shown), x,
                            column * FONT2C_CELL_W + x, row * FONT2C_CELL_H + y);
                    free(cell_glyph);
                    return errors + 1;
                }
                bits |= (uint8_t)(1u << x);
            }
            if (g >= 0)
                font->rows[g][y] = bits;
        }
        if (g < 0)
            continue;
        bool is_space = font->codepoint[g] == ' ';
        if (is_space && any_ink) {
            fprintf(err, "%s: glyph ' ' (U+0020) in cell (column %d, row %d) must be blank\n", path, column,
                    row);
            errors++;
        } else if (!is_space && !any_ink) {
            fprintf(err, "%s: glyph %s in cell (column %d, row %d) is empty\n", path,
                    font2c_describe(font->codepoint[g], shown, sizeof shown), column, row);
            errors++;
        }
    }
    free(cell_glyph);
    for (int a = 0; a < font->glyph_count && errors == 0; a++)
        for (int b = a + 1; b < font->glyph_count; b++)
            if (memcmp(font->rows[a], font->rows[b], FONT2C_CELL_H) == 0) {
                char other[32];
                fprintf(err, "%s: glyphs %s and %s are identical\n", path,
                        font2c_describe(font->codepoint[a], shown, sizeof shown),
                        font2c_describe(font->codepoint[b], other, sizeof other));
                errors++;
                break;
            }
    return errors;
}

int font2c_read_pbm(const char *path, font2c_font *font, FILE *err)
{
    char *text = font2c_read_file(path, NULL, err);
    if (!text)
        return 1;
    font2c_pbm_reader reader = {path, text, 1, err};
    int errors = 0, width = 0, height = 0;
    if (strncmp(text, "P1", 2) != 0) {
        if (strncmp(text, "P4", 2) == 0)
            fprintf(err, "%s:1: binary PBM (P4); export it as plain/ASCII PBM (P1)\n", path);
        else
            fprintf(err, "%s:1: not a plain PBM (the file must start with \"P1\")\n", path);
        free(text);
        return 1;
    }
    reader.p += 2;
    if (!font2c_pbm_read_size(&reader, "width", &width) ||
        !font2c_pbm_read_size(&reader, "height", &height)) {
        free(text);
        return 1;
    }
    int want_width = font->grid_columns * FONT2C_CELL_W;
    int want_height = font->grid_rows * FONT2C_CELL_H;
    if (width != want_width || height != want_height) {
        fprintf(err,
                "%s: image is %dx%d, but the charset lays its characters out in a grid "
                "%d cells wide and %d high, which needs %dx%d (%dx%d pixels a cell)\n",
                path, width, height, font->grid_columns, font->grid_rows, want_width, want_height,
                FONT2C_CELL_W, FONT2C_CELL_H);
        free(text);
        return 1;
    }
    uint8_t *ink = malloc((size_t)width * (size_t)height);
    int *pixel_line = malloc((size_t)width * (size_t)height * sizeof *pixel_line);
    if (!ink || !pixel_line) {
        fprintf(err, "%s: out of memory\n", path);
        errors = 1;
    } else {
        errors = font2c_pbm_read_raster(&reader, width, height, ink, pixel_line);
        if (errors == 0)
            errors = font2c_cut_glyphs(path, font, width, ink, pixel_line, err);
    }
    free(ink);
    free(pixel_line);
    free(text);
    return errors;
}

/* ---------------------------------------------------------------- --check */

#define FONT2C_MAX_LITERAL 16384

typedef struct font2c_literal {
    char bytes[FONT2C_MAX_LITERAL];
    int line[FONT2C_MAX_LITERAL]; /* source line of each byte */
    int length;
    bool overflow;
} font2c_literal;

static void font2c_literal_put(font2c_literal *literal, char byte, int line)
{
    if (literal->length == FONT2C_MAX_LITERAL) {
        literal->overflow = true;
        return;
    }
    literal->bytes[literal->length] = byte;
    literal->line[literal->length] = line;
    literal->length++;
}

static int font2c_hex_digit(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

/* Reads one escape sequence after its backslash into the literal. Returns
 * false on a malformed one. */
static bool font2c_read_escape(const char **cursor, int *line, font2c_literal *literal)
{
    const char *p = *cursor;
    int at = *line;
    char c = *p++;
    switch (c) {
    case 'n': font2c_literal_put(literal, '\n', at); break;
    case 't': font2c_literal_put(literal, '\t', at); break;
    case 'r': font2c_literal_put(literal, '\r', at); break;
    case 'a': font2c_literal_put(literal, '\a', at); break;
    case 'b': font2c_literal_put(literal, '\b', at); break;
    case 'f': font2c_literal_put(literal, '\f', at); break;
    case 'v': font2c_literal_put(literal, '\v', at); break;
    case '\\':
    case '\'':
    case '"':
    case '?': font2c_literal_put(literal, c, at); break;
    case '\n': (*line)++; break; /* line continuation */
    case 'x': {
        int value = 0, digits = 0, digit;
        while ((digit = font2c_hex_digit(*p)) >= 0) {
            if (value <= 0xFF)
                value = value * 16 + digit;
            p++;
            digits++;
        }
        if (digits == 0 || value > 0xFF)
            return false;
        font2c_literal_put(literal, (char)value, at);
        break;
    }
    case 'u':
    case 'U': {
        int digits = c == 'u' ? 4 : 8;
        uint32_t value = 0;
        for (int i = 0; i < digits; i++) {
            int digit = font2c_hex_digit(*p++);
            if (digit < 0)
                return false;
            value = value * 16 + (uint32_t)digit;
        }
        if (value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF))
            return false;
        char utf8[4];
        int length = font2c_utf8_encode(value, utf8);
        for (int i = 0; i < length; i++)
            font2c_literal_put(literal, utf8[i], at);
        break;
    }
    default:
        if (c >= '0' && c <= '7') {
            int value = c - '0';
            for (int i = 0; i < 2 && *p >= '0' && *p <= '7'; i++)
                value = value * 8 + (*p++ - '0');
            if (value > 0xFF)
                return false;
            font2c_literal_put(literal, (char)value, at);
            break;
        }
        return false;
    }
    *cursor = p;
    return true;
}

/* One error a literal, for its first unsupported character: a caption typed
 * in lowercase would otherwise drown the build log in one line a letter. */
static int font2c_check_literal(const char *path, const font2c_literal *literal, const font2c_font *font,
                                bool release, FILE *err)
{
    int unsupported = 0, first_line = 0;
    uint32_t first = 0;
    for (int i = 0; i < literal->length;) {
        uint32_t codepoint;
        int length = font2c_utf8_decode((const unsigned char *)literal->bytes + i,
                                        (size_t)(literal->length - i), &codepoint);
        if (length == 0) {
            tool_say_at(err, path, literal->line[i], "invalid UTF-8 in a string literal\n");
            return 1;
        }
        if (release && codepoint != '\n' && codepoint >= FONT2C_RELEASE_LIMIT) {
            tool_say_at(err, path, literal->line[i],
                        "character %s is not in the release's font (only the dev build has the glyphs past ASCII)\n",
                        font2c_describe(codepoint, (char[32]){0}, 32));
            return 1;
        }
        if (codepoint != '\n' && font2c_find_glyph(font, codepoint) < 0 && unsupported++ == 0) {
            first = codepoint;
            first_line = literal->line[i];
        }
        i += length;
    }
    if (unsupported == 0)
        return 0;
    char shown[32], capital[32];
    uint32_t upper = font2c_capital_of(first);
    tool_say_at(err, path, first_line, "unsupported character %s",
                font2c_describe(first, shown, sizeof shown));
    if (upper != FONT2C_NO_CODEPOINT && font2c_find_glyph(font, upper) >= 0)
        fprintf(err, "; the font has capitals only, write %s",
                font2c_describe(upper, capital, sizeof capital));
    else if (upper != FONT2C_NO_CODEPOINT)
        fprintf(err, "; the font has capitals only");
    if (unsupported > 1)
        fprintf(err, " (and %d more in this string)", unsupported - 1);
    fputc('\n', err);
    return 1;
}

/* A small C lexer: enough to find string literals while skipping comments,
 * character constants and #include file names. */
int font2c_check_source(const char *path, const font2c_font *font, bool release, FILE *err)
{
    char *text = font2c_read_file(path, NULL, err);
    if (!text)
        return 1;
    static font2c_literal literal; /* too large for the stack */
    int errors = 0, line = 1;
    bool line_start = true; /* only whitespace so far on this line */
    const char *p = text;
    while (*p) {
        char c = *p;
        if (c == '\n') {
            line++;
            line_start = true;
            p++;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\r') {
            p++;
            continue;
        }
        if (c == '#' && line_start) {
            const char *word = p + 1;
            while (*word == ' ' || *word == '\t')
                word++;
            if (strncmp(word, "include", 7) == 0) {
                while (*p && *p != '\n')
                    p++;
                continue;
            }
        }
        line_start = false;
        if (c == '/' && p[1] == '/') {
            while (*p && *p != '\n')
                p++;
        } else if (c == '/' && p[1] == '*') {
            p += 2;
            while (*p && !(p[0] == '*' && p[1] == '/'))
                line += *p++ == '\n';
            if (*p)
                p += 2;
        } else if (c == '\'') {
            p++;
            while (*p && *p != '\'' && *p != '\n')
                p += (p[0] == '\\' && p[1]) ? 2 : 1;
            if (*p == '\'')
                p++;
        } else if (c == '"') {
            int start_line = line;
            literal.length = 0;
            literal.overflow = false;
            p++;
            while (*p && *p != '"' && *p != '\n') {
                if (*p == '\\') {
                    p++;
                    if (!font2c_read_escape(&p, &line, &literal)) {
                        tool_say_at(err, path, line, "malformed escape sequence\n");
                        free(text);
                        return errors + 1;
                    }
                } else {
                    font2c_literal_put(&literal, *p++, line);
                }
            }
            if (*p != '"') {
                tool_say_at(err, path, start_line, "unterminated string literal\n");
                free(text);
                return errors + 1;
            }
            p++;
            if (literal.overflow) {
                tool_say_at(err, path, start_line, "string literal longer than %d bytes\n",
                            FONT2C_MAX_LITERAL);
                free(text);
                return errors + 1;
            }
            errors += font2c_check_literal(path, &literal, font, release, err);
        } else {
            p++;
        }
    }
    free(text);
    return errors;
}

/* ---------------------------------------------------------------- output */

/* Before sorted glyph i (or past the last): opens the dev-only part of a
 * table at the first glyph past ASCII and closes it after the last. The
 * release's tables keep their length, so the atlas keeps its layout; its
 * cells past ASCII stay blank. */
static void font2c_release_guard(FILE *out, const font2c_font *font, const int *order, int i)
{
    bool dev_only = i < font->glyph_count && font->codepoint[order[i]] >= FONT2C_RELEASE_LIMIT;
    bool previous_dev_only = i > 0 && font->codepoint[order[i - 1]] >= FONT2C_RELEASE_LIMIT;
    if (dev_only && !previous_dev_only)
        fprintf(out, "#if MM_DEV /* past ASCII: the dev build's --lang only; blank in the release */\n");
    if (!dev_only && previous_dev_only)
        fprintf(out, "#endif\n");
}

int font2c_write_header(const char *path, const font2c_font *font, const char *pbm_path, FILE *err)
{
    int order[FONT2C_MAX_GLYPHS];
    font2c_sorted_order(font, order);
    uint32_t previous = 0;
    char shown[32];
    FILE *out = fopen(path, "wb");
    if (!out) {
        fprintf(err, "%s: cannot create\n", path);
        return 1;
    }
    fprintf(out,
            "/* font_data.h — generated by tools/font2c from %s; do not edit.\n"
            " * Edit the PBM (and the charset beside it) and rebuild. */\n"
            "#ifndef FONT_DATA_H\n#define FONT_DATA_H\n"
            "#define FONT_DATA_GLYPH_COUNT %d\n"
            "#define FONT_DATA_CELL_W %d\n#define FONT_DATA_CELL_H %d\n"
            "#define FONT_DATA_INK_W %d\n#endif\n\n"
            "#if defined(FONT_DATA_IMPLEMENTATION) && !defined(FONT_DATA_IMPLEMENTED)\n"
            "#define FONT_DATA_IMPLEMENTED\n"
            "/* Glyphs in codepoint order: glyph g's codepoint is the sum of steps[0..g]. */\n"
            "static const unsigned char font_data_codepoint_steps[FONT_DATA_GLYPH_COUNT] = {\n",
            pbm_path, font->glyph_count, FONT2C_CELL_W, FONT2C_CELL_H, FONT2C_INK_W);
    previous = 0;
    for (int i = 0; i < font->glyph_count; i++) {
        uint32_t codepoint = font->codepoint[order[i]];
        font2c_release_guard(out, font, order, i);
        fprintf(out, "    %3u, /* %s */\n", (unsigned)(codepoint - previous),
                font2c_describe(codepoint, shown, sizeof shown));
        previous = codepoint;
    }
    font2c_release_guard(out, font, order, font->glyph_count);
    fprintf(out, "};\n\n/* Glyph g, row y (0 = top): bit x is pixel (x, y), 1 = ink. */\n"
                 "static const unsigned char font_data_rows[FONT_DATA_GLYPH_COUNT * "
                 "FONT_DATA_CELL_H] = {\n");
    for (int i = 0; i < font->glyph_count; i++) {
        font2c_release_guard(out, font, order, i);
        fprintf(out, "    /* %-14s */", font2c_describe(font->codepoint[order[i]], shown, sizeof shown));
        for (int y = 0; y < FONT2C_CELL_H; y++)
            fprintf(out, " 0x%02X,", font->rows[order[i]][y]);
        fputc('\n', out);
    }
    font2c_release_guard(out, font, order, font->glyph_count);
    fprintf(out, "};\n#endif\n");
    bool failed = ferror(out) != 0;
    failed |= fclose(out) != 0;
    if (failed) {
        fprintf(err, "%s: write failed\n", path);
        return 1;
    }
    return 0;
}

/* ---------------------------------------------------------------- main */

static void font2c_usage(FILE *err)
{
    fprintf(err, "usage: font2c -o OUT.h --charset CHARSET.txt FONT.pbm [--check FILE...] "
                 "[--release-check FILE...]\n");
}

int font2c_main(int argc, char **argv, FILE *err)
{
    const char *out_path = NULL, *charset_path = NULL, *pbm_path = NULL;
    /* Each file to check, and whether the release shows its text. */
    const char *check_path[FONT2C_MAX_CHECKS];
    bool check_release[FONT2C_MAX_CHECKS];
    int check_count = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-o") == 0 && i + 1 < argc) {
            out_path = argv[++i];
        } else if (strcmp(argv[i], "--charset") == 0 && i + 1 < argc) {
            charset_path = argv[++i];
        } else if (strcmp(argv[i], "--check") == 0 || strcmp(argv[i], "--release-check") == 0) {
            bool release = argv[i][2] == 'r';
            for (; i + 1 < argc && strncmp(argv[i + 1], "--", 2) != 0; i++) {
                if (check_count == FONT2C_MAX_CHECKS) {
                    fprintf(err, "font2c: more than %d files to check\n", FONT2C_MAX_CHECKS);
                    return 1;
                }
                check_path[check_count] = argv[i + 1];
                check_release[check_count++] = release;
            }
        } else if (argv[i][0] != '-' && !pbm_path) {
            pbm_path = argv[i];
        } else {
            font2c_usage(err);
            return 1;
        }
    }
    if (!out_path || !charset_path || !pbm_path) {
        font2c_usage(err);
        return 1;
    }

    static font2c_font font;
    memset(&font, 0, sizeof font);
    int errors = font2c_read_charset(charset_path, &font, err);
    if (errors == 0)
        errors = font2c_read_pbm(pbm_path, &font, err);
    for (int i = 0; errors == 0 && i < check_count; i++)
        errors += font2c_check_source(check_path[i], &font, check_release[i], err);

    /* Written beside the target and renamed, so that a reader never sees half
     * a header; on failure an older header goes too, so that a failed build
     * cannot be mistaken for a current one. */
    char temporary[4096];
    snprintf(temporary, sizeof temporary, "%s.tmp", out_path);
    if (errors == 0)
        errors = font2c_write_header(temporary, &font, pbm_path, err);
    if (errors == 0 && rename(temporary, out_path) != 0) {
        fprintf(err, "%s: cannot rename %s to it\n", out_path, temporary);
        errors = 1;
    }
    if (errors) {
        remove(temporary);
        remove(out_path);
        return 1;
    }
    return 0;
}
