#include "stage/land.h"

#include <stdbool.h>
#include <stdlib.h>

const stage_land *stage_land_get(void)
{
    static stage_land land;
    static bool ready;
    if (!ready) {
        const terrain_desc desc = {.seed = TERRAIN_SHIPPED_SEED};
        float *maps = malloc(terrain_buffer_floats(&desc) * sizeof(float));
        terrain_generate(&land.ground, &desc, maps);
        uint8_t *labels = malloc(ice_label_bytes(&land.ground));
        void *scratch = malloc(ice_scratch_bytes(&land.ground));
        ice_find(&land.ice, &(ice_desc){0}, &land.ground, labels, scratch);
        free(scratch);
        ready = true;
    }
    return &land;
}

float stage_ground_height(float x, float z)
{
    return terrain_height_at(&stage_land_get()->ground, x, z);
}

float stage_floor_height(float x, float z)
{
    const stage_land *land = stage_land_get();
    float floor = terrain_height_at(&land->ground, x, z);
    const ice_lake *lake = ice_lake_at(&land->ice, x, z);
    return lake && lake->level_m > floor ? lake->level_m : floor;
}
