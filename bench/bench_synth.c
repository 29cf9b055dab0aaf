/* bench_synth — how fast the synthesizer plays the film's song, and how
   much song data the intro carries.

   Renders the whole song in 1024-frame chunks, as the audio callback asks
   for it, on one core; prints the best of REPETITIONS as seconds and as
   times faster than real time, the time of a seek to the end (which
   renders silently from the last cut), and the bytes of the generated song
   arrays. Always exits 0. */
#include "bench_util.h"
#include <stdio.h>
#include <time.h>

#include "song_data.h" /* build/gen: for the sizes of the arrays */
#include "synth/song.h"

#define REPETITIONS 3
#define CALLBACK_FRAMES 1024

static synth_player player;
static float chunk[2 * CALLBACK_FRAMES];
static volatile float sink; /* keeps the rendering from being optimised away */

int main(void)
{
    const song *s = &song_missing_mesh;
    const int64_t length = song_length_frames(s);
    const double song_seconds = (double)length / SYNTH_SAMPLE_RATE;
    double best = 1e30, best_seek = 1e30;
    for (int r = 0; r < REPETITIONS; r++) {
        double start = bench_seconds_now();
        synth_player_init(&player, s);
        for (int64_t at = 0; at < length; at += CALLBACK_FRAMES) {
            int count = length - at < CALLBACK_FRAMES ? (int)(length - at) : CALLBACK_FRAMES;
            synth_player_render(&player, chunk, count);
            sink = chunk[0];
        }
        double elapsed = bench_seconds_now() - start;
        best = elapsed < best ? elapsed : best;

        start = bench_seconds_now();
        synth_player_seek(&player, length - 1);
        elapsed = bench_seconds_now() - start;
        best_seek = elapsed < best_seek ? elapsed : best_seek;
    }
    printf("song: %.1f s, %d bars, %d tracks, %d instruments, %d patterns\n", song_seconds, s->bar_count,
           s->track_count, s->instrument_count, s->pattern_count);
    printf("render (best of %d, %d-frame chunks): %.3f s = %.0fx real time (%.1f%% of one core)\n",
           REPETITIONS, CALLBACK_FRAMES, best, song_seconds / best, 100 * best / song_seconds);
    printf("seek to the end: %.3f s\n", best_seek);
    printf("song data: %zu bytes (instruments %zu, patterns %zu, notes %zu, velocities %zu, arrangement %zu, "
           "bar flags %zu)\n",
           (size_t)SONG_MISSING_MESH_BYTES, sizeof song_missing_mesh_instruments,
           sizeof song_missing_mesh_patterns, sizeof song_missing_mesh_notes,
           sizeof song_missing_mesh_velocities,
           sizeof song_missing_mesh_arrangement + sizeof song_missing_mesh_arrangement_bar,
           sizeof song_missing_mesh_bar_flags);
    printf("player state: %zu bytes (static, no allocation)\n", sizeof player);
    return 0;
}
