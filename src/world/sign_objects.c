/* sign_objects.c — the messages standing in the world: the signpost to
 * the chalet where the narrator comes down, and the engine's: the
 * missing-model cube where the chalet should be, the square of
 * uninitialised memory, and the digit 2 the fall ends on. */
#include "world/family.h"

#include <math.h>

#include "scene/figure.h"
#include "stage/land.h"
#include "story/story.h"

/* The missing-model cube. */
#define CUBE_HALF_SIZE_M 2.5f     /* chalet-sized: 5 m a side */
#define CUBE_CHECKER_CELLS 4

/* A square of nothing in the snow, fenced by garbage bytes, with the
 * engine's label: where the narrator steps out of the world. */
#define MEMORY_HALF_M 2.0f

#define DIGIT_TWO_HEIGHT_M 24.0f

/* The signpost (stage/land.h) stands between the narrator and the camera
 * that watches them sit up, its board turned to that camera: the one
 * thing in the empty snowfield, and it says where to go. */
#define SIGNPOST_YAW_RAD (-1.05f)
#define SIGNPOST_HEIGHT_M 2.3f
#define SIGNPOST_BOARD_HALF vec3_make(1.05f, 0.3f, 0.04f)
#define SIGNPOST_BOARD_AT vec3_make(0.4f, STAGE_SIGNPOST_BOARD_ABOVE_M, 0.1f)

/* ------------------------------------------------------------ the signpost */

static void build_signpost(geometry *g)
{
    /* Weathered wood: a grey-brown post and its board near the top. */
    const float wood[4] = {0.40f, 0.28f, 0.18f, 1};
    figure_block(g, vec3_make(0, SIGNPOST_HEIGHT_M * 0.5f - 0.2f, 0), vec3_make(0.06f, SIGNPOST_HEIGHT_M * 0.5f, 0.06f),
                 wood);
    figure_block(g, SIGNPOST_BOARD_AT, SIGNPOST_BOARD_HALF, wood);
}

static void signpost_reset(model *m, void *context)
{
    model_place(m, vec3_make(STAGE_SIGNPOST_X, stage_ground_height(STAGE_SIGNPOST_X, STAGE_SIGNPOST_Z), STAGE_SIGNPOST_Z));
    m->yaw = SIGNPOST_YAW_RAD;
}

static void signpost_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    /* Only where the narrator comes to: the journey sets off elsewhere. */
    if (story_beat_at(view->time_seconds) != BEAT_WILDERNESS)
        return;
    const render_material wood = {.tint = {1, 1, 1, 1}};
    world_draw_mesh(m, frame, FILM_OBJECT_SIGNPOST, &wood);
    /* Painted letters on the board's face, pale enough to read across
     * the snow. */
    vec3 face = vec3_add(SIGNPOST_BOARD_AT, vec3_make(0, 0, 0.05f));
    mat4 letters = mat4_mul(model_matrix(m), mat4_placement(face, 0, 0, 1));
    const float paint[4] = {0.96f, 0.92f, 0.80f, 1};
    render_text("CHALET ->", &letters, STAGE_SIGNPOST_TEXT_HEIGHT_M, paint);
}

static const model_class signpost_class = {MODEL_NAME("signpost") signpost_reset, 0, signpost_draw, 0};

/* ------------------------------------------------------------ the memory marker */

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
    model_place(m, vec3_make(STAGE_MEMORY_X, stage_ground_height(STAGE_MEMORY_X, STAGE_MEMORY_Z), STAGE_MEMORY_Z));
}

static void memory_marker_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    /* The square, its bytes and its label come up only as the search
     * finds the spot: seen from the journey it would be an odd glitch on
     * the horizon, and the label would give the place away. */
    if (story_beat_at(view->time_seconds) != BEAT_MEMORY)
        return;
    const render_material void_black = {.tint = {1, 1, 1, 1}, .unlit = true, .no_shadow = true, .double_sided = true};
    world_draw_mesh(m, frame, FILM_OBJECT_MEMORY_MARKER, &void_black);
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
    vec3 above = vec3_add(m->position, vec3_make(0, STAGE_MEMORY_LABEL_ABOVE_M, 0));
    float yaw = world_label_yaw(above, view);
    mat4 label = mat4_placement(above, yaw, 0, 1);
    render_text("UNINITIALIZED MEMORY", &label, STAGE_MEMORY_LABEL_HEIGHT_M, white);
}

static const model_class memory_marker_class = {MODEL_NAME("memory-marker") memory_marker_reset, 0, memory_marker_draw, 0};

/* ------------------------------------------------------------ the digit 2 */

/* The 2 lies flat where the clearing was, its top towards -z, so the
 * camera falling onto it from the south reads it the right way up. */
static void digit_two_reset(model *m, void *context)
{
    model_place(m, vec3_make(STAGE_CLEARING_X, stage_ground_height(STAGE_CLEARING_X, STAGE_CLEARING_Z) + 0.3f, STAGE_CLEARING_Z));
    m->pitch = -MM_PI * 0.5f;
}

static void digit_two_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    mat4 placement = model_matrix(m);
    const float bone[4] = {0.95f, 0.95f, 0.9f, 1};
    render_text("2", &placement, DIGIT_TWO_HEIGHT_M, bone);
}

static const model_class digit_two_class = {MODEL_NAME("digit-two") digit_two_reset, 0, digit_two_draw, 0};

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
    return stage_ground_height(STAGE_CLEARING_X, STAGE_CLEARING_Z) + CUBE_HALF_SIZE_M;
}

/* Where the chalet should stand, the engine's placeholder stands instead:
 * still, square to the world, a little sunk into the snow. */
static void cube_reset(model *m, void *context)
{
    model_place(m, vec3_make(STAGE_CLEARING_X, cube_floor() - 0.2f, STAGE_CLEARING_Z));
}

static void cube_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    /* Unlit, as an engine draws its error material: full-bright magenta
     * whatever the sun does. */
    const render_material material = {.tint = {1, 1, 1, 1}, .unlit = true};
    mat4 placement = model_matrix(m);
    render_mesh(&frame->gpu->meshes[FILM_OBJECT_CUBE], &placement, &material);
    /* The engine's label floats above the placeholder, turned to face
     * the camera like an editor's gizmo. */
    vec3 above = vec3_add(m->position, vec3_make(0, CUBE_HALF_SIZE_M * 2.2f, 0));
    float yaw = world_label_yaw(above, view);
    mat4 label = mat4_placement(above, yaw, 0, 1);
    const float white[4] = {1, 1, 1, 1};
    render_text("CHALET: MISSING MESH", &label, 0.6f, white);
}

static const model_class cube_class = {MODEL_NAME("missing-mesh-cube") cube_reset, 0, cube_draw, 0};

const world_object_desc world_cube_object = {
    .kind = &cube_class,
    .build = build_cube,
    .bounds = {{-CUBE_HALF_SIZE_M, -CUBE_HALF_SIZE_M, -CUBE_HALF_SIZE_M},
               {CUBE_HALF_SIZE_M, CUBE_HALF_SIZE_M, CUBE_HALF_SIZE_M}},
};
const world_object_desc world_memory_marker_object = {
    .kind = &memory_marker_class,
    .build = build_memory_marker,
    .bounds = {{-MEMORY_HALF_M - 1, 0, -MEMORY_HALF_M - 1}, {MEMORY_HALF_M + 1, 2.8f, MEMORY_HALF_M + 1}},
};
const world_object_desc world_signpost_object = {
    .kind = &signpost_class,
    .build = build_signpost,
    .bounds = {{-1.4f, -0.2f, -1.4f}, {1.4f, SIGNPOST_HEIGHT_M, 1.4f}},
};
const world_object_desc world_digit_two_object = {
    .kind = &digit_two_class,
    .bounds = {{-DIGIT_TWO_HEIGHT_M / 2, -DIGIT_TWO_HEIGHT_M / 2, -DIGIT_TWO_HEIGHT_M / 2},
               {DIGIT_TWO_HEIGHT_M / 2, DIGIT_TWO_HEIGHT_M / 2, DIGIT_TWO_HEIGHT_M / 2}},
};
