/* windows_wine.h — running the Windows programs under Wine for the
 * integration tests: one throw-away WINEPREFIX per test program (made by
 * wine_setup, removed by wine_teardown), no Mono/Gecko install prompts, no
 * sound driver (Wine's ALSA/Pulse drivers are switched off, so waveOut has
 * no device, as on a machine without sound), and each run on its own Xvfb
 * screen of a chosen size.
 *
 *     wine_setup(0);
 *     test_run_command(&run, WINE_ON_SCREEN(640, 480) "wine %s --timeline" WINE_DONE, exe);
 *     wine_teardown(0);
 *
 * Include after test_util.h. */
#ifndef MM_TEST_WINDOWS_WINE_H
#define MM_TEST_WINDOWS_WINE_H

#include <sys/stat.h>

/* Opens `sh -c '` on a fresh Xvfb screen; WINE_DONE closes it. */
#define WINE_ON_SCREEN(width, height) "xvfb-run -a -s '-screen 0 " #width "x" #height "x24 -nolisten tcp' sh -c '"
/* Wine's desktop process stays connected to the screen it started on (and
 * keeps that screen's size for the next run): stop it with the screen, and
 * keep the status of the command before. */
#define WINE_DONE "; r=$?; wineserver -k; exit $r'"

static char wine_prefix[512];

static inline const char *windows_exe(const char *name)
{
    static char paths[4][512];
    static int next;
    char *path = paths[next++ % 4];
    snprintf(path, 512, "%s/%s", test_build_dir(), name);
    return path;
}

/* The first start of a prefix takes seconds: done once, before the
 * measured runs. Every wine command of the test program inherits it. */
static inline int wine_setup(void **state)
{
    snprintf(wine_prefix, sizeof wine_prefix, "%s/wine", test_scratch_dir());
    mkdir(wine_prefix, 0700);
    setenv("WINEPREFIX", wine_prefix, 1);
    setenv("WINEDEBUG", "-all", 1);
    setenv("WINEDLLOVERRIDES", "mscoree,mshtml,winealsa.drv,winepulse.drv=", 1);
    static test_run boot;
    test_run_command(&boot, "env -u DISPLAY wineboot -i && wineserver -w");
    return boot.status;
}

static inline int wine_teardown(void **state)
{
    static test_run cleanup;
    test_run_command(&cleanup, "wineserver -k; rm -rf %s", wine_prefix);
    return 0;
}

/* The first line of text, without the carriage return Windows' C library
 * writes before the newline on text streams. */
static inline void wine_first_line(const char *text, char *line, size_t size)
{
    size_t n = strcspn(text, "\r\n");
    if (n >= size)
        n = size - 1;
    memcpy(line, text, n);
    line[n] = 0;
}

#endif
