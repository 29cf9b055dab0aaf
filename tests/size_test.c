/* The size ledger and the size report as a developer meets them: the packed
 * release fits the Linux number of size_budget.txt, `make release` gates on
 * that same number, the gate really fails a release over it, and the report's
 * per-module packed costs add up to the real packed size (within 5 %), with
 * every byte of the ELF given to exactly one module; and the same for the
 * Windows release (its own number, its report by module, its gate). */
#include "test_util.h"

#include <sys/stat.h>

static test_run run;

static long file_bytes(const char *path)
{
    struct stat info;
    return stat(path, &info) == 0 ? (long)info.st_size : -1;
}

static void ledger_names_every_release(void **state)
{
    long linux_bytes = test_size_budget("linux"), windows_bytes = test_size_budget("windows"), web_bytes = test_size_budget("web");
    assert_true(linux_bytes > 1024);
    /* Windows executables pack worse, and the web build is served whole. */
    assert_true(windows_bytes >= linux_bytes);
    assert_true(web_bytes >= windows_bytes);
    assert_true(web_bytes <= 65536);
}

static void packed_release_fits_the_linux_budget(void **state)
{
    char path[512];
    snprintf(path, sizeof path, "%s/missing-mesh", test_build_dir());
    long bytes = file_bytes(path);
    assert_true(bytes > 1024);
    assert_true(bytes <= test_size_budget("linux"));
}

static void make_release_gates_on_the_ledger(void **state)
{
    test_run_command(&run, "make -s -p -n release BUILD=%s 2>/dev/null | sed -n 's/^SIZE_LIMIT := //p'",
                     test_build_dir());
    assert_int_equal(atol(run.out), test_size_budget("linux"));
}

/* The size report of each release, given the packed file, a limit and the
 * build folder; and the packed and raw files it reports on. */
typedef struct {
    const char *command, *packed, *raw;
} size_report;

static const size_report linux_report = {
    "sh tools/pack/size_report.sh %s %s/rel/missing-mesh.elf %s/rel/missing-mesh.elf.full %ld "
    "$(find %s/rel/src -name '*.o')",
    "missing-mesh", "rel/missing-mesh.elf"};
static const size_report windows_report = {
    "sh tools/pack/size_report_windows.sh %s %s/win/missing-mesh.raw.exe %s/win/missing-mesh.full.exe %ld "
    "$(find %s/win/rel/src -name '*.o')",
    "missing-mesh.exe", "win/missing-mesh.raw.exe"};

static void make_release_gates_windows_on_the_ledger(void **state)
{
    test_run_command(&run, "make -s -p -n release BUILD=%s 2>/dev/null | sed -n 's/^WIN_SIZE_LIMIT := //p'",
                     test_build_dir());
    assert_int_equal(atol(run.out), test_size_budget("windows"));
    /* `make release` builds (and so reports) the Windows release too. */
    test_run_command(&run, "make -s -p -n release BUILD=%s 2>/dev/null | grep -c '^release: .*/missing-mesh.exe'",
                     test_build_dir());
    assert_int_equal(atoi(run.out), 1);
}

static void gate_fails_over_the_limit(const size_report *report)
{
    char copy[512], packed[512];
    snprintf(packed, sizeof packed, "%s/%s", test_build_dir(), report->packed);
    snprintf(copy, sizeof copy, "%s/over", test_scratch_dir());
    test_run_command(&run, "cp %s %s", packed, copy);
    assert_int_equal(run.status, 0);
    long bytes = file_bytes(copy);
    const char *build = test_build_dir();
    test_run_command(&run, report->command, copy, build, build, bytes - 1, build);
    assert_int_not_equal(run.status, 0);
    assert_non_null(strstr(run.err, "over the"));
    /* The build must not leave an over-size release behind. */
    assert_int_equal(file_bytes(copy), -1);
}

static void size_gate_fails_a_release_over_its_limit(void **state)
{
    gate_fails_over_the_limit(&linux_report);
}

static void windows_size_gate_fails_a_release_over_its_limit(void **state)
{
    gate_fails_over_the_limit(&windows_report);
}

static void costs_add_up(const size_report *report)
{
    char packed[512], elf[512];
    const char *build = test_build_dir();
    snprintf(packed, sizeof packed, "%s/%s", build, report->packed);
    snprintf(elf, sizeof elf, "%s/%s", build, report->raw);
    test_run_command(&run, report->command, packed, build, build, 1L << 30, build);
    assert_int_equal(run.status, 0);
    /* Rows under "by module": NAME KIND RAW PACKED, then the stub's row. */
    const char *rows = strstr(run.out, "by module");
    assert_non_null(rows);
    rows = strchr(rows, '\n');
    long raw_sum = 0, packed_sum = 0;
    int modules = 0, shaders = 0, text = 0;
    char name[128], kind[32];
    long raw, cost;
    for (const char *line = rows + 1; line && *line == ' '; line = strchr(line, '\n'), line = line ? line + 1 : 0) {
        if (sscanf(line, "%127s %31s %ld %ld", name, kind, &raw, &cost) == 4) {
            raw_sum += raw;
            packed_sum += cost;
            modules += strchr(name, '/') != 0;
            shaders += strcmp(kind, "shaders") == 0 && cost > 0;
            text += strcmp(kind, "text") == 0 && cost > 0;
        } else if (sscanf(line, "%127s %31s %ld", name, kind, &cost) == 3 && strcmp(kind, "stub") == 0) {
            packed_sum += cost;
        }
    }
    long packed_bytes = file_bytes(packed);
    /* Every byte of the ELF (or exe) counted once. */
    assert_int_equal(raw_sum, file_bytes(elf));
    assert_true(modules >= 20);
    assert_true(shaders == 1);
    assert_true(text >= 1);
    print_message("# packed costs add up to %ld, the release is %ld bytes\n", packed_sum, packed_bytes);
    assert_true(labs(packed_sum - packed_bytes) * 20 <= packed_bytes);
}

static void packed_costs_per_module_add_up_to_the_packed_size(void **state)
{
    costs_add_up(&linux_report);
}

static void windows_packed_costs_per_module_add_up_to_the_packed_size(void **state)
{
    costs_add_up(&windows_report);
}

/* The stub's row is the shell script a user's sh reads: every byte before
 * the one where its `tail -c +N` starts the unpacker; the unpacker's row is
 * the unpacker's length. */
static void report_counts_the_whole_stub(void **state)
{
    const char *build = test_build_dir();
    char packed[512];
    snprintf(packed, sizeof packed, "%s/missing-mesh", build);
    test_run_command(&run, linux_report.command, packed, build, build, 1L << 30, build);
    assert_int_equal(run.status, 0);
    const char *row = strstr(run.out, "shell stub");
    assert_non_null(row);
    long reported = atol(row + strlen("shell stub"));
    static test_run script;
    test_run_command(&script, "n=$(sed -n 's/.*tail -c +\\([0-9]*\\).*/\\1/p' %s | head -n 1); head -c $((n - 1)) %s | wc -c",
                     packed, packed);
    assert_int_equal(script.status, 0);
    assert_true(atol(script.out) > 100);
    assert_int_equal(reported, atol(script.out));
    row = strstr(run.out, "  unpacker");
    assert_non_null(row);
    char unpacker[512];
    snprintf(unpacker, sizeof unpacker, "%s/rel/cm_unpack", build);
    assert_int_equal(atol(row + strlen("  unpacker")), file_bytes(unpacker));
    assert_true(file_bytes(unpacker) > 100);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ledger_names_every_release),
        cmocka_unit_test(packed_release_fits_the_linux_budget),
        cmocka_unit_test(make_release_gates_on_the_ledger),
        cmocka_unit_test(size_gate_fails_a_release_over_its_limit),
        cmocka_unit_test(packed_costs_per_module_add_up_to_the_packed_size),
        cmocka_unit_test(make_release_gates_windows_on_the_ledger),
        cmocka_unit_test(windows_size_gate_fails_a_release_over_its_limit),
        cmocka_unit_test(windows_packed_costs_per_module_add_up_to_the_packed_size),
        cmocka_unit_test(report_counts_the_whole_stub),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
