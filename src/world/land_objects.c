/* land_objects.c — the land and what stands on it for good: terrain, the
 * frozen lakes' ice, the grass, the bushes and the living stone. */
#include "world/family.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#if MM_DEV
#include "sys/sys.h"
#endif

#include "scene/bush.h"
#include "scene/grass.h"
#include "scene/stone.h"
#include "stage/land.h"

/* The land: the 3-D rock texture repeats every 24 m on the terrain and is
 * stretched four times on the ice (SPEC 3.8). */
#define TERRAIN_MESH_STRIDE 2       /* mesh every other heightmap sample */
#define ROCK_TEXTURE_PER_M (1.0f / 24.0f)
#define ICE_TEXTURE_PER_M (1.0f / 96.0f)
#define GRASS_TUFTS 1500
#define GRASS_RADIUS_M 25.0f
#define GRASS_SEED 99
/* How far a tuft's blades reach from its spot, each way: its box in view. */
#define GRASS_TUFT_REACH_M vec3_make(0.6f, 0.6f, 0.6f)
#define LAND_HALF_M 800.0f          /* the terrain spans 1536 m; its box, with margin */

/* Grass level of detail: level l draws each blade through every
 * (l + 1)-th spine point (grass.h), from GRASS_LOD_START_M * l^2 from the
 * camera on (10 m and 40 m). Closer, the coarser outline of a blade would
 * show; beyond 10 m a blade is under a pixel wide at 640x360. The levels
 * were set by the picture: lod_test keeps them within 35 dB of full
 * detail. */
#define GRASS_LODS 3
#define GRASS_LOD_START_M 10.0f

/* The dev build draws everything at full detail when MM_FULL_DETAIL is
 * set: the reference the level of detail is compared with. */
#if MM_DEV
#define LAND_FULL_DETAIL (sys_getenv("MM_FULL_DETAIL") != 0)
#else
#define LAND_FULL_DETAIL 0
#endif

/* Bushes: distinct shrubs from seeds, placed around the clearing. */
#define BUSH_COUNT 6
#define BUSH_RING_RADIUS_M 6.0f
#define BUSH_FIRST_SEED 3

/* The stone, its surface texture drifting (SPEC 3.8). */
#define STONE_X 63.0f              /* on the pond's ice, near its east shore */
#define STONE_Z (-6.0f)
#define STONE_SINK_M 0.35f          /* how deep the boulder sits in the ice */
#define STONE_SEED 7
#define STONE_TEXTURE_DRIFT_M_S vec3_make(0.05f, 0.11f, 0.03f)
#define STONE_TEXTURE_PER_M 0.35f

/* ------------------------------------------------------------ land */

/* The terrain mesh's chunks (terrain.h), kept from the build so a pass
 * draws only those in the camera's view (the sun's sees the terrain
 * through the bake, terrain_cast_shadow). */
#define TERRAIN_MAX_CHUNKS 1024
static terrain_chunk terrain_mesh_chunks[TERRAIN_MAX_CHUNKS];
static int terrain_mesh_chunk_count;

static void build_terrain(geometry *g)
{
    const terrain *ground = &stage_land_get()->ground;
    terrain_build_geometry(ground, TERRAIN_MESH_STRIDE, g);
    int count = terrain_chunk_count(ground, TERRAIN_MESH_STRIDE);
    /* Too many chunks: the mesh is drawn whole. */
    terrain_mesh_chunk_count = count <= TERRAIN_MAX_CHUNKS ? count : 0;
    if (terrain_mesh_chunk_count)
        terrain_chunks(ground, TERRAIN_MESH_STRIDE, terrain_mesh_chunks);
}

/* Draws the chunks in the pass' view, nearest first: what they hide is
 * then never shaded. The terrain's model stays at the origin, so the
 * chunks' boxes are world boxes. */
static void terrain_draw_visible(const gfx_mesh *mesh, const mat4 *placement, const render_material *material,
                                 const scene_view *view)
{
    if (!terrain_mesh_chunk_count) {
        render_mesh(mesh, placement, material);
        return;
    }
    static int firsts[TERRAIN_MAX_CHUNKS], counts[TERRAIN_MAX_CHUNKS];
    static float distances[TERRAIN_MAX_CHUNKS];
    int runs = 0;
    for (int i = 0; i < terrain_mesh_chunk_count; i++) {
        const terrain_chunk *c = &terrain_mesh_chunks[i];
        if (!model_bounds_visible((model_bounds){c->min, c->max}, &view->view_projection))
            continue;
        /* Nearest first, by the distance to the chunk's middle. */
        float distance = vec3_length(vec3_sub(vec3_scale(vec3_add(c->min, c->max), 0.5f), view->camera));
        int at = runs++;
        for (; at > 0 && distances[at - 1] > distance; at--) {
            distances[at] = distances[at - 1];
            firsts[at] = firsts[at - 1];
            counts[at] = counts[at - 1];
        }
        distances[at] = distance;
        firsts[at] = c->first_index;
        counts[at] = c->index_count;
    }
    render_mesh_runs(mesh, firsts, counts, runs, placement, material);
}

/* The terrain's shadow, baked for the sun it was first drawn under: the
 * film's never moves (the dev build's --object studio circles its own,
 * so there it is baked again when the sun has moved). */
static float *terrain_shadow_heights;
static vec3 terrain_shadow_sun;

/* The terrain casts its shadow through the bake, not the map: it covers
 * nearly every texel of the map, which then cost a software rasteriser
 * more than anything else in the frame, and the bake reaches the slopes
 * beyond the map's 80 m. Called only when the terrain's box meets the
 * sun's, which reaches about 100 m above and below the point the camera
 * looks at: always in the film, whose camera stays under 80 m. */
static void terrain_cast_shadow(const scene_view *view)
{
    const terrain *ground = &stage_land_get()->ground;
    vec3 sun = view->sun_direction;
    bool baked = terrain_shadow_heights && !(MM_DEV && memcmp(&sun, &terrain_shadow_sun, sizeof sun));
    if (!baked) {
        if (!terrain_shadow_heights)
            terrain_shadow_heights = malloc((size_t)ground->samples * ground->samples * sizeof(float));
        /* Out of memory: the frame goes without the terrain's shadow. */
        if (!terrain_shadow_heights)
            return;
        terrain_bake_shadow(ground, sun, terrain_shadow_heights);
        terrain_shadow_sun = sun;
    }
    render_terrain_shadow(baked ? 0 : terrain_shadow_heights, ground->samples, ground->desc.size_m);
}

static void terrain_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    const film_gpu *gpu = frame->gpu;
    if (render_current_pass() == RENDER_PASS_SHADOW) {
        terrain_cast_shadow(view);
        return;
    }
    const render_material material = {
        .tint = {1, 1, 1, 1},
        .detail_texture = gpu->textures[FILM_TEXTURE_ROCK],
        .detail_per_m = ROCK_TEXTURE_PER_M,
        .detail_amount = 1,
        .detail_terrain = true,
    };
    mat4 placement = model_matrix(m);
    terrain_draw_visible(&gpu->meshes[FILM_OBJECT_TERRAIN], &placement, &material, view);
}

static const model_class terrain_class = {MODEL_NAME("terrain") 0, 0, terrain_draw, 0};

static void build_ice(geometry *g)
{
    ice_build_geometry(&stage_land_get()->ice, g);
}

static void ice_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    const film_gpu *gpu = frame->gpu;
    const render_material material = {
        .tint = {1, 1, 1, 1},
        .transparent = true,
        .double_sided = true,
        .detail_texture = gpu->textures[FILM_TEXTURE_ROCK],
        .detail_per_m = ICE_TEXTURE_PER_M,
        .detail_amount = 0.6f,
    };
    mat4 placement = model_matrix(m);
    render_mesh(&gpu->meshes[FILM_OBJECT_ICE], &placement, &material);
}

static const model_class ice_class = {MODEL_NAME("ice") 0, 0, ice_draw, 0};

/* Where the tufts stand, kept from the build. */
static vec3 grass_spots[GRASS_TUFTS];
static int grass_spot_count;

static void build_grass(geometry *g)
{
    const stage_land *land = stage_land_get();
    grass_spot_count = grass_place(&land->ground, &land->ice, GRASS_SEED,
                                   (grass_area){STAGE_CLEARING_X, STAGE_CLEARING_Z, GRASS_RADIUS_M}, GRASS_TUFTS,
                                   grass_spots);
    grass_build_field(grass_spots, grass_spot_count, GRASS_SEED, g);
    /* The coarser levels' triangles follow the field's, over its vertices. */
    for (int level = 1; level < GRASS_LODS; level++)
        grass_build_coarse(0, grass_spot_count, level + 1, g);
}

static void grass_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    /* Blades a few centimetres wide cast shadows no one would see. */
    const render_material frozen = {.tint = {1, 1, 1, 1}, .double_sided = true, .no_shadow = true};
    if (render_current_pass() != RENDER_PASS_COLOR)
        return;
    /* Only the tufts in view, neighbouring runs of the mesh joined. The
     * field's model stays at the origin: spots are world points. */
    static int firsts[GRASS_TUFTS], counts[GRASS_TUFTS];
    int runs = 0;
    for (int i = 0; i < grass_spot_count; i++) {
        vec3 at = grass_spots[i];
        model_bounds box = {vec3_sub(at, GRASS_TUFT_REACH_M), vec3_add(at, GRASS_TUFT_REACH_M)};
        if (!model_bounds_visible(box, &view->view_projection))
            continue;
        world_census_count(&world_census.grass_tufts, at, view);
        /* Level l's triangles follow the field's and the levels' before it. */
        float distance = vec3_length(vec3_sub(at, view->camera));
        int first = 0, tuft_indices = 3 * GRASS_TRIANGLES_PER_TUFT;
        for (int level = 1; level < GRASS_LODS && !LAND_FULL_DETAIL &&
                            distance > GRASS_LOD_START_M * (float)(level * level);
             level++) {
            first += grass_spot_count * tuft_indices;
            tuft_indices = 3 * GRASS_COARSE_TRIANGLES_PER_TUFT(level + 1);
        }
        first += i * tuft_indices;
        if (runs && firsts[runs - 1] + counts[runs - 1] == first) {
            counts[runs - 1] += tuft_indices;
        } else {
            firsts[runs] = first;
            counts[runs++] = tuft_indices;
        }
    }
    mat4 placement = model_matrix(m);
    render_mesh_runs(&frame->gpu->meshes[FILM_OBJECT_GRASS], firsts, counts, runs, &placement, &frozen);
}

static const model_class grass_class = {MODEL_NAME("grass") 0, 0, grass_draw, 0};

/* ------------------------------------------------------------ bushes */

/* Bush i's angle round the ring and its foot on the ground. */
static float bush_angle(int i)
{
    return (float)i * (2 * MM_PI / BUSH_COUNT) + 0.4f;
}

static vec3 bush_foot(int i)
{
    float angle = bush_angle(i), radius = BUSH_RING_RADIUS_M * (0.8f + 0.1f * (float)(i % 4));
    float x = STAGE_CLEARING_X + sinf(angle) * radius, z = STAGE_CLEARING_Z + cosf(angle) * radius;
    return vec3_make(x, stage_ground_height(x, z) - 0.05f, z);
}

static void build_bushes(geometry *g)
{
    static bush shrub;
    for (int i = 0; i < BUSH_COUNT; i++) {
        const bush_desc desc = {.branch_count = 34 + 6 * (i % 3), .joint_count = 9, .thickness = 0.06f,
                                 .seed = BUSH_FIRST_SEED + (uint64_t)i * 8};
        bush_generate(&desc, &shrub);
        int first = g->vertex_count;
        bush_build_geometry(&shrub, g);
        mat4 placement = mat4_placement(bush_foot(i), bush_angle(i) * 2.3f, 0, 1.6f + 0.3f * (float)(i % 3));
        geometry_transform(g, first, &placement);
    }
}

static void bushes_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    const render_material bark = {.tint = {1, 1, 1, 1}};
    world_draw_mesh(m, frame, FILM_OBJECT_BUSHES, &bark);
#if MM_DEV
    for (int i = 0; i < BUSH_COUNT; i++)
        world_census_count(&world_census.bushes, bush_foot(i), view);
#endif
}

static const model_class bushes_class = {MODEL_NAME("bushes") 0, 0, bushes_draw, 0};

/* ------------------------------------------------------------ stone */

static void build_stone(geometry *g)
{
    const stone_desc desc = {.seed = STONE_SEED};
    stone_build_geometry(&desc, g);
}

static void stone_reset(model *m, void *world)
{
    const ice_lake *lake = ice_lake_at(&stage_land_get()->ice, STONE_X, STONE_Z);
    float floor = lake ? lake->level_m : stage_ground_height(STONE_X, STONE_Z);
    model_place(m, vec3_make(STONE_X, floor + 1.0f - STONE_SINK_M, STONE_Z));
}

static void stone_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    const film_gpu *gpu = frame->gpu;
    const render_material rock = {
        .tint = {1, 1, 1, 1},
        .detail_texture = gpu->textures[FILM_TEXTURE_STONE],
        .detail_per_m = STONE_TEXTURE_PER_M,
        .detail_amount = 1,
        /* The texture flows over the surface: the stone looks alive. */
        .detail_offset = vec3_scale(STONE_TEXTURE_DRIFT_M_S, view->time_seconds),
    };
    world_draw_mesh(m, frame, FILM_OBJECT_STONE, &rock);
    /* Its reflection in the ice: the same stone mirrored about the ice
     * plane (SPEC 3.8), seen through the translucent layers drawn later.
     * The mirror turns the winding inside out, hence double-sided. */
    const ice_lake *lake = ice_lake_at(&stage_land_get()->ice, m->position.x, m->position.z);
    if (!lake || render_current_pass() != RENDER_PASS_COLOR)
        return;
    mat4 mirror = mat4_identity();
    mirror.m[5] = -1;
    mirror.m[13] = 2 * lake->level_m;
    mat4 reflected = mat4_mul(mirror, model_matrix(m));
    render_material dim = rock;
    dim.double_sided = true;
    dim.tint[0] = dim.tint[1] = dim.tint[2] = 0.7f;
    render_mesh(&frame->gpu->meshes[FILM_OBJECT_STONE], &reflected, &dim);
}

static const model_class stone_class = {MODEL_NAME("stone") stone_reset, 0, stone_draw, 0};

const world_object_desc world_terrain_object = {
    .kind = &terrain_class,
    .build = build_terrain,
    .bounds = {{-LAND_HALF_M, 0, -LAND_HALF_M}, {LAND_HALF_M, 400, LAND_HALF_M}},
    /* The valley in the middle and the mountains around it. */
    WORLD_SHOWCASE({{-350, -20, -350}, {350, 120, 350}})
};
const world_object_desc world_ice_object = {
    .kind = &ice_class,
    .build = build_ice,
    .bounds = {{-LAND_HALF_M, 0, -LAND_HALF_M}, {LAND_HALF_M, 400, LAND_HALF_M}},
    /* The pond by the clearing. */
    WORLD_SHOWCASE({{3, -2, -36}, {69, 2, 24}})
};
const world_object_desc world_grass_object = {
    .kind = &grass_class,
    .build = build_grass,
    .bounds = {{STAGE_CLEARING_X - GRASS_RADIUS_M, 0, STAGE_CLEARING_Z - GRASS_RADIUS_M},
               {STAGE_CLEARING_X + GRASS_RADIUS_M, 60, STAGE_CLEARING_Z + GRASS_RADIUS_M}},
    /* A few tufts at the middle of the field. */
    WORLD_SHOWCASE({{STAGE_CLEARING_X - 2.5f, -0.2f, STAGE_CLEARING_Z - 2.5f},
                    {STAGE_CLEARING_X + 2.5f, 0.6f, STAGE_CLEARING_Z + 2.5f}})
};
const world_object_desc world_bushes_object = {
    .kind = &bushes_class,
    .build = build_bushes,
    .bounds = {{STAGE_CLEARING_X - BUSH_RING_RADIUS_M * 1.4f, 0, STAGE_CLEARING_Z - BUSH_RING_RADIUS_M * 1.4f},
               {STAGE_CLEARING_X + BUSH_RING_RADIUS_M * 1.4f, 60, STAGE_CLEARING_Z + BUSH_RING_RADIUS_M * 1.4f}},
    /* The first bush of the ring. */
    WORLD_SHOWCASE({{STAGE_CLEARING_X + 0.4f, -0.2f, STAGE_CLEARING_Z + 3.0f},
                    {STAGE_CLEARING_X + 3.4f, 2.2f, STAGE_CLEARING_Z + 5.8f}})
};
const world_object_desc world_stone_object = {
    .kind = &stone_class,
    .build = build_stone,
    .bounds = {{-1.4f, -1.4f, -1.4f}, {1.4f, 1.4f, 1.4f}},
};
