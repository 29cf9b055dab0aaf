#include "config.h"

#if MM_DEV
#include "dev/contact_sheet.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "film/film.h"
#include "film/player.h"
#include "dev/still.h"
#include "story/story.h"

#define CONTACT_SHEET_MAX_TILES 64
#define CONTACT_SHEET_BACKGROUND 24

typedef struct sheet_tile {
    float seconds;
    int beat;
} sheet_tile;

/* Evenly inside each beat: one tile at the middle of a short beat, or the
 * middles of equal parts of a long one. */
static int plan_tiles(sheet_tile *tiles)
{
    int count = 0;
    for (int beat = 0; beat < BEAT_COUNT; beat++) {
        float start = story_beat_start_seconds(beat);
        float end = beat + 1 < BEAT_COUNT ? story_beat_start_seconds(beat + 1) : story_end_seconds;
        int parts = (int)ceilf((end - start) / CONTACT_SHEET_SECONDS_PER_TILE);
        parts = parts < 1 ? 1 : parts;
        for (int part = 0; part < parts && count < CONTACT_SHEET_MAX_TILES; part++)
            tiles[count++] = (sheet_tile){start + (end - start) * (part + 0.5f) / parts, beat};
    }
    return count;
}

/* Into the bound tile target, from its top edge down, on the sheet's
 * background: the band that goes above the tile's picture. */
static void draw_label(const film_gpu *gpu, const sheet_tile *tile)
{
    char label[64];
    int n = snprintf(label, sizeof label, "%.1f S  ", tile->seconds);
    for (const char *id = story_beats[tile->beat].id; *id && n < (int)sizeof label - 1; id++)
        label[n++] = (char)toupper((unsigned char)*id);
    label[n] = 0;
    const float shadow[4] = {0, 0, 0, 0.85f}, ink[4] = {1, 1, 0.75f, 1};
    const float scale = 2, x = 8, y = 3;
    glViewport(0, 0, CONTACT_SHEET_TILE_WIDTH, CONTACT_SHEET_TILE_HEIGHT);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(CONTACT_SHEET_BACKGROUND / 255.0f, CONTACT_SHEET_BACKGROUND / 255.0f,
                 CONTACT_SHEET_BACKGROUND / 255.0f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    text_draw(&gpu->text, label, x + 1, y + 1, scale, FONT_ALIGN_LEFT, shadow, CONTACT_SHEET_TILE_WIDTH,
              CONTACT_SHEET_TILE_HEIGHT);
    text_draw(&gpu->text, label, x, y, scale, FONT_ALIGN_LEFT, ink, CONTACT_SHEET_TILE_WIDTH,
              CONTACT_SHEET_TILE_HEIGHT);
}

/* The first `rows` rows of a tile-sized image onto the sheet at (x0, y0). */
static void copy_rows(uint8_t *sheet, int sheet_width, int x0, int y0, const uint8_t *tile_pixels, int rows)
{
    for (int y = 0; y < rows; y++)
        memcpy(sheet + ((size_t)(y0 + y) * sheet_width + x0) * 4,
               tile_pixels + (size_t)y * CONTACT_SHEET_TILE_WIDTH * 4, CONTACT_SHEET_TILE_WIDTH * 4);
}

int contact_sheet_render(const char *png_path)
{
    static sheet_tile tiles[CONTACT_SHEET_MAX_TILES];
    int count = plan_tiles(tiles);
    int rows = (count + CONTACT_SHEET_COLUMNS - 1) / CONTACT_SHEET_COLUMNS;
    int width = CONTACT_SHEET_COLUMNS * (CONTACT_SHEET_TILE_WIDTH + CONTACT_SHEET_MARGIN) + CONTACT_SHEET_MARGIN;
    const int cell_height = CONTACT_SHEET_LABEL_HEIGHT + CONTACT_SHEET_TILE_HEIGHT;
    int height = rows * (cell_height + CONTACT_SHEET_MARGIN) + CONTACT_SHEET_MARGIN;
    static film_gpu gpu;
    static film_world world;
    gfx_target target;
    uint8_t *sheet = malloc((size_t)width * height * 4);
    uint8_t *tile_pixels = malloc((size_t)CONTACT_SHEET_TILE_WIDTH * CONTACT_SHEET_TILE_HEIGHT * 4);
    int status = 1;
    if (!still_open_film(&gpu)) {
    } else if (!sheet || !tile_pixels || !gfx_target_create(&target, CONTACT_SHEET_TILE_WIDTH, CONTACT_SHEET_TILE_HEIGHT)) {
        player_say("cannot prepare the contact sheet's renderer");
    } else {
        memset(sheet, CONTACT_SHEET_BACKGROUND, (size_t)width * height * 4);
        for (size_t i = 3; i < (size_t)width * height * 4; i += 4)
            sheet[i] = 255;
        for (int i = 0; i < count; i++) {
            int64_t t_us = llround(tiles[i].seconds * 1e6);
            film_world_advance(&world, t_us);
            film_draw(&gpu, &world, t_us, CONTACT_SHEET_TILE_WIDTH, CONTACT_SHEET_TILE_HEIGHT);
            int column = i % CONTACT_SHEET_COLUMNS, row = i / CONTACT_SHEET_COLUMNS;
            int x0 = CONTACT_SHEET_MARGIN + column * (CONTACT_SHEET_TILE_WIDTH + CONTACT_SHEET_MARGIN);
            int y0 = CONTACT_SHEET_MARGIN + row * (cell_height + CONTACT_SHEET_MARGIN);
            /* The picture, then the label rendered alone for the band. */
            gfx_target_read(&target, tile_pixels);
            copy_rows(sheet, width, x0, y0 + CONTACT_SHEET_LABEL_HEIGHT, tile_pixels,
                      CONTACT_SHEET_TILE_HEIGHT);
            glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
            draw_label(&gpu, &tiles[i]);
            gfx_target_read(&target, tile_pixels);
            copy_rows(sheet, width, x0, y0, tile_pixels, CONTACT_SHEET_LABEL_HEIGHT);
            glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
        }
        gfx_target_free(&target);
        status = still_write_png(png_path, width, height, sheet);
    }
    free(sheet);
    free(tile_pixels);
    still_close_film(&gpu);
    return status;
}
#endif
