/* song.h — songs as data, and the player that sequences them (prefixes
   song_ for the data, synth_player_ for the player).

   What it does
     A song is compact bytes made by tools/song2c from a text file
     (assets/music/README.md describes the format): instruments as one
     byte per parameter (SONG_PARAMS below), patterns as one note byte and
     one velocity byte per step and lane, and an arrangement saying which
     pattern plays on which track in every bar. The player turns it into
     44.1 kHz stereo float samples, in chunks of any size, and can seek to
     any frame exactly. It is the film's master clock: frame / 44100 is
     film time.

   Timing
     4/4 throughout; a bar has SONG_TICKS_PER_BAR ticks (so 1/32 notes and
     triplets both land on ticks) and frames_per_bar frames (105840 at
     100 BPM). Tick t of bar b starts at frame b * frames_per_bar +
     t * frames_per_bar / SONG_TICKS_PER_BAR, in integers.

   Exactness
     Rendering [0, N) at once, in chunks of any sizes, or after
     synth_player_seek(k), gives bit-identical samples: events happen at
     fixed frames, every voice and effect is stepped one frame at a time in
     a fixed order, and no state depends on chunk boundaries. A bar marked
     "cut" silences every voice and clears the effects, so the state after
     it depends only on the song: seek restarts from the last cut at or
     before the target and renders silently from there (a seek to the end
     of Missing Mesh renders 6 bars, not 66: 70 ms).

   Sidechain
     Every note on the song's sidechain track (the kick) dips the voices
     whose patch has duck > 0, over 2 ms, recovering in sidechain_time:
     the bass and pads make room for the kick, which keeps it audible
     (and detectable) in the full mix.

   How to use
     static synth_player player;                  // about 600 KB: keep it static
     synth_player_init(&player, &song_missing_mesh);
     synth_player_seek(&player, start_frame);     // optional
     synth_player_render(&player, stereo, 1024);  // interleaved L R floats, |x| < 1
     player.frame                                 // the next frame to render
     song_length_frames(&song_missing_mesh)       // where the film ends

     The player is not thread-safe: seek and render from one thread (or
     under the audio device's lock). Rendering needs no allocation. */
#ifndef MM_SYNTH_SONG_H
#define MM_SYNTH_SONG_H

#include <stdint.h>

#include "config.h"
#include "synth/synth.h"

#define SONG_TICKS_PER_BAR 96
#define SONG_MAX_TRACKS 12
#define SONG_MAX_LANES 4 /* voices a track plays at once: one per lane */
#define SONG_MAX_INSTRUMENTS 64
#define SONG_MAX_PATTERNS 254 /* arrangement bytes: 0 = none, else index + 1 */
#define SONG_MAX_BARS 255

/* A note byte: nothing happens, note off, or note on (MIDI note + 2). */
#define SONG_CELL_EMPTY 0
#define SONG_CELL_OFF 1
#define SONG_CELL_NOTE 2
#define SONG_MAX_NOTE 127
/* Velocity bytes run 1..SONG_VELOCITY_FULL; amplitude is v / full. */
#define SONG_VELOCITY_FULL 9

#define SONG_NO_TRACK 255

/* bar_flags bits. */
#define SONG_BAR_CUT 1

/* How a parameter byte maps to its value (song_param_value). */
typedef enum song_kind {
    SONG_KIND_WAVE,        /* synth_wave */
    SONG_KIND_FILTER,      /* synth_filter_mode */
    SONG_KIND_LEVEL,       /* b / 255: 0..1 */
    SONG_KIND_PAN,         /* signed b / 127: -1..1 */
    SONG_KIND_TIME,        /* 0.001 (2^(b/16) - 1) s: 0, 44 us .. 62 s; 4.4 % steps above 10 ms */
    SONG_KIND_CUTOFF,      /* 16.35 Hz * 2^(b/24): C-0 .. 25.9 kHz in quarter tones */
    SONG_KIND_RATE,        /* 0.05 Hz * 2^(b/24): 0.05 .. 78 Hz */
    SONG_KIND_SEMITONES,   /* signed b semitones */
    SONG_KIND_CENTS,       /* signed b cents */
    SONG_KIND_DEPTH_CENTS, /* b cents: 0..255 */
    SONG_KIND_OCTAVES,     /* signed b / 16 octaves: -8..7.94 */
    SONG_KIND_SLIDE,       /* signed b / 2 semitones per second */
    SONG_KIND_GAIN,        /* b / 32: 0..7.97 */
    SONG_KIND_BITS,        /* b bits, 0 (off) .. 16 */
    SONG_KIND_HOLD,        /* b frames, 1 (off) .. 64 */
    SONG_KIND_COUNT
} song_kind;

/* Every instrument parameter: id, name in the song file, kind, default
   (in the kind's unit). The order is the order of an instrument's bytes. */
#define SONG_PARAMS(X)                                                                                       \
    X(OSC1, "osc1", SONG_KIND_WAVE, SYNTH_WAVE_SAW)                                                          \
    X(OSC1_LEVEL, "osc1_level", SONG_KIND_LEVEL, 1.0)                                                        \
    X(OSC2, "osc2", SONG_KIND_WAVE, SYNTH_WAVE_OFF)                                                          \
    X(OSC2_LEVEL, "osc2_level", SONG_KIND_LEVEL, 1.0)                                                        \
    X(OSC2_SEMITONES, "osc2_semitones", SONG_KIND_SEMITONES, 0)                                              \
    X(OSC2_CENTS, "osc2_cents", SONG_KIND_CENTS, 0)                                                          \
    X(NOISE, "noise", SONG_KIND_LEVEL, 0)                                                                    \
    X(PULSE_WIDTH, "pulse_width", SONG_KIND_LEVEL, 0.5)                                                      \
    X(ATTACK, "attack", SONG_KIND_TIME, 0.002)                                                               \
    X(DECAY, "decay", SONG_KIND_TIME, 0.5)                                                                   \
    X(SUSTAIN, "sustain", SONG_KIND_LEVEL, 1.0)                                                              \
    X(RELEASE, "release", SONG_KIND_TIME, 0.1)                                                               \
    X(FILTER, "filter", SONG_KIND_FILTER, SYNTH_FILTER_OFF)                                                  \
    X(CUTOFF, "cutoff", SONG_KIND_CUTOFF, 2000)                                                              \
    X(RESONANCE, "resonance", SONG_KIND_LEVEL, 0)                                                            \
    X(KEY_TRACK, "key_track", SONG_KIND_LEVEL, 0)                                                            \
    X(FILTER_ENV, "filter_env", SONG_KIND_OCTAVES, 0)                                                        \
    X(FILTER_ATTACK, "filter_attack", SONG_KIND_TIME, 0)                                                     \
    X(FILTER_DECAY, "filter_decay", SONG_KIND_TIME, 0.3)                                                     \
    X(FILTER_SUSTAIN, "filter_sustain", SONG_KIND_LEVEL, 0)                                                  \
    X(FILTER_RELEASE, "filter_release", SONG_KIND_TIME, 0.3)                                                 \
    X(LFO_RATE, "lfo_rate", SONG_KIND_RATE, 5.0)                                                             \
    X(VIBRATO, "vibrato", SONG_KIND_DEPTH_CENTS, 0)                                                          \
    X(LFO_CUTOFF, "lfo_cutoff", SONG_KIND_OCTAVES, 0)                                                        \
    X(LFO_PULSE_WIDTH, "lfo_pulse_width", SONG_KIND_LEVEL, 0)                                                \
    X(PITCH_ENV, "pitch_env", SONG_KIND_SEMITONES, 0)                                                        \
    X(PITCH_DECAY, "pitch_decay", SONG_KIND_TIME, 0.05)                                                      \
    X(SLIDE, "slide", SONG_KIND_SLIDE, 0)                                                                    \
    X(DRIVE, "drive", SONG_KIND_GAIN, 0)                                                                     \
    X(CRUSH, "crush", SONG_KIND_BITS, 0)                                                                     \
    X(DECIMATE, "decimate", SONG_KIND_HOLD, 1)                                                               \
    X(VOLUME, "volume", SONG_KIND_LEVEL, 0.5)                                                                \
    X(PAN, "pan", SONG_KIND_PAN, 0)                                                                          \
    X(DELAY, "delay", SONG_KIND_LEVEL, 0)                                                                    \
    X(REVERB, "reverb", SONG_KIND_LEVEL, 0)                                                                  \
    X(DUCK, "duck", SONG_KIND_LEVEL, 0)

#define SONG_PARAM_ID(id, name, kind, value) SONG_PARAM_##id,
enum song_param { SONG_PARAMS(SONG_PARAM_ID) SONG_PARAM_COUNT };
#undef SONG_PARAM_ID

/* Names of the enumerated kinds, in enum order (for tools). */
#define SONG_WAVE_NAMES "off", "saw", "pulse", "triangle", "sine"
#define SONG_FILTER_NAMES "off", "lowpass", "highpass", "bandpass"

/* The value a parameter byte stands for, in the kind's unit. */
static inline float song_param_value(int kind, uint8_t byte)
{
    float signed_byte = (float)(int8_t)byte, b = (float)byte;
    switch (kind) {
    case SONG_KIND_LEVEL: return b * (1.0f / 255);
    case SONG_KIND_PAN: return signed_byte * (1.0f / 127);
    case SONG_KIND_TIME: return 0.001f * (synth_exp2(b * (1.0f / 16)) - 1.0f);
    case SONG_KIND_CUTOFF: return 16.3515979f * synth_exp2(b * (1.0f / 24));
    case SONG_KIND_RATE: return 0.05f * synth_exp2(b * (1.0f / 24));
    case SONG_KIND_SEMITONES:
    case SONG_KIND_CENTS: return signed_byte;
    case SONG_KIND_OCTAVES: return signed_byte * (1.0f / 16);
    case SONG_KIND_SLIDE: return signed_byte * 0.5f;
    case SONG_KIND_GAIN: return b * (1.0f / 32);
    default: return b; /* enums, bits, hold frames, depth in cents */
    }
}

typedef struct song_pattern {
    uint16_t first_cell; /* lane l, step s at notes[first_cell + l * steps + s] */
    uint16_t steps;      /* per lane */
    uint8_t instrument;
    uint8_t lanes;
    uint8_t step_ticks; /* ticks a step lasts: 6 = 1/16 note */
} song_pattern;

typedef struct song {
    int32_t frames_per_bar;
    uint8_t bar_count, track_count, instrument_count, pattern_count;
    int32_t delay_frames;
    uint8_t delay_feedback, delay_damping; /* SONG_KIND_LEVEL */
    uint8_t reverb_time;                   /* SONG_KIND_TIME */
    uint8_t reverb_damping;                /* SONG_KIND_LEVEL */
    uint8_t master_gain;                   /* SONG_KIND_GAIN */
    uint8_t sidechain_track;               /* its notes duck the others; SONG_NO_TRACK for none */
    uint8_t sidechain_time;                /* SONG_KIND_TIME: the duck's recovery to -60 dB */
    const uint8_t (*instruments)[SONG_PARAM_COUNT];
    const song_pattern *patterns;
    const uint8_t *notes, *velocities; /* parallel, indexed by pattern cells */
    const uint8_t *arrangement;        /* [bar * track_count + track]: pattern + 1, 0 none */
    const uint8_t *arrangement_bar;    /* the same cells: which bar of the pattern plays */
    const uint8_t *bar_flags;          /* [bar]: SONG_BAR_CUT */
#if MM_DEV
    const char *const *track_names;
#endif
} song;

/* The film's song, from build/gen/song_data.h (src/synth/song_data.c). */
extern const song song_missing_mesh;

/* The song's length: bar_count bars. */
int64_t song_length_frames(const song *s);

/* An instrument's bytes as a synth_patch. */
void song_decode_patch(const uint8_t bytes[SONG_PARAM_COUNT], synth_patch *patch);

#if MM_DEV
/* The index of the track of that name, or -1 (for solos and tests). */
int song_track_index(const song *s, const char *name);
#endif

/* ------------------------------------------------------------ the player */

/* Frames mixed at once between events; a bus of this size lives in the player. */
#define SYNTH_PLAYER_BLOCK 256
#define SYNTH_PLAYER_BUSES 4

typedef struct synth_player {
    const song *song;
    int64_t frame;           /* the next frame render produces */
    int64_t next_tick_frame; /* where tick (bar, tick) happens */
    int bar, tick;
    uint32_t muted_tracks; /* bit t silences track t (its voices still run) */
    float master_gain;
    float dc_input[2], dc_output[2]; /* the master's DC blocker, left and right */
    float duck_level, duck_step, duck_coefficient;
    bool duck_attacking;
    float duck_curve[SYNTH_PLAYER_BLOCK];
    synth_patch patches[SONG_MAX_INSTRUMENTS];
    synth_voice voices[SONG_MAX_TRACKS][SONG_MAX_LANES];
    synth_delay delay;
    synth_reverb reverb;
    float bus[SYNTH_PLAYER_BUSES][SYNTH_PLAYER_BLOCK]; /* left, right, delay send, reverb send */
    float muted_bus[SYNTH_PLAYER_BUSES][SYNTH_PLAYER_BLOCK];
} synth_player;

/* The state at frame 0 of the song (which must outlive the player). */
void synth_player_init(synth_player *player, const song *s);

/* The state as if frames [0, frame) had been rendered. Past the end the
   song is silence, tails aside. */
void synth_player_seek(synth_player *player, int64_t frame);

/* The next `frames` frames, interleaved left, right; stereo may be NULL
   to advance without output. */
void synth_player_render(synth_player *player, float *stereo, int frames);

#if MM_DEV
/* Tracks whose bit is set in track_mask are left out of the mix from now
   on (0 = all play). Dev build only (tests): the release mixes every track. */
void synth_player_mute(synth_player *player, uint32_t track_mask);
#endif

#endif
