/* Tests of the song player (song.h) on the film's own song: exactness of
   rendering and seeking, sanity of the whole mix, the sections sounding as
   the story asks (from the story's bar grid in story.h, never from the
   song's data), and sync: kick drums found in the audio itself fall on the
   beat grid. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "dev/wav.h"
#include "story/story.h"
#include "synth/song.h"

#define RATE SYNTH_SAMPLE_RATE
#define PI 3.14159265358979323846
#define CALLBACK_FRAMES 1024
#define VIDEO_FRAME_SECONDS (1.0 / 60)
/* Onsets must be this close to the grid (the brief: a few ms). */
#define SYNC_TOLERANCE_SECONDS 0.005
#define SECONDS_PER_BEAT (60.0 / STORY_BPM)
/* Loudness every section with music must have: above -32 dBFS it is heard
   over a quiet room at normal volume; below -10 dBFS RMS leaves 9 dB of
   crest for peaks under 0.99 before the clipper works hard. */
#define SECTION_MIN_DB (-32.0)
#define SECTION_MAX_DB (-10.0)
/* Digital silence for a listener: -60 dBFS is below the noise floor of any
   room and of 16-bit dither's audibility at normal gain. */
#define SILENCE_DB (-60.0)
#define PEAK_LIMIT 0.99f
#define CLIPPING_LEVEL 0.9f
#define SEEK_SECONDS_LIMIT 1.0
/* The kick's band: its body and the bass below about 150 Hz. */
#define ONSET_LOWPASS_HZ 150.0

static float *mix;       /* the whole song, interleaved */
static float *kick_only; /* the kick track alone */
static int64_t length;

static synth_player player; /* large: static */

/* ------------------------------------------------------------ helpers */

static void render_all(float *out, uint32_t muted)
{
    synth_player_init(&player, &song_missing_mesh);
    synth_player_mute(&player, muted);
    for (int64_t at = 0; at < length; at += CALLBACK_FRAMES) {
        int count = length - at < CALLBACK_FRAMES ? (int)(length - at) : CALLBACK_FRAMES;
        synth_player_render(&player, out + 2 * at, count);
    }
}

static int setup(void **state)
{
    length = song_length_frames(&song_missing_mesh);
    mix = malloc(sizeof(float) * 2 * (size_t)length);
    kick_only = malloc(sizeof(float) * 2 * (size_t)length);
    if (!mix || !kick_only)
        return -1;
    render_all(mix, 0);
    int kick = song_track_index(&song_missing_mesh, "kick");
    if (kick < 0)
        return -1;
    render_all(kick_only, ~(1u << kick));
    return 0;
}

static int teardown(void **state)
{
    free(mix);
    free(kick_only);
    return 0;
}

static int64_t frame_at(double seconds)
{
    return (int64_t)(seconds * RATE + 0.5);
}

static double bar_seconds(double bar)
{
    return bar * STORY_SECONDS_PER_BAR;
}

/* RMS in dBFS of both channels over [from, to) seconds. */
static double rms_db(const float *x, double from, double to)
{
    int64_t a = frame_at(from), b = frame_at(to);
    double sum = 0;
    for (int64_t i = 2 * a; i < 2 * b; i++)
        sum += (double)x[i] * x[i];
    return 10 * log10(sum / (2.0 * (double)(b - a)) + 1e-30);
}

/* Share of the energy in the first difference: a brightness proxy that
   rises with the spectral centroid. */
static double brightness(const float *x, double from, double to)
{
    int64_t a = frame_at(from), b = frame_at(to);
    double sum = 0, difference = 0;
    for (int64_t i = a + 1; i < b; i++)
        for (int c = 0; c < 2; c++) {
            double now = x[2 * i + c], before = x[2 * (i - 1) + c];
            sum += now * now;
            difference += (now - before) * (now - before);
        }
    return difference / (sum + 1e-30);
}

/* ------------------------------------------------------------ exactness */

static void song_renders_identically_twice(void **state)
{
    float *again = malloc(sizeof(float) * 2 * (size_t)length);
    assert_non_null(again);
    render_all(again, 0);
    assert_memory_equal(mix, again, sizeof(float) * 2 * (size_t)length);
    free(again);
}

static void song_renders_identically_in_chunks_of_any_size(void **state)
{
    /* Sizes that straddle the player's block, its ticks and odd counts. */
    static const int sizes[] = {1, 7, 255, 256, 257, 1000, 1103, 4096, 3, 31, 100000};
    static float chunk[2 * 100000];
    synth_player_init(&player, &song_missing_mesh);
    int64_t at = 0;
    for (int n = 0; at < length; n++) {
        int count = sizes[n % (sizeof sizes / sizeof *sizes)];
        if (count > length - at)
            count = (int)(length - at);
        synth_player_render(&player, chunk, count);
        if (memcmp(chunk, mix + 2 * at, sizeof(float) * 2 * (size_t)count))
            fail_msg("chunk of %d frames at frame %lld differs from the one-shot render", count,
                     (long long)at);
        at += count;
    }
}

static void seek_gives_the_same_samples_as_playing_from_the_start(void **state)
{
    /* Film moments, bar lines, cut bars and the frames either side, frames
       between ticks, the silence, and the very end; in an order that seeks
       backwards as well as forwards. */
    const int64_t bar = song_missing_mesh.frames_per_bar;
    const int64_t targets[] = {
        0,
        1,
        12345,
        34 * bar - 1,
        34 * bar,
        34 * bar + 1,
        20 * bar + 777,
        53 * bar,
        54 * bar + 3,
        56 * bar - 2,
        60 * bar + 5000,
        47 * bar + bar / 3,
        length - RATE,
        5 * bar,
        length - 1,
    };
    static float got[2 * 2 * RATE];
    for (size_t t = 0; t < sizeof targets / sizeof *targets; t++) {
        int64_t target = targets[t];
        int count = length - target < 2 * RATE ? (int)(length - target) : 2 * RATE;
        synth_player_init(&player, &song_missing_mesh);
        if (t % 2)
            synth_player_seek(&player, length / 2); /* seek from somewhere else first */
        synth_player_seek(&player, target);
        assert_true(player.frame == target);
        for (int done = 0; done < count; done += CALLBACK_FRAMES)
            synth_player_render(&player, got + 2 * done,
                                count - done < CALLBACK_FRAMES ? count - done : CALLBACK_FRAMES);
        if (memcmp(got, mix + 2 * target, sizeof(float) * 2 * (size_t)count))
            fail_msg("after seeking to frame %lld the samples differ", (long long)target);
    }
}

static void seek_to_the_end_is_fast(void **state)
{
    struct timespec start, end;
    synth_player_init(&player, &song_missing_mesh);
    clock_gettime(CLOCK_MONOTONIC, &start);
    synth_player_seek(&player, length - 1);
    clock_gettime(CLOCK_MONOTONIC, &end);
    double seconds = (double)(end.tv_sec - start.tv_sec) + 1e-9 * (double)(end.tv_nsec - start.tv_nsec);
    if (seconds > SEEK_SECONDS_LIMIT)
        fail_msg("a seek to the end took %.2f s", seconds);
}

static uint32_t little_endian(const uint8_t *at, int bytes)
{
    uint32_t value = 0;
    for (int i = bytes - 1; i >= 0; i--)
        value = value << 8 | at[i];
    return value;
}

static void song_renders_to_a_wav_file(void **state)
{
    /* Two seconds from the middle of the journey, as --wav --start --to
       asks for them: a canonical 16-bit stereo WAV of exactly those frames. */
    char folder[] = "/tmp/song_test_XXXXXX", path[64];
    assert_non_null(mkdtemp(folder));
    snprintf(path, sizeof path, "%s/journey.wav", folder);
    const double from = 60.0, to = 62.0;
    assert_int_equal(wav_render_song(path, from, to), 0);
    FILE *file = fopen(path, "rb");
    assert_non_null(file);
    static uint8_t bytes[44 + 4 * 2 * RATE + 16];
    size_t size = fread(bytes, 1, sizeof bytes, file);
    fclose(file);
    remove(path);
    rmdir(folder);

    int64_t frames = frame_at(to) - frame_at(from);
    assert_int_equal(size, 44 + 4 * frames);
    assert_memory_equal(bytes, "RIFF", 4);
    assert_int_equal(little_endian(bytes + 4, 4), size - 8);
    assert_memory_equal(bytes + 8, "WAVEfmt ", 8);
    assert_int_equal(little_endian(bytes + 20, 2), 1); /* PCM */
    assert_int_equal(little_endian(bytes + 22, 2), 2); /* stereo */
    assert_int_equal(little_endian(bytes + 24, 4), RATE);
    assert_int_equal(little_endian(bytes + 28, 4), RATE * 4);
    assert_int_equal(little_endian(bytes + 32, 2), 4);
    assert_int_equal(little_endian(bytes + 34, 2), 16);
    assert_memory_equal(bytes + 36, "data", 4);
    assert_int_equal(little_endian(bytes + 40, 4), 4 * frames);
    /* The samples are the player's, to the nearest 16-bit step. */
    const float *expected = mix + 2 * frame_at(from);
    for (int64_t i = 0; i < 2 * frames; i++) {
        int16_t sample = (int16_t)little_endian(bytes + 44 + 2 * i, 2);
        if (fabsf((float)sample / 32767.0f - expected[i]) > 0.6f / 32767.0f)
            fail_msg("sample %lld is %d, the song has %f", (long long)i, sample, expected[i]);
    }
    assert_int_equal(wav_render_song("/nonexistent-folder/song.wav", 0, 1), 1);
}

/* ------------------------------------------------------------ the whole mix */

static void song_lasts_as_long_as_the_film(void **state)
{
    double seconds = (double)length / RATE;
    assert_true(fabs(seconds - story_end_seconds) < VIDEO_FRAME_SECONDS);
}

static void song_is_finite_and_below_full_scale(void **state)
{
    int64_t hot = 0;
    float peak = 0;
    for (int64_t i = 0; i < 2 * length; i++) {
        if (!isfinite(mix[i]))
            fail_msg("sample %lld is not finite", (long long)i);
        float magnitude = fabsf(mix[i]);
        peak = magnitude > peak ? magnitude : peak;
        hot += magnitude > CLIPPING_LEVEL;
    }
    assert_true(peak < PEAK_LIMIT);
    /* The master clipper is a safety, not the sound: under 0.01 % of the
       samples are in its knee. */
    assert_true((double)hot / (2.0 * (double)length) < 1e-4);
}

static void sections_are_loud_enough_and_never_too_loud(void **state)
{
    for (int beat = 0; beat < BEAT_COUNT; beat++) {
        if (beat == BEAT_SEGFAULT)
            continue; /* a hit and silence: tested below */
        double db = rms_db(mix, story_beat_start_seconds(beat), story_beat_end_seconds(beat));
        if (db < SECTION_MIN_DB || db > SECTION_MAX_DB)
            fail_msg("%s is %.1f dBFS RMS, outside %.0f..%.0f", story_beats[beat].id, db, SECTION_MIN_DB,
                     SECTION_MAX_DB);
    }
}

static void segfault_is_one_hit_then_silence(void **state)
{
    /* The hit fills the first beat; from the bar's third beat to the blue
       screen there is silence, the intended one. */
    double hit_start = story_beat_start_seconds(BEAT_SEGFAULT);
    assert_true(rms_db(mix, hit_start, hit_start + SECONDS_PER_BEAT) > SECTION_MIN_DB);
    double silence_start = hit_start + 2 * SECONDS_PER_BEAT;
    double silence_end = story_beat_start_seconds(BEAT_CRASH);
    float peak = 0;
    for (int64_t i = 2 * frame_at(silence_start); i < 2 * frame_at(silence_end); i++)
        peak = fabsf(mix[i]) > peak ? fabsf(mix[i]) : peak;
    assert_true(20 * log10(peak + 1e-30) < SILENCE_DB);
}

static void film_ends_in_silence(void **state)
{
    /* The credits resolve and fade: the last half second is silent. */
    assert_true(rms_db(mix, story_end_seconds - 0.5, story_end_seconds) < SILENCE_DB);
}

static void journey_builds_up(void **state)
{
    /* Its last bars (all drums, the lead) are louder than its first ones
       (kick and bass alone). */
    int first = story_beats[BEAT_JOURNEY].start_bar, last = story_beats[BEAT_MISSING_MESH].start_bar;
    double opening = rms_db(mix, bar_seconds(first), bar_seconds(first + 4));
    double closing = rms_db(mix, bar_seconds(last - 4), bar_seconds(last));
    assert_true(closing > opening + 1.5);
}

/* RMS in dBFS of the band below about 150 Hz (two one-pole low-passes). */
static double low_band_db(const float *x, double from, double to)
{
    const double lowpass = 1 - exp(-2 * PI * ONSET_LOWPASS_HZ / RATE);
    int64_t settle = frame_at(0.1), a = frame_at(from), b = frame_at(to);
    double low1 = 0, low2 = 0, sum = 0;
    for (int64_t i = a - settle; i < b; i++) {
        low1 += lowpass * (0.5 * (x[2 * i] + x[2 * i + 1]) - low1);
        low2 += lowpass * (low1 - low2);
        if (i >= a)
            sum += low2 * low2;
    }
    return 10 * log10(sum / (double)(b - a) + 1e-30);
}

static void missing_mesh_arrives_suddenly(void **state)
{
    /* The drive stops dead: the kick, loud in the beat before the reveal,
       is gone for the bar after it, and the bottom of the mix falls away
       at once. */
    double reveal = story_beat_start_seconds(BEAT_MISSING_MESH);
    assert_true(rms_db(kick_only, reveal - SECONDS_PER_BEAT, reveal) > SECTION_MIN_DB);
    assert_true(rms_db(kick_only, reveal, reveal + 4 * SECONDS_PER_BEAT) < SILENCE_DB);
    assert_true(low_band_db(mix, reveal, reveal + SECONDS_PER_BEAT) <
                low_band_db(mix, reveal - SECONDS_PER_BEAT, reveal) - 10);
}

static void memory_is_darker_than_the_journey_and_the_fall_brighter(void **state)
{
    double journey = brightness(mix, story_beat_start_seconds(BEAT_JOURNEY), story_beat_end_seconds(BEAT_JOURNEY));
    double memory = brightness(mix, story_beat_start_seconds(BEAT_MEMORY), story_beat_end_seconds(BEAT_MEMORY));
    double fall = brightness(mix, story_beat_start_seconds(BEAT_FALL), story_beat_end_seconds(BEAT_FALL));
    assert_true(memory < journey / 1.5);
    assert_true(fall > 2 * memory);
}

static void cold_opening_is_quieter_than_the_journey(void **state)
{
    double prologue = rms_db(mix, 0, story_beat_end_seconds(BEAT_PROLOGUE));
    double wilderness =
        rms_db(mix, story_beat_start_seconds(BEAT_WILDERNESS), story_beat_end_seconds(BEAT_WILDERNESS));
    double journey = rms_db(mix, story_beat_start_seconds(BEAT_JOURNEY), story_beat_end_seconds(BEAT_JOURNEY));
    assert_true(prologue < journey - 3);
    assert_true(wilderness < journey - 3);
}

/* ------------------------------------------------------------ sync */

/* The low band's peak level is taken per millisecond... */
#define ONSET_BLOCK_FRAMES 44
/* ...and an onset is the first sample over twice (6 dB above) the loudest
   of the 45 ms that end 5 ms before it, and over a floor 40 dB under the
   song's loudest. A peak level over a window longer than a bass period
   does not ripple, so held bass notes do not look like onsets; the gap
   keeps a kick's own first milliseconds out of what it is compared with. */
#define ONSET_LOOKBACK_BLOCKS 45
#define ONSET_GAP_BLOCKS 5
#define ONSET_RATIO 2.0
#define ONSET_FLOOR_DB (-40.0)
#define ONSET_REFRACTORY_SECONDS 0.1
#define MAX_ONSETS 4096

/* Kick-drum onsets in a stereo signal, in seconds; returns the count. */
static int find_onsets(const float *x, int64_t frames, double *seconds, int capacity)
{
    const double lowpass = 1 - exp(-2 * PI * ONSET_LOWPASS_HZ / RATE);
    int64_t blocks = frames / ONSET_BLOCK_FRAMES;
    float *level = malloc(sizeof(float) * (size_t)frames);
    float *block_peak = malloc(sizeof(float) * (size_t)blocks);
    double low1 = 0, low2 = 0, loudest = 0;
    for (int64_t i = 0; i < frames; i++) {
        double in = 0.5 * (x[2 * i] + x[2 * i + 1]);
        low1 += lowpass * (in - low1);
        low2 += lowpass * (low1 - low2);
        level[i] = (float)fabs(low2);
        loudest = level[i] > loudest ? level[i] : loudest;
    }
    for (int64_t b = 0; b < blocks; b++) {
        block_peak[b] = 0;
        for (int64_t i = b * ONSET_BLOCK_FRAMES; i < (b + 1) * ONSET_BLOCK_FRAMES; i++)
            block_peak[b] = level[i] > block_peak[b] ? level[i] : block_peak[b];
    }
    const double floor_level = loudest * pow(10, ONSET_FLOOR_DB / 20);
    int count = 0;
    int64_t last_onset = -(int64_t)RATE;
    for (int64_t b = 1; b < blocks && count < capacity; b++) {
        double before = 0;
        for (int64_t k = b - ONSET_GAP_BLOCKS - ONSET_LOOKBACK_BLOCKS; k < b - ONSET_GAP_BLOCKS; k++)
            if (k >= 0 && block_peak[k] > before)
                before = block_peak[k];
        double threshold = fmax(ONSET_RATIO * before, floor_level);
        if (block_peak[b] <= threshold)
            continue;
        int64_t i = b * ONSET_BLOCK_FRAMES;
        while (level[i] <= threshold)
            i++;
        if (i - last_onset > ONSET_REFRACTORY_SECONDS * RATE) {
            seconds[count++] = (double)i / RATE;
            last_onset = i;
        }
    }
    free(level);
    free(block_peak);
    return count;
}

static bool beat_has_drums(int beat)
{
    /* The story's plan: drums drive the journey, beat slowly in the
       memory and race in the fall; everywhere else they are silent. */
    return beat == BEAT_JOURNEY || beat == BEAT_MEMORY || beat == BEAT_FALL;
}

static bool onset_near(const double *onsets, int count, double seconds)
{
    for (int i = 0; i < count; i++)
        if (fabs(onsets[i] - seconds) <= SYNC_TOLERANCE_SECONDS)
            return true;
    return false;
}

static void kicks_fall_on_the_beat_grid(void **state)
{
    static double onsets[MAX_ONSETS];
    int count = find_onsets(kick_only, length, onsets, MAX_ONSETS);
    assert_true(count > 0);
    for (int i = 0; i < count; i++) {
        double beats = onsets[i] / SECONDS_PER_BEAT;
        double off = (beats - floor(beats + 0.5)) * SECONDS_PER_BEAT;
        if (fabs(off) > SYNC_TOLERANCE_SECONDS)
            fail_msg("a kick at %.4f s is %.1f ms off the beat", onsets[i], off * 1000);
        int beat = story_beat_at((float)onsets[i]);
        if (!beat_has_drums(beat))
            fail_msg("a kick at %.3f s, in %s, which has no drums", onsets[i], story_beats[beat].id);
    }
}

static void every_bar_with_drums_has_a_kick_on_its_downbeat(void **state)
{
    static double solo[MAX_ONSETS], full[MAX_ONSETS];
    int solo_count = find_onsets(kick_only, length, solo, MAX_ONSETS);
    /* In the full mix too: the kick must cut through the bass and pads. */
    int full_count = find_onsets(mix, length, full, MAX_ONSETS);
    for (int beat = 0; beat < BEAT_COUNT; beat++) {
        if (!beat_has_drums(beat))
            continue;
        int end_bar = beat + 1 < BEAT_COUNT ? story_beats[beat + 1].start_bar : STORY_END_BAR;
        for (int bar = story_beats[beat].start_bar; bar < end_bar; bar++) {
            if (!onset_near(solo, solo_count, bar_seconds(bar)))
                fail_msg("no kick on the downbeat of bar %d (%s)", bar, story_beats[beat].id);
            if (!onset_near(full, full_count, bar_seconds(bar)))
                fail_msg("the kick on bar %d (%s) is not found in the full mix", bar, story_beats[beat].id);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(song_renders_identically_twice),
        cmocka_unit_test(song_renders_identically_in_chunks_of_any_size),
        cmocka_unit_test(seek_gives_the_same_samples_as_playing_from_the_start),
        cmocka_unit_test(seek_to_the_end_is_fast),
        cmocka_unit_test(song_renders_to_a_wav_file),
        cmocka_unit_test(song_lasts_as_long_as_the_film),
        cmocka_unit_test(song_is_finite_and_below_full_scale),
        cmocka_unit_test(sections_are_loud_enough_and_never_too_loud),
        cmocka_unit_test(segfault_is_one_hit_then_silence),
        cmocka_unit_test(film_ends_in_silence),
        cmocka_unit_test(journey_builds_up),
        cmocka_unit_test(missing_mesh_arrives_suddenly),
        cmocka_unit_test(memory_is_darker_than_the_journey_and_the_fall_brighter),
        cmocka_unit_test(cold_opening_is_quieter_than_the_journey),
        cmocka_unit_test(kicks_fall_on_the_beat_grid),
        cmocka_unit_test(every_bar_with_drums_has_a_kick_on_its_downbeat),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
