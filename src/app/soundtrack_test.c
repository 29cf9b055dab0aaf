#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdlib.h>

#include "app/soundtrack.h"
#include "story/story.h"

#define CHUNK 1024

/* After a seek to film time t the soundtrack plays exactly what a run from
 * the start plays at t: the sound a developer hears after seeking is the
 * sound of that moment. */
static void seeking_to_a_time_plays_that_moment(void **state)
{
    static soundtrack from_start, seeked;
    const int64_t t_us = (int64_t)(story_beat_start_seconds(BEAT_JOURNEY) * 1e6) + 1234567;
    const int64_t frame = soundtrack_frame_at(t_us);
    /* The frame of a time is that time's sample, rounded down. */
    assert_true(frame * 1000000 <= t_us * SOUNDTRACK_SAMPLE_RATE);
    assert_true((frame + 1) * 1000000 > t_us * SOUNDTRACK_SAMPLE_RATE);

    static float skipped[CHUNK * 2], expected[CHUNK * 2], heard[CHUNK * 2];
    soundtrack_seek(&from_start, 0);
    for (int64_t done = 0; done < frame;) {
        int n = frame - done < CHUNK ? (int)(frame - done) : CHUNK;
        soundtrack_render(&from_start, skipped, n);
        done += n;
    }
    assert_int_equal(from_start.frame, frame);
    soundtrack_render(&from_start, expected, CHUNK);

    soundtrack_seek(&seeked, frame + 5 * SOUNDTRACK_SAMPLE_RATE); /* somewhere else first */
    soundtrack_render(&seeked, heard, CHUNK);
    soundtrack_seek(&seeked, frame);
    soundtrack_render(&seeked, heard, CHUNK);
    assert_memory_equal(expected, heard, sizeof heard);

    /* And the journey is not silent there, so the comparison means something. */
    float peak = 0;
    for (int i = 0; i < CHUNK * 2; i++)
        peak = heard[i] > peak ? heard[i] : -heard[i] > peak ? -heard[i] : peak;
    assert_true(peak > 0.01f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(seeking_to_a_time_plays_that_moment),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
