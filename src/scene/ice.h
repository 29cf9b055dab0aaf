/* ice.h — frozen lakes in the hollows of the terrain (prefix ice_).

   What it does
     Finds where summer lakes would be (SPEC 3.8, thesis 4.6) and covers
     them with ice. Water poured anywhere settles at the lowest level at
     which it could still spill off the map: a sample's "water level" is
     the smallest, over every 4-connected path to the border, of the
     highest ground on the path (the spill height; "depression filling").
     It is computed by raising the water over the map, lowest ground
     first, with a union-find of the flooded patches: a patch still
     collecting water freezes at the height where it first touches a
     patch that drains. That is the priority flood's result (Barnes et al.,
     "Priority-Flood", 2014) with one extension: a hollow deeper than
     max_depth_m is taken to drain through a gorge the grid cannot show
     and freezes at its bottom + max_depth_m. Without it the mountains
     around the map would hold the whole valley as one lake hundreds of
     metres deep.
     Samples whose water stands more than min_depth_m above their ground
     are wet; each 4-connected patch of wet samples is one lake with one
     flat level. Lakes smaller than min_area_m2 or shallower than
     lake_depth_m at their deepest stay dry. The lakes are listed largest
     first.

   How to use
     ice_sheet frozen;
     uint8_t *labels = malloc(ice_label_bytes(&terrain));
     void *scratch = malloc(ice_scratch_bytes(&terrain));    // ~6 MB, flood only
     ice_find(&frozen, &(ice_desc){0}, &terrain, labels, scratch);
     free(scratch);
     if (ice_covers(&frozen, x, z)) ...                      // a point on ice
     const ice_lake *biggest = &frozen.lakes[0];             // for the stone

     Meshing: a dry run with capacity 0 counts, then fill:
     ice_build_geometry(&frozen, &g);

     The terrain must outlive the ice (it is referred to, not copied).

   Geometry (SPEC 3.8): two translucent layers per lake and a rim
     top     at the lake level, normal up, colour ICE_TOP_RGBA (alpha 0.55),
             uv = world (x, z) / uv_scale_m: the terrain texture stretched;
     bottom  thickness_m lower, normal up, ICE_BOTTOM_RGBA (alpha 0.35);
     skirts  vertical quads joining both layers around the outline, facing
             outwards, ICE_SKIRT_RGBA: the thickness shows at the edges.
     The layers cover every grid cell that touches a lake sample, so they
     reach past the shore; the terrain hides the part inside the ground (draw
     the ice after the terrain, depth test on, depth writes off, blending on).
     Counter-clockwise front faces; the top faces up. Each row's run of
     cells of one lake is one quad per layer (4 vertices, 2 triangles);
     each outline edge of a cell one skirt quad.

   Desc fields (zero means the default)
     min_depth_m    water above the ground before a sample counts as wet.
                    Default 0.05 m.
     lake_depth_m   a hollow must be at least this deep somewhere to freeze
                    into a lake. Default 0.5 m.
     max_depth_m    the deepest a lake gets before it is taken to drain.
                    Default 5 m.
     min_area_m2    smallest lake. Default 300 m^2 (a disc of ~20 m).
     thickness_m    between the layers. Default 0.25 m.
     uv_scale_m     metres per texture repeat on the top. Default 96 m
                    (4x the terrain's 24 m: the texture is stretched).

   Typical values
     The shipped terrain (TERRAIN_SHIPPED_SEED, 512 cells) freezes 15
     lakes in ~45 ms: the largest 370 x 330 m at (-105, -113), level
     15.6 m; near the middle also 66 x 60 m at (41, -6) and 36 x 96 m at
     (95, 260). Its mesh is ~11,000 vertices and ~5,600 triangles. To
     mirror an object in a lake, scale it by -1 in y about y = level_m. */
#ifndef MM_SCENE_ICE_H
#define MM_SCENE_ICE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "gfx/geometry.h"
#include "scene/terrain.h"

/* At most this many lakes are kept (the largest ones). */
#define ICE_MAX_LAKES 32

#define ICE_TOP_RGBA 0.78f, 0.86f, 0.94f, 0.55f
#define ICE_BOTTOM_RGBA 0.50f, 0.62f, 0.74f, 0.35f
#define ICE_SKIRT_RGBA 0.64f, 0.74f, 0.85f, 0.55f

typedef struct ice_desc {
    float min_depth_m;
    float lake_depth_m;
    float max_depth_m;
    float min_area_m2;
    float thickness_m;
    float uv_scale_m;
} ice_desc;

typedef struct ice_lake {
    float level_m;            /* the flat ice surface: the hollow's spill height */
    float depth_m;            /* deepest water below the level */
    float area_m2;            /* wet samples times the cell area */
    float centre_x, centre_z; /* centroid of the wet samples */
    float min_x, min_z;       /* bounding box of the wet samples */
    float max_x, max_z;
} ice_lake;

typedef struct ice_sheet {
    const terrain *terrain;
    ice_desc desc;   /* with every default resolved */
    uint8_t *labels; /* per terrain sample: 0 dry, k: wet, in lakes[k - 1] */
    int lake_count;
    ice_lake lakes[ICE_MAX_LAKES]; /* largest first */
} ice_sheet;

/* Bytes of the label map the ice keeps (one per terrain sample). */
size_t ice_label_bytes(const terrain *t);
/* Bytes of scratch memory ice_find needs while it runs (24 per sample). */
size_t ice_scratch_bytes(const terrain *t);

/* Floods the terrain and fills ice; returns the number of lakes. */
int ice_find(ice_sheet *ice, const ice_desc *desc, const terrain *t, uint8_t *labels, void *scratch);

/* The lake whose ice lies over (x, z), or 0: the point is in a grid cell
   touching a lake sample and the ground there is below the lake level. */
const ice_lake *ice_lake_at(const ice_sheet *ice, float x, float z);
bool ice_covers(const ice_sheet *ice, float x, float z);

/* Both layers and the skirts of every lake; see Geometry above. */
void ice_build_geometry(const ice_sheet *ice, geometry *g);

#endif
