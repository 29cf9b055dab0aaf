/* The song player (sequencer and mixer): see song.h for the manual. */
#include "synth/song.h"

#include <string.h>

#include "config.h"

/* The bus rows of synth_player.bus. */
enum { SONG_BUS_LEFT, SONG_BUS_RIGHT, SONG_BUS_DELAY, SONG_BUS_REVERB };
/* The master's DC blocker: a one-pole high-pass at about 7 Hz, far below
   the lowest note (D-1, 37 Hz), so offsets from drive and crushing never
   reach the clipper or the speaker. */
#define SONG_DC_POLE 0.999f
#define SONG_DC_FLUSH 1e-15f
/* The duck dips over 2 ms rather than at once, which would click. */
#define SONG_DUCK_ATTACK_SECONDS 0.002f

int64_t song_length_frames(const song *s)
{
    return (int64_t)s->bar_count * s->frames_per_bar;
}

#if MM_DEV
int song_track_index(const song *s, const char *name)
{
    for (int track = 0; track < s->track_count; track++)
        if (!strcmp(s->track_names[track], name))
            return track;
    return -1;
}
#endif

#define SONG_PARAM_KIND(id, name, kind, fallback) kind,
static const uint8_t song_param_kinds[SONG_PARAM_COUNT] = {SONG_PARAMS(SONG_PARAM_KIND)};
#undef SONG_PARAM_KIND

void song_decode_patch(const uint8_t bytes[SONG_PARAM_COUNT], synth_patch *patch)
{
    /* One decoding loop, not one inlined decoder per parameter: smaller. */
    float value[SONG_PARAM_COUNT];
    for (int i = 0; i < SONG_PARAM_COUNT; i++)
        value[i] = song_param_value(song_param_kinds[i], bytes[i]);
    *patch = (synth_patch){
        .wave = {bytes[SONG_PARAM_OSC1], bytes[SONG_PARAM_OSC2]},
        .level = {value[SONG_PARAM_OSC1_LEVEL], value[SONG_PARAM_OSC2_LEVEL]},
        .noise_level = value[SONG_PARAM_NOISE],
        .osc2_semitones = value[SONG_PARAM_OSC2_SEMITONES] + value[SONG_PARAM_OSC2_CENTS] * 0.01f,
        .pulse_width = value[SONG_PARAM_PULSE_WIDTH],
        .amp = {value[SONG_PARAM_ATTACK], value[SONG_PARAM_DECAY], value[SONG_PARAM_SUSTAIN],
                value[SONG_PARAM_RELEASE]},
        .mod = {value[SONG_PARAM_FILTER_ATTACK], value[SONG_PARAM_FILTER_DECAY],
                value[SONG_PARAM_FILTER_SUSTAIN], value[SONG_PARAM_FILTER_RELEASE]},
        .filter = bytes[SONG_PARAM_FILTER],
        .cutoff_hz = value[SONG_PARAM_CUTOFF],
        .resonance = value[SONG_PARAM_RESONANCE],
        .key_track = value[SONG_PARAM_KEY_TRACK],
        .mod_octaves = value[SONG_PARAM_FILTER_ENV],
        .lfo_hz = value[SONG_PARAM_LFO_RATE],
        .lfo_cents = value[SONG_PARAM_VIBRATO],
        .lfo_octaves = value[SONG_PARAM_LFO_CUTOFF],
        .lfo_pulse_width = value[SONG_PARAM_LFO_PULSE_WIDTH],
        .pitch_semitones = value[SONG_PARAM_PITCH_ENV],
        .pitch_decay = value[SONG_PARAM_PITCH_DECAY],
        .slide = value[SONG_PARAM_SLIDE],
        .drive = value[SONG_PARAM_DRIVE],
        .crush_bits = bytes[SONG_PARAM_CRUSH],
        .decimate = bytes[SONG_PARAM_DECIMATE],
        .volume = value[SONG_PARAM_VOLUME],
        .pan = value[SONG_PARAM_PAN],
        .delay_send = value[SONG_PARAM_DELAY],
        .reverb_send = value[SONG_PARAM_REVERB],
        .duck = value[SONG_PARAM_DUCK],
    };
}

/* ------------------------------------------------------------ sequencing */

static int64_t song_tick_frame(const song *s, int bar, int tick)
{
    return (int64_t)bar * s->frames_per_bar + (int64_t)tick * s->frames_per_bar / SONG_TICKS_PER_BAR;
}

/* Every voice stops and the effects forget their tails: a hard cut. The
   same function serves a cut bar while playing and a seek's restart, so
   both leave the very same state. */
static void synth_player_silence(synth_player *player)
{
    memset(player->voices, 0, sizeof player->voices);
    memset(player->dc_input, 0, sizeof player->dc_input);
    memset(player->dc_output, 0, sizeof player->dc_output);
    player->duck_level = 0.0f;
    player->duck_attacking = false;
    synth_delay_clear(&player->delay);
    synth_reverb_clear(&player->reverb);
}

static void synth_player_restart(synth_player *player, int bar)
{
    synth_player_silence(player);
    player->bar = bar;
    player->tick = 0;
    player->frame = player->next_tick_frame = song_tick_frame(player->song, bar, 0);
}

/* Plays what the song has at the current tick, then moves to the next. */
static void synth_player_tick(synth_player *player)
{
    const song *s = player->song;
    int bar = player->bar, tick = player->tick;
    if (bar < s->bar_count) {
        if (tick == 0 && (s->bar_flags[bar] & SONG_BAR_CUT))
            synth_player_silence(player);
        for (int track = 0; track < s->track_count; track++) {
            int slot = bar * s->track_count + track;
            synth_voice *voices = player->voices[track];
            int entry = s->arrangement[slot];
            if (!entry) {
                /* A track whose patterns stop lets its notes ring out. */
                if (tick == 0 && bar > 0 && s->arrangement[slot - s->track_count])
                    for (int lane = 0; lane < SONG_MAX_LANES; lane++)
                        synth_voice_release(&voices[lane]);
                continue;
            }
            const song_pattern *pattern = &s->patterns[entry - 1];
            int at = s->arrangement_bar[slot] * SONG_TICKS_PER_BAR + tick;
            if (at % pattern->step_ticks)
                continue;
            int cell = pattern->first_cell + at / pattern->step_ticks;
            for (int lane = 0; lane < pattern->lanes; lane++, cell += pattern->steps) {
                uint8_t note = s->notes[cell];
                if (note == SONG_CELL_OFF)
                    synth_voice_release(&voices[lane]);
                else if (note >= SONG_CELL_NOTE) {
                    if (track == s->sidechain_track)
                        player->duck_attacking = true;
                    /* The seed names the event, so the noise of a hit does
                       not depend on what played before it. */
                    uint32_t seed = (uint32_t)(((bar * SONG_TICKS_PER_BAR + tick) * SONG_MAX_TRACKS + track) *
                                                   SONG_MAX_LANES +
                                               lane);
                    synth_voice_start(&voices[lane], &player->patches[pattern->instrument],
                                      (float)(note - SONG_CELL_NOTE),
                                      (float)s->velocities[cell] * (1.0f / SONG_VELOCITY_FULL), seed);
                }
            }
        }
    }
    if (++player->tick == SONG_TICKS_PER_BAR) {
        player->tick = 0;
        player->bar++;
    }
    player->next_tick_frame = song_tick_frame(s, player->bar, player->tick);
}

/* ------------------------------------------------------------ the player */

void synth_player_init(synth_player *player, const song *s)
{
    player->song = s;
    player->muted_tracks = 0;
    for (int i = 0; i < s->instrument_count && i < SONG_MAX_INSTRUMENTS; i++)
        song_decode_patch(s->instruments[i], &player->patches[i]);
    player->master_gain = song_param_value(SONG_KIND_GAIN, s->master_gain);
    player->duck_step = 1.0f / (SONG_DUCK_ATTACK_SECONDS * SYNTH_SAMPLE_RATE);
    player->duck_coefficient =
        synth_decay_coefficient(song_param_value(SONG_KIND_TIME, s->sidechain_time), SYNTH_SAMPLE_RATE);
    synth_delay_setup(&player->delay, s->delay_frames, song_param_value(SONG_KIND_LEVEL, s->delay_feedback),
                      song_param_value(SONG_KIND_LEVEL, s->delay_damping));
    synth_reverb_setup(&player->reverb, song_param_value(SONG_KIND_TIME, s->reverb_time),
                       song_param_value(SONG_KIND_LEVEL, s->reverb_damping));
    synth_player_restart(player, 0);
}

#if MM_DEV
void synth_player_mute(synth_player *player, uint32_t track_mask)
{
    player->muted_tracks = track_mask;
}
#endif

/* Only tests mute tracks: the release mixes every one. */
static uint32_t synth_player_muted_tracks(const synth_player *player)
{
    return MM_DEV ? player->muted_tracks : 0;
}

void synth_player_render(synth_player *player, float *stereo, int frames)
{
    const song *s = player->song;
    while (frames > 0) {
        while (player->frame >= player->next_tick_frame)
            synth_player_tick(player);
        int64_t until_tick = player->next_tick_frame - player->frame;
        int span = frames < SYNTH_PLAYER_BLOCK ? frames : SYNTH_PLAYER_BLOCK;
        if (span > until_tick)
            span = (int)until_tick;

        for (int row = 0; row < SYNTH_PLAYER_BUSES; row++) {
            memset(player->bus[row], 0, (size_t)span * sizeof(float));
            /* Muted voices play into a bus nobody hears; it is cleared too so
               it cannot grow without bound. */
            if (synth_player_muted_tracks(player))
                memset(player->muted_bus[row], 0, (size_t)span * sizeof(float));
        }
        for (int i = 0; i < span; i++) {
            if (player->duck_attacking) {
                player->duck_level += player->duck_step;
                if (player->duck_level >= 1.0f) {
                    player->duck_level = 1.0f;
                    player->duck_attacking = false;
                }
            } else {
                player->duck_level *= player->duck_coefficient;
            }
            player->duck_curve[i] = player->duck_level;
        }
        synth_bus mix = {player->bus[SONG_BUS_LEFT], player->bus[SONG_BUS_RIGHT], player->bus[SONG_BUS_DELAY],
                         player->bus[SONG_BUS_REVERB], player->duck_curve};
        synth_bus muted = {player->muted_bus[SONG_BUS_LEFT], player->muted_bus[SONG_BUS_RIGHT],
                           player->muted_bus[SONG_BUS_DELAY], player->muted_bus[SONG_BUS_REVERB],
                           player->duck_curve};
        for (int track = 0; track < s->track_count; track++)
            for (int lane = 0; lane < SONG_MAX_LANES; lane++)
                if (player->voices[track][lane].active)
                    synth_voice_render(&player->voices[track][lane],
                                       (synth_player_muted_tracks(player) >> track) & 1 ? &muted : &mix, span);
        synth_delay_process(&player->delay, mix.delay, mix.left, mix.right, span);
        synth_reverb_process(&player->reverb, mix.reverb, mix.left, mix.right, span);
        for (int i = 0; i < span; i++)
            for (int side = 0; side < 2; side++) {
                float in = (side ? mix.right[i] : mix.left[i]) * player->master_gain;
                float out = in - player->dc_input[side] + SONG_DC_POLE * player->dc_output[side];
                if (out < SONG_DC_FLUSH && out > -SONG_DC_FLUSH)
                    out = 0.0f; /* silence stays exact zeros, not subnormals */
                player->dc_input[side] = in;
                player->dc_output[side] = out;
                if (stereo)
                    *stereo++ = synth_soft_clip(out);
            }
        player->frame += span;
        frames -= span;
    }
}

void synth_player_seek(synth_player *player, int64_t frame)
{
    const song *s = player->song;
    if (frame < 0)
        frame = 0;
    int64_t bar = frame / s->frames_per_bar;
    int restart_bar = 0;
    for (int b = bar < s->bar_count ? (int)bar : s->bar_count - 1; b > 0; b--)
        if (s->bar_flags[b] & SONG_BAR_CUT) {
            restart_bar = b;
            break;
        }
    synth_player_restart(player, restart_bar);
    /* Rendering without output is the only way to get tails exactly right. */
    const int chunk = 1 << 20;
    while (player->frame < frame) {
        int64_t left = frame - player->frame;
        synth_player_render(player, 0, left < chunk ? (int)left : chunk);
    }
}
