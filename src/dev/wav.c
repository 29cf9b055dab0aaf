#include "config.h"

#if MM_DEV
#include "dev/wav.h"

#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "app/soundtrack.h"
#include "sys/dev.h"

#define WAV_HEADER_BYTES 44
#define WAV_CHANNELS 2
#define WAV_BYTES_PER_SAMPLE 2
#define WAV_FORMAT_PCM 1
#define WAV_FMT_CHUNK_BYTES 16
#define WAV_FULL_SCALE 32767.0f
/* Frames converted and written at a time. */
#define WAV_CHUNK_FRAMES 4096

/* A streaming writer: header first (the size is known up front), then
 * samples, then the rename that publishes the file. */
typedef struct wav_file {
    sys_file *file;
    const char *path;
} wav_file;

static void wav_put_u32(uint8_t *at, uint32_t value)
{
    for (int i = 0; i < 4; i++)
        at[i] = (uint8_t)(value >> (8 * i));
}

static void wav_put_u16(uint8_t *at, uint32_t value)
{
    at[0] = (uint8_t)value;
    at[1] = (uint8_t)(value >> 8);
}

static bool wav_open(wav_file *wav, const char *path, int64_t frames, int sample_rate)
{
    uint64_t data_bytes = (uint64_t)frames * WAV_CHANNELS * WAV_BYTES_PER_SAMPLE;
    wav->path = path;
    if (frames < 0 || data_bytes > UINT32_MAX - WAV_HEADER_BYTES) {
        fprintf(stderr, MM_ERROR_PREFIX "%s: too long for a WAV file\n", path);
        return false;
    }
    wav->file = sys_file_create(path);
    if (!wav->file) {
        fprintf(stderr, MM_ERROR_PREFIX "cannot write %s\n", path);
        return false;
    }
    uint8_t header[WAV_HEADER_BYTES];
    memcpy(header, "RIFF", 4);
    wav_put_u32(header + 4, (uint32_t)(data_bytes + WAV_HEADER_BYTES - 8));
    memcpy(header + 8, "WAVEfmt ", 8);
    wav_put_u32(header + 16, WAV_FMT_CHUNK_BYTES);
    wav_put_u16(header + 20, WAV_FORMAT_PCM);
    wav_put_u16(header + 22, WAV_CHANNELS);
    wav_put_u32(header + 24, (uint32_t)sample_rate);
    wav_put_u32(header + 28, (uint32_t)sample_rate * WAV_CHANNELS * WAV_BYTES_PER_SAMPLE);
    wav_put_u16(header + 32, WAV_CHANNELS * WAV_BYTES_PER_SAMPLE);
    wav_put_u16(header + 34, 8 * WAV_BYTES_PER_SAMPLE);
    memcpy(header + 36, "data", 4);
    wav_put_u32(header + 40, (uint32_t)data_bytes);
    sys_file_write(wav->file, header, sizeof header);
    return true;
}

static void wav_append(wav_file *wav, const float *stereo, int frames)
{
    uint8_t bytes[WAV_CHUNK_FRAMES * WAV_CHANNELS * WAV_BYTES_PER_SAMPLE];
    while (frames > 0) {
        int count = frames < WAV_CHUNK_FRAMES ? frames : WAV_CHUNK_FRAMES;
        for (int i = 0; i < count * WAV_CHANNELS; i++) {
            float x = stereo[i] > 1.0f ? 1.0f : stereo[i] < -1.0f ? -1.0f : stereo[i];
            float scaled = x * WAV_FULL_SCALE;
            int value = (int)(scaled + (scaled >= 0.0f ? 0.5f : -0.5f));
            wav_put_u16(bytes + WAV_BYTES_PER_SAMPLE * i, (uint32_t)(uint16_t)(int16_t)value);
        }
        size_t size = (size_t)count * WAV_CHANNELS * WAV_BYTES_PER_SAMPLE;
        if (!sys_file_write(wav->file, bytes, size))
            return;
        stereo += count * WAV_CHANNELS;
        frames -= count;
    }
}

static int wav_close(wav_file *wav)
{
    if (!sys_file_publish(wav->file)) {
        fprintf(stderr, MM_ERROR_PREFIX "cannot write %s\n", wav->path);
        return 1;
    }
    return 0;
}

int wav_write(const char *path, const float *stereo, int64_t frames, int sample_rate)
{
    wav_file wav;
    if (!wav_open(&wav, path, frames, sample_rate))
        return 1;
    while (frames > 0) {
        int count = frames < WAV_CHUNK_FRAMES ? (int)frames : WAV_CHUNK_FRAMES;
        wav_append(&wav, stereo, count);
        stereo += (int64_t)count * WAV_CHANNELS;
        frames -= count;
    }
    return wav_close(&wav);
}

int wav_render_song(const char *path, double from_seconds, double to_seconds)
{
    static soundtrack track;
    static float chunk[WAV_CHUNK_FRAMES * WAV_CHANNELS];
    int64_t length = soundtrack_length_frames();
    int64_t from = (int64_t)(from_seconds * SOUNDTRACK_SAMPLE_RATE + 0.5);
    int64_t to = to_seconds < 0 ? length : (int64_t)(to_seconds * SOUNDTRACK_SAMPLE_RATE + 0.5);
    from = from < 0 ? 0 : from > length ? length : from;
    to = to > length ? length : to < from ? from : to;

    wav_file wav;
    if (!wav_open(&wav, path, to - from, SOUNDTRACK_SAMPLE_RATE))
        return 1;
    soundtrack_seek(&track, from);
    for (int64_t left = to - from; left > 0;) {
        int count = left < WAV_CHUNK_FRAMES ? (int)left : WAV_CHUNK_FRAMES;
        soundtrack_render(&track, chunk, count);
        wav_append(&wav, chunk, count);
        left -= count;
    }
    return wav_close(&wav);
}
#endif
