/* world.c — the story run over the objects: the calendar of beats and
 * events, the fixed steps, and the textures the objects are made with. */
#include "world/world.h"

#include <stdlib.h>
#include <string.h>

#include "gradients.h"
#include "world/family.h"

#define ROCK_TEXTURE_SIDE 64        /* texels per side of the 3-D texture (thesis: 64) */
#define ROCK_TEXTURE_SEED 0x524f434bu
#define ROCK_TEXTURE_SMOOTHING 1.7f
#define STONE_TEXTURE_SIDE 32
#define STONE_TEXTURE_SEED 0x53544f4eu
#define FLAG_TEXTURE_WIDTH 128
#define FLAG_TEXTURE_HEIGHT 64
#define FLAG_TEXTURE_SEED 0x464c4147u

/* ------------------------------------------------------------ simulation */

/* A beat begins: remember it and switch its setting's objects on. */
static void film_on_beat(void *context, int beat)
{
    film_world *world = context;
    world->beat = beat;
    film_objects_set_scene(world, story_beats[beat].setting);
}

static void film_on_blizzard(void *context, int value)
{
    ((film_world *)context)->blizzard_target = value ? 1.0f : 0.0f;
}

static int32_t bar_ms(float bar)
{
    return (int32_t)(STORY_BAR_SECONDS(bar) * 1000.0f + 0.5f);
}

static void film_world_reset(film_world *world)
{
    memset(world, 0, sizeof *world);
    world->started = true;
    film_objects_reset(world);
    for (int beat = 0; beat < BEAT_COUNT; beat++)
        calendar_add(&world->events, bar_ms((float)story_beats[beat].start_bar), film_on_beat, beat);
    for (int i = 0; i < story_event_count; i++)
        if (story_events[i].kind == STORY_EVENT_BLIZZARD)
            calendar_add(&world->events, bar_ms(story_events[i].bar), film_on_blizzard, story_events[i].value);
}

/* Step k takes the world from k to k + 1 steps' time, and the state at
 * film time t is the one after clock_steps_at(t) steps: what falls due by
 * a step's end happens in it, so a beat that starts at t is in the world
 * drawn at t, as the camera's cut is. */
static void film_world_step(void *context, int64_t step_index)
{
    film_world *world = context;
    calendar_run_due(&world->events, (int32_t)((step_index + 1) * MM_STEP_MS), world);
    film_weather_step(world, CLOCK_DT_SECONDS);
    models_step(world->models, FILM_OBJECT_COUNT, CLOCK_DT_SECONDS, world);
}

void film_world_advance(film_world *world, int64_t time_us)
{
    if (!world->started || clock_steps_at(time_us) < world->clock.steps)
        film_world_reset(world);
    clock_advance(&world->clock, time_us, film_world_step, world);
}

/* ------------------------------------------------------------ textures */

const texture_desc film_textures[FILM_TEXTURE_COUNT] = {
    [FILM_TEXTURE_ROCK] = {
        .noise = {.dims = 3,
                  .size = {ROCK_TEXTURE_SIDE, ROCK_TEXTURE_SIDE, ROCK_TEXTURE_SIDE},
                  .wrap = {true, true, true},
                  .smoothing = ROCK_TEXTURE_SMOOTHING,
                  .seed = ROCK_TEXTURE_SEED},
        .gradient = &gradient_terrain_rock_snow,
    },
    [FILM_TEXTURE_STONE] = {
        .noise = {.dims = 3,
                  .size = {STONE_TEXTURE_SIDE, STONE_TEXTURE_SIDE, STONE_TEXTURE_SIDE},
                  .wrap = {true, true, true},
                  .smoothing = 1.5f,
                  .seed = STONE_TEXTURE_SEED},
        .gradient = &gradient_stone,
    },
    /* Stretched along the cloth: a woven, weathered banner. */
    [FILM_TEXTURE_FLAG] = {
        .noise = {.dims = 2,
                  .size = {FLAG_TEXTURE_WIDTH, FLAG_TEXTURE_HEIGHT},
                  .wrap = {true, true},
                  .smoothing = 2.2f,
                  .seed = FLAG_TEXTURE_SEED},
        .gradient = &gradient_flag,
    },
};

#if MM_DEV
const char *const film_texture_names[FILM_TEXTURE_COUNT] = {
    [FILM_TEXTURE_ROCK] = "rock",
    [FILM_TEXTURE_STONE] = "stone",
    [FILM_TEXTURE_FLAG] = "flag",
};
#endif

void film_texture_build(film_gpu *gpu, int texture)
{
    const texture_desc *desc = &film_textures[texture];
    uint8_t *texels = malloc(texture_bytes(desc));
    float *scratch = malloc(texture_scratch_bytes(desc));
    texture_generate(desc, texels, scratch);
    const int *size = desc->noise.size;
    /* A 2-D texture is a 3-D one of one layer (see lit.fs.glsl's u_surface). */
    gpu->textures[texture] = gfx_texture_3d(size[0], size[1], desc->noise.dims == 3 ? size[2] : 1, texels);
    free(texels);
    free(scratch);
}

void film_world_gpu_free(film_gpu *gpu)
{
    for (int i = 0; i < FILM_OBJECT_COUNT; i++) {
        gfx_mesh_free(&gpu->meshes[i]);
        free(gpu->dynamic[i].vertices);
    }
    gfx_textures_free(FILM_TEXTURE_COUNT, gpu->textures);
}

#if MM_DEV
film_census film_census_take(void)
{
    film_census taken = world_census;
    world_census = (film_census){0};
    return taken;
}
#endif
