#include "config.h"

#if MM_DEV
#include "dev/contact_sheet.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frame/frame.h"
#include "app/player.h"
#include "render/render.h"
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
        float start = story_beat_start_seconds(beat), end = story_beat_end_seconds(beat);
        int parts = (int)ceilf((end - start) / CONTACT_SHEET_SECONDS_PER_TILE);
        parts = parts < 1 ? 1 : parts;
        for (int part = 0; part < parts && count < CONTACT_SHEET_MAX_TILES; part++)
            tiles[count++] = (sheet_tile){start + (end - start) * (part + 0.5f) / parts, beat};
    }
    return count;
}

/* Into the tile target, from its top edge down, on the sheet's background:
 * the band that goes above the tile's picture, so no label covers it. */
static void draw_label(const sheet_tile *tile)
{
    char label[64];
    int n = snprintf(label, sizeof label, "%.1f S  ", tile->seconds);
    for (const char *id = story_beats[tile->beat].id; *id && n < (int)sizeof label - 1; id++)
        label[n++] = (char)toupper((unsigned char)*id);
    label[n] = 0;
    const float shadow[4] = {0, 0, 0, 0.85f}, ink[4] = {1, 1, 0.75f, 1};
    const float scale = 2, x = 8, y = 3;
    const gfx_viewport tile_view = {0, 0, CONTACT_SHEET_TILE_WIDTH, CONTACT_SHEET_TILE_HEIGHT};
    const float background = CONTACT_SHEET_BACKGROUND / 255.0f;
    render_fill(tile_view, background, background, background);
    render_screen_text_shadowed(label, x, y, scale, FONT_ALIGN_LEFT, ink, shadow, 1, tile_view);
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
    static still_session session;
    uint8_t *sheet = malloc((size_t)width * height * 4);
    int status = 1;
    if (!still_open(&session, CONTACT_SHEET_TILE_WIDTH, CONTACT_SHEET_TILE_HEIGHT)) {
    } else if (!sheet) {
        player_say("cannot prepare the contact sheet's renderer");
    } else {
        memset(sheet, CONTACT_SHEET_BACKGROUND, (size_t)width * height * 4);
        for (size_t i = 3; i < (size_t)width * height * 4; i += 4)
            sheet[i] = 255;
        for (int i = 0; i < count; i++) {
            still_draw(&session, llround(tiles[i].seconds * 1e6), -1);
            int x0 = CONTACT_SHEET_MARGIN + (i % CONTACT_SHEET_COLUMNS) * (CONTACT_SHEET_TILE_WIDTH + CONTACT_SHEET_MARGIN);
            int y0 = CONTACT_SHEET_MARGIN + (i / CONTACT_SHEET_COLUMNS) * (cell_height + CONTACT_SHEET_MARGIN);
            /* The picture, then the label rendered alone for the band. */
            copy_rows(sheet, width, x0, y0 + CONTACT_SHEET_LABEL_HEIGHT, still_read(&session),
                      CONTACT_SHEET_TILE_HEIGHT);
            draw_label(&tiles[i]);
            copy_rows(sheet, width, x0, y0, still_read(&session), CONTACT_SHEET_LABEL_HEIGHT);
        }
        status = still_write_png(png_path, width, height, sheet);
    }
    free(sheet);
    still_close(&session);
    return status;
}
#endif
