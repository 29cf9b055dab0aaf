/* Tests of the synthesizer's parts (synth.h) on synthetic input: each
   oscillator, the filter, the envelopes, the modulations, the crusher, the
   delay, the reverb and the clipper do what synth.h says, measured the way
   an ear or a spectrum analyser would (harmonic amplitudes by DFT, gains of
   sines, echo times, decay of energy). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "synth/synth.h"

#define RATE SYNTH_SAMPLE_RATE
#define PI 3.14159265358979323846
/* One second: DFT bins are then exactly 1 Hz apart. */
#define SECOND RATE
/* 441 Hz divides the sample rate: every harmonic falls on a bin. */
#define TEST_HZ 441.0
/* Bins either side of a harmonic that hold its Hann-window leakage. */
#define LEAKAGE_BINS 2
#define MAX_HARMONICS 12

static float left[SECOND * 3], right[SECOND * 3], send_delay[SECOND * 3], send_reverb[SECOND * 3];

/* ------------------------------------------------------------ helpers */

static double note_of_hz(double hz)
{
    return 69.0 + 12.0 * log2(hz / 440.0);
}

/* A patch that plays oscillator 1 alone, flat, at full sustain. */
static synth_patch plain_patch(int wave)
{
    synth_patch patch = {
        .wave = {(uint8_t)wave, SYNTH_WAVE_OFF},
        .level = {1.0f, 0.0f},
        .pulse_width = 0.5f,
        .amp = {0.0f, 0.1f, 1.0f, 0.1f},
        .volume = 1.0f,
        .pan = -1.0f, /* all in the left channel, at unit gain */
    };
    return patch;
}

static void clear_buses(int frames)
{
    memset(left, 0, sizeof(float) * (size_t)frames);
    memset(right, 0, sizeof(float) * (size_t)frames);
    memset(send_delay, 0, sizeof(float) * (size_t)frames);
    memset(send_reverb, 0, sizeof(float) * (size_t)frames);
}

/* Renders `frames` of a note into `left` (cleared first). */
static void render_note(const synth_patch *patch, double hz, int frames)
{
    static synth_voice voice;
    memset(&voice, 0, sizeof voice);
    clear_buses(frames);
    synth_voice_start(&voice, patch, (float)note_of_hz(hz), 1.0f, 1);
    synth_bus bus = {left, right, send_delay, send_reverb, NULL};
    synth_voice_render(&voice, &bus, frames);
}

/* Amplitude of the component at `hz` in x[0..n), n = one second, with a
   Hann window (normalised so a unit sine reads 1), summed over the bins
   its window leaks into. */
static double amplitude_at(const float *x, int n, double hz)
{
    double power = 0;
    for (int k = (int)hz - LEAKAGE_BINS; k <= (int)hz + LEAKAGE_BINS; k++) {
        double re = 0, im = 0;
        for (int i = 0; i < n; i++) {
            double w = 0.5 - 0.5 * cos(2 * PI * i / n);
            double angle = 2 * PI * (double)k * i / n;
            re += x[i] * w * cos(angle);
            im -= x[i] * w * sin(angle);
        }
        power += re * re + im * im;
    }
    /* sum over the main lobe of |W|^2 is 3/8 n^2 for Hann; a unit sine puts
       (n/2)^2 of that on each side, times the window's power. */
    return sqrt(power / (0.375 * (double)n * n / 4.0));
}

static double energy(const float *x, int from, int to)
{
    double sum = 0;
    for (int i = from; i < to; i++)
        sum += (double)x[i] * x[i];
    return sum;
}

static double decibels(double ratio)
{
    return 20.0 * log10(ratio + 1e-30);
}

/* The largest |x| in each window of `window` frames starting at `from`. */
static double peak_in(const float *x, int from, int window)
{
    double peak = 0;
    for (int i = from; i < from + window; i++)
        peak = fmax(peak, fabs(x[i]));
    return peak;
}

/* Mean frequency from upward zero crossings in [from, to). */
static double frequency_between(const float *x, int from, int to)
{
    int first = -1, last = -1, crossings = 0;
    for (int i = from + 1; i < to; i++)
        if (x[i - 1] < 0 && x[i] >= 0) {
            if (first < 0)
                first = i;
            else
                crossings++;
            last = i;
        }
    return crossings > 0 ? (double)crossings * RATE / (last - first) : 0;
}

/* ------------------------------------------------------------ maths */

static void exp2_and_sine_match_libm(void **state)
{
    for (double x = -20; x <= 20; x += 0.0137) {
        double want = exp2(x), got = synth_exp2((float)x);
        if (fabs(got - want) > 1e-5 * want)
            fail_msg("exp2(%g) = %.9g, want %.9g", x, got, want);
    }
    for (double phase = -2; phase <= 2; phase += 0.000731) {
        double want = sin(2 * PI * phase), got = synth_sine((float)phase);
        if (fabs(got - want) > 1e-5)
            fail_msg("sine(%g) = %.9g, want %.9g", phase, got, want);
    }
}

static void notes_are_in_tune(void **state)
{
    /* Equal temperament from A-4 = 440 Hz: within a hundredth of a cent. */
    for (int note = 12; note < 128; note++) {
        double want = 440.0 * pow(2.0, (note - 69) / 12.0);
        double cents = 1200.0 * log2(synth_note_hz((float)note) / want);
        if (fabs(cents) > 0.01)
            fail_msg("note %d is %g cents off", note, cents);
    }
}

static void soft_clip_is_bounded_odd_monotonic_and_transparent_when_quiet(void **state)
{
    float previous = synth_soft_clip(-10.0f);
    for (float x = -10.0f; x <= 10.0f; x += 0.001f) {
        float y = synth_soft_clip(x);
        assert_true(fabsf(y) <= 1.0f);
        /* Monotonic to float precision: where the curve is flat, rounding
           wobbles by an ulp or two. */
        assert_true(y >= previous - 1e-6f);
        assert_true(synth_soft_clip(-x) == -y);
        if (fabsf(x) < 0.1f)
            assert_true(fabsf(y - x) <= 0.01f * fabsf(x) + 1e-7f);
        previous = y;
    }
    assert_true(synth_soft_clip(1e30f) == 1.0f);
}

/* ------------------------------------------------------------ oscillators */

static void saw_harmonics_fall_as_one_over_n(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_SAW);
    render_note(&patch, TEST_HZ, SECOND);
    double fundamental = amplitude_at(left, SECOND, TEST_HZ);
    /* An ideal saw of peak 1 has harmonics 2 / (pi n). */
    assert_true(fabs(fundamental - 2 / PI) < 0.03);
    for (int n = 2; n <= 8; n++) {
        double ratio = amplitude_at(left, SECOND, n * TEST_HZ) / fundamental;
        if (fabs(ratio * n - 1.0) > 0.1)
            fail_msg("saw harmonic %d is %.4f of the fundamental, want 1/%d", n, ratio, n);
    }
}

static void square_has_odd_harmonics_only(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_PULSE);
    render_note(&patch, TEST_HZ, SECOND);
    double fundamental = amplitude_at(left, SECOND, TEST_HZ);
    assert_true(fabs(fundamental - 4 / PI) < 0.05);
    for (int n = 2; n <= 9; n++) {
        double ratio = amplitude_at(left, SECOND, n * TEST_HZ) / fundamental;
        if (n % 2 && fabs(ratio * n - 1.0) > 0.1)
            fail_msg("square harmonic %d is %.4f of the fundamental, want 1/%d", n, ratio, n);
        if (n % 2 == 0 && decibels(ratio) > -40)
            fail_msg("square has an even harmonic %d at %.1f dB", n, decibels(ratio));
    }
}

static void narrow_pulse_has_even_harmonics_and_no_dc(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_PULSE);
    patch.pulse_width = 0.25f;
    render_note(&patch, TEST_HZ, SECOND);
    double fundamental = amplitude_at(left, SECOND, TEST_HZ);
    /* A 25 % pulse has every 4th harmonic missing and the 2nd strong. */
    assert_true(decibels(amplitude_at(left, SECOND, 2 * TEST_HZ) / fundamental) > -6);
    assert_true(decibels(amplitude_at(left, SECOND, 4 * TEST_HZ) / fundamental) < -40);
    double mean = 0;
    for (int i = 0; i < SECOND; i++)
        mean += left[i];
    assert_true(fabs(mean / SECOND) < 0.001);
}

static void triangle_has_odd_harmonics_falling_as_one_over_n_squared(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_TRIANGLE);
    render_note(&patch, TEST_HZ, SECOND);
    double fundamental = amplitude_at(left, SECOND, TEST_HZ);
    for (int n = 3; n <= 7; n += 2) {
        double ratio = amplitude_at(left, SECOND, n * TEST_HZ) / fundamental;
        if (fabs(ratio * n * n - 1.0) > 0.1)
            fail_msg("triangle harmonic %d is %.5f of the fundamental, want 1/%d", n, ratio, n * n);
    }
    assert_true(decibels(amplitude_at(left, SECOND, 2 * TEST_HZ) / fundamental) < -50);
}

static void sine_is_pure(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_SINE);
    render_note(&patch, TEST_HZ, SECOND);
    double fundamental = amplitude_at(left, SECOND, TEST_HZ);
    assert_true(fabs(fundamental - 1.0) < 0.01);
    for (int n = 2; n <= 10; n++)
        if (decibels(amplitude_at(left, SECOND, n * TEST_HZ) / fundamental) > -80)
            fail_msg("sine has harmonic %d above -80 dB", n);
}

/* Fraction of the energy that is not at a harmonic of f0: aliasing. */
static double alias_fraction(const float *x, int n, double f0)
{
    double total = 0, harmonic = 0;
    for (int i = 0; i < n; i++) {
        double w = 0.5 - 0.5 * cos(2 * PI * i / n);
        total += x[i] * x[i] * w * w;
    }
    for (int h = 1; h * f0 < RATE / 2 - LEAKAGE_BINS; h++) {
        double a = amplitude_at(x, n, h * f0);
        /* amplitude_at reads a sine of amplitude a; its windowed energy. */
        harmonic += a * a / 2 * (0.375 * n);
    }
    return fmax(0.0, 1.0 - harmonic / total);
}

static void saw_and_pulse_are_band_limited(void **state)
{
    /* 2950 Hz: harmonics 5..7 are near Nyquist and a naive saw folds a lot
       of energy back, 150 Hz beside them (44100 is not a multiple of 2950).
       polyBLEP must do clearly better. */
    const double hz = 2950.0;
    static float naive[SECOND];
    double phase = 0;
    for (int i = 0; i < SECOND; i++) {
        naive[i] = (float)(2 * phase - 1);
        phase += hz / RATE;
        if (phase >= 1)
            phase -= 1;
    }
    double naive_alias = alias_fraction(naive, SECOND, hz);
    for (int wave = SYNTH_WAVE_SAW; wave <= SYNTH_WAVE_PULSE; wave++) {
        synth_patch patch = plain_patch(wave);
        render_note(&patch, hz, SECOND);
        double ours = alias_fraction(left, SECOND, hz);
        if (decibels(sqrt(ours / naive_alias)) > -8)
            fail_msg("wave %d aliases %.1f dB, the naive saw %.1f dB", wave, 10 * log10(ours),
                     10 * log10(naive_alias));
    }
}

static void noise_is_white_zero_mean_and_seeded(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_OFF);
    patch.noise_level = 1.0f;
    render_note(&patch, TEST_HZ, SECOND);
    double mean = 0, lag = 0, power = energy(left, 0, SECOND);
    for (int i = 1; i < SECOND; i++) {
        mean += left[i];
        lag += (double)left[i] * left[i - 1];
    }
    assert_true(fabs(mean / SECOND) < 0.01);
    assert_true(fabs(lag / power) < 0.02);              /* white: neighbours uncorrelated */
    assert_true(fabs(power / SECOND - 1.0 / 3) < 0.02); /* uniform in [-1, 1) */

    static float first[SECOND];
    memcpy(first, left, sizeof first);
    render_note(&patch, TEST_HZ, SECOND);
    assert_memory_equal(first, left, sizeof first);
    synth_voice voice = {0};
    clear_buses(SECOND);
    synth_voice_start(&voice, &patch, 60, 1.0f, 2);
    synth_voice_render(&voice, &(synth_bus){left, right, send_delay, send_reverb, NULL}, SECOND);
    assert_true(memcmp(first, left, sizeof first) != 0);
}

/* ------------------------------------------------------------ filter */

/* Steady-state gain of a tuned filter for a sine at hz. */
static double filter_gain(int mode, double cutoff, double resonance, double hz)
{
    synth_filter filter = {0};
    synth_filter_tune(&filter, mode, (float)cutoff, (float)resonance);
    double peak = 0;
    for (int i = 0; i < SECOND / 2; i++) {
        float y = synth_filter_process(&filter, (float)sin(2 * PI * hz * i / RATE));
        if (i > SECOND / 4)
            peak = fmax(peak, fabs(y));
    }
    return peak;
}

static void lowpass_passes_below_and_cuts_above_cutoff(void **state)
{
    assert_true(fabs(decibels(filter_gain(SYNTH_FILTER_LOWPASS, 1000, 0, 100))) < 0.5);
    /* 12 dB an octave: two octaves up is at least 20 dB down. */
    assert_true(decibels(filter_gain(SYNTH_FILTER_LOWPASS, 1000, 0, 4000)) < -20);
    assert_true(decibels(filter_gain(SYNTH_FILTER_LOWPASS, 1000, 0, 8000)) < -32);
}

static void highpass_cuts_below_cutoff(void **state)
{
    assert_true(fabs(decibels(filter_gain(SYNTH_FILTER_HIGHPASS, 1000, 0, 10000))) < 0.5);
    assert_true(decibels(filter_gain(SYNTH_FILTER_HIGHPASS, 1000, 0, 250)) < -20);
}

static void bandpass_passes_only_near_cutoff(void **state)
{
    double centre = filter_gain(SYNTH_FILTER_BANDPASS, 1000, 0.5, 1000);
    assert_true(decibels(filter_gain(SYNTH_FILTER_BANDPASS, 1000, 0.5, 125) / centre) < -15);
    assert_true(decibels(filter_gain(SYNTH_FILTER_BANDPASS, 1000, 0.5, 8000) / centre) < -15);
}

static void resonance_boosts_near_cutoff(void **state)
{
    double flat = filter_gain(SYNTH_FILTER_LOWPASS, 1000, 0, 1000);
    double ringing = filter_gain(SYNTH_FILTER_LOWPASS, 1000, 0.9, 1000);
    assert_true(decibels(ringing / flat) > 12);
    assert_true(ringing > 2);
    /* ...but only near it: far below, both pass the same. */
    assert_true(fabs(decibels(filter_gain(SYNTH_FILTER_LOWPASS, 1000, 0.9, 100) / 1.0)) < 1.5);
}

static void filter_is_stable_everywhere(void **state)
{
    synth_filter filter = {0};
    uint32_t noise = 1;
    for (int step = 0; step < 2000; step++) {
        float cutoff = 10.0f * powf(2.0f, (float)(step % 97) * 0.12f); /* 10 Hz .. beyond Nyquist */
        float resonance = (float)(step % 11) / 10.0f;
        synth_filter_tune(&filter, SYNTH_FILTER_LOWPASS + step % 3, cutoff, resonance);
        for (int i = 0; i < 64; i++) {
            noise = noise * 1664525u + 1013904223u;
            float y = synth_filter_process(&filter, (float)(noise >> 8) / 8388608.0f - 1.0f);
            assert_true(isfinite(y) && fabsf(y) < 100.0f);
        }
    }
}

static void filter_envelope_opens_and_closes_the_filter(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_SAW);
    patch.filter = SYNTH_FILTER_LOWPASS;
    patch.cutoff_hz = 200;
    patch.mod_octaves = 5;
    patch.mod = (synth_adsr){0.0f, 0.3f, 0.0f, 0.3f};
    render_note(&patch, 110, SECOND);
    /* Brightness: energy of the first difference against the energy. */
    const int window = RATE / 20;
    double early = energy(left, 0, window), late = energy(left, SECOND - window, SECOND);
    double early_bright = 0, late_bright = 0;
    for (int i = 1; i < window; i++) {
        early_bright += pow(left[i] - left[i - 1], 2);
        late_bright += pow(left[SECOND - window + i] - left[SECOND - window + i - 1], 2);
    }
    assert_true(early_bright / early > 4 * (late_bright / late));
}

/* ------------------------------------------------------------ envelopes */

/* Peaks of a 2205 Hz sine (20 frames a cycle) trace the envelope. */
#define ENVELOPE_HZ 2205.0
#define ENVELOPE_WINDOW 20

static double envelope_at(double seconds)
{
    return peak_in(left, (int)(seconds * RATE), ENVELOPE_WINDOW);
}

static void attack_reaches_peak_at_its_time_and_sustain_holds(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_SINE);
    patch.amp = (synth_adsr){0.2f, 0.3f, 0.5f, 0.5f};
    render_note(&patch, ENVELOPE_HZ, SECOND);
    assert_true(fabs(envelope_at(0.1) - 0.5) < 0.03); /* linear: half way at half the time */
    assert_true(envelope_at(0.2 - 0.002) > 0.97);
    assert_true(envelope_at(0.2 - 0.01) < envelope_at(0.2)); /* still rising until then */
    /* Decay: -60 dB of the way to sustain in 0.3 s, then holds. */
    assert_true(fabs(envelope_at(0.2 + 0.3) - 0.5) < 0.005);
    assert_true(envelope_at(0.35) > 0.5 + 0.01);
    assert_true(fabs(envelope_at(0.9) - 0.5) < 0.002);
}

static void release_falls_60_db_in_its_time_and_the_voice_ends(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_SINE);
    patch.amp = (synth_adsr){0.0f, 0.1f, 1.0f, 0.4f};
    static synth_voice voice;
    memset(&voice, 0, sizeof voice);
    clear_buses(SECOND);
    synth_bus bus = {left, right, send_delay, send_reverb, NULL};
    synth_voice_start(&voice, &patch, (float)note_of_hz(ENVELOPE_HZ), 1.0f, 1);
    synth_voice_render(&voice, &bus, RATE / 10);
    synth_voice_release(&voice);
    synth_bus released = {left + RATE / 10, right + RATE / 10, send_delay + RATE / 10,
                          send_reverb + RATE / 10, NULL};
    synth_voice_render(&voice, &released, SECOND - RATE / 10);
    double start = envelope_at(0.1 - 0.001);
    assert_true(fabs(decibels(envelope_at(0.1 + 0.2) / start) + 30) < 1.5); /* exponential: -30 dB half way */
    assert_true(envelope_at(0.1 + 0.4 - 0.01) > 0);
    assert_true(envelope_at(0.1 + 0.4 + 0.001) == 0);
    assert_false(voice.active);
}

static void retrigger_attacks_from_the_current_level(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_SINE);
    patch.amp = (synth_adsr){0.05f, 0.1f, 0.6f, 0.3f};
    static synth_voice voice;
    memset(&voice, 0, sizeof voice);
    clear_buses(SECOND);
    synth_bus bus = {left, right, send_delay, send_reverb, NULL};
    float note = (float)note_of_hz(ENVELOPE_HZ);
    synth_voice_start(&voice, &patch, note, 1.0f, 1);
    synth_voice_render(&voice, &bus, RATE / 2);
    synth_voice_start(&voice, &patch, note, 1.0f, 1);
    synth_bus after = {left + RATE / 2, right + RATE / 2, send_delay + RATE / 2, send_reverb + RATE / 2,
                       NULL};
    synth_voice_render(&voice, &after, RATE / 2);
    /* No drop to zero at the retrigger: the level goes on from 0.6 up. */
    assert_true(envelope_at(0.5 - 0.001) > 0.55);
    assert_true(envelope_at(0.5) > 0.55);
    assert_true(envelope_at(0.5 + 0.02) > 0.7);
}

/* ------------------------------------------------------------ modulation */

static void pitch_envelope_drops_like_a_kick(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_SINE);
    patch.pitch_semitones = 24;
    patch.pitch_decay = 0.1f;
    render_note(&patch, 100, SECOND / 2);
    /* Two octaves up at the start, half of that 10 ms later: the first
       20 ms average well above 1.8 times the note. */
    double start = frequency_between(left, 0, RATE / 50);
    double settled = frequency_between(left, RATE / 5, RATE / 2);
    assert_true(start > 1.8 * settled);
    assert_true(fabs(settled - 100) < 0.5);
}

static void vibrato_swings_the_pitch_by_its_depth(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_SINE);
    patch.lfo_hz = 2;
    patch.lfo_cents = 100;
    render_note(&patch, 1000, SECOND);
    /* Quarter LFO periods at the top and bottom of the swing. */
    double high = frequency_between(left, RATE / 8 - RATE / 40, RATE / 8 + RATE / 40);
    double low = frequency_between(left, 3 * RATE / 8 - RATE / 40, 3 * RATE / 8 + RATE / 40);
    double cents = 1200 * log2(high / low);
    assert_true(cents > 170 && cents < 205); /* +-100 cents, a little less averaged over the window */
}

static void slide_moves_by_its_rate(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_SINE);
    patch.slide = -12;
    render_note(&patch, 880, SECOND + RATE / 10);
    double after_one_second = frequency_between(left, SECOND - RATE / 20, SECOND + RATE / 20);
    assert_true(fabs(after_one_second / 440 - 1) < 0.02);
}

static void crusher_and_decimator_coarsen_the_wave(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_SINE);
    patch.crush_bits = 3;
    patch.decimate = 5;
    render_note(&patch, 100, SECOND / 4);
    /* 3 bits: values are multiples of 1/4 within [-1, 1]. */
    for (int i = 0; i < SECOND / 4; i++) {
        float scaled = left[i] * 4;
        assert_true(fabsf(scaled - roundf(scaled)) < 1e-4f);
    }
    /* Each value is held for 5 frames. */
    for (int i = 0; i + 5 <= SECOND / 4; i += 5)
        for (int j = 1; j < 5; j++)
            assert_true(left[i + j] == left[i]);
}

static void pan_is_constant_power(void **state)
{
    synth_patch patch = plain_patch(SYNTH_WAVE_SINE);
    for (float pan = -1.0f; pan <= 1.0f; pan += 0.25f) {
        patch.pan = pan;
        render_note(&patch, TEST_HZ, SECOND / 10);
        double power = energy(left, 0, SECOND / 10) + energy(right, 0, SECOND / 10);
        assert_true(fabs(power / (SECOND / 10) - 0.5) < 0.01);
        if (pan > 0)
            assert_true(energy(right, 0, SECOND / 10) > energy(left, 0, SECOND / 10));
    }
}

static void duck_curve_pulls_ducking_voices_down(void **state)
{
    static float curve[SECOND / 10];
    for (int i = 0; i < SECOND / 10; i++)
        curve[i] = i < SECOND / 20 ? 1.0f : 0.0f;
    synth_patch patch = plain_patch(SYNTH_WAVE_SINE);
    for (int ducking = 0; ducking <= 1; ducking++) {
        patch.duck = ducking ? 0.75f : 0.0f;
        static synth_voice voice;
        memset(&voice, 0, sizeof voice);
        clear_buses(SECOND / 10);
        synth_voice_start(&voice, &patch, (float)note_of_hz(ENVELOPE_HZ), 1.0f, 1);
        synth_voice_render(&voice, &(synth_bus){left, right, send_delay, send_reverb, curve}, SECOND / 10);
        /* While the curve is up, a voice with duck 0.75 plays at a quarter. */
        assert_true(fabs(peak_in(left, SECOND / 40, ENVELOPE_WINDOW) - (ducking ? 0.25 : 1.0)) < 0.01);
        assert_true(fabs(peak_in(left, SECOND / 20 + SECOND / 40, ENVELOPE_WINDOW) - 1.0) < 0.01);
    }
}

/* ------------------------------------------------------------ effects */

static void delay_echoes_at_its_time_ping_pong(void **state)
{
    static synth_delay delay;
    const int frames = 1000;
    synth_delay_setup(&delay, frames, 0.5f, 0.0f);
    clear_buses(SECOND);
    send_delay[0] = 1.0f;
    synth_delay_process(&delay, send_delay, left, right, SECOND);
    /* First echo on the left, the second on the right, and so on. */
    assert_true(left[frames] == 1.0f);
    assert_true(right[2 * frames] == 0.5f);
    assert_true(left[3 * frames] == 0.25f);
    assert_true(right[4 * frames] == 0.125f);
    double elsewhere = energy(left, 0, SECOND) + energy(right, 0, SECOND) - 1.0 - 0.25 - 0.0625 - 0.015625;
    for (int echo = 5; echo * frames < SECOND; echo++)
        elsewhere -= pow(0.5, 2 * (echo - 1));
    assert_true(fabs(elsewhere) < 1e-6);

    /* Damping darkens each round trip: the echoes smear. */
    synth_delay_setup(&delay, frames, 0.5f, 0.6f);
    clear_buses(SECOND);
    send_delay[0] = 1.0f;
    synth_delay_process(&delay, send_delay, left, right, SECOND);
    assert_true(left[frames] == 1.0f);
    assert_true(left[3 * frames] < 0.25f && left[3 * frames + 1] > 0.0f);
}

static void reverb_tail_decays_at_its_time_and_is_stereo(void **state)
{
    static synth_reverb reverb;
    const float seconds = 1.5f;
    synth_reverb_setup(&reverb, seconds, 0.2f);
    clear_buses(3 * SECOND);
    send_reverb[0] = 1.0f;
    synth_reverb_process(&reverb, send_reverb, left, right, 3 * SECOND);
    const int window = RATE / 10;
    double previous = INFINITY;
    for (int at = RATE / 10; at + window < 2 * SECOND; at += window) {
        double e = energy(left, at, at + window) + energy(right, at, at + window);
        assert_true(e < previous);
        previous = e;
    }
    /* 60 dB in 1.5 s: about 20 dB from 0.2 s to 0.7 s (damping takes a bit more). */
    double early = energy(left, RATE / 5, RATE / 5 + window) + energy(right, RATE / 5, RATE / 5 + window);
    double later = energy(left, 7 * RATE / 10, 7 * RATE / 10 + window) +
                   energy(right, 7 * RATE / 10, 7 * RATE / 10 + window);
    double drop = 10 * log10(early / later);
    assert_true(drop > 16 && drop < 30);
    /* Left and right carry different tails. */
    double cross = 0;
    for (int i = RATE / 10; i < SECOND; i++)
        cross += (double)left[i] * right[i];
    double correlation = cross / sqrt(energy(left, RATE / 10, SECOND) * energy(right, RATE / 10, SECOND));
    assert_true(fabs(correlation) < 0.3);
    for (int i = 0; i < 3 * SECOND; i++)
        assert_true(isfinite(left[i]) && isfinite(right[i]));
}

static void reverb_clear_silences_the_tail(void **state)
{
    static synth_reverb reverb;
    synth_reverb_setup(&reverb, 3.0f, 0.3f);
    clear_buses(SECOND);
    send_reverb[0] = 1.0f;
    synth_reverb_process(&reverb, send_reverb, left, right, SECOND / 2);
    synth_reverb_clear(&reverb);
    clear_buses(SECOND);
    synth_reverb_process(&reverb, send_reverb, left, right, SECOND / 2);
    assert_true(energy(left, 0, SECOND / 2) == 0 && energy(right, 0, SECOND / 2) == 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(exp2_and_sine_match_libm),
        cmocka_unit_test(notes_are_in_tune),
        cmocka_unit_test(soft_clip_is_bounded_odd_monotonic_and_transparent_when_quiet),
        cmocka_unit_test(saw_harmonics_fall_as_one_over_n),
        cmocka_unit_test(square_has_odd_harmonics_only),
        cmocka_unit_test(narrow_pulse_has_even_harmonics_and_no_dc),
        cmocka_unit_test(triangle_has_odd_harmonics_falling_as_one_over_n_squared),
        cmocka_unit_test(sine_is_pure),
        cmocka_unit_test(saw_and_pulse_are_band_limited),
        cmocka_unit_test(noise_is_white_zero_mean_and_seeded),
        cmocka_unit_test(lowpass_passes_below_and_cuts_above_cutoff),
        cmocka_unit_test(highpass_cuts_below_cutoff),
        cmocka_unit_test(bandpass_passes_only_near_cutoff),
        cmocka_unit_test(resonance_boosts_near_cutoff),
        cmocka_unit_test(filter_is_stable_everywhere),
        cmocka_unit_test(filter_envelope_opens_and_closes_the_filter),
        cmocka_unit_test(attack_reaches_peak_at_its_time_and_sustain_holds),
        cmocka_unit_test(release_falls_60_db_in_its_time_and_the_voice_ends),
        cmocka_unit_test(retrigger_attacks_from_the_current_level),
        cmocka_unit_test(pitch_envelope_drops_like_a_kick),
        cmocka_unit_test(vibrato_swings_the_pitch_by_its_depth),
        cmocka_unit_test(slide_moves_by_its_rate),
        cmocka_unit_test(crusher_and_decimator_coarsen_the_wave),
        cmocka_unit_test(pan_is_constant_power),
        cmocka_unit_test(duck_curve_pulls_ducking_voices_down),
        cmocka_unit_test(delay_echoes_at_its_time_ping_pong),
        cmocka_unit_test(reverb_tail_decays_at_its_time_and_is_stereo),
        cmocka_unit_test(reverb_clear_silences_the_tail),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
