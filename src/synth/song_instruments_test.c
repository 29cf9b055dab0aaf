/* Every instrument of the film's song sounds the way its score says.
 *
 * The score (assets/music/missing_mesh.song) is the intent: this test reads
 * its instrument blocks itself (name, "from", one parameter a line) without
 * song2c, takes the compiled instrument of the same place from
 * song_missing_mesh (what song2c wrote and the intro plays), decodes it as
 * the player does and plays one note of it alone on a voice. A bug in the
 * converter, the decoder or the synth shows as a note whose envelope,
 * pitch or level is not the score's. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "synth/song.h"
#include "synth/synth.h"

#define SCORE "assets/music/missing_mesh.song"
#define RATE SYNTH_SAMPLE_RATE
#define MAX_SECONDS 12
#define MAX_FRAMES (MAX_SECONDS * RATE)
/* The envelope probe: a sine of exactly 48 frames a period (918.75 Hz), so
 * every period has a sample on its crest and a window's peak is the level. */
#define PROBE_PERIOD 48
#define PROBE_NOTE (69 + 12 * log2((double)RATE / PROBE_PERIOD / 440))
#define PLAIN_NOTE 57           /* A-3 for instruments without a note of their own */
#define LEVEL_WINDOW PROBE_PERIOD
#define DB_TOLERANCE 4.0        /* times are stored in 4.4 % steps, and windows are coarse */
#define LEVEL_TOLERANCE 0.004   /* levels are stored in 1/255 */
#define PAN_TOLERANCE 0.012     /* pans in 1/127 */
#define CENTS_TOLERANCE 25.0

/* ------------------------------------------------------------ the score, as written */

typedef struct score_instrument {
    char name[64];
    double value[SONG_PARAM_COUNT];
    int note; /* the instrument's "note", or -1 */
    int line;
} score_instrument;

static score_instrument score[SONG_MAX_INSTRUMENTS];
static int score_count;

#define PARAM_NAME(id, name, kind, value) name,
#define PARAM_KIND(id, name, kind, value) kind,
#define PARAM_DEFAULT(id, name, kind, value) value,
static const char *const param_names[] = {SONG_PARAMS(PARAM_NAME)};
static const int param_kinds[] = {SONG_PARAMS(PARAM_KIND)};
static const double param_defaults[] = {SONG_PARAMS(PARAM_DEFAULT)};
static const char *const wave_names[] = {SONG_WAVE_NAMES};
static const char *const filter_names[] = {SONG_FILTER_NAMES};

/* "C-4", "C#4", "Db4" to a MIDI note (A-4 = 69), or -1. */
static int note_from_name(const char *text)
{
    static const int semitones[] = {9, 11, 0, 2, 4, 5, 7}; /* A B C D E F G */
    if (text[0] < 'A' || text[0] > 'G' || !text[1] || !isdigit((unsigned char)text[2]) || text[3])
        return -1;
    int accidental = text[1] == '#' ? 1 : text[1] == 'b' ? -1 : 0;
    return 12 * (text[2] - '0' + 1) + semitones[text[0] - 'A'] + accidental;
}

static double parse_value(int param, const char *text)
{
    const char *const *names = param_kinds[param] == SONG_KIND_WAVE     ? wave_names
                               : param_kinds[param] == SONG_KIND_FILTER ? filter_names
                                                                        : 0;
    int count = param_kinds[param] == SONG_KIND_WAVE ? SYNTH_WAVE_COUNT : SYNTH_FILTER_COUNT;
    if (names) {
        for (int i = 0; i < count; i++)
            if (!strcmp(names[i], text))
                return i;
        fail_msg("%s: '%s' is not a %s", SCORE, text, param_names[param]);
    }
    return atof(text);
}

static int load_score(void **state)
{
    FILE *f = fopen(SCORE, "r");
    if (!f)
        return -1;
    char line[512];
    score_instrument *current = 0;
    for (int number = 1; fgets(line, sizeof line, f); number++) {
        char words[4][64] = {{0}};
        int n = 0;
        for (char *word = strtok(line, " \t\r\n"); word && n < 4 && word[0] != '#'; word = strtok(0, " \t\r\n"))
            snprintf(words[n++], sizeof words[0], "%s", word);
        if (!n)
            continue;
        if (!strcmp(words[0], "instrument")) {
            current = &score[score_count++];
            snprintf(current->name, sizeof current->name, "%s", words[1]);
            current->line = number;
            current->note = -1;
            memcpy(current->value, param_defaults, sizeof current->value);
            if (n == 4 && !strcmp(words[2], "from"))
                for (int other = 0; other < score_count - 1; other++)
                    if (!strcmp(score[other].name, words[3])) {
                        memcpy(current->value, score[other].value, sizeof current->value);
                        current->note = score[other].note;
                    }
        } else if (!strcmp(words[0], "end")) {
            current = 0;
        } else if (current && !strcmp(words[0], "note")) {
            current->note = note_from_name(words[1]);
        } else if (current) {
            for (int p = 0; p < SONG_PARAM_COUNT; p++)
                if (!strcmp(param_names[p], words[0]))
                    current->value[p] = parse_value(p, words[1]);
        }
    }
    fclose(f);
    return score_count ? 0 : -1;
}

/* ------------------------------------------------------------ playing one note */

static float left[MAX_FRAMES], right[MAX_FRAMES], sends[MAX_FRAMES];

/* Plays the note from frame 0, releases it at release_frame, and returns
 * the frames rendered (both channels in left and right). */
static int play(const synth_patch *patch, double note, int frames, int release_frame)
{
    memset(left, 0, sizeof left);
    memset(right, 0, sizeof right);
    static synth_voice voice;
    memset(&voice, 0, sizeof voice);
    synth_voice_start(&voice, patch, (float)note, 1.0f, 1);
    for (int done = 0; done < frames;) {
        int chunk = frames - done;
        if (done < release_frame && done + chunk > release_frame)
            chunk = release_frame - done;
        if (done == release_frame)
            synth_voice_release(&voice);
        memset(sends, 0, sizeof(float) * (size_t)chunk);
        synth_bus bus = {left + done, right + done, sends, sends, 0};
        synth_voice_render(&voice, &bus, chunk);
        done += chunk;
    }
    return frames;
}

static int frames_of(double seconds)
{
    int frames = (int)(seconds * RATE);
    return frames < MAX_FRAMES ? frames : MAX_FRAMES;
}

/* The envelope at a time: the peak of the probe's sine around it. */
static double level_at(double seconds)
{
    int centre = frames_of(seconds), peak_from = centre - LEVEL_WINDOW / 2;
    double peak = 0;
    for (int i = peak_from < 0 ? 0 : peak_from; i < peak_from + LEVEL_WINDOW && i < MAX_FRAMES; i++)
        peak = fmax(peak, fabs(left[i]) + fabs(right[i]));
    return peak;
}

static double to_db(double ratio)
{
    return 20 * log10(fmax(ratio, 1e-9));
}

static void compiled_patch(int i, synth_patch *patch)
{
    song_decode_patch(song_missing_mesh.instruments[i], patch);
}

static void the_song_has_the_scores_instruments(void **state)
{
    if (song_missing_mesh.instrument_count != score_count)
        fail_msg("the score defines %d instruments but the song plays %d", score_count,
                 song_missing_mesh.instrument_count);
}

/* The amplitude envelope alone: the compiled patch with its sound replaced
 * by a plain sine and everything that colours the level (filter, drive,
 * pitch, LFOs, crushing) off, so what is measured is attack, decay,
 * sustain and release. */
static void every_instrument_has_its_scores_envelope(void **state)
{
    for (int i = 0; i < score_count && i < song_missing_mesh.instrument_count; i++) {
        const score_instrument *intent = &score[i];
        synth_patch patch;
        compiled_patch(i, &patch);
        synth_adsr amp = patch.amp;
        patch = (synth_patch){.wave = {SYNTH_WAVE_SINE, SYNTH_WAVE_OFF}, .level = {1, 0}, .amp = amp, .volume = 1};
        double attack = intent->value[SONG_PARAM_ATTACK], decay = intent->value[SONG_PARAM_DECAY],
               sustain = intent->value[SONG_PARAM_SUSTAIN], release = intent->value[SONG_PARAM_RELEASE];
        double off = attack + 2 * decay;
        play(&patch, PROBE_NOTE, frames_of(off + release + 0.05), frames_of(off));
        double peak = 0;
        for (double t = 0; t < off; t += 0.001)
            peak = fmax(peak, level_at(t));
        double half_rise = 0;
        while (half_rise < attack + 0.01 && level_at(half_rise) < 0.5 * peak)
            half_rise += 0.0005;
        if (fabs(half_rise - attack / 2) > 0.1 * attack / 2 + 0.003)
            fail_msg("instrument '%s' (score line %d) rises in %.3f s, not its attack of %.3f s", intent->name,
                     intent->line, 2 * half_rise, attack);
        if (sustain < 0.98) {
            /* Decay is the time to fall 60 dB of the way to the sustain: half
             * of it is 30 dB. */
            double level = level_at(attack + decay / 2) / peak;
            double db = to_db((level - sustain) / (1 - sustain));
            if (fabs(db + 30) > DB_TOLERANCE)
                fail_msg("instrument '%s' (score line %d) decays %.1f dB of the way to its sustain in half its "
                         "decay of %.3f s, not 30 dB: its notes fall %s than written",
                         intent->name, intent->line, -db, decay, db > -30 ? "slower" : "faster");
        }
        double held = level_at(off - 0.002) / peak;
        if (fabs(held - sustain) > 0.02)
            fail_msg("instrument '%s' (score line %d) holds its notes at %.3f of full level, not its sustain %.3f",
                     intent->name, intent->line, held, sustain);
        if (sustain >= 0.1) {
            double db = to_db(level_at(off + release / 2) / (held * peak));
            if (fabs(db + 30) > DB_TOLERANCE)
                fail_msg("instrument '%s' (score line %d) fades %.1f dB in half its release of %.3f s, not 30 dB: "
                         "its notes ring %s than written",
                         intent->name, intent->line, -db, release, db > -30 ? "longer" : "shorter");
        }
    }
}

static bool is_pitched(const score_instrument *intent)
{
    double tone = 0;
    if (intent->value[SONG_PARAM_OSC1] != SYNTH_WAVE_OFF)
        tone += intent->value[SONG_PARAM_OSC1_LEVEL];
    if (intent->value[SONG_PARAM_OSC2] != SYNTH_WAVE_OFF)
        tone += intent->value[SONG_PARAM_OSC2_LEVEL];
    return tone > 0 && intent->value[SONG_PARAM_NOISE] < 0.5 * tone;
}

/* Equal temperament from A-4 = 440 Hz, computed here rather than with the
 * synth's own function so that a wrong tuning shows. */
static double note_hz(double note)
{
    return 440 * pow(2, (note - 69) / 12);
}

/* The note a listener hears: the lowest oscillator's, the score's
 * oscillator 2 offset included. */
static double heard_note(const score_instrument *intent, int note)
{
    double offset = intent->value[SONG_PARAM_OSC2_SEMITONES] + intent->value[SONG_PARAM_OSC2_CENTS] / 100;
    bool osc1 = intent->value[SONG_PARAM_OSC1] != SYNTH_WAVE_OFF && intent->value[SONG_PARAM_OSC1_LEVEL] > 0;
    bool osc2 = intent->value[SONG_PARAM_OSC2] != SYNTH_WAVE_OFF && intent->value[SONG_PARAM_OSC2_LEVEL] > 0;
    if (osc2 && (!osc1 || offset < 0))
        return note + offset;
    return note;
}

/* The fundamental in [start, start + length): the first strong peak of the
 * normalised autocorrelation, searched from below half the expected
 * period (an octave too high shows) to well above it. */
static double measure_hz(int start, int length, double expected_hz)
{
    const float *x = left + start;
    double period = RATE / expected_hz;
    int lo = (int)(0.45 * period), hi = (int)(1.6 * period);
    if (hi >= length / 2)
        fail_msg("a window of %d frames is too short to hear %.1f Hz", length, expected_hz);
    static double r[MAX_FRAMES / 8];
    assert_true(hi < (int)(sizeof r / sizeof r[0]));
    double best = 0;
    for (int lag = lo; lag <= hi + 1; lag++) {
        double xy = 0, xx = 0, yy = 0;
        for (int i = 0; i + lag < length; i++)
            xy += x[i] * x[i + lag], xx += x[i] * x[i], yy += x[i + lag] * x[i + lag];
        r[lag] = xx > 0 && yy > 0 ? xy / sqrt(xx * yy) : 0;
        if (lag <= hi)
            best = fmax(best, r[lag]);
    }
    for (int lag = lo + 1; lag <= hi; lag++)
        if (r[lag] >= 0.9 * best && r[lag] >= r[lag - 1] && r[lag] >= r[lag + 1]) {
            double a = r[lag - 1], b = r[lag], c = r[lag + 1], denominator = a - 2 * b + c;
            double shift = denominator != 0 ? 0.5 * (a - c) / denominator : 0;
            return RATE / (lag + shift);
        }
    return 0;
}

static void every_pitched_instrument_plays_its_scores_pitch(void **state)
{
    for (int i = 0; i < score_count && i < song_missing_mesh.instrument_count; i++) {
        const score_instrument *intent = &score[i];
        if (!is_pitched(intent))
            continue;
        synth_patch patch;
        compiled_patch(i, &patch);
        int note = intent->note >= 0 ? intent->note : PLAIN_NOTE;
        /* After the attack and the pitch envelope (drums) have settled, and
         * while the note sounds (a note without sustain is 48 dB down at
         * 0.8 of its decay; the voice is exact float, so that is plenty). */
        double attack = intent->value[SONG_PARAM_ATTACK], decay = intent->value[SONG_PARAM_DECAY];
        double settle = attack + 0.02;
        if (intent->value[SONG_PARAM_PITCH_ENV])
            settle += 1.5 * intent->value[SONG_PARAM_PITCH_DECAY]; /* then 90 dB down */
        double audible = intent->value[SONG_PARAM_SUSTAIN] >= 0.1 ? MAX_SECONDS : attack + decay * 0.8;
        double slide = intent->value[SONG_PARAM_SLIDE];
        int length = frames_of(fmin(4096.0 / RATE, audible - settle));
        play(&patch, note, frames_of(settle + 0.5) + 4096, MAX_FRAMES);
        for (int k = 0; k < 2 && settle + k * 0.3 + (double)length / RATE <= audible; k++) {
            double start = settle + k * 0.3, centre = start + 0.5 * length / RATE;
            double expected = heard_note(intent, note) + slide * centre;
            double expected_hz = note_hz(expected);
            double hz = measure_hz(frames_of(start), length, expected_hz);
            /* A sliding note moves within the window: half of that is slack. */
            double slack = CENTS_TOLERANCE + intent->value[SONG_PARAM_VIBRATO] + fabs(slide) * 50 * length / RATE;
            double cents = hz > 0 ? 1200 * log2(hz / expected_hz) : 9999;
            if (fabs(cents) > slack)
                fail_msg("instrument '%s' (score line %d) sounds at %.1f Hz %.2f s into its note, %+.0f cents "
                         "from the %.1f Hz its score gives",
                         intent->name, intent->line, hz, centre, cents, expected_hz);
        }
    }
}

static double rms(const float *x, int frames)
{
    double sum = 0;
    for (int i = 0; i < frames; i++)
        sum += (double)x[i] * x[i];
    return sqrt(sum / frames);
}

/* Its level: the same note with the volume at full is louder by exactly
 * the score's volume, and left against right is the score's pan. */
static void every_instrument_has_its_scores_level_and_place(void **state)
{
    for (int i = 0; i < score_count && i < song_missing_mesh.instrument_count; i++) {
        const score_instrument *intent = &score[i];
        synth_patch patch, full;
        compiled_patch(i, &patch);
        full = patch;
        full.volume = 1;
        full.pan = 0;
        int note = intent->note >= 0 ? intent->note : PLAIN_NOTE;
        int frames = frames_of(intent->value[SONG_PARAM_ATTACK] + 0.25);
        play(&patch, note, frames, MAX_FRAMES);
        double l = rms(left, frames), r = rms(right, frames);
        play(&full, note, frames, MAX_FRAMES);
        double centre = hypot(rms(left, frames), rms(right, frames));
        assert_true(centre > 0);
        double volume = hypot(l, r) / centre, volume_wanted = intent->value[SONG_PARAM_VOLUME];
        if (fabs(volume - volume_wanted) > LEVEL_TOLERANCE)
            fail_msg("instrument '%s' (score line %d) plays at volume %.3f, not its score's %.3f: it sits %s in "
                     "the mix",
                     intent->name, intent->line, volume, volume_wanted, volume > volume_wanted ? "too loud" : "too soft");
        double pan = atan2(r, l) / (SYNTH_PI / 4) - 1, pan_wanted = intent->value[SONG_PARAM_PAN];
        if (fabs(pan - pan_wanted) > PAN_TOLERANCE)
            fail_msg("instrument '%s' (score line %d) sits at pan %+.3f, not its score's %+.3f (%s)", intent->name,
                     intent->line, pan, pan_wanted, pan < pan_wanted ? "too far left" : "too far right");
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_song_has_the_scores_instruments),
        cmocka_unit_test(every_instrument_has_its_scores_envelope),
        cmocka_unit_test(every_pitched_instrument_plays_its_scores_pitch),
        cmocka_unit_test(every_instrument_has_its_scores_level_and_place),
    };
    return cmocka_run_group_tests(tests, load_score, 0);
}
