#include "scene/smoke.h"

void smoke_reset(smoke_state *s, uint64_t seed)
{
    for (int i = 0; i < SMOKE_MAX_PUFFS; i++)
        s->puffs[i] = (smoke_puff){.age = -1};
    s->owed = 0;
    s->next = 0;
    rng_seed(&s->rng, seed);
}

static void smoke_emit(smoke_state *s, vec3 emitter)
{
    smoke_puff *p = &s->puffs[s->next];
    s->next = (s->next + 1) % SMOKE_MAX_PUFFS;
    /* One draw a declarator, in the order GCC happened to evaluate the
     * arguments of vec3_make (z, y, x): the order of a call's arguments is
     * the compiler's choice, and Clang's (the web build) is x, y, z. */
    float offset_z = rng_float(&s->rng, -SMOKE_SPREAD_M, SMOKE_SPREAD_M);
    float offset_y = rng_float(&s->rng, -SMOKE_SPREAD_M, SMOKE_SPREAD_M);
    float offset_x = rng_float(&s->rng, -SMOKE_SPREAD_M, SMOKE_SPREAD_M);
    float drift_z = rng_float(&s->rng, -0.3f, 0.3f);
    float drift_y = SMOKE_RISE_M_S * rng_float(&s->rng, 0.6f, 1.4f);
    float drift_x = rng_float(&s->rng, -0.3f, 0.3f);
    vec3 offset = vec3_make(offset_x, offset_y, offset_z);
    vec3 drift = vec3_make(drift_x, drift_y, drift_z);
    *p = (smoke_puff){vec3_add(emitter, offset), SMOKE_BIRTH_SIZE_M, drift, 0};
}

void smoke_step(smoke_state *s, float dt, vec3 emitter, bool emitting)
{
    for (int i = 0; i < SMOKE_MAX_PUFFS; i++) {
        smoke_puff *p = &s->puffs[i];
        if (p->age < 0)
            continue;
        p->age += dt;
        if (p->age > SMOKE_LIFE_S) {
            p->age = -1;
            continue;
        }
        p->position = vec3_add(p->position, vec3_scale(p->drift, dt));
        p->size += SMOKE_GROWTH_M_S * dt;
    }
    if (!emitting) {
        s->owed = 0;
        return;
    }
    for (s->owed += SMOKE_PUFFS_PER_S * dt; s->owed >= 1; s->owed -= 1)
        smoke_emit(s, emitter);
}

int smoke_alive(const smoke_state *s)
{
    int alive = 0;
    for (int i = 0; i < SMOKE_MAX_PUFFS; i++)
        alive += s->puffs[i].age >= 0;
    return alive;
}
