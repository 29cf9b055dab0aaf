/* Tests of the .ggr reader, of ggr2c and, through them, of gradient_sample
   against samples taken with GIMP itself (testdata/gimp_samples.txt, made
   by testdata/make_references.sh). Run from the repository root, as
   `make test` does. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <glob.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ggr.h"
#include "gradients.h" /* build/gen: the header ggr2c made from assets/gradients */

#define GIMP_DATA "/usr/share/gimp/2.0/gradients"
/* Debian bookworm's gimp-data: 70 gradients plus 8 obsolete flags. */
#define GIMP_DATA_COUNT 78
#define TESTDATA "tools/ggr2c/testdata"
#define REFERENCE TESTDATA "/gimp_samples.txt"
#define ASSETS "assets/gradients"
/* Largest difference from GIMP allowed per channel: a tenth of an 8-bit
   level. The stored data is exact to 7.6e-6 and the arithmetic is float. */
#define GIMP_TOLERANCE (0.1 / 255)
#define BLEND_COUNT 6
#define COLORING_COUNT 3
#define PATH_MAX_LENGTH 1024
#define PROBE_SAMPLES 100

static ggr_gradient parsed; /* large: static, not on the stack */

/* ------------------------------------------------------------ helpers */

static size_t find_files(glob_t *found, const char *pattern, const char *second_pattern)
{
    memset(found, 0, sizeof *found);
    glob(pattern, 0, NULL, found);
    if (second_pattern)
        glob(second_pattern, GLOB_APPEND, NULL, found);
    return found->gl_pathc;
}

static void load_or_fail(const char *path, ggr_gradient *out)
{
    char error[GGR_ERROR_MAX];
    if (!ggr_load_file(path, out, error)) {
        print_error("%s\n", error);
        fail();
    }
}

static bool exists(const char *path)
{
    return access(path, F_OK) == 0;
}

static char *make_temporary_folder(void)
{
    static char folder[] = "/tmp/ggr_test_XXXXXX";
    strcpy(folder, "/tmp/ggr_test_XXXXXX");
    assert_non_null(mkdtemp(folder));
    return folder;
}

static void remove_folder(const char *folder)
{
    char command[PATH_MAX_LENGTH];
    snprintf(command, sizeof command, "rm -rf '%s'", folder);
    assert_int_equal(system(command), 0);
}

/* ------------------------------------------------------------ GIMP's own files */

static void ggr_parses_every_gimp_data_gradient(void **state)
{
    glob_t found;
    size_t count = find_files(&found, GIMP_DATA "/*.ggr", GIMP_DATA "/*/*.ggr");
    if (count < GIMP_DATA_COUNT) {
        print_error("found %zu gradients under " GIMP_DATA ", expected %d (is gimp-data "
                    "installed?)\n",
                    count, GIMP_DATA_COUNT);
        fail();
    }
    int failures = 0;
    for (size_t i = 0; i < count; i++) {
        char error[GGR_ERROR_MAX];
        if (!ggr_load_file(found.gl_pathv[i], &parsed, error)) {
            print_error("%s\n", error);
            failures++;
        }
    }
    globfree(&found);
    assert_int_equal(failures, 0);
}

/* Walks the reference file: for each "gradient FILE" block, loads FILE and
   calls check for every "x r g b a" line. Returns the number of blocks. */
typedef struct reference_walk {
    double worst;             /* largest channel difference seen */
    char worst_where[PATH_MAX_LENGTH];
    int samples;
    int blocks_from_gimp_data;
    bool blends[BLEND_COUNT];
    bool colorings[COLORING_COUNT];
    bool old_form, new_form, context_colors;
    char paths[256][PATH_MAX_LENGTH];
    int block_count;
} reference_walk;

static void walk_references(reference_walk *walk)
{
    memset(walk, 0, sizeof *walk);
    FILE *file = fopen(REFERENCE, "r");
    if (!file) {
        print_error("cannot open " REFERENCE " (run the tests from the repository root)\n");
        fail();
    }
    char line[PATH_MAX_LENGTH];
    gradient runtime = { 0 };
    while (fgets(line, sizeof line, file)) {
        line[strcspn(line, "\n")] = '\0';
        if (line[0] == '#' || !line[0])
            continue;
        if (strncmp(line, "gradient ", 9) == 0) {
            const char *path = line + 9;
            load_or_fail(path, &parsed);
            runtime = ggr_runtime(&parsed);
            assert_true(walk->block_count < 256);
            snprintf(walk->paths[walk->block_count++], PATH_MAX_LENGTH, "%s", path);
            if (strncmp(path, GIMP_DATA "/", strlen(GIMP_DATA "/")) == 0)
                walk->blocks_from_gimp_data++;
            for (int s = 0; s < parsed.segment_count; s++) {
                walk->blends[parsed.segments[s].blend] = true;
                walk->colorings[parsed.segments[s].coloring] = true;
            }
            walk->old_form |= parsed.field_count == 13;
            walk->new_form |= parsed.field_count == 15;
            walk->context_colors |= parsed.context_color_line != 0;
            continue;
        }
        assert_non_null(runtime.segments); /* samples before any "gradient" line */
        float x;
        double want[4];
        if (sscanf(line, "%f %lf %lf %lf %lf", &x, &want[0], &want[1], &want[2], &want[3]) != 5) {
            print_error(REFERENCE ": bad line '%s'\n", line);
            fail();
        }
        float got[4];
        gradient_sample(&runtime, x, got);
        walk->samples++;
        for (int c = 0; c < 4; c++) {
            double difference = fabs(got[c] - want[c]);
            if (difference > walk->worst) {
                walk->worst = difference;
                snprintf(walk->worst_where, sizeof walk->worst_where,
                         "%s at x=%.9g channel %d: got %.7f, GIMP %.7f",
                         walk->paths[walk->block_count - 1], (double)x, c, (double)got[c],
                         want[c]);
            }
        }
    }
    fclose(file);
}

static void ggr_samples_match_gimp(void **state)
{
    static reference_walk walk;
    walk_references(&walk);
    print_message("%d samples of %d gradients; largest difference from GIMP %.2g (%s)\n",
                  walk.samples, walk.block_count, walk.worst, walk.worst_where);
    if (walk.worst > GIMP_TOLERANCE) {
        print_error("differs from GIMP by more than %.2g: %s\n"
                    "(if a .ggr changed on purpose, rerun "
                    "tools/ggr2c/testdata/make_references.sh)\n",
                    GIMP_TOLERANCE, walk.worst_where);
        fail();
    }
    assert_true(walk.blocks_from_gimp_data >= GIMP_DATA_COUNT);
}

/* Every shipped and every synthetic gradient has GIMP's samples, and
   together they use every blending function, colouring type and form. */
static void ggr_references_cover_every_file_blend_and_coloring(void **state)
{
    static reference_walk walk;
    walk_references(&walk);
    glob_t found;
    size_t count = find_files(&found, ASSETS "/*.ggr", TESTDATA "/*.ggr");
    assert_true(count > 0);
    for (size_t i = 0; i < count; i++) {
        bool sampled = false;
        for (int b = 0; b < walk.block_count; b++)
            sampled |= strcmp(walk.paths[b], found.gl_pathv[i]) == 0;
        if (!sampled) {
            print_error("%s has no GIMP samples in " REFERENCE
                        ": rerun tools/ggr2c/testdata/make_references.sh\n",
                        found.gl_pathv[i]);
            fail();
        }
    }
    globfree(&found);
    for (int b = 0; b < BLEND_COUNT; b++)
        if (!walk.blends[b]) {
            print_error("no reference uses blend type %d\n", b);
            fail();
        }
    for (int c = 0; c < COLORING_COUNT; c++)
        if (!walk.colorings[c]) {
            print_error("no reference uses coloring type %d\n", c);
            fail();
        }
    assert_true(walk.old_form);
    assert_true(walk.new_form);
    assert_true(walk.context_colors);
}

/* ------------------------------------------------------------ the reader */

static void ggr_reads_both_line_forms_and_the_old_header(void **state)
{
    load_or_fail(TESTDATA "/old_format.ggr", &parsed);
    assert_int_equal(parsed.field_count, 13);
    assert_string_equal(parsed.name, "");
    assert_int_equal(parsed.segment_count, 1);
    load_or_fail(TESTDATA "/endpoint_types.ggr", &parsed);
    assert_int_equal(parsed.field_count, 15);
    assert_string_equal(parsed.name, "MM test endpoint types");
    assert_int_equal(parsed.segment_count, 4);
}

/* Fixed colours are ignored where a segment end follows the context. */
static void ggr_resolves_endpoint_colours_to_gimps_defaults(void **state)
{
    load_or_fail(TESTDATA "/endpoint_types.ggr", &parsed);
    const uint16_t black[4] = { 0, 0, 0, GRADIENT_COLOR_ONE };
    const uint16_t white[4] = { GRADIENT_COLOR_ONE, GRADIENT_COLOR_ONE, GRADIENT_COLOR_ONE,
                                GRADIENT_COLOR_ONE };
    const uint16_t clear_black[4] = { 0, 0, 0, 0 };
    const uint16_t clear_white[4] = { GRADIENT_COLOR_ONE, GRADIENT_COLOR_ONE, GRADIENT_COLOR_ONE, 0 };
    assert_memory_equal(parsed.segments[0].rgba[0], black, sizeof black);       /* foreground */
    assert_memory_equal(parsed.segments[0].rgba[1], white, sizeof white);       /* background */
    assert_memory_equal(parsed.segments[1].rgba[0], clear_black, sizeof black); /* fg clear */
    assert_memory_equal(parsed.segments[1].rgba[1], clear_white, sizeof white); /* bg clear */
    assert_int_not_equal(parsed.context_color_line, 0);
}

typedef struct malformed_case {
    const char *file;
    int line;
    const char *says;
} malformed_case;

static void ggr_rejects_malformed_files_with_file_and_line(void **state)
{
    static const malformed_case cases[] = {
        { "empty.ggr", 1, "file ends" },
        { "not_a_gradient.ggr", 1, "not a GIMP gradient" },
        { "bad_count.ggr", 3, "bad segment count 'two'" },
        { "zero_count.ggr", 3, "bad segment count '0'" },
        { "truncated.ggr", 6, "file ends before segment 3 of the 3 announced on line 3" },
        { "count_too_small.ggr", 5, "text after the 1 segments" },
        { "truncated_line.ggr", 5, "has 6 fields" },
        { "fourteen_fields.ggr", 4, "has 14 fields" },
        { "bad_number.ggr", 5, "right red '0.0x0000' is not a number" },
        { "nan_color.ggr", 4, "left red 'nan' is not a number" },
        { "color_out_of_range.ggr", 4, "outside 0..1" },
        { "bad_blend.ggr", 5, "blend type '6'" },
        { "bad_coloring.ggr", 4, "coloring type '3'" },
        { "bad_color_type.ggr", 4, "right colour type '5'" },
        { "out_of_order.ggr", 5, "positions out of order" },
        { "gap.ggr", 5, "segment 2 starts at 0.600000 but segment 1 ends at 0.500000" },
        { "not_from_zero.ggr", 4, "starts at 0.100000, not at 0" },
        { "not_to_one.ggr", 5, "ends at 0.900000, not at 1" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        char path[PATH_MAX_LENGTH], prefix[PATH_MAX_LENGTH + 16], error[GGR_ERROR_MAX];
        snprintf(path, sizeof path, TESTDATA "/malformed/%s", cases[i].file);
        assert_true(exists(path));
        snprintf(prefix, sizeof prefix, "%s:%d: ", path, cases[i].line);
        bool accepted = ggr_load_file(path, &parsed, error);
        if (accepted || strncmp(error, prefix, strlen(prefix)) != 0 ||
            !strstr(error, cases[i].says)) {
            print_error("%s: %s; want '%s...%s'\n", cases[i].file,
                        accepted ? "accepted" : error, prefix, cases[i].says);
            fail();
        }
    }
}

static void ggr_names_symbols_after_file_names(void **state)
{
    char symbol[GGR_SYMBOL_MAX];
    assert_true(ggr_symbol_name("assets/gradients/terrain_rock_snow.ggr", symbol));
    assert_string_equal(symbol, "terrain_rock_snow");
    assert_true(ggr_symbol_name(GIMP_DATA "/Abstract_1.ggr", symbol));
    assert_string_equal(symbol, "abstract_1");
    assert_true(ggr_symbol_name("some/dir/Sky-Winter 2.ggr", symbol));
    assert_string_equal(symbol, "sky_winter_2");
    assert_false(ggr_symbol_name("assets/gradients/.ggr", symbol));
}

/* ------------------------------------------------------------ ggr2c */

/* The header the build made from assets/gradients holds exactly what the
   reader makes of those files, in file-name order. */
static void ggr2c_header_matches_parsing_the_assets(void **state)
{
    glob_t found;
    size_t count = find_files(&found, ASSETS "/*.ggr", NULL);
    assert_int_equal(count, GRADIENT_COUNT);
    for (size_t id = 0; id < count; id++) {
        char symbol[GGR_SYMBOL_MAX];
        assert_true(ggr_symbol_name(found.gl_pathv[id], symbol));
        assert_string_equal(gradient_table_names[id], symbol);
        load_or_fail(found.gl_pathv[id], &parsed);
        const gradient *compiled = gradient_table[id];
        assert_int_equal(compiled->segment_count, parsed.segment_count);
        assert_memory_equal(compiled->segments, parsed.segments,
                            sizeof *parsed.segments * (size_t)parsed.segment_count);
        gradient direct = ggr_runtime(&parsed);
        for (int i = 0; i <= PROBE_SAMPLES; i++) {
            float a[4], b[4];
            gradient_sample(compiled, (float)i / PROBE_SAMPLES, a);
            gradient_sample(&direct, (float)i / PROBE_SAMPLES, b);
            assert_memory_equal(a, b, sizeof a);
        }
    }
    globfree(&found);
    /* The named objects are the table's entries. */
    assert_ptr_equal(gradient_table[GRADIENT_ID_TERRAIN_ROCK_SNOW], &gradient_terrain_rock_snow);
}

static int run_tool(const char *output, const char *const *inputs, int input_count,
                    char *messages, size_t messages_size)
{
    char *argv[512];
    int argc = 0;
    argv[argc++] = "ggr2c";
    argv[argc++] = "-o";
    argv[argc++] = (char *)output;
    for (int i = 0; i < input_count && argc < 511; i++)
        argv[argc++] = (char *)inputs[i];
    argv[argc] = NULL;
    FILE *err = tmpfile();
    assert_non_null(err);
    int status = ggr_tool_run(argc, argv, err);
    rewind(err);
    size_t length = fread(messages, 1, messages_size - 1, err);
    messages[length] = '\0';
    fclose(err);
    return status;
}

static void ggr2c_failure_leaves_no_output(void **state)
{
    char *folder = make_temporary_folder();
    char output[PATH_MAX_LENGTH], temporary[PATH_MAX_LENGTH + 8], messages[4096];
    snprintf(output, sizeof output, "%s/gradients.h", folder);
    snprintf(temporary, sizeof temporary, "%s.tmp", output);

    const char *good[] = { TESTDATA "/blend_functions.ggr" };
    assert_int_equal(run_tool(output, good, 1, messages, sizeof messages), 0);
    assert_true(exists(output));

    /* A later bad run must not leave the earlier header looking current. */
    const char *bad[] = { TESTDATA "/blend_functions.ggr", TESTDATA "/malformed/gap.ggr" };
    assert_int_equal(run_tool(output, bad, 2, messages, sizeof messages), 1);
    assert_false(exists(output));
    assert_false(exists(temporary));
    assert_non_null(strstr(messages, TESTDATA "/malformed/gap.ggr:5: "));

    const char *missing[] = { TESTDATA "/no_such_file.ggr" };
    assert_int_equal(run_tool(output, missing, 1, messages, sizeof messages), 1);
    assert_false(exists(output));
    assert_non_null(strstr(messages, TESTDATA "/no_such_file.ggr: cannot open"));

    assert_int_equal(run_tool(output, NULL, 0, messages, sizeof messages), 2);
    assert_non_null(strstr(messages, "usage"));
    remove_folder(folder);
}

static void ggr2c_rejects_clashing_and_reserved_names(void **state)
{
    char *folder = make_temporary_folder();
    char output[PATH_MAX_LENGTH], copy[PATH_MAX_LENGTH], command[3 * PATH_MAX_LENGTH];
    char messages[4096];
    snprintf(output, sizeof output, "%s/gradients.h", folder);

    const char *twice[] = { TESTDATA "/blend_functions.ggr", TESTDATA "/blend_functions.ggr" };
    assert_int_equal(run_tool(output, twice, 2, messages, sizeof messages), 1);
    assert_non_null(strstr(messages, "clash"));

    /* gradient_zero_width_segments would be both a gradient and the
       segment array of gradient_zero_width. */
    snprintf(copy, sizeof copy, "%s/zero_width_segments.ggr", folder);
    snprintf(command, sizeof command, "cp " TESTDATA "/zero_width.ggr '%s'", copy);
    assert_int_equal(system(command), 0);
    const char *shadowing[] = { TESTDATA "/zero_width.ggr", copy };
    assert_int_equal(run_tool(output, shadowing, 2, messages, sizeof messages), 1);
    assert_non_null(strstr(messages, "clash"));

    snprintf(copy, sizeof copy, "%s/sample.ggr", folder);
    snprintf(command, sizeof command, "cp " TESTDATA "/zero_width.ggr '%s'", copy);
    assert_int_equal(system(command), 0);
    const char *reserved[] = { copy };
    assert_int_equal(run_tool(output, reserved, 1, messages, sizeof messages), 1);
    assert_non_null(strstr(messages, "gradient_sample"));
    assert_false(exists(output));
    remove_folder(folder);
}

/* The header for every gradient we have compiles warning-free on its own
   and, compiled into a separate program, samples exactly like the reader. */
static void ggr2c_header_compiles_and_samples_like_the_reader(void **state)
{
    glob_t found;
    size_t count = find_files(&found, GIMP_DATA "/*.ggr", GIMP_DATA "/*/*.ggr");
    glob(TESTDATA "/*.ggr", GLOB_APPEND, NULL, &found);
    glob(ASSETS "/*.ggr", GLOB_APPEND, NULL, &found);
    count = found.gl_pathc;
    assert_true(count >= GIMP_DATA_COUNT);

    char *folder = make_temporary_folder();
    char header[PATH_MAX_LENGTH], probe[PATH_MAX_LENGTH], messages[4096];
    snprintf(header, sizeof header, "%s/gradients.h", folder);
    assert_int_equal(run_tool(header, (const char *const *)found.gl_pathv, (int)count, messages,
                              sizeof messages),
                     0);

    snprintf(probe, sizeof probe, "%s/probe.c", folder);
    FILE *source = fopen(probe, "w");
    assert_non_null(source);
    fprintf(source,
            "#include <stdio.h>\n"
            "#include \"gradients.h\"\n"
            "int main(void)\n{\n"
            "    for (int id = 0; id < GRADIENT_COUNT; id++) {\n"
            "        printf(\"gradient %%s\\n\", gradient_table_names[id]);\n"
            "        for (int i = 0; i <= %d; i++) {\n"
            "            float rgba[4];\n"
            "            gradient_sample(gradient_table[id], (float)i / %d, rgba);\n"
            "            printf(\"%%a %%a %%a %%a\\n\", rgba[0], rgba[1], rgba[2], rgba[3]);\n"
            "        }\n    }\n    return 0;\n}\n",
            PROBE_SAMPLES, PROBE_SAMPLES);
    fclose(source);

    const char *cc = getenv("CC") ? getenv("CC") : "cc";
    char command[4 * PATH_MAX_LENGTH];
    snprintf(command, sizeof command,
             "%s -std=c11 -D_POSIX_C_SOURCE=200809L -Wall -Wextra -Wshadow -Werror -O2 "
             "-DMM_DEV=1 -Isrc -I'%s' -o '%s/probe' '%s' src/gen/gradient.c -lm 2>&1 && '%s/probe'",
             cc, folder, folder, probe, folder);
    FILE *run = popen(command, "r");
    assert_non_null(run);
    char line[PATH_MAX_LENGTH];
    int id = -1, sample = 0, compared = 0;
    gradient direct = { 0 };
    while (fgets(line, sizeof line, run)) {
        if (strncmp(line, "gradient ", 9) == 0) {
            id++;
            assert_true(id < (int)count);
            char symbol[GGR_SYMBOL_MAX];
            assert_true(ggr_symbol_name(found.gl_pathv[id], symbol));
            line[strcspn(line, "\n")] = '\0';
            assert_string_equal(line + 9, symbol);
            load_or_fail(found.gl_pathv[id], &parsed);
            direct = ggr_runtime(&parsed);
            sample = 0;
            continue;
        }
        float compiled[4], read[4];
        if (id < 0 || sscanf(line, "%a %a %a %a", &compiled[0], &compiled[1], &compiled[2],
                             &compiled[3]) != 4) {
            print_error("probe: %s", line); /* a compiler message, most likely */
            fail();
        }
        gradient_sample(&direct, (float)sample++ / PROBE_SAMPLES, read);
        assert_memory_equal(compiled, read, sizeof read);
        compared++;
    }
    assert_int_equal(pclose(run), 0);
    assert_int_equal(id + 1, (int)count);
    assert_int_equal(compared, (int)count * (PROBE_SAMPLES + 1));
    globfree(&found);
    remove_folder(folder);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ggr_parses_every_gimp_data_gradient),
        cmocka_unit_test(ggr_samples_match_gimp),
        cmocka_unit_test(ggr_references_cover_every_file_blend_and_coloring),
        cmocka_unit_test(ggr_reads_both_line_forms_and_the_old_header),
        cmocka_unit_test(ggr_resolves_endpoint_colours_to_gimps_defaults),
        cmocka_unit_test(ggr_rejects_malformed_files_with_file_and_line),
        cmocka_unit_test(ggr_names_symbols_after_file_names),
        cmocka_unit_test(ggr2c_header_matches_parsing_the_assets),
        cmocka_unit_test(ggr2c_failure_leaves_no_output),
        cmocka_unit_test(ggr2c_rejects_clashing_and_reserved_names),
        cmocka_unit_test(ggr2c_header_compiles_and_samples_like_the_reader),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
