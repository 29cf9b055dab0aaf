/* Capture as a party organiser and a developer meet it: a frame-exact video
 * with its sound, the same every time, never half-written, and a clear
 * error when ffmpeg is missing. Spans are short and small to keep CI fast;
 * the lossless .mkv path lets frames be compared exactly with --still. */
#include "test_util.h"

#include <sys/stat.h>

#define WIDTH 320
#define HEIGHT 180
#define FPS 30
#define FROM_S 40.0
#define TO_S 42.0

static test_run run;

static const char *scratch_path(const char *name)
{
    static char paths[8][512];
    static int next;
    char *path = paths[next++ % 8];
    snprintf(path, 512, "%s/%s", test_scratch_dir(), name);
    return path;
}

static int capture(const char *path, const char *extra)
{
    test_run_command(&run, "env -u DISPLAY %s/missing-mesh-dev --capture %s --size %dx%d --fps %d --from %g --to %g %s",
                     test_build_dir(), path, WIDTH, HEIGHT, FPS, FROM_S, TO_S, extra);
    if (run.status != 0)
        print_error("capture status %d: %s\n", run.status, run.err);
    return run.status;
}

static long long probe_number(const char *path, const char *args)
{
    static test_run probe;
    test_run_command(&probe, "ffprobe -v error %s -of default=noprint_wrappers=1:nokey=1 %s", args, path);
    return atoll(probe.out);
}

static void capture_has_every_frame_and_matching_sound(void **state)
{
    const char *path = scratch_path("span.mkv");
    assert_int_equal(capture(path, ""), 0);
    long long frames = probe_number(path, "-count_frames -select_streams v:0 -show_entries stream=nb_read_frames");
    assert_int_equal(frames, (long long)(FPS * (TO_S - FROM_S)));
    /* Decode the sound and count its sample frames (8 bytes: stereo f32). */
    static test_run audio;
    test_run_command(&audio, "ffmpeg -v error -i %s -map 0:a -f f32le -ac 2 -ar 44100 - | wc -c", path);
    long long audio_frames = atoll(audio.out) / 8;
    long long expected = (long long)(44100 * (TO_S - FROM_S));
    assert_true(llabs(audio_frames - expected) <= 44100 / FPS);
    /* The progress line reached the end. */
    assert_non_null(strstr(run.err, "frame 60/60"));
    remove(path);
}

static void captured_frames_equal_stills_at_their_times(void **state)
{
    const char *path = scratch_path("exact.mkv");
    assert_int_equal(capture(path, ""), 0);
    const int checked[] = {0, 17, 59};
    for (size_t i = 0; i < sizeof checked / sizeof checked[0]; i++) {
        int k = checked[i];
        const char *decoded = scratch_path("decoded.png"), *still = scratch_path("still.png");
        test_run_command(&run, "ffmpeg -v error -y -i %s -vf 'select=eq(n\\,%d)' -frames:v 1 -pix_fmt rgba %s", path,
                         k, decoded);
        assert_int_equal(run.status, 0);
        test_run_command(&run, "%s/missing-mesh-dev --still %.9f --size %dx%d --out %s", test_build_dir(),
                         FROM_S + (double)k / FPS, WIDTH, HEIGHT, still);
        assert_int_equal(run.status, 0);
        test_image a, b;
        test_load_png_pair(decoded, still, &a, &b);
        size_t differing = 0;
        for (size_t p = 0; p < (size_t)WIDTH * HEIGHT * 4; p++)
            differing += a.rgba[p] != b.rgba[p];
        if (differing)
            print_error("frame %d: %zu bytes differ from the still\n", k, differing);
        assert_int_equal(differing, 0);
        stbi_image_free(a.rgba);
        stbi_image_free(b.rgba);
        remove(decoded);
        remove(still);
    }
    remove(path);
}

static void two_captures_of_a_span_decode_identically(void **state)
{
    const char *first = scratch_path("first.mkv"), *second = scratch_path("second.mkv");
    assert_int_equal(capture(first, ""), 0);
    assert_int_equal(capture(second, ""), 0);
    static test_run a, b;
    test_run_command(&a, "ffmpeg -v error -i %s -map 0 -f framemd5 -", first);
    test_run_command(&b, "ffmpeg -v error -i %s -map 0 -f framemd5 -", second);
    assert_true(test_count_lines(a.out) > FPS);
    assert_string_equal(a.out, b.out);
    remove(first);
    remove(second);
}

static void h264_capture_is_yuv420p_with_aac(void **state)
{
    const char *path = scratch_path("party.mp4");
    assert_int_equal(capture(path, ""), 0);
    static test_run probe;
    test_run_command(&probe, "ffprobe -v error -show_entries stream=codec_name,pix_fmt -of csv=p=0 %s", path);
    assert_non_null(strstr(probe.out, "h264,yuv420p"));
    assert_non_null(strstr(probe.out, "aac"));
    remove(path);
}

static void interrupted_capture_leaves_nothing_behind(void **state)
{
    const char *signals[] = {"TERM", "INT"};
    for (int i = 0; i < 2; i++) {
        const char *path = scratch_path("interrupted.mkv");
        /* A long, large capture, stopped after a moment. The bracket in
         * the pgrep pattern keeps it from matching its own shell. */
        test_run_command(&run,
                         "%s/missing-mesh-dev --capture %s --size 640x360 --fps 60 --from 0 --to 60 & p=$!; "
                         "sleep 2; kill -%s $p; wait $p",
                         test_build_dir(), path, signals[i]);
        assert_true(run.status != 0);
        assert_int_equal(access(path, F_OK), -1);
        static test_run leftovers;
        test_run_command(&leftovers, "ls -A %s | grep interrupted; pgrep -af '[i]nterrupted.mkv'", test_scratch_dir());
        if (leftovers.out[0])
            print_error("left behind after SIG%s: %s\n", signals[i], leftovers.out);
        assert_int_equal(leftovers.out[0], 0);
    }
}

static void missing_ffmpeg_is_a_clear_error(void **state)
{
    const char *path = scratch_path("never.mp4");
    /* A PATH with only the basic tools and no ffmpeg. */
    test_run_command(&run, "mkdir -p %s/bin && PATH=%s/bin %s/missing-mesh-dev --capture %s --size 64x36 --to 1",
                     test_scratch_dir(), test_scratch_dir(), test_build_dir(), path);
    assert_true(run.status != 0);
    assert_non_null(strstr(run.err, "ffmpeg"));
    assert_non_null(strstr(run.err, "apt-get install ffmpeg"));
    assert_int_equal(test_count_lines(run.err), 1);
    assert_int_equal(access(path, F_OK), -1);
    rmdir(scratch_path("bin"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(capture_has_every_frame_and_matching_sound),
        cmocka_unit_test(captured_frames_equal_stills_at_their_times),
        cmocka_unit_test(two_captures_of_a_span_decode_identically),
        cmocka_unit_test(h264_capture_is_yuv420p_with_aac),
        cmocka_unit_test(interrupted_capture_leaves_nothing_behind),
        cmocka_unit_test(missing_ffmpeg_is_a_clear_error),
    };
    int failed = cmocka_run_group_tests(tests, 0, 0);
    rmdir(test_scratch_dir());
    return failed;
}
