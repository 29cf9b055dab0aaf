/* Tests of the song reader and of song2c: the format's cells and
   arrangement rules on a small song written for the purpose
   (testdata/tiny.song), the film's score against the story's grid, value
   quantisation against the runtime's decoding, every kind of malformed
   input with its file and line, and the program's output (valid C that
   the compiler accepts, nothing left behind on failure). Run from the
   repository root, as `make test` does. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "song2c.h"
#include "story/story.h"

#define TESTDATA "tools/song2c/testdata"
#define TINY TESTDATA "/tiny.song"
#define SCORE "assets/music/missing_mesh.song"
#define PATH_MAX_LENGTH 1024
#define MESSAGES_MAX 4096

static song2c_song parsed; /* large: static, not on the stack */

/* ------------------------------------------------------------ helpers */

static void load_or_fail(const char *path)
{
    char error[SONG2C_ERROR_MAX];
    if (!song2c_load_file(path, &parsed, error))
        fail_msg("%s", error);
}

static bool exists(const char *path)
{
    return access(path, F_OK) == 0;
}

static char *make_temporary_folder(void)
{
    static char folder[64];
    strcpy(folder, "/tmp/song2c_test_XXXXXX");
    assert_non_null(mkdtemp(folder));
    return folder;
}

static void remove_folder(const char *folder)
{
    char command[PATH_MAX_LENGTH];
    snprintf(command, sizeof command, "rm -rf '%s'", folder);
    assert_int_equal(system(command), 0);
}

static int find_pattern(const char *name)
{
    for (int i = 0; i < parsed.pattern_count; i++)
        if (!strcmp(parsed.patterns[i].name, name))
            return i;
    fail_msg("no pattern '%s'", name);
    return -1;
}

static int find_instrument(const char *name)
{
    for (int i = 0; i < parsed.instrument_count; i++)
        if (!strcmp(parsed.instruments[i].name, name))
            return i;
    fail_msg("no instrument '%s'", name);
    return -1;
}

static float param(const char *instrument, int id, int kind)
{
    return song_param_value(kind, parsed.instruments[find_instrument(instrument)].bytes[id]);
}

/* The frequency a note cell plays. */
static double cell_hz(uint8_t cell)
{
    assert_true(cell >= SONG_CELL_NOTE);
    return synth_note_hz((float)(cell - SONG_CELL_NOTE));
}

static int run_tool(const char *output, const char *input, char *messages, size_t size)
{
    char *argv[4] = {"song2c", "-o", (char *)output, (char *)input};
    FILE *err = fmemopen(messages, size, "w");
    assert_non_null(err);
    int status = song2c_tool_run(input ? 4 : 1, argv, err);
    fclose(err);
    return status;
}

/* ------------------------------------------------------------ the format */

static void song2c_reads_notes_offs_holds_and_velocities(void **state)
{
    load_or_fail(TINY);
    const song2c_pattern *chords = &parsed.patterns[find_pattern("chords")];
    assert_int_equal(chords->lanes, 2);
    assert_int_equal(chords->steps, 16); /* two bars of eighths; "|" is not a step */
    assert_int_equal(chords->step_ticks * 8, SONG_TICKS_PER_BAR);
    assert_true(fabs(cell_hz(chords->notes[0][0]) - 440.0) < 0.01);  /* */
    assert_true(fabs(cell_hz(chords->notes[0][4]) - 554.37) < 0.01); /* C#5 */
    assert_true(fabs(cell_hz(chords->notes[0][8]) - 277.18) < 0.01); /* Db4 */
    assert_true(fabs(cell_hz(chords->notes[1][0]) - 261.63) < 0.01); /* C-4 */
    assert_int_equal(chords->notes[0][1], SONG_CELL_EMPTY);
    assert_int_equal(chords->notes[0][7], SONG_CELL_OFF);           /* === */
    assert_int_equal(chords->notes[1][6], SONG_CELL_OFF);           /* off */
    assert_int_equal(chords->velocities[0][0], SONG_VELOCITY_FULL); /* no :V is full */
    assert_int_equal(chords->velocities[1][2], 5);                  /* E-4:5 */

    /* x plays the instrument's own note, C-2. */
    const song2c_pattern *beat = &parsed.patterns[find_pattern("beat")];
    for (int step = 0; step < 4; step++)
        assert_true(fabs(cell_hz(beat->notes[0][step]) - 65.41) < 0.01);
    assert_int_equal(beat->velocities[0][3], 3);
}

static void song2c_arranges_loops_continuations_and_silence(void **state)
{
    load_or_fail(TINY);
    int beat = find_pattern("beat"), chords = find_pattern("chords"), bright = find_pattern("bright");
    /* 0-2: the two-bar chords start over every two bars of the row. */
    for (int bar = 0; bar <= 2; bar++) {
        assert_int_equal(parsed.arrangement[bar][0], beat + 1);
        assert_int_equal(parsed.arrangement[bar][1], chords + 1);
        assert_int_equal(parsed.arrangement_bar[bar][1], bar % 2);
    }
    /* 3: "-" goes on where the pattern was, not from its start. */
    assert_int_equal(parsed.arrangement[3][1], chords + 1);
    assert_int_equal(parsed.arrangement_bar[3][1], 1);
    /* 4: "." is nothing; 5: no row at all is nothing too. */
    assert_int_equal(parsed.arrangement[4][0], 0);
    assert_int_equal(parsed.arrangement[4][1], bright + 1);
    assert_int_equal(parsed.arrangement[5][0], 0);
    assert_int_equal(parsed.arrangement[5][1], 0);
    assert_true(parsed.bar_flags[4] & SONG_BAR_CUT);
    assert_false(parsed.bar_flags[3] & SONG_BAR_CUT);
    assert_int_equal(parsed.sidechain_track, 0);
}

static void song2c_reads_settings_in_their_units(void **state)
{
    load_or_fail(TINY);
    /* 120 BPM in 4/4: two seconds a bar. */
    assert_int_equal(parsed.frames_per_bar, 2 * SYNTH_SAMPLE_RATE);
    assert_int_equal(parsed.delay_frames, parsed.frames_per_bar / 8);
    assert_true(fabs(song_param_value(SONG_KIND_LEVEL, parsed.delay_feedback) - 0.5) < 0.003);
    assert_true(fabs(song_param_value(SONG_KIND_TIME, parsed.reverb_time) / 1.5 - 1) < 0.025);
    assert_true(fabs(song_param_value(SONG_KIND_GAIN, parsed.master_gain) - 0.8) < 0.02);
    assert_true(fabs(song_param_value(SONG_KIND_TIME, parsed.sidechain_time) / 0.2 - 1) < 0.025);
}

static void song2c_instruments_start_from_defaults_or_a_copy(void **state)
{
    load_or_fail(TINY);
    assert_int_equal(param("organ", SONG_PARAM_OSC1, SONG_KIND_WAVE), SYNTH_WAVE_PULSE);
    assert_int_equal(param("organ", SONG_PARAM_FILTER, SONG_KIND_FILTER), SYNTH_FILTER_LOWPASS);
    assert_true(fabs(param("organ", SONG_PARAM_CUTOFF, SONG_KIND_CUTOFF) / 1000 - 1) < 0.015);
    assert_true(fabs(param("organ", SONG_PARAM_PAN, SONG_KIND_PAN) + 0.5) < 0.005);
    assert_true(param("organ", SONG_PARAM_OSC2_SEMITONES, SONG_KIND_SEMITONES) == -12);
    assert_true(param("organ", SONG_PARAM_OSC2_CENTS, SONG_KIND_CENTS) == 5);
    /* "from" copies everything, then overrides. */
    assert_true(fabs(param("organ_bright", SONG_PARAM_CUTOFF, SONG_KIND_CUTOFF) / 4000 - 1) < 0.015);
    assert_true(fabs(param("organ_bright", SONG_PARAM_PAN, SONG_KIND_PAN) + 0.5) < 0.005);
    assert_true(fabs(param("organ_bright", SONG_PARAM_REVERB, SONG_KIND_LEVEL) - 0.4) < 0.003);
    /* What is never set keeps the documented default (README.md). */
    assert_int_equal(param("thump", SONG_PARAM_OSC2, SONG_KIND_WAVE), SYNTH_WAVE_OFF);
    assert_true(param("thump", SONG_PARAM_DECIMATE, SONG_KIND_HOLD) == 1);
    assert_true(param("thump", SONG_PARAM_CRUSH, SONG_KIND_BITS) == 0);
}

static void song2c_quantises_every_kind_close_to_the_value(void **state)
{
    /* Times from 10 ms and frequencies within half their byte steps (4.4 %
       for times, 2.9 % for quarter tones), linear kinds within half a step,
       and out-of-range values refused. */
    static const struct {
        int kind;
        double low, high, relative, absolute;
    } kinds[] = {
        {SONG_KIND_TIME, 0.01, 30, 0.025, 0},     {SONG_KIND_CUTOFF, 20, 20000, 0.015, 0},
        {SONG_KIND_RATE, 0.06, 60, 0.015, 0},     {SONG_KIND_LEVEL, 0, 1, 0, 0.5 / 255},
        {SONG_KIND_PAN, -1, 1, 0, 0.5 / 127},     {SONG_KIND_OCTAVES, -7.9, 7.9, 0, 0.5 / 16},
        {SONG_KIND_SLIDE, -60, 60, 0, 0.25},      {SONG_KIND_GAIN, 0, 7.9, 0, 0.5 / 32},
        {SONG_KIND_SEMITONES, -100, 100, 0, 0.5}, {SONG_KIND_DEPTH_CENTS, 0, 250, 0, 0.5},
    };
    for (size_t k = 0; k < sizeof kinds / sizeof *kinds; k++) {
        for (int i = 0; i <= 1000; i++) {
            double value = kinds[k].low + (kinds[k].high - kinds[k].low) * i / 1000;
            if (kinds[k].relative > 0)
                value = kinds[k].low * pow(kinds[k].high / kinds[k].low, i / 1000.0);
            uint8_t byte;
            assert_true(song2c_encode(kinds[k].kind, value, &byte));
            double decoded = song_param_value(kinds[k].kind, byte);
            double error = kinds[k].relative > 0 ? fabs(decoded / value - 1) : fabs(decoded - value);
            double allowed = kinds[k].relative > 0 ? kinds[k].relative : kinds[k].absolute + 1e-9;
            if (error > allowed)
                fail_msg("kind %d: %g is stored as %g", kinds[k].kind, value, decoded);
        }
    }
    uint8_t byte;
    /* Below 10 ms times get finer still in absolute terms: within 0.25 ms. */
    for (double seconds = 0; seconds < 0.01; seconds += 0.0001) {
        assert_true(song2c_encode(SONG_KIND_TIME, seconds, &byte));
        assert_true(fabs(song_param_value(SONG_KIND_TIME, byte) - seconds) < 0.00025);
    }
    assert_true(song2c_encode(SONG_KIND_TIME, 0, &byte) && song_param_value(SONG_KIND_TIME, byte) == 0);
    assert_false(song2c_encode(SONG_KIND_LEVEL, 1.5, &byte));
    assert_false(song2c_encode(SONG_KIND_CUTOFF, 40000, &byte));
    assert_false(song2c_encode(SONG_KIND_BITS, 17, &byte));
    assert_false(song2c_encode(SONG_KIND_HOLD, 0, &byte));
}

/* ------------------------------------------------------------ the film's score */

static void the_score_follows_the_story_grid(void **state)
{
    load_or_fail(SCORE);
    assert_int_equal(parsed.tempo, STORY_BPM);
    assert_int_equal(parsed.bar_count, STORY_END_BAR);
    double bar_seconds = (double)parsed.frames_per_bar / SYNTH_SAMPLE_RATE;
    assert_true(fabs(bar_seconds - STORY_SECONDS_PER_BAR) < 1e-6);
    /* The hard stops are where the story cuts: the reveal and the segfault. */
    assert_true(parsed.bar_flags[story_beats[BEAT_MISSING_MESH].start_bar] & SONG_BAR_CUT);
    assert_true(parsed.bar_flags[story_beats[BEAT_SEGFAULT].start_bar] & SONG_BAR_CUT);
    bool has_kick_track = false;
    for (int track = 0; track < parsed.track_count; track++)
        has_kick_track |= !strcmp(parsed.track_names[track], "kick");
    assert_true(has_kick_track);
}

/* ------------------------------------------------------------ malformed input */

typedef struct malformed_case {
    const char *file;
    int line;
    const char *says;
} malformed_case;

static void song2c_rejects_malformed_songs_with_file_and_line(void **state)
{
    static const malformed_case cases[] = {
        {"unknown_statement.song", 2, "unknown statement 'tempoo'"},
        {"bad_note.song", 8, "'H-4' is not a cell"},
        {"lanes_differ.song", 9, "lane 2 has 3 steps but lane 1 has 4"},
        {"not_whole_bars.song", 8, "12 steps of 1/16, not a whole number of bars"},
        {"bar_line_inside.song", 8, "bar line after step 3 is inside a bar"},
        {"unknown_parameter.song", 8, "unknown instrument parameter 'cutof'"},
        {"out_of_range.song", 8, "cutoff 30000 is outside"},
        {"undefined_pattern.song", 12, "pattern 'nope' is not defined"},
        {"wrong_entry_count.song", 11, "1 entries for 2 tracks"},
        {"rows_out_of_order.song", 12, "bars 2 start before the previous row ends (bar 3)"},
        {"continue_nothing.song", 11, "'-' on track b continues nothing"},
        {"missing_end.song", 9, "file ends inside pattern 'p' (line 7)"},
        {"x_without_note.song", 8, "instrument 'plain' sets no 'note'"},
        {"bad_step.song", 7, "step '1/7' is not 1/N"},
        {"duplicate_instrument.song", 7, "instrument 'i' is already defined on line 4"},
        {"parameter_twice.song", 10, "attack is set twice (first on line 8)"},
        {"bad_velocity.song", 8, "velocity in 'C-4:0'"},
        {"bar_out_of_range.song", 11, "bars 0-4 are not within 0..3"},
        {"no_tempo.song", 5, "no 'tempo'"},
        {"bad_wave.song", 8, "osc1 'sawtooth' is not a wave"},
        {"too_many_lanes.song", 12, "more than 4 lanes"},
        {"undefined_instrument.song", 7, "instrument 'flute' is not defined"},
        {"sidechain_unknown_track.song", 7, "sidechain track 'drums' is not one of the tracks"},
        {"delay_too_long.song", 4, "the delay is 529200 frames"},
        {"section_out_of_order.song", 6, "section 'chorus' at bar 1 does not come after section 'verse' at bar 2"},
        {"section_bar_out_of_range.song", 4, "section bar '4' is not a bar within 0..3"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        char path[PATH_MAX_LENGTH], prefix[PATH_MAX_LENGTH + 16], error[SONG2C_ERROR_MAX];
        snprintf(path, sizeof path, TESTDATA "/malformed/%s", cases[i].file);
        assert_true(exists(path));
        snprintf(prefix, sizeof prefix, "%s:%d: ", path, cases[i].line);
        bool accepted = song2c_load_file(path, &parsed, error);
        if (accepted || strncmp(error, prefix, strlen(prefix)) != 0 || !strstr(error, cases[i].says))
            fail_msg("%s: %s; want '%s...%s'", cases[i].file, accepted ? "accepted" : error, prefix,
                     cases[i].says);
    }
}

/* ------------------------------------------------------------ the program */

static void song2c_writes_a_header_the_compiler_accepts(void **state)
{
    char *folder = make_temporary_folder();
    char output[PATH_MAX_LENGTH], source[PATH_MAX_LENGTH], command[4 * PATH_MAX_LENGTH];
    char messages[MESSAGES_MAX];
    snprintf(output, sizeof output, "%s/song_data.h", folder);
    assert_int_equal(run_tool(output, TINY, messages, sizeof messages), 0);
    assert_true(exists(output));

    /* The header defines the song's initializer and its size; a file that
       uses them must compile cleanly in both builds. */
    snprintf(source, sizeof source, "%s/use.c", folder);
    FILE *file = fopen(source, "w");
    assert_non_null(file);
    fprintf(file, "#include \"song_data.h\"\nconst song song_tiny = SONG_TINY_INIT;\n"
                  "unsigned long song_tiny_bytes(void) { return SONG_TINY_BYTES; }\n");
    fclose(file);
    for (int dev = 0; dev <= 1; dev++) {
        snprintf(command, sizeof command,
                 "cc -std=c11 -Wall -Wextra -Werror -DMM_DEV=%d -Isrc -I'%s' -c -o /dev/null '%s'", dev,
                 folder, source);
        if (system(command) != 0)
            fail_msg("the generated header does not compile (MM_DEV=%d)", dev);
    }
    remove_folder(folder);
}

static void song2c_leaves_no_output_when_the_song_is_bad(void **state)
{
    char *folder = make_temporary_folder();
    char output[PATH_MAX_LENGTH], temporary[PATH_MAX_LENGTH + 8], messages[MESSAGES_MAX];
    snprintf(output, sizeof output, "%s/song_data.h", folder);
    snprintf(temporary, sizeof temporary, "%s.part", output);

    /* A stale header from an earlier good song goes too. */
    assert_int_equal(run_tool(output, TINY, messages, sizeof messages), 0);
    assert_int_equal(run_tool(output, TESTDATA "/malformed/bad_note.song", messages, sizeof messages), 1);
    assert_false(exists(output));
    assert_false(exists(temporary));
    assert_non_null(strstr(messages, TESTDATA "/malformed/bad_note.song:8: "));

    assert_int_equal(run_tool(output, TESTDATA "/no_such_file.song", messages, sizeof messages), 1);
    assert_false(exists(output));
    assert_non_null(strstr(messages, "no_such_file.song: cannot open"));

    assert_int_equal(run_tool(output, NULL, messages, sizeof messages), 2);
    assert_non_null(strstr(messages, "usage"));
    remove_folder(folder);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(song2c_reads_notes_offs_holds_and_velocities),
        cmocka_unit_test(song2c_arranges_loops_continuations_and_silence),
        cmocka_unit_test(song2c_reads_settings_in_their_units),
        cmocka_unit_test(song2c_instruments_start_from_defaults_or_a_copy),
        cmocka_unit_test(song2c_quantises_every_kind_close_to_the_value),
        cmocka_unit_test(the_score_follows_the_story_grid),
        cmocka_unit_test(song2c_rejects_malformed_songs_with_file_and_line),
        cmocka_unit_test(song2c_writes_a_header_the_compiler_accepts),
        cmocka_unit_test(song2c_leaves_no_output_when_the_song_is_bad),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
