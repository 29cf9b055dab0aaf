/* Song text reader and song_data.h writer: see song2c.h for the manual and
   assets/music/README.md for the format. */
#include "song2c.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "tool_text.h"

#define SONG2C_LINE_MAX 8192
#define SONG2C_TOKENS_MAX 1400
#define SONG2C_COMMENT '#'
#define SONG2C_BAR_LINE "|"
#define SONG2C_CONTINUE "-"
#define SONG2C_NOTHING "."
#define SONG2C_OWN_NOTE 'x'
#define SONG2C_EXTENSION ".song"
#define SONG2C_MIN_TEMPO 20
#define SONG2C_MAX_TEMPO 400
#define SONG2C_BEATS_PER_BAR 4
#define SONG2C_SECONDS_PER_MINUTE 60
#define SONG2C_MAX_PATTERN_BARS 64
#define SONG2C_MAX_FEEDBACK 0.95
#define SONG2C_MIN_REVERB_SECONDS 0.1
#define SONG2C_MAX_REVERB_SECONDS 30.0
#define SONG2C_MIN_SIDECHAIN_SECONDS 0.01
#define SONG2C_MAX_SIDECHAIN_SECONDS 2.0
#define SONG2C_MAX_BITS 16
#define SONG2C_MIN_HOLD 1
#define SONG2C_MAX_HOLD 64
/* How far outside a kind's range a value may be and still be taken for
   its end, to forgive decimals like 25900 for 25899.7. */
#define SONG2C_RANGE_SLACK 0.005
#define SONG2C_BYTES_PER_LINE 24

/* Defaults when the song does not say. */
#define SONG2C_DEFAULT_DELAY_TICKS 18 /* 3/16 of a bar */
#define SONG2C_DEFAULT_FEEDBACK 0.4
#define SONG2C_DEFAULT_DAMPING 0.3
#define SONG2C_DEFAULT_REVERB_SECONDS 2.5
#define SONG2C_DEFAULT_REVERB_DAMPING 0.4
#define SONG2C_DEFAULT_MASTER 1.0
#define SONG2C_DEFAULT_SIDECHAIN_SECONDS 0.3

static const char *const song2c_wave_names[] = {SONG_WAVE_NAMES};
static const char *const song2c_filter_names[] = {SONG_FILTER_NAMES};
#define SONG2C_WAVE_COUNT (int)(sizeof song2c_wave_names / sizeof *song2c_wave_names)
#define SONG2C_FILTER_COUNT (int)(sizeof song2c_filter_names / sizeof *song2c_filter_names)

typedef struct song2c_param_info {
    const char *name;
    int kind;
    double fallback;
} song2c_param_info;

#define SONG2C_PARAM_INFO(id, name, kind, fallback) {name, kind, fallback},
static const song2c_param_info song2c_params[SONG_PARAM_COUNT] = {SONG_PARAMS(SONG2C_PARAM_INFO)};
#undef SONG2C_PARAM_INFO

/* The unit a kind's values are written in, for messages. */
static const char *const song2c_kind_units[SONG_KIND_COUNT] = {
    [SONG_KIND_LEVEL] = "",
    [SONG_KIND_PAN] = "",
    [SONG_KIND_TIME] = " s",
    [SONG_KIND_CUTOFF] = " Hz",
    [SONG_KIND_RATE] = " Hz",
    [SONG_KIND_SEMITONES] = " semitones",
    [SONG_KIND_CENTS] = " cents",
    [SONG_KIND_DEPTH_CENTS] = " cents",
    [SONG_KIND_OCTAVES] = " octaves",
    [SONG_KIND_SLIDE] = " semitones/s",
    [SONG_KIND_GAIN] = "",
    [SONG_KIND_BITS] = " bits",
    [SONG_KIND_HOLD] = " frames",
};

/* ------------------------------------------------------------ reading lines */

typedef struct song2c_reader {
    tool_lines lines;
    const char *path;
    char *error;
    char buffer[SONG2C_LINE_MAX];
    char *tokens[SONG2C_TOKENS_MAX];
    int count; /* tokens on the line last read */
} song2c_reader;

#define song2c_fail_at(reader, line, ...) \
    tool_fail_at((reader)->error, SONG2C_ERROR_MAX, (reader)->path, line, __VA_ARGS__)
#define song2c_fail(reader, ...) song2c_fail_at(reader, (reader)->lines.line, __VA_ARGS__)

/* Reads the next line that has tokens (comments and blank lines skipped).
   False at the end of the text, or with the error set when a line is too
   long or has too many tokens (then *failed is true). */
static bool song2c_next_line(song2c_reader *reader, bool *failed)
{
    *failed = false;
    const char *start;
    size_t length;
    while (tool_next_line(&reader->lines, &start, &length)) {
        if (length >= SONG2C_LINE_MAX) {
            *failed = true;
            return song2c_fail(reader, "line longer than %d characters", SONG2C_LINE_MAX - 1);
        }
        memcpy(reader->buffer, start, length);
        reader->buffer[length] = '\0';
        /* A comment starts with a '#' that begins a word; the '#' inside
           C#4 is a sharp. */
        for (char *c = reader->buffer; *c; c++)
            if (*c == SONG2C_COMMENT && (c == reader->buffer || c[-1] == ' ' || c[-1] == '\t')) {
                *c = '\0';
                break;
            }
        reader->count = 0;
        for (char *token = strtok(reader->buffer, " \t\r"); token; token = strtok(NULL, " \t\r")) {
            if (reader->count == SONG2C_TOKENS_MAX) {
                *failed = true;
                return song2c_fail(reader, "more than %d words on one line", SONG2C_TOKENS_MAX);
            }
            reader->tokens[reader->count++] = token;
        }
        if (reader->count > 0)
            return true;
    }
    return false;
}

/* ------------------------------------------------------------ values */

static bool song2c_parse_number(const char *text, double *out)
{
    char *end;
    errno = 0;
    double value = strtod(text, &end);
    if (end == text || *end || errno == ERANGE || !isfinite(value))
        return false;
    *out = value;
    return true;
}

static bool song2c_parse_integer(const char *text, long *out)
{
    char *end;
    errno = 0;
    long value = strtol(text, &end, 10);
    if (end == text || *end || errno == ERANGE)
        return false;
    *out = value;
    return true;
}

static bool song2c_is_signed(int kind)
{
    return kind == SONG_KIND_PAN || kind == SONG_KIND_SEMITONES || kind == SONG_KIND_CENTS ||
           kind == SONG_KIND_OCTAVES || kind == SONG_KIND_SLIDE;
}

static bool song2c_is_logarithmic(int kind)
{
    return kind == SONG_KIND_TIME || kind == SONG_KIND_CUTOFF || kind == SONG_KIND_RATE;
}

/* The bytes a kind may take, as a range of (signed) integers. */
static void song2c_byte_range(int kind, int *lowest, int *highest)
{
    *lowest = 0;
    *highest = 255;
    if (song2c_is_signed(kind))
        *lowest = -127, *highest = 127;
    else if (kind == SONG_KIND_BITS)
        *highest = SONG2C_MAX_BITS;
    else if (kind == SONG_KIND_HOLD)
        *lowest = SONG2C_MIN_HOLD, *highest = SONG2C_MAX_HOLD;
    else if (kind == SONG_KIND_WAVE)
        *highest = SONG2C_WAVE_COUNT - 1;
    else if (kind == SONG_KIND_FILTER)
        *highest = SONG2C_FILTER_COUNT - 1;
}

static double song2c_decode(int kind, int byte)
{
    return song_param_value(kind, (uint8_t)byte);
}

bool song2c_encode(int kind, double value, uint8_t *byte)
{
    int lowest, highest;
    song2c_byte_range(kind, &lowest, &highest);
    double low = song2c_decode(kind, lowest), high = song2c_decode(kind, highest);
    double slack = (high - low) * SONG2C_RANGE_SLACK;
    if (song2c_is_logarithmic(kind))
        slack = high * SONG2C_RANGE_SLACK;
    if (!(value >= low - slack && value <= high + slack))
        return false;
    bool logarithmic = song2c_is_logarithmic(kind) && value > 0;
    int best = lowest;
    double best_distance = INFINITY;
    for (int candidate = lowest; candidate <= highest; candidate++) {
        double decoded = song2c_decode(kind, candidate);
        if (logarithmic && decoded <= 0)
            continue;
        double distance = logarithmic ? fabs(log(decoded / value)) : fabs(decoded - value);
        if (distance < best_distance)
            best = candidate, best_distance = distance;
    }
    *byte = (uint8_t)best;
    return true;
}

/* "C-4", "C#4", "Db4" (A-4 = 69 = 440 Hz) to a MIDI note number. */
static bool song2c_parse_note(const char *text, int *note)
{
    static const int semitone_of_letter[7] = {9, 11, 0, 2, 4, 5, 7}; /* A B C D E F G */
    if (strlen(text) != 3 || text[0] < 'A' || text[0] > 'G' || !isdigit((unsigned char)text[2]))
        return false;
    int semitone = semitone_of_letter[text[0] - 'A'];
    if (text[1] == '#')
        semitone++;
    else if (text[1] == 'b')
        semitone--;
    else if (text[1] != '-')
        return false;
    int number = (text[2] - '0' + 1) * 12 + semitone;
    if (number < 0 || number > SONG_MAX_NOTE)
        return false;
    *note = number;
    return true;
}

/* "1/16" (a step) or "3/16" (a delay) to ticks, 96 a bar. */
static bool song2c_parse_fraction(const char *text, int *ticks)
{
    long numerator, denominator;
    char copy[64];
    snprintf(copy, sizeof copy, "%s", text);
    char *slash = strchr(copy, '/');
    if (!slash)
        return false;
    *slash = '\0';
    if (!song2c_parse_integer(copy, &numerator) || !song2c_parse_integer(slash + 1, &denominator) ||
        numerator <= 0 || denominator <= 0 || denominator > SONG_TICKS_PER_BAR ||
        (numerator * SONG_TICKS_PER_BAR) % denominator)
        return false;
    *ticks = (int)(numerator * SONG_TICKS_PER_BAR / denominator);
    return true;
}

static bool song2c_is_name(const char *text)
{
    if (!isalpha((unsigned char)text[0]) && text[0] != '_')
        return false;
    for (const char *c = text; *c; c++)
        if (!isalnum((unsigned char)*c) && *c != '_')
            return false;
    return strlen(text) < SONG2C_NAME_MAX;
}

static int song2c_find_instrument(const song2c_song *parsed, const char *name)
{
    for (int i = 0; i < parsed->instrument_count; i++)
        if (!strcmp(parsed->instruments[i].name, name))
            return i;
    return -1;
}

static int song2c_find_pattern(const song2c_song *parsed, const char *name)
{
    for (int i = 0; i < parsed->pattern_count; i++)
        if (!strcmp(parsed->patterns[i].name, name))
            return i;
    return -1;
}

static bool song2c_expect_arguments(song2c_reader *reader, int wanted, const char *usage)
{
    if (reader->count != wanted + 1)
        return song2c_fail(reader, "'%s' takes %d value%s: %s", reader->tokens[0], wanted,
                           wanted == 1 ? "" : "s", usage);
    return true;
}

/* A number for a top-level setting, in [low, high]. */
static bool song2c_setting(song2c_reader *reader, int index, const char *what, double low, double high,
                           double *out)
{
    const char *text = reader->tokens[index];
    if (!song2c_parse_number(text, out))
        return song2c_fail(reader, "%s '%s' is not a number", what, text);
    if (*out < low || *out > high)
        return song2c_fail(reader, "%s %s is outside %g..%g", what, text, low, high);
    return true;
}

static bool song2c_setting_byte(song2c_reader *reader, int index, const char *what, int kind, double low,
                                double high, uint8_t *out)
{
    double value;
    if (!song2c_setting(reader, index, what, low, high, &value))
        return false;
    song2c_encode(kind, value, out);
    return true;
}

/* ------------------------------------------------------------ instruments */

static bool song2c_parse_param(song2c_reader *reader, song2c_instrument *instrument, int *set_on_line)
{
    if (reader->count != 2)
        return song2c_fail(reader, "an instrument line is 'parameter value', not %d words", reader->count);
    const char *name = reader->tokens[0], *text = reader->tokens[1];
    if (!strcmp(name, "note")) {
        if (!song2c_parse_note(text, &instrument->note))
            return song2c_fail(reader, "note '%s' is not a note like C-4, C#4 or Db4", text);
        return true;
    }
    int param = 0;
    while (param < SONG_PARAM_COUNT && strcmp(song2c_params[param].name, name))
        param++;
    if (param == SONG_PARAM_COUNT)
        return song2c_fail(reader, "unknown instrument parameter '%s'", name);
    if (set_on_line[param])
        return song2c_fail(reader, "%s is set twice (first on line %d)", name, set_on_line[param]);
    set_on_line[param] = reader->lines.line;

    int kind = song2c_params[param].kind;
    if (kind == SONG_KIND_WAVE || kind == SONG_KIND_FILTER) {
        const char *const *names = kind == SONG_KIND_WAVE ? song2c_wave_names : song2c_filter_names;
        int count = kind == SONG_KIND_WAVE ? SONG2C_WAVE_COUNT : SONG2C_FILTER_COUNT;
        for (int i = 0; i < count; i++)
            if (!strcmp(names[i], text)) {
                instrument->bytes[param] = (uint8_t)i;
                return true;
            }
        return kind == SONG_KIND_WAVE
                   ? song2c_fail(reader, "%s '%s' is not a wave (off, saw, pulse, triangle, sine)", name,
                                 text)
                   : song2c_fail(reader, "%s '%s' is not a filter (off, lowpass, highpass, bandpass)", name,
                                 text);
    }
    double value;
    if (!song2c_parse_number(text, &value))
        return song2c_fail(reader, "%s '%s' is not a number", name, text);
    if ((kind == SONG_KIND_BITS || kind == SONG_KIND_HOLD) && value != floor(value))
        return song2c_fail(reader, "%s %s is not a whole number", name, text);
    if (!song2c_encode(kind, value, &instrument->bytes[param])) {
        int lowest, highest;
        song2c_byte_range(kind, &lowest, &highest);
        return song2c_fail(reader, "%s %s is outside %g..%g%s", name, text, song2c_decode(kind, lowest),
                           song2c_decode(kind, highest), song2c_kind_units[kind]);
    }
    return true;
}

static bool song2c_parse_instrument(song2c_reader *reader, song2c_song *parsed)
{
    int header_line = reader->lines.line;
    if (reader->count != 2 && !(reader->count == 4 && !strcmp(reader->tokens[2], "from")))
        return song2c_fail(reader, "an instrument starts 'instrument NAME' or 'instrument NAME from OTHER'");
    const char *name = reader->tokens[1];
    if (!song2c_is_name(name))
        return song2c_fail(reader, "instrument name '%s' is not a name (letters, digits, _)", name);
    int existing = song2c_find_instrument(parsed, name);
    if (existing >= 0)
        return song2c_fail(reader, "instrument '%s' is already defined on line %d", name,
                           parsed->instruments[existing].line);
    if (parsed->instrument_count == SONG_MAX_INSTRUMENTS)
        return song2c_fail(reader, "more than %d instruments", SONG_MAX_INSTRUMENTS);

    song2c_instrument *instrument = &parsed->instruments[parsed->instrument_count];
    memset(instrument, 0, sizeof *instrument);
    snprintf(instrument->name, sizeof instrument->name, "%s", name);
    instrument->line = header_line;
    instrument->note = SONG2C_NO_NOTE;
    if (reader->count == 4) {
        int base = song2c_find_instrument(parsed, reader->tokens[3]);
        if (base < 0)
            return song2c_fail(reader, "instrument '%s' is not defined (before this line)",
                               reader->tokens[3]);
        memcpy(instrument->bytes, parsed->instruments[base].bytes, sizeof instrument->bytes);
        instrument->note = parsed->instruments[base].note;
    } else {
        for (int param = 0; param < SONG_PARAM_COUNT; param++) {
            int kind = song2c_params[param].kind;
            if (kind == SONG_KIND_WAVE || kind == SONG_KIND_FILTER)
                instrument->bytes[param] = (uint8_t)song2c_params[param].fallback;
            else
                song2c_encode(kind, song2c_params[param].fallback, &instrument->bytes[param]);
        }
    }

    int set_on_line[SONG_PARAM_COUNT] = {0};
    bool failed;
    while (song2c_next_line(reader, &failed)) {
        if (!strcmp(reader->tokens[0], "end") && reader->count == 1) {
            parsed->instrument_count++;
            return true;
        }
        if (!song2c_parse_param(reader, instrument, set_on_line))
            return false;
    }
    /* instrument->name, not name: reading lines reused the line buffer. */
    return failed ? false
                  : song2c_fail_at(reader, reader->lines.line + 1,
                                   "file ends inside instrument '%s' (line %d): 'end' missing",
                                   instrument->name, header_line);
}

/* ------------------------------------------------------------ patterns */

static bool song2c_parse_cell(song2c_reader *reader, const char *text, const song2c_instrument *instrument,
                              uint8_t *note_byte, uint8_t *velocity_byte)
{
    *velocity_byte = 0;
    if (strspn(text, ".") == strlen(text)) {
        *note_byte = SONG_CELL_EMPTY;
        return true;
    }
    if (!strcmp(text, "===") || !strcmp(text, "off")) {
        *note_byte = SONG_CELL_OFF;
        return true;
    }
    char copy[16];
    if (strlen(text) >= sizeof copy)
        return song2c_fail(reader, "'%s' is not a cell", text);
    strcpy(copy, text);
    int velocity = SONG_VELOCITY_FULL;
    char *colon = strchr(copy, ':');
    if (colon) {
        if (strlen(colon) != 2 || colon[1] < '1' || colon[1] > '0' + SONG_VELOCITY_FULL)
            return song2c_fail(reader, "velocity in '%s' is not :1 .. :%d", text, SONG_VELOCITY_FULL);
        velocity = colon[1] - '0';
        *colon = '\0';
    }
    int note;
    if (copy[0] == SONG2C_OWN_NOTE && !copy[1]) {
        if (instrument->note == SONG2C_NO_NOTE)
            return song2c_fail(reader, "'x' plays the instrument's note, but instrument '%s' sets no 'note'",
                               instrument->name);
        note = instrument->note;
    } else if (!song2c_parse_note(copy, &note)) {
        return song2c_fail(reader,
                           "'%s' is not a cell: a note (C-4, C#4, Db4, optionally :1..:9), x, "
                           "... (nothing) or === (note off)",
                           text);
    }
    *note_byte = (uint8_t)(note + SONG_CELL_NOTE);
    *velocity_byte = (uint8_t)velocity;
    return true;
}

static bool song2c_parse_lane(song2c_reader *reader, song2c_song *parsed, song2c_pattern *pattern)
{
    if (pattern->lanes == SONG_MAX_LANES)
        return song2c_fail(reader, "more than %d lanes in pattern '%s' (a track plays %d notes at once)",
                           SONG_MAX_LANES, pattern->name, SONG_MAX_LANES);
    const song2c_instrument *instrument = &parsed->instruments[pattern->instrument];
    int lane = pattern->lanes, steps = 0;
    for (int i = 0; i < reader->count; i++) {
        const char *text = reader->tokens[i];
        if (!strcmp(text, SONG2C_BAR_LINE)) {
            if ((steps * pattern->step_ticks) % SONG_TICKS_PER_BAR)
                return song2c_fail(reader, "bar line after step %d is inside a bar (a bar is %d steps here)",
                                   steps, SONG_TICKS_PER_BAR / pattern->step_ticks);
            continue;
        }
        if (steps == SONG2C_PATTERN_MAX_STEPS)
            return song2c_fail(reader, "more than %d steps in a lane", SONG2C_PATTERN_MAX_STEPS);
        if (!song2c_parse_cell(reader, text, instrument, &pattern->notes[lane][steps],
                               &pattern->velocities[lane][steps]))
            return false;
        steps++;
    }
    if (lane == 0) {
        int ticks = steps * pattern->step_ticks;
        if (ticks % SONG_TICKS_PER_BAR)
            return song2c_fail(
                reader, "the lane is %d steps of 1/%d, not a whole number of bars (%d steps a bar)", steps,
                SONG_TICKS_PER_BAR / pattern->step_ticks, SONG_TICKS_PER_BAR / pattern->step_ticks);
        if (ticks / SONG_TICKS_PER_BAR > SONG2C_MAX_PATTERN_BARS)
            return song2c_fail(reader, "the pattern is longer than %d bars", SONG2C_MAX_PATTERN_BARS);
        pattern->steps = steps;
    } else if (steps != pattern->steps) {
        return song2c_fail(reader, "lane %d has %d steps but lane 1 has %d", lane + 1, steps, pattern->steps);
    }
    pattern->lanes++;
    return true;
}

static bool song2c_parse_pattern(song2c_reader *reader, song2c_song *parsed)
{
    int header_line = reader->lines.line;
    if (reader->count != 4)
        return song2c_fail(reader, "a pattern starts 'pattern NAME INSTRUMENT STEP' (STEP like 1/16)");
    const char *name = reader->tokens[1];
    if (!song2c_is_name(name))
        return song2c_fail(reader, "pattern name '%s' is not a name (letters, digits, _)", name);
    int existing = song2c_find_pattern(parsed, name);
    if (existing >= 0)
        return song2c_fail(reader, "pattern '%s' is already defined on line %d", name,
                           parsed->patterns[existing].line);
    if (parsed->pattern_count == SONG_MAX_PATTERNS)
        return song2c_fail(reader, "more than %d patterns", SONG_MAX_PATTERNS);
    int instrument = song2c_find_instrument(parsed, reader->tokens[2]);
    if (instrument < 0)
        return song2c_fail(reader, "instrument '%s' is not defined (before this line)", reader->tokens[2]);
    int step_ticks;
    if (!song2c_parse_fraction(reader->tokens[3], &step_ticks) || strncmp(reader->tokens[3], "1/", 2))
        return song2c_fail(reader, "step '%s' is not 1/N with N dividing %d (1/4, 1/8, 1/12, 1/16, 1/32 ...)",
                           reader->tokens[3], SONG_TICKS_PER_BAR);

    song2c_pattern *pattern = &parsed->patterns[parsed->pattern_count];
    memset(pattern, 0, sizeof *pattern);
    snprintf(pattern->name, sizeof pattern->name, "%s", name);
    pattern->instrument = instrument;
    pattern->step_ticks = step_ticks;
    pattern->line = header_line;

    bool failed;
    while (song2c_next_line(reader, &failed)) {
        if (!strcmp(reader->tokens[0], "end") && reader->count == 1) {
            if (pattern->lanes == 0)
                return song2c_fail(reader, "pattern '%s' has no lanes", pattern->name);
            if (parsed->cell_count + pattern->lanes * pattern->steps > SONG2C_MAX_CELLS)
                return song2c_fail(reader, "more than %d cells in all patterns", SONG2C_MAX_CELLS);
            parsed->cell_count += pattern->lanes * pattern->steps;
            parsed->pattern_count++;
            return true;
        }
        if (!song2c_parse_lane(reader, parsed, pattern))
            return false;
    }
    return failed ? false
                  : song2c_fail_at(reader, reader->lines.line + 1,
                                   "file ends inside pattern '%s' (line %d): 'end' missing", pattern->name,
                                   header_line);
}

/* ------------------------------------------------------------ arrangement */

static bool song2c_parse_bar_range(song2c_reader *reader, const song2c_song *parsed, int *first, int *last)
{
    char copy[64];
    snprintf(copy, sizeof copy, "%s", reader->tokens[0]);
    char *dash = strchr(copy, '-');
    long from, to;
    if (dash)
        *dash = '\0';
    if (!song2c_parse_integer(copy, &from) || (dash && !song2c_parse_integer(dash + 1, &to)))
        return song2c_fail(reader, "'%s' is not a bar or a range of bars like 19-26", reader->tokens[0]);
    if (!dash)
        to = from;
    if (from < 0 || to < from || to >= parsed->bar_count)
        return song2c_fail(reader, "bars %s are not within 0..%d in order", reader->tokens[0],
                           parsed->bar_count - 1);
    *first = (int)from;
    *last = (int)to;
    return true;
}

static bool song2c_parse_arrangement(song2c_reader *reader, song2c_song *parsed)
{
    int header_line = reader->lines.line;
    if (reader->count != 1)
        return song2c_fail(reader, "'arrange' stands alone on its line");
    if (!parsed->track_count || !parsed->bar_count)
        return song2c_fail(reader, "'tracks' and 'bars' must come before 'arrange'");
    int origin[SONG_MAX_TRACKS], playing[SONG_MAX_TRACKS];
    for (int track = 0; track < SONG_MAX_TRACKS; track++)
        playing[track] = -1;
    int previous_last = -1;
    bool failed;
    while (song2c_next_line(reader, &failed)) {
        if (!strcmp(reader->tokens[0], "end") && reader->count == 1)
            return true;
        int first = 0, last = 0;
        if (!song2c_parse_bar_range(reader, parsed, &first, &last))
            return false;
        if (first <= previous_last)
            return song2c_fail(reader, "bars %s start before the previous row ends (bar %d)",
                               reader->tokens[0], previous_last);
        previous_last = last;
        if (reader->count != parsed->track_count + 1)
            return song2c_fail(reader, "%d entries for %d tracks (%s%s): a pattern, '.' or '-' for each",
                               reader->count - 1, parsed->track_count, parsed->track_names[0],
                               parsed->track_count > 1 ? " ..." : "");
        for (int track = 0; track < parsed->track_count; track++) {
            const char *entry = reader->tokens[track + 1];
            if (!strcmp(entry, SONG2C_NOTHING)) {
                playing[track] = -1;
                continue;
            }
            if (!strcmp(entry, SONG2C_CONTINUE)) {
                if (playing[track] < 0)
                    return song2c_fail(
                        reader, "'-' on track %s continues nothing: the row before plays no pattern there",
                        parsed->track_names[track]);
            } else {
                int pattern = song2c_find_pattern(parsed, entry);
                if (pattern < 0)
                    return song2c_fail(reader, "pattern '%s' is not defined (before this line)", entry);
                playing[track] = pattern;
                origin[track] = first;
            }
            const song2c_pattern *pattern = &parsed->patterns[playing[track]];
            int pattern_bars = pattern->steps * pattern->step_ticks / SONG_TICKS_PER_BAR;
            for (int bar = first; bar <= last; bar++) {
                parsed->arrangement[bar][track] = (uint8_t)(playing[track] + 1);
                parsed->arrangement_bar[bar][track] = (uint8_t)((bar - origin[track]) % pattern_bars);
            }
        }
    }
    return failed ? false
                  : song2c_fail_at(reader, reader->lines.line + 1,
                                   "file ends inside 'arrange' (line %d): 'end' missing", header_line);
}

/* ------------------------------------------------------------ the song */

static bool song2c_parse_tracks(song2c_reader *reader, song2c_song *parsed)
{
    if (parsed->track_count)
        return song2c_fail(reader, "'tracks' is given twice");
    if (reader->count < 2 || reader->count > SONG_MAX_TRACKS + 1)
        return song2c_fail(reader, "'tracks' names 1 to %d tracks", SONG_MAX_TRACKS);
    for (int track = 0; track + 1 < reader->count; track++) {
        const char *name = reader->tokens[track + 1];
        if (!song2c_is_name(name))
            return song2c_fail(reader, "track name '%s' is not a name (letters, digits, _)", name);
        for (int other = 0; other < track; other++)
            if (!strcmp(parsed->track_names[other], name))
                return song2c_fail(reader, "track '%s' is named twice", name);
        snprintf(parsed->track_names[track], SONG2C_NAME_MAX, "%s", name);
    }
    parsed->track_count = reader->count - 1;
    return true;
}

static bool song2c_parse_cut(song2c_reader *reader, song2c_song *parsed)
{
    if (!parsed->bar_count)
        return song2c_fail(reader, "'bars' must come before 'cut'");
    if (reader->count < 2)
        return song2c_fail(reader, "'cut' names the bars where everything stops: cut 34 53");
    for (int i = 1; i < reader->count; i++) {
        long bar;
        if (!song2c_parse_integer(reader->tokens[i], &bar) || bar < 0 || bar >= parsed->bar_count)
            return song2c_fail(reader, "cut bar '%s' is not a bar within 0..%d", reader->tokens[i],
                               parsed->bar_count - 1);
        parsed->bar_flags[bar] |= SONG_BAR_CUT;
    }
    return true;
}

static bool song2c_parse_section(song2c_reader *reader, song2c_song *parsed)
{
    if (!song2c_expect_arguments(reader, 2, "section NAME BAR, e.g. section journey 19"))
        return false;
    if (!parsed->bar_count)
        return song2c_fail(reader, "'bars' must come before 'section'");
    const char *name = reader->tokens[1];
    long bar;
    /* Sections carry the story's beat ids, which have hyphens: missing-mesh. */
    char underscored[SONG2C_NAME_MAX] = "";
    for (size_t i = 0; name[i] && i + 1 < sizeof underscored; i++)
        underscored[i] = name[i] == '-' ? '_' : name[i];
    if (strlen(name) >= SONG2C_NAME_MAX || !song2c_is_name(underscored))
        return song2c_fail(reader, "section name '%s' is not a name (letters, digits, _, -)", name);
    if (!song2c_parse_integer(reader->tokens[2], &bar) || bar < 0 || bar >= parsed->bar_count)
        return song2c_fail(reader, "section bar '%s' is not a bar within 0..%d", reader->tokens[2],
                           parsed->bar_count - 1);
    int count = parsed->section_count;
    if (count == SONG2C_MAX_SECTIONS)
        return song2c_fail(reader, "more than %d sections", SONG2C_MAX_SECTIONS);
    if (count && bar <= parsed->section_bars[count - 1])
        return song2c_fail(reader, "section '%s' at bar %ld does not come after section '%s' at bar %d", name, bar,
                           parsed->section_names[count - 1], parsed->section_bars[count - 1]);
    snprintf(parsed->section_names[count], SONG2C_NAME_MAX, "%s", name);
    parsed->section_bars[count] = (int)bar;
    parsed->section_count++;
    return true;
}

static bool song2c_parse_statement(song2c_reader *reader, song2c_song *parsed, bool *arranged)
{
    const char *keyword = reader->tokens[0];
    double value;
    if (!strcmp(keyword, "tempo")) {
        if (!song2c_expect_arguments(reader, 1, "tempo BEATS_PER_MINUTE") ||
            !song2c_setting(reader, 1, "tempo", SONG2C_MIN_TEMPO, SONG2C_MAX_TEMPO, &value))
            return false;
        parsed->tempo = (int)value;
        if (value != parsed->tempo)
            return song2c_fail(reader, "tempo %s is not a whole number of beats a minute", reader->tokens[1]);
        return true;
    }
    if (!strcmp(keyword, "bars")) {
        if (!song2c_expect_arguments(reader, 1, "bars COUNT") ||
            !song2c_setting(reader, 1, "bars", 1, SONG_MAX_BARS, &value))
            return false;
        if (parsed->bar_count)
            return song2c_fail(reader, "'bars' is given twice");
        parsed->bar_count = (int)value;
        if (value != parsed->bar_count)
            return song2c_fail(reader, "bars %s is not a whole number", reader->tokens[1]);
        return true;
    }
    if (!strcmp(keyword, "tracks"))
        return song2c_parse_tracks(reader, parsed);
    if (!strcmp(keyword, "delay")) {
        if (!song2c_expect_arguments(reader, 3, "delay TIME FEEDBACK DAMPING, e.g. delay 3/16 0.4 0.3"))
            return false;
        parsed->delay_line = reader->lines.line;
        if (!song2c_parse_fraction(reader->tokens[1], &parsed->delay_ticks))
            return song2c_fail(reader, "delay time '%s' is not a fraction of a bar like 3/16",
                               reader->tokens[1]);
        return song2c_setting_byte(reader, 2, "delay feedback", SONG_KIND_LEVEL, 0, SONG2C_MAX_FEEDBACK,
                                   &parsed->delay_feedback) &&
               song2c_setting_byte(reader, 3, "delay damping", SONG_KIND_LEVEL, 0, 1, &parsed->delay_damping);
    }
    if (!strcmp(keyword, "reverb"))
        return song2c_expect_arguments(reader, 2, "reverb SECONDS DAMPING, e.g. reverb 2.5 0.4") &&
               song2c_setting_byte(reader, 1, "reverb time", SONG_KIND_TIME, SONG2C_MIN_REVERB_SECONDS,
                                   SONG2C_MAX_REVERB_SECONDS, &parsed->reverb_time) &&
               song2c_setting_byte(reader, 2, "reverb damping", SONG_KIND_LEVEL, 0, 1,
                                   &parsed->reverb_damping);
    if (!strcmp(keyword, "master"))
        return song2c_expect_arguments(reader, 1, "master GAIN") &&
               song2c_setting_byte(reader, 1, "master gain", SONG_KIND_GAIN, 0,
                                   song_param_value(SONG_KIND_GAIN, 255), &parsed->master_gain);
    if (!strcmp(keyword, "cut"))
        return song2c_parse_cut(reader, parsed);
    if (!strcmp(keyword, "section"))
        return song2c_parse_section(reader, parsed);
    if (!strcmp(keyword, "sidechain")) {
        if (!song2c_expect_arguments(reader, 2, "sidechain TRACK SECONDS, e.g. sidechain kick 0.3"))
            return false;
        int track = 0;
        while (track < parsed->track_count && strcmp(parsed->track_names[track], reader->tokens[1]))
            track++;
        if (track == parsed->track_count)
            return song2c_fail(reader,
                               "sidechain track '%s' is not one of the tracks (named before this line)",
                               reader->tokens[1]);
        parsed->sidechain_track = (uint8_t)track;
        return song2c_setting_byte(reader, 2, "sidechain time", SONG_KIND_TIME, SONG2C_MIN_SIDECHAIN_SECONDS,
                                   SONG2C_MAX_SIDECHAIN_SECONDS, &parsed->sidechain_time);
    }
    if (!strcmp(keyword, "instrument"))
        return song2c_parse_instrument(reader, parsed);
    if (!strcmp(keyword, "pattern"))
        return song2c_parse_pattern(reader, parsed);
    if (!strcmp(keyword, "arrange")) {
        if (*arranged)
            return song2c_fail(reader, "'arrange' is given twice");
        *arranged = true;
        return song2c_parse_arrangement(reader, parsed);
    }
    return song2c_fail(
        reader,
        "unknown statement '%s' (tempo, bars, tracks, delay, reverb, master, sidechain, instrument, "
        "pattern, arrange, cut, section)",
        keyword);
}

static void song2c_symbol_from_path(const char *path, char symbol[SONG2C_SYMBOL_MAX])
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    size_t length = strlen(base);
    size_t extension = strlen(SONG2C_EXTENSION);
    if (length > extension && !strcmp(base + length - extension, SONG2C_EXTENSION))
        length -= extension;
    if (length >= SONG2C_SYMBOL_MAX)
        length = SONG2C_SYMBOL_MAX - 1;
    for (size_t i = 0; i < length; i++)
        symbol[i] = isalnum((unsigned char)base[i]) ? (char)tolower((unsigned char)base[i]) : '_';
    symbol[length] = '\0';
    if (!length)
        snprintf(symbol, SONG2C_SYMBOL_MAX, "unnamed");
}

bool song2c_parse(const char *text, const char *path, song2c_song *out, char error[SONG2C_ERROR_MAX])
{
    static song2c_reader reader; /* large token buffers: not on the stack */
    memset(&reader, 0, sizeof reader);
    reader.lines.next = text;
    reader.path = path;
    reader.error = error;
    memset(out, 0, sizeof *out);
    error[0] = '\0';
    song2c_symbol_from_path(path, out->symbol);
    out->delay_ticks = SONG2C_DEFAULT_DELAY_TICKS;
    song2c_encode(SONG_KIND_LEVEL, SONG2C_DEFAULT_FEEDBACK, &out->delay_feedback);
    song2c_encode(SONG_KIND_LEVEL, SONG2C_DEFAULT_DAMPING, &out->delay_damping);
    song2c_encode(SONG_KIND_TIME, SONG2C_DEFAULT_REVERB_SECONDS, &out->reverb_time);
    song2c_encode(SONG_KIND_LEVEL, SONG2C_DEFAULT_REVERB_DAMPING, &out->reverb_damping);
    song2c_encode(SONG_KIND_GAIN, SONG2C_DEFAULT_MASTER, &out->master_gain);
    out->sidechain_track = SONG_NO_TRACK;
    song2c_encode(SONG_KIND_TIME, SONG2C_DEFAULT_SIDECHAIN_SECONDS, &out->sidechain_time);

    bool arranged = false, failed;
    while (song2c_next_line(&reader, &failed))
        if (!song2c_parse_statement(&reader, out, &arranged))
            return false;
    if (failed)
        return false;
    int end_line = reader.lines.line + 1;
    if (!out->tempo)
        return song2c_fail_at(&reader, end_line, "the song gives no 'tempo'");
    if (!out->bar_count)
        return song2c_fail_at(&reader, end_line, "the song gives no 'bars'");
    if (!arranged)
        return song2c_fail_at(&reader, end_line, "the song has no 'arrange' block");
    /* 4/4: a bar is four beats. Rounded to whole frames; at 100 BPM exact. */
    double bar_frames =
        (double)SYNTH_SAMPLE_RATE * SONG2C_SECONDS_PER_MINUTE * SONG2C_BEATS_PER_BAR / out->tempo;
    out->frames_per_bar = (int)(bar_frames + 0.5);
    out->delay_frames = (int)((int64_t)out->delay_ticks * out->frames_per_bar / SONG_TICKS_PER_BAR);
    if (out->delay_frames >= SYNTH_DELAY_MAX_FRAMES)
        return song2c_fail_at(&reader, out->delay_line ? out->delay_line : end_line,
                              "the delay is %d frames at this tempo; the longest is %d", out->delay_frames,
                              SYNTH_DELAY_MAX_FRAMES - 1);
    return true;
}

bool song2c_load_file(const char *path, song2c_song *out, char error[SONG2C_ERROR_MAX])
{
    FILE *file = fopen(path, "rb");
    if (!file) {
        snprintf(error, SONG2C_ERROR_MAX, "%s: cannot open: %s", path, strerror(errno));
        return false;
    }
    fseek(file, 0, SEEK_END);
    long size = ftell(file);
    fseek(file, 0, SEEK_SET);
    char *text = size >= 0 ? malloc((size_t)size + 1) : NULL;
    bool ok = text && fread(text, 1, (size_t)size, file) == (size_t)size;
    fclose(file);
    if (!ok) {
        snprintf(error, SONG2C_ERROR_MAX, "%s: cannot read", path);
        free(text);
        return false;
    }
    text[size] = '\0';
    if (strlen(text) != (size_t)size) {
        snprintf(error, SONG2C_ERROR_MAX, "%s:1: the file contains a NUL byte: not a song text", path);
        free(text);
        return false;
    }
    ok = song2c_parse(text, path, out, error);
    free(text);
    return ok;
}

/* ------------------------------------------------------------ writing */

static void song2c_write_bytes(FILE *out, const uint8_t *bytes, int count, const char *indent)
{
    for (int i = 0; i < count; i++)
        fprintf(out, "%s%d,%s", i % SONG2C_BYTES_PER_LINE ? "" : indent, bytes[i],
                (i + 1) % SONG2C_BYTES_PER_LINE && i + 1 < count ? " " : "\n");
}

bool song2c_write_header(FILE *out, const song2c_song *parsed, const char *path)
{
    const char *name = parsed->symbol;
    char upper[SONG2C_SYMBOL_MAX];
    for (size_t i = 0; i <= strlen(name); i++)
        upper[i] = (char)toupper((unsigned char)name[i]);

    fprintf(out,
            "/* song_data.h: generated by tools/song2c from %s.\n"
            "   Do not edit; edit the song and rebuild. The types are in src/synth/song.h. */\n"
            "#ifndef MM_GENERATED_SONG_%s_H\n#define MM_GENERATED_SONG_%s_H\n\n"
            "#include \"synth/song.h\"\n\n"
            "/* A file that includes this need not use every array. */\n"
            "#if defined(__GNUC__)\n#define SONG_DATA static const __attribute__((unused))\n"
            "#else\n#define SONG_DATA static const\n#endif\n\n",
            path, upper, upper);

    fprintf(out, "/* Instruments: one byte per parameter in SONG_PARAMS order. */\n");
    fprintf(out, "SONG_DATA uint8_t song_%s_instruments[%d][SONG_PARAM_COUNT] = {\n", name,
            parsed->instrument_count);
    for (int i = 0; i < parsed->instrument_count; i++) {
        fprintf(out, "    { /* %s */\n", parsed->instruments[i].name);
        song2c_write_bytes(out, parsed->instruments[i].bytes, SONG_PARAM_COUNT, "        ");
        fprintf(out, "    },\n");
    }
    fprintf(out, "};\n\n");

    fprintf(out, "/* Patterns: first cell, steps, instrument, lanes, ticks a step. */\n");
    fprintf(out, "SONG_DATA song_pattern song_%s_patterns[%d] = {\n", name, parsed->pattern_count);
    int cell = 0;
    for (int i = 0; i < parsed->pattern_count; i++) {
        const song2c_pattern *p = &parsed->patterns[i];
        fprintf(out, "    {%d, %d, %d, %d, %d}, /* %s */\n", cell, p->steps, p->instrument, p->lanes,
                p->step_ticks, p->name);
        cell += p->lanes * p->steps;
    }
    fprintf(out, "};\n\n");

    for (int table = 0; table < 2; table++) {
        fprintf(out, "%s",
                table ? "/* Velocities 1..9 of the notes above (0 where no note). */\n"
                      : "/* Notes: 0 nothing, 1 note off, else MIDI note + 2; lane after lane. */\n");
        fprintf(out, "SONG_DATA uint8_t song_%s_%s[%d] = {\n", name, table ? "velocities" : "notes",
                parsed->cell_count > 0 ? parsed->cell_count : 1);
        for (int i = 0; i < parsed->pattern_count; i++) {
            const song2c_pattern *p = &parsed->patterns[i];
            fprintf(out, "    /* %s */\n", p->name);
            for (int lane = 0; lane < p->lanes; lane++)
                song2c_write_bytes(out, table ? p->velocities[lane] : p->notes[lane], p->steps, "    ");
        }
        if (!parsed->cell_count)
            fprintf(out, "    0\n");
        fprintf(out, "};\n\n");
    }

    for (int table = 0; table < 2; table++) {
        fprintf(out, "%s",
                table ? "/* Which bar of its pattern each of those cells plays. */\n"
                      : "/* Arrangement, a row a bar, a column a track: pattern + 1, 0 none. */\n");
        fprintf(out, "SONG_DATA uint8_t song_%s_arrangement%s[%d] = {\n", name, table ? "_bar" : "",
                parsed->bar_count * parsed->track_count);
        for (int bar = 0; bar < parsed->bar_count; bar++) {
            fprintf(out, "    ");
            for (int track = 0; track < parsed->track_count; track++)
                fprintf(out, "%d,%s",
                        table ? parsed->arrangement_bar[bar][track] : parsed->arrangement[bar][track],
                        track + 1 < parsed->track_count ? " " : "");
            fprintf(out, " /* bar %d */\n", bar);
        }
        fprintf(out, "};\n\n");
    }

    fprintf(out, "/* Bar flags: %d = cut (everything stops, effects cleared). */\n", SONG_BAR_CUT);
    fprintf(out, "SONG_DATA uint8_t song_%s_bar_flags[%d] = {\n", name, parsed->bar_count);
    song2c_write_bytes(out, parsed->bar_flags, parsed->bar_count, "    ");
    fprintf(out, "};\n\n");

    fprintf(out, "#if MM_DEV\nstatic const char *const song_%s_track_names[%d] = {", name,
            parsed->track_count);
    for (int track = 0; track < parsed->track_count; track++)
        fprintf(out, "%s\"%s\"", track ? ", " : "", parsed->track_names[track]);
    fprintf(out,
            "};\n#define SONG_%s_TRACK_NAMES .track_names = song_%s_track_names,\n"
            "#else\n#define SONG_%s_TRACK_NAMES\n#endif\n\n",
            upper, name, upper);

    fprintf(out, "/* %d BPM: %d frames a bar, %d bars. */\n", parsed->tempo, parsed->frames_per_bar,
            parsed->bar_count);
    fprintf(out, "#define SONG_%s_INIT \\\n    { \\\n", upper);
    fprintf(out, "        .frames_per_bar = %d, .bar_count = %d, .track_count = %d, \\\n",
            parsed->frames_per_bar, parsed->bar_count, parsed->track_count);
    fprintf(out, "        .instrument_count = %d, .pattern_count = %d, \\\n", parsed->instrument_count,
            parsed->pattern_count);
    fprintf(out, "        .delay_frames = %d, .delay_feedback = %d, .delay_damping = %d, \\\n",
            parsed->delay_frames, parsed->delay_feedback, parsed->delay_damping);
    fprintf(out, "        .reverb_time = %d, .reverb_damping = %d, .master_gain = %d, \\\n",
            parsed->reverb_time, parsed->reverb_damping, parsed->master_gain);
    fprintf(out, "        .sidechain_track = %d, .sidechain_time = %d, \\\n", parsed->sidechain_track,
            parsed->sidechain_time);
    fprintf(out, "        .instruments = song_%s_instruments, .patterns = song_%s_patterns, \\\n", name,
            name);
    fprintf(out, "        .notes = song_%s_notes, .velocities = song_%s_velocities, \\\n", name, name);
    fprintf(out,
            "        .arrangement = song_%s_arrangement, .arrangement_bar = song_%s_arrangement_bar, \\\n",
            name, name);
    fprintf(out, "        .bar_flags = song_%s_bar_flags, SONG_%s_TRACK_NAMES \\\n    }\n\n", name, upper);

    fprintf(out, "/* Bytes of song data in the intro. */\n#define SONG_%s_BYTES \\\n", upper);
    fprintf(out, "    (sizeof song_%s_instruments + sizeof song_%s_patterns + sizeof song_%s_notes + \\\n",
            name, name, name);
    fprintf(out, "     sizeof song_%s_velocities + sizeof song_%s_arrangement + \\\n", name, name);
    fprintf(out, "     sizeof song_%s_arrangement_bar + sizeof song_%s_bar_flags)\n\n#endif\n", name, name);
    return !ferror(out);
}

/* ------------------------------------------------------------ the program */

int song2c_tool_run(int argc, char **argv, FILE *err)
{
    const char *output = NULL, *input = NULL;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-o") && i + 1 < argc)
            output = argv[++i];
        else if (!input && argv[i][0] != '-')
            input = argv[i];
        else
            output = NULL, input = NULL, i = argc;
    }
    if (!output || !input) {
        fprintf(err, "usage: song2c -o OUT.h SONG_FILE\n");
        return 2;
    }
    static song2c_song parsed; /* megabytes of pattern space */
    char error[SONG2C_ERROR_MAX];
    char temporary[4096];
    snprintf(temporary, sizeof temporary, "%s.part", output);
    if (!song2c_load_file(input, &parsed, error)) {
        fprintf(err, "%s\n", error);
        remove(output);
        return 1;
    }
    FILE *out = fopen(temporary, "w");
    if (!out) {
        fprintf(err, "%s: cannot write: %s\n", temporary, strerror(errno));
        remove(output);
        return 1;
    }
    bool written = song2c_write_header(out, &parsed, input);
    written = fclose(out) == 0 && written;
    if (!written || rename(temporary, output)) {
        fprintf(err, "%s: cannot write\n", output);
        remove(temporary);
        remove(output);
        return 1;
    }
    return 0;
}
