/* The packed release as a party organiser meets it: at most 65,536 bytes,
 * runs under dash, plays the film at its real pace and exits 0, says so in
 * one line when there is no display (none at all, or a DISPLAY with no
 * server behind it), when SDL2 is missing or the file is damaged, needs
 * no unpacking tool beyond the shell's (no xz), ends on SIGTERM with
 * status 143 as shells report it, and unpacks past a noexec /tmp without
 * leaving files behind. tests/quit_test.c times every way to quit.
 *
 * Windows come from Xvfb (xvfb-run); MM_FILM_END shortens the film. */
#include "test_util.h"

#include <sys/stat.h>

#define SIZE_LIMIT 65536

static test_run run;


static int entries_in(const char *dir)
{
    static test_run listing;
    test_run_command(&listing, "ls -A %s", dir);
    return test_count_lines(listing.out);
}

#define XVFB "xvfb-run -a -s '-screen 0 640x360x24'"
/* The stub tries XDG_RUNTIME_DIR and TMPDIR first: point both at ours. */
#define STUB_ENV "env -u XDG_RUNTIME_DIR TMPDIR=%s"

static void packed_release_fits_in_64_kib(void **state)
{
    struct stat info;
    assert_int_equal(stat(test_release_path(), &info), 0);
    assert_true(info.st_size <= SIZE_LIMIT);
    assert_true(info.st_size > 1024);  /* a real program, not an empty stub */
    assert_true(info.st_mode & S_IXUSR);
}

/* What the stub unpacks is the program the build linked, byte for byte: the
 * packer's model (tools/pack/cm/) predicts alike in cm_pack and in the
 * unpacker, or this differs. */
static void the_stub_unpacks_the_linked_program_byte_for_byte(void **state)
{
    test_run_command(&run,
                     "r=%s; n=$(sed -n 's/.*tail -c +\\([0-9]*\\).*/\\1/p' \"$r\" | head -n 1); u=%s/unpacker; "
                     "tail -c +$n \"$r\" >\"$u\" && chmod 700 \"$u\" && \"$u\" <\"$u\" >%s/unpacked && "
                     "cmp %s/unpacked %s/rel/missing-mesh.elf; s=$?; rm -f \"$u\" %s/unpacked; exit $s",
                     test_release_path(), test_scratch_dir(), test_scratch_dir(), test_scratch_dir(), test_build_dir(),
                     test_scratch_dir());
    if (run.status != 0)
        print_error("%s%s\n", run.out, run.err);
    assert_int_equal(run.status, 0);
}

static void release_plays_a_short_film_to_the_end_under_dash(void **state)
{
    const double film_seconds = 2.0;
    test_run_command(&run, XVFB " " STUB_ENV " MM_FILM_END=%g SDL_AUDIODRIVER=dummy dash %s", test_unpack_dir(),
                     film_seconds, test_release_path());
    if (run.status != 0)
        print_error("status %d: %s\n", run.status, run.err);
    assert_int_equal(run.status, 0);
    /* Real time: not faster than the film, and not stuck. */
    assert_true(run.seconds >= film_seconds);
    assert_true(run.seconds < film_seconds + 30);
    assert_int_equal(entries_in(test_unpack_dir()), 0);
}

static void release_plays_the_whole_film_and_ends_by_itself(void **state)
{
    /* Every beat, every setting, the real length: no shortening. */
    static test_run length;
    test_run_command(&length, "%s/missing-mesh-dev --timeline | tail -n 1", test_build_dir());
    double film_seconds = atof(length.out);
    assert_true(film_seconds > 120 && film_seconds < 240);
    test_run_command(&run, XVFB " " STUB_ENV " SDL_AUDIODRIVER=dummy dash %s", test_unpack_dir(), test_release_path());
    if (run.status != 0)
        print_error("status %d: %s\n", run.status, run.err);
    assert_int_equal(run.status, 0);
    assert_true(run.seconds >= film_seconds);
    assert_true(run.seconds < film_seconds + 60);
    assert_int_equal(entries_in(test_unpack_dir()), 0);
}

static void release_without_an_audio_device_plays_silently(void **state)
{
    test_run_command(&run, XVFB " " STUB_ENV " MM_FILM_END=1 SDL_AUDIODRIVER=no-such-driver dash %s", test_unpack_dir(),
                     test_release_path());
    assert_int_equal(run.status, 0);
    assert_non_null(strstr(run.err, "playing silently"));
    assert_true(run.seconds >= 1.0);
}

static void release_without_a_display_says_so_and_fails(void **state)
{
    test_run_command(&run, "env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER " STUB_ENV " dash %s",
                     test_unpack_dir(), test_release_path());
    /* The program's own status comes through the stub. */
    assert_int_equal(run.status, 1);
    assert_int_equal(test_count_lines(run.err), 1);
    assert_non_null(strstr(run.err, "no display"));
    assert_int_equal(entries_in(test_unpack_dir()), 0);
}

static void sigterm_quits_the_release_at_once(void **state)
{
    /* The full-length film, stopped after a few seconds. */
    test_run_command(&run, XVFB " sh -c '" STUB_ENV " SDL_AUDIODRIVER=dummy dash %s & p=$!; sleep 3; "
                           "kill -TERM $p; wait $p'", test_unpack_dir(), test_release_path());
    /* 128 + SIGTERM, as a shell reports a death by the signal. */
    assert_int_equal(run.status, 143);
    assert_true(run.seconds < 3 + 10);
    assert_int_equal(entries_in(test_unpack_dir()), 0);
}

/* A display number no X server listens on (no socket, no lock). */
static int unused_display_number(void)
{
    for (int n = 77;; n++) {
        char socket_path[64], lock_path[64];
        snprintf(socket_path, sizeof socket_path, "/tmp/.X11-unix/X%d", n);
        snprintf(lock_path, sizeof lock_path, "/tmp/.X%d-lock", n);
        if (access(socket_path, F_OK) != 0 && access(lock_path, F_OK) != 0)
            return n;
    }
}

static void a_display_with_no_server_is_no_display(void **state)
{
    /* SDL would fall back to its offscreen driver and play unseen. */
    test_run_command(&run, "env -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER DISPLAY=:%d SDL_AUDIODRIVER=dummy " STUB_ENV
                           " dash %s",
                     unused_display_number(), test_unpack_dir(), test_release_path());
    assert_int_equal(run.status, 1);
    assert_int_equal(test_count_lines(run.err), 1);
    assert_int_equal(strncmp(run.err, "missing-mesh: ", 14), 0);
    assert_non_null(strstr(run.err, "no display"));
    /* Unpacking alone takes about half a second of CPU (the model's
     * unpacker); a film played unseen would take minutes. */
    assert_true(run.seconds < 3.0);
    assert_int_equal(entries_in(test_unpack_dir()), 0);
}

static void a_video_driver_named_by_the_user_is_honoured(void **state)
{
    /* Tests drive the platform layer with SDL's offscreen driver. */
    test_run_command(&run, "env -u DISPLAY -u WAYLAND_DISPLAY SDL_VIDEODRIVER=offscreen MM_FILM_END=0.5 "
                           "SDL_AUDIODRIVER=dummy " STUB_ENV " dash %s",
                     test_unpack_dir(), test_release_path());
    if (run.status != 0)
        print_error("status %d: %s\n", run.status, run.err);
    assert_int_equal(run.status, 0);
    assert_null(strstr(run.err, "no display"));
}

static void it_needs_no_tool_beyond_the_shell_utilities(void **state)
{
    /* A PATH with the shell tools the stub uses, and no xz: the program
     * unpacks and runs as far as its own display check. */
    char bin[512];
    snprintf(bin, sizeof bin, "%s/bin", test_scratch_dir());
    static test_run setup_run;
    test_run_command(&setup_run, "mkdir -p %s && for t in tail mktemp chmod rm; do ln -sf \"$(command -v $t)\" %s/; done",
                     bin, bin);
    assert_int_equal(setup_run.status, 0);
    test_run_command(&run, "env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER " STUB_ENV " PATH=%s %s %s",
                     test_unpack_dir(), bin, "/bin/dash", test_release_path());
    test_run_command(&setup_run, "rm -rf %s", bin);
    assert_int_equal(run.status, 1);
    assert_int_equal(test_count_lines(run.err), 1);
    assert_non_null(strstr(run.err, "no display"));
    assert_int_equal(entries_in(test_unpack_dir()), 0);
}

/* Someone who sees the program's temporary name may lay a link where the
 * unpacker is to go, to have the stub write through it: the stub refuses
 * (noclobber), leaves the link's target as it was and unpacks in the next
 * directory. A mktemp that always answers the same name stands for one
 * whose answer was seen. */
static void a_link_laid_for_the_unpacker_is_not_followed(void **state)
{
    const char *scratch = test_scratch_dir();
    static test_run setup_run;
    test_run_command(&setup_run,
                     "cd %s && mkdir -p bin first second && for t in tail chmod rm; do ln -sf \"$(command -v $t)\" bin/; done && "
                     "printf '%%s\\n' '#!/bin/sh' 'f=\"${1%%XXXXXX}seen\"; : >\"$f\" && echo \"$f\"' >bin/mktemp && "
                     "chmod 755 bin/mktemp && echo target >target && ln -s %s/target first/missing-mesh.seenu",
                     scratch, scratch);
    assert_int_equal(setup_run.status, 0);
    test_run_command(&run,
                     "env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER XDG_RUNTIME_DIR=%s/first TMPDIR=%s/second "
                     "PATH=%s/bin /bin/dash %s",
                     scratch, scratch, scratch, test_release_path());
    static char target[64];
    char target_path[512];
    snprintf(target_path, sizeof target_path, "%s/target", scratch);
    test_read_file(target_path, target, sizeof target - 1);
    static test_run listing;
    test_run_command(&listing, "cd %s && ls -A first second", scratch);
    test_run_command(&setup_run, "cd %s && rm -rf bin first second target", scratch);
    assert_string_equal(target, "target\n");
    assert_int_equal(run.status, 1);
    assert_non_null(strstr(run.err, "no display"));
    assert_string_equal(listing.out, "first:\n\nsecond:\n");  /* both empty */
}

/* A download cut short, or one with bytes added at its end. */
static void damaged_release_says_so_in_one_line(const char *damage)
{
    char copy[512];
    snprintf(copy, sizeof copy, "%s/damaged", test_scratch_dir());
    static test_run setup_run;
    test_run_command(&setup_run, "cp %s %s && %s %s", test_release_path(), copy, damage, copy);
    assert_int_equal(setup_run.status, 0);
    test_run_command(&run, "env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER " STUB_ENV " dash %s",
                     test_unpack_dir(), copy);
    remove(copy);
    assert_int_equal(run.status, 1);
    assert_int_equal(test_count_lines(run.err), 1);
    assert_int_equal(strncmp(run.err, "missing-mesh: ", 14), 0);
    assert_non_null(strstr(run.err, "damaged"));
    assert_int_equal(entries_in(test_unpack_dir()), 0);
}

static void a_release_cut_short_says_it_is_damaged(void **state)
{
    damaged_release_says_so_in_one_line("truncate -s -100");
}

static void a_release_with_bytes_added_says_it_is_damaged(void **state)
{
    damaged_release_says_so_in_one_line("echo more >>");
}

static void without_sdl2_it_says_so_in_one_line(void **state)
{
    /* A private mount namespace hides the library behind an empty file;
     * machines that refuse namespaces skip the test. */
    static test_run library;
    test_run_command(&library, "ldconfig -p | awk '/libSDL2-2.0.so.0 / {print $NF; exit}'");
    library.out[strcspn(library.out, "\n")] = 0;
    if (!library.out[0])
        skip();
    static test_run probe;
    test_run_command(&probe, "unshare -m sh -c 'mount --bind /dev/null %s'", library.out);
    if (probe.status != 0)
        skip();
    test_run_command(&run, "unshare -m sh -c 'mount --bind /dev/null %s && " STUB_ENV " DISPLAY=:0 dash %s'",
                     library.out, test_unpack_dir(), test_release_path());
    assert_int_equal(run.status, 1);
    assert_int_equal(test_count_lines(run.err), 1);
    assert_int_equal(strncmp(run.err, "missing-mesh: ", 14), 0);
    assert_non_null(strstr(run.err, "SDL2"));
    assert_int_equal(entries_in(test_unpack_dir()), 0);
}

static void release_unpacks_past_a_noexec_temporary_directory(void **state)
{
    /* A private mount namespace so the noexec mount is seen by this test
     * alone; machines that refuse namespaces skip the test. */
    static test_run probe;
    test_run_command(&probe, "unshare -m sh -c 'mount -t tmpfs -o noexec tmpfs %s'", test_unpack_dir());
    if (probe.status != 0)
        skip();
    test_run_command(&run,
                     "unshare -m sh -c 'mount -t tmpfs -o noexec tmpfs %s && "
                     "env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER -u XDG_RUNTIME_DIR TMPDIR=%s dash %s'",
                     test_unpack_dir(), test_unpack_dir(), test_release_path());
    /* It ran (from the next directory) and reached its own display check. */
    assert_int_equal(run.status, 1);
    assert_non_null(strstr(run.err, "no display"));
    assert_null(strstr(run.err, "Permission denied"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(packed_release_fits_in_64_kib),
        cmocka_unit_test(the_stub_unpacks_the_linked_program_byte_for_byte),
        cmocka_unit_test(release_plays_a_short_film_to_the_end_under_dash),
        cmocka_unit_test(release_plays_the_whole_film_and_ends_by_itself),
        cmocka_unit_test(release_without_an_audio_device_plays_silently),
        cmocka_unit_test(release_without_a_display_says_so_and_fails),
        cmocka_unit_test(sigterm_quits_the_release_at_once),
        cmocka_unit_test(a_display_with_no_server_is_no_display),
        cmocka_unit_test(a_video_driver_named_by_the_user_is_honoured),
        cmocka_unit_test(it_needs_no_tool_beyond_the_shell_utilities),
        cmocka_unit_test(a_link_laid_for_the_unpacker_is_not_followed),
        cmocka_unit_test(a_release_cut_short_says_it_is_damaged),
        cmocka_unit_test(a_release_with_bytes_added_says_it_is_damaged),
        cmocka_unit_test(without_sdl2_it_says_so_in_one_line),
        cmocka_unit_test(release_unpacks_past_a_noexec_temporary_directory),
    };
    int failed = cmocka_run_group_tests(tests, 0, 0);
    rmdir(test_unpack_dir());
    rmdir(test_scratch_dir());
    return failed;
}
