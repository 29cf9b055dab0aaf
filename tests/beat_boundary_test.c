/* What a viewer sees where one beat of the story gives way to the next: the
 * picture cuts between the last frame of one beat and the first of the
 * next, not a frame early or late (the frames sampled are the two at each
 * end of every beat).
 *
 * Every boundary is a cut: where the story table fades through black or
 * white (frame/transition.h), the veil is whole on the last frame of one
 * beat and only half over the first of the next, so there too the check is
 * that the picture jumps between the last frame of a beat and the
 * first of the next far more than it moves between the frames around them.
 * Beat times come from --timeline; each boundary is one short lossless
 * capture of five consecutive frames around it. */
#include "test_util.h"

#include <math.h>

#define WIDTH 320
#define HEIGHT 180
#define FPS 60
#define FRAME_BYTES (WIDTH * HEIGHT * 3)
/* Across the boundary (two frame times) a cut moves the picture this many
 * times more than a frame of motion inside a shot does, and by this much at least (mean 0..255 per channel). */
#define CUT_OVER_MOTION 2.0
#define CUT_MIN_CHANGE 8.0

typedef struct boundary {
    double seconds;
    char before[32], after[32];
    uint8_t *frames; /* five frames: start - 2, - 1, start itself, + 1, + 2 */
} boundary;

static boundary boundaries[16];
static int boundary_count;

static void read_timeline(void)
{
    static test_run run;
    test_run_command(&run, "%s/missing-mesh-dev --timeline", test_build_dir());
    assert_int_equal(run.status, 0);
    char previous[32] = "";
    boundary_count = 0;
    for (const char *line = run.out; *line; line = strchr(line, '\n') + 1) {
        double t = 0;
        char id[32] = "";
        assert_int_equal(sscanf(line, "%lf %31s", &t, id), 2);
        /* The last line is the end of the film, not a beat. */
        if (previous[0] && strchr(strchr(line, '\n') + 1, '\n')) {
            boundary *b = &boundaries[boundary_count++];
            b->seconds = t;
            snprintf(b->before, sizeof b->before, "%s", previous);
            snprintf(b->after, sizeof b->after, "%s", id);
        }
        snprintf(previous, sizeof previous, "%s", id);
    }
}

static int capture_boundaries(void **state)
{
    read_timeline();
    if (boundary_count < 1)
        return -1;
    static char list[16384];
    size_t used = 0;
    for (int i = 0; i < boundary_count; i++)
        used += (size_t)snprintf(list + used, sizeof list - used,
                                 "--capture %s/boundary_%d.mkv --from %.6f --to %.6f\n", test_scratch_dir(), i,
                                 boundaries[i].seconds - 2.0 / FPS, boundaries[i].seconds + 3.5 / FPS);
    static test_run run;
    char common[64];
    snprintf(common, sizeof common, "--size %dx%d --fps %d", WIDTH, HEIGHT, FPS);
    test_run_dev_lines(&run, common, list);
    if (run.status) {
        fprintf(stderr, "# capturing the beat boundaries failed: %s\n", run.err);
        return -1;
    }
    for (int i = 0; i < boundary_count; i++) {
        char video[512], raw[512];
        snprintf(video, sizeof video, "%s/boundary_%d.mkv", test_scratch_dir(), i);
        snprintf(raw, sizeof raw, "%s/boundary_%d.rgb", test_scratch_dir(), i);
        test_run_command(&run, "ffmpeg -v error -y -i %s -map 0:v -f rawvideo -pix_fmt rgb24 %s", video, raw);
        boundaries[i].frames = malloc(5 * FRAME_BYTES);
        assert_non_null(boundaries[i].frames);
        FILE *in = fopen(raw, "rb");
        size_t got = in ? fread(boundaries[i].frames, 1, 5 * FRAME_BYTES, in) : 0;
        if (in)
            fclose(in);
        remove(video);
        remove(raw);
        if (run.status || got < 5 * FRAME_BYTES) {
            fprintf(stderr, "# the capture around %.3f s did not decode to five frames\n", boundaries[i].seconds);
            return -1;
        }
    }
    return 0;
}

static int free_boundaries(void **state)
{
    for (int i = 0; i < boundary_count; i++)
        free(boundaries[i].frames);
    rmdir(test_scratch_dir());
    return 0;
}

static double mean_change(const uint8_t *a, const uint8_t *b)
{
    double sum = 0;
    for (int i = 0; i < FRAME_BYTES; i++)
        sum += abs((int)a[i] - (int)b[i]);
    return sum / FRAME_BYTES;
}

static const uint8_t *frame(const boundary *b, int k)
{
    return b->frames + (size_t)k * FRAME_BYTES;
}

static void every_beat_boundary_cuts_on_its_frame(void **state)
{
    for (int i = 0; i < boundary_count; i++) {
        const boundary *b = &boundaries[i];
        /* The frame on the boundary itself is left out: whether it is the
         * last of one beat or the first of the next is a matter of float
         * rounding. Its neighbours are not: one is before, one after. */
        double early = mean_change(frame(b, 0), frame(b, 1)), cut = mean_change(frame(b, 1), frame(b, 3)),
               late = mean_change(frame(b, 3), frame(b, 4));
        if (early > cut && early >= CUT_MIN_CHANGE)
            fail_msg("the picture cuts a frame before beat '%s' starts (%.3f s): the end of '%s' is lost",
                     b->after, b->seconds, b->before);
        if (late > cut && late >= CUT_MIN_CHANGE)
            fail_msg("the picture cuts a frame after beat '%s' starts (%.3f s): its first frame still shows '%s'",
                     b->after, b->seconds, b->before);
        if (cut < CUT_MIN_CHANGE || cut < CUT_OVER_MOTION * fmax(early, late))
            fail_msg("from beat '%s' to '%s' (%.3f s) the picture hardly changes (%.1f against %.1f a frame "
                     "around it): the viewer sees no cut",
                     b->before, b->after, b->seconds, cut, fmax(early, late));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_beat_boundary_cuts_on_its_frame),
    };
    return cmocka_run_group_tests(tests, capture_boundaries, free_boundaries);
}
