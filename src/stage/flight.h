/* flight.h — the plane's circle and the narrator's jump, as functions of
 * film time.
 *
 * The plane flies a fixed circle over the clearing; its engine fails at
 * STORY_ENGINE_FAILS_BAR and the propeller winds down; at
 * STORY_NARRATOR_JUMPS_BAR the narrator leaves by the cabin door and falls,
 * braked by the air. Being functions of time, not simulated state, the camera that
 * flies with the plane, the objects and every frame agree at any time.
 *
 *     mat4 plane = stage_plane_matrix_at(t);
 *     mat4 narrator;
 *     if (stage_narrator_pose_at(t, &narrator)) ...   // false before the jump
 */
#ifndef MM_STAGE_FLIGHT_H
#define MM_STAGE_FLIGHT_H

#include <stdbool.h>

#include "core/mathlib.h"

/* The plane's placement at film time t, the bank included. */
mat4 stage_plane_matrix_at(float seconds);

/* The heading the plane's nose turns to at t (radians about y). */
float stage_plane_yaw_at(float seconds);

/* The propeller's angle about its shaft at t. */
float stage_propeller_angle_at(float seconds);

/* Whether the engine has failed (and smokes) at t. */
bool stage_engine_failed_at(float seconds);

/* The narrator's placement after the jump; false before it. */
bool stage_narrator_pose_at(float seconds, mat4 *pose);

#endif
