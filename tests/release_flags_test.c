/* The release's optimisations show the same film: the dev program built with
 * the release's compiler and linker flags (build/missing-mesh-reldev: link-
 * time optimisation, -Oz and the rest, but MM_DEV=1 for --still and --wav)
 * renders the same stills, byte for byte, as the plain dev build of the same
 * source, and the same soundtrack as before the size work (issue 12) began.
 *
 * The stills are compared with the plain build rather than with recorded
 * hashes, so the test keeps its meaning as the look changes: at the size
 * work's merge both equalled the plain build of b9b80ee at every time below
 * (the middle of each of ten beats, then ten more times). */
#include "test_util.h"

static const char *const still_seconds[] = {
    "7.2", "21.8", "38.4", "63.6", "90.0", "105.6", "120.0", "130.8", "139.2", "151.2",
    "1.0", "10.9", "14.5", "30.0", "46.0", "58.0", "75.0", "82.0", "99.0", "113.5",
};

/* `--wav` of the whole film at b9b80ee. */
static const char reference_wav_sha256[] = "a4b71b1e975ca4c2760e7214ee37fa1b36976393505cd818cb8f1374fb31a6ea";

static test_run run;

/* Runs PROGRAM ARGUMENTS, writing to OUT in the scratch directory, and
 * leaves OUT's SHA-256 in hash (empty when the program failed). */
static void output_hash(const char *program, const char *arguments, const char *out, char hash[65])
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", test_scratch_dir(), out);
    test_run_command(&run, "env -u DISPLAY -u WAYLAND_DISPLAY %s/%s %s %s && sha256sum %s", test_build_dir(), program,
                     arguments, path, path);
    hash[0] = 0;
    if (run.status != 0)
        print_error("%s %s: status %d: %s\n", program, arguments, run.status, run.err);
    else
        snprintf(hash, 65, "%.64s", run.out);
    remove(path);
}

static void release_flags_render_the_stills_of_the_plain_build(void **state)
{
    int differing = 0;
    for (size_t i = 0; i < sizeof still_seconds / sizeof still_seconds[0]; i++) {
        char arguments[128], optimised[65], plain[65];
        snprintf(arguments, sizeof arguments, "--still %s --size 640x360 --out", still_seconds[i]);
        output_hash("missing-mesh-reldev", arguments, "still.png", optimised);
        output_hash("missing-mesh-dev", arguments, "still.png", plain);
        if (!plain[0] || strcmp(optimised, plain) != 0) {
            print_error("the release's optimisations change the picture at %s s\n", still_seconds[i]);
            differing++;
        }
    }
    assert_int_equal(differing, 0);
}

static void release_flags_play_the_soundtrack_of_before(void **state)
{
    char hash[65];
    output_hash("missing-mesh-reldev", "--wav", "song.wav", hash);
    assert_string_equal(hash, reference_wav_sha256);
}

static void dev_build_plays_the_soundtrack_of_before(void **state)
{
    char hash[65];
    output_hash("missing-mesh-dev", "--wav", "song.wav", hash);
    assert_string_equal(hash, reference_wav_sha256);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(release_flags_render_the_stills_of_the_plain_build),
        cmocka_unit_test(release_flags_play_the_soundtrack_of_before),
        cmocka_unit_test(dev_build_plays_the_soundtrack_of_before),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
