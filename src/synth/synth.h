/* synth.h — the intro's software synthesizer: voices and effects (prefix synth_).

   What it does
     A subtractive synthesizer small enough for a 64 KiB intro. A voice is
     two oscillators (saw, pulse, triangle, sine; saw and pulse band-limited
     with polyBLEP) plus white noise, an optional drive stage (soft clip),
     a resonant state-variable filter (low-, high- or band-pass; cutoff
     moved by its own ADSR, an LFO and the key), a bit crusher and sample
     decimator, and an ADSR amplitude envelope. Pitch moves with an LFO
     (vibrato), a decaying pitch envelope (drums) and a constant slide
     (falls). Voices add into four buses: dry left and right, a delay send
     and a reverb send, scaled on the way by a sidechain duck curve when
     the bus has one; the effects are a stereo ping-pong delay and an
     8-line feedback-delay-network reverb. synth_soft_clip is the master's
     limiter. src/synth/song.h sequences all of this from song data.

   Determinism
     Integer noise (a 32-bit LCG seeded per note), float arithmetic in a
     fixed order and no libm call anywhere: synth_exp2 and synth_sine are
     polynomials of our own, so a patch and a seed give bit-identical
     samples on every run, compiler and C library.

   How to use
     synth_patch patch = {                     // units in the field comments
         .wave = { SYNTH_WAVE_SAW }, .level = { 1.0f },
         .amp = { 0.01f, 0.3f, 0.7f, 0.5f },   // attack, decay, sustain, release
         .filter = SYNTH_FILTER_LOWPASS, .cutoff_hz = 1200, .resonance = 0.3f,
         .volume = 0.5f,
     };
     synth_voice voice;
     synth_voice_start(&voice, &patch, 57, 1.0f, seed);  // A3, full velocity
     synth_bus bus = { left, right, delay_send, reverb_send, NULL };  // zeroed by you; NULL: no duck
     synth_voice_render(&voice, &bus, frames);           // adds into the bus
     synth_voice_release(&voice);                        // note off
     ...while (voice.active) render...

     static synth_reverb reverb;                         // large: keep static
     synth_reverb_setup(&reverb, 3.0f, 0.4f);            // T60 3 s, damping
     synth_reverb_process(&reverb, reverb_send, left, right, frames);

   Typical values
     Times are "time to -60 dB" for decay and release (the envelope moves
     1000x closer to its target in that time) and linear for attack: pads
     attack 1 s, release 3 s; plucks decay 0.2 s, sustain 0; kick pitch
     envelope +24 semitones decaying in 0.08 s. Resonance 0 is flat, 0.9
     whistles, 1 self-oscillates. Sum of voice volumes about 1 keeps the
     master out of its clipper. */
#ifndef MM_SYNTH_SYNTH_H
#define MM_SYNTH_SYNTH_H

#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#define SYNTH_SAMPLE_RATE 44100
/* Pitch, LFO and filter cutoff are updated every this many frames: 0.36 ms,
   well below what an ear resolves, and it keeps exp2 and tan off the
   per-sample path. */
#define SYNTH_CONTROL_FRAMES 16
/* Envelopes finish (and voices stop) below this level: -60 dB. */
#define SYNTH_SILENT_LEVEL 0.001f
/* log2(1 / SYNTH_SILENT_LEVEL): the octaves a "time to -60 dB" falls. */
#define SYNTH_SILENT_OCTAVES 9.9657843f
#define SYNTH_PI 3.14159265f
/* The filter's highest cutoff, as a fraction of the sample rate: tan()
   and the SVF stay well conditioned below Nyquist. */
#define SYNTH_CUTOFF_MAX_FRACTION 0.45f
#define SYNTH_CUTOFF_MIN_HZ 20.0f
#define SYNTH_PULSE_WIDTH_MIN 0.05f
#define SYNTH_PULSE_WIDTH_MAX 0.95f

typedef enum synth_wave {
    SYNTH_WAVE_OFF,
    SYNTH_WAVE_SAW,
    SYNTH_WAVE_PULSE, /* width in synth_patch.pulse_width; 0.5 = square */
    SYNTH_WAVE_TRIANGLE,
    SYNTH_WAVE_SINE,
    SYNTH_WAVE_COUNT
} synth_wave;

typedef enum synth_filter_mode {
    SYNTH_FILTER_OFF,
    SYNTH_FILTER_LOWPASS,
    SYNTH_FILTER_HIGHPASS,
    SYNTH_FILTER_BANDPASS,
    SYNTH_FILTER_COUNT
} synth_filter_mode;

typedef struct synth_adsr {
    float attack;  /* seconds, linear rise from the current level to 1 */
    float decay;   /* seconds to -60 dB of the way from 1 to sustain */
    float sustain; /* level 0..1 held while the note is on */
    float release; /* seconds to -60 dB after note off */
} synth_adsr;

/* An instrument: everything a voice needs, in physical units. */
typedef struct synth_patch {
    uint8_t wave[2];       /* synth_wave of oscillators 1 and 2 */
    float level[2];        /* their mix levels, 0..1 */
    float noise_level;     /* white noise, 0..1 */
    float osc2_semitones;  /* oscillator 2's offset; 0.07 = 7 cents of detune */
    float pulse_width;     /* 0..1 of the period high; 0.5 = square */
    synth_adsr amp;        /* amplitude envelope */
    synth_adsr mod;        /* filter envelope */
    uint8_t filter;        /* synth_filter_mode */
    float cutoff_hz;       /* 20 .. 0.45 * sample rate */
    float resonance;       /* 0 flat .. 1 self-oscillation */
    float key_track;       /* 0..1: 1 moves the cutoff an octave per octave from C-4 */
    float mod_octaves;     /* filter envelope depth, signed octaves */
    float lfo_hz;          /* one LFO per voice, sine, restarting at note on */
    float lfo_cents;       /* vibrato depth */
    float lfo_octaves;     /* cutoff wobble depth */
    float lfo_pulse_width; /* PWM depth, added to pulse_width */
    float pitch_semitones; /* pitch envelope start offset (kick: +24) */
    float pitch_decay;     /* seconds for it to fall to -60 dB of itself */
    float slide;           /* semitones per second, negative falls */
    float drive;           /* gain into a soft clip before the filter; 0 = off */
    int crush_bits;        /* quantise to this many bits; 0 = off */
    int decimate;          /* hold each sample this many frames; 0 or 1 = off */
    float volume;          /* 0..1 */
    float pan;             /* -1 left .. 1 right, constant power */
    float delay_send;      /* 0..1 into the delay bus */
    float reverb_send;     /* 0..1 into the reverb bus */
    float duck;            /* 0..1: how far the bus's duck curve pulls this voice down */
} synth_patch;

/* Where voices add their output; arrays of the rendered frame count.
   duck, when not NULL, is a sidechain curve 0..1 per frame: a voice whose
   patch has duck d is scaled by 1 - d * curve (the kick pumping the bass). */
typedef struct synth_bus {
    float *left, *right, *delay, *reverb;
    const float *duck;
} synth_bus;

typedef enum synth_stage {
    SYNTH_STAGE_OFF,
    SYNTH_STAGE_ATTACK,
    SYNTH_STAGE_DECAY,
    SYNTH_STAGE_RELEASE
} synth_stage;

typedef struct synth_envelope {
    float level;
    float attack_step;       /* level added per step while attacking */
    float decay_coefficient; /* distance to sustain kept per step */
    float release_coefficient;
    float sustain;
    uint8_t stage; /* synth_stage */
} synth_envelope;

/* A topology-preserving state-variable filter (Zavalishin's TPT form of
   the Chamberlin SVF): stable at every cutoff and resonance, no delay-free
   loop, and cheap to retune. */
typedef struct synth_filter {
    float a1, a2, a3, damping; /* coefficients from synth_filter_tune */
    float state1, state2;      /* the two integrators */
    uint8_t mode;              /* synth_filter_mode */
} synth_filter;

typedef struct synth_voice {
    const synth_patch *patch;
    bool active;
    bool released;
    float note;         /* MIDI note number */
    float phase[2];     /* oscillator phases, cycles 0..1 */
    float increment[2]; /* cycles per frame */
    float inverse_increment[2];
    float pulse_width;
    float pitch_offset;             /* pitch envelope, semitones, decaying */
    float pitch_coefficient;        /* per control step */
    float slide_offset;             /* semitones slid so far */
    float lfo_phase, lfo_increment; /* cycles, per control step */
    int control_countdown;
    synth_envelope amp, mod; /* mod steps once per control step */
    synth_filter filter;
    uint32_t noise;    /* LCG state */
    float crush_scale; /* levels per unit; 0 = off */
    float held_sample;
    int hold_countdown;
    float gain_left, gain_right, gain_delay, gain_reverb;
} synth_voice;

/* ------------------------------------------------------------ maths */

/* 2^x without libm: a power of two built in the exponent bits times a
   degree-5 polynomial of the fraction, fitted for relative error (below
   2e-7, 0.0003 cents) with p(0) = 1 and p(1) = 2, so whole octaves are
   exact and the curve is continuous from one octave to the next. */
static inline float synth_exp2(float x)
{
    if (x < -126.0f)
        return 0.0f;
    if (x > 127.0f)
        x = 127.0f;
    int whole = (int)x;
    if ((float)whole > x)
        whole--;
    float t = x - (float)whole;
    float p =
        1.0f + t * (0.693152308f +
                    t * (0.240156127f + t * (0.0558231905f + t * (0.00899005710f + t * 0.00187831773f))));
    uint32_t bits = (uint32_t)(whole + 127) << 23;
    float scale;
    memcpy(&scale, &bits, sizeof scale);
    return p * scale;
}

/* sin(2 pi phase) for any phase: folded to a quarter wave and a degree-9
   odd polynomial (error below 4e-6, harmonics below -100 dB). */
static inline float synth_sine(float phase)
{
    float x = phase - (float)(int)phase; /* -1..1 */
    if (x < 0.0f)
        x += 1.0f;
    if (x >= 0.5f)
        x -= 1.0f; /* -0.5..0.5 */
    if (x > 0.25f)
        x = 0.5f - x;
    else if (x < -0.25f)
        x = -0.5f - x; /* -0.25..0.25, same sine */
    float a = x * (2.0f * SYNTH_PI), a2 = a * a;
    return a * (1.0f + a2 * (-1.0f / 6 + a2 * (1.0f / 120 + a2 * (-1.0f / 5040 + a2 * (1.0f / 362880)))));
}

/* A tanh-like clipper: the Pade approximant x(27 + x^2) / (27 + 9 x^2),
   1 with zero slope at |x| = 3 and clamped beyond, so it is bounded by 1,
   odd, monotonic and smooth. Float rounding just below 3 can overshoot 1
   by an ulp, hence the clamp on the way out too. */
static inline float synth_soft_clip(float x)
{
    if (x > 3.0f)
        x = 3.0f;
    if (x < -3.0f)
        x = -3.0f;
    float x2 = x * x;
    float y = x * (27.0f + x2) / (27.0f + 9.0f * x2);
    return y > 1.0f ? 1.0f : y < -1.0f ? -1.0f : y;
}

/* Frequency in Hz of a (fractional) MIDI note; 69 = A-4 = 440 Hz. */
static inline float synth_note_hz(float note)
{
    return 440.0f * synth_exp2((note - 69.0f) * (1.0f / 12));
}

/* Per-step multiplier that falls 60 dB in `seconds` at `steps_per_second`. */
static inline float synth_decay_coefficient(float seconds, float steps_per_second)
{
    if (seconds <= 0.0f)
        return 0.0f;
    return synth_exp2(-SYNTH_SILENT_OCTAVES / (seconds * steps_per_second));
}

/* ------------------------------------------------------------ filter */

void synth_filter_tune(synth_filter *filter, int mode, float cutoff_hz, float resonance);

static inline float synth_filter_process(synth_filter *f, float input)
{
    float v3 = input - f->state2;
    float v1 = f->a1 * f->state1 + f->a2 * v3;
    float v2 = f->state2 + f->a2 * f->state1 + f->a3 * v3;
    f->state1 = 2.0f * v1 - f->state1;
    f->state2 = 2.0f * v2 - f->state2;
    switch (f->mode) {
    case SYNTH_FILTER_LOWPASS: return v2;
    case SYNTH_FILTER_HIGHPASS: return input - f->damping * v1 - v2;
    case SYNTH_FILTER_BANDPASS: return v1;
    default: return input;
    }
}

/* ------------------------------------------------------------ voices */

/* Starts a note. A silent voice starts from scratch (phases, filter and
   envelopes at zero); a sounding one keeps its phases and filter and
   attacks from its current level, so a retrigger does not click. seed
   picks the noise sequence. The patch must outlive the voice's sound. */
void synth_voice_start(synth_voice *voice, const synth_patch *patch, float note, float velocity,
                       uint32_t seed);

/* Note off: both envelopes go to their release. */
void synth_voice_release(synth_voice *voice);

/* Adds `frames` samples of the voice into the bus; clears voice->active
   when its amplitude envelope has finished. */
void synth_voice_render(synth_voice *voice, const synth_bus *bus, int frames);

/* ------------------------------------------------------------ effects */

/* Longest delay time, frames (1.49 s); a power of two for ring indexing. */
#define SYNTH_DELAY_MAX_FRAMES 65536

/* Ping-pong delay: the send is heard first on the left after `frames`,
   then on the right after twice that, each echo `feedback` times the one
   before and a little darker (`damping` 0..1 low-passes the loop). */
typedef struct synth_delay {
    float left[SYNTH_DELAY_MAX_FRAMES], right[SYNTH_DELAY_MAX_FRAMES];
    uint32_t position;
    int frames;
    float feedback, damping, damped;
} synth_delay;

/* Sets the parameters and clears the lines. frames 1..SYNTH_DELAY_MAX_FRAMES-1. */
void synth_delay_setup(synth_delay *delay, int frames, float feedback, float damping);
/* Silences the lines (a hard cut), keeping the parameters. */
void synth_delay_clear(synth_delay *delay);
/* Reads `frames` of mono send, adds the echoes into left and right. */
void synth_delay_process(synth_delay *delay, const float *send, float *left, float *right, int frames);

#define SYNTH_REVERB_LINES 8
#define SYNTH_REVERB_DIFFUSERS 4
/* Sum of the line lengths (see synth.c) and of the diffusers. */
#define SYNTH_REVERB_LINE_STORAGE 16384
#define SYNTH_REVERB_DIFFUSER_STORAGE 1024

/* The reverb: the send passes four allpass diffusers, then an 8-line
   feedback delay network mixed by a Hadamard matrix; every line loses
   what makes the tail fall 60 dB in `seconds` and is low-passed by
   `damping` (0 bright .. 1 dark). Left and right read the lines with
   orthogonal sign patterns, so the tail is wide and decorrelated. */
typedef struct synth_reverb {
    float lines[SYNTH_REVERB_LINE_STORAGE];
    float diffusers[SYNTH_REVERB_DIFFUSER_STORAGE];
    int line_position[SYNTH_REVERB_LINES];
    int diffuser_position[SYNTH_REVERB_DIFFUSERS];
    float line_gain[SYNTH_REVERB_LINES];
    float damped[SYNTH_REVERB_LINES];
    float damping;
} synth_reverb;

void synth_reverb_setup(synth_reverb *reverb, float seconds, float damping);
void synth_reverb_clear(synth_reverb *reverb);
/* Reads `frames` of mono send, adds the wet stereo signal into left and right. */
void synth_reverb_process(synth_reverb *reverb, const float *send, float *left, float *right, int frames);

#endif
