#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "core/clock.h"
#include "frame/frame.h"
#include "story/story.h"

/* Two worlds are compared as plain data. The snow and the rain point at
 * their own arrays inside each world, so those pointers differ between
 * worlds by construction; they are set equal before comparing. */
static void assert_worlds_equal(const film_world *a, const film_world *b)
{
    static film_world left, right;
    left = *a;
    right = *b;
    left.snow.flakes = right.snow.flakes = 0;
    left.rain.glyphs = right.rain.glyphs = 0;
    assert_memory_equal(&left, &right, sizeof left);
}

/* Plays the world from `from_us` to `to_us` the way the player does: one
 * advance per drawn frame, frames `frame_us` apart. */
static void play(film_world *world, int64_t from_us, int64_t to_us, int64_t frame_us)
{
    for (int64_t t = from_us; t < to_us; t += frame_us)
        film_world_advance(world, t);
    film_world_advance(world, to_us);
}

static void world_state_is_independent_of_frame_rate(void **state)
{
    /* Past several beats, so calendar events and the throws they book have
     * all taken part. */
    const int64_t target_us = 47123456;
    static film_world worlds[3];
    const int64_t frames_us[3] = {1000, 3000, 7000};
    for (int i = 0; i < 3; i++) {
        memset(&worlds[i], 0, sizeof worlds[i]);
        play(&worlds[i], 0, target_us, frames_us[i]);
    }
    assert_int_equal(worlds[0].clock.steps, target_us / CLOCK_STEP_US);
    assert_worlds_equal(&worlds[0], &worlds[1]);
    assert_worlds_equal(&worlds[0], &worlds[2]);
    assert_int_equal(worlds[0].beat, story_beat_at(target_us * 1e-6f));
}

static void starting_late_reaches_the_same_state(void **state)
{
    static film_world from_zero, from_start, jumped;
    play(&from_zero, 0, 90000000, 16667);
    /* --start 85: the first frame is at 85 s. */
    play(&from_start, 85000000, 90000000, 16667);
    film_world_advance(&jumped, 90000000);
    assert_worlds_equal(&from_zero, &from_start);
    assert_worlds_equal(&from_zero, &jumped);
}

static void seeking_back_equals_a_fresh_start(void **state)
{
    static film_world seeked, fresh;
    play(&seeked, 0, 60000000, 20000);
    film_world_advance(&seeked, 12345678);
    film_world_advance(&fresh, 12345678);
    assert_worlds_equal(&seeked, &fresh);
}

static void snow_and_flag_take_part_in_the_comparison(void **state)
{
    /* A world a single step apart differs in the snow and the cloth, so
     * the comparisons above would see a simulation that went astray. */
    static film_world a, b;
    film_world_advance(&a, 40000000);
    film_world_advance(&b, 40000000 + CLOCK_STEP_US);
    assert_memory_not_equal(a.flakes, b.flakes, sizeof a.flakes);
    assert_memory_not_equal(a.flag.position, b.flag.position, sizeof a.flag.position);
}

static void blizzard_blows_up_and_dies_down_on_its_bars(void **state)
{
    /* The story's first blizzard: the bar it blows up on and the bar it
     * dies down on. */
    float up = -1, down = -1;
    for (int i = 0; i < story_event_count; i++) {
        if (story_events[i].kind != STORY_EVENT_BLIZZARD)
            continue;
        if (story_events[i].value && up < 0)
            up = story_events[i].bar;
        else if (!story_events[i].value && up >= 0 && down < 0)
            down = story_events[i].bar;
    }
    assert_true(up >= 1 && down > up + 2);
    static film_world world;
    film_world_advance(&world, (int64_t)(STORY_BAR_SECONDS(up - 1) * 1e6));
    float calm = world.blizzard;
    int calm_flakes = world.snow.active;
    film_world_advance(&world, (int64_t)(STORY_BAR_SECONDS(up + 2) * 1e6));
    assert_true(calm == 0);
    assert_true(world.blizzard == 1);
    assert_true(world.snow.active > calm_flakes * 2);
    film_world_advance(&world, (int64_t)(STORY_BAR_SECONDS(down + 2) * 1e6));
    assert_true(world.blizzard == 0);
    assert_int_equal(world.snow.active, calm_flakes);
}

static void world_moves_between_distant_times(void **state)
{
    /* Guards the tests above against a world that never changes. */
    static film_world early, late;
    film_world_advance(&early, 31000000);
    film_world_advance(&late, 32000000);
    assert_int_not_equal(early.clock.steps, late.clock.steps);
    assert_true(memcmp(early.flag.position, late.flag.position, sizeof early.flag.position) != 0);
    assert_true(memcmp(early.flakes, late.flakes, sizeof early.flakes) != 0);
}

/* A millisecond either side of a beat's start (the table's times are kept
 * in whole ms), not a step: the camera cuts at the start, so a frame drawn
 * within the step after it must already see the new beat's world. */
#define BEAT_START_MARGIN_US 1000
static void beats_start_on_their_table_times(void **state)
{
    for (int beat = 1; beat < BEAT_COUNT; beat++) {
        static film_world before, after;
        int64_t start_us = (int64_t)(story_beat_start_seconds(beat) * 1e6);
        memset(&before, 0, sizeof before);
        memset(&after, 0, sizeof after);
        film_world_advance(&before, start_us - BEAT_START_MARGIN_US);
        film_world_advance(&after, start_us + BEAT_START_MARGIN_US);
        assert_int_equal(before.beat, beat - 1);
        assert_int_equal(after.beat, beat);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(world_state_is_independent_of_frame_rate),
        cmocka_unit_test(starting_late_reaches_the_same_state),
        cmocka_unit_test(seeking_back_equals_a_fresh_start),
        cmocka_unit_test(world_moves_between_distant_times),
        cmocka_unit_test(snow_and_flag_take_part_in_the_comparison),
        cmocka_unit_test(blizzard_blows_up_and_dies_down_on_its_bars),
        cmocka_unit_test(beats_start_on_their_table_times),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
