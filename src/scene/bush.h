/* bush.h — branching skeletons and frosted bushes (prefix bush_; SPEC 3.7).

   What it does
     bush_generate grows a skeleton the way the thesis grows its bushes
     (chapter 4.5): a set of branches, each a polyline of joints. The first
     branch (the trunk) starts at the origin; every later branch starts
     exactly on a joint of an earlier one and aims at a target point nearby.
     Along the straight segment start..target the joints wander off the
     line: two 1-D midpoint-displacement noises (noise_generate, dims = 1)
     give each joint its distance from the segment and its angle around it,
     like points picked on circles of different radii threaded on the
     segment and turned against each other. Gravity then pulls every joint
     down, the more the further it is along its branch.
     bush_build_geometry turns a skeleton into tapered tubes: dark bark with
     frost on the upper sides and towards the tips.

     The skeleton alone is reusable: with direction = down, gravity = 0 and
     a larger radius it is a lightning bolt with side strokes.

   How to use
     static bush shrub;                       // ~34 KiB; caller-owned
     bush_desc desc = {.branch_count = 24, .seed = 3};
     bush_generate(&desc, &shrub);
     geometry count = geometry_make(0, 0, 0, 0);
     bush_build_geometry(&shrub, &count);     // dry run: sizes only
     geometry mesh = geometry_make(vertices, count.vertex_count,
                                   indices, count.index_count);
     bush_build_geometry(&shrub, &mesh);

     Nothing allocates. The same desc gives the same skeleton, bit for bit,
     on every platform (integer PRNG, no libm transcendentals).

   Desc fields (zero means the default)
     branch_count  branches, trunk included; 0: 24, at most BUSH_MAX_BRANCHES
     joint_count   joints per branch, both ends included; 0: 8,
                   3..BUSH_MAX_JOINTS
     spread        length of the trunk in metres; each generation of
                   branches is shorter; 0: 0.7
     radius        how far joints wander from their branch's segment, as a
                   fraction of the segment's length; 0: 0.12
     gravity       sag in metres of a joint one metre along its branch;
                   it grows with the square of that distance; 0: 0.15.
                   A negative value means none (for lightning)
     thickness     trunk radius at the root in metres; 0: 0.025
     direction     where branches tend to grow; 0: up (0, 1, 0)
     seed          any value

   Typical values
     Shrubs: 16..40 branches of 6..10 joints, spread 0.4..1.2 m.
     Lightning: direction (0, -1, 0), gravity -1, radius 0.2..0.3,
     joint_count 24..32, spread = the bolt's length.

   Output
     Branch b has joint_count joints; joints[0] is bitwise equal to
     branches[parent].joints[parent_joint] (the trunk: the origin), target
     is the aim point before gravity. joint_radius is the tube radius at
     each joint: thinner towards the tips and for later generations.
     bush_build_geometry writes (joint_count - 1) * BUSH_TUBE_SIDES + 1
     vertices and ((joint_count - 2) * 2 + 1) * BUSH_TUBE_SIDES triangles a
     branch; tubes are closed at the tips, open at the root (the root sits
     inside its parent or the ground). */
#ifndef MM_SCENE_BUSH_H
#define MM_SCENE_BUSH_H

#include <stdint.h>

#include "core/mathlib.h"
#include "gfx/geometry.h"

#define BUSH_MAX_BRANCHES 64
#define BUSH_MAX_JOINTS 32
#define BUSH_TUBE_SIDES 5

typedef struct bush_desc {
    int branch_count;
    int joint_count;
    float spread;
    float radius;
    float gravity;
    float thickness;
    vec3 direction;
    uint64_t seed;
} bush_desc;

typedef struct bush_branch {
    int parent;       /* earlier branch this one starts on; -1 for the trunk */
    int parent_joint; /* the joint of the parent it starts on */
    int depth;        /* generation: 0 trunk, 1 its branches, ... */
    vec3 target;      /* where the branch aims, before gravity */
    vec3 joints[BUSH_MAX_JOINTS];
    float joint_radius[BUSH_MAX_JOINTS];
} bush_branch;

typedef struct bush {
    int branch_count;
    int joint_count; /* the same for every branch */
    bush_branch branches[BUSH_MAX_BRANCHES];
} bush;

/* Grows the skeleton for desc into out (every field overwritten). */
void bush_generate(const bush_desc *desc, bush *out);

/* Appends the tubes of every branch to g (see geometry.h for sizing). */
void bush_build_geometry(const bush *shrub, geometry *g);

#endif
