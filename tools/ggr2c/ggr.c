/* GIMP .ggr reader and gradients.h writer: see ggr.h for the manual. */
#include "ggr.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "tool_text.h"

#define GGR_HEADER "GIMP Gradient"
#define GGR_NAME_PREFIX "Name:"
#define GGR_LINE_MAX 4096
#define GGR_FIELDS_OLD 13   /* up to blend and coloring */
#define GGR_FIELDS_2_10 15  /* plus the two endpoint colour types */
#define GGR_FIELDS_MAX 16   /* one more than allowed, to report "too many" */
#define GGR_NUMBER_FIELDS 11
#define GGR_LAST_BLEND GRADIENT_STEP
#define GGR_LAST_COLORING GRADIENT_HSV_CW
#define GGR_LAST_COLOR_TYPE GGR_COLOR_BACKGROUND_TRANSPARENT
/* GIMP's EPSILON: a segment shorter than this has no usable handle. */
#define GGR_EPSILON 1e-10
#define GGR_EXTENSION ".ggr"
#define GGR_JOINT_TEXT_MAX 64

/* What a fresh GIMP's context holds (GIMP's factory defaults). */
static const double ggr_default_foreground[3] = { 0.0, 0.0, 0.0 };
static const double ggr_default_background[3] = { 1.0, 1.0, 1.0 };

/* Field order on a segment line, for messages. */
enum {
    GGR_LEFT, GGR_MIDDLE, GGR_RIGHT,
    GGR_LEFT_RGBA, GGR_RIGHT_RGBA = GGR_LEFT_RGBA + 4,
    GGR_BLEND = GGR_RIGHT_RGBA + 4, GGR_COLORING, GGR_LEFT_TYPE, GGR_RIGHT_TYPE
};
static const char *const ggr_field_names[GGR_FIELDS_2_10] = {
    "left position", "middle position", "right position",
    "left red", "left green", "left blue", "left alpha",
    "right red", "right green", "right blue", "right alpha",
    "blend type", "coloring type", "left colour type", "right colour type",
};

/* Identifier suffixes the generated header or gradient.h already use. */
static const char *const ggr_reserved_symbols[] = {
    "sample", "sample_u8", "segment", "table", "table_names",
};
#define GGR_SEGMENTS_SUFFIX "_segments"

/* ------------------------------------------------------------ reading lines */

typedef struct ggr_reader {
    tool_lines lines;
    const char *path;
    char *error;
} ggr_reader;

#define ggr_fail(reader, line, ...) tool_fail_at((reader)->error, GGR_ERROR_MAX, (reader)->path, line, __VA_ARGS__)

/* The next line without its line ending and trailing blanks; false at the
   end of the text, or with *too_long set for an overlong line. */
static bool ggr_read_line(ggr_reader *reader, char line[GGR_LINE_MAX], bool *too_long)
{
    *too_long = false;
    const char *start;
    size_t length;
    if (!tool_next_line(&reader->lines, &start, &length))
        return false;
    while (length > 0 && isspace((unsigned char)start[length - 1]))
        length--;
    if (length >= GGR_LINE_MAX) {
        *too_long = true;
        return false;
    }
    memcpy(line, start, length);
    line[length] = '\0';
    return true;
}

/* The next line, which must exist: the error names what is missing. */
static bool ggr_expect_line(ggr_reader *reader, char line[GGR_LINE_MAX], const char *missing)
{
    bool too_long;
    if (ggr_read_line(reader, line, &too_long))
        return true;
    if (too_long)
        return ggr_fail(reader, reader->lines.line, "line longer than %d characters", GGR_LINE_MAX - 1);
    return ggr_fail(reader, reader->lines.line + 1, "file ends before %s", missing);
}

static int ggr_split_fields(char *line, char *fields[GGR_FIELDS_MAX])
{
    int count = 0;
    for (char *token = strtok(line, " \t"); token; token = strtok(NULL, " \t")) {
        if (count < GGR_FIELDS_MAX)
            fields[count] = token;
        count++;
    }
    return count;
}

/* ------------------------------------------------------------ parsing */

static bool ggr_parse_double(const ggr_reader *reader, const char *text, int field, double *out)
{
    char *end;
    errno = 0;
    double value = strtod(text, &end);
    if (end == text || *end || errno == ERANGE || !isfinite(value))
        return ggr_fail(reader, reader->lines.line, "%s '%s' is not a number", ggr_field_names[field],
                        text);
    if (value < 0.0 || value > 1.0)
        return ggr_fail(reader, reader->lines.line, "%s %s is outside 0..1", ggr_field_names[field],
                        text);
    *out = value;
    return true;
}

static bool ggr_parse_choice(const ggr_reader *reader, const char *text, int field, int last,
                             const char *choices, int *out)
{
    char *end;
    errno = 0;
    long value = strtol(text, &end, 10);
    if (end == text || *end || errno == ERANGE || value < 0 || value > last)
        return ggr_fail(reader, reader->lines.line, "%s '%s' is not one of 0..%d (%s)",
                        ggr_field_names[field], text, last, choices);
    *out = (int)value;
    return true;
}

static uint16_t ggr_quantise(double value, unsigned one)
{
    return (uint16_t)(value * one + 0.5);
}

/* One endpoint's colour as GIMP flattens it (gimp_gradient_get_flat_color
   with a default context). */
static void ggr_flatten_color(const double rgba[4], int color_type, uint16_t out[4])
{
    const double *rgb = rgba;
    double alpha = rgba[3];
    if (color_type == GGR_COLOR_FOREGROUND || color_type == GGR_COLOR_FOREGROUND_TRANSPARENT) {
        rgb = ggr_default_foreground;
        alpha = 1.0;
    }
    if (color_type == GGR_COLOR_BACKGROUND || color_type == GGR_COLOR_BACKGROUND_TRANSPARENT) {
        rgb = ggr_default_background;
        alpha = 1.0;
    }
    if (color_type == GGR_COLOR_FOREGROUND_TRANSPARENT ||
        color_type == GGR_COLOR_BACKGROUND_TRANSPARENT)
        alpha = 0.0;
    for (int i = 0; i < 3; i++)
        out[i] = ggr_quantise(rgb[i], GRADIENT_COLOR_ONE);
    out[3] = ggr_quantise(alpha, GRADIENT_COLOR_ONE);
}

/* Where the previous segment ended, as a number and as written. */
typedef struct ggr_joint {
    double position;
    char text[GGR_JOINT_TEXT_MAX];
} ggr_joint;

/* One segment line; previous is where the previous segment ended. */
static bool ggr_parse_segment(ggr_reader *reader, char *line, int index, ggr_joint *previous,
                              ggr_gradient *out)
{
    char *fields[GGR_FIELDS_MAX];
    int field_count = ggr_split_fields(line, fields);
    if (field_count != GGR_FIELDS_OLD && field_count != GGR_FIELDS_2_10)
        return ggr_fail(reader, reader->lines.line,
                        "segment %d has %d fields, expected %d (left middle right, left RGBA, "
                        "right RGBA, blend, coloring) or %d (plus left and right colour types)",
                        index + 1, field_count, GGR_FIELDS_OLD, GGR_FIELDS_2_10);
    if (index == 0)
        out->field_count = field_count;

    double numbers[GGR_NUMBER_FIELDS];
    for (int i = 0; i < GGR_NUMBER_FIELDS; i++)
        if (!ggr_parse_double(reader, fields[i], i, &numbers[i]))
            return false;
    int blend, coloring, color_types[2] = { GGR_COLOR_FIXED, GGR_COLOR_FIXED };
    if (!ggr_parse_choice(reader, fields[GGR_BLEND], GGR_BLEND, GGR_LAST_BLEND,
                          "linear, curved, sine, sphere increasing, sphere decreasing, step",
                          &blend) ||
        !ggr_parse_choice(reader, fields[GGR_COLORING], GGR_COLORING, GGR_LAST_COLORING,
                          "RGB, HSV counter-clockwise, HSV clockwise", &coloring))
        return false;
    for (int side = 0; side < 2 && field_count == GGR_FIELDS_2_10; side++)
        if (!ggr_parse_choice(reader, fields[GGR_LEFT_TYPE + side], GGR_LEFT_TYPE + side,
                              GGR_LAST_COLOR_TYPE,
                              "fixed, foreground, foreground transparent, background, "
                              "background transparent",
                              &color_types[side]))
            return false;

    double left = numbers[GGR_LEFT], middle = numbers[GGR_MIDDLE], right = numbers[GGR_RIGHT];
    if (left > middle || middle > right)
        return ggr_fail(reader, reader->lines.line,
                        "positions out of order: left %s, middle %s, right %s "
                        "(need left <= middle <= right)",
                        fields[GGR_LEFT], fields[GGR_MIDDLE], fields[GGR_RIGHT]);
    if (index == 0 && left != 0.0)
        return ggr_fail(reader, reader->lines.line, "the first segment starts at %s, not at 0",
                        fields[GGR_LEFT]);
    if (index > 0 && left != previous->position)
        return ggr_fail(reader, reader->lines.line,
                        "segment %d starts at %s but segment %d ends at %s: "
                        "segments must follow each other without gap or overlap",
                        index + 1, fields[GGR_LEFT], index, previous->text);
    previous->position = right;
    snprintf(previous->text, sizeof previous->text, "%.*s", GGR_JOINT_TEXT_MAX - 1,
             fields[GGR_RIGHT]);

    gradient_segment *segment = &out->segments[index];
    segment->right = (float)right;
    segment->right_rest = (float)(right - (double)segment->right);
    double length = right - left;
    segment->middle = length < GGR_EPSILON
                          ? (uint16_t)(GRADIENT_MIDDLE_ONE / 2)
                          : ggr_quantise((middle - left) / length, GRADIENT_MIDDLE_ONE);
    segment->blend = (uint8_t)blend;
    segment->coloring = (uint8_t)coloring;
    for (int side = 0; side < 2; side++) {
        ggr_flatten_color(&numbers[GGR_LEFT_RGBA + 4 * side], color_types[side],
                          segment->rgba[side]);
        if (color_types[side] != GGR_COLOR_FIXED && !out->context_color_line)
            out->context_color_line = reader->lines.line;
    }
    return true;
}

bool ggr_parse(const char *text, const char *path, ggr_gradient *out, char error[GGR_ERROR_MAX])
{
    ggr_reader reader = {{text, 0}, path, error};
    char line[GGR_LINE_MAX];
    memset(out, 0, sizeof *out);
    error[0] = '\0';

    if (!ggr_expect_line(&reader, line, "the '" GGR_HEADER "' line"))
        return false;
    if (strcmp(line, GGR_HEADER) != 0)
        return ggr_fail(&reader, reader.lines.line, "not a GIMP gradient: expected '%s', found '%.64s'",
                        GGR_HEADER, line);

    if (!ggr_expect_line(&reader, line, "the segment count"))
        return false;
    if (strncmp(line, GGR_NAME_PREFIX, strlen(GGR_NAME_PREFIX)) == 0) {
        const char *name = line + strlen(GGR_NAME_PREFIX);
        while (*name == ' ' || *name == '\t')
            name++;
        size_t length = strlen(name);
        if (length >= sizeof out->name)
            length = sizeof out->name - 1; /* the name only labels a comment */
        memcpy(out->name, name, length);
        out->name[length] = '\0';
        if (!ggr_expect_line(&reader, line, "the segment count"))
            return false;
    } /* else the old format, which goes straight on with the count */

    int count_line = reader.lines.line;
    char *end;
    errno = 0;
    long count = strtol(line, &end, 10);
    if (end == line || *end || errno == ERANGE || count < 1 || count > GGR_MAX_SEGMENTS)
        return ggr_fail(&reader, count_line,
                        "bad segment count '%.64s': expected a whole number from 1 to %d", line,
                        GGR_MAX_SEGMENTS);
    out->segment_count = (int)count;

    ggr_joint previous = { 0.0, "0" };
    for (int i = 0; i < out->segment_count; i++) {
        char missing[GGR_ERROR_MAX];
        snprintf(missing, sizeof missing, "segment %d of the %ld announced on line %d", i + 1,
                 count, count_line);
        if (!ggr_expect_line(&reader, line, missing) ||
            !ggr_parse_segment(&reader, line, i, &previous, out))
            return false;
    }
    if (previous.position != 1.0)
        return ggr_fail(&reader, reader.lines.line, "the last segment ends at %s, not at 1",
                        previous.text);

    bool too_long;
    while (ggr_read_line(&reader, line, &too_long))
        if (line[0])
            return ggr_fail(&reader, reader.lines.line,
                            "text after the %ld segments announced on line %d "
                            "(wrong segment count?)",
                            count, count_line);
    if (too_long)
        return ggr_fail(&reader, reader.lines.line, "line longer than %d characters", GGR_LINE_MAX - 1);
    return true;
}

bool ggr_load_file(const char *path, ggr_gradient *out, char error[GGR_ERROR_MAX])
{
    FILE *file = fopen(path, "rb");
    if (!file) {
        snprintf(error, GGR_ERROR_MAX, "%s: cannot open: %s", path, strerror(errno));
        return false;
    }
    size_t capacity = 1 << 16, size = 0;
    char *text = malloc(capacity);
    for (;;) {
        if (!text) {
            snprintf(error, GGR_ERROR_MAX, "%s: out of memory", path);
            fclose(file);
            return false;
        }
        size += fread(text + size, 1, capacity - 1 - size, file);
        if (size < capacity - 1)
            break;
        capacity *= 2;
        char *bigger = realloc(text, capacity);
        if (!bigger)
            free(text);
        text = bigger;
    }
    bool read_error = ferror(file) != 0;
    fclose(file);
    text[size] = '\0';
    bool ok = false;
    if (read_error)
        snprintf(error, GGR_ERROR_MAX, "%s: cannot read: %s", path, strerror(errno));
    else if (strlen(text) != size)
        snprintf(error, GGR_ERROR_MAX, "%s: contains a NUL byte, not a text file", path);
    else
        ok = ggr_parse(text, path, out, error);
    free(text);
    return ok;
}

gradient ggr_runtime(const ggr_gradient *g)
{
    gradient runtime = { g->segments, (uint16_t)g->segment_count };
    return runtime;
}

/* ------------------------------------------------------------ header output */

bool ggr_symbol_name(const char *path, char out[GGR_SYMBOL_MAX])
{
    const char *base = path;
    for (const char *c = path; *c; c++)
        if (*c == '/' || *c == '\\')
            base = c + 1;
    size_t length = strlen(base);
    size_t extension = strlen(GGR_EXTENSION);
    if (length >= extension && strcmp(base + length - extension, GGR_EXTENSION) == 0)
        length -= extension;
    if (length == 0 || length >= GGR_SYMBOL_MAX)
        return false;
    for (size_t i = 0; i < length; i++) {
        unsigned char c = (unsigned char)base[i];
        out[i] = isalnum(c) && c < 0x80 ? (char)tolower(c) : '_';
    }
    out[length] = '\0';
    return true;
}

/* Text safe inside a C comment: no comment end, printable ASCII only. */
static void ggr_write_comment_text(FILE *out, const char *text)
{
    for (const char *c = text; *c; c++) {
        unsigned char u = (unsigned char)*c;
        if (c[0] == '*' && c[1] == '/')
            fputs("* ", out);
        else
            fputc(u >= 0x20 && u < 0x7f ? u : '?', out);
    }
}

static void ggr_write_upper(FILE *out, const char *text)
{
    for (const char *c = text; *c; c++)
        fputc(toupper((unsigned char)*c), out);
}

static const char *const ggr_blend_enum_names[] = {
    "GRADIENT_LINEAR", "GRADIENT_CURVED", "GRADIENT_SINE",
    "GRADIENT_SPHERE_INCREASING", "GRADIENT_SPHERE_DECREASING", "GRADIENT_STEP",
};
static const char *const ggr_coloring_enum_names[] = {
    "GRADIENT_RGB", "GRADIENT_HSV_CCW", "GRADIENT_HSV_CW",
};

bool ggr_write_header(FILE *out, const ggr_gradient *const *gradients, const char *const *paths,
                      int count)
{
    fputs("/* gradients.h: generated by tools/ggr2c from the .ggr files named below.\n"
          "   Do not edit; edit the .ggr files (in GIMP or by hand) and rebuild.\n"
          "   The types are explained in src/gen/gradient.h. */\n"
          "#ifndef MM_GENERATED_GRADIENTS_H\n"
          "#define MM_GENERATED_GRADIENTS_H\n\n"
          "#include \"gen/gradient.h\"\n\n"
          "/* A file that includes this need not use every gradient. */\n"
          "#if defined(__GNUC__)\n"
          "#define GRADIENT_DATA static const __attribute__((unused))\n"
          "#else\n"
          "#define GRADIENT_DATA static const\n"
          "#endif\n",
          out);
    char symbol[GGR_SYMBOL_MAX];
    for (int g = 0; g < count; g++) {
        const ggr_gradient *gg = gradients[g];
        if (!ggr_symbol_name(paths[g], symbol))
            return false;
        fputs("\n/* ", out);
        ggr_write_comment_text(out, paths[g]);
        fputs(": \"", out);
        ggr_write_comment_text(out, gg->name);
        fprintf(out, "\", %d segment%s\n   right, right_rest, middle, { left RGBA, right RGBA }, "
                     "blend, coloring */\n",
                gg->segment_count, gg->segment_count == 1 ? "" : "s");
        fprintf(out, "GRADIENT_DATA gradient_segment gradient_%s" GGR_SEGMENTS_SUFFIX "[%d] = {\n",
                symbol, gg->segment_count);
        for (int s = 0; s < gg->segment_count; s++) {
            const gradient_segment *seg = &gg->segments[s];
            const uint16_t *l = seg->rgba[0], *r = seg->rgba[1];
            fprintf(out,
                    "    { %#.9gf, %#.9gf, %u, { { %u, %u, %u, %u }, { %u, %u, %u, %u } }, "
                    "%s, %s },\n",
                    (double)seg->right, (double)seg->right_rest, (unsigned)seg->middle, l[0], l[1], l[2], l[3], r[0],
                    r[1], r[2], r[3], ggr_blend_enum_names[seg->blend],
                    ggr_coloring_enum_names[seg->coloring]);
        }
        fprintf(out, "};\nGRADIENT_DATA gradient gradient_%s = { gradient_%s" GGR_SEGMENTS_SUFFIX
                     ", %d };\n",
                symbol, symbol, gg->segment_count);
    }

    fputs("\n/* Every gradient by number, for tables that name one in a byte. */\n"
          "enum gradient_id {\n",
          out);
    for (int g = 0; g < count; g++) {
        ggr_symbol_name(paths[g], symbol);
        fputs("    GRADIENT_ID_", out);
        ggr_write_upper(out, symbol);
        fputs(",\n", out);
    }
    fputs("    GRADIENT_COUNT\n};\n\n"
          "GRADIENT_DATA gradient *const gradient_table[GRADIENT_COUNT] = {\n",
          out);
    for (int g = 0; g < count; g++) {
        ggr_symbol_name(paths[g], symbol);
        fprintf(out, "    &gradient_%s,\n", symbol);
    }
    fputs("};\n\n"
          "#if MM_DEV\n"
          "/* The file name (without .ggr) each gradient came from, for messages. */\n"
          "GRADIENT_DATA char *const gradient_table_names[GRADIENT_COUNT] = {\n",
          out);
    for (int g = 0; g < count; g++) {
        ggr_symbol_name(paths[g], symbol);
        fprintf(out, "    \"%s\",\n", symbol);
    }
    fputs("};\n#endif\n\n#endif\n", out);
    return !ferror(out);
}

/* ------------------------------------------------------------ the program */

/* A message about one input, for the errors no line number belongs to. */
static void ggr_report(FILE *err, const char *path, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    fprintf(err, "%s: ", path);
    vfprintf(err, format, args);
    fputc('\n', err);
    va_end(args);
}

/* Checks that the identifiers file g produces clash with nothing. */
static bool ggr_check_symbol(FILE *err, char symbols[][GGR_SYMBOL_MAX], const char *const *paths,
                             int g)
{
    if (!ggr_symbol_name(paths[g], symbols[g])) {
        ggr_report(err, paths[g], "cannot make a C name from this file name");
        return false;
    }
    for (size_t r = 0; r < sizeof ggr_reserved_symbols / sizeof *ggr_reserved_symbols; r++)
        if (strcmp(symbols[g], ggr_reserved_symbols[r]) == 0) {
            ggr_report(err, paths[g], "gradient_%s is a name gradient.h already uses; rename "
                                      "the file",
                       symbols[g]);
            return false;
        }
    size_t suffix = strlen(GGR_SEGMENTS_SUFFIX);
    for (int other = 0; other < g; other++) {
        const char *a = symbols[g], *b = symbols[other];
        size_t la = strlen(a), lb = strlen(b);
        bool same = strcmp(a, b) == 0;
        bool a_is_b_segments = la == lb + suffix && strncmp(a, b, lb) == 0 &&
                               strcmp(a + lb, GGR_SEGMENTS_SUFFIX) == 0;
        bool b_is_a_segments = lb == la + suffix && strncmp(b, a, la) == 0 &&
                               strcmp(b + la, GGR_SEGMENTS_SUFFIX) == 0;
        if (same || a_is_b_segments || b_is_a_segments) {
            ggr_report(err, paths[g], "its C names clash with those of %s; rename one of them",
                       paths[other]);
            return false;
        }
    }
    return true;
}

int ggr_tool_run(int argc, char **argv, FILE *err)
{
    const char *output = NULL;
    int first_input = 1;
    if (argc >= 3 && strcmp(argv[1], "-o") == 0) {
        output = argv[2];
        first_input = 3;
    }
    int count = argc - first_input;
    if (!output || count < 1) {
        fputs("usage: ggr2c -o OUT.h FILE.ggr...\n"
              "  writes one static const gradient per GIMP gradient file to OUT.h\n",
              err);
        return 2;
    }
    const char *const *paths = (const char *const *)(argv + first_input);

    ggr_gradient **gradients = calloc((size_t)count, sizeof *gradients);
    char (*symbols)[GGR_SYMBOL_MAX] = calloc((size_t)count, sizeof *symbols);
    bool ok = gradients && symbols;
    if (!ok)
        fputs("ggr2c: out of memory\n", err);
    for (int g = 0; ok && g < count; g++) {
        gradients[g] = malloc(sizeof **gradients);
        if (!gradients[g]) {
            fputs("ggr2c: out of memory\n", err);
            ok = false;
        }
    }
    bool inputs_ok = ok;
    for (int g = 0; ok && g < count; g++) {
        char error[GGR_ERROR_MAX];
        if (!ggr_load_file(paths[g], gradients[g], error)) {
            fprintf(err, "%s\n", error);
            inputs_ok = false; /* go on: report every bad file at once */
            continue;
        }
        if (!ggr_check_symbol(err, symbols, paths, g))
            inputs_ok = false;
        if (gradients[g]->context_color_line)
            fprintf(err,
                    "%s:%d: note: foreground/background endpoint colours resolved to GIMP's "
                    "defaults (foreground black, background white)\n",
                    paths[g], gradients[g]->context_color_line);
    }
    ok = ok && inputs_ok;

    /* Write next to the target and rename, so OUT.h is whole or absent. */
    size_t temporary_size = strlen(output) + sizeof ".tmp";
    char *temporary = malloc(temporary_size);
    if (ok && temporary) {
        snprintf(temporary, temporary_size, "%s.tmp", output);
        FILE *out = fopen(temporary, "w");
        if (!out) {
            fprintf(err, "%s: cannot create: %s\n", temporary, strerror(errno));
            ok = false;
        } else {
            bool written = ggr_write_header(out, (const ggr_gradient *const *)gradients, paths,
                                            count);
            written = fclose(out) == 0 && written;
            if (!written || rename(temporary, output) != 0) {
                fprintf(err, "%s: cannot write: %s\n", output, strerror(errno));
                remove(temporary);
                ok = false;
            }
        }
    } else if (ok) {
        fputs("ggr2c: out of memory\n", err);
        ok = false;
    }
    if (!ok)
        remove(output); /* a stale header must not pass for a fresh one */

    free(temporary);
    for (int g = 0; gradients && g < count; g++)
        free(gradients[g]);
    free(gradients);
    free(symbols);
    return ok ? 0 : 1;
}
