/* stone.h — the animated boulder's mesh (prefix stone_; SPEC 3.8, 3.11).

   What it does
     A lumpy boulder around the origin: an icosahedron whose 20 faces are
     each cut into n x n triangles (n = 2^subdivisions), pushed out onto a
     sphere and then displaced along the direction from the centre by a
     wrapping 3-D midpoint-displacement noise field sampled at that
     direction, blended with a term that flattens the top and the bottom
     the way weathered stones lie. Normals are smooth (the area-weighted
     mean of the faces around each vertex).

     Only positions and normals matter: the lead's shader textures the stone
     with a 3-D texture moved over time, and draws the reflection in the ice
     by mirroring the same mesh in y. Vertex colour is a light neutral grey
     for the texture to modulate; uv is 0.

   How to use
     stone_desc desc = {.radius_min = 0.8f, .radius_max = 1.3f, .seed = 4};
     geometry count = geometry_make(0, 0, 0, 0);
     stone_build_geometry(&desc, &count);     // dry run: sizes only
     geometry mesh = geometry_make(vertices, count.vertex_count,
                                   indices, count.index_count);
     stone_build_geometry(&desc, &mesh);

     The mesh is closed (every edge belongs to exactly two triangles) and
     wound counter-clockwise seen from outside. Nothing allocates; about
     16 KiB of stack hold the noise field while it builds.

   Desc fields (zero means the default)
     radius_min    no surface point is nearer the centre (m); 0: 0.8
     radius_max    none is farther (m); 0: 1.3
     subdivisions  1..STONE_MAX_SUBDIVISIONS; 0: 3
     flatten       0..1, how much of the shape is the flattening term
                   rather than noise; 0: 0.35 (use a tiny value for none)
     seed          any value

   Typical values
     Boulders 1.5..3 m across: radius_min 0.7..1.0, radius_max 1.1..1.5.
     Subdivisions 3: 642 vertices, 1280 triangles; 2: 162 and 320.
     Counts: 10 n^2 + 2 vertices and 20 n^2 triangles, n = 2^subdivisions. */
#ifndef MM_SCENE_STONE_H
#define MM_SCENE_STONE_H

#include <stdint.h>

#include "gfx/geometry.h"

#define STONE_MAX_SUBDIVISIONS 5

typedef struct stone_desc {
    float radius_min, radius_max;
    int subdivisions;
    float flatten;
    uint64_t seed;
} stone_desc;

/* Appends the boulder to g; the vertex indices it writes start at g's
   vertex count, so it may share a geometry with other objects. */
void stone_build_geometry(const stone_desc *desc, geometry *g);

#endif
