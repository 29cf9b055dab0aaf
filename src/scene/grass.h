/* grass.h — frozen grass tufts on the flat ground (prefix grass_).

   What it does
     Grass is a particle system that runs once, at build time (SPEC 3.9,
     thesis 4.7.3). A tuft is an emitter; each of its shoots starts against
     gravity with its own initial velocity and is integrated for
     GRASS_SEGMENTS fixed steps (position += v dt, then v += g dt); the
     traced path is the blade's spine. A blade is a thin ribbon along the
     spine, tapering from the root to a point, dark grey at the root and
     white at the tip: frozen grass.

     Tufts grow only where all three hold (grass_can_grow_at):
       - the smooth heightmap is flat (under 10 degrees): no meadows on the
         flanks of the big hills, however the rough detail lies;
       - the summed terrain shows no rock (terrain_rockiness_at ~ 0);
       - no ice lies on the spot or within GRASS_SHORE_MARGIN_M of it.

   How to use
     vec3 spots[2000];
     int placed = grass_place(&terrain, &frozen, 99, (grass_area){0, 0, 300}, 2000, spots);
     geometry g = geometry_make(vertices, placed * GRASS_VERTICES_PER_TUFT,
                                indices, placed * GRASS_TRIANGLES_PER_TUFT * 3);
     grass_build_field(spots, placed, 99, &g);

     Draw double-sided (no culling): blades are single ribbons.

   Geometry layout (tests and shaders may rely on it)
     A tuft is GRASS_BLADES_PER_TUFT blades, one after the other. A blade is
     GRASS_VERTICES_PER_BLADE vertices: for spine points 0 .. SEGMENTS-1 a
     left and a right vertex (root first), then the tip. The winding faces
     no particular side (draw double-sided). Normals lean towards straight
     up (GRASS_NORMAL_UP_WEIGHT in grass.c), so tufts take the light like
     the snow around them. uv = (0 left / 1 right, 0 root .. 1 tip).

   Typical values
     Blades 0.1 to 0.3 m tall, tufts about 0.4 m across; 1000-3000 tufts
     along the camera path (~100 vertices and 81 triangles each). */
#ifndef MM_SCENE_GRASS_H
#define MM_SCENE_GRASS_H

#include <stdbool.h>
#include <stdint.h>

#include "core/mathlib.h"
#include "gfx/geometry.h"
#include "scene/ice.h"
#include "scene/terrain.h"

#define GRASS_BLADES_PER_TUFT 9
#define GRASS_SEGMENTS 5 /* integration steps per shoot: spine points are SEGMENTS + 1 */
#define GRASS_VERTICES_PER_BLADE (2 * GRASS_SEGMENTS + 1)
#define GRASS_TRIANGLES_PER_BLADE (2 * GRASS_SEGMENTS - 1)
#define GRASS_VERTICES_PER_TUFT (GRASS_BLADES_PER_TUFT * GRASS_VERTICES_PER_BLADE)
#define GRASS_TRIANGLES_PER_TUFT (GRASS_BLADES_PER_TUFT * GRASS_TRIANGLES_PER_BLADE)

/* Where grass grows at most: the smooth map's slope (tan; 0.176 = 10
   degrees), the rockiness of the summed terrain, the distance kept from
   ice. */
#define GRASS_MAX_SMOOTH_SLOPE 0.176f
#define GRASS_MAX_ROCKINESS 0.02f
#define GRASS_SHORE_MARGIN_M 0.6f

/* Integration step of a shoot, and tries per tuft before grass_place
   gives up on the rest (a map without flat ground must not hang it). */
#define GRASS_STEP_S 0.05f
#define GRASS_ATTEMPTS_PER_TUFT 40

/* The disc tufts are scattered in; radius_m 0 means the whole map. */
typedef struct grass_area {
    float centre_x, centre_z, radius_m;
} grass_area;

/* The placement rule. ice may be 0 (no ice anywhere). Off the map: false. */
bool grass_can_grow_at(const terrain *t, const ice_sheet *ice, float x, float z);

/* Scatters up to count tufts uniformly over area where the rule allows,
   by rejection sampling (at most GRASS_ATTEMPTS_PER_TUFT tries a tuft).
   positions_out[k].y is the ground height. Returns how many were placed;
   the same arguments always give the same positions. */
int grass_place(const terrain *t, const ice_sheet *ice, uint64_t seed, grass_area area, int count,
                vec3 *positions_out);

/* The shoot integrator: path[0] = root, then GRASS_SEGMENTS steps of the
   fixed GRASS_STEP_S under gravity. */
void grass_trace_shoot(vec3 root, vec3 velocity, vec3 path[GRASS_SEGMENTS + 1]);

/* One tuft rooted at position (its seed chooses the shoots). */
void grass_build_tuft(uint64_t seed, vec3 position, geometry *g);

/* count tufts, each with a seed derived from seed and its index. */
void grass_build_field(const vec3 *positions, int count, uint64_t seed, geometry *g);

/* Level of detail for far tufts: triangles only (appended to g's indices),
   over the vertices of a field of count tufts built from first_vertex on.
   Each blade goes through every step-th spine point and the tip (step 1
   is the field's own triangulation; GRASS_SEGMENTS: one triangle from the
   root to the tip), so it keeps its outline within the bend between the
   points it skips. GRASS_COARSE_TRIANGLES_PER_TUFT: how many a tuft gets. */
void grass_build_coarse(uint32_t first_vertex, int count, int step, geometry *g);
#define GRASS_COARSE_TRIANGLES_PER_TUFT(step) (GRASS_BLADES_PER_TUFT * (2 * ((GRASS_SEGMENTS - 1) / (step)) + 1))

#endif
