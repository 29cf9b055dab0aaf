/* Snowfall around the camera: see snow.h for the manual. */
#include "scene/snow.h"

#include <stdbool.h>

/* ---------------------------------------------------------------- constants */

#define SNOW_GRAVITY 9.81f               /* m/s^2 */
#define SNOW_DEFAULT_BOX_WIDTH 24.0f     /* m, x */
#define SNOW_DEFAULT_BOX_HEIGHT 12.0f    /* m, y */
#define SNOW_DEFAULT_BOX_DEPTH 24.0f     /* m, z */
#define SNOW_DEFAULT_TERMINAL_SPEED 1.0f /* m/s, real flakes: 0.5 to 1.5 */
#define SNOW_DEFAULT_SWAY_SPEED 0.3f     /* m/s, typical own wander */
#define SNOW_DEFAULT_SIZE_MIN 0.008f     /* m */
#define SNOW_DEFAULT_SIZE_MAX 0.025f     /* m */
/* The smallest flake falls at this fraction of terminal_speed, the largest
 * at this plus the spread: a mid-sized flake falls at terminal_speed. */
#define SNOW_TERMINAL_SLOWEST 0.75f
#define SNOW_TERMINAL_SPREAD 0.5f
/* Gusts: a random wind that wanders with this correlation time... */
#define SNOW_GUST_SECONDS 2.0f
/* ...and is this much weaker vertically than horizontally. */
#define SNOW_GUST_VERTICAL 0.3f
/* A flake's own wander (tumbling, eddies) changes direction this often:
 * long against the drag's 0.1 s, so flakes sway instead of buzzing. */
#define SNOW_SWAY_SECONDS 0.8f
/* Tries at a point inside both the emitter disc and the box footprint
 * before falling back to the disc centre (only a tiny disc misses often). */
#define SNOW_EMIT_TRIES 16

/* Three uniform numbers in [-1, 1) from one 32-bit draw, 10 bits each:
 * plenty for a velocity kick and a third of the generator's cost. */
#define SNOW_KICK_BITS 10
#define SNOW_KICK_MASK ((1u << SNOW_KICK_BITS) - 1)
#define SNOW_KICK_UNIT (2.0f / (float)(1u << SNOW_KICK_BITS))
/* A uniform number in [-1, 1) has variance 1/3; sqrt(3) makes it 1. */
#define SNOW_UNIT_VARIANCE_SCALE 1.7320508f

/* ---------------------------------------------------------------- helpers */

static float snow_kick_component(uint32_t bits, int index)
{
    return (float)((bits >> (index * SNOW_KICK_BITS)) & SNOW_KICK_MASK) * SNOW_KICK_UNIT - 1.0f;
}

static vec3 snow_box_half(const snow_state *s)
{
    return vec3_scale(s->desc.box_size, 0.5f);
}

/* Folds value into [low, high] (low = centre - half, high = centre + half)
 * as if the box repeated along the axis. Returns whether it had to. */
static bool snow_wrap(float *value, float centre, float half, float size)
{
    float low = centre - half, high = centre + half;
    if (*value >= low && *value <= high)
        return false;
    float offset = *value - low;
    offset -= size * floorf(offset / size);
    float wrapped = low + offset;
    /* Rounding may land a hair outside; the bounds are a promise. */
    if (wrapped < low)
        wrapped = low;
    if (wrapped > high)
        wrapped = high;
    *value = wrapped;
    return true;
}

/* A point on the emitter disc inside the box footprint, relative to the
 * box centre. |offset| <= half, and rounding is monotonic, so centre +
 * offset never rounds past centre + half: emitted flakes need no fold. */
static void snow_emitter_point(snow_state *s, float *x, float *z)
{
    float radius = s->desc.emitter_radius;
    vec3 half = snow_box_half(s);
    float reach_x = half.x < radius ? half.x : radius;
    float reach_z = half.z < radius ? half.z : radius;
    for (int attempt = 0; attempt < SNOW_EMIT_TRIES; attempt++) {
        float px = rng_float(&s->rng, -reach_x, reach_x);
        float pz = rng_float(&s->rng, -reach_z, reach_z);
        if (px * px + pz * pz <= radius * radius) {
            *x = px;
            *z = pz;
            return;
        }
    }
    *x = 0;
    *z = 0;
}

/* New size, drag and velocity (already at its terminal speed in the
 * current air, so a new flake does not visibly accelerate); no sway yet. */
static void snow_new_flake_motion(snow_state *s, snow_flake *flake)
{
    const snow_desc *d = &s->desc;
    float size_fraction = rng_float(&s->rng, 0, 1);
    float terminal = d->terminal_speed * (SNOW_TERMINAL_SLOWEST + SNOW_TERMINAL_SPREAD * size_fraction);
    flake->size = d->size_min + (d->size_max - d->size_min) * size_fraction;
    flake->drag = SNOW_GRAVITY / terminal;
    vec3 air = vec3_add(s->wind, s->gust);
    flake->velocity = vec3_make(air.x, air.y - terminal, air.z);
    flake->sway = vec3_make(0, 0, 0);
}

/* Emits a flake anywhere in the emitter's column: for reset and for
 * flakes switched on by snow_set_active. */
static void snow_emit_in_column(snow_state *s, snow_flake *flake)
{
    float x, z;
    snow_emitter_point(s, &x, &z);
    float half_height = snow_box_half(s).y;
    float y = rng_float(&s->rng, -half_height, half_height);
    flake->position = vec3_add(s->centre, vec3_make(x, y, z));
    snow_new_flake_motion(s, flake);
}

/* Ornstein-Uhlenbeck step of a random velocity: it decays towards zero
 * with its correlation time and is driven by noise scaled so that its
 * standard deviation per axis settles at `speed`. */
static float snow_wander_drive(float speed, float seconds, float dt)
{
    return speed * SNOW_UNIT_VARIANCE_SCALE * sqrtf(2.0f * dt / seconds);
}

static vec3 snow_wander(vec3 velocity, uint32_t bits, float drive, float vertical_drive, float decay)
{
    velocity.x += -velocity.x * decay + drive * snow_kick_component(bits, 0);
    velocity.y += -velocity.y * decay + vertical_drive * snow_kick_component(bits, 1);
    velocity.z += -velocity.z * decay + drive * snow_kick_component(bits, 2);
    return velocity;
}

/* ---------------------------------------------------------------- public */

void snow_init(snow_state *s, const snow_desc *desc, snow_flake *flakes, int capacity)
{
    snow_desc d = *desc;
    if (d.box_size.x <= 0)
        d.box_size.x = SNOW_DEFAULT_BOX_WIDTH;
    if (d.box_size.y <= 0)
        d.box_size.y = SNOW_DEFAULT_BOX_HEIGHT;
    if (d.box_size.z <= 0)
        d.box_size.z = SNOW_DEFAULT_BOX_DEPTH;
    if (d.emitter_radius <= 0) {
        /* The half diagonal of the top face: the disc covers all of it. */
        d.emitter_radius = 0.5f * sqrtf(d.box_size.x * d.box_size.x + d.box_size.z * d.box_size.z);
    }
    if (d.terminal_speed <= 0)
        d.terminal_speed = SNOW_DEFAULT_TERMINAL_SPEED;
    if (d.sway_speed <= 0)
        d.sway_speed = SNOW_DEFAULT_SWAY_SPEED;
    if (d.size_min <= 0)
        d.size_min = SNOW_DEFAULT_SIZE_MIN;
    if (d.size_max <= 0)
        d.size_max = SNOW_DEFAULT_SIZE_MAX;
    if (d.size_max < d.size_min)
        d.size_max = d.size_min;
    if (capacity < 0)
        capacity = 0;
    if (d.active <= 0 || d.active > capacity)
        d.active = capacity;
    s->desc = d;
    s->flakes = flakes;
    s->capacity = capacity;
    snow_reset(s);
}

void snow_reset(snow_state *s)
{
    rng_seed(&s->rng, s->desc.seed);
    s->centre = s->desc.centre;
    s->wind = s->desc.wind;
    s->gust_speed = s->desc.gust_speed;
    s->gust = vec3_make(0, 0, 0);
    s->reemitted = 0;
    s->active = 0;
    snow_set_active(s, s->desc.active);
}

void snow_set_wind(snow_state *s, vec3 wind, float gust_speed)
{
    s->wind = wind;
    s->gust_speed = gust_speed < 0 ? 0 : gust_speed;
}

void snow_set_active(snow_state *s, int active)
{
    if (active < 0)
        active = 0;
    if (active > s->capacity)
        active = s->capacity;
    for (int i = s->active; i < active; i++)
        snow_emit_in_column(s, &s->flakes[i]);
    s->active = active;
}

void snow_step(snow_state *s, float dt, vec3 box_centre)
{
    float gust_drive = snow_wander_drive(s->gust_speed, SNOW_GUST_SECONDS, dt);
    s->gust = snow_wander(s->gust, rng_next_u32(&s->rng), gust_drive, gust_drive * SNOW_GUST_VERTICAL,
                          dt / SNOW_GUST_SECONDS);
    s->centre = box_centre;
    vec3 half = snow_box_half(s);
    vec3 size = s->desc.box_size;
    vec3 air = vec3_add(s->wind, s->gust);
    float sway_drive = snow_wander_drive(s->desc.sway_speed, SNOW_SWAY_SECONDS, dt);
    float sway_decay = dt / SNOW_SWAY_SECONDS;
    float fall = SNOW_GRAVITY * dt;
    for (int i = 0; i < s->active; i++) {
        snow_flake *flake = &s->flakes[i];
        flake->position = vec3_add(flake->position, vec3_scale(flake->velocity, dt));

        float drag = flake->drag * dt;
        if (drag > 1)
            drag = 1; /* a huge dt locks the flake to the air, no overshoot */
        /* The thesis' random velocity drives the flake's own sway, which
         * the drag then follows: smoothed randomness. */
        flake->sway = snow_wander(flake->sway, rng_next_u32(&s->rng), sway_drive, sway_drive, sway_decay);
        vec3 v = flake->velocity;
        v.y -= fall;
        v = vec3_add(v, vec3_scale(vec3_sub(vec3_add(air, flake->sway), v), drag));
        flake->velocity = v;

        bool fell_out = flake->position.y < box_centre.y - half.y;
        bool left = snow_wrap(&flake->position.y, box_centre.y, half.y, size.y);
        left |= snow_wrap(&flake->position.x, box_centre.x, half.x, size.x);
        left |= snow_wrap(&flake->position.z, box_centre.z, half.z, size.z);
        if (fell_out) {
            float x, z;
            snow_emitter_point(s, &x, &z);
            flake->position.x = box_centre.x + x;
            flake->position.z = box_centre.z + z;
            snow_new_flake_motion(s, flake);
        }
        if (left)
            s->reemitted++;
    }
}
