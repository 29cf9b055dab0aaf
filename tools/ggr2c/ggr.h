/* ggr.h — GIMP .ggr gradient files to the runtime gradient (prefix ggr_).

   What it does
     Reads GIMP's gradient text format and produces the runtime
     gradient_segment array of src/gen/gradient.h, and writes the C header
     the build compiles into the intro (tools/ggr2c: ggr2c -o OUT.h
     FILE.ggr...). The format, as GIMP 2.10 reads and writes it:

       GIMP Gradient
       Name: Terrain rock snow        (optional: old files go straight on)
       3                              (number of segments)
       left middle right  lr lg lb la  rr rg rb ra  blend coloring [ltype rtype]
       ...                            (one line per segment)

     Positions and colours are decimals in [0, 1]; blend is 0 linear,
     1 curved, 2 sine, 3 sphere increasing, 4 sphere decreasing, 5 step;
     coloring is 0 RGB, 1 HSV counter-clockwise, 2 HSV clockwise. GIMP 2.10
     writes two more fields, the endpoint colour types: 0 fixed (the colour
     on the line), 1 foreground, 2 foreground transparent, 3 background,
     4 background transparent. Older files (all of Debian's gimp-data) have
     13 fields; both forms are read.

   Foreground and background endpoints
     They follow GIMP's current context colours, which a file cannot know.
     They resolve to what a fresh GIMP shows: foreground black, background
     white, "transparent" variants with alpha 0; ggr2c prints a note for
     each such gradient. Use fixed colours in gradients the intro ships.

   Checks (each failure is one "FILE:LINE: what is wrong" message)
     The header line, a segment count from 1 to GGR_MAX_SEGMENTS that
     matches the lines present, 13 or 15 fields per line, every number a
     finite decimal, colours and positions within [0, 1], blend 0..5,
     coloring 0..2, colour types 0..4, left <= middle <= right, the first
     segment starting at 0, each next one starting exactly where the
     previous one ends, the last one ending at 1 (GIMP 2.10 rejects the
     same files), and nothing but blank lines after the last segment.

   How to use
     static ggr_gradient g;                 // large: keep it off the stack
     char error[GGR_ERROR_MAX];
     if (!ggr_load_file("assets/gradients/ice.ggr", &g, error))
         fprintf(stderr, "%s\n", error);
     gradient runtime = ggr_runtime(&g);
     gradient_sample(&runtime, 0.5f, rgba);

   Typical values
     gimp-data gradients have 1 to 46 segments. */
#ifndef MM_TOOLS_GGR_H
#define MM_TOOLS_GGR_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "gen/gradient.h"

#define GGR_MAX_SEGMENTS 1024
#define GGR_NAME_MAX 256
#define GGR_ERROR_MAX 512
/* Longest C identifier ggr_symbol_name makes. */
#define GGR_SYMBOL_MAX 256

/* GIMP's endpoint colour types (GimpGradientColor). */
enum ggr_color_type {
    GGR_COLOR_FIXED = 0,
    GGR_COLOR_FOREGROUND = 1,
    GGR_COLOR_FOREGROUND_TRANSPARENT = 2,
    GGR_COLOR_BACKGROUND = 3,
    GGR_COLOR_BACKGROUND_TRANSPARENT = 4
};

typedef struct ggr_gradient {
    char name[GGR_NAME_MAX];    /* the Name: line, or "" in the old format */
    int segment_count;
    int field_count;            /* 13 or 15: the form of the first segment line */
    int context_color_line;     /* first line with a foreground/background
                                   endpoint, 0 if none */
    gradient_segment segments[GGR_MAX_SEGMENTS];
} ggr_gradient;

/* Parses the text of a .ggr file; path only names it in the error. On
   failure returns false with "path:line: message" in error. */
bool ggr_parse(const char *text, const char *path, ggr_gradient *out, char error[GGR_ERROR_MAX]);

/* Reads and parses a file; errors as ggr_parse ("path: ..." when the file
   cannot be read). */
bool ggr_load_file(const char *path, ggr_gradient *out, char error[GGR_ERROR_MAX]);

/* The runtime view of a parsed gradient; valid while g lives. */
gradient ggr_runtime(const ggr_gradient *g);

/* The identifier suffix a file gets: its base name without ".ggr",
   lower-cased, every other character than a-z and 0-9 made '_'
   ("assets/gradients/Sky-Winter 2.ggr" -> "sky_winter_2"). The header
   calls it gradient_<suffix>. False if nothing is left or it is too long. */
bool ggr_symbol_name(const char *path, char out[GGR_SYMBOL_MAX]);

/* Writes the generated header for count parsed gradients read from paths:
   one static const gradient per file, enum gradient_id, gradient_table and
   (dev build only) gradient_table_names. False on a write error. */
bool ggr_write_header(FILE *out, const ggr_gradient *const *gradients, const char *const *paths,
                      int count);

/* The whole ggr2c program: "ggr2c -o OUT.h FILE.ggr...". Messages go to
   err. Returns the exit status: 0 success, 1 a bad input (OUT.h is then
   removed, never left half-written or stale), 2 a usage error. */
int ggr_tool_run(int argc, char **argv, FILE *err);

#endif
