/* font2c.h — build-time converter of the bitmap font into C data.
 *
 *     font2c -o build/gen/font_data.h --charset assets/font/charset.txt \
 *            assets/font/font.pbm [--check src/story/text.h ...] \
 *            [--release-check src/story/text.h ...]
 *
 * Reads the font image (a plain P1 PBM, a grid of 6x12 cells) and the
 * character set (which character each cell holds, format described at the top
 * of assets/font/charset.txt), validates both, and writes a header for
 * src/text/font.c:
 *
 *     FONT_DATA_GLYPH_COUNT, FONT_DATA_CELL_W, FONT_DATA_CELL_H   (always)
 *     font_data_codepoint_steps[], font_data_rows[]   (#ifdef FONT_DATA_IMPLEMENTATION)
 *
 * Glyphs are sorted by codepoint; glyph g's codepoint is the sum of
 * steps[0..g] (one byte a glyph: sorted codepoints are close together), and
 * its pixel (x, y) is bit x of rows[g * 12 + y]. Only the 5 ink columns are
 * stored: column 5 is the letter gap and font2c refuses a font that draws in it.
 *
 * Also refused, each with the line to fix: an image whose size is not the
 * charset's grid (6 px a column, 12 a row), a binary (P4) PBM, a raster
 * with anything but 0 and 1 or too few pixels, ink in a cell the charset
 * leaves empty, an empty glyph (space aside), two identical glyphs, and a
 * character listed twice.
 *
 * --check FILE...: every C string literal in FILE (after escapes, UTF-8) must
 * use only characters the font has, '\n' (line break) aside; comments,
 * character constants and #include names are skipped. A string that breaks
 * the rule gets one error, for its first offending character:
 *
 *     story_text.h:12: unsupported character 'e' (U+0065); the font has
 *     capitals only, write 'E' (U+0045) (and 9 more in this string)
 *
 * --release-check FILE...: the same, and the text is one the release shows:
 * its characters must also be ASCII. The tables list the glyphs past ASCII
 * (the Czech capitals, for the dev build's --lang cs) inside #if MM_DEV, so
 * the release's tables keep their length with those cells blank.
 *
 * Lowercase is an error, not mapped to capitals: the font, like the
 * thesis', has capitals only, and the caption table should read as it will
 * appear on screen.
 *
 * Errors are one line each, "FILE:LINE: message" (or "FILE: message"), on
 * the error stream; on any error the exit status is 1 and no output file is
 * left behind (not even an older one).
 */
#ifndef FONT2C_H
#define FONT2C_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

/* The cell format; src/text/font.c asserts that it agrees. */
#define FONT2C_CELL_W 6
#define FONT2C_CELL_H 12
#define FONT2C_INK_W 5 /* columns 0..4; column 5 is the letter gap */
#define FONT2C_MAX_GLYPHS 256
#define FONT2C_MAX_STEP 255 /* the step table stores one byte a glyph */
/* The release carries the glyphs below this codepoint (ASCII): it shows the
 * English narration and screens only. */
#define FONT2C_RELEASE_LIMIT 0x80
#define FONT2C_MAX_CHECKS 64

typedef struct font2c_font {
    int glyph_count;
    int grid_columns, grid_rows;                                     /* cells in the PBM grid */
    uint32_t codepoint[FONT2C_MAX_GLYPHS];                           /* in charset order */
    int charset_line[FONT2C_MAX_GLYPHS];                             /* where charset.txt lists it */
    int grid_column[FONT2C_MAX_GLYPHS], grid_row[FONT2C_MAX_GLYPHS]; /* its cell */
    uint8_t rows[FONT2C_MAX_GLYPHS][FONT2C_CELL_H];                  /* bit x = pixel column x */
} font2c_font;

/* Each returns 0 on success, or the number of errors it reported to err. */
int font2c_read_charset(const char *path, font2c_font *font, FILE *err);
/* Needs the charset read first: it fixes the grid the image must have. */
int font2c_read_pbm(const char *path, font2c_font *font, FILE *err);
/* release: the release shows the file's text, so its characters must also be
 * among the glyphs the release carries (below FONT2C_RELEASE_LIMIT). */
int font2c_check_source(const char *path, const font2c_font *font, bool release, FILE *err);
int font2c_write_header(const char *path, const font2c_font *font, const char *pbm_path, FILE *err);

/* The whole command line; returns the exit status (0 or 1). */
int font2c_main(int argc, char **argv, FILE *err);

#endif
