/*
 * cm_model.h — the context-mixing model the release's packer (cm_pack.c)
 * and its unpacker (cm_unpack.c) share: both must predict every bit
 * alike, so both include this one definition. Integer arithmetic only.
 *
 * Each bit of the file is predicted by twelve context models (the byte's
 * bits so far hashed with the previous 0, 1, 2, 3, 4 and 6 bytes, and with
 * sparse picks of the last four: x86 code and tables repeat by operand and
 * by field, not only by run), a match model (the bit that followed the last
 * place the previous 4 bytes occurred) and a bias; a logistic mixer weighs
 * them, choosing its weights by the bits so far, the previous byte's top
 * two bits and the state of the match, and an adaptive probability map
 * refines the result by the previous byte. Measured on the release ELF
 * (issue 12): 11 % smaller than xz's best raw LZMA with the x86 filter.
 * Each constant below was tuned on that ELF, one at a time.
 */
#ifndef CM_MODEL_H
#define CM_MODEL_H

#include <stdint.h>

enum {
    CM_MODELS = 12,
    CM_INPUTS = CM_MODELS + 2,  /* the models, the match model, a bias */
    CM_TABLE_BITS = 22,
    CM_MATCH_BITS = 18,
    CM_MATCH_MIN = 4,           /* bytes a match must share to be found */
    CM_MATCH_LONGEST = 31,
    /* A counter's rate is 1/(n + 1.5) for its n-th bit, down to 1/7.5:
     * measured, these files favour counters that forget fast. */
    CM_COUNT_LIMIT = 5,
    CM_MIX_RATE = 7,
    CM_HISTORY = 8,             /* bytes before the start read as zero */
    CM_LARGEST = 1 << 20,       /* the largest file the unpacker takes */
};

/* A counter: the probability of a 1 (12 bits) and how many bits it has
 * seen (4 bits), stored XOR one half so that zeroed memory is unseen;
 * measured, 12 bits predict these files better than 22. */
#define CM_HALF 0x8000u

static struct {
    uint16_t counters[CM_MODELS][1u << CM_TABLE_BITS];
    uint16_t match_counters[(CM_MATCH_LONGEST + 1) * 2];
    uint32_t match_table[1u << CM_MATCH_BITS];
    int32_t weights[4 * 1024][CM_INPUTS];
    uint32_t map[65536 * 33];
    int16_t stretch[4096];
    uint8_t bytes[CM_HISTORY + CM_LARGEST];
    uint32_t hashes[CM_MODELS];
    uint32_t slots[CM_MODELS];
    int32_t inputs[CM_INPUTS];
    uint32_t at, match_at, match_length;
    uint32_t low, high;         /* the arithmetic coder's interval */
    int partial, weight_set, map_slot, map_weight, match_slot, p;
} cm;

/* 4096 / (1 + e^-d/256), interpolated from 33 points. */
static int cm_squash(int d)
{
    static const int16_t points[33] = {
        1, 2, 3, 6, 10, 16, 27, 45, 73, 120, 194, 310, 488, 747, 1101, 1546, 2047,
        2549, 2994, 3348, 3607, 3785, 3901, 3975, 4024, 4050, 4068, 4079, 4085, 4089, 4092, 4093, 4094};
    if (d > 2047)
        return 4095;
    if (d < -2047)
        return 1;
    int w = d & 127;
    d = (d >> 7) + 16;
    return (points[d] * (128 - w) + points[d + 1] * w + 64) >> 7;
}

static void cm_start(void)
{
    int next = 0;
    for (int d = -2047; d <= 2047; d++)
        for (int p = cm_squash(d); next <= p; next++)
            cm.stretch[next] = (int16_t)d;
    while (next < 4096)
        cm.stretch[next++] = 2047;
    for (int i = 0; i < 65536 * 33; i++)
        cm.map[i] = (uint32_t)cm_squash((i % 33 - 16) * 128) * 16;
    for (int set = 0; set < 4 * 1024; set++)
        for (int i = 0; i < CM_INPUTS; i++)
            cm.weights[set][i] = 1 << 13;
    cm.at = CM_HISTORY;
    cm.partial = 1;
    cm.high = 0xFFFFFFFFu;
}

static int cm_counter_p(uint16_t counter)
{
    return cm.stretch[(counter ^ CM_HALF) >> 4];
}

static void cm_count(uint16_t *counter, int bit, int limit)
{
    int c = *counter ^ CM_HALF, n = c & 15, p = (c >> 4) << 10;
    p += ((bit << 22) - p) * 2 / (2 * n + 3);
    p = (p + 512) >> 10;
    *counter = (uint16_t)((p > 4095 ? 4095 : p) << 4 | (n + (n < limit))) ^ CM_HALF;
}

static uint8_t cm_byte_back(uint32_t k)
{
    return cm.bytes[cm.at - k];
}

/* The probability (12 bits) that the next bit is a 1. */
static int cm_predict(void)
{
    int length = 0, expected = 0;
    if (cm.match_length) {
        int known = 0;
        for (int c = cm.partial; c > 1; c >>= 1)
            known++;
        int byte = cm.bytes[cm.match_at] | 256;
        if (byte >> (8 - known) == cm.partial) {
            expected = byte >> (7 - known) & 1;
            length = cm.match_length > CM_MATCH_LONGEST ? CM_MATCH_LONGEST : (int)cm.match_length;
        } else {
            cm.match_length = 0;
        }
    }
    cm.match_slot = length * 2 + expected;
    cm.inputs[CM_MODELS] = length ? cm_counter_p(cm.match_counters[cm.match_slot]) : 0;
    cm.inputs[CM_MODELS + 1] = 256;
    cm.weight_set = cm.partial | cm_byte_back(1) >> 6 << 8 | (length ? 1 + (length >= 16) : 0) << 10;
    int64_t dot = 0;
    for (int i = 0; i < CM_INPUTS; i++) {
        if (i < CM_MODELS) {
            cm.slots[i] = (cm.hashes[i] + (uint32_t)cm.partial * 0x9E3779B1u) >> (32 - CM_TABLE_BITS);
            cm.inputs[i] = cm_counter_p(cm.counters[i][cm.slots[i]]);
        }
        dot += (int64_t)cm.inputs[i] * cm.weights[cm.weight_set][i];
    }
    int d = (int)(dot >> 16);
    d = d > 2047 ? 2047 : d < -2047 ? -2047 : d;
    int v = d + 2048;
    cm.map_slot = (cm.partial | cm_byte_back(1) << 8) * 33 + (v >> 7);
    cm.map_weight = v & 127;
    int mapped = (int)((cm.map[cm.map_slot] * (128 - cm.map_weight) + cm.map[cm.map_slot + 1] * cm.map_weight) >> 11);
    int p = (cm_squash(d) + mapped * 3) >> 2;
    cm.p = p < 1 ? 1 : p > 4095 ? 4095 : p;
    return cm.p;
}

static void cm_update(int bit)
{
    int error = ((bit << 12) - cm.p) * CM_MIX_RATE;
    for (int i = 0; i < CM_INPUTS; i++)
        cm.weights[cm.weight_set][i] += (cm.inputs[i] * error) >> 14;
    for (int i = 0; i < CM_MODELS; i++)
        cm_count(&cm.counters[i][cm.slots[i]], bit, CM_COUNT_LIMIT);
    if (cm.inputs[CM_MODELS])
        cm_count(&cm.match_counters[cm.match_slot], bit, 15);
    int target = bit << 16, w = cm.map_weight;
    uint32_t *map = &cm.map[cm.map_slot];
    map[0] += (uint32_t)((target - (int)map[0]) * (128 - w) >> 12);
    map[1] += (uint32_t)((target - (int)map[1]) * w >> 12);
    cm.partial = cm.partial * 2 + bit;
    if (cm.partial < 256)
        return;
    cm.bytes[cm.at++] = (uint8_t)cm.partial;
    cm.partial = 1;
    uint32_t b1 = cm_byte_back(1), b2 = cm_byte_back(2), b3 = cm_byte_back(3), b4 = cm_byte_back(4);
    uint32_t last4 = b4 << 24 | b3 << 16 | b2 << 8 | b1;
    uint32_t contexts[CM_MODELS] = {
        0,
        b1 + 0x100,
        last4 & 0xffff,
        last4 & 0xffffff,
        last4,
        last4 * 7 + (uint32_t)(cm_byte_back(5) << 8 | cm_byte_back(6)) * 131,
        (b2 << 8 | b3) + 0x5000000,
        (b1 << 8 | b3) + (cm.at & 3) * 0x1000000 + 0x9000000,
        b4 << 8 | 0x7000000,
        b2 << 8 | 0xD000000,
        (last4 & 0xF0F0F0) + 0xB000000,
        (b1 << 8 | b4) + 0xF000000,
    };
    static const uint32_t multipliers[CM_MODELS] = {
        0x2F0F3C2Du, 0x6A09E667u, 0xBB67AE85u, 0x3C6EF372u, 0xA54FF53Au, 0x510E527Fu,
        0x9B05688Cu, 0x1F83D9ABu, 0x5BE0CD19u, 0xCBBB9D5Du, 0x629A292Au, 0x9159015Au};
    for (int i = 0; i < CM_MODELS; i++)
        cm.hashes[i] = (contexts[i] + (uint32_t)i * 0x10001u) * multipliers[i];
    if (cm.match_length) {
        cm.match_length++;
        cm.match_at++;
    }
    uint32_t h = 0;
    for (uint32_t k = 1; k <= CM_MATCH_MIN; k++)
        h = (h + cm_byte_back(k) + 1) * 0x2F0F3C2Du;
    h >>= 32 - CM_MATCH_BITS;
    if (!cm.match_length && cm.match_table[h]) {
        cm.match_at = cm.match_table[h];
        cm.match_length = 1;
    }
    cm.match_table[h] = cm.at;
}

/* The arithmetic coder, the same in both directions: the point that splits
 * the interval by the next bit's probability... */
static uint32_t cm_split(void)
{
    return cm.low + (uint32_t)((uint64_t)(cm.high - cm.low) * (uint32_t)cm_predict() >> 12);
}

/* ...the half the bit chose (a 1 the lower), which the model learns from... */
static void cm_code(int bit, uint32_t split)
{
    if (bit)
        cm.high = split;
    else
        cm.low = split + 1;
    cm_update(bit);
}

/* ...and the top byte, once both ends agree on it: the caller writes or
 * reads a byte of the stream for each shift. */
static int cm_shift(void)
{
    if ((cm.low ^ cm.high) & 0xFF000000u)
        return 0;
    cm.low <<= 8;
    cm.high = cm.high << 8 | 255;
    return 1;
}

/* x86 calls and jumps (E8, E9) to absolute targets, which repeat where the
 * relative ones do not: a 32-bit operand whose top byte is 00 or FF (within
 * 16 MiB) gets the operand's offset added (encode) or taken (decode), kept
 * within the same range, so the two directions undo each other. */
static void cm_branches(uint8_t *bytes, uint32_t length, int direction)
{
    for (uint32_t i = 0; i + 5 <= length; i++) {
        if ((bytes[i] & 0xFE) != 0xE8)
            continue;
        uint8_t *operand = bytes + i + 1;
        uint32_t v = operand[0] | operand[1] << 8 | operand[2] << 16 | (uint32_t)operand[3] << 24;
        if (v + 0x1000000u < 0x2000000u) {
            v = (uint32_t)((int32_t)((v + (uint32_t)direction * i) << 7) >> 7);
            for (int k = 0; k < 4; k++)
                operand[k] = (uint8_t)(v >> 8 * k);
        }
        i += 4;
    }
}

#endif
