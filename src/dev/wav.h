/* wav.h — writes the soundtrack as a WAV file (dev build only).
 *
 * 16-bit PCM, stereo, little-endian, the canonical 44-byte header. The file
 * is written under a temporary name and renamed, so a failed write never
 * leaves a truncated WAV under the requested name.
 *
 *     wav_write("tone.wav", stereo, frames, 44100);     // interleaved L R floats
 *     wav_render_song("song.wav", 0.0, -1.0);           // the whole film's song
 *     wav_render_song("fall.wav", 112.8, 127.2);        // one story beat
 *
 * Samples are clamped to [-1, 1] and rounded to the nearest 16-bit step.
 */
#ifndef MM_DEV_WAV_H
#define MM_DEV_WAV_H

#include <stdint.h>

/* Returns 0 when written, 1 on failure (said on stderr). */
int wav_write(const char *path, const float *stereo, int64_t frames, int sample_rate);

/* Renders song_missing_mesh from from_seconds to to_seconds (seek, then
 * render in chunks, as the player does) and writes it. to_seconds < 0 means
 * the song's end; both are clamped to the song. Returns 0 or 1 like
 * wav_write. */
int wav_render_song(const char *path, double from_seconds, double to_seconds);

#endif
