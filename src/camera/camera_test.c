#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "camera/camera.h"
#include "stage/land.h"
#include "story/story.h"

#define SAMPLE_S 0.002f
#define MAX_SPEED_M_S 120.0f      /* the fast low flight is the quickest shot */
#define MAX_ACCELERATION_M_S2 150.0f

static void camera_keys_run_forward_and_start_with_a_cut(void **state)
{
    assert_true(story_camera_key_count >= 2);
    assert_true(story_camera_keys[0].cut & STORY_CUT);
    assert_true(story_camera_keys[0].bar == 0);
    for (int k = 1; k < story_camera_key_count; k++) {
        assert_true(story_camera_keys[k].bar >= story_camera_keys[k - 1].bar);
        /* A shot has at least two keys: a cut is never followed by a cut
         * at a different time without a key of its own in between. */
        if (story_camera_keys[k].cut)
            assert_false(story_camera_keys[k - 1].cut);
    }
    assert_true(story_camera_keys[story_camera_key_count - 1].bar >= STORY_END_BAR);
}

/* Inside every shot position and velocity are continuous: sampled every
 * 2 ms, no step is faster than the quickest shot and no change of velocity
 * is sharper than a bounded acceleration. Only cuts jump. */
static void camera_glides_without_jumps_inside_every_shot(void **state)
{
    camera_pose previous = camera_pose_at(0);
    vec3 previous_velocity = {0, 0, 0};
    int steps_in_shot = 0, cuts = 0;
    for (float t = SAMPLE_S; t <= story_end_seconds; t += SAMPLE_S) {
        camera_pose pose = camera_pose_at(t);
        if (pose.shot != previous.shot) {
            cuts++;
            steps_in_shot = 0;
            previous = pose;
            continue;
        }
        vec3 velocity = vec3_scale(vec3_sub(pose.eye, previous.eye), 1.0f / SAMPLE_S);
        float speed = vec3_length(velocity);
        if (speed > MAX_SPEED_M_S)
            print_error("t %.3f: %.1f m/s\n", t, speed);
        assert_true(speed <= MAX_SPEED_M_S);
        if (steps_in_shot > 0) {
            float acceleration = vec3_length(vec3_sub(velocity, previous_velocity)) / SAMPLE_S;
            if (acceleration > MAX_ACCELERATION_M_S2)
                print_error("t %.3f: %.1f m/s^2\n", t, acceleration);
            assert_true(acceleration <= MAX_ACCELERATION_M_S2);
        }
        /* The target glides too. */
        assert_true(vec3_length(vec3_sub(pose.target, previous.target)) <= MAX_SPEED_M_S * SAMPLE_S);
        previous_velocity = velocity;
        previous = pose;
        steps_in_shot++;
    }
    assert_true(cuts >= 5);
}

static void camera_stays_above_the_snow(void **state)
{
    const terrain *ground = &stage_land_get()->ground;
    for (float t = 0; t <= story_end_seconds; t += 0.05f) {
        camera_pose pose = camera_pose_at(t);
        assert_true(pose.eye.y >= terrain_height_at(ground, pose.eye.x, pose.eye.z) + CAMERA_MIN_CLEARANCE_M - 1e-3f);
        /* It always looks somewhere. */
        assert_true(vec3_length(vec3_sub(pose.target, pose.eye)) > 0.5f);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(camera_keys_run_forward_and_start_with_a_cut),
        cmocka_unit_test(camera_glides_without_jumps_inside_every_shot),
        cmocka_unit_test(camera_stays_above_the_snow),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
