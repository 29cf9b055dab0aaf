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

static void draw_label(const sheet_tile *tile)
{
    char label[64];
    int n = snprintf(label, sizeof label, "%.1f S  ", tile->seconds);
    for (const char *id = story_beats[tile->beat].id; *id && n < (int)sizeof label - 1; id++)
        label[n++] = (char)toupper((unsigned char)*id);
    label[n] = 0;
    const float shadow[4] = {0, 0, 0, 0.85f}, ink[4] = {1, 1, 0.75f, 1};
    const float scale = 2, x = 8, y = 6;
    render_screen_text_shadowed(label, x, y, scale, FONT_ALIGN_LEFT, ink, shadow, 1,
                                (gfx_viewport){0, 0, CONTACT_SHEET_TILE_WIDTH, CONTACT_SHEET_TILE_HEIGHT});
}

int contact_sheet_render(const char *png_path)
{
    static sheet_tile tiles[CONTACT_SHEET_MAX_TILES];
    int count = plan_tiles(tiles);
    int rows = (count + CONTACT_SHEET_COLUMNS - 1) / CONTACT_SHEET_COLUMNS;
    int width = CONTACT_SHEET_COLUMNS * (CONTACT_SHEET_TILE_WIDTH + CONTACT_SHEET_MARGIN) + CONTACT_SHEET_MARGIN;
    int height = rows * (CONTACT_SHEET_TILE_HEIGHT + CONTACT_SHEET_MARGIN) + CONTACT_SHEET_MARGIN;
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
            draw_label(&tiles[i]);
            const uint8_t *tile_pixels = still_read(&session);
            int x0 = CONTACT_SHEET_MARGIN + (i % CONTACT_SHEET_COLUMNS) * (CONTACT_SHEET_TILE_WIDTH + CONTACT_SHEET_MARGIN);
            int y0 = CONTACT_SHEET_MARGIN + (i / CONTACT_SHEET_COLUMNS) * (CONTACT_SHEET_TILE_HEIGHT + CONTACT_SHEET_MARGIN);
            for (int y = 0; y < CONTACT_SHEET_TILE_HEIGHT; y++)
                memcpy(sheet + ((size_t)(y0 + y) * width + x0) * 4,
                       tile_pixels + (size_t)y * CONTACT_SHEET_TILE_WIDTH * 4, CONTACT_SHEET_TILE_WIDTH * 4);
        }
        status = still_write_png(png_path, width, height, sheet);
    }
    free(sheet);
    still_close(&session);
    return status;
}
#endif
