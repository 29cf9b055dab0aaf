/* What the unpacked release asks of the system it lands on: glibc symbols
 * no newer than GLIBC_2.17 (2012), SDL2 functions (imported or looked up by
 * name) that SDL 2.0.8 (2018) already had, and no library beyond libc, libm and libSDL2 (libGL comes
 * through SDL's loader). The program is unpacked the way the stub does it:
 * the unpacker from the byte its `tail -c +N` names, run on itself. */
#include "test_util.h"

#define GLIBC_MAJOR_LIMIT 2
#define GLIBC_MINOR_LIMIT 17
#define SDL_FUNCTIONS_FILE "tests/data/sdl-2.0.8-functions.txt"

static test_run run;
static char elf_path[512];

static int unpack(void **state)
{
    snprintf(elf_path, sizeof elf_path, "%s/unpacked", test_scratch_dir());
    test_run_command(&run,
                     "r=%s/missing-mesh; n=$(sed -n 's/.*tail -c +\\([0-9]*\\).*/\\1/p' \"$r\" | head -n 1); "
                     "u=%s.u; tail -c +$n \"$r\" >\"$u\" && chmod 700 \"$u\" && \"$u\" <\"$u\" >%s; s=$?; rm -f \"$u\"; exit $s",
                     test_build_dir(), elf_path, elf_path);
    static char head[8];
    test_read_file(elf_path, head, 5);
    return run.status == 0 && !memcmp(head, "\177ELF", 4) ? 0 : -1;
}

static int remove_unpacked(void **state)
{
    remove(elf_path);
    rmdir(test_scratch_dir());
    return 0;
}

static void no_glibc_symbol_is_newer_than_2_17(void **state)
{
    test_run_command(&run, "readelf -Ds -W %s", elf_path);
    assert_int_equal(run.status, 0);
    int versions = 0;
    for (const char *at = run.out; (at = strstr(at, "GLIBC_")); at++) {
        int major = 0, minor = 0;
        if (sscanf(at, "GLIBC_%d.%d", &major, &minor) != 2)
            continue;
        versions++;
        if (major > GLIBC_MAJOR_LIMIT || (major == GLIBC_MAJOR_LIMIT && minor > GLIBC_MINOR_LIMIT)) {
            const char *end = strchr(at, '\n');
            fail_msg("needs %.*s", end ? (int)(end - at) : 40, at);
        }
    }
    assert_true(versions > 0);  /* it was read: malloc and friends are there */
    /* The version-needs table says the same as the symbols. readelf finds
     * it through the section table, which the release drops after linking,
     * so it is read from the same link before that step. */
    test_run_command(&run, "readelf -V %s/rel/missing-mesh.elf.full | grep -o 'GLIBC_[0-9.]*' | sort -t. -k2,2n | tail -n 1",
                     test_build_dir());
    int major = 0, minor = 0;
    assert_int_equal(sscanf(run.out, "GLIBC_%d.%d", &major, &minor), 2);
    assert_true(major == GLIBC_MAJOR_LIMIT && minor <= GLIBC_MINOR_LIMIT);
}

static bool in_sdl_2_0_8(const char *list, const char *name)
{
    size_t n = strlen(name);
    for (const char *line = list; *line;) {
        const char *end = strchr(line, '\n');
        size_t length = end ? (size_t)(end - line) : strlen(line);
        if (length == n && !memcmp(line, name, n))
            return true;
        line += length + (end != 0);
    }
    return false;
}

static void every_sdl_function_it_calls_exists_in_sdl_2_0_8(void **state)
{
    static char list[65536];
    test_read_file(SDL_FUNCTIONS_FILE, list, sizeof list);
    assert_true(in_sdl_2_0_8(list, "SDL_Init"));  /* the list was read */
    /* The release imports SDL_LoadFunction and looks the other functions
     * up by name (sys/sdl/sys_sdl_imports.h): every SDL function name in
     * the program, imported or in that table (the names with a lower-case
     * letter: SDL_VIDEODRIVER is an environment variable). */
    test_run_command(&run, "strings -n 6 %s | grep -E '^SDL_[A-Za-z0-9_]*[a-z][A-Za-z0-9_]*$' | sort -u", elf_path);
    assert_int_equal(run.status, 0);
    int imports = 0;
    static char names[TEST_OUTPUT_BYTES];
    strcpy(names, run.out);
    for (char *name = strtok(names, "\n"); name; name = strtok(0, "\n")) {
        imports++;
        if (!in_sdl_2_0_8(list, name))
            fail_msg("%s is not in SDL 2.0.8", name);
    }
    assert_true(imports > 10);
}

static void it_links_libc_libm_and_sdl2_only(void **state)
{
    test_run_command(&run, "readelf -d %s | sed -n 's/.*(NEEDED).*\\[\\(.*\\)\\]/\\1/p' | sort", elf_path);
    assert_int_equal(run.status, 0);
    static char names[TEST_OUTPUT_BYTES];
    strcpy(names, run.out);
    int libraries = 0;
    for (char *name = strtok(names, "\n"); name; name = strtok(0, "\n")) {
        libraries++;
        if (strcmp(name, "libc.so.6") && strcmp(name, "libm.so.6") && strcmp(name, "libSDL2-2.0.so.0"))
            fail_msg("needs %s", name);
    }
    assert_true(libraries >= 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(no_glibc_symbol_is_newer_than_2_17),
        cmocka_unit_test(every_sdl_function_it_calls_exists_in_sdl_2_0_8),
        cmocka_unit_test(it_links_libc_libm_and_sdl2_only),
    };
    return cmocka_run_group_tests(tests, unpack, remove_unpacked);
}
