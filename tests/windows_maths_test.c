/* The Windows release's own maths functions (src/sys/win32/maths_win32.c:
 * sin, cos, sincosf and exp on the x87 unit, floor, floorf and ceilf in
 * SSE2, sqrt and sqrtf as one instruction) give what mingwex's would, so
 * the Windows film is the dev build's film: tests/windows_maths_check.c,
 * built here with mingw beside mingwex, compares them on millions of
 * inputs under Wine and must find none wrong. */
#include "test_util.h"

#include "windows_wine.h"

/* The release's names, renamed so mingwex's can stand beside them. */
#define RENAMED                                                                                               \
    "-Dsqrtf=mm_sqrtf -Dsqrt=mm_sqrt -Dfloor=mm_floor -Dfloorf=mm_floorf -Dceilf=mm_ceilf -Dsin=mm_sin "      \
    "-Dcos=mm_cos -Dsincosf=mm_sincosf -Dexp=mm_exp"
/* The release's flags that decide what its maths code does. */
#define FLAGS "-std=c11 -Oz -fno-math-errno -fno-builtin -Isrc -DMM_DEV=0"
#define FUNCTIONS 9

static test_run run;

static void release_maths_matches_mingwex_on_every_input_checked(void **state)
{
    char object[512], exe[512];
    snprintf(object, sizeof object, "%s/maths_win32.o", test_scratch_dir());
    snprintf(exe, sizeof exe, "%s/maths_check.exe", test_scratch_dir());
    test_run_command(&run, "x86_64-w64-mingw32-gcc " FLAGS " " RENAMED " -c -o %s src/sys/win32/maths_win32.c",
                     object);
    if (run.status != 0)
        print_error("%s", run.err);
    assert_int_equal(run.status, 0);
    test_run_command(&run, "x86_64-w64-mingw32-gcc -std=c11 -O2 -fno-builtin -o %s tests/windows_maths_check.c %s -lm",
                     exe, object);
    if (run.status != 0)
        print_error("%s", run.err);
    assert_int_equal(run.status, 0);
    test_run_command(&run, "env -u DISPLAY wine %s", exe);
    print_message("%s", run.out);
    assert_int_equal(run.status, 0);
    /* Every function reported, and none with a wrong result. */
    assert_int_equal(test_count_lines(run.out), FUNCTIONS + 1);
    assert_non_null(strstr(run.out, "maths: 0 wrong"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(release_maths_matches_mingwex_on_every_input_checked),
    };
    return cmocka_run_group_tests(tests, wine_setup, wine_teardown);
}
