/* plane.h — the prologue's light aircraft (prefix plane_; SPEC 2 beat 1).

   What it does
     Builds a low-poly, low-wing single-engine aircraft from a few tables
     of cross-sections: a lofted fuselage that tapers into the tail, wings
     with a slight dihedral, horizontal and vertical tail, fixed landing
     gear with wheel fairings, a tinted windscreen and side windows. The
     propeller (spinner and two blades) is a separate geometry so the lead
     can spin it about its own pivot.

     Space: nose along +z, y up, x to the aircraft's left; the origin is
     the centre of mass (a quarter of the way back along the wing's root
     chord). Faces are flat-shaded: every triangle has its own three
     vertices and its face normal, which keeps the livery's edges crisp
     and the low-poly look honest. The body is exactly symmetric about
     x = 0; everything is wound counter-clockwise seen from outside.

   How to use
     plane_desc desc = {0};                    // 9 m span, white and red
     geometry count = geometry_make(0, 0, 0, 0);
     plane_build_geometry(&desc, &count);      // dry run: sizes only
     geometry body = geometry_make(vertices, count.vertex_count,
                                   indices, count.index_count);
     plane_build_geometry(&desc, &body);
     plane_build_propeller(&desc, &propeller); // the same, sized likewise
     plane_anchors at = plane_anchor_points(&desc);
     // draw the propeller at at.propeller_pivot, turned about +z

   Desc fields (zero means the default)
     wingspan      metres tip to tip; every part scales with it; 0: 9
     body_color    RGBA of the paint; alpha 0: white
     stripe_color  RGBA of the cheat line, cowling, tips, spinner; alpha
                   0: red

   Typical values
     A Piper- or Cessna-sized aircraft: 8..11 m span, 7 m long. The body
     is 540 triangles (1620 vertices), the propeller 60 (180), whatever
     the span. */
#ifndef MM_SCENE_PLANE_H
#define MM_SCENE_PLANE_H

#include "core/mathlib.h"
#include "gfx/geometry.h"

typedef struct plane_desc {
    float wingspan;
    float body_color[4];
    float stripe_color[4];
} plane_desc;

/* Points the story needs, in the aircraft's space. */
typedef struct plane_anchors {
    vec3 propeller_pivot; /* the propeller geometry's origin; it spins about +z */
    vec3 engine;          /* where the failing engine's smoke comes out */
    vec3 door;            /* the cabin door on the left side: the bail-out point */
    vec3 door_outward;    /* unit, the way out of the door */
} plane_anchors;

/* Appends the airframe (everything but the propeller) to g. */
void plane_build_geometry(const plane_desc *desc, geometry *g);

/* Appends the spinner and blades to g, around their own pivot at the
   origin: the axis is +z, the blades lie along +-y. */
void plane_build_propeller(const plane_desc *desc, geometry *g);

plane_anchors plane_anchor_points(const plane_desc *desc);

#endif
