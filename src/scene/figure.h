/* figure.h — the narrator as a figure (prefix figure_): an articulated
   human of boxes — head with a cap, torso in a jacket that reads against
   snow, arms with dark gloves, legs in dark trousers with boots, and a
   parachute that is a pack on the back until it opens overhead — posed by
   the angles at the shoulders and the hips.

   How to use
     const figure_pose hanging = {.arm_spread = 2.7f, .canopy = 1};
     geometry count = geometry_make(0, 0, 0, 0);
     figure_build_geometry(&hanging, &count);     // dry run: sizes only
     geometry mesh = geometry_make(vertices, count.vertex_count,
                                   indices, count.index_count);
     figure_build_geometry(&hanging, &mesh);
     figure_skeleton bones = figure_skeleton_of(&hanging);   // joints, soles

   Every pose builds the same number of vertices and triangles, so one
   mesh can be rewritten in place each frame as the pose changes.

   Space: metres, the pelvis at the origin (so a tumbling figure turns about
   its middle), y up, the figure facing +z, its left at +x. A standing
   figure (all angles 0) is FIGURE_HEIGHT_M tall, from the soles at
   -FIGURE_LEG_M to the top of the cap. Every part is a closed box wound
   counter-clockwise seen from outside, FIGURE_VERTICES_PER_PART vertices
   and 12 triangles each; the FIGURE_BODY_PARTS of the body come first.

   Pose fields (radians, except canopy)
     arm_spread, leg_spread  sideways from hanging straight down, each side
                             mirrored (pi/2: arms straight out)
     arm_swing, leg_swing    forwards (towards +z) from hanging down; the
                             left limb swings by +swing, the right by -swing
                             (a walking stride)
     arm_lift, leg_lift      forwards, both limbs alike (sitting: legs at
                             pi/2)
     canopy                  0: packed on the back; above 0: open
                             FIGURE_CANOPY_M above the pelvis, its lines in
                             the hands
*/
#ifndef MM_FIGURE_H
#define MM_FIGURE_H

#include "gfx/geometry.h"

#define FIGURE_BODY_PARTS 12
#define FIGURE_CANOPY_CELLS 7
#define FIGURE_CANOPY_LINES 2
#define FIGURE_PARTS (FIGURE_BODY_PARTS + FIGURE_CANOPY_CELLS + FIGURE_CANOPY_LINES)
#define FIGURE_VERTICES_PER_PART 24
#define FIGURE_LEG_M 0.92f
#define FIGURE_ARM_M 0.72f          /* shoulder to fingertips */
#define FIGURE_HEIGHT_M 1.82f
#define FIGURE_CANOPY_M 4.4f        /* the open canopy's top above the pelvis */

/* The jacket, a rust orange that stands out on white and blue snow. */
#define FIGURE_JACKET_R 0.62f
#define FIGURE_JACKET_G 0.24f
#define FIGURE_JACKET_B 0.10f

typedef struct figure_pose {
    float arm_spread, arm_swing, arm_lift;
    float leg_spread, leg_swing, leg_lift;
    float canopy;
} figure_pose;

/* The joints of a pose in the figure's space: where each limb starts and
 * where it ends (fingertips, soles: the middle of a boot's sole, where a
 * foot stands on the snow); index 0 is the left side (+x). */
typedef struct figure_skeleton {
    vec3 shoulder[2], hand[2];
    vec3 hip[2], sole[2];
} figure_skeleton;

figure_skeleton figure_skeleton_of(const figure_pose *pose);
void figure_build_geometry(const figure_pose *pose, geometry *g);
/* One upright box of the kind the figure is built of (centre, half
 * extents, one colour): for the props the narrator meets, built alike. */
void figure_block(geometry *g, vec3 centre, vec3 half, const float color[4]);

#endif
