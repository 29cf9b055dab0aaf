/* soundtrack.h — the film's sound, rendered on demand from any position.
 *
 * The one seam between the picture and the synthesizer: the player's audio
 * callback, --wav and --capture all pull samples through it, so they all
 * hear exactly the same song at the same film time.
 *
 *     static soundtrack track;                   // ~600 KB: keep it static
 *     soundtrack_seek(&track, film_frame);       // exact, from any position
 *     soundtrack_render(&track, stereo, 1024);   // interleaved L R floats
 *
 * Not thread-safe: the player seeks under the audio lock.
 */
#ifndef MM_APP_SOUNDTRACK_H
#define MM_APP_SOUNDTRACK_H

#include <stdbool.h>
#include <stdint.h>

#include "synth/song.h"

#define SOUNDTRACK_SAMPLE_RATE SYNTH_SAMPLE_RATE

typedef struct soundtrack {
    synth_player player;
    bool ready;
    int64_t frame;          /* the next sample frame to render */
} soundtrack;

void soundtrack_seek(soundtrack *track, int64_t frame);
void soundtrack_render(soundtrack *track, float *stereo, int frames);

/* The song's length in sample frames. */
static inline int64_t soundtrack_length_frames(void)
{
    return song_length_frames(&song_missing_mesh);
}

/* Sample frame of a film time, rounded down. */
static inline int64_t soundtrack_frame_at(int64_t film_us)
{
    return film_us * SOUNDTRACK_SAMPLE_RATE / 1000000;
}

#endif
