/* Ones and zeros raining in a closed box: see binary_rain.h for the manual. */
#include "scene/binary_rain.h"

#include "gen/random.h"

/* ---------------------------------------------------------------- constants */

#define BINARY_RAIN_GRAVITY 9.81f            /* m/s^2 */
#define BINARY_RAIN_DEFAULT_BOX_WIDTH 16.0f  /* m, x */
#define BINARY_RAIN_DEFAULT_BOX_HEIGHT 32.0f /* m, y */
#define BINARY_RAIN_DEFAULT_BOX_DEPTH 16.0f  /* m, z */
#define BINARY_RAIN_DEFAULT_SPEED_MIN 2.0f   /* m/s */
#define BINARY_RAIN_DEFAULT_SPEED_MAX 6.0f   /* m/s */
#define BINARY_RAIN_DEFAULT_SPIN_MIN 0.5f    /* rad/s */
#define BINARY_RAIN_DEFAULT_SPIN_MAX 3.0f    /* rad/s */
#define BINARY_RAIN_FULL_TURN (2.0f * MM_PI)

/* ---------------------------------------------------------------- helpers */

static float binary_rain_default(float value, float fallback)
{
    return value > 0 ? value : fallback;
}

/* Folds y into [-half, half] as if the box repeated vertically; the clamp
 * keeps the promise where rounding lands a hair outside. */
static float binary_rain_wrap(float y, float half, float height)
{
    float offset = y + half;
    offset -= height * floorf(offset / height);
    float wrapped = offset - half;
    if (wrapped < -half)
        wrapped = -half;
    if (wrapped > half)
        wrapped = half;
    return wrapped;
}

/* ---------------------------------------------------------------- public */

void binary_rain_init(binary_rain_state *r, const binary_rain_desc *desc, binary_rain_glyph *glyphs,
                      int count)
{
    binary_rain_desc d = *desc;
    d.box_size.x = binary_rain_default(d.box_size.x, BINARY_RAIN_DEFAULT_BOX_WIDTH);
    d.box_size.y = binary_rain_default(d.box_size.y, BINARY_RAIN_DEFAULT_BOX_HEIGHT);
    d.box_size.z = binary_rain_default(d.box_size.z, BINARY_RAIN_DEFAULT_BOX_DEPTH);
    d.speed_min = binary_rain_default(d.speed_min, BINARY_RAIN_DEFAULT_SPEED_MIN);
    d.speed_max = binary_rain_default(d.speed_max, BINARY_RAIN_DEFAULT_SPEED_MAX);
    if (d.speed_max < d.speed_min)
        d.speed_max = d.speed_min;
    d.spin_min = binary_rain_default(d.spin_min, BINARY_RAIN_DEFAULT_SPIN_MIN);
    d.spin_max = binary_rain_default(d.spin_max, BINARY_RAIN_DEFAULT_SPIN_MAX);
    if (d.spin_max < d.spin_min)
        d.spin_max = d.spin_min;
    r->desc = d;
    r->glyphs = glyphs;
    r->count = count > 0 ? count : 0;
    binary_rain_reset(r);
}

void binary_rain_reset(binary_rain_state *r)
{
    const binary_rain_desc *d = &r->desc;
    vec3 half = vec3_scale(d->box_size, 0.5f);
    rng_state rng;
    rng_seed(&rng, d->seed);
    for (int i = 0; i < r->count; i++) {
        binary_rain_glyph *glyph = &r->glyphs[i];
        glyph->position.x = rng_float(&rng, -half.x, half.x);
        glyph->position.y = rng_float(&rng, -half.y, half.y);
        glyph->position.z = rng_float(&rng, -half.z, half.z);
        glyph->angle = rng_float(&rng, 0, BINARY_RAIN_FULL_TURN);
        /* rng_float needs min < max; equal limits mean one fixed value. */
        glyph->terminal =
            d->speed_max > d->speed_min ? rng_float(&rng, d->speed_min, d->speed_max) : d->speed_min;
        glyph->speed = glyph->terminal;
        float spin = d->spin_max > d->spin_min ? rng_float(&rng, d->spin_min, d->spin_max) : d->spin_min;
        glyph->spin = rng_next_u32(&rng) & 1 ? spin : -spin;
        glyph->digit = (int)(rng_next_u32(&rng) & 1);
    }
    r->stream_speed = d->stream_speed;
    r->wraps = 0;
}

void binary_rain_set_stream(binary_rain_state *r, float speed)
{
    r->stream_speed = speed;
}

void binary_rain_step(binary_rain_state *r, float dt)
{
    float half = 0.5f * r->desc.box_size.y, height = r->desc.box_size.y;
    float pull = BINARY_RAIN_GRAVITY * dt;
    for (int i = 0; i < r->count; i++) {
        binary_rain_glyph *glyph = &r->glyphs[i];
        /* Box-relative motion: the glyph falls, the box falls too. */
        float y = glyph->position.y + (r->stream_speed - glyph->speed) * dt;
        if (y < -half || y > half) {
            y = binary_rain_wrap(y, half, height);
            r->wraps++;
        }
        glyph->position.y = y;
        /* Gravity against linear drag g / terminal, balanced at terminal;
         * the blend is capped at 1 so a slow glyph cannot overshoot. */
        float blend = pull / glyph->terminal;
        glyph->speed += (glyph->terminal - glyph->speed) * (blend < 1 ? blend : 1);

        float angle = glyph->angle + glyph->spin * dt;
        if (angle >= BINARY_RAIN_FULL_TURN)
            angle -= BINARY_RAIN_FULL_TURN;
        else if (angle < 0)
            angle += BINARY_RAIN_FULL_TURN;
        /* A hair below zero plus a full turn can round up to a full turn. */
        glyph->angle = angle < BINARY_RAIN_FULL_TURN ? angle : 0;
    }
}
