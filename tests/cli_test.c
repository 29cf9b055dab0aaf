/* The dev build's command line, as a user meets it: bad input gets exit
 * status 2 and a one-line message naming the problem, then the usage. */
#include "test_util.h"

static test_run run;

static void run_dev(const char *arguments)
{
    test_run_command(&run, "%s/missing-mesh-dev %s", test_build_dir(), arguments);
}

typedef struct bad_input {
    const char *arguments;
    const char *message_mentions;  /* the message must name this */
} bad_input;

static void malformed_arguments_exit_2_with_a_message(void **state)
{
    static const bad_input cases[] = {
        {"--size 0x0", "0x0"},
        {"--size abc", "abc"},
        {"--size 1280x", "1280x"},
        {"--size 1280x720x3", "1280x720x3"},
        {"--size -640x480", "-640x480"},
        {"--size 99999x99999", "99999x99999"},
        {"--start -1", "-1"},
        {"--start nan", "nan"},
        {"--start 1e9", "1e9"},
        {"--start 12abc", "12abc"},
        {"--start", "--start"},
        {"--still 3", "--out"},
        {"--out /tmp/x.png", "--out"},
        {"--still 3 --out picture.jpg", "picture.jpg"},
        {"--still", "--still"},
        {"--frobnicate", "--frobnicate"},
        {"stray", "stray"},
        {"--timeline --help", "combined"},
        {"--capture film.avi", "film.avi"},
        {"--capture f.mp4 --fps 0", "0"},
        {"--capture f.mp4 --fps 30.5", "30.5"},
        {"--from 3", "--capture"},
        {"--capture f.mp4 --from 20 --to 10", "--to"},
        {"--contact-sheet sheet.jpg", "sheet.jpg"},
        {"--object", "--object"},
        {"--object no-such-thing", "no-such-thing"},
        {"--object list --timeline", "combined"},
        {"--wav song.mp3", "song.mp3"},
        {"--lang de", "de"},
        {"--wav a.wav --fps 30", "--fps"},
        {"--wav a.wav --capture b.mp4", "combined"},
        /* Plain decimal numbers only: no hex, sign, exponent, blank or
         * bare point. */
        {"--still 0x10 --out a.png", "0x10"},
        {"--start -0", "-0"},
        {"--start +5", "+5"},
        {"--start 1e1", "1e1"},
        {"--start .5", ".5"},
        {"--start 5.", "5."},
        {"--start ' 5'", " 5"},
        {"--start inf", "inf"},
        {"--capture f.mp4 --fps +30", "+30"},
        {"--capture f.mp4 --fps 0x1e", "0x1e"},
        {"--capture f.mp4 --fps ' 30'", " 30"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        run_dev(cases[i].arguments);
        if (run.status != 2 || !strstr(run.err, cases[i].message_mentions))
            print_error("arguments '%s': status %d, stderr: %s\n", cases[i].arguments, run.status, run.err);
        assert_int_equal(run.status, 2);
        /* First line: the problem, naming what was wrong. */
        const char *newline = strchr(run.err, '\n');
        assert_non_null(newline);
        char first_line[512] = {0};
        memcpy(first_line, run.err, (size_t)(newline - run.err) < sizeof first_line - 1
                                        ? (size_t)(newline - run.err) : sizeof first_line - 1);
        assert_non_null(strstr(first_line, cases[i].message_mentions));
        assert_int_equal(strncmp(first_line, "missing-mesh-dev: ", 18), 0);
        assert_non_null(strstr(run.err, "usage:"));
        assert_int_equal(run.out[0], 0);
    }
}

static void help_prints_usage_and_succeeds(void **state)
{
    run_dev("--help");
    assert_int_equal(run.status, 0);
    assert_non_null(strstr(run.out, "usage:"));
    assert_non_null(strstr(run.out, "--still"));
    assert_int_equal(run.err[0], 0);
}

static void object_list_names_objects_that_render(void **state)
{
    run_dev("--object list");
    assert_int_equal(run.status, 0);
    assert_true(test_count_lines(run.out) >= 2);
    /* Every listed name is accepted back by --object. */
    static char names[TEST_OUTPUT_BYTES];
    strcpy(names, run.out);
    for (char *name = strtok(names, "\n"); name; name = strtok(0, "\n")) {
        static char arguments[512];
        snprintf(arguments, sizeof arguments, "--object %s --still 1 --size 64x36 --out /tmp/mm-object-%d.png", name,
                 (int)getpid());
        run_dev(arguments);
        assert_int_equal(run.status, 0);
    }
    static char path[128];
    snprintf(path, sizeof path, "/tmp/mm-object-%d.png", (int)getpid());
    remove(path);
}

static void wav_writes_the_requested_span_of_the_soundtrack(void **state)
{
    static char path[256], arguments[512];
    snprintf(path, sizeof path, "/tmp/mm-wav-%d.wav", (int)getpid());
    snprintf(arguments, sizeof arguments, "--wav %s --from 50 --to 52.5", path);
    run_dev(arguments);
    assert_int_equal(run.status, 0);
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long bytes = ftell(f);
    fclose(f);
    remove(path);
    /* 2.5 s of 16-bit stereo at 44.1 kHz after a 44-byte header. */
    assert_int_equal(bytes, 44 + (long)(2.5 * 44100) * 4);
}

static void plain_decimal_seconds_are_accepted(void **state)
{
    static char path[256], arguments[512];
    snprintf(path, sizeof path, "/tmp/mm-wav-%d.wav", (int)getpid());
    snprintf(arguments, sizeof arguments, "--wav %s --from 007 --to 7.25", path);
    run_dev(arguments);
    remove(path);
    assert_int_equal(run.status, 0);
}

static void every_error_line_carries_the_dev_prefix(void **state)
{
    /* Failures past the command line, from the still and WAV writers. */
    static const char *const failing[] = {
        "--still 1 --size 64x36 --out /nonexistent-dir/frame.png",
        "--wav /nonexistent-dir/song.wav --from 1 --to 2",
    };
    for (size_t i = 0; i < sizeof failing / sizeof failing[0]; i++) {
        run_dev(failing[i]);
        if (run.status == 0 || strncmp(run.err, "missing-mesh-dev: ", 18) != 0)
            print_error("'%s': status %d, stderr: %s\n", failing[i], run.status, run.err);
        assert_true(run.status != 0);
        assert_int_equal(test_count_lines(run.err), 1);
        assert_int_equal(strncmp(run.err, "missing-mesh-dev: ", 18), 0);
    }
}

static void timeline_lists_beats_with_increasing_times(void **state)
{
    run_dev("--timeline");
    assert_int_equal(run.status, 0);
    static const char *const ids[] = {"prologue", "flight", "wilderness", "journey", "missing-mesh",
                                      "memory", "fall", "segfault", "crash", "credits", "end"};
    const char *line = run.out;
    double previous = -1;
    for (size_t i = 0; i < sizeof ids / sizeof ids[0]; i++) {
        double seconds = 0;
        char id[64] = {0};
        assert_int_equal(sscanf(line, "%lf %63s", &seconds, id), 2);
        assert_string_equal(id, ids[i]);
        assert_true(seconds > previous);
        previous = seconds;
        /* Every line has a title after the id. */
        const char *end = strchr(line, '\n');
        assert_non_null(end);
        assert_true(end - line > (long)(strlen(id) + 6));
        line = end + 1;
    }
    assert_int_equal(*line, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(malformed_arguments_exit_2_with_a_message),
        cmocka_unit_test(help_prints_usage_and_succeeds),
        cmocka_unit_test(timeline_lists_beats_with_increasing_times),
        cmocka_unit_test(object_list_names_objects_that_render),
        cmocka_unit_test(wav_writes_the_requested_span_of_the_soundtrack),
        cmocka_unit_test(plain_decimal_seconds_are_accepted),
        cmocka_unit_test(every_error_line_carries_the_dev_prefix),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
