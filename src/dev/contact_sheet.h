/* contact_sheet.h — the whole film at a glance: one still per beat (more
 * for long beats), tiled in one PNG, each tile labelled with its film time
 * and beat id in a band above the picture, so the label never hides the
 * film's own text (the crash screen, the credits). Rendered headless, like
 * --still: each tile's picture is exactly the still at its time. */
#ifndef MM_DEV_CONTACT_SHEET_H
#define MM_DEV_CONTACT_SHEET_H

#define CONTACT_SHEET_COLUMNS 4
#define CONTACT_SHEET_TILE_WIDTH 384
#define CONTACT_SHEET_TILE_HEIGHT 216
#define CONTACT_SHEET_MARGIN 8
/* The label band above each picture: 2x-scaled 12-pixel glyphs and room. */
#define CONTACT_SHEET_LABEL_HEIGHT 30
/* A beat longer than this gets a tile for every further stretch of it. */
#define CONTACT_SHEET_SECONDS_PER_TILE 16.0f

/* Returns the process exit status: 0 written, 1 failed (said on stderr). */
int contact_sheet_render(const char *png_path);

#endif
