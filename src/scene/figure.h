/* figure.h — the narrator as a figure (prefix figure_): an articulated
   human of boxes — head with a cap, torso in a jacket that reads against
   snow, arms with dark gloves, legs in dark trousers with boots — posed by
   the angles at the shoulders and the hips.

   How to use
     const figure_pose falling = {.arm_spread = 1.9f, .leg_spread = 0.4f};
     geometry count = geometry_make(0, 0, 0, 0);
     figure_build_geometry(&falling, &count);     // dry run: sizes only
     geometry mesh = geometry_make(vertices, count.vertex_count,
                                   indices, count.index_count);
     figure_build_geometry(&falling, &mesh);

   Space: metres, the pelvis at the origin (so a tumbling figure turns about
   its middle), y up, the figure facing +z, its left at +x. A standing
   figure (all angles 0) is FIGURE_HEIGHT_M tall, from the soles at
   -FIGURE_LEG_M to the top of the cap. Every part is a closed box wound
   counter-clockwise seen from outside, FIGURE_VERTICES_PER_PART vertices
   and 12 triangles each.

   Pose fields (radians)
     arm_spread, leg_spread  sideways from hanging straight down, each side
                             mirrored (pi/2: arms straight out)
     arm_swing, leg_swing    forwards (towards +z) from hanging down; the
                             left limb swings by +swing, the right by -swing
                             (a walking stride)
*/
#ifndef MM_FIGURE_H
#define MM_FIGURE_H

#include "gfx/geometry.h"

#define FIGURE_PARTS 12
#define FIGURE_VERTICES_PER_PART 24
#define FIGURE_LEG_M 0.92f
#define FIGURE_HEIGHT_M 1.82f

/* The jacket, a rust orange that stands out on white and blue snow. */
#define FIGURE_JACKET_R 0.62f
#define FIGURE_JACKET_G 0.24f
#define FIGURE_JACKET_B 0.10f

typedef struct figure_pose {
    float arm_spread, arm_swing;
    float leg_spread, leg_swing;
} figure_pose;

void figure_build_geometry(const figure_pose *pose, geometry *g);

#endif
