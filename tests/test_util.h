/* test_util.h — helpers for the integration tests that run the built
 * programs: run a command and capture its exit status and output, load a
 * PNG, and find the build directory.
 *
 * Header-only and static: each test program includes it once.
 */
#ifndef MM_TEST_UTIL_H
#define MM_TEST_UTIL_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <stdbool.h>

#include "stb_image.h"

#define TEST_OUTPUT_BYTES 65536

typedef struct test_run {
    int status;             /* exit status, or 128 + signal */
    double seconds;         /* wall time */
    char out[TEST_OUTPUT_BYTES];
    char err[TEST_OUTPUT_BYTES];
} test_run;

static inline const char *test_build_dir(void)
{
    const char *dir = getenv("MM_BUILD");
    return dir && dir[0] ? dir : "build";
}

/* A fresh scratch directory per test program, removed by the OS's tmp
 * cleaning at worst; tests remove what they create. */
static inline const char *test_scratch_dir(void)
{
    static char dir[256];
    if (!dir[0]) {
        snprintf(dir, sizeof dir, "/tmp/missing-mesh-test.XXXXXX");
        if (!mkdtemp(dir))
            abort();
    }
    return dir;
}

static inline void test_read_file(const char *path, char *out, size_t size)
{
    FILE *f = fopen(path, "rb");
    size_t n = f ? fread(out, 1, size - 1, f) : 0;
    out[n] = 0;
    if (f)
        fclose(f);
}

/* Runs a shell command line (through sh -c) and captures everything. */
static inline void test_run_command(test_run *run, const char *format, ...)
{
    char command[8192], out_path[512], err_path[512], line[10000];
    va_list args;
    va_start(args, format);
    vsnprintf(command, sizeof command, format, args);
    va_end(args);
    snprintf(out_path, sizeof out_path, "%s/stdout", test_scratch_dir());
    snprintf(err_path, sizeof err_path, "%s/stderr", test_scratch_dir());
    snprintf(line, sizeof line, "( %s ) >%s 2>%s </dev/null", command, out_path, err_path);
    struct timespec start, end;
    clock_gettime(CLOCK_MONOTONIC, &start);
    int raw = system(line);
    clock_gettime(CLOCK_MONOTONIC, &end);
    run->seconds = (double)(end.tv_sec - start.tv_sec) + (end.tv_nsec - start.tv_nsec) * 1e-9;
    run->status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    test_read_file(out_path, run->out, sizeof run->out);
    test_read_file(err_path, run->err, sizeof run->err);
    remove(out_path);
    remove(err_path);
}

/* Runs the dev build once per line of argument_lines (that line's
 * arguments after the common ones), two at a time so both cores render:
 * many stills or short captures cost little more than their share of one
 * start-up each. Status 0 when every run succeeded. */
static inline void test_run_dev_lines(test_run *run, const char *common, const char *argument_lines)
{
    char list_path[512];
    snprintf(list_path, sizeof list_path, "%s/dev_lines.txt", test_scratch_dir());
    FILE *f = fopen(list_path, "w");
    if (!f || fputs(argument_lines, f) < 0 || fclose(f)) {
        run->status = 1;
        snprintf(run->err, sizeof run->err, "cannot write %s", list_path);
        return;
    }
    test_run_command(run, "xargs -P 2 -L 1 %s/missing-mesh-dev %s <%s", test_build_dir(), common, list_path);
    remove(list_path);
}

/* Stills of the film at `count` times, `size` ("640x360"), rendered two
 * at a time into the scratch directory as NAME_I.png; the run's status is
 * in run->status. test_still_path names one, test_remove_stills removes
 * them. */
static inline const char *test_still_path(const char *name, int i)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/%s_%d.png", test_scratch_dir(), name, i);
    return path;
}

static inline void test_render_stills(test_run *run, const char *size, const char *name, const double *seconds,
                                      int count)
{
    static char lines[16384];
    lines[0] = 0;
    for (int i = 0; i < count; i++) {
        size_t used = strlen(lines);
        snprintf(lines + used, sizeof lines - used, "--still %.4f --out %s\n", seconds[i], test_still_path(name, i));
    }
    char common[64];
    snprintf(common, sizeof common, "--size %s", size);
    test_run_dev_lines(run, common, lines);
}

static inline void test_remove_stills(const char *name, int count)
{
    for (int i = 0; i < count; i++)
        remove(test_still_path(name, i));
}

static inline int test_count_lines(const char *text)
{
    int lines = 0;
    for (; *text; text++)
        lines += *text == '\n';
    return lines;
}

typedef struct test_image {
    int width, height;
    uint8_t *rgba;
} test_image;

static inline test_image test_load_png(const char *path)
{
    test_image image = {0};
    int channels = 0;
    image.rgba = stbi_load(path, &image.width, &image.height, &channels, 4);
    return image;
}

/* Loads two PNGs that must exist and be the same size (a test's picture and
 * its reference). */
static inline void test_load_png_pair(const char *path_a, const char *path_b, test_image *a, test_image *b)
{
    *a = test_load_png(path_a);
    *b = test_load_png(path_b);
    assert_non_null(a->rgba);
    assert_non_null(b->rgba);
    assert_int_equal(a->width, b->width);
    assert_int_equal(a->height, b->height);
}

static inline const uint8_t *test_pixel(const test_image *image, int x, int y)
{
    return image->rgba + ((size_t)y * image->width + x) * 4;
}

static inline bool test_files_equal(const char *a, const char *b)
{
    FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
    bool equal = fa && fb;
    while (equal) {
        int ca = fgetc(fa), cb = fgetc(fb);
        if (ca != cb)
            equal = false;
        if (ca == EOF || cb == EOF)
            break;
    }
    if (fa)
        fclose(fa);
    if (fb)
        fclose(fb);
    return equal;
}

/* The packed release, and a private temporary directory for its stub (its
 * TMPDIR in the tests), so leftovers can be seen. */
static inline const char *test_release_path(void)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/missing-mesh", test_build_dir());
    return path;
}

static inline const char *test_unpack_dir(void)
{
    static char dir[512];
    snprintf(dir, sizeof dir, "%s/unpack", test_scratch_dir());
    mkdir(dir, 0700);
    return dir;
}

/* The size ledger's (size_budget.txt) number for RELEASE (linux, windows,
 * web), or -1; lines starting with # are comments. Run from the repo root. */
static inline long test_size_budget(const char *release)
{
    FILE *f = fopen("size_budget.txt", "r");
    char line[256], name[64];
    long bytes = -1, value;
    while (f && fgets(line, sizeof line, f))
        if (line[0] != '#' && sscanf(line, "%63s %ld", name, &value) == 2 && strcmp(name, release) == 0)
            bytes = value;
    if (f)
        fclose(f);
    return bytes;
}

#endif
