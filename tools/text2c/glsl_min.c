/* glsl_min.c — shrinks GLSL sources for the release without changing what
 * they compute (see glsl_min.h). */
#include "glsl_min.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#define GLSL_MIN_MAX_NAMES 512
#define GLSL_MIN_NAME_BYTES 64

/* Types that start a declaration: the identifier after one is declared. */
static const char *const glsl_min_types[] = {
    "void", "bool", "int", "uint", "float", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "uvec2", "uvec3",
    "uvec4", "bvec2", "bvec3", "bvec4", "mat2", "mat3", "mat4", "sampler2D", "sampler3D", "samplerCube",
    "sampler2DShadow", "sampler2DArray", "isampler2D", "usampler2D",
};

/* Two-character operators: two punctuation tokens that would join into one
 * keep a blank between them. */
static const char *const glsl_min_operators[] = {
    "++", "--", "<=", ">=", "==", "!=", "&&", "||", "^^", "<<", ">>", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=",
};

/* Short names that are GLSL keywords. */
static const char *const glsl_min_keywords[] = {"do", "if", "in", "out", "for", "int"};

typedef struct glsl_min_token {
    const char *start;
    size_t length;
} glsl_min_token;

typedef struct glsl_min_name {
    char old_name[GLSL_MIN_NAME_BYTES];
    char new_name[8];
    int uses;
    int first_use;
} glsl_min_name;

typedef struct glsl_min_state {
    glsl_min_name names[GLSL_MIN_MAX_NAMES];
    int name_count;
    int token_counter;
} glsl_min_state;

static int glsl_min_is_word_char(char c)
{
    return isalnum((unsigned char)c) || c == '_';
}

static int glsl_min_in_list(const char *const *list, size_t count, const char *text, size_t length)
{
    for (size_t i = 0; i < count; i++)
        if (strlen(list[i]) == length && memcmp(list[i], text, length) == 0)
            return 1;
    return 0;
}

#define GLSL_MIN_COUNT(array) (sizeof(array) / sizeof((array)[0]))

static int glsl_min_is_type(glsl_min_token t)
{
    return glsl_min_in_list(glsl_min_types, GLSL_MIN_COUNT(glsl_min_types), t.start, t.length);
}

static int glsl_min_is_identifier(glsl_min_token t)
{
    return t.length > 0 && (isalpha((unsigned char)t.start[0]) || t.start[0] == '_');
}

/* Splits SOURCE into tokens, skipping blanks and comments. A preprocessor
 * line is one token that ends with its newline. */
static size_t glsl_min_tokenize(const char *source, size_t length, glsl_min_token *tokens, size_t capacity)
{
    size_t count = 0, i = 0;
    int line_start = 1;
    while (i < length && count < capacity) {
        char c = source[i];
        if (c == '\n') {
            line_start = 1;
            i++;
        } else if (isspace((unsigned char)c)) {
            i++;
        } else if (c == '/' && i + 1 < length && source[i + 1] == '/') {
            while (i < length && source[i] != '\n')
                i++;
        } else if (c == '/' && i + 1 < length && source[i + 1] == '*') {
            i += 2;
            while (i + 1 < length && !(source[i] == '*' && source[i + 1] == '/'))
                i++;
            i += 2;
        } else {
            size_t start = i;
            if (c == '#' && line_start) {
                while (i < length && source[i] != '\n')
                    i++;
                if (i < length)
                    i++;
            } else if (glsl_min_is_word_char(c) || (c == '.' && i + 1 < length && isdigit((unsigned char)source[i + 1]))) {
                /* Identifiers and numbers; an exponent may carry a sign. */
                int number = isdigit((unsigned char)c) || c == '.';
                while (i < length && (glsl_min_is_word_char(source[i]) || (number && source[i] == '.') ||
                                      (number && (source[i] == '+' || source[i] == '-') &&
                                       (source[i - 1] == 'e' || source[i - 1] == 'E'))))
                    i++;
            } else if (i + 1 < length &&
                       glsl_min_in_list(glsl_min_operators, GLSL_MIN_COUNT(glsl_min_operators), source + i, 2)) {
                i += 2;
            } else {
                i++;
            }
            line_start = source[i - 1] == '\n';
            tokens[count].start = source + start;
            tokens[count].length = i - start;
            count++;
        }
    }
    return count;
}

static glsl_min_name *glsl_min_find(glsl_min_state *state, glsl_min_token t)
{
    for (int i = 0; i < state->name_count; i++)
        if (strlen(state->names[i].old_name) == t.length && memcmp(state->names[i].old_name, t.start, t.length) == 0)
            return &state->names[i];
    return 0;
}

/* Names the C code looks up (uniforms, u_*), the entry point and the
 * built-ins keep their names. */
static int glsl_min_may_rename(glsl_min_token t)
{
    if (t.length >= GLSL_MIN_NAME_BYTES)
        return 0;
    if (t.length >= 2 && t.start[0] == 'u' && t.start[1] == '_')
        return 0;
    if (t.length >= 3 && memcmp(t.start, "gl_", 3) == 0)
        return 0;
    return !(t.length == 4 && memcmp(t.start, "main", 4) == 0);
}

static void glsl_min_declare(glsl_min_state *state, glsl_min_token t)
{
    if (!glsl_min_may_rename(t) || glsl_min_find(state, t) || state->name_count == GLSL_MIN_MAX_NAMES)
        return;
    glsl_min_name *name = &state->names[state->name_count++];
    memcpy(name->old_name, t.start, t.length);
    name->old_name[t.length] = 0;
    name->uses = 0;
    name->first_use = state->token_counter;
}

/* Declared names: the identifier after a type, and after a comma at the
 * same bracket depth as the declaration that type started. */
static void glsl_min_collect(glsl_min_state *state, const glsl_min_token *tokens, size_t count)
{
    int depth = 0, declaration_depth = -1;
    for (size_t i = 0; i < count; i++, state->token_counter++) {
        glsl_min_token t = tokens[i];
        char c = t.length == 1 ? t.start[0] : 0;
        if (c == '(')
            depth++;
        else if (c == ')')
            depth--;
        if (c == ';' || c == '{' || c == '}' || depth < declaration_depth)
            declaration_depth = -1;
        int after_dot = i > 0 && tokens[i - 1].length == 1 && tokens[i - 1].start[0] == '.';
        if (!glsl_min_is_identifier(t) || after_dot || glsl_min_is_type(t))
            continue;
        int after_type = i > 0 && glsl_min_is_type(tokens[i - 1]);
        int after_comma = i > 0 && tokens[i - 1].length == 1 && tokens[i - 1].start[0] == ',' &&
                          declaration_depth == depth;
        if (after_type) {
            declaration_depth = depth;
            glsl_min_declare(state, t);
        } else if (after_comma) {
            glsl_min_declare(state, t);
        }
    }
}

static void glsl_min_count_uses(glsl_min_state *state, const glsl_min_token *tokens, size_t count)
{
    for (size_t i = 0; i < count; i++) {
        int after_dot = i > 0 && tokens[i - 1].length == 1 && tokens[i - 1].start[0] == '.';
        glsl_min_name *name = after_dot ? 0 : glsl_min_find(state, tokens[i]);
        if (name)
            name->uses++;
    }
}

/* The Nth short name: a..z, A..Z, then two characters. */
static void glsl_min_short_name(int n, char *out)
{
    static const char letters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
    if (n < 52) {
        out[0] = letters[n];
        out[1] = 0;
    } else {
        n -= 52;
        out[0] = letters[(n / 62) % 52];
        out[1] = "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"[n % 62];
        out[2] = 0;
    }
}

/* True when CANDIDATE is an identifier some source keeps (a built-in, a
 * uniform, a keyword). */
static int glsl_min_taken(const glsl_min_state *state, glsl_min_token *const *tokens, const size_t *counts,
                          int sources, const char *candidate)
{
    size_t length = strlen(candidate);
    if (glsl_min_in_list(glsl_min_keywords, GLSL_MIN_COUNT(glsl_min_keywords), candidate, length))
        return 1;
    for (int s = 0; s < sources; s++)
        for (size_t i = 0; i < counts[s]; i++)
            if (tokens[s][i].length == length && memcmp(tokens[s][i].start, candidate, length) == 0)
                return 1;
    for (int i = 0; i < state->name_count; i++)
        if (strcmp(state->names[i].new_name, candidate) == 0)
            return 1;
    return 0;
}

static int glsl_min_by_uses(const void *a, const void *b)
{
    const glsl_min_name *x = a, *y = b;
    if (x->uses != y->uses)
        return y->uses - x->uses;
    return x->first_use - y->first_use;
}

/* "1.0" -> "1.", "0.25" -> ".25": the same float in fewer characters. */
static size_t glsl_min_float(const glsl_min_token t, char *out)
{
    const char *dot = memchr(t.start, '.', t.length);
    int plain = dot != 0;
    for (size_t i = 0; plain && i < t.length; i++)
        plain = isdigit((unsigned char)t.start[i]) || t.start + i == dot;
    if (!plain) {
        memcpy(out, t.start, t.length);
        return t.length;
    }
    size_t end = t.length;
    while (end > (size_t)(dot - t.start) + 1 && t.start[end - 1] == '0')
        end--;
    size_t begin = 0;
    if (dot - t.start == 1 && t.start[0] == '0' && end > 2)
        begin = 1;
    memcpy(out, t.start + begin, end - begin);
    return end - begin;
}

static int glsl_min_needs_blank(glsl_min_token previous, glsl_min_token next)
{
    char a = previous.start[previous.length - 1], b = next.start[0];
    if (previous.start[0] == '#')
        return 0;
    if (glsl_min_is_word_char(a) && glsl_min_is_word_char(b))
        return 1;
    /* A number after a word or a number: "return .5", not "return.5". */
    if (glsl_min_is_word_char(a) && b == '.' && next.length > 1 && isdigit((unsigned char)next.start[1]))
        return 1;
    if (a == '.' && glsl_min_is_word_char(b) && isdigit((unsigned char)previous.start[0]))
        return 1;
    char pair[2] = {a, b};
    return glsl_min_in_list(glsl_min_operators, GLSL_MIN_COUNT(glsl_min_operators), pair, 2);
}

int glsl_minify(char **texts, size_t *lengths, int count)
{
    glsl_min_token *tokens[GLSL_MIN_MAX_SOURCES];
    size_t token_counts[GLSL_MIN_MAX_SOURCES];
    if (count > GLSL_MIN_MAX_SOURCES)
        return 0;
    glsl_min_state *state = calloc(1, sizeof *state);
    if (!state)
        return 0;
    int ok = 1;
    for (int s = 0; s < count; s++) {
        tokens[s] = malloc((lengths[s] + 1) * sizeof *tokens[s]);
        ok = ok && tokens[s];
        token_counts[s] = tokens[s] ? glsl_min_tokenize(texts[s], lengths[s], tokens[s], lengths[s] + 1) : 0;
        glsl_min_collect(state, tokens[s], token_counts[s]);
    }
    for (int s = 0; s < count; s++)
        glsl_min_count_uses(state, tokens[s], token_counts[s]);
    /* The most used names get the shortest replacements. */
    qsort(state->names, (size_t)state->name_count, sizeof state->names[0], glsl_min_by_uses);
    int next = 0;
    for (int i = 0; i < state->name_count; i++) {
        char candidate[8];
        do
            glsl_min_short_name(next++, candidate);
        while (glsl_min_taken(state, tokens, token_counts, count, candidate));
        strcpy(state->names[i].new_name, candidate);
    }
    for (int s = 0; ok && s < count; s++) {
        char *out = malloc(lengths[s] * 2 + 16);
        if (!out) {
            ok = 0;
            break;
        }
        size_t n = 0;
        glsl_min_token last = {0, 0};
        for (size_t i = 0; i < token_counts[s]; i++) {
            glsl_min_token t = tokens[s][i];
            int after_dot = i > 0 && tokens[s][i - 1].length == 1 && tokens[s][i - 1].start[0] == '.';
            glsl_min_name *name = after_dot ? 0 : glsl_min_find(state, t);
            glsl_min_token written = t;
            char number[64];
            if (name) {
                written.start = name->new_name;
                written.length = strlen(name->new_name);
            } else if ((isdigit((unsigned char)t.start[0]) || t.start[0] == '.') && t.length < sizeof number) {
                written.length = glsl_min_float(t, number);
                written.start = number;
            }
            /* A preprocessor line starts a line of its own. */
            if (t.start[0] == '#' && n > 0 && out[n - 1] != '\n')
                out[n++] = '\n';
            else if (i > 0 && glsl_min_needs_blank(last, written))
                out[n++] = ' ';
            memcpy(out + n, written.start, written.length);
            last.start = out + n;
            last.length = written.length;
            n += written.length;
        }
        /* Drivers want a newline at the end, as a preprocessor line does. */
        if (n > 0 && out[n - 1] != '\n')
            out[n++] = '\n';
        free(texts[s]);
        texts[s] = out;
        lengths[s] = n;
    }
    for (int s = 0; s < count; s++)
        free(tokens[s]);
    free(state);
    return ok;
}
