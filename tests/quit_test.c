/* Every way the packed release ends, on a 1280x720 Xvfb screen with no
 * window manager: Escape, Alt-F4, a window close request, SIGTERM and SIGINT
 * end it within QUIT_LIMIT_MS of the event with the status a shell expects;
 * SIGKILL and SIGQUIT, to the process or its group, leave within a second
 * no process of ours and no file of ours in any place the stub unpacks to,
 * and a SIGTERM at any moment of the start-up leaves no file either.
 * The goal is < 100 ms (bench/bench_quit.c measures it); the limit here is
 * a regression guard that a loaded machine cannot trip: a quit over it is
 * tried again, up to QUIT_ATTEMPTS times. */
#include "test_util.h"

#include <dirent.h>
#include <errno.h>
#include <sys/stat.h>

#include "release_driver.h"

#define QUIT_LIMIT_MS 250.0
#define QUIT_ATTEMPTS 3
#define KILL_LIMIT_S 1.0
#define SCREEN_WIDTH 1280
#define SCREEN_HEIGHT 720
/* The film plays this long before the quit, so it lands mid-frame. */
#define SETTLE_S 2.0

static driver_screen screen;


/* The places the stub may unpack to, besides TMPDIR (which is ours). */
static const char *const shared_temp_places[] = {"/tmp", "/var/tmp", "/dev/shm", "."};
#define SHARED_TEMP_PLACES (sizeof shared_temp_places / sizeof shared_temp_places[0])

typedef struct name_list {
    int count;
    char names[64][32];
} name_list;

/* The stub's files are missing-mesh.XXXXXX (mktemp's six characters). */
static void list_unpacked_files(const char *dir, name_list *list)
{
    list->count = 0;
    DIR *d = opendir(dir);
    for (struct dirent *entry; d && (entry = readdir(d));)
        if (!strncmp(entry->d_name, "missing-mesh.", 13) && strlen(entry->d_name) == 19 && list->count < 64)
            snprintf(list->names[list->count++], sizeof list->names[0], "%s", entry->d_name);
    if (d)
        closedir(d);
}

static bool listed(const name_list *list, const char *name)
{
    for (int i = 0; i < list->count; i++)
        if (!strcmp(list->names[i], name))
            return true;
    return false;
}

static int setup(void **state)
{
    return driver_screen_start(&screen, SCREEN_WIDTH, SCREEN_HEIGHT) ? 0 : -1;
}

static int teardown(void **state)
{
    driver_screen_stop(&screen);
    return 0;
}

static void each_way_to_quit_ends_the_release_at_once_with_its_status(void **state)
{
    /* Escape, Alt-F4 and closing are a viewer's choice: 0. A signal N ends
     * it as a shell reports a death by N: 128 + N. */
    static const int expected_status[DRIVER_METHOD_COUNT] = {0, 0, 0, 128 + SIGTERM, 128 + SIGINT};
    for (int method = 0; method < DRIVER_METHOD_COUNT; method++) {
        /* A slow quit is tried again (another process may have held the
         * CPU or the X server); a slow quit path is slow every time. */
        double ms = -1;
        for (int attempt = 0; attempt < QUIT_ATTEMPTS && (ms < 0 || ms > QUIT_LIMIT_MS); attempt++) {
            driver_run run;
            driver_release_start(&run, &screen, test_release_path(), test_unpack_dir());
            if (!driver_wait_for_window(&run, &screen, SETTLE_S))
                fail_msg("%s: the release's window never appeared (status %d)", driver_method_names[method],
                         run.status);
            ms = driver_quit(&run, &screen, method);
            print_message("%s: %.1f ms, status %d\n", driver_method_names[method], ms, run.status);
            assert_int_equal(run.status, expected_status[method]);
        }
        if (ms < 0 || ms > QUIT_LIMIT_MS)
            fail_msg("%s: %.1f ms to quit (limit %.0f ms)", driver_method_names[method], ms, QUIT_LIMIT_MS);
    }
}

typedef struct killing {
    int signal_number;
    bool whole_group;
} killing;

static void killing_the_stub_leaves_no_process_and_no_file(void **state)
{
    static const killing killings[] = {{SIGKILL, false}, {SIGKILL, true}, {SIGQUIT, false}, {SIGQUIT, true}};
    for (size_t i = 0; i < sizeof killings / sizeof killings[0]; i++) {
        static name_list before[SHARED_TEMP_PLACES], after;
        for (size_t p = 0; p < SHARED_TEMP_PLACES; p++)
            list_unpacked_files(shared_temp_places[p], &before[p]);
        driver_run run;
        driver_release_start(&run, &screen, test_release_path(), test_unpack_dir());
        if (!driver_wait_for_window(&run, &screen, SETTLE_S))
            fail_msg("the release's window never appeared (status %d)", run.status);
        kill(killings[i].whole_group ? -run.pid : run.pid, killings[i].signal_number);
        bool ended = driver_wait_exit(&run, KILL_LIMIT_S);
        /* Nothing left in its process group either (the stub made one). */
        bool group_gone = kill(-run.pid, 0) != 0 && errno == ESRCH;
        if (!ended || !group_gone) {
            kill(-run.pid, SIGKILL);
            driver_wait_exit(&run, DRIVER_EXIT_TIMEOUT_S);
            fail_msg("signal %d to the %s: process left after %.1f s", killings[i].signal_number,
                     killings[i].whole_group ? "group" : "stub", KILL_LIMIT_S);
        }
        static name_list ours;
        list_unpacked_files(test_unpack_dir(), &ours);
        if (ours.count)
            fail_msg("signal %d: %s left in TMPDIR", killings[i].signal_number, ours.names[0]);
        for (size_t p = 0; p < SHARED_TEMP_PLACES; p++) {
            list_unpacked_files(shared_temp_places[p], &after);
            for (int n = 0; n < after.count; n++)
                if (!listed(&before[p], after.names[n]))
                    fail_msg("signal %d: %s/%s left behind", killings[i].signal_number, shared_temp_places[p],
                             after.names[n]);
        }
    }
}

static void sigterm_while_unpacking_or_starting_leaves_no_file(void **state)
{
    /* Moments inside the unpack, the probe run, the exec and the
     * program's start; each ends the process with no file left. */
    static const double delays_s[] = {0.0, 0.005, 0.01, 0.02, 0.03, 0.05, 0.08, 0.12};
    for (size_t i = 0; i < sizeof delays_s / sizeof delays_s[0]; i++) {
        driver_run run;
        driver_release_start(&run, &screen, test_release_path(), test_unpack_dir());
        driver_sleep_s(delays_s[i]);
        kill(run.pid, SIGTERM);
        if (!driver_wait_exit(&run, KILL_LIMIT_S)) {
            kill(-run.pid, SIGKILL);
            driver_wait_exit(&run, DRIVER_EXIT_TIMEOUT_S);
            fail_msg("SIGTERM after %.3f s: still running after %.1f s", delays_s[i], KILL_LIMIT_S);
        }
        static name_list ours;
        list_unpacked_files(test_unpack_dir(), &ours);
        if (ours.count)
            fail_msg("SIGTERM after %.3f s: %s left in TMPDIR", delays_s[i], ours.names[0]);
        assert_int_equal(run.status, 128 + SIGTERM);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(each_way_to_quit_ends_the_release_at_once_with_its_status),
        cmocka_unit_test(killing_the_stub_leaves_no_process_and_no_file),
        cmocka_unit_test(sigterm_while_unpacking_or_starting_leaves_no_file),
    };
    int failed = cmocka_run_group_tests(tests, setup, teardown);
    rmdir(test_unpack_dir());
    rmdir(test_scratch_dir());
    return failed;
}
