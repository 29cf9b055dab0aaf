/* land.h — the ground the film stands on, generated once (CPU only).
 *
 * The shipped terrain and the ice in its hollows, made on first use and
 * kept: every layer above (the flight, the camera, the objects) places
 * itself on it.
 *
 *     const stage_land *land = stage_land_get();
 *     float y = stage_floor_height(x, z);   // the ice where a lake is frozen
 */
#ifndef MM_STAGE_LAND_H
#define MM_STAGE_LAND_H

#include "scene/ice.h"
#include "scene/terrain.h"

/* The placeholder film's stage: a flat clearing beside a frozen pond near
 * the middle of the map. */
#define STAGE_CLEARING_X 84.0f
#define STAGE_CLEARING_Z (-4.0f)
/* The square of uninitialised memory by the shore, and the engine's label
 * over it: where it floats and how tall its letters are, so the camera
 * can frame it clear of the narrator. */
#define STAGE_MEMORY_X 28.0f
#define STAGE_MEMORY_Z 34.0f
#define STAGE_MEMORY_LABEL_ABOVE_M 2.8f
#define STAGE_MEMORY_LABEL_HEIGHT_M 1.0f
/* The signpost to the chalet a few metres from where the narrator comes
 * down: where it stands, how high its board is and how tall its letters,
 * so the camera can keep it in the wilderness shots. */
#define STAGE_SIGNPOST_X 100.8f
#define STAGE_SIGNPOST_Z (-37.1f)
#define STAGE_SIGNPOST_BOARD_ABOVE_M 1.85f
#define STAGE_SIGNPOST_TEXT_HEIGHT_M 0.42f

typedef struct stage_land {
    terrain ground;
    ice_sheet ice;
} stage_land;

const stage_land *stage_land_get(void);

/* The height of the ground (the lake bed under ice) at map x, z. */
float stage_ground_height(float x, float z);

/* What one stands on at x, z: the ice of a frozen lake, else the ground. */
float stage_floor_height(float x, float z);

#endif
