/* objects.c — every object of the film as a model: how it is built at
 * precalc, how it steps, how it draws, and how it looks on its own.
 *
 * Objects reach the GPU only through the renderer (render_mesh,
 * render_points), so each draw function serves the shadow and the colour
 * pass alike.
 */
#include "film/film.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#if MM_DEV
#include <time.h>
#endif

#include "film/camera.h"
#include "render/render.h"
#include "scene/bush.h"
#include "text/font.h"
#include "scene/grass.h"
#include "scene/plane.h"
#include "scene/smoke.h"
#include "scene/stone.h"
#include "story/story.h"

/* The land: the 3-D rock texture repeats every 24 m on the terrain and is
 * stretched four times on the ice (SPEC 3.8). */
#define TERRAIN_MESH_STRIDE 2       /* mesh every other heightmap sample */
#define ROCK_TEXTURE_PER_M (1.0f / 24.0f)
#define ICE_TEXTURE_PER_M (1.0f / 96.0f)
#define GRASS_TUFTS 1500
#define GRASS_RADIUS_M 25.0f
#define GRASS_SEED 99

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

/* The plane circling overhead. */
#define PLANE_ALTITUDE_M 38.0f
#define PLANE_CIRCLE_RADIUS_M 60.0f
#define PLANE_TURN_RAD_S 0.18f
#define PLANE_BANK_RAD 0.35f
#define PROPELLER_RAD_S 60.0f
#define PROPELLER_WIND_DOWN_S 1.5f /* the dead engine's propeller stops */
#define ENGINE_FAILS_BAR 2.0f
#define NARRATOR_JUMPS_BAR 4.5f
#define NARRATOR_JUMP_SPEED_M_S 2.5f    /* out of the door, on top of the plane's speed */
#define NARRATOR_SCALE 0.4f             /* the boulder shape, shrunk to a tumbling figure */
#define SMOKE_SEED 13

/* Snowfall in a box that moves with the camera (SPEC 3.9). */
#define SNOW_SEED 11
#define SNOW_FLAKE_MIN_M 0.03f
#define SNOW_FLAKE_MAX_M 0.07f
#define SNOW_BOUNDS_HALF_M 30.0f

/* The falling ones and zeros: glyphs of the font standing in the box. */
#define RAIN_SEED 7
#define RAIN_GLYPH_HEIGHT_M 0.6f
#define RAIN_FALL_SPEED_M_S 12.0f

/* The flag on its pole at the edge of the clearing. */
#define FLAG_X 96.0f
#define FLAG_Z (-16.0f)
#define FLAG_POLE_HEIGHT_M 4.5f
#define FLAG_POLE_RADIUS_M 0.04f
#define FLAG_POLE_SIDES 8
#define FLAG_SEED 5

/* The missing-model cube. */
#define CUBE_HALF_SIZE_M 2.5f     /* chalet-sized: 5 m a side */
#define CUBE_CHECKER_CELLS 4

static const film_gpu *assets_of(const scene_view *view)
{
    return view->assets;
}

static const film_world *world_of(const scene_view *view)
{
    return view->world;
}

/* Film time of the step being taken. */
static float step_seconds(const film_world *world)
{
    return (float)(world->clock.steps * MM_STEP_MS) * 0.001f;
}

/* ------------------------------------------------------------ land */

const film_land *film_land_get(void)
{
    static film_land land;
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

static float ground_height(float x, float z)
{
    return terrain_height_at(&film_land_get()->ground, x, z);
}

static void build_terrain(geometry *g)
{
    terrain_build_geometry(&film_land_get()->ground, TERRAIN_MESH_STRIDE, g);
}

static void terrain_draw(const model *m, const scene_view *view)
{
    const film_gpu *gpu = assets_of(view);
    const render_material material = {
        .tint = {1, 1, 1, 1},
        .detail_texture = gpu->textures[FILM_TEXTURE_ROCK],
        .detail_per_m = ROCK_TEXTURE_PER_M,
        .detail_amount = 1,
        .detail_terrain = true,
    };
    mat4 placement = model_matrix(m);
    render_mesh(&gpu->meshes[FILM_OBJECT_TERRAIN], &placement, &material);
}

static const model_class terrain_class = {"terrain", 0, 0, terrain_draw, 0};

static void build_ice(geometry *g)
{
    ice_build_geometry(&film_land_get()->ice, g);
}

static void ice_draw(const model *m, const scene_view *view)
{
    const film_gpu *gpu = assets_of(view);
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

static const model_class ice_class = {"ice", 0, 0, ice_draw, 0};

static void build_grass(geometry *g)
{
    static vec3 spots[GRASS_TUFTS];
    const film_land *land = film_land_get();
    int placed = grass_place(&land->ground, &land->ice, GRASS_SEED,
                             (grass_area){FILM_CLEARING_X, FILM_CLEARING_Z, GRASS_RADIUS_M}, GRASS_TUFTS, spots);
    grass_build_field(spots, placed, GRASS_SEED, g);
}

static void grass_draw(const model *m, const scene_view *view)
{
    /* Blades a few centimetres wide cast shadows no one would see. */
    const render_material frozen = {.tint = {1, 1, 1, 1}, .double_sided = true, .no_shadow = true};
    mat4 placement = model_matrix(m);
    render_mesh(&assets_of(view)->meshes[FILM_OBJECT_GRASS], &placement, &frozen);
}

static const model_class grass_class = {"grass", 0, 0, grass_draw, 0};

/* ------------------------------------------------------------ bushes */

static void build_bushes(geometry *g)
{
    static bush shrub;
    for (int i = 0; i < BUSH_COUNT; i++) {
        const bush_desc desc = {.branch_count = 34 + 6 * (i % 3), .joint_count = 9, .thickness = 0.035f,
                                 .seed = BUSH_FIRST_SEED + (uint64_t)i * 8};
        bush_generate(&desc, &shrub);
        int first = g->vertex_count;
        bush_build_geometry(&shrub, g);
        float angle = (float)i * (2 * MM_PI / BUSH_COUNT) + 0.4f;
        float radius = BUSH_RING_RADIUS_M * (0.8f + 0.1f * (float)(i % 4));
        float x = FILM_CLEARING_X + sinf(angle) * radius, z = FILM_CLEARING_Z + cosf(angle) * radius;
        mat4 placement = mat4_placement(vec3_make(x, ground_height(x, z) - 0.05f, z), angle * 2.3f, 0,
                                        1.6f + 0.3f * (float)(i % 3));
        geometry_transform(g, first, &placement);
    }
}

static void lit_draw(const model *m, const scene_view *view, int object, const render_material *material)
{
    mat4 placement = model_matrix(m);
    render_mesh(&assets_of(view)->meshes[object], &placement, material);
}

static void bushes_draw(const model *m, const scene_view *view)
{
    const render_material bark = {.tint = {1, 1, 1, 1}};
    lit_draw(m, view, FILM_OBJECT_BUSHES, &bark);
}

static const model_class bushes_class = {"bushes", 0, 0, bushes_draw, 0};

/* ------------------------------------------------------------ stone */

static void build_stone(geometry *g)
{
    const stone_desc desc = {.seed = STONE_SEED};
    stone_build_geometry(&desc, g);
}

static void stone_reset(model *m, void *world)
{
    const ice_lake *lake = ice_lake_at(&film_land_get()->ice, STONE_X, STONE_Z);
    float floor = lake ? lake->level_m : ground_height(STONE_X, STONE_Z);
    model_place(m, vec3_make(STONE_X, floor + 1.0f - STONE_SINK_M, STONE_Z));
}

static void stone_draw(const model *m, const scene_view *view)
{
    const film_gpu *gpu = assets_of(view);
    const render_material rock = {
        .tint = {1, 1, 1, 1},
        .detail_texture = gpu->textures[FILM_TEXTURE_STONE],
        .detail_per_m = STONE_TEXTURE_PER_M,
        .detail_amount = 1,
        /* The texture flows over the surface: the stone looks alive. */
        .detail_offset = vec3_scale(STONE_TEXTURE_DRIFT_M_S, view->time_seconds),
    };
    lit_draw(m, view, FILM_OBJECT_STONE, &rock);
    /* Its reflection in the ice: the same stone mirrored about the ice
     * plane (SPEC 3.8), seen through the translucent layers drawn later.
     * The mirror turns the winding inside out, hence double-sided. */
    const ice_lake *lake = ice_lake_at(&film_land_get()->ice, m->position.x, m->position.z);
    if (!lake || render_current_pass() != RENDER_PASS_COLOR)
        return;
    mat4 mirror = mat4_identity();
    mirror.m[5] = -1;
    mirror.m[13] = 2 * lake->level_m;
    mat4 reflected = mat4_mul(mirror, model_matrix(m));
    render_material dim = rock;
    dim.double_sided = true;
    dim.tint[0] = dim.tint[1] = dim.tint[2] = 0.7f;
    render_mesh(&assets_of(view)->meshes[FILM_OBJECT_STONE], &reflected, &dim);
}

static const model_class stone_class = {"stone", stone_reset, 0, stone_draw, 0};

/* ------------------------------------------------------------ plane */

static void build_plane(geometry *g)
{
    plane_build_geometry(&(plane_desc){0}, g);
}

static void build_propeller(geometry *g)
{
    plane_build_propeller(&(plane_desc){0}, g);
}

/* The plane flies its circle as a function of film time, so the camera
 * that chases it and the picture agree at every frame, not only at steps.
 * The bank is a roll about the flight direction, applied inside. */
mat4 film_plane_matrix_at(float seconds)
{
    float heading = PLANE_TURN_RAD_S * seconds;
    vec3 at = vec3_make(FILM_CLEARING_X + sinf(heading) * PLANE_CIRCLE_RADIUS_M,
                        ground_height(FILM_CLEARING_X, FILM_CLEARING_Z) + PLANE_ALTITUDE_M,
                        FILM_CLEARING_Z + cosf(heading) * PLANE_CIRCLE_RADIUS_M);
    float c = cosf(PLANE_BANK_RAD), s = sinf(PLANE_BANK_RAD);
    const mat4 roll = {{c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
    return mat4_mul(mat4_placement(at, heading + MM_PI * 0.5f, 0, 1), roll);
}

/* The propeller turns at full speed until the engine fails, then winds
 * down to a standstill: the angle is the integral of that speed. */
static float propeller_angle_at(float seconds)
{
    float fail = STORY_BAR_SECONDS(ENGINE_FAILS_BAR);
    if (seconds <= fail)
        return PROPELLER_RAD_S * seconds;
    float after = seconds - fail;
    return PROPELLER_RAD_S * (fail + PROPELLER_WIND_DOWN_S * (1 - expf(-after / PROPELLER_WIND_DOWN_S)));
}

/* The model keeps the step's pose, for culling and --object. */
static void plane_follow(model *m, float seconds)
{
    mat4 pose = film_plane_matrix_at(seconds);
    model_place(m, vec3_make(pose.m[12], pose.m[13], pose.m[14]));
    m->yaw = PLANE_TURN_RAD_S * seconds + MM_PI * 0.5f;
}

static void plane_reset(model *m, void *context)
{
    plane_follow(m, 0);
}

static void plane_step(model *m, float dt, void *context)
{
    plane_follow(m, step_seconds(context));
}

static void plane_draw(const model *m, const scene_view *view)
{
    const render_material paint = {.tint = {1, 1, 1, 1}};
    mat4 placement = film_plane_matrix_at(view->time_seconds);
    render_mesh(&assets_of(view)->meshes[FILM_OBJECT_PLANE], &placement, &paint);
}

static void propeller_draw(const model *m, const scene_view *view)
{
    plane_anchors anchors = plane_anchor_points(&(plane_desc){0});
    float a = propeller_angle_at(view->time_seconds), c = cosf(a), s = sinf(a);
    const mat4 spin = {{c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, anchors.propeller_pivot.x, anchors.propeller_pivot.y,
                        anchors.propeller_pivot.z, 1}};
    mat4 placement = mat4_mul(film_plane_matrix_at(view->time_seconds), spin);
    const render_material paint = {.tint = {1, 1, 1, 1}, .double_sided = true};
    render_mesh(&assets_of(view)->meshes[FILM_OBJECT_PROPELLER], &placement, &paint);
}

static const model_class plane_class = {"plane", plane_reset, plane_step, plane_draw, 0};
static const model_class propeller_class = {"propeller", plane_reset, plane_step, propeller_draw, 0};

/* ------------------------------------------------------------ the jump */

/* The narrator leaves by the cabin door at NARRATOR_JUMPS_BAR with the
 * plane's own velocity plus a push outwards, then falls freely: a
 * function of film time, like the plane. */
static bool narrator_pose_at(float seconds, mat4 *pose)
{
    float jump = STORY_BAR_SECONDS(NARRATOR_JUMPS_BAR), since = seconds - jump;
    if (since < 0)
        return false;
    plane_anchors anchors = plane_anchor_points(&(plane_desc){0});
    mat4 at_jump = film_plane_matrix_at(jump);
    vec3 door = mat4_transform_point(&at_jump, anchors.door);
    const float *r = at_jump.m;
    vec3 out = vec3_make(r[0] * anchors.door_outward.x + r[4] * anchors.door_outward.y + r[8] * anchors.door_outward.z,
                         r[1] * anchors.door_outward.x + r[5] * anchors.door_outward.y + r[9] * anchors.door_outward.z,
                         r[2] * anchors.door_outward.x + r[6] * anchors.door_outward.y + r[10] * anchors.door_outward.z);
    /* The plane's velocity: along its nose (+z of its space), radius
     * times turn rate. */
    vec3 forward = vec3_make(r[8], r[9], r[10]);
    vec3 velocity = vec3_add(vec3_scale(forward, PLANE_CIRCLE_RADIUS_M * PLANE_TURN_RAD_S),
                             vec3_scale(out, NARRATOR_JUMP_SPEED_M_S));
    vec3 p = vec3_add(door, vec3_scale(velocity, since));
    p.y -= 0.5f * 9.81f * since * since;
    *pose = mat4_placement(p, since * 3.0f, since * 2.2f, NARRATOR_SCALE);
    return true;
}

static void narrator_follow(model *m, float seconds)
{
    mat4 pose;
    if (!narrator_pose_at(seconds, &pose))
        pose = film_plane_matrix_at(seconds);
    model_place(m, vec3_make(pose.m[12], pose.m[13], pose.m[14]));
}

static void narrator_reset(model *m, void *context)
{
    narrator_follow(m, 0);
}

static void narrator_step(model *m, float dt, void *context)
{
    narrator_follow(m, step_seconds(context));
}

static void narrator_draw(const model *m, const scene_view *view)
{
    mat4 pose;
    if (!narrator_pose_at(view->time_seconds, &pose))
        return;
    const render_material jacket = {.tint = {0.32f, 0.22f, 0.16f, 1}};
    render_mesh(&assets_of(view)->meshes[FILM_OBJECT_STONE], &pose, &jacket);
}

static const model_class narrator_class = {"narrator", narrator_reset, narrator_step, narrator_draw, 0};

/* ------------------------------------------------------------ smoke */

static void smoke_reset_model(model *m, void *context)
{
    smoke_reset(&((film_world *)context)->smoke, SMOKE_SEED);
    plane_follow(m, 0);
}

static void smoke_step_model(model *m, float dt, void *context)
{
    film_world *world = context;
    float seconds = step_seconds(world);
    mat4 pose = film_plane_matrix_at(seconds);
    vec3 engine = mat4_transform_point(&pose, plane_anchor_points(&(plane_desc){0}).engine);
    smoke_step(&world->smoke, dt, engine, seconds >= STORY_BAR_SECONDS(ENGINE_FAILS_BAR));
    model_place(m, engine);
}

static void smoke_draw(const model *m, const scene_view *view)
{
    static float puffs[SMOKE_MAX_PUFFS][4];
    const smoke_state *smoke = &world_of(view)->smoke;
    int count = 0;
    for (int i = 0; i < SMOKE_MAX_PUFFS; i++) {
        const smoke_puff *p = &smoke->puffs[i];
        if (p->age < 0)
            continue;
        puffs[count][0] = p->position.x, puffs[count][1] = p->position.y, puffs[count][2] = p->position.z;
        puffs[count++][3] = p->size;
    }
    const float soot[4] = {0.22f, 0.22f, 0.24f, 0.45f};
    render_points(puffs, sizeof puffs[0], count, soot);
}

static const model_class smoke_class = {"smoke", smoke_reset_model, smoke_step_model, smoke_draw, 0};

/* ------------------------------------------------------------ snow */

static void snow_reset_model(model *m, void *context)
{
    film_world *world = context;
    vec3 eye = camera_pose_at(0).eye;
    /* Flakes a little larger than life so they read at 640x360 too. */
    const snow_desc desc = {.seed = SNOW_SEED, .centre = eye, .size_min = SNOW_FLAKE_MIN_M, .size_max = SNOW_FLAKE_MAX_M};
    snow_init(&world->snow, &desc, world->flakes, SNOW_BLIZZARD_COUNT);
    snow_set_active(&world->snow, SNOW_DEFAULT_COUNT);
    model_place(m, eye);
}

static void snow_step_model(model *m, float dt, void *context)
{
    film_world *world = context;
    /* The box follows the camera: the camera is a function of film time,
     * so the snow stays deterministic. */
    vec3 eye = camera_pose_at(step_seconds(world)).eye;
    snow_step(&world->snow, dt, eye);
    model_place(m, eye);
}

static void snow_draw(const model *m, const scene_view *view)
{
    const snow_state *snow = &world_of(view)->snow;
    const float white[4] = {0.97f, 0.98f, 1.0f, 0.9f};
    render_points(snow->flakes, sizeof(snow_flake), snow->active, white);
}

static const model_class snow_class = {"snow", snow_reset_model, snow_step_model, snow_draw, 0};

/* ------------------------------------------------------------ ones and zeros */

static void rain_reset(model *m, void *context)
{
    film_world *world = context;
    const binary_rain_desc desc = {.seed = RAIN_SEED, .stream_speed = RAIN_FALL_SPEED_M_S};
    binary_rain_init(&world->rain, &desc, world->rain_glyphs, FILM_RAIN_GLYPHS);
    model_place(m, camera_pose_at(0).eye);
}

static void rain_step(model *m, float dt, void *context)
{
    film_world *world = context;
    binary_rain_step(&world->rain, dt);
    /* The box is centred on the falling narrator: the camera. */
    model_place(m, camera_pose_at(step_seconds(world)).eye);
}

static void rain_draw(const model *m, const scene_view *view)
{
    static render_glyph glyphs[FILM_RAIN_GLYPHS];
    const binary_rain_state *rain = &world_of(view)->rain;
    int digits[2] = {font_glyph_index('0'), font_glyph_index('1')};
    for (int i = 0; i < rain->count; i++) {
        const binary_rain_glyph *g = &rain->glyphs[i];
        glyphs[i] = (render_glyph){vec3_add(m->position, g->position), g->angle, RAIN_GLYPH_HEIGHT_M,
                                   digits[g->digit]};
    }
    const float phosphor[4] = {0.55f, 1.0f, 0.6f, 1};
    render_glyphs(glyphs, rain->count, phosphor);
}

static const model_class rain_class = {"binary-rain", rain_reset, rain_step, rain_draw, 0};

/* ------------------------------------------------------------ the memory marker */

/* A square of nothing in the snow, fenced by garbage bytes, with the
 * engine's label: where the narrator steps out of the world. */
#define MEMORY_X 28.0f
#define MEMORY_Z 34.0f
#define MEMORY_HALF_M 2.0f
#define MEMORY_LABEL_HEIGHT_M 0.5f

static void build_memory_marker(geometry *g)
{
    /* Flat on the ground, a few centimetres up so the snow cannot show
     * through; unlit black: uninitialised memory has no colour. */
    const float black[4] = {0, 0, 0, 1};
    const float h = 0.06f;
    uint32_t a = geometry_vertex(g, vec3_make(-MEMORY_HALF_M, h, -MEMORY_HALF_M), vec3_make(0, 1, 0), black);
    uint32_t b = geometry_vertex(g, vec3_make(MEMORY_HALF_M, h, -MEMORY_HALF_M), vec3_make(0, 1, 0), black);
    uint32_t c = geometry_vertex(g, vec3_make(MEMORY_HALF_M, h, MEMORY_HALF_M), vec3_make(0, 1, 0), black);
    uint32_t d = geometry_vertex(g, vec3_make(-MEMORY_HALF_M, h, MEMORY_HALF_M), vec3_make(0, 1, 0), black);
    geometry_triangle(g, a, d, c);
    geometry_triangle(g, a, c, b);
}

static void memory_marker_reset(model *m, void *context)
{
    model_place(m, vec3_make(MEMORY_X, ground_height(MEMORY_X, MEMORY_Z), MEMORY_Z));
}

static void memory_marker_draw(const model *m, const scene_view *view)
{
    const render_material void_black = {.tint = {1, 1, 1, 1}, .unlit = true, .no_shadow = true, .double_sided = true};
    lit_draw(m, view, FILM_OBJECT_MEMORY_MARKER, &void_black);
    /* Bytes of garbage standing along the four edges, and the label. */
    static const char *const garbage[4] = {"CD CD CD CD CD CD", "BA AD F0 0D 00 00", "DE AD BE EF CD CD",
                                           "00 00 CC CC CC CC"};
    const float green[4] = {0.55f, 1.0f, 0.6f, 1}, white[4] = {1, 1, 1, 1};
    for (int side = 0; side < 4; side++) {
        float yaw = (float)side * (MM_PI * 0.5f);
        vec3 edge = vec3_make(sinf(yaw) * MEMORY_HALF_M, 0.25f, cosf(yaw) * MEMORY_HALF_M);
        mat4 placement = mat4_placement(vec3_add(m->position, edge), yaw, 0, 1);
        render_text(garbage[side], &placement, 0.3f, green);
    }
    vec3 above = vec3_add(m->position, vec3_make(0, 2.2f, 0));
    float yaw = atan2f(view->camera.x - above.x, view->camera.z - above.z);
    mat4 label = mat4_placement(above, yaw, 0, 1);
    render_text("UNINITIALIZED MEMORY", &label, MEMORY_LABEL_HEIGHT_M, white);
}

static const model_class memory_marker_class = {"memory-marker", memory_marker_reset, 0, memory_marker_draw, 0};

/* ------------------------------------------------------------ the digit 2 */

#define DIGIT_TWO_HEIGHT_M 24.0f

/* The 2 lies flat where the clearing was, its top towards -z, so the
 * camera falling onto it from the south reads it the right way up. */
static void digit_two_reset(model *m, void *context)
{
    model_place(m, vec3_make(FILM_CLEARING_X, ground_height(FILM_CLEARING_X, FILM_CLEARING_Z) + 0.3f, FILM_CLEARING_Z));
    m->pitch = -MM_PI * 0.5f;
}

static void digit_two_draw(const model *m, const scene_view *view)
{
    mat4 placement = model_matrix(m);
    const float bone[4] = {0.95f, 0.95f, 0.9f, 1};
    render_text("2", &placement, DIGIT_TWO_HEIGHT_M, bone);
}

static const model_class digit_two_class = {"digit-two", digit_two_reset, 0, digit_two_draw, 0};

/* ------------------------------------------------------------ flag */

static const flag_desc film_flag_desc = {.preset = FLAG_PRESET_WINDY, .seed = FLAG_SEED};

/* The cloth's vertices with their uv; positions and normals are rewritten
 * from the simulation every frame. */
static gfx_vertex flag_vertices[FLAG_MAX_CELLS];
static int flag_vertex_count;

static void build_flag(geometry *g)
{
    static flag_state rest;
    flag_init(&rest, &film_flag_desc);
    int first = g->vertex_count;
    flag_build_geometry(&rest, g);
    if (!g->overflow && g->vertices) {
        flag_vertex_count = g->vertex_count - first;
        memcpy(flag_vertices, g->vertices + first, sizeof *flag_vertices * (size_t)flag_vertex_count);
    }
}

static void build_flag_pole(geometry *g)
{
    const float grey[4] = {0.32f, 0.32f, 0.34f, 1};
    uint32_t first = (uint32_t)g->vertex_count;
    for (int i = 0; i <= FLAG_POLE_SIDES; i++) {
        float a = (float)i * (2 * MM_PI / FLAG_POLE_SIDES);
        vec3 n = vec3_make(cosf(a), 0, sinf(a));
        /* Model space of the flag: the top of the pole is the origin. */
        geometry_vertex(g, vec3_make(n.x * FLAG_POLE_RADIUS_M, -FLAG_POLE_HEIGHT_M - 0.3f, n.z * FLAG_POLE_RADIUS_M),
                        n, grey);
        geometry_vertex(g, vec3_make(n.x * FLAG_POLE_RADIUS_M, 0.12f, n.z * FLAG_POLE_RADIUS_M), n, grey);
    }
    for (uint32_t i = 0; i < FLAG_POLE_SIDES; i++) {
        uint32_t a = first + 2 * i;
        geometry_triangle(g, a, a + 1, a + 3);
        geometry_triangle(g, a, a + 3, a + 2);
    }
}

static void flag_place(model *m)
{
    model_place(m, vec3_make(FLAG_X, ground_height(FLAG_X, FLAG_Z) + FLAG_POLE_HEIGHT_M, FLAG_Z));
}

static void flag_reset_model(model *m, void *context)
{
    film_world *world = context;
    flag_init(&world->flag, &film_flag_desc);
    flag_place(m);
}

static void flag_step_model(model *m, float dt, void *context)
{
    flag_step(&((film_world *)context)->flag, dt);
}

static void flag_draw(const model *m, const scene_view *view)
{
    const film_gpu *gpu = assets_of(view);
    flag_update_vertices(&world_of(view)->flag, flag_vertices);
    gfx_mesh_update_vertices(&gpu->meshes[FILM_OBJECT_FLAG], flag_vertices, flag_vertex_count);
    const render_material cloth = {
        .tint = {1, 1, 1, 1},
        .double_sided = true,
        .surface_texture = gpu->textures[FILM_TEXTURE_FLAG],
    };
    lit_draw(m, view, FILM_OBJECT_FLAG, &cloth);
}

static void flag_pole_draw(const model *m, const scene_view *view)
{
    const render_material metal = {.tint = {1, 1, 1, 1}};
    lit_draw(m, view, FILM_OBJECT_FLAG_POLE, &metal);
}

static void flag_pole_reset(model *m, void *context)
{
    flag_place(m);
}

static const model_class flag_class = {"flag", flag_reset_model, flag_step_model, flag_draw, 0};
static const model_class flag_pole_class = {"flag-pole", flag_pole_reset, 0, flag_pole_draw, 0};

/* ------------------------------------------------------------ cube */

/* The "missing model" look every game engine has: a magenta and black
 * checkered cube. */
static void build_cube(geometry *g)
{
    const int cells = CUBE_CHECKER_CELLS;
    for (int face = 0; face < 6; face++) {
        int axis = face >> 1;
        float sign = face & 1 ? -1.0f : 1.0f;
        float n[3] = {0, 0, 0};
        n[axis] = sign;
        int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
        for (int cv = 0; cv < cells; cv++)
            for (int cu = 0; cu < cells; cu++) {
                float magenta = (cu + cv + face) & 1 ? 1.0f : 0.04f;
                const float color[4] = {magenta, 0.04f, magenta, 1};
                uint32_t corner[4];
                for (int k = 0; k < 4; k++) {
                    float p[3];
                    p[axis] = sign * CUBE_HALF_SIZE_M;
                    p[u_axis] = ((cu + (k & 1)) / (float)cells * 2 - 1) * CUBE_HALF_SIZE_M;
                    p[v_axis] = ((cv + (k >> 1)) / (float)cells * 2 - 1) * CUBE_HALF_SIZE_M;
                    corner[k] = geometry_vertex(g, vec3_make(p[0], p[1], p[2]), vec3_make(n[0], n[1], n[2]), color);
                }
                /* (u, v) runs counter-clockwise seen from outside on the
                 * positive faces; the negative faces wind the other way. */
                if (sign > 0) {
                    geometry_triangle(g, corner[0], corner[1], corner[3]);
                    geometry_triangle(g, corner[0], corner[3], corner[2]);
                } else {
                    geometry_triangle(g, corner[0], corner[3], corner[1]);
                    geometry_triangle(g, corner[0], corner[2], corner[3]);
                }
            }
    }
}

static float cube_floor(void)
{
    return ground_height(FILM_CLEARING_X, FILM_CLEARING_Z) + CUBE_HALF_SIZE_M;
}

/* Where the chalet should stand, the engine's placeholder stands instead:
 * still, square to the world, a little sunk into the snow. */
static void cube_reset(model *m, void *context)
{
    model_place(m, vec3_make(FILM_CLEARING_X, cube_floor() - 0.2f, FILM_CLEARING_Z));
}

static void cube_draw(const model *m, const scene_view *view)
{
    /* Unlit, as an engine draws its error material: full-bright magenta
     * whatever the sun does. */
    const render_material material = {.tint = {1, 1, 1, 1}, .unlit = true};
    mat4 placement = model_matrix(m);
    render_mesh(&assets_of(view)->meshes[FILM_OBJECT_CUBE], &placement, &material);
    /* The engine's label floats above the placeholder, turned to face
     * the camera like an editor's gizmo. */
    vec3 above = vec3_add(m->position, vec3_make(0, CUBE_HALF_SIZE_M * 2.2f, 0));
    float yaw = atan2f(view->camera.x - above.x, view->camera.z - above.z);
    mat4 label = mat4_placement(above, yaw, 0, 1);
    const float white[4] = {1, 1, 1, 1};
    render_text("CHALET: MISSING MESH", &label, 0.6f, white);
}

static const model_class cube_class = {"missing-mesh-cube", cube_reset, 0, cube_draw, 0};

/* ------------------------------------------------------------ the table */

typedef struct film_object_desc {
    const model_class *kind;
    void (*build)(geometry *g);
    model_bounds bounds;
    /* What --object frames, where that is not the whole bounding box (one
     * bush of the ring, say); a zero box means the bounds. Its heights are
     * metres above the ground at the box's centre. */
    model_bounds showcase;
} film_object_desc;

#define LAND_HALF_M 800.0f   /* the terrain spans 1536 m; its box, with margin */

static const film_object_desc film_objects[FILM_OBJECT_COUNT] = {
    [FILM_OBJECT_TERRAIN] = {&terrain_class, build_terrain, {{-LAND_HALF_M, 0, -LAND_HALF_M}, {LAND_HALF_M, 400, LAND_HALF_M}},
                             /* The valley in the middle and the mountains around it. */
                             {{-350, -20, -350}, {350, 120, 350}}},
    [FILM_OBJECT_GRASS] = {&grass_class, build_grass,
                           {{FILM_CLEARING_X - GRASS_RADIUS_M, 0, FILM_CLEARING_Z - GRASS_RADIUS_M},
                            {FILM_CLEARING_X + GRASS_RADIUS_M, 60, FILM_CLEARING_Z + GRASS_RADIUS_M}},
                           /* A few tufts at the middle of the field. */
                           {{FILM_CLEARING_X - 2.5f, -0.2f, FILM_CLEARING_Z - 2.5f},
                            {FILM_CLEARING_X + 2.5f, 0.6f, FILM_CLEARING_Z + 2.5f}}},
    [FILM_OBJECT_BUSHES] = {&bushes_class, build_bushes,
                            {{FILM_CLEARING_X - BUSH_RING_RADIUS_M * 1.4f, 0, FILM_CLEARING_Z - BUSH_RING_RADIUS_M * 1.4f},
                             {FILM_CLEARING_X + BUSH_RING_RADIUS_M * 1.4f, 60, FILM_CLEARING_Z + BUSH_RING_RADIUS_M * 1.4f}},
                            /* The first bush of the ring. */
                            {{FILM_CLEARING_X + 0.4f, -0.2f, FILM_CLEARING_Z + 3.0f},
                             {FILM_CLEARING_X + 3.4f, 2.2f, FILM_CLEARING_Z + 5.8f}}},
    [FILM_OBJECT_STONE] = {&stone_class, build_stone, {{-1.4f, -1.4f, -1.4f}, {1.4f, 1.4f, 1.4f}}},
    [FILM_OBJECT_PLANE] = {&plane_class, build_plane, {{-5, -2, -4}, {5, 2, 4}}},
    /* A box round the engine the trail of the last seconds stays in (the
     * plane flies 11 m/s); older puffs outside it are thin by then. */
    [FILM_OBJECT_SMOKE] = {&smoke_class, 0, {{-40, -10, -40}, {40, 20, 40}}},
    [FILM_OBJECT_NARRATOR] = {&narrator_class, 0, {{-1, -1, -1}, {1, 1, 1}}},
    /* The propeller disc at the nose, in the airframe's space. */
    [FILM_OBJECT_PROPELLER] = {&propeller_class, build_propeller, {{-1.3f, -1.4f, 1.9f}, {1.3f, 1.2f, 2.8f}}},
    [FILM_OBJECT_CUBE] = {&cube_class, build_cube,
                          {{-CUBE_HALF_SIZE_M, -CUBE_HALF_SIZE_M, -CUBE_HALF_SIZE_M},
                           {CUBE_HALF_SIZE_M, CUBE_HALF_SIZE_M, CUBE_HALF_SIZE_M}}},
    [FILM_OBJECT_FLAG_POLE] = {&flag_pole_class, build_flag_pole,
                               {{-0.2f, -FLAG_POLE_HEIGHT_M - 0.4f, -0.2f}, {0.2f, 0.2f, 0.2f}}},
    /* The cloth reaches 1.5 m out and can swing round the pole. */
    [FILM_OBJECT_FLAG] = {&flag_class, build_flag, {{-1.8f, -1.8f, -1.8f}, {1.8f, 0.3f, 1.8f}}},
    [FILM_OBJECT_BINARY_RAIN] = {&rain_class, 0, {{-8, -16, -8}, {8, 16, 8}}},
    [FILM_OBJECT_MEMORY_MARKER] = {&memory_marker_class, build_memory_marker,
                                   {{-MEMORY_HALF_M - 1, 0, -MEMORY_HALF_M - 1}, {MEMORY_HALF_M + 1, 2.8f, MEMORY_HALF_M + 1}}},
    [FILM_OBJECT_DIGIT_TWO] = {&digit_two_class, 0,
                               {{-DIGIT_TWO_HEIGHT_M / 2, -DIGIT_TWO_HEIGHT_M / 2, -DIGIT_TWO_HEIGHT_M / 2},
                                {DIGIT_TWO_HEIGHT_M / 2, DIGIT_TWO_HEIGHT_M / 2, DIGIT_TWO_HEIGHT_M / 2}}},
    [FILM_OBJECT_SNOW] = {&snow_class, 0,
                          {{-SNOW_BOUNDS_HALF_M, -SNOW_BOUNDS_HALF_M, -SNOW_BOUNDS_HALF_M},
                           {SNOW_BOUNDS_HALF_M, SNOW_BOUNDS_HALF_M, SNOW_BOUNDS_HALF_M}}},
    [FILM_OBJECT_ICE] = {&ice_class, build_ice, {{-LAND_HALF_M, 0, -LAND_HALF_M}, {LAND_HALF_M, 400, LAND_HALF_M}},
                         /* The pond by the clearing. */
                         {{3, -2, -36}, {69, 2, 24}}},
};


void film_objects_reset(film_world *world)
{
    for (int i = 0; i < FILM_OBJECT_COUNT; i++)
        world->models[i] = model_make(film_objects[i].kind, 0, film_objects[i].bounds);
    models_reset(world->models, FILM_OBJECT_COUNT, world);
}

void film_objects_build(film_gpu *gpu, film_progress_fn progress, void *user, float from, float to)
{
    for (int i = 0; i < FILM_OBJECT_COUNT; i++) {
#if MM_DEV
        struct timespec start, end;
        clock_gettime(CLOCK_MONOTONIC, &start);
#endif
        if (!film_objects[i].build)
            continue;
        /* A dry run counts the geometry; the second run fills it. */
        geometry count = geometry_make(0, 0, 0, 0);
        film_objects[i].build(&count);
        gfx_vertex *vertices = malloc(sizeof *vertices * (size_t)count.vertex_count);
        uint32_t *indices = malloc(sizeof *indices * (size_t)count.index_count);
        geometry g = geometry_make(vertices, count.vertex_count, indices, count.index_count);
        film_objects[i].build(&g);
        gpu->meshes[i] = gfx_mesh_from_geometry(&g);
        free(vertices);
        free(indices);
#if MM_DEV
        clock_gettime(CLOCK_MONOTONIC, &end);
        gpu->build_seconds[i] = (double)(end.tv_sec - start.tv_sec) + (end.tv_nsec - start.tv_nsec) * 1e-9;
#endif
        if (progress)
            progress(from + (to - from) * (float)(i + 1) / FILM_OBJECT_COUNT, user);
    }
}

void film_objects_set_scene(film_world *world, story_setting setting)
{
    for (int i = 0; i < FILM_OBJECT_COUNT; i++) {
        bool on;
        if (i == FILM_OBJECT_PLANE || i == FILM_OBJECT_PROPELLER || i == FILM_OBJECT_SMOKE ||
            i == FILM_OBJECT_NARRATOR)
            on = setting == STORY_SKY;
        else if (i == FILM_OBJECT_BINARY_RAIN)
            on = setting == STORY_VOID || setting == STORY_LANDING;
        else if (i == FILM_OBJECT_DIGIT_TWO)
            on = setting == STORY_LANDING;
        else if (i == FILM_OBJECT_CUBE)
            on = setting == STORY_ARRIVAL;
        else
            on = setting == STORY_OUTDOOR || setting == STORY_SKY || setting == STORY_ARRIVAL;
        world->models[i].draw_enabled = on;
        world->models[i].step_enabled = on;
    }
    /* On the landing the glyphs stop streaming past: the fall is over. */
    binary_rain_set_stream(&world->rain, setting == STORY_LANDING ? 0 : RAIN_FALL_SPEED_M_S);
}

#define BLIZZARD_EASE_S 2.5f        /* how long the weather takes to turn */
#define BLIZZARD_WIND_M_S vec3_make(9.0f, 0, 4.0f)
#define BLIZZARD_GUST_M_S 5.0f

void film_weather_step(film_world *world, float dt)
{
    float before = world->blizzard, step = dt / BLIZZARD_EASE_S;
    float gap = world->blizzard_target - world->blizzard;
    world->blizzard += gap > step ? step : gap < -step ? -step : gap;
    if (world->blizzard == before)
        return;
    float level = world->blizzard;
    snow_set_active(&world->snow, SNOW_DEFAULT_COUNT + (int)((SNOW_BLIZZARD_COUNT - SNOW_DEFAULT_COUNT) * level));
    snow_set_wind(&world->snow, vec3_scale(BLIZZARD_WIND_M_S, level), BLIZZARD_GUST_M_S * level);
    /* The flag switches to its storm set as the wind passes half way. */
    if ((before < 0.5f) != (level < 0.5f)) {
        flag_params params = flag_preset_params(level < 0.5f ? FLAG_PRESET_WINDY : FLAG_PRESET_STORM);
        flag_set_params(&world->flag, &params);
    }
}

void film_objects_draw(const film_world *world, const scene_view *view)
{
    models_draw(world->models, FILM_OBJECT_COUNT, view);
}

#if MM_DEV
int film_object_find(const char *name)
{
    for (int i = 0; i < FILM_OBJECT_COUNT; i++)
        if (strcmp(film_objects[i].kind->name, name) == 0)
            return i;
    return -1;
}

const char *film_object_name(int object)
{
    return film_objects[object].kind->name;
}

model_bounds film_object_showcase_bounds(const film_world *world, int object)
{
    model_bounds box = film_objects[object].showcase;
    bool unset = box.min.x == 0 && box.min.y == 0 && box.min.z == 0 && box.max.x == 0 && box.max.y == 0 &&
                 box.max.z == 0;
    if (unset)
        return model_world_bounds(&world->models[object]);
    float ground = ground_height((box.min.x + box.max.x) * 0.5f, (box.min.z + box.max.z) * 0.5f);
    box.min.y += ground;
    box.max.y += ground;
    return box;
}
#endif
