/* The synthesizer's voices and effects: see synth.h for the manual. */
#include "synth/synth.h"

#define SYNTH_CONTROL_RATE ((float)SYNTH_SAMPLE_RATE / SYNTH_CONTROL_FRAMES)
/* Past this many cycles per frame polyBLEP's two corrections overlap. */
#define SYNTH_INCREMENT_MAX 0.45f
/* Resonance 1 leaves this much damping: a ringing peak of about +34 dB,
   still stable. */
#define SYNTH_DAMPING_MIN 0.02f
/* Numerical Recipes' 32-bit LCG: full period, one multiply a sample. */
#define SYNTH_LCG_MULTIPLIER 1664525u
#define SYNTH_LCG_INCREMENT 1013904223u
#define SYNTH_NOISE_SEED_MIX 2654435761u
/* The top 24 bits of the LCG as a float in [-1, 1), exactly. */
#define SYNTH_NOISE_SCALE (1.0f / 8388608.0f)

/* Reverb geometry: mutually prime line lengths between 25 and 53 ms give
   an even echo density; Schroeder's diffuser lengths and gain smear the
   onset. */
#define SYNTH_REVERB_LINE_LIST(X) X(1117) X(1277) X(1433) X(1601) X(1777) X(1949) X(2129) X(2339)
#define SYNTH_REVERB_DIFFUSER_LIST(X) X(142) X(107) X(379) X(277)
#define SYNTH_LIST_ELEMENT(frames) frames,
#define SYNTH_LIST_SUM(frames) +frames
static const int16_t synth_reverb_line_frames[SYNTH_REVERB_LINES] = {
    SYNTH_REVERB_LINE_LIST(SYNTH_LIST_ELEMENT)};
static const int16_t synth_reverb_diffuser_frames[SYNTH_REVERB_DIFFUSERS] = {
    SYNTH_REVERB_DIFFUSER_LIST(SYNTH_LIST_ELEMENT)};
_Static_assert(0 SYNTH_REVERB_LINE_LIST(SYNTH_LIST_SUM) <= SYNTH_REVERB_LINE_STORAGE,
               "reverb lines overflow");
_Static_assert(0 SYNTH_REVERB_DIFFUSER_LIST(SYNTH_LIST_SUM) <= SYNTH_REVERB_DIFFUSER_STORAGE,
               "reverb diffusers overflow");
#define SYNTH_DIFFUSER_GAIN 0.6f
#define SYNTH_REVERB_OUTPUT_GAIN 0.3f
/* 1/sqrt(8): makes the 8x8 Hadamard matrix orthonormal (lossless). */
#define SYNTH_HADAMARD_SCALE 0.353553391f
/* Below this a recirculating sample is flushed to zero: a tail left alone
   would crawl into subnormal floats, which are slow on x86. */
#define SYNTH_FLUSH_LEVEL 1e-15f

/* ------------------------------------------------------------ envelopes */

static void synth_envelope_start(synth_envelope *envelope, const synth_adsr *adsr, float steps_per_second)
{
    /* A zero attack jumps to full level on the first step. */
    envelope->attack_step = adsr->attack > 0.0f ? 1.0f / (adsr->attack * steps_per_second) : 2.0f;
    envelope->decay_coefficient = synth_decay_coefficient(adsr->decay, steps_per_second);
    envelope->release_coefficient = synth_decay_coefficient(adsr->release, steps_per_second);
    envelope->sustain = adsr->sustain;
    envelope->stage = SYNTH_STAGE_ATTACK;
}

static float synth_envelope_step(synth_envelope *envelope)
{
    switch (envelope->stage) {
    case SYNTH_STAGE_ATTACK:
        envelope->level += envelope->attack_step;
        if (envelope->level >= 1.0f) {
            envelope->level = 1.0f;
            envelope->stage = SYNTH_STAGE_DECAY;
        }
        break;
    case SYNTH_STAGE_DECAY:
        envelope->level =
            envelope->sustain + (envelope->level - envelope->sustain) * envelope->decay_coefficient;
        if (envelope->sustain <= 0.0f && envelope->level < SYNTH_SILENT_LEVEL) {
            envelope->level = 0.0f;
            envelope->stage = SYNTH_STAGE_OFF;
        }
        break;
    case SYNTH_STAGE_RELEASE:
        envelope->level *= envelope->release_coefficient;
        if (envelope->level < SYNTH_SILENT_LEVEL) {
            envelope->level = 0.0f;
            envelope->stage = SYNTH_STAGE_OFF;
        }
        break;
    default: break;
    }
    return envelope->level;
}

/* ------------------------------------------------------------ filter */

void synth_filter_tune(synth_filter *filter, int mode, float cutoff_hz, float resonance)
{
    const float highest = SYNTH_CUTOFF_MAX_FRACTION * SYNTH_SAMPLE_RATE;
    if (cutoff_hz < SYNTH_CUTOFF_MIN_HZ)
        cutoff_hz = SYNTH_CUTOFF_MIN_HZ;
    if (cutoff_hz > highest)
        cutoff_hz = highest;
    /* g = tan(pi fc / fs) by its [5/4] Pade approximant: 0.01% off at the
       highest cutoff and exact in the limit of low ones. */
    float x = SYNTH_PI * cutoff_hz / SYNTH_SAMPLE_RATE, x2 = x * x;
    float g = x * (945.0f - 105.0f * x2 + x2 * x2) / (945.0f - 420.0f * x2 + 15.0f * x2 * x2);
    float damping = 2.0f - 2.0f * resonance;
    if (damping < SYNTH_DAMPING_MIN)
        damping = SYNTH_DAMPING_MIN;
    filter->damping = damping;
    filter->a1 = 1.0f / (1.0f + g * (g + damping));
    filter->a2 = g * filter->a1;
    filter->a3 = g * filter->a2;
    filter->mode = (uint8_t)mode;
}

/* ------------------------------------------------------------ voices */

/* The polynomial band-limited step residual (Valimaki's polyBLEP) of a
   unit-phase discontinuity at phase 0, for a wave that jumps up by 2. */
static float synth_poly_blep(float phase, float increment, float inverse_increment)
{
    if (phase < increment) {
        float x = phase * inverse_increment;
        return x + x - x * x - 1.0f;
    }
    if (phase > 1.0f - increment) {
        float x = (phase - 1.0f) * inverse_increment;
        return x * x + x + x + 1.0f;
    }
    return 0.0f;
}

static float synth_oscillator(synth_voice *voice, int which, int wave)
{
    float phase = voice->phase[which], increment = voice->increment[which];
    float inverse = voice->inverse_increment[which], out;
    switch (wave) {
    case SYNTH_WAVE_SAW: out = phase + phase - 1.0f - synth_poly_blep(phase, increment, inverse); break;
    case SYNTH_WAVE_PULSE: {
        float width = voice->pulse_width, falling = phase - width;
        if (falling < 0.0f)
            falling += 1.0f;
        /* Less the pulse's mean, 2 width - 1, so narrow pulses carry no DC. */
        out = (phase < width ? 1.0f : -1.0f) + synth_poly_blep(phase, increment, inverse) -
              synth_poly_blep(falling, increment, inverse) + 1.0f - width - width;
        break;
    }
    case SYNTH_WAVE_TRIANGLE: {
        /* Its corners alias at 1/n^2, quiet enough to leave unfiltered. */
        float distance = phase - 0.5f;
        out = 1.0f - 4.0f * (distance < 0.0f ? -distance : distance);
        break;
    }
    case SYNTH_WAVE_SINE: out = synth_sine(phase); break;
    default: return 0.0f;
    }
    phase += increment;
    if (phase >= 1.0f)
        phase -= 1.0f;
    voice->phase[which] = phase;
    return out;
}

static void synth_set_increment(synth_voice *voice, int which, float note)
{
    if (note < 0.0f)
        note = 0.0f;
    float increment = synth_note_hz(note) * (1.0f / SYNTH_SAMPLE_RATE);
    if (increment > SYNTH_INCREMENT_MAX)
        increment = SYNTH_INCREMENT_MAX;
    voice->increment[which] = increment;
    voice->inverse_increment[which] = 1.0f / increment;
}

/* Everything that moves slower than audio: pitch, pulse width, cutoff. */
static void synth_voice_control(synth_voice *voice)
{
    const synth_patch *patch = voice->patch;
    float lfo = synth_sine(voice->lfo_phase);
    voice->lfo_phase += voice->lfo_increment;
    if (voice->lfo_phase >= 1.0f)
        voice->lfo_phase -= 1.0f;

    float note = voice->note + voice->pitch_offset + voice->slide_offset + lfo * patch->lfo_cents * 0.01f;
    voice->pitch_offset *= voice->pitch_coefficient;
    voice->slide_offset += patch->slide * (1.0f / SYNTH_CONTROL_RATE);
    synth_set_increment(voice, 0, note);
    synth_set_increment(voice, 1, note + patch->osc2_semitones);

    float width = patch->pulse_width + lfo * patch->lfo_pulse_width;
    voice->pulse_width = width < SYNTH_PULSE_WIDTH_MIN   ? SYNTH_PULSE_WIDTH_MIN
                         : width > SYNTH_PULSE_WIDTH_MAX ? SYNTH_PULSE_WIDTH_MAX
                                                         : width;

    float mod = synth_envelope_step(&voice->mod);
    if (patch->filter != SYNTH_FILTER_OFF) {
        float octaves = patch->mod_octaves * mod + patch->lfo_octaves * lfo +
                        patch->key_track * (voice->note - 60.0f) * (1.0f / 12);
        synth_filter_tune(&voice->filter, patch->filter, patch->cutoff_hz * synth_exp2(octaves),
                          patch->resonance);
    }
    voice->control_countdown = SYNTH_CONTROL_FRAMES;
}

void synth_voice_start(synth_voice *voice, const synth_patch *patch, float note, float velocity,
                       uint32_t seed)
{
    /* A silent voice forgets everything, so what it plays depends only on
       the notes since it last fell silent. */
    if (!voice->active)
        memset(voice, 0, sizeof *voice);
    voice->patch = patch;
    voice->active = true;
    voice->released = false;
    voice->note = note;
    synth_envelope_start(&voice->amp, &patch->amp, SYNTH_SAMPLE_RATE);
    synth_envelope_start(&voice->mod, &patch->mod, SYNTH_CONTROL_RATE);
    voice->pitch_offset = patch->pitch_semitones;
    voice->pitch_coefficient = synth_decay_coefficient(patch->pitch_decay, SYNTH_CONTROL_RATE);
    voice->slide_offset = 0.0f;
    voice->lfo_phase = 0.0f;
    voice->lfo_increment = patch->lfo_hz * (1.0f / SYNTH_CONTROL_RATE);
    voice->control_countdown = 0;
    voice->noise = seed * SYNTH_NOISE_SEED_MIX + SYNTH_LCG_INCREMENT;
    voice->crush_scale = patch->crush_bits > 0 ? (float)(1 << (patch->crush_bits - 1)) : 0.0f;
    voice->hold_countdown = 0;
    voice->filter.mode = patch->filter;

    /* Constant-power pan: the angle runs a quarter turn from left to right. */
    float angle = (patch->pan + 1.0f) * 0.125f;
    float gain = velocity * patch->volume;
    voice->gain_left = gain * synth_sine(angle + 0.25f);
    voice->gain_right = gain * synth_sine(angle);
    voice->gain_delay = gain * patch->delay_send;
    voice->gain_reverb = gain * patch->reverb_send;
}

void synth_voice_release(synth_voice *voice)
{
    voice->released = true;
    if (voice->amp.stage != SYNTH_STAGE_OFF)
        voice->amp.stage = SYNTH_STAGE_RELEASE;
    if (voice->mod.stage != SYNTH_STAGE_OFF)
        voice->mod.stage = SYNTH_STAGE_RELEASE;
}

void synth_voice_render(synth_voice *voice, const synth_bus *bus, int frames)
{
    const synth_patch *patch = voice->patch;
    for (int i = 0; i < frames && voice->active; i++) {
        if (voice->control_countdown == 0)
            synth_voice_control(voice);
        voice->control_countdown--;

        float sample = 0.0f;
        for (int which = 0; which < 2; which++)
            if (patch->wave[which] != SYNTH_WAVE_OFF)
                sample += patch->level[which] * synth_oscillator(voice, which, patch->wave[which]);
        if (patch->noise_level > 0.0f) {
            voice->noise = voice->noise * SYNTH_LCG_MULTIPLIER + SYNTH_LCG_INCREMENT;
            sample += patch->noise_level * ((float)(voice->noise >> 8) * SYNTH_NOISE_SCALE - 1.0f);
        }
        if (patch->drive > 0.0f)
            sample = synth_soft_clip(sample * patch->drive);
        sample = synth_filter_process(&voice->filter, sample);
        if (voice->crush_scale > 0.0f) {
            float scaled = sample * voice->crush_scale;
            sample = (float)(int)(scaled + (scaled >= 0.0f ? 0.5f : -0.5f)) / voice->crush_scale;
        }
        if (patch->decimate > 1) {
            if (voice->hold_countdown == 0) {
                voice->held_sample = sample;
                voice->hold_countdown = patch->decimate;
            }
            voice->hold_countdown--;
            sample = voice->held_sample;
        }
        sample *= synth_envelope_step(&voice->amp);
        if (bus->duck)
            sample *= 1.0f - patch->duck * bus->duck[i];
        if (voice->amp.stage == SYNTH_STAGE_OFF)
            voice->active = false;

        bus->left[i] += sample * voice->gain_left;
        bus->right[i] += sample * voice->gain_right;
        bus->delay[i] += sample * voice->gain_delay;
        bus->reverb[i] += sample * voice->gain_reverb;
    }
}

/* ------------------------------------------------------------ delay */

#define SYNTH_DELAY_MASK (SYNTH_DELAY_MAX_FRAMES - 1)

void synth_delay_clear(synth_delay *delay)
{
    memset(delay->left, 0, sizeof delay->left);
    memset(delay->right, 0, sizeof delay->right);
    delay->position = 0;
    delay->damped = 0.0f;
}

void synth_delay_setup(synth_delay *delay, int frames, float feedback, float damping)
{
    delay->frames = frames;
    delay->feedback = feedback;
    delay->damping = damping;
    synth_delay_clear(delay);
}

void synth_delay_process(synth_delay *delay, const float *send, float *left, float *right, int frames)
{
    float keep = 1.0f - delay->damping;
    for (int i = 0; i < frames; i++) {
        uint32_t read = (delay->position - (uint32_t)delay->frames) & SYNTH_DELAY_MASK;
        float echo_left = delay->left[read], echo_right = delay->right[read];
        delay->damped += keep * (echo_right - delay->damped);
        if (delay->damped < SYNTH_FLUSH_LEVEL && delay->damped > -SYNTH_FLUSH_LEVEL)
            delay->damped = 0.0f;
        /* The send enters on the left; each side feeds the other. */
        delay->left[delay->position] = send[i] + delay->feedback * delay->damped;
        delay->right[delay->position] = delay->feedback * echo_left;
        delay->position = (delay->position + 1) & SYNTH_DELAY_MASK;
        left[i] += echo_left;
        right[i] += echo_right;
    }
}

/* ------------------------------------------------------------ reverb */

void synth_reverb_clear(synth_reverb *reverb)
{
    memset(reverb->lines, 0, sizeof reverb->lines);
    memset(reverb->diffusers, 0, sizeof reverb->diffusers);
    memset(reverb->line_position, 0, sizeof reverb->line_position);
    memset(reverb->diffuser_position, 0, sizeof reverb->diffuser_position);
    memset(reverb->damped, 0, sizeof reverb->damped);
}

void synth_reverb_setup(synth_reverb *reverb, float seconds, float damping)
{
    for (int line = 0; line < SYNTH_REVERB_LINES; line++)
        reverb->line_gain[line] = synth_exp2(-SYNTH_SILENT_OCTAVES * synth_reverb_line_frames[line] /
                                             (seconds * SYNTH_SAMPLE_RATE));
    reverb->damping = damping;
    synth_reverb_clear(reverb);
}

/* In place, the fast Walsh-Hadamard transform: three butterfly passes. */
static void synth_hadamard(float *x)
{
    for (int span = 1; span < SYNTH_REVERB_LINES; span += span)
        for (int i = 0; i < SYNTH_REVERB_LINES; i += span + span)
            for (int j = i; j < i + span; j++) {
                float a = x[j], b = x[j + span];
                x[j] = a + b;
                x[j + span] = a - b;
            }
}

void synth_reverb_process(synth_reverb *reverb, const float *send, float *left, float *right, int frames)
{
    float keep = 1.0f - reverb->damping;
    for (int i = 0; i < frames; i++) {
        float input = send[i];
        float *diffuser = reverb->diffusers;
        for (int d = 0; d < SYNTH_REVERB_DIFFUSERS; d++) {
            int *position = &reverb->diffuser_position[d];
            float stored = diffuser[*position];
            float out = stored - SYNTH_DIFFUSER_GAIN * input;
            diffuser[*position] = input + SYNTH_DIFFUSER_GAIN * out;
            if (++*position == synth_reverb_diffuser_frames[d])
                *position = 0;
            diffuser += synth_reverb_diffuser_frames[d];
            input = out;
        }

        float mixed[SYNTH_REVERB_LINES];
        float *line = reverb->lines;
        float wet_left = 0.0f, wet_right = 0.0f;
        for (int l = 0; l < SYNTH_REVERB_LINES; l++) {
            float out = line[reverb->line_position[l]] * reverb->line_gain[l];
            float damped = reverb->damped[l] + keep * (out - reverb->damped[l]);
            if (damped < SYNTH_FLUSH_LEVEL && damped > -SYNTH_FLUSH_LEVEL)
                damped = 0.0f;
            reverb->damped[l] = damped;
            mixed[l] = damped;
            /* Orthogonal sign patterns: + - + - ... and + + - - ... */
            wet_left += (l & 1) ? -damped : damped;
            wet_right += (l & 2) ? -damped : damped;
            line += synth_reverb_line_frames[l];
        }
        synth_hadamard(mixed);
        line = reverb->lines;
        for (int l = 0; l < SYNTH_REVERB_LINES; l++) {
            line[reverb->line_position[l]] = mixed[l] * SYNTH_HADAMARD_SCALE + input;
            if (++reverb->line_position[l] == synth_reverb_line_frames[l])
                reverb->line_position[l] = 0;
            line += synth_reverb_line_frames[l];
        }
        left[i] += wet_left * SYNTH_REVERB_OUTPUT_GAIN;
        right[i] += wet_right * SYNTH_REVERB_OUTPUT_GAIN;
    }
}
