/* smoke.h — the failing engine's smoke: puffs left in the air behind a
 * moving emitter (prefix smoke_).
 *
 * A fixed pool of puffs. While the emitter is on, puffs are born at its
 * position at a steady rate (spread a little at random); each then drifts
 * upwards and sideways on its own slow wind, grows and fades with age, and
 * dies after its life. The air keeps the puffs where they were born, so a
 * moving engine draws a trail. Deterministic: its own PRNG, fixed step.
 *
 *     static smoke_state smoke;
 *     smoke_reset(&smoke, seed);
 *     smoke_step(&smoke, dt, engine_position, engine_failing);
 *     // draw puffs[i] for i < SMOKE_MAX_PUFFS where puffs[i].age >= 0:
 *     // {position.xyz, size} starts each puff (a vec4 for the renderer)
 */
#ifndef MM_SCENE_SMOKE_H
#define MM_SCENE_SMOKE_H

#include <stdbool.h>
#include <stdint.h>

#include "core/mathlib.h"
#include "gen/random.h"

#define SMOKE_MAX_PUFFS 480
#define SMOKE_PUFFS_PER_S 60.0f
#define SMOKE_LIFE_S 7.0f
#define SMOKE_BIRTH_SIZE_M 0.6f
#define SMOKE_GROWTH_M_S 0.9f       /* diameter gained per second of age */
#define SMOKE_RISE_M_S 0.8f
#define SMOKE_SPREAD_M 0.3f

typedef struct smoke_puff {
    vec3 position;
    float size;         /* metres, diameter */
    vec3 drift;         /* m/s */
    float age;          /* seconds; < 0: dead */
} smoke_puff;

typedef struct smoke_state {
    smoke_puff puffs[SMOKE_MAX_PUFFS];
    float owed;         /* puffs due but not yet born */
    int next;           /* the slot the next puff takes (oldest first) */
    rng_state rng;
} smoke_state;

void smoke_reset(smoke_state *s, uint64_t seed);
void smoke_step(smoke_state *s, float dt, vec3 emitter, bool emitting);
int smoke_alive(const smoke_state *s);

#endif
