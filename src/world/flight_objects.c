/* flight_objects.c — the plane, its propeller, its smoke and the narrator
 * who jumps from it: meshes and draws over the paths of stage/flight.h. */
#include "world/family.h"

#include "scene/figure.h"
#include "scene/plane.h"
#include "stage/flight.h"
#include "stage/land.h"
#include "stage/narrator.h"
#include "story/story.h"

#define SMOKE_SEED 13

/* ------------------------------------------------------------ plane */

static void build_plane(geometry *g)
{
    plane_build_geometry(&(plane_desc){0}, g);
}

static void build_propeller(geometry *g)
{
    plane_build_propeller(&(plane_desc){0}, g);
}

/* The model keeps the step's pose, for culling and --object. */
static void plane_follow(model *m, float seconds)
{
    mat4 pose = stage_plane_matrix_at(seconds);
    model_place(m, vec3_make(pose.m[12], pose.m[13], pose.m[14]));
    m->yaw = stage_plane_yaw_at(seconds);
}

static void plane_reset(model *m, void *context)
{
    plane_follow(m, 0);
}

static void plane_step(model *m, float dt, void *context)
{
    plane_follow(m, world_step_seconds(context));
}

static void plane_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    const render_material paint = {.tint = {1, 1, 1, 1}};
    mat4 placement = stage_plane_matrix_at(view->time_seconds);
    render_mesh(&frame->gpu->meshes[FILM_OBJECT_PLANE], &placement, &paint);
}

static void propeller_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    plane_anchors anchors = plane_anchor_points(&(plane_desc){0});
    float a = stage_propeller_angle_at(view->time_seconds), c = cosf(a), s = sinf(a);
    const mat4 spin = {{c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, anchors.propeller_pivot.x, anchors.propeller_pivot.y,
                        anchors.propeller_pivot.z, 1}};
    mat4 placement = mat4_mul(stage_plane_matrix_at(view->time_seconds), spin);
    const render_material paint = {.tint = {1, 1, 1, 1}, .double_sided = true};
    render_mesh(&frame->gpu->meshes[FILM_OBJECT_PROPELLER], &placement, &paint);
}

static const model_class plane_class = {MODEL_NAME("plane") plane_reset, plane_step, plane_draw, 0};
static const model_class propeller_class = {MODEL_NAME("propeller") plane_reset, plane_step, propeller_draw, 0};

/* ------------------------------------------------------------ the narrator */

/* The model keeps the step's place, for culling and --object. */
static void narrator_follow(model *m, float seconds)
{
    mat4 placement = stage_narrator_at(seconds).placement;
    model_place(m, vec3_make(placement.m[12], placement.m[13], placement.m[14]));
}

static void narrator_reset(model *m, void *context)
{
    narrator_follow(m, 0);
}

static void narrator_step(model *m, float dt, void *context)
{
    narrator_follow(m, world_step_seconds(context));
}

/* Footprints: a print in the snow at every step the narrator takes on
 * foot, beside the path, left and right, laid down as they walk: dark
 * points on the snow, in the order they are made. */
#define FOOTPRINT_MAX 160
#define FOOTPRINT_STEP_S 0.5556f        /* a step: half a stride (stage/narrator.c) */
#define FOOTPRINT_SIZE_M 0.36f
#define FOOTPRINT_SIDE_M 0.11f          /* either side of the path */
#define FOOTPRINT_LIFT_M 0.03f          /* above the snow, so it shows */

static float footprints[FOOTPRINT_MAX][4], footprint_seconds[FOOTPRINT_MAX];
static int footprint_count;

/* Built standing (every frame reposes it, narrator_update); the prints
 * are placed once, here. */
static void build_narrator(geometry *g)
{
    figure_build_geometry(&(figure_pose){0}, g);
    footprint_count = 0;
    float side = FOOTPRINT_SIDE_M;
    for (float t = 0; t < story_end_seconds && footprint_count < FOOTPRINT_MAX; t += FOOTPRINT_STEP_S) {
        stage_narrator n = stage_narrator_at(t);
        if (!n.shown || !n.walking)
            continue;
        side = -side;
        vec3 at = mat4_transform_point(&n.placement, vec3_make(side, 0, 0));
        float *print = footprints[footprint_count];
        print[0] = at.x, print[1] = stage_floor_height(at.x, at.z) + FOOTPRINT_LIFT_M, print[2] = at.z;
        print[3] = FOOTPRINT_SIZE_M;
        footprint_seconds[footprint_count++] = t;
    }
}

/* The figure in the step's pose: only its vertices change, the triangles
 * are the same for every pose. */
static void narrator_update(const film_world *world, const film_gpu *gpu)
{
    const film_dynamic_mesh *body = &gpu->dynamic[FILM_OBJECT_NARRATOR];
    stage_narrator narrator = stage_narrator_at(world_step_seconds(world));
    geometry g = geometry_make(body->vertices, body->vertex_count, 0, 0);
    figure_build_geometry(&narrator.pose, &g);
    gfx_mesh_update_vertices(&gpu->meshes[FILM_OBJECT_NARRATOR], body->vertices, body->vertex_count);
}

static void narrator_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    /* The prints made so far. */
    int made = 0;
    while (made < footprint_count && footprint_seconds[made] <= view->time_seconds)
        made++;
    const float pressed[4] = {0.24f, 0.28f, 0.4f, 0.9f};
    render_points(footprints, sizeof footprints[0], made, pressed);
    stage_narrator narrator = stage_narrator_at(view->time_seconds);
    if (!narrator.shown)
        return;
    /* The canopy's cells are thin: seen edge-on from inside, both faces. */
    const render_material cloth = {.tint = {1, 1, 1, 1}, .double_sided = true};
    render_mesh(&frame->gpu->meshes[FILM_OBJECT_NARRATOR], &narrator.placement, &cloth);
}

static const model_class narrator_class = {MODEL_NAME("narrator") narrator_reset, narrator_step, narrator_draw, 0};

/* ------------------------------------------------------------ smoke */

static void smoke_reset_model(model *m, void *context)
{
    smoke_reset(&((film_world *)context)->smoke, SMOKE_SEED);
    plane_follow(m, 0);
}

static void smoke_step_model(model *m, float dt, void *context)
{
    film_world *world = context;
    float seconds = world_step_seconds(world);
    mat4 pose = stage_plane_matrix_at(seconds);
    vec3 engine = mat4_transform_point(&pose, plane_anchor_points(&(plane_desc){0}).engine);
    smoke_step(&world->smoke, dt, engine, stage_engine_failed_at(seconds));
    model_place(m, engine);
}

static void smoke_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    static float puffs[SMOKE_MAX_PUFFS][4];
    const smoke_state *smoke = &frame->world->smoke;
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

static const model_class smoke_class = {MODEL_NAME("smoke") smoke_reset_model, smoke_step_model, smoke_draw, 0};

const world_object_desc world_plane_object = {
    .kind = &plane_class,
    .build = build_plane,
    .bounds = {{-5, -2, -4}, {5, 2, 4}},
};
/* A box round the engine the trail of the last seconds stays in (the plane
 * flies 11 m/s); older puffs outside it are thin by then. */
const world_object_desc world_smoke_object = {.kind = &smoke_class, .bounds = {{-40, -10, -40}, {40, 20, 40}}};
/* Round the body, tumbling in any direction. The canopy overhead and the
 * prints behind are left out: every shot that shows them keeps the body
 * in frame (camera_test), and --object frames the figure, not the air. */
const world_object_desc world_narrator_object = {
    .kind = &narrator_class,
    .build = build_narrator,
    .bounds = {{-1.2f, -1.2f, -1.2f}, {1.2f, 1.2f, 1.2f}},
    .update = narrator_update,
};
/* The propeller disc at the nose, in the airframe's space. */
const world_object_desc world_propeller_object = {
    .kind = &propeller_class,
    .build = build_propeller,
    .bounds = {{-1.3f, -1.4f, 1.9f}, {1.3f, 1.2f, 2.8f}},
};
