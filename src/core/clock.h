/* clock.h — fixed-step simulation time (SPEC 3.13).
 *
 * Drawing happens as often as the display allows; the world advances only in
 * whole MM_STEP_MS steps with a constant dt. The state at film time t is the
 * state after clock_steps_at(t) steps from the start, whatever the frame rate
 * or the start time, so a still, a seek and a live frame at t agree.
 *
 *     clock_advance(&clock, film_time_us, world_step, world);
 */
#ifndef MM_CORE_CLOCK_H
#define MM_CORE_CLOCK_H

#include <stdint.h>

#include "config.h"

#define CLOCK_STEP_US ((int64_t)MM_STEP_MS * 1000)
#define CLOCK_DT_SECONDS (MM_STEP_MS / 1000.0f)

typedef struct sim_clock {
    int64_t steps;  /* steps taken since film time 0 */
} sim_clock;

typedef void (*clock_step_fn)(void *world, int64_t step_index);

/* Steps whose start lies at or before film time t: floor(t / step). */
static inline int64_t clock_steps_at(int64_t film_time_us)
{
    return film_time_us < 0 ? 0 : film_time_us / CLOCK_STEP_US;
}

/* Runs step() until the clock has taken clock_steps_at(film_time_us) steps.
 * Never runs backwards: rewinding means resetting the world and the clock.
 * Returns the number of steps run. */
int64_t clock_advance(sim_clock *clock, int64_t film_time_us, clock_step_fn step, void *world);

#endif
