/* The story and the score agree on where the film turns: the story table's
 * beats (story.h) start on the score's own section marks
 * (assets/music/missing_mesh.song, read with song2c's parser), the score's
 * hard stops fall on beat starts, and the camera cuts on every beat start
 * where the picture is a view of the world, and on the frames either side
 * of it the camera really jumps. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "camera/camera.h"
#include "song2c.h"
#include "story/story.h"

#define SCORE "assets/music/missing_mesh.song"
#define FRAME_S (1.0f / 60)
/* The camera may glide up to this far in two frames; a cut moves further. */
#define CAMERA_GLIDE_M 0.3f

static song2c_song score;

static int load_score(void **state)
{
    char error[SONG2C_ERROR_MAX];
    if (!song2c_load_file(SCORE, &score, error)) {
        fprintf(stderr, "# %s\n", error);
        return -1;
    }
    return 0;
}

/* The beat's id as the score spells a name. */
static int score_section(const char *beat_id)
{
    for (int i = 0; i < score.section_count; i++)
        if (!strcmp(score.section_names[i], beat_id))
            return i;
    return -1;
}

static bool shows_the_world(int beat)
{
    return story_beats[beat].setting != STORY_SCREEN && story_beats[beat].setting != STORY_CREDITS;
}

static void every_beat_starts_on_its_section_of_the_score(void **state)
{
    if (score.section_count != BEAT_COUNT)
        fail_msg("the score has %d sections and the story %d beats: music and picture tell different stories",
                 score.section_count, BEAT_COUNT);
    for (int beat = 0; beat < BEAT_COUNT; beat++) {
        const char *id = story_beats[beat].id;
        int section = score_section(id);
        if (section < 0)
            fail_msg("beat '%s' has no section in the score: its music is not written for it", id);
        if (section != beat)
            fail_msg("beat '%s' is beat %d of the story but section %d of the score", id, beat, section);
        if (score.section_bars[section] != story_beats[beat].start_bar)
            fail_msg("beat '%s' starts at bar %d but its music at bar %d: the picture turns %s the music", id,
                     story_beats[beat].start_bar, score.section_bars[section],
                     story_beats[beat].start_bar > score.section_bars[section] ? "after" : "before");
    }
    if (score.bar_count != STORY_END_BAR)
        fail_msg("the film ends at bar %d but the song at bar %d", STORY_END_BAR, score.bar_count);
}

static void the_scores_hard_stops_fall_on_beat_starts(void **state)
{
    for (int bar = 0; bar < score.bar_count; bar++) {
        if (!(score.bar_flags[bar] & SONG_BAR_CUT))
            continue;
        int beat = 0;
        while (beat < BEAT_COUNT && story_beats[beat].start_bar != bar)
            beat++;
        if (beat == BEAT_COUNT)
            fail_msg("the music stops dead at bar %d, in the middle of beat '%s'", bar,
                     story_beats[story_beat_at(STORY_BAR_SECONDS((float)bar))].id);
    }
}

static int camera_cut_at(float bar)
{
    for (int k = 0; k < story_camera_key_count; k++)
        if ((story_camera_keys[k].cut & STORY_CUT) && story_camera_keys[k].bar == bar)
            return k;
    return -1;
}

static void the_camera_cuts_on_every_beat_start_it_films(void **state)
{
    for (int beat = 0; beat < BEAT_COUNT; beat++) {
        if (!shows_the_world(beat))
            continue;
        if (camera_cut_at((float)story_beats[beat].start_bar) < 0)
            fail_msg("beat '%s' starts at bar %d but the camera does not cut there: the shot before it glides "
                     "on into it",
                     story_beats[beat].id, story_beats[beat].start_bar);
    }
}

static void the_camera_jumps_between_the_frames_either_side_of_a_beat_start(void **state)
{
    for (int beat = 1; beat < BEAT_COUNT; beat++) {
        if (!shows_the_world(beat))
            continue;
        float start = story_beat_start_seconds(beat);
        camera_pose before = camera_pose_at(start - FRAME_S), after = camera_pose_at(start + FRAME_S);
        float moved = vec3_length(vec3_sub(after.eye, before.eye)) + vec3_length(vec3_sub(after.target, before.target));
        if (before.shot == after.shot)
            fail_msg("the frames either side of beat '%s' (%.3f s) are one shot: the camera does not cut",
                     story_beats[beat].id, start);
        if (moved < CAMERA_GLIDE_M)
            fail_msg("at the start of beat '%s' (%.3f s) the camera moves only %.2f m: the cut would not show",
                     story_beats[beat].id, start, moved);
        /* And the cut is not a frame early: the frame before is still the
         * previous beat's shot, the one it had a frame earlier. */
        camera_pose earlier = camera_pose_at(start - 2 * FRAME_S);
        if (earlier.shot != before.shot)
            fail_msg("the camera cuts a frame before beat '%s' starts", story_beats[beat].id);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_beat_starts_on_its_section_of_the_score),
        cmocka_unit_test(the_scores_hard_stops_fall_on_beat_starts),
        cmocka_unit_test(the_camera_cuts_on_every_beat_start_it_films),
        cmocka_unit_test(the_camera_jumps_between_the_frames_either_side_of_a_beat_start),
    };
    return cmocka_run_group_tests(tests, load_score, 0);
}
