/* Tests for the narrator's place and pose (narrator.h): feet that float or
 * sink while walking, a canopy that is not open through the flight, or a
 * figure that does not lie on the 2 would all show on screen. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include "stage/land.h"
#include "stage/narrator.h"
#include "story/story.h"

#define SAMPLE_S 0.1f
#define FEET_TOLERANCE_M 0.05f  /* the snow's slope under a boot's length */
#define FIGURE_VERTICES (FIGURE_PARTS * FIGURE_VERTICES_PER_PART)

static gfx_vertex vertices[FIGURE_VERTICES];

/* The posed figure's lowest vertex on the map. */
static vec3 lowest_point(const stage_narrator *n)
{
    geometry g = geometry_make(vertices, FIGURE_VERTICES, 0, 0);
    figure_build_geometry(&n->pose, &g);
    vec3 lowest = vec3_make(0, INFINITY, 0);
    for (int v = 0; v < g.vertex_count; v++) {
        const float *p = vertices[v].position;
        vec3 at = mat4_transform_point(&n->placement, vec3_make(p[0], p[1], p[2]));
        if (at.y < lowest.y)
            lowest = at;
    }
    return lowest;
}

static void a_walker_keeps_a_foot_on_the_ground(void **state)
{
    int walking = 0;
    for (float t = 0; t < story_end_seconds; t += SAMPLE_S) {
        stage_narrator n = stage_narrator_at(t);
        if (!n.shown || !n.walking)
            continue;
        vec3 foot = lowest_point(&n);
        float ground = stage_floor_height(foot.x, foot.z);
        if (fabsf(foot.y - ground) > FEET_TOLERANCE_M)
            print_error("t %.2f: the lowest foot is %.3f m above the snow\n", t, foot.y - ground);
        assert_true(fabsf(foot.y - ground) <= FEET_TOLERANCE_M);
        walking++;
    }
    /* The journey and the search along the shore are walked. */
    assert_true(walking > 200);
}

/* Under an open canopy, high over the snow, for most of the flight; at
 * its end the canopy is gone and the narrator down by the snow. */
static void the_canopy_carries_the_flight_until_the_fall(void **state)
{
    float start = story_beat_start_seconds(BEAT_FLIGHT), end = story_beat_end_seconds(BEAT_FLIGHT);
    for (float t = start; t < start + 0.75f * (end - start); t += SAMPLE_S) {
        stage_narrator n = stage_narrator_at(t);
        assert_true(n.shown);
        assert_float_equal(n.pose.canopy, 1, 1e-6f);
        float x = n.placement.m[12], y = n.placement.m[13], z = n.placement.m[14];
        assert_true(y - stage_floor_height(x, z) > 10);
    }
    stage_narrator landed = stage_narrator_at(end - 0.05f);
    float x = landed.placement.m[12], y = landed.placement.m[13], z = landed.placement.m[14];
    assert_true(landed.pose.canopy == 0);
    assert_true(y - stage_floor_height(x, z) < 3);
}

/* After the impact they lie on their back on the 2 (which lies 0.3 m over
 * the ground at the clearing), the front of the figure facing the sky. */
static void after_the_impact_the_narrator_lies_on_the_two(void **state)
{
    float start = story_beat_start_seconds(BEAT_SEGFAULT), end = story_beat_end_seconds(BEAT_SEGFAULT);
    stage_narrator n = stage_narrator_at(start + 0.75f * (end - start));
    assert_true(n.shown);
    assert_true(n.placement.m[9] > 0.95f); /* the figure's +z, its front, points up */
    float above = n.placement.m[13] - stage_ground_height(STAGE_CLEARING_X, STAGE_CLEARING_Z);
    assert_true(above > 0.3f && above < 0.8f);
    assert_true(fabsf(n.placement.m[12] - STAGE_CLEARING_X) < 6 && fabsf(n.placement.m[14] - STAGE_CLEARING_Z) < 6);
}

/* In the plane until the jump; off the screens of the crash and the
 * credits. */
static void the_narrator_is_hidden_before_the_jump_and_on_the_screens(void **state)
{
    assert_false(stage_narrator_at(1.0f).shown);
    assert_true(stage_narrator_at(STORY_BAR_SECONDS(STORY_NARRATOR_JUMPS_BAR) + 0.5f).shown);
    assert_false(stage_narrator_at(story_beat_start_seconds(BEAT_CRASH) + 1).shown);
    assert_false(stage_narrator_at(story_beat_start_seconds(BEAT_CREDITS) + 1).shown);
}

/* Come to in the wilderness, they stay where they fell: they do not walk
 * (no footprints), and at its end they stand, their head above the snow. */
static void in_the_wilderness_the_narrator_comes_to_and_does_not_walk(void **state)
{
    float start = story_beat_start_seconds(BEAT_WILDERNESS), end = story_beat_end_seconds(BEAT_WILDERNESS);
    stage_narrator first = stage_narrator_at(start + 0.05f);
    for (float t = start + 0.05f; t < end; t += SAMPLE_S) {
        stage_narrator n = stage_narrator_at(t);
        assert_true(n.shown);
        assert_false(n.walking);
        float dx = n.placement.m[12] - first.placement.m[12], dz = n.placement.m[14] - first.placement.m[14];
        assert_true(dx * dx + dz * dz < 1);
    }
    /* Lying at first: the figure's up is level; standing at the end. */
    assert_true(fabsf(first.placement.m[5]) < 0.1f);
    stage_narrator last = stage_narrator_at(end - 0.05f);
    assert_true(last.placement.m[5] > 0.99f);
    assert_true(last.placement.m[13] - stage_floor_height(last.placement.m[12], last.placement.m[14]) > 0.8f);
}

/* Through the journey they walk bent forward, the way they go, into the
 * blizzard: the figure's up leans towards its front. */
static void through_the_journey_the_narrator_walks_bent_into_the_wind(void **state)
{
    float start = story_beat_start_seconds(BEAT_JOURNEY), end = story_beat_end_seconds(BEAT_JOURNEY);
    int moments = 0, bent = 0;
    for (float t = start + 0.05f; t < end; t += SAMPLE_S) {
        stage_narrator n = stage_narrator_at(t);
        const float *m = n.placement.m;
        /* The figure's up (column 1) against its level front (column 2). */
        float front = sqrtf(m[8] * m[8] + m[10] * m[10]);
        float lean = (m[4] * m[8] + m[6] * m[10]) / front;
        moments++;
        bent += n.walking && lean > sinf(0.2f);
    }
    print_message("# walking bent forward %d of %d moments of the journey\n", bent, moments);
    assert_true(bent >= 0.8 * moments);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_walker_keeps_a_foot_on_the_ground),
        cmocka_unit_test(the_canopy_carries_the_flight_until_the_fall),
        cmocka_unit_test(after_the_impact_the_narrator_lies_on_the_two),
        cmocka_unit_test(the_narrator_is_hidden_before_the_jump_and_on_the_screens),
        cmocka_unit_test(in_the_wilderness_the_narrator_comes_to_and_does_not_walk),
        cmocka_unit_test(through_the_journey_the_narrator_walks_bent_into_the_wind),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
