/* camera.h — where the film's camera is at any film time.
 *
 * Reads the camera keys of the story table (story/story.h) and glides
 * through them: within a shot a cubic Hermite curve whose tangents come
 * from the neighbouring keys and their times, so position and velocity are
 * continuous; a cut is the only jump. Heights in the keys are above the
 * ground (or the ice of a frozen lake), resolved on the film's terrain; the curve is kept above the
 * ground between keys too. A shot marked STORY_FOLLOW_PLANE is keyed in
 * the plane's own space and flies with it; one marked
 * STORY_FOLLOW_NARRATOR rides along with the narrator (stage/narrator.h),
 * which keeps the figure in frame. A pure function of film time
 * over the story table and the stage (stage/): no state of its own.
 *
 *     camera_pose pose = camera_pose_at(t_seconds);
 */
#ifndef MM_CAMERA_H
#define MM_CAMERA_H

#include "core/mathlib.h"

#define CAMERA_MIN_CLEARANCE_M 0.4f   /* never closer to the snow or the ice than this */

typedef struct camera_pose {
    vec3 eye, target;
    int shot;               /* index of the shot's first key */
} camera_pose;

camera_pose camera_pose_at(float seconds);

#endif
