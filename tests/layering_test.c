/* The layers of src/ point one way. Read from the sources' #include lines
 * AND from the symbols each dev-build object file defines and uses (nm),
 * so a local declaration cannot hide a dependency. Fails on:
 *   - a cycle between files (a file is x/y.c with its header x/y.h);
 *   - a dependency that runs against the folder order the README states
 *     (its line "Layers, lowest first:");
 *   - a GL call (a gl* symbol) outside gfx/ and render/;
 *   - a platform header, or a call into the OS or libc that is not on the
 *     short list of pure functions below, outside sys/.
 * Test files (*_test.c, mesh_test_util.h) are not part of any layer. The
 * objects are the dev build's (build/dev/src/), the release's main the
 * release's (build/rel/src/main/), Windows' own files the Windows dev
 * build's (build/win/dev/src/).
 *
 * The checker runs on the real tree, and on small trees made here with
 * one violation each, so it is seen to fail. */
#include "test_util.h"

#include <ctype.h>
#include <dirent.h>
#include <sys/stat.h>

#define LAYERING_MAX_FILES 512
#define LAYERING_MAX_EDGES 8192
#define LAYERING_MAX_LAYERS 32
#define LAYERING_NAME 160

/* Functions of the C library a layer above sys/ may call: they compute and
 * touch nothing outside the process. Maths, memory, strings and number
 * parsing, sorting, and formatted output to the standard streams (the dev
 * tools' one-line messages and --timeline, --object list). */
static const char *const layering_pure[] = {
    /* maths */
    "sinf", "cosf", "sincosf", "tanf", "atan2f", "expf", "sqrtf", "sqrt", "floorf", "fminf", "fmaxf", "fabsf",
    "powf", "logf", "exp2f", "llround", "lroundf", "roundf", "fmodf", "ceilf",
    /* memory */
    "malloc", "calloc", "realloc", "free", "memcpy", "memmove", "memset", "memcmp", "qsort",
    /* strings and numbers */
    "strlen", "strcmp", "strncmp", "strchr", "strcspn", "strerror", "strtod", "strtol", "atof", "snprintf",
    "vsnprintf", "__ctype_toupper_loc", "__ctype_b_loc", "__errno_location",
    /* formatted output to the standard streams */
    "fprintf", "printf", "puts", "fputs", "fputc", "putchar", "fwrite", "stderr", "stdout",
    /* the compiler's own */
    "_GLOBAL_OFFSET_TABLE_", "__stack_chk_fail",
    /* stb_image_write's encoder, writing through our callback */
    "stbi_write_png_to_func",
};

/* Headers a layer above sys/ may include: the freestanding and pure parts
 * of the C library; gfx/ alone includes the GL header. */
static const char *const layering_pure_headers[] = {
    "stdbool.h", "stdint.h", "stddef.h", "stdarg.h", "string.h", "stdlib.h", "stdio.h", "math.h",
    "ctype.h", "errno.h", "limits.h", "float.h", "assert.h",
};

/* Headers made at build time or from packaged libraries, included without
 * a folder. */
static const char *const layering_plain_headers[] = {
    "shaders.h", "gradients.h", "font_data.h", "song_data.h", "stb_image_write.h",
};

typedef struct layering_edge {
    int from, to;
    char why[LAYERING_NAME];
} layering_edge;

typedef struct layering {
    const char *root;                       /* holds src/, README.md and build/dev/src/ */
    int layer_count;
    char layers[LAYERING_MAX_LAYERS][32];
    int file_count;
    char files[LAYERING_MAX_FILES][LAYERING_NAME];  /* "world/objects": path below src/, no extension */
    int edge_count;
    layering_edge edges[LAYERING_MAX_EDGES];
    int problems;
} layering;

static bool layering_in(const char *name, const char *const *list, size_t count)
{
    for (size_t i = 0; i < count; i++)
        if (!strcmp(name, list[i]))
            return true;
    return false;
}

#define LAYERING_IN(name, list) layering_in(name, list, sizeof list / sizeof list[0])

static void layering_problem(layering *l, const char *format, ...)
{
    char line[1024];
    va_list args;
    va_start(args, format);
    vsnprintf(line, sizeof line, format, args);
    va_end(args);
    print_message("layering: %s\n", line);
    l->problems++;
}

/* The folder a file lives in: its first path component ("" at the top). */
static void layering_folder(const char *file, char *folder, size_t size)
{
    const char *slash = strchr(file, '/');
    size_t n = slash ? (size_t)(slash - file) : 0;
    snprintf(folder, size, "%.*s", (int)n, file);
}

/* Rank of a file's folder in the README's order; -1 for the top (config.h). */
static int layering_rank(const layering *l, const char *file)
{
    char folder[64];
    layering_folder(file, folder, sizeof folder);
    if (!folder[0])
        return -1;
    for (int i = 0; i < l->layer_count; i++)
        if (!strcmp(l->layers[i], folder))
            return i;
    return -2;
}

static int layering_file(layering *l, const char *name)
{
    for (int i = 0; i < l->file_count; i++)
        if (!strcmp(l->files[i], name))
            return i;
    assert_true(l->file_count < LAYERING_MAX_FILES);
    snprintf(l->files[l->file_count], LAYERING_NAME, "%s", name);
    return l->file_count++;
}

static void layering_edge_add(layering *l, int from, int to, const char *why)
{
    if (from == to)
        return;
    for (int i = 0; i < l->edge_count; i++)
        if (l->edges[i].from == from && l->edges[i].to == to)
            return;
    assert_true(l->edge_count < LAYERING_MAX_EDGES);
    layering_edge *e = &l->edges[l->edge_count++];
    e->from = from;
    e->to = to;
    snprintf(e->why, sizeof e->why, "%s", why);
}

static void layering_read_order(layering *l)
{
    char path[512];
    static char readme[1 << 20];
    snprintf(path, sizeof path, "%s/README.md", l->root);
    test_read_file(path, readme, sizeof readme);
    const char *line = strstr(readme, "Layers, lowest first:");
    if (!line) {
        layering_problem(l, "README.md states no \"Layers, lowest first:\" line");
        return;
    }
    const char *end = strchr(line, '\n');
    for (const char *p = line; p && p < end && (p = strchr(p, '`')) && p < end;) {
        const char *close = strchr(p + 1, '`');
        if (!close || close > end)
            break;
        assert_true(l->layer_count < LAYERING_MAX_LAYERS);
        snprintf(l->layers[l->layer_count++], 32, "%.*s", (int)(close - p - 1), p + 1);
        p = close + 1;
    }
}

static bool layering_is_test(const char *path)
{
    size_t n = strlen(path);
    return (n > 7 && !strcmp(path + n - 7, "_test.c")) || strstr(path, "test_util.h");
}

/* The #include lines of src/<file>.<ext>. */
static void layering_read_includes(layering *l, const char *relative)
{
    char path[512], name[LAYERING_NAME];
    snprintf(path, sizeof path, "%s/src/%s", l->root, relative);
    snprintf(name, sizeof name, "%.*s", (int)(strrchr(relative, '.') - relative), relative);
    int from = layering_file(l, name);
    bool in_sys = !strncmp(relative, "sys/", 4), in_gfx = !strncmp(relative, "gfx/", 4);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char line[1024];
    while (fgets(line, sizeof line, f)) {
        const char *p = line;
        while (*p == ' ' || *p == '\t')
            p++;
        if (strncmp(p, "#include", 8))
            continue;
        p += 8;
        while (*p == ' ')
            p++;
        char target[LAYERING_NAME];
        if (sscanf(p, "\"%159[^\"]\"", target) == 1) {
            char top[600];
            struct stat st;
            snprintf(top, sizeof top, "%s/src/%s", l->root, target);
            if (!strchr(target, '/') && stat(top, &st) != 0) {
                if (!LAYERING_IN(target, layering_plain_headers))
                    layering_problem(l, "src/%s includes \"%s\": neither a file of src/ nor a known generated header",
                                     relative, target);
                continue;
            }
            char why[LAYERING_NAME];
            snprintf(why, sizeof why, "#include \"%.140s\"", target);
            *strrchr(target, '.') = 0;
            layering_edge_add(l, from, layering_file(l, target), why);
        } else if (sscanf(p, "<%159[^>]>", target) == 1 && !in_sys) {
            bool allowed = LAYERING_IN(target, layering_pure_headers) ||
                           (in_gfx && (!strcmp(target, "GL/glcorearb.h") || !strcmp(target, "GLES3/gl3.h")));
            if (!allowed)
                layering_problem(l, "src/%s includes <%s>: platform and OS headers belong in sys/", relative,
                                 target);
        }
    }
    fclose(f);
}

/* Every .c and .h below src/, test files left out. */
static void layering_walk(layering *l, const char *relative, void (*visit)(layering *, const char *))
{
    char path[512];
    snprintf(path, sizeof path, "%s/src%s%s", l->root, relative[0] ? "/" : "", relative);
    DIR *dir = opendir(path);
    assert_non_null(dir);
    struct dirent *entry;
    while ((entry = readdir(dir))) {
        if (entry->d_name[0] == '.')
            continue;
        char child[LAYERING_NAME];
        snprintf(child, sizeof child, "%.80s%s%.70s", relative, relative[0] ? "/" : "", entry->d_name);
        size_t n = strlen(child);
        char full[1024];
        struct stat st;
        snprintf(full, sizeof full, "%s/%s", path, entry->d_name);
        if (stat(full, &st) == 0 && S_ISDIR(st.st_mode))
            layering_walk(l, child, visit);
        else if (n > 2 && (!strcmp(child + n - 2, ".c") || !strcmp(child + n - 2, ".h")) &&
                 !layering_is_test(child))
            visit(l, child);
    }
    closedir(dir);
}

/* What the dev build's object files define and use. */
typedef struct layering_symbol {
    char name[96];
    int file;
} layering_symbol;

static layering_symbol layering_defined[1 << 14], layering_used[1 << 15];
static int layering_defined_count, layering_used_count;

static void layering_read_symbols(layering *l, const char *relative)
{
    size_t n = strlen(relative);
    if (strcmp(relative + n - 2, ".c"))
        return;
    char object[512], command[1024], name[LAYERING_NAME];
    snprintf(name, sizeof name, "%.*s", (int)(n - 2), relative);
    /* The dev build's object, or the release's for the release's main. */
    struct stat st;
    snprintf(object, sizeof object, "%s/build/dev/src/%s.o", l->root, name);
    if (stat(object, &st) != 0)
        snprintf(object, sizeof object, "%s/build/rel/src/%s.o", l->root, name);
    /* Windows' own files (sys/win32/): the Windows dev build's object. */
    if (stat(object, &st) != 0)
        snprintf(object, sizeof object, "%s/build/win/dev/src/%s.o", l->root, name);
    /* Another platform's backend is built by its own toolchain (make web). */
    if (stat(object, &st) != 0 && !strncmp(relative, "sys/", 4))
        return;
    if (stat(object, &st) != 0) {
        layering_problem(l, "no object file %s: build the dev build first", object);
        return;
    }
    int file = layering_file(l, name);
    snprintf(command, sizeof command, "nm -P %s", object);
    FILE *nm = popen(command, "r");
    assert_non_null(nm);
    char line[512], symbol[256], kind[8];
    while (fgets(line, sizeof line, nm)) {
        if (sscanf(line, "%255s %7s", symbol, kind) != 2 || strlen(symbol) >= sizeof layering_defined[0].name)
            continue;
        /* Upper-case kinds are global; U is undefined (used), w/v weak. */
        if (!strcmp(kind, "U")) {
            assert_true(layering_used_count < (int)(sizeof layering_used / sizeof layering_used[0]));
            layering_symbol *s = &layering_used[layering_used_count++];
            snprintf(s->name, sizeof s->name, "%s", symbol);
            s->file = file;
        } else if (isupper((unsigned char)kind[0])) {
            assert_true(layering_defined_count < (int)(sizeof layering_defined / sizeof layering_defined[0]));
            layering_symbol *s = &layering_defined[layering_defined_count++];
            snprintf(s->name, sizeof s->name, "%s", symbol);
            s->file = file;
        }
    }
    assert_int_equal(pclose(nm), 0);
}

static void layering_link_symbols(layering *l)
{
    for (int i = 0; i < layering_used_count; i++) {
        const layering_symbol *use = &layering_used[i];
        const char *file = l->files[use->file];
        bool in_sys = !strncmp(file, "sys/", 4);
        bool may_gl = !strncmp(file, "gfx/", 4) || !strncmp(file, "render/", 7);
        int owner = -1;
        for (int k = 0; k < layering_defined_count && owner < 0; k++)
            if (!strcmp(layering_defined[k].name, use->name))
                owner = layering_defined[k].file;
        bool gl_call = use->name[0] == 'g' && use->name[1] == 'l' && isupper((unsigned char)use->name[2]);
        if (gl_call && !may_gl)
            layering_problem(l, "src/%s.c calls %s: GL belongs to gfx/ and render/", file, use->name);
        if (owner >= 0) {
            char why[LAYERING_NAME];
            snprintf(why, sizeof why, "uses %.95s", use->name);
            layering_edge_add(l, use->file, owner, why);
        } else if (!in_sys && !LAYERING_IN(use->name, layering_pure)) {
            layering_problem(l, "src/%s.c calls %s: the OS and libc beyond pure functions belong in sys/", file,
                             use->name);
        }
    }
}

static void layering_check_order(layering *l)
{
    for (int i = 0; i < l->file_count; i++)
        if (layering_rank(l, l->files[i]) == -2)
            layering_problem(l, "src/%s is in a folder the README's layer order does not name", l->files[i]);
    for (int i = 0; i < l->edge_count; i++) {
        const layering_edge *e = &l->edges[i];
        int from = layering_rank(l, l->files[e->from]), to = layering_rank(l, l->files[e->to]);
        if (from >= -1 && to > from)
            layering_problem(l, "src/%s reaches up into src/%s (%s)", l->files[e->from], l->files[e->to], e->why);
    }
}

/* Tarjan's strongly connected components: each one of more than one file
 * is a cycle. */
static int layering_index[LAYERING_MAX_FILES], layering_low[LAYERING_MAX_FILES], layering_stack[LAYERING_MAX_FILES];
static bool layering_on_stack[LAYERING_MAX_FILES];
static int layering_counter, layering_depth;

static void layering_strong(layering *l, int v)
{
    layering_index[v] = layering_low[v] = ++layering_counter;
    layering_stack[layering_depth++] = v;
    layering_on_stack[v] = true;
    for (int i = 0; i < l->edge_count; i++) {
        if (l->edges[i].from != v)
            continue;
        int w = l->edges[i].to;
        if (!layering_index[w]) {
            layering_strong(l, w);
            layering_low[v] = layering_low[w] < layering_low[v] ? layering_low[w] : layering_low[v];
        } else if (layering_on_stack[w] && layering_index[w] < layering_low[v]) {
            layering_low[v] = layering_index[w];
        }
    }
    if (layering_low[v] != layering_index[v])
        return;
    char members[1024] = "";
    int count = 0, w;
    do {
        w = layering_stack[--layering_depth];
        layering_on_stack[w] = false;
        size_t n = strlen(members);
        snprintf(members + n, sizeof members - n, "%s%s", count++ ? " <-> " : "", l->files[w]);
    } while (w != v);
    if (count > 1)
        layering_problem(l, "a cycle between files: %s", members);
}

static void layering_check_cycles(layering *l)
{
    memset(layering_index, 0, sizeof layering_index);
    memset(layering_on_stack, 0, sizeof layering_on_stack);
    layering_counter = layering_depth = 0;
    for (int v = 0; v < l->file_count; v++)
        if (!layering_index[v])
            layering_strong(l, v);
}

/* Every check over the tree at root; the number of problems found. */
static int layering_check(const char *root)
{
    static layering l;
    memset(&l, 0, sizeof l);
    layering_defined_count = layering_used_count = 0;
    l.root = root;
    layering_read_order(&l);
    layering_walk(&l, "", layering_read_includes);
    layering_walk(&l, "", layering_read_symbols);
    layering_link_symbols(&l);
    layering_check_order(&l);
    layering_check_cycles(&l);
    return l.problems;
}

static void the_source_tree_is_layered(void **state)
{
    const char *root = getenv("MM_SOURCE");
    assert_int_equal(layering_check(root && root[0] ? root : "."), 0);
}

/* ------------------------------------------------------------ trees that must fail */

typedef struct layering_fixture_file {
    const char *path;       /* below src/ */
    const char *text;
} layering_fixture_file;

/* Writes a two-layer tree (low below high), compiles its .c files with the
 * dev build's compiler, and checks it. */
static int layering_check_fixture(const layering_fixture_file *files, int count)
{
    static int made;
    char root[300], path[1024], command[4096];
    snprintf(root, sizeof root, "%.250s/tree%d", test_scratch_dir(), made++);
    snprintf(command, sizeof command, "mkdir -p %s/src/low %s/src/high %s/build/dev/src/low %s/build/dev/src/high",
             root, root, root, root);
    assert_int_equal(system(command), 0);
    snprintf(path, sizeof path, "%s/README.md", root);
    FILE *f = fopen(path, "w");
    fputs("Layers, lowest first: `low` `high`\n", f);
    fclose(f);
    for (int i = 0; i < count; i++) {
        snprintf(path, sizeof path, "%s/src/%s", root, files[i].path);
        f = fopen(path, "w");
        fputs(files[i].text, f);
        fclose(f);
    }
    for (int i = 0; i < count; i++) {
        size_t n = strlen(files[i].path);
        if (strcmp(files[i].path + n - 2, ".c"))
            continue;
        snprintf(command, sizeof command, "cc -w -c -I%s/src -o %s/build/dev/src/%.*s.o %s/src/%s", root, root,
                 (int)(n - 2), files[i].path, root, files[i].path);
        assert_int_equal(system(command), 0);
    }
    int problems = layering_check(root);
    snprintf(command, sizeof command, "rm -rf %s", root);
    assert_int_equal(system(command), 0);
    return problems;
}

#define LOW_H {"low/a.h", "int low_a(void);\n"}
#define LOW_C {"low/a.c", "#include \"low/a.h\"\nint low_a(void) { return 1; }\n"}
#define HIGH_H {"high/b.h", "int high_b(void);\n"}

static void a_clean_fixture_passes(void **state)
{
    const layering_fixture_file files[] = {
        LOW_H, LOW_C, HIGH_H,
        {"high/b.c", "#include \"high/b.h\"\n#include \"low/a.h\"\n#include <string.h>\n"
                     "int high_b(void) { return low_a() + (int)strlen(\"x\"); }\n"},
    };
    assert_int_equal(layering_check_fixture(files, 4), 0);
}

/* The lower layer calls up through a declaration of its own: no #include
 * shows it, the symbols do. */
static void a_hidden_call_upwards_fails(void **state)
{
    const layering_fixture_file files[] = {
        LOW_H, HIGH_H,
        {"low/a.c", "int high_b(void);\nint low_a(void) { return high_b(); }\n"},
        {"high/b.c", "int high_b(void) { return 2; }\n"},
    };
    assert_true(layering_check_fixture(files, 4) > 0);
}

static void an_include_upwards_fails(void **state)
{
    const layering_fixture_file files[] = {
        HIGH_H,
        {"low/a.c", "#include \"high/b.h\"\nint low_a(void) { return 1; }\n"},
    };
    assert_true(layering_check_fixture(files, 2) > 0);
}

static void a_cycle_inside_a_layer_fails(void **state)
{
    const layering_fixture_file files[] = {
        {"high/b.c", "int high_c(void);\nint high_b(void) { return high_c(); }\n"},
        {"high/c.c", "int high_b(void);\nint high_c(void) { return high_b(); }\n"},
    };
    assert_true(layering_check_fixture(files, 2) > 0);
}

static void a_gl_call_outside_the_renderer_fails(void **state)
{
    const layering_fixture_file files[] = {
        {"high/b.c", "extern void (*glClear)(unsigned);\nvoid high_b(void) { glClear(0); }\n"},
    };
    assert_true(layering_check_fixture(files, 1) > 0);
}

static void an_os_call_outside_sys_fails(void **state)
{
    const layering_fixture_file files[] = {
        {"high/b.c", "char *getenv(const char *);\nint high_b(void) { return getenv(\"HOME\") != 0; }\n"},
    };
    assert_true(layering_check_fixture(files, 1) > 0);
}

static void a_platform_header_outside_sys_fails(void **state)
{
    const layering_fixture_file files[] = {
        {"high/b.c", "#include <unistd.h>\nint high_b(void) { return 0; }\n"},
    };
    assert_true(layering_check_fixture(files, 1) > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_source_tree_is_layered),
        cmocka_unit_test(a_clean_fixture_passes),
        cmocka_unit_test(a_hidden_call_upwards_fails),
        cmocka_unit_test(an_include_upwards_fails),
        cmocka_unit_test(a_cycle_inside_a_layer_fails),
        cmocka_unit_test(a_gl_call_outside_the_renderer_fails),
        cmocka_unit_test(an_os_call_outside_sys_fails),
        cmocka_unit_test(a_platform_header_outside_sys_fails),
    };
    int failed = cmocka_run_group_tests(tests, 0, 0);
    rmdir(test_scratch_dir());
    return failed;
}
