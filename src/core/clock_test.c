#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "core/clock.h"

/* A world that records the steps it is given, in order. */
typedef struct step_log {
    int count;
    int64_t indices[1024];
} step_log;

static void log_step(void *world, int64_t step_index)
{
    step_log *log = world;
    if (log->count < 1024)
        log->indices[log->count] = step_index;
    log->count++;
}

static void a_step_starts_at_each_whole_step_of_film_time(void **state)
{
    assert_int_equal(clock_steps_at(0), 0);
    assert_int_equal(clock_steps_at(CLOCK_STEP_US - 1), 0);
    assert_int_equal(clock_steps_at(CLOCK_STEP_US), 1);
    assert_int_equal(clock_steps_at(10 * CLOCK_STEP_US + CLOCK_STEP_US / 2), 10);
    /* Before the film starts nothing has happened. */
    assert_int_equal(clock_steps_at(-5 * CLOCK_STEP_US), 0);
}

static void advancing_runs_each_step_once_in_order(void **state)
{
    static step_log log;
    sim_clock clock = {0};
    assert_int_equal(clock_advance(&clock, 3 * CLOCK_STEP_US + 7, log_step, &log), 3);
    assert_int_equal(clock_advance(&clock, 7 * CLOCK_STEP_US, log_step, &log), 4);
    assert_int_equal(log.count, 7);
    for (int i = 0; i < log.count; i++)
        assert_int_equal(log.indices[i], i);
    assert_int_equal(clock.steps, 7);
}

/* The number of steps at t does not depend on how the frames fell. */
static void frame_rate_does_not_change_the_steps_taken(void **state)
{
    const int64_t target_us = 1234567;
    const int64_t frames_us[] = {1000, 16667, 33333, 250000};
    for (size_t f = 0; f < sizeof frames_us / sizeof frames_us[0]; f++) {
        static step_log log;
        log.count = 0;
        sim_clock clock = {0};
        for (int64_t t = 0; t < target_us; t += frames_us[f])
            clock_advance(&clock, t, log_step, &log);
        clock_advance(&clock, target_us, log_step, &log);
        assert_int_equal(clock.steps, target_us / CLOCK_STEP_US);
        assert_int_equal(log.count, target_us / CLOCK_STEP_US);
    }
}

static void an_earlier_time_never_runs_the_clock_backwards(void **state)
{
    static step_log log;
    sim_clock clock = {0};
    clock_advance(&clock, 50 * CLOCK_STEP_US, log_step, &log);
    assert_int_equal(clock_advance(&clock, 10 * CLOCK_STEP_US, log_step, &log), 0);
    assert_int_equal(clock.steps, 50);
    assert_int_equal(log.count, 50);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_step_starts_at_each_whole_step_of_film_time),
        cmocka_unit_test(advancing_runs_each_step_once_in_order),
        cmocka_unit_test(frame_rate_does_not_change_the_steps_taken),
        cmocka_unit_test(an_earlier_time_never_runs_the_clock_backwards),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
