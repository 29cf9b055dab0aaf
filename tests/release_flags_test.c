/* The release's optimisations show the same film: the dev program built with
 * the release's compiler and linker flags (build/missing-mesh-reldev: link-
 * time optimisation, -Os and the rest, but MM_DEV=1 for --still and --wav)
 * renders the same stills and the same soundtrack, byte for byte, as the
 * plain dev build did before the size work (issue 12) began.
 *
 * The hashes below were taken from `build/missing-mesh-dev --still T --size
 * 640x360` and `--wav` at commit b9b80ee, before any of that work: the middle
 * of each of ten beats, then ten more times. */
#include "test_util.h"

typedef struct reference_still {
    const char *seconds;
    const char *sha256;
} reference_still;

static const reference_still reference_stills[] = {
    {"7.2", "aea48c2687b8af616837d32626cbe1366b3784d435dd3fd99c5b50b446ac5777"},
    {"21.8", "c2032fbb50faf5d18f8adf466f97483191fb51dbbe1d098847049cb0b1bd867e"},
    {"38.4", "c6ce541cac9e6d326296827538786c1d5ba8daef57b6921a4f9f71bf2c7dd843"},
    {"63.6", "a90069cab6bd282b0365c840e4606cc49a7269074bacaf3bc4b7018f2e9f413f"},
    {"90.0", "c99c7e8538393a823ea5b1b17c43e2a6aaf2c68d2a664b89f99201a7ebfe315d"},
    {"105.6", "e7017d25e46a027c26d060dff8b6cd0a90c3a049249a3427cb261edd5df29480"},
    {"120.0", "06215c0d54dc080f6f59189cf5c6b8266578b7cd145722d4d7d629c56a47181e"},
    {"130.8", "8558f1a3812a83c54f9d4148d735b6f1e4e97ab0c68c12a422c854ca4ca543ef"},
    {"139.2", "e1d81927081075b74c306b01053b4b360892b10ea85e21fe9664a0b98c2f11fc"},
    {"151.2", "e5dec35ef25e28adae1400e4018083e3027a418fa85d2f5ca56c96dc7d751283"},
    {"1.0", "ee92582b0a410fd764e8285dfdbdcabf3fc9448d34ea0718b738d6dea8d6767e"},
    {"10.9", "efbb435892de57f85cab3cb1a6fe8b0f4311013affc5f4b04d6e758d49b2b3bb"},
    {"14.5", "3e8b5325ee529473ecc5c2f064c1f4f3fca723464e794fc4e591715a994ef2b7"},
    {"30.0", "7715a7ed71b260fef3082ae7e965792b35a1096a5ecc009ce653f8724f15655a"},
    {"46.0", "3112e8d3daeefb1dc991837dac1dcbf999f2393b2d1f94a02974d6de78df8f9b"},
    {"58.0", "be076e3c622768e6112595c1d29004d8942d6271017ba90d1ff29776879aea6b"},
    {"75.0", "f063a1d1f88f16987e36aa8765df33d558cbe304c490cdb8b5443813251c3394"},
    {"82.0", "71777390823a764e98047d6df9b9631a7b6fea77d8dddab783d18fd41c74e6c2"},
    {"99.0", "0640578e7406e4eda1f2ce57d887fcee6dc90a42f6ff94b969fd23af03a51481"},
    {"113.5", "c07f7fd7ee48afb43281bdac46a1da3a16bdce12d9ab8b98ebaf452ce4ef9c49"},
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

static void release_flags_render_the_stills_of_before(void **state)
{
    int differing = 0;
    for (size_t i = 0; i < sizeof reference_stills / sizeof reference_stills[0]; i++) {
        char arguments[128], hash[65];
        snprintf(arguments, sizeof arguments, "--still %s --size 640x360 --out", reference_stills[i].seconds);
        output_hash("missing-mesh-reldev", arguments, "still.png", hash);
        if (strcmp(hash, reference_stills[i].sha256) != 0) {
            print_error("still at %s s differs from before: %s\n", reference_stills[i].seconds, hash);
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
        cmocka_unit_test(release_flags_render_the_stills_of_before),
        cmocka_unit_test(release_flags_play_the_soundtrack_of_before),
        cmocka_unit_test(dev_build_plays_the_soundtrack_of_before),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
