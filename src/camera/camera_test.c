#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "camera/camera.h"
#include "stage/flight.h"
#include "stage/land.h"
#include "stage/narrator.h"
#include "story/story.h"
#include "text/font.h"

#define SAMPLE_S 0.002f
#define MAX_SPEED_M_S 120.0f      /* the fast low flight is the quickest shot */
#define MAX_ACCELERATION_M_S2 150.0f
#define FALL_MIN_TURN_DEG_PER_S 20.0f   /* the camera tumbles through the memory */
#define FILM_FOV_Y_RAD 0.9f             /* the film's lens (frame.c) */
#define FILM_ASPECT (16.0f / 9.0f)
#define IN_FRAME_MIN_SHARE 0.9f
#define PICTURE_ROWS 360                /* the stills a viewer is shown */
#define ABOVE_CAPTIONS_NDC (-0.35f)     /* the caption band is the picture's lowest 30 % */
#define MIDDLE_FROM 0.4f                /* a beat's middle, as the blind test draws its stills */
#define MIDDLE_TO 0.6f
#define LABEL_MIN_LETTER_ROWS 9.0f      /* the label's letters readable at 640x360 */
#define WIDE_SHOT_MIN_M 8.0f            /* the wilderness: the narrator small in the snowfield */
#define TRAIL_STEP_S 0.5556f            /* a step (the footprints, world/flight_objects.c) */
#define TRAIL_MIN_PRINTS 8              /* of the last ten steps, in the picture */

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

/* A point as the camera of film time t shows it: x and y in -1..1 across
 * the picture (y up), and its depth; behind the camera, depth <= 0. */
typedef struct screen_point {
    float x, y, depth;
} screen_point;

static screen_point on_screen(const camera_pose *pose, vec3 p)
{
    float tan_y = tanf(FILM_FOV_Y_RAD * 0.5f), tan_x = tan_y * FILM_ASPECT;
    vec3 forward = vec3_normalize(vec3_sub(pose->target, pose->eye));
    vec3 right = vec3_normalize(vec3_cross(forward, vec3_make(0, 1, 0)));
    vec3 up = vec3_cross(right, forward);
    vec3 to = vec3_sub(p, pose->eye);
    float depth = vec3_dot(to, forward);
    if (depth <= 0)
        return (screen_point){0, 0, depth};
    return (screen_point){vec3_dot(to, right) / (depth * tan_x), vec3_dot(to, up) / (depth * tan_y), depth};
}

/* In the picture a viewer sees: in front, inside it and above the
 * captions. */
static bool seen_above_captions(screen_point s)
{
    return s.depth > 0.3f && fabsf(s.x) < 1 && s.y < 1 && s.y > ABOVE_CAPTIONS_NDC;
}

static vec3 narrator_middle(float t)
{
    const float *m = stage_narrator_at(t).placement.m;
    return vec3_make(m[12], m[13], m[14]);
}

static float beat_point(int beat, float share)
{
    float start = story_beat_start_seconds(beat);
    return start + share * (story_beat_end_seconds(beat) - start);
}

/* Where the narrator is on the map, the camera of that moment sees them:
 * from the flight to the landing, nearly every moment they are shown
 * their middle is inside the picture, in front of the camera. */
static void the_narrator_is_in_frame_from_the_flight_to_the_landing(void **state)
{
    for (int beat = BEAT_FLIGHT; beat <= BEAT_SEGFAULT; beat++) {
        int shown = 0, seen = 0;
        for (float t = story_beat_start_seconds(beat); t < story_beat_end_seconds(beat); t += 0.2f) {
            if (!stage_narrator_at(t).shown)
                continue;
            camera_pose pose = camera_pose_at(t);
            screen_point at = on_screen(&pose, narrator_middle(t));
            shown++;
            seen += at.depth > 0.3f && fabsf(at.x) < 1 && fabsf(at.y) < 1;
        }
        print_message("# %-12s the narrator in frame %d of %d moments\n", story_beats[beat].id, seen, shown);
        assert_true(shown > 0);
        assert_true(seen >= IN_FRAME_MIN_SHARE * shown);
    }
}

/* The bail-out: through the prologue's middle the smoking plane and the
 * narrator out of its door are both in the picture. */
static void the_prologue_shows_the_plane_and_the_narrator_bailing_out(void **state)
{
    for (float t = beat_point(BEAT_PROLOGUE, MIDDLE_FROM); t <= beat_point(BEAT_PROLOGUE, MIDDLE_TO); t += 0.1f) {
        stage_narrator n = stage_narrator_at(t);
        camera_pose pose = camera_pose_at(t);
        mat4 plane = stage_plane_matrix_at(t);
        screen_point plane_at = on_screen(&pose, vec3_make(plane.m[12], plane.m[13], plane.m[14]));
        screen_point narrator_at = on_screen(&pose, narrator_middle(t));
        if (!n.shown || !seen_above_captions(plane_at) || !seen_above_captions(narrator_at))
            print_error("t %.2f: narrator %s at %.2f %.2f, plane at %.2f %.2f\n", t, n.shown ? "shown" : "hidden",
                        narrator_at.x, narrator_at.y, plane_at.x, plane_at.y);
        assert_true(n.shown && stage_engine_failed_at(t));
        assert_true(seen_above_captions(plane_at) && seen_above_captions(narrator_at));
    }
}

/* Alone in the wilderness: the middle of the beat is a wide shot, the
 * narrator far off in the picture. */
static void the_wilderness_is_a_wide_shot_of_the_narrator_alone(void **state)
{
    for (float t = beat_point(BEAT_WILDERNESS, MIDDLE_FROM); t <= beat_point(BEAT_WILDERNESS, MIDDLE_TO); t += 0.1f) {
        camera_pose pose = camera_pose_at(t);
        screen_point at = on_screen(&pose, narrator_middle(t));
        assert_true(seen_above_captions(at));
        assert_true(at.depth >= WIDE_SHOT_MIN_M);
    }
}

/* The wilderness says its goal: through the beat's middle the signpost's
 * board (CHALET ->) is in the picture above the captions, its letters
 * tall enough to read, beside the narrator and not behind them. */
static void the_wilderness_shows_the_signpost_to_the_chalet(void **state)
{
    vec3 board = vec3_make(STAGE_SIGNPOST_X,
                           stage_ground_height(STAGE_SIGNPOST_X, STAGE_SIGNPOST_Z) + STAGE_SIGNPOST_BOARD_ABOVE_M,
                           STAGE_SIGNPOST_Z);
    for (float t = beat_point(BEAT_WILDERNESS, MIDDLE_FROM); t <= beat_point(BEAT_WILDERNESS, MIDDLE_TO); t += 0.1f) {
        camera_pose pose = camera_pose_at(t);
        screen_point at = on_screen(&pose, board);
        screen_point top = on_screen(&pose, vec3_add(board, vec3_make(0, STAGE_SIGNPOST_TEXT_HEIGHT_M, 0)));
        screen_point narrator = on_screen(&pose, narrator_middle(t));
        float letter_rows = (top.y - at.y) * 0.5f * PICTURE_ROWS;
        if (!seen_above_captions(at) || letter_rows < LABEL_MIN_LETTER_ROWS || fabsf(at.x - narrator.x) < 0.15f)
            print_error("t %.2f: the board at %.2f %.2f (letters %.1f rows), the narrator at %.2f\n", t, at.x, at.y,
                        letter_rows, narrator.x);
        assert_true(seen_above_captions(at));
        assert_true(letter_rows >= LABEL_MIN_LETTER_ROWS);
        assert_true(fabsf(at.x - narrator.x) >= 0.15f);
    }
}

/* The journey: the trail they leave is in the picture with them (where
 * they walked in the last steps, on the snow). */
static void the_journey_shows_the_trail_behind_the_narrator(void **state)
{
    int fewest = 10;
    for (float t = beat_point(BEAT_JOURNEY, MIDDLE_FROM); t <= beat_point(BEAT_JOURNEY, MIDDLE_TO); t += 0.25f) {
        camera_pose pose = camera_pose_at(t);
        assert_true(seen_above_captions(on_screen(&pose, narrator_middle(t))));
        int prints = 0;
        for (int step = 1; step <= 10; step++) {
            vec3 was = narrator_middle(t - step * TRAIL_STEP_S);
            prints += seen_above_captions(on_screen(&pose, vec3_make(was.x, stage_floor_height(was.x, was.z), was.z)));
        }
        if (prints < TRAIL_MIN_PRINTS)
            print_error("t %.2f: %d of the last 10 steps in the picture\n", t, prints);
        assert_true(prints >= TRAIL_MIN_PRINTS);
        fewest = prints < fewest ? prints : fewest;
    }
    print_message("# journey: at least %d of the last 10 steps in the picture\n", fewest);
}

/* The memory beat's label (every character one cell of the font) reads: through the beat's middle it is whole in
 * the picture above the captions, its letters tall enough, and the
 * narrator's head and shoulders do not cover it. */
static void the_memory_label_reads_clear_of_the_narrator(void **state)
{
    const char *label = "UNINITIALIZED MEMORY";
    float width_m = (float)strlen(label) * FONT_CELL_W * STAGE_MEMORY_LABEL_HEIGHT_M / FONT_CELL_H;
    vec3 centre = vec3_make(STAGE_MEMORY_X,
                            stage_ground_height(STAGE_MEMORY_X, STAGE_MEMORY_Z) + STAGE_MEMORY_LABEL_ABOVE_M,
                            STAGE_MEMORY_Z);
    for (float t = beat_point(BEAT_MEMORY, MIDDLE_FROM); t <= beat_point(BEAT_MEMORY, MIDDLE_TO); t += 0.1f) {
        camera_pose pose = camera_pose_at(t);
        /* The label turns to face the camera. */
        vec3 facing = vec3_normalize(vec3_make(pose.eye.x - centre.x, 0, pose.eye.z - centre.z));
        vec3 along = vec3_make(facing.z * width_m * 0.5f, 0, -facing.x * width_m * 0.5f);
        float label_box[4] = {1, 1, -1, -1}, body_box[4] = {1, 1, -1, -1};   /* x0 y0 x1 y1 */
        for (int corner = 0; corner < 4; corner++) {
            vec3 p = vec3_add(centre, vec3_scale(along, corner & 1 ? 1 : -1));
            p.y += (corner & 2 ? 0.5f : -0.5f) * STAGE_MEMORY_LABEL_HEIGHT_M;
            screen_point s = on_screen(&pose, p);
            assert_true(seen_above_captions(s));
            label_box[0] = fminf(label_box[0], s.x), label_box[1] = fminf(label_box[1], s.y);
            label_box[2] = fmaxf(label_box[2], s.x), label_box[3] = fmaxf(label_box[3], s.y);
        }
        float letter_rows = (label_box[3] - label_box[1]) * 0.5f * PICTURE_ROWS;
        if (letter_rows < LABEL_MIN_LETTER_ROWS)
            print_error("t %.2f: the label's letters %.1f rows tall\n", t, letter_rows);
        assert_true(letter_rows >= LABEL_MIN_LETTER_ROWS);
        /* Head and shoulders: a box from the pelvis up, the figure's own
         * space (scene/figure.h). */
        stage_narrator n = stage_narrator_at(t);
        for (int corner = 0; corner < 8; corner++) {
            vec3 p = vec3_make(corner & 1 ? 0.35f : -0.35f, corner & 2 ? FIGURE_HEIGHT_M - FIGURE_LEG_M : 0.3f,
                               corner & 4 ? 0.25f : -0.25f);
            screen_point s = on_screen(&pose, mat4_transform_point(&n.placement, p));
            body_box[0] = fminf(body_box[0], s.x), body_box[1] = fminf(body_box[1], s.y);
            body_box[2] = fmaxf(body_box[2], s.x), body_box[3] = fmaxf(body_box[3], s.y);
        }
        bool covered = body_box[0] < label_box[2] && label_box[0] < body_box[2] && body_box[1] < label_box[3] &&
                       label_box[1] < body_box[3];
        if (covered)
            print_error("t %.2f: the narrator (%.2f..%.2f, %.2f..%.2f) covers the label (%.2f..%.2f, %.2f..%.2f)\n", t,
                        body_box[0], body_box[2], body_box[1], body_box[3], label_box[0], label_box[2], label_box[1],
                        label_box[3]);
        assert_false(covered);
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
        cmocka_unit_test(the_prologue_shows_the_plane_and_the_narrator_bailing_out),
        cmocka_unit_test(the_wilderness_is_a_wide_shot_of_the_narrator_alone),
        cmocka_unit_test(the_wilderness_shows_the_signpost_to_the_chalet),
        cmocka_unit_test(the_journey_shows_the_trail_behind_the_narrator),
        cmocka_unit_test(the_memory_label_reads_clear_of_the_narrator),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
