/* font2c_test.c — the font converter as the build uses it: its command line,
 * its messages and what it leaves on disk. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "font2c.h"

#define FONT2C_TEST_MESSAGES_MAX 8192

typedef struct font2c_test_run {
    int status;
    char messages[FONT2C_TEST_MESSAGES_MAX];
    char out_path[512];
    int out_exists;
    char *out_text; /* the header written, when it exists */
} font2c_test_run;

static char font2c_test_directory[256];

/* A file of the repository. make test runs the tests from its root, which
 * this file's own path names (the build compiles
 * tools/font2c/font2c_test.c); run from elsewhere, the executable's place in
 * build/tests/ gives the root. */
static void font2c_test_path(char *out, size_t size, const char *relative)
{
    const char *self = __FILE__;
    const char *tail = strstr(self, "tools/font2c/font2c_test.c");
    snprintf(out, size, "%.*s%s", tail ? (int)(tail - self) : 0, self, relative);
    if (access(out, R_OK) == 0)
        return;
    char executable[256];
    ssize_t length = readlink("/proc/self/exe", executable, sizeof executable - 1);
    if (length <= 0)
        return;
    executable[length] = '\0';
    char *build = strstr(executable, "/build/tests/");
    if (build) {
        *build = '\0';
        snprintf(out, size, "%s/%s", executable, relative);
    }
}

static int font2c_test_setup(void **state)
{
    strcpy(font2c_test_directory, "/tmp/font2c_test_XXXXXX");
    return mkdtemp(font2c_test_directory) ? 0 : -1;
}

static int font2c_test_teardown(void **state)
{
    char path[512];
    snprintf(path, sizeof path, "%s/font_data.h", font2c_test_directory);
    remove(path);
    return rmdir(font2c_test_directory);
}

/* Runs font2c -o TMP/font_data.h --charset CHARSET PBM [OPTION FILE]. */
static void font2c_test_convert_with(font2c_test_run *run, const char *charset, const char *pbm, const char *option,
                                     const char *check)
{
    char charset_path[512], pbm_path[512], check_path[512];
    font2c_test_path(charset_path, sizeof charset_path, charset);
    font2c_test_path(pbm_path, sizeof pbm_path, pbm);
    snprintf(run->out_path, sizeof run->out_path, "%s/font_data.h", font2c_test_directory);
    char *argv[8] = {"font2c", "-o", run->out_path, "--charset", charset_path, pbm_path};
    int argc = 6;
    if (check) {
        font2c_test_path(check_path, sizeof check_path, check);
        argv[argc++] = (char *)option;
        argv[argc++] = check_path;
    }
    FILE *err = tmpfile();
    assert_non_null(err);
    run->status = font2c_main(argc, argv, err);
    rewind(err);
    size_t length = fread(run->messages, 1, sizeof run->messages - 1, err);
    run->messages[length] = '\0';
    fclose(err);

    free(run->out_text);
    run->out_text = NULL;
    FILE *out = fopen(run->out_path, "rb");
    run->out_exists = out != NULL;
    if (out) {
        run->out_text = calloc(1, 1 << 16);
        assert_non_null(run->out_text);
        size_t out_length = fread(run->out_text, 1, (1 << 16) - 1, out);
        run->out_text[out_length] = '\0';
        fclose(out);
    }
}

/* The same with --check. */
static void font2c_test_convert(font2c_test_run *run, const char *charset, const char *pbm, const char *check)
{
    font2c_test_convert_with(run, charset, pbm, "--check", check);
}

static void font2c_test_leave_stale_output(void)
{
    char path[512];
    snprintf(path, sizeof path, "%s/font_data.h", font2c_test_directory);
    FILE *stale = fopen(path, "wb");
    assert_non_null(stale);
    fputs("/* an older header */\n", stale);
    fclose(stale);
}

static void font2c_test_expect_failure(font2c_test_run *run, const char *message)
{
    if (!strstr(run->messages, message))
        fail_msg("expected \"%s\" in:\n%s", message, run->messages);
    assert_int_equal(run->status, 1);
    assert_false(run->out_exists);
}

static void font2c_test_free(font2c_test_run *run)
{
    free(run->out_text);
    run->out_text = NULL;
}

/* ---------------------------------------------------------------- tests */

static void font2c_converts_the_real_font(void **state)
{
    font2c_test_run run = {0};
    font2c_test_convert(&run, "assets/font/charset.txt", "assets/font/font.pbm", NULL);
    assert_string_equal(run.messages, "");
    assert_int_equal(run.status, 0);
    assert_true(run.out_exists);
    assert_non_null(strstr(run.out_text, "#define FONT_DATA_GLYPH_COUNT"));
    assert_non_null(strstr(run.out_text, "font_data_rows["));
    font2c_test_free(&run);
}

static void font2c_check_accepts_czech_capitals_and_escapes(void **state)
{
    font2c_test_run run = {0};
    font2c_test_convert(&run, "assets/font/charset.txt", "assets/font/font.pbm",
                        "tools/font2c/testdata/captions_czech.h");
    assert_string_equal(run.messages, "");
    assert_int_equal(run.status, 0);
    assert_true(run.out_exists);
    font2c_test_free(&run);
}

/* The release shows no translation: its text must do with ASCII. */
static void font2c_release_check_rejects_a_letter_past_ascii(void **state)
{
    font2c_test_run run = {0};
    font2c_test_leave_stale_output();
    font2c_test_convert_with(&run, "assets/font/charset.txt", "assets/font/font.pbm", "--release-check",
                             "tools/font2c/testdata/captions_czech.h");
    font2c_test_expect_failure(&run, "is not in the release's font");
    font2c_test_free(&run);
}

/* Both tables list the Czech capitals (U+00C1 to U+017D) inside #if MM_DEV
 * and every ASCII glyph ('_', U+005F, sorts last) before it. */
static void font2c_keeps_the_glyphs_past_ascii_out_of_the_release(void **state)
{
    font2c_test_run run = {0};
    font2c_test_convert(&run, "assets/font/charset.txt", "assets/font/font.pbm", NULL);
    assert_int_equal(run.status, 0);
    const char *table = run.out_text;
    for (int t = 0; t < 2; t++) {
        table = strstr(table, "static const unsigned char font_data_");
        assert_non_null(table);
        const char *dev = strstr(table, "#if MM_DEV");
        assert_non_null(dev);
        const char *end = strstr(dev, "#endif");
        assert_non_null(end);
        const char *last_ascii = strstr(table, "U+005F"), *first_czech = strstr(table, "U+00C1");
        const char *last_czech = strstr(table, "U+017D");
        assert_true(last_ascii && last_ascii < dev);
        assert_true(first_czech && first_czech > dev && first_czech < end);
        assert_true(last_czech && last_czech > dev && last_czech < end);
        table = end;
    }
    font2c_test_free(&run);
}

static void font2c_check_rejects_lowercase_on_its_line_and_names_the_capital(void **state)
{
    font2c_test_run run = {0};
    font2c_test_leave_stale_output();
    font2c_test_convert(&run, "assets/font/charset.txt", "assets/font/font.pbm",
                        "tools/font2c/testdata/captions_lowercase.h");
    /* One message a string, for its first offence, counting the rest. */
    font2c_test_expect_failure(&run, "captions_lowercase.h:5: unsupported character 'i' (U+0069); the font "
                                     "has capitals only, write 'I' (U+0049) (and 1 more in this string)\n");
    assert_null(strstr(run.messages, "character 'n'"));
    /* Every string with an offence is reported, not just the first one. */
    font2c_test_expect_failure(&run, "captions_lowercase.h:7: unsupported character 'ž' "
                                     "(U+017E); the font has capitals only, write 'Ž' (U+017D)\n");
    assert_null(strstr(run.messages, ":4:"));
    assert_null(strstr(run.messages, ":6:"));
    font2c_test_free(&run);
}

static void font2c_check_rejects_a_letter_the_font_lacks(void **state)
{
    font2c_test_run run = {0};
    font2c_test_convert(&run, "assets/font/charset.txt", "assets/font/font.pbm",
                        "tools/font2c/testdata/captions_eszett.h");
    font2c_test_expect_failure(&run, "captions_eszett.h:3: unsupported character 'ß' (U+00DF)\n");
    font2c_test_free(&run);
}

static void font2c_check_reads_escapes_before_judging(void **state)
{
    font2c_test_run run = {0};
    font2c_test_convert(&run, "assets/font/charset.txt", "assets/font/font.pbm",
                        "tools/font2c/testdata/captions_escape.h");
    font2c_test_expect_failure(&run, "captions_escape.h:2: unsupported character '\\t' (U+0009)");
    font2c_test_expect_failure(&run, "captions_escape.h:3: unsupported character 'a' (U+0061)");
    font2c_test_free(&run);
}

static void font2c_accepts_a_valid_tiny_font(void **state)
{
    /* The baseline for the malformed fonts below: they differ from it only
     * in what each one breaks. */
    font2c_test_run run = {0};
    font2c_test_convert(&run, "tools/font2c/testdata/tiny_charset.txt", "tools/font2c/testdata/tiny_ok.pbm",
                        NULL);
    assert_string_equal(run.messages, "");
    assert_int_equal(run.status, 0);
    assert_non_null(strstr(run.out_text, "#define FONT_DATA_GLYPH_COUNT 2\n"));
    font2c_test_free(&run);
}

static void font2c_rejects_an_image_of_the_wrong_size(void **state)
{
    font2c_test_run run = {0};
    font2c_test_leave_stale_output();
    font2c_test_convert(&run, "tools/font2c/testdata/tiny_charset.txt",
                        "tools/font2c/testdata/tiny_wrong_size.pbm", NULL);
    font2c_test_expect_failure(&run, "tiny_wrong_size.pbm: image is 18x12, but");
    font2c_test_expect_failure(&run, "which needs 12x12");
    font2c_test_free(&run);
}

static void font2c_rejects_a_bad_pixel_with_its_line(void **state)
{
    font2c_test_run run = {0};
    font2c_test_convert(&run, "tools/font2c/testdata/tiny_charset.txt",
                        "tools/font2c/testdata/tiny_bad_pixel.pbm", NULL);
    font2c_test_expect_failure(&run, "tiny_bad_pixel.pbm:6: unexpected '2' in the raster");
    font2c_test_free(&run);
}

static void font2c_rejects_a_truncated_raster(void **state)
{
    font2c_test_run run = {0};
    font2c_test_convert(&run, "tools/font2c/testdata/tiny_charset.txt",
                        "tools/font2c/testdata/tiny_truncated.pbm", NULL);
    font2c_test_expect_failure(&run, "the raster ends after 132 of 144 pixels");
    font2c_test_free(&run);
}

static void font2c_rejects_ink_in_the_letter_gap(void **state)
{
    font2c_test_run run = {0};
    font2c_test_convert(&run, "tools/font2c/testdata/tiny_charset.txt", "tools/font2c/testdata/tiny_gap.pbm",
                        NULL);
    font2c_test_expect_failure(&run, "tiny_gap.pbm:9: glyph 'A' (U+0041) draws in column 5");
    font2c_test_free(&run);
}

static void font2c_rejects_identical_glyphs(void **state)
{
    font2c_test_run run = {0};
    font2c_test_convert(&run, "tools/font2c/testdata/tiny_charset.txt",
                        "tools/font2c/testdata/tiny_identical.pbm", NULL);
    font2c_test_expect_failure(&run, "glyphs 'A' (U+0041) and 'B' (U+0042) are identical");
    font2c_test_free(&run);
}

static void font2c_rejects_a_binary_pbm(void **state)
{
    font2c_test_run run = {0};
    font2c_test_convert(&run, "tools/font2c/testdata/tiny_charset.txt",
                        "tools/font2c/testdata/tiny_binary.pbm", NULL);
    font2c_test_expect_failure(&run, "tiny_binary.pbm:1: binary PBM (P4)");
    font2c_test_free(&run);
}

static void font2c_refuses_an_incomplete_command_line(void **state)
{
    char *argv[] = {"font2c", "-o", "unused.h", "font.pbm"};
    FILE *err = tmpfile();
    assert_non_null(err);
    assert_int_equal(font2c_main(4, argv, err), 1);
    assert_true(ftell(err) > 0); /* the usage line */
    fclose(err);
    assert_int_equal(access("unused.h", F_OK), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(font2c_converts_the_real_font),
        cmocka_unit_test(font2c_check_accepts_czech_capitals_and_escapes),
        cmocka_unit_test(font2c_check_rejects_lowercase_on_its_line_and_names_the_capital),
        cmocka_unit_test(font2c_check_rejects_a_letter_the_font_lacks),
        cmocka_unit_test(font2c_release_check_rejects_a_letter_past_ascii),
        cmocka_unit_test(font2c_keeps_the_glyphs_past_ascii_out_of_the_release),
        cmocka_unit_test(font2c_check_reads_escapes_before_judging),
        cmocka_unit_test(font2c_accepts_a_valid_tiny_font),
        cmocka_unit_test(font2c_rejects_an_image_of_the_wrong_size),
        cmocka_unit_test(font2c_rejects_a_bad_pixel_with_its_line),
        cmocka_unit_test(font2c_rejects_a_truncated_raster),
        cmocka_unit_test(font2c_rejects_ink_in_the_letter_gap),
        cmocka_unit_test(font2c_rejects_identical_glyphs),
        cmocka_unit_test(font2c_rejects_a_binary_pbm),
        cmocka_unit_test(font2c_refuses_an_incomplete_command_line),
    };
    return cmocka_run_group_tests(tests, font2c_test_setup, font2c_test_teardown);
}
