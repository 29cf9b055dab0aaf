/* terrain.h — the winter mountains: a heightmap of plains and peaks (prefix terrain_).

   What it does
     Builds the ground of the journey as the sum of two 2-D midpoint-
     displacement maps (SPEC 3.6, thesis 4.4):
       - the smooth map: low (tens of metres), strongly smoothed: rolling
         plains with broad, shallow hollows where the lakes freeze;
       - the rough map: high (hundreds of metres), less smoothed: the
         mountains. It is shaped so that it adds nothing on roughly half of
         the map (the plains stay the smooth map alone) and rises smoothly
         (quadratically) where its noise is high. Near the border of the
         map it is lifted into a ring of mountains whose inner edge follows
         the noise, so the camera never sees the edge of the world. Two
         light blur passes take out the axis-aligned creases midpoint
         displacement leaves on steep ground.
     Both components are kept, in metres, beside their sum: the grass rule
     needs the smooth one, the rock rule the rough one.

     Samples lie on a square grid centred on the world origin, y up:
     sample (i, j) is at x = -size_m/2 + i * cell_m, z = -size_m/2 + j * cell_m
     and is element i + j * samples of each map (x fastest).

   How to use
     terrain_desc desc = {.seed = TERRAIN_SHIPPED_SEED};  // zeros: defaults
     terrain t;
     float *buffer = malloc(terrain_buffer_floats(&desc) * sizeof(float));
     terrain_generate(&t, &desc, buffer);                 // ~20 ms at 512 cells
     float y = terrain_height_at(&t, x, z);               // bilinear, clamped
     vec3 eye = terrain_ground_point(&t, x, z, 1.7f);     // walking camera

     Meshing: a dry run with capacity 0 counts, then fill.
     geometry g = geometry_make(0, 0, 0, 0);
     terrain_build_geometry(&t, 2, &g);                   // stride 2
     ... allocate g.vertex_count / g.index_count, geometry_make, build again.

     For crafted terrains (tests), terrain_init lays out the buffer without
     generating; fill t.smooth and t.rough, then call terrain_sum.

   Vertex encoding of terrain_build_geometry
     position  world metres; normal from central differences at the stride
     color.rgb the snow/rock tint: mix(TERRAIN_SNOW_RGB, TERRAIN_ROCK_RGB,
               rockiness), so the lit shader shows rock without any extra
               attribute; rockiness = (snow.r - color.r) / (snow.r - rock.r)
     color.a   1 (opaque)
     uv        world (x, z) / uv_scale_m
     Triangles are counter-clockwise seen from above (front faces up).

   Desc fields (zero means the default)
     cells            grid cells per side; samples = cells + 1.
                      Default 512 (a 2^n cell count keeps the noise's
                      regular midpoint structure). Typical 256..512.
     size_m           side of the square world. Default 1536 m (3 m cells).
     smooth_height_m  relief of the smooth map. Default 50 m.
     rough_height_m   height the mountains reach. Default 320 m.
     smooth_smoothing noise smoothing of the smooth map. Default 2.2.
     rough_smoothing  noise smoothing of the rough map. Default 2.4.
     plains_fraction  share of the rough noise's range (from its low end)
                      that adds no height: the plains. Default 0.5.
     rim_width_m      width of the border band lifted into mountains,
                      0.3x..1.9x of it depending on the noise. Default 300 m.
     uv_scale_m       metres per texture repeat in uv. Default 24 m.
     seed             any value; the two maps derive their seeds from it.

   Typical values
     The film ships TERRAIN_SHIPPED_SEED with the defaults: heights 8..366 m;
     a valley of plains around the middle (a third of the map under 10
     degrees) with a dozen frozen lakes, mountains east, south and all
     round the border (28% over 35 degrees).
     Slopes: terrain_slope_at is rise over run (tan of the slope angle):
     0.18 = 10 degrees, 0.58 = 30, 0.7 = 35, 1 = 45. */
#ifndef MM_SCENE_TERRAIN_H
#define MM_SCENE_TERRAIN_H

#include <stddef.h>
#include <stdint.h>

#include "core/mathlib.h"
#include "gfx/geometry.h"

/* The seed of the film's terrain (with the default desc): a 370 x 330 m
   lake at (-105, -113) and smaller ones near the middle of the map, plains
   around them, mountains beyond. Chosen from seeds 1..100 for lakes near
   the middle, a flat centre and mountains inside the rim. */
#define TERRAIN_SHIPPED_SEED 21

/* The snow and rock tints written into vertex colours. */
#define TERRAIN_SNOW_R 0.94f
#define TERRAIN_SNOW_G 0.96f
#define TERRAIN_SNOW_B 1.00f
#define TERRAIN_ROCK_R 0.42f
#define TERRAIN_ROCK_G 0.40f
#define TERRAIN_ROCK_B 0.39f

typedef struct terrain_desc {
    int cells;
    float size_m;
    float smooth_height_m, rough_height_m;
    float smooth_smoothing, rough_smoothing;
    float plains_fraction;
    float rim_width_m;
    float uv_scale_m;
    uint64_t seed;
} terrain_desc;

typedef struct terrain {
    terrain_desc desc; /* with every default resolved */
    int samples;       /* per side: cells + 1 */
    float cell_m;      /* distance between neighbouring samples */
    float half_size_m; /* the world spans -half_size_m..half_size_m on x and z */
    float *smooth;     /* samples^2 metres: the smooth, low map */
    float *rough;      /* samples^2 metres: the mountains (rim included), >= 0 */
    float *height;     /* samples^2 metres: smooth + rough */
} terrain;

/* Floats the caller provides for desc: three maps of samples^2. */
size_t terrain_buffer_floats(const terrain_desc *desc);

/* Resolves desc's defaults and points the maps into buffer; heights are
   left as they are. */
void terrain_init(terrain *t, const terrain_desc *desc, float *buffer);

/* terrain_init, then fills both maps from the seed and sums them. */
void terrain_generate(terrain *t, const terrain_desc *desc, float *buffer);

/* height = smooth + rough, for every sample. */
void terrain_sum(terrain *t);

/* Heights in metres at any (x, z), bilinear between samples; points off
   the map take the height of the nearest border point. */
float terrain_height_at(const terrain *t, float x, float z);
float terrain_smooth_height_at(const terrain *t, float x, float z);
float terrain_rough_height_at(const terrain *t, float x, float z);

/* Unit normal of the summed terrain: the central-difference gradients of
   the four surrounding samples, interpolated bilinearly. */
vec3 terrain_normal_at(const terrain *t, float x, float z);

/* Slope as rise over run (tan of the angle to the horizontal), from the
   same interpolated gradient, of the summed and of the smooth map. */
float terrain_slope_at(const terrain *t, float x, float z);
float terrain_smooth_slope_at(const terrain *t, float x, float z);

/* How much bare rock shows, 0 (snow) .. 1 (rock): the larger of a steep-
   slope term (snow slides off above ~30 degrees, none holds above ~40) and
   a high-mountain term (the upper part of the rough map's height). */
float terrain_rockiness_at(const terrain *t, float x, float z);

/* A point above_m over the ground at (x, z), for a walking camera: the
   ground height is averaged over +-1 cell, so following a path
   does not jolt over every cell edge, but the point never comes closer
   than half of above_m to the ground right under it. */
vec3 terrain_ground_point(const terrain *t, float x, float z, float above_m);

/* terrain_ground_point for each of count points (their y is ignored). */
void terrain_ground_path(const terrain *t, const vec3 *path, int count, float above_m, vec3 *out);

/* The terrain's own shadow under a sun towards `sun` (unit length, above
   the horizon): for every sample, the height below which a point over it
   is hidden from the sun by the terrain (the sample's own height where it
   is lit, more where a ridge between it and the sun is higher). Writes
   samples^2 floats in the maps' layout. One sweep from the sun's side of
   the map, a row (or column) at a time: each sample takes the largest of
   its height, the ground of the next rows sunwards and the shadow of the
   eighth, each interpolated between the two samples the ray passes and
   less the sun's drop that far. About 3 ms at 512 cells; the same result
   every run. */
void terrain_bake_shadow(const terrain *t, vec3 sun, float *shadow_heights);

/* A grid mesh of every stride-th sample (stride >= 1; 0 means 1); see the
   vertex encoding above. Vertices: (cells / stride + 1)^2, triangles twice
   the number of quads. The triangles come in square chunks of
   TERRAIN_CHUNK_QUADS x TERRAIN_CHUNK_QUADS quads (fewer at the far
   edges), chunk by chunk along x, then z, so a renderer can draw only the
   chunks in view; the chunks share their edge vertices, so no crack opens
   between a chunk drawn and its neighbour. */
#define TERRAIN_CHUNK_QUADS 16
void terrain_build_geometry(const terrain *t, int stride, geometry *g);

/* One chunk of that mesh: its run of indices and its box in metres. */
typedef struct terrain_chunk {
    int first_index, index_count;
    vec3 min, max;
} terrain_chunk;

/* The chunks of terrain_build_geometry(t, stride) in mesh order; writes
   terrain_chunk_count(t, stride) of them. */
int terrain_chunk_count(const terrain *t, int stride);
void terrain_chunks(const terrain *t, int stride, terrain_chunk *chunks);

#endif
