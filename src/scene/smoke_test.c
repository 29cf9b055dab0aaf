#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "scene/smoke.h"

#define DT 0.01f

static void a_failing_engine_leaves_a_trail_of_rising_growing_puffs(void **state)
{
    static smoke_state s;
    smoke_reset(&s, 3);
    /* The engine flies along +z at 10 m/s for 3 s. */
    for (int i = 0; i < 300; i++)
        smoke_step(&s, DT, vec3_make(0, 100, (float)i * DT * 10), true);
    int alive = smoke_alive(&s);
    assert_true(alive >= (int)(SMOKE_PUFFS_PER_S * 3) - 2 && alive <= (int)(SMOKE_PUFFS_PER_S * 3) + 2);
    float min_z = 1e9f, max_z = -1e9f;
    for (int i = 0; i < SMOKE_MAX_PUFFS; i++) {
        const smoke_puff *p = &s.puffs[i];
        if (p->age < 0)
            continue;
        min_z = p->position.z < min_z ? p->position.z : min_z;
        max_z = p->position.z > max_z ? p->position.z : max_z;
        /* Older puffs have risen above the engine's height and grown. */
        if (p->age > 1.0f) {
            assert_true(p->position.y > 100 - SMOKE_SPREAD_M);
            assert_true(p->size > SMOKE_BIRTH_SIZE_M + 0.5f * SMOKE_GROWTH_M_S);
        }
    }
    /* A trail: the puffs stretch along the 30 m flown. */
    assert_true(max_z - min_z > 25);
}

static void smoke_stops_when_the_engine_stops_and_clears(void **state)
{
    static smoke_state s;
    smoke_reset(&s, 3);
    for (int i = 0; i < 100; i++)
        smoke_step(&s, DT, vec3_make(0, 0, 0), true);
    assert_true(smoke_alive(&s) > 0);
    for (int i = 0; i < (int)(SMOKE_LIFE_S / DT) + 2; i++)
        smoke_step(&s, DT, vec3_make(0, 0, 0), false);
    assert_int_equal(smoke_alive(&s), 0);
}

static void smoke_never_exceeds_its_pool_and_is_deterministic(void **state)
{
    static smoke_state a, b;
    smoke_reset(&a, 9);
    smoke_reset(&b, 9);
    for (int i = 0; i < 3000; i++) {
        smoke_step(&a, DT, vec3_make((float)i, 0, 0), true);
        smoke_step(&b, DT, vec3_make((float)i, 0, 0), true);
        assert_true(smoke_alive(&a) <= SMOKE_MAX_PUFFS);
    }
    assert_memory_equal(&a, &b, sizeof a);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_failing_engine_leaves_a_trail_of_rising_growing_puffs),
        cmocka_unit_test(smoke_stops_when_the_engine_stops_and_clears),
        cmocka_unit_test(smoke_never_exceeds_its_pool_and_is_deterministic),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
