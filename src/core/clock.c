#include "core/clock.h"

int64_t clock_advance(sim_clock *clock, int64_t film_time_us, clock_step_fn step, void *world)
{
    int64_t target = clock_steps_at(film_time_us), ran = 0;
    while (clock->steps < target) {
        step(world, clock->steps);
        clock->steps++;
        ran++;
    }
    return ran;
}
