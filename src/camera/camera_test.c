#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "camera/camera.h"
#include "stage/land.h"
#include "stage/narrator.h"
#include "story/story.h"

#define SAMPLE_S 0.002f
#define MAX_SPEED_M_S 120.0f      /* the fast low flight is the quickest shot */
#define MAX_ACCELERATION_M_S2 150.0f
#define FALL_MIN_TURN_DEG_PER_S 20.0f   /* the camera tumbles through the memory */
#define FILM_FOV_Y_RAD 0.9f             /* the film's lens (frame.c) */
#define FILM_ASPECT (16.0f / 9.0f)
#define IN_FRAME_MIN_SHARE 0.9f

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

static vec3 view_direction(float t)
{
    camera_pose pose = camera_pose_at(t);
    return vec3_normalize(vec3_sub(pose.target, pose.eye));
}

/* Through the ones and zeros the camera turns over with the narrator:
 * every second of the fall it looks somewhere else. */
static void the_fall_turns_the_camera_over(void **state)
{
    float start = story_beat_start_seconds(BEAT_FALL), end = story_beat_end_seconds(BEAT_FALL);
    for (float t = start + 0.1f; t + 1 < end; t += 0.5f) {
        float turn = acosf(fminf(vec3_dot(view_direction(t), view_direction(t + 1)), 1)) * 180.0f / MM_PI;
        if (turn < FALL_MIN_TURN_DEG_PER_S)
            print_error("t %.2f: the view turns %.1f degrees in a second\n", t, turn);
        assert_true(turn >= FALL_MIN_TURN_DEG_PER_S);
    }
}

/* Where the narrator is on the map, the camera of that moment sees them:
 * from the flight to the landing, nearly every moment they are shown
 * their middle is inside the picture, in front of the camera. */
static void the_narrator_is_in_frame_from_the_flight_to_the_landing(void **state)
{
    float tan_y = tanf(FILM_FOV_Y_RAD * 0.5f), tan_x = tan_y * FILM_ASPECT;
    for (int beat = BEAT_FLIGHT; beat <= BEAT_SEGFAULT; beat++) {
        int shown = 0, seen = 0;
        for (float t = story_beat_start_seconds(beat); t < story_beat_end_seconds(beat); t += 0.2f) {
            stage_narrator n = stage_narrator_at(t);
            if (!n.shown)
                continue;
            camera_pose pose = camera_pose_at(t);
            vec3 forward = vec3_normalize(vec3_sub(pose.target, pose.eye));
            vec3 right = vec3_normalize(vec3_cross(forward, vec3_make(0, 1, 0)));
            vec3 up = vec3_cross(right, forward);
            vec3 to = vec3_sub(vec3_make(n.placement.m[12], n.placement.m[13], n.placement.m[14]), pose.eye);
            float depth = vec3_dot(to, forward);
            shown++;
            seen += depth > 0.3f && fabsf(vec3_dot(to, right)) < depth * tan_x && fabsf(vec3_dot(to, up)) < depth * tan_y;
        }
        print_message("# %-12s the narrator in frame %d of %d moments\n", story_beats[beat].id, seen, shown);
        assert_true(shown > 0);
        assert_true(seen >= IN_FRAME_MIN_SHARE * shown);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(camera_keys_run_forward_and_start_with_a_cut),
        cmocka_unit_test(camera_glides_without_jumps_inside_every_shot),
        cmocka_unit_test(camera_stays_above_the_snow),
        cmocka_unit_test(the_fall_turns_the_camera_over),
        cmocka_unit_test(the_narrator_is_in_frame_from_the_flight_to_the_landing),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
