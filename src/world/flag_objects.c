/* flag_objects.c — the flag on its pole at the edge of the clearing: the
 * cloth simulated by scene/flag.h, its mesh rewritten once a frame. */
#include "world/family.h"

#include <math.h>

#include "stage/land.h"

#define FLAG_X 96.0f
#define FLAG_Z (-16.0f)
#define FLAG_POLE_HEIGHT_M 4.5f
#define FLAG_POLE_RADIUS_M 0.04f
#define FLAG_POLE_SIDES 8
#define FLAG_SEED 5

/* ------------------------------------------------------------ flag */

static const flag_desc film_flag_desc = {.preset = FLAG_PRESET_WINDY, .seed = FLAG_SEED};

static void build_flag(geometry *g)
{
    static flag_state rest;
    flag_init(&rest, &film_flag_desc);
    flag_build_geometry(&rest, g);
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
    model_place(m, vec3_make(FLAG_X, stage_ground_height(FLAG_X, FLAG_Z) + FLAG_POLE_HEIGHT_M, FLAG_Z));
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

/* The cloth's positions and normals follow the simulation; its uv and
 * colours stay those of the built mesh. */
static void flag_update(const film_world *world, const film_gpu *gpu)
{
    const film_dynamic_mesh *cloth = &gpu->dynamic[FILM_OBJECT_FLAG];
    flag_update_vertices(&world->flag, cloth->vertices);
    gfx_mesh_update_vertices(&gpu->meshes[FILM_OBJECT_FLAG], cloth->vertices, cloth->vertex_count);
}

static void flag_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    const film_gpu *gpu = frame->gpu;
    const render_material cloth = {
        .tint = {1, 1, 1, 1},
        .double_sided = true,
        .surface_texture = gpu->textures[FILM_TEXTURE_FLAG],
    };
    world_draw_mesh(m, frame, FILM_OBJECT_FLAG, &cloth);
}

static void flag_pole_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    const render_material metal = {.tint = {1, 1, 1, 1}};
    world_draw_mesh(m, frame, FILM_OBJECT_FLAG_POLE, &metal);
}

static void flag_pole_reset(model *m, void *context)
{
    flag_place(m);
}

static const model_class flag_class = {MODEL_NAME("flag") flag_reset_model, flag_step_model, flag_draw, 0};
static const model_class flag_pole_class = {MODEL_NAME("flag-pole") flag_pole_reset, 0, flag_pole_draw, 0};

const world_object_desc world_flag_pole_object = {
    .kind = &flag_pole_class,
    .build = build_flag_pole,
    .bounds = {{-0.2f, -FLAG_POLE_HEIGHT_M - 0.4f, -0.2f}, {0.2f, 0.2f, 0.2f}},
};
/* The cloth reaches 1.5 m out and can swing round the pole. */
const world_object_desc world_flag_object = {
    .kind = &flag_class,
    .build = build_flag,
    .bounds = {{-1.8f, -1.8f, -1.8f}, {1.8f, 0.3f, 1.8f}},
    .update = flag_update,
};
