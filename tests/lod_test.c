/* The level of detail keeps the picture: at the middle of every outdoor
 * beat (prologue to memory) the film drawn with it and at full detail
 * (MM_FULL_DETAIL, dev build only) differ by little (PSNR >= 35 dB at
 * 640x360), draw the same grass tufts, bushes and snowflakes near the
 * camera (within 5 %), and three frames 1/30 s apart show no popping:
 * between consecutive frames, no more pixels jump with the level of
 * detail than without it. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dev/still.h"
#include "story/story.h"

#define WIDTH 640
#define HEIGHT 360
#define MIN_PSNR_DB 35.0
#define CENSUS_TOLERANCE 0.05
/* A pixel jumps between two frames when a channel changes by more than
 * this; a level switching in would make pixels jump that do not at full
 * detail. Allowed: as many as the other way round, and this share of the
 * picture. */
#define JUMP_LEVELS 32
#define POP_ALLOWANCE 0.0005
#define FRAME_S (1.0 / 30.0)

static still_session session;
static uint8_t *frames[2][3];   /* [full detail][frame] */

static int setup(void **state)
{
    if (!still_open(&session, WIDTH, HEIGHT))
        return -1;
    for (int detail = 0; detail < 2; detail++)
        for (int k = 0; k < 3; k++)
            if (!(frames[detail][k] = malloc((size_t)WIDTH * HEIGHT * 4)))
                return -1;
    return 0;
}

static int teardown(void **state)
{
    for (int detail = 0; detail < 2; detail++)
        for (int k = 0; k < 3; k++)
            free(frames[detail][k]);
    still_close(&session);
    return 0;
}

/* The frame at t into out, with or without the level of detail, and what
 * it drew near the camera. */
static film_census draw(double t, bool full_detail, uint8_t *out)
{
    if (full_detail)
        setenv("MM_FULL_DETAIL", "1", 1);
    else
        unsetenv("MM_FULL_DETAIL");
    film_census_take();
    still_draw(&session, (int64_t)(t * 1e6), -1);
    film_census census = film_census_take();
    memcpy(out, still_read(&session), (size_t)WIDTH * HEIGHT * 4);
    unsetenv("MM_FULL_DETAIL");
    return census;
}

static double psnr_db(const uint8_t *a, const uint8_t *b)
{
    double sum = 0;
    for (size_t i = 0; i < (size_t)WIDTH * HEIGHT * 4; i++)
        if (i % 4 != 3) {
            double d = (double)a[i] - b[i];
            sum += d * d;
        }
    double mse = sum / ((double)WIDTH * HEIGHT * 3);
    return mse > 0 ? 10 * log10(255.0 * 255.0 / mse) : INFINITY;
}

static bool jumps(const uint8_t *a, const uint8_t *b, size_t pixel)
{
    for (int c = 0; c < 3; c++)
        if (abs((int)a[pixel * 4 + c] - (int)b[pixel * 4 + c]) > JUMP_LEVELS)
            return true;
    return false;
}

static void assert_census_close(const char *what, int lod, int full)
{
    double allowed = CENSUS_TOLERANCE * full;
    if (fabs((double)lod - full) > allowed) {
        print_error("%s: %d drawn with the level of detail, %d at full detail\n", what, lod, full);
        fail();
    }
}

static void outdoor_beats_keep_their_picture_and_census_without_popping(void **state)
{
    for (int beat = BEAT_PROLOGUE; beat <= BEAT_MEMORY; beat++) {
        double middle = 0.5 * (story_beat_start_seconds(beat) + story_beat_end_seconds(beat));
        film_census census[2];
        /* Both at each time: the world only ever steps forwards. */
        for (int k = 0; k < 3; k++)
            for (int detail = 0; detail < 2; detail++) {
                film_census c = draw(middle + k * FRAME_S, detail, frames[detail][k]);
                if (k == 0)
                    census[detail] = c;
            }
        double psnr = psnr_db(frames[0][0], frames[1][0]);
        /* More pixels jumping with the level of detail than without it,
         * between each frame and the next. */
        long popped = 0, steady = 0;
        for (int k = 0; k + 1 < 3; k++)
            for (size_t p = 0; p < (size_t)WIDTH * HEIGHT; p++) {
                popped += jumps(frames[0][k], frames[0][k + 1], p);
                steady += jumps(frames[1][k], frames[1][k + 1], p);
            }
        print_message("%-13s %6.2f s  PSNR %.2f dB  tufts %d/%d bushes %d/%d flakes %d/%d  jumping pixels %ld/%ld\n",
                      story_beats[beat].id, middle, psnr, census[0].grass_tufts, census[1].grass_tufts,
                      census[0].bushes, census[1].bushes, census[0].snowflakes, census[1].snowflakes, popped,
                      steady);
        assert_true(psnr >= MIN_PSNR_DB);
        assert_census_close("grass tufts", census[0].grass_tufts, census[1].grass_tufts);
        assert_census_close("bushes", census[0].bushes, census[1].bushes);
        assert_census_close("snowflakes", census[0].snowflakes, census[1].snowflakes);
        assert_true(popped <= steady + (long)(POP_ALLOWANCE * 2 * WIDTH * HEIGHT));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(outdoor_beats_keep_their_picture_and_census_without_popping),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
