/* weather_objects.c — what falls through the air: the snow (and the
 * blizzard that thickens it), and the ones and zeros of the fall. Both
 * fill a box that follows the camera, a function of film time, so the
 * weather stays deterministic. */
#include "world/family.h"

#include "camera/camera.h"
#include "text/font.h"

/* Snowfall in a box that moves with the camera (SPEC 3.9). */
#define SNOW_SEED 11
#define SNOW_FLAKE_MIN_M 0.03f
#define SNOW_FLAKE_MAX_M 0.07f
#define SNOW_BOUNDS_HALF_M 30.0f

/* The falling ones and zeros: glyphs of the font standing in the box. */
#define RAIN_SEED 7
#define RAIN_GLYPH_HEIGHT_M 0.6f

#define BLIZZARD_EASE_S 2.5f        /* how long the weather takes to turn */
#define BLIZZARD_WIND_M_S vec3_make(9.0f, 0, 4.0f)
#define BLIZZARD_GUST_M_S 5.0f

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
    vec3 eye = camera_pose_at(world_step_seconds(world)).eye;
    snow_step(&world->snow, dt, eye);
    model_place(m, eye);
}

static void snow_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    const snow_state *snow = &frame->world->snow;
    const float white[4] = {0.97f, 0.98f, 1.0f, 0.9f};
    render_points(snow->flakes, sizeof(snow_flake), snow->active, white);
#if MM_DEV
    for (int i = 0; i < snow->active; i++)
        world_census_count(&world_census.snowflakes, snow->flakes[i].position, view);
#endif
}

static const model_class snow_class = {MODEL_NAME("snow") snow_reset_model, snow_step_model, snow_draw, 0};

/* ------------------------------------------------------------ ones and zeros */

static void rain_reset(model *m, void *context)
{
    film_world *world = context;
    const binary_rain_desc desc = {.seed = RAIN_SEED, .stream_speed = WORLD_RAIN_FALL_SPEED_M_S};
    binary_rain_init(&world->rain, &desc, world->rain_glyphs, FILM_RAIN_GLYPHS);
    model_place(m, camera_pose_at(0).eye);
}

static void rain_step(model *m, float dt, void *context)
{
    film_world *world = context;
    binary_rain_step(&world->rain, dt);
    /* The box is centred on the falling narrator: the camera. */
    model_place(m, camera_pose_at(world_step_seconds(world)).eye);
}

static void rain_draw(const model *m, const scene_view *view, const model_frame *frame)
{
    static render_glyph glyphs[FILM_RAIN_GLYPHS];
    const binary_rain_state *rain = &frame->world->rain;
    int digits[2] = {font_glyph_index('0'), font_glyph_index('1')};
    for (int i = 0; i < rain->count; i++) {
        const binary_rain_glyph *g = &rain->glyphs[i];
        glyphs[i] = (render_glyph){vec3_add(m->position, g->position), g->angle, RAIN_GLYPH_HEIGHT_M,
                                   digits[g->digit]};
    }
    const float phosphor[4] = {0.55f, 1.0f, 0.6f, 1};
    render_glyphs(glyphs, rain->count, phosphor);
}

static const model_class rain_class = {MODEL_NAME("binary-rain") rain_reset, rain_step, rain_draw, 0};

const world_object_desc world_snow_object = {
    .kind = &snow_class,
    .bounds = {{-SNOW_BOUNDS_HALF_M, -SNOW_BOUNDS_HALF_M, -SNOW_BOUNDS_HALF_M},
               {SNOW_BOUNDS_HALF_M, SNOW_BOUNDS_HALF_M, SNOW_BOUNDS_HALF_M}},
};
const world_object_desc world_binary_rain_object = {.kind = &rain_class, .bounds = {{-8, -16, -8}, {8, 16, 8}}};

/* ------------------------------------------------------------ the blizzard */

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
