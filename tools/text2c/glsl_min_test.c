/* The GLSL minifier: the same program in fewer bytes. Whether the output
 * still compiles is tests/shader_test's job (glslangValidator on the real
 * shaders); here, what it keeps, what it renames and how. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "glsl_min.h"

/* Minifies COUNT sources given as strings; the results replace them. */
static void minify(int count, char **texts, const char *const *sources)
{
    size_t lengths[8];
    for (int i = 0; i < count; i++) {
        lengths[i] = strlen(sources[i]);
        texts[i] = malloc(lengths[i] + 1);
        memcpy(texts[i], sources[i], lengths[i] + 1);
    }
    assert_true(glsl_minify(texts, lengths, count));
    for (int i = 0; i < count; i++)
        texts[i][lengths[i]] = 0;
}

static void release(int count, char **texts)
{
    for (int i = 0; i < count; i++)
        free(texts[i]);
}

/* One source minified on its own must come out as EXPECTED. */
static void assert_minified(const char *source, const char *expected)
{
    char *text;
    minify(1, &text, &source);
    assert_string_equal(text, expected);
    release(1, &text);
}

static void varyings_match_across_stages_and_uniforms_keep_their_names(void **state)
{
    const char *const sources[] = {
        "in vec3 a_position;\nout float v_depth; // depth\nuniform mat4 u_matrix;\n"
        "void main()\n{\n    v_depth = a_position.z * 0.50;\n    gl_Position = u_matrix * vec4(a_position, 1.0);\n}\n",
        "in float v_depth;\nout vec4 o_color;\n/* the depth as grey */\nvoid main() { o_color = vec4(v_depth); }\n",
    };
    char *texts[2];
    minify(2, texts, sources);
    /* v_depth is used most (4 times) and gets the first short name. */
    assert_string_equal(texts[0], "in vec3 b;out float a;uniform mat4 u_matrix;"
                                  "void main(){a=b.z*.5;gl_Position=u_matrix*vec4(b,1.);}\n");
    assert_string_equal(texts[1], "in float a;out vec4 c;void main(){c=vec4(a);}\n");
    release(2, texts);
}

static void blanks_stay_where_tokens_would_join(void **state)
{
    assert_minified("float f(float x) { return x - -x + 1.0; }\nfloat g() { return 0.50; }\n",
                    "float b(float a){return a- -a+1.;}float c(){return .5;}\n");
}

static void swizzles_are_not_names(void **state)
{
    assert_minified("void main() { vec4 x = vec4(1.0); float y = x.x + x.y; }",
                    "void main(){vec4 a=vec4(1.);float b=a.x+a.y;}\n");
}

static void every_name_of_a_declaration_list_is_renamed(void **state)
{
    assert_minified("void main() { float first = 1.0, second = first * 2.0; }",
                    "void main(){float a=1.,b=a*2.;}\n");
}

static void floats_lose_only_needless_digits(void **state)
{
    const char *const sources[] = {"float a = 0.0; float b = 2.50; float c = 1.0e-3; float d = 300.0; int e = 10;"};
    char *texts[1];
    minify(1, texts, sources);
    assert_non_null(strstr(texts[0], "=0.;"));
    assert_non_null(strstr(texts[0], "=2.5;"));
    assert_non_null(strstr(texts[0], "=1.0e-3;"));
    assert_non_null(strstr(texts[0], "=300.;"));
    assert_non_null(strstr(texts[0], "=10;"));
    release(1, texts);
}

static void preprocessor_lines_are_kept_whole(void **state)
{
    assert_minified("#define SCALE 2.0\nvoid main() {}\n",
                    "#define SCALE 2.0\nvoid main(){}\n");
}

static void preprocessor_lines_after_code_start_a_line(void **state)
{
    assert_minified("uniform float u_a;\n#ifdef B\nuniform float u_b;\n#endif\nvoid main() {}\n",
                    "uniform float u_a;\n#ifdef B\nuniform float u_b;\n#endif\nvoid main(){}\n");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(varyings_match_across_stages_and_uniforms_keep_their_names),
        cmocka_unit_test(blanks_stay_where_tokens_would_join),
        cmocka_unit_test(swizzles_are_not_names),
        cmocka_unit_test(every_name_of_a_declaration_list_is_renamed),
        cmocka_unit_test(floats_lose_only_needless_digits),
        cmocka_unit_test(preprocessor_lines_are_kept_whole),
        cmocka_unit_test(preprocessor_lines_after_code_start_a_line),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
