/* Every embedded shader, exactly as the binary carries it (minified by
 * text2c), must compile as desktop GLSL 3.30 core and as GLSL ES 3.00, the
 * WebGL2 dialect the project keeps to. glslangValidator is Khronos'
 * reference front end (Debian's glslang-tools). */
#include "test_util.h"

#include "shaders.h"

/* Validates one shader as the header's dialect, with `define` (a line, or
 * "") before its source as the renderer puts it. */
static void validate(int index, const char *header, const char *define, const char *label)
{
    const char *name = shader_all_names[index];
    const char *stage = strstr(name, ".vs.") ? "vert" : strstr(name, ".fs.") ? "frag" : 0;
    assert_non_null(stage);
    char path[512];
    snprintf(path, sizeof path, "%s/%s.%s", test_scratch_dir(), name, stage);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "%s%s%s", header, define, shader_all_sources[index]);
    fclose(f);
    static test_run run;
    test_run_command(&run, "glslangValidator %s", path);
    if (run.status != 0)
        print_error("%s as %s %s:\n%s%s\n", name, label, define, run.out, run.err);
    assert_int_equal(run.status, 0);
    remove(path);
}

/* Every shader as it is, and once with each name it tests by #ifdef
 * defined (the renderer's program variants). */
static void validate_all(const char *header, const char *label)
{
    for (int i = 0; i < shader_all_count; i++) {
        validate(i, header, "", label);
        for (const char *at = shader_all_sources[i]; (at = strstr(at, "#ifdef ")) != 0; at++) {
            char define[80];
            snprintf(define, sizeof define, "#define %.*s\n", (int)strcspn(at + 7, "\n"), at + 7);
            validate(i, header, define, label);
        }
    }
}

static void shaders_compile_as_glsl_330_core(void **state)
{
    validate_all("#version 330 core\n", "GLSL 3.30 core");
}

static void shaders_compile_as_glsl_es_300(void **state)
{
    validate_all("#version 300 es\nprecision highp float;\nprecision highp int;\nprecision highp sampler3D;\n"
                 "precision highp sampler2DShadow;\n", "GLSL ES 3.00");
}

static void minified_shaders_keep_no_comments(void **state)
{
    assert_true(shader_all_count >= 6);
    for (int i = 0; i < shader_all_count; i++) {
        assert_null(strstr(shader_all_sources[i], "//"));
        assert_null(strstr(shader_all_sources[i], "/*"));
        assert_null(strstr(shader_all_sources[i], "\n\n"));
        assert_null(strstr(shader_all_sources[i], "  "));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(shaders_compile_as_glsl_330_core),
        cmocka_unit_test(shaders_compile_as_glsl_es_300),
        cmocka_unit_test(minified_shaders_keep_no_comments),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
