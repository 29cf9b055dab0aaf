#include "config.h"

#if MM_DEV
#include "dev/cli.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char cli_usage[] =
    "usage: missing-mesh-dev [options]\n"
    "  --help                 show this help and exit\n"
    "  --windowed             play in a window instead of fullscreen\n"
    "  --size WxH             window, still or capture size (default 1280x720; capture 1920x1080)\n"
    "  --start SECONDS        start playing at this film time\n"
    "  --still SECONDS        render the frame at this film time, headless, and exit\n"
    "  --out FILE.png         where --still writes its picture\n"
    "  --timeline             print the story beats: SECONDS BEAT-ID TITLE\n"
    "  --object NAME          show one object alone in a neutral light (with --still: a PNG)\n"
    "  --object list          print the object names\n"
    "  --capture FILE.mp4     render the film to video with its sound, headless (.mkv: lossless)\n"
    "  --fps N                frames per second of a capture (default 60)\n"
    "  --from SECONDS         where a capture or --wav starts (default 0)\n"
    "  --to SECONDS           where a capture or --wav ends (default the end of the film)\n"
    "  --contact-sheet FILE.png  one labelled still per beat, tiled\n"
    "  --wav FILE.wav         write the soundtrack (or its --from/--to span) as 16-bit WAV\n"
    "  --mute                 play without sound\n"
    "  --lang en|cs           the captions' language (default en)\n"
    "keys while playing: Esc quits, Space pauses, Left/Right seek 5 s, Down/Up seek 30 s, Home restarts\n";

/* Digits with an optional fraction and nothing else: strtod alone would
 * also take signs, exponents, hex floats, "inf" and leading blanks. */
static bool is_plain_decimal(const char *text, bool fraction_allowed)
{
    const char *digits = text;
    while (*text >= '0' && *text <= '9')
        text++;
    if (text == digits)
        return false;
    if (*text == '.' && fraction_allowed) {
        digits = ++text;
        while (*text >= '0' && *text <= '9')
            text++;
        if (text == digits)
            return false;
    }
    return *text == 0;
}

static bool parse_seconds(const char *text, double limit, double *out)
{
    if (!is_plain_decimal(text, true))
        return false;
    char *end = 0;
    errno = 0;
    double value = strtod(text, &end);
    if (errno || *end || !isfinite(value) || value > limit)
        return false;
    *out = value;
    return true;
}

static bool parse_side(const char *text, const char **rest, int *out)
{
    if (*text < '0' || *text > '9')
        return false;
    char *end = 0;
    errno = 0;
    long value = strtol(text, &end, 10);
    if (errno || value < CLI_MIN_SIDE || value > CLI_MAX_SIDE)
        return false;
    *rest = end;
    *out = (int)value;
    return true;
}

static bool parse_size(const char *text, int *width, int *height)
{
    const char *rest = 0;
    if (!parse_side(text, &rest, width) || *rest != 'x')
        return false;
    return parse_side(rest + 1, &rest, height) && *rest == 0;
}

static bool ends_with(const char *text, const char *suffix)
{
    size_t n = strlen(text), k = strlen(suffix);
    return n > k && strcmp(text + n - k, suffix) == 0;
}

static bool parse_fps(const char *text, int *out)
{
    if (!is_plain_decimal(text, false))
        return false;
    char *end = 0;
    errno = 0;
    long value = strtol(text, &end, 10);
    if (errno || end == text || *end || value < CLI_MIN_FPS || value > CLI_MAX_FPS)
        return false;
    *out = (int)value;
    return true;
}

/* Options that take the next argument as their value. */
static bool takes_value(const char *arg)
{
    static const char *const with_value[] = {"--size", "--start", "--still", "--out", "--object", "--capture",
                                             "--fps", "--from", "--to", "--contact-sheet", "--wav", "--lang"};
    for (size_t i = 0; i < sizeof with_value / sizeof with_value[0]; i++)
        if (!strcmp(arg, with_value[i]))
            return true;
    return false;
}

cli_result cli_parse(int argc, char **argv, double film_seconds, cli_options *options, char *error,
                     size_t error_size)
{
    memset(options, 0, sizeof *options);
    options->to_seconds = film_seconds;
    bool still = false, timeline = false, help = false, span = false;
#define CLI_FAIL(...) return (snprintf(error, error_size, __VA_ARGS__), CLI_ERROR)
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        const char *value = 0;
        if (takes_value(arg)) {
            if (i + 1 >= argc)
                CLI_FAIL("%s needs a value", arg);
            value = argv[++i];
        }
        if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
            help = true;
        } else if (!strcmp(arg, "--windowed")) {
            options->windowed = true;
        } else if (!strcmp(arg, "--timeline")) {
            timeline = true;
        } else if (!strcmp(arg, "--size")) {
            if (!parse_size(value, &options->width, &options->height))
                CLI_FAIL("--size '%s': expected WIDTHxHEIGHT, each %d to %d pixels", value, CLI_MIN_SIDE,
                         CLI_MAX_SIDE);
        } else if (!strcmp(arg, "--start")) {
            if (!parse_seconds(value, film_seconds, &options->start_seconds))
                CLI_FAIL("--start '%s': expected seconds from 0 to %g", value, film_seconds);
        } else if (!strcmp(arg, "--still")) {
            if (!parse_seconds(value, film_seconds, &options->still_seconds))
                CLI_FAIL("--still '%s': expected seconds from 0 to %g", value, film_seconds);
            still = true;
        } else if (!strcmp(arg, "--out")) {
            if (!ends_with(value, ".png"))
                CLI_FAIL("--out '%s': expected a file name ending in .png", value);
            options->out_path = value;
        } else if (!strcmp(arg, "--object")) {
            if (!value[0] || value[0] == '-')
                CLI_FAIL("--object '%s': expected an object name (--object list shows them)", value);
            options->object = value;
        } else if (!strcmp(arg, "--capture")) {
            if (!ends_with(value, ".mp4") && !ends_with(value, ".mkv"))
                CLI_FAIL("--capture '%s': expected a file name ending in .mp4 (H.264) or .mkv (lossless)", value);
            options->capture_path = value;
        } else if (!strcmp(arg, "--wav")) {
            if (!ends_with(value, ".wav"))
                CLI_FAIL("--wav '%s': expected a file name ending in .wav", value);
            options->wav_path = value;
        } else if (!strcmp(arg, "--lang")) {
            if (strcmp(value, "en") && strcmp(value, "cs"))
                CLI_FAIL("--lang '%s': expected en (English) or cs (Czech)", value);
            options->language = value;
        } else if (!strcmp(arg, "--mute")) {
            options->mute = true;
        } else if (!strcmp(arg, "--contact-sheet")) {
            if (!ends_with(value, ".png"))
                CLI_FAIL("--contact-sheet '%s': expected a file name ending in .png", value);
            options->contact_sheet_path = value;
        } else if (!strcmp(arg, "--fps")) {
            if (!parse_fps(value, &options->fps))
                CLI_FAIL("--fps '%s': expected whole frames per second from %d to %d", value, CLI_MIN_FPS,
                         CLI_MAX_FPS);
        } else if (!strcmp(arg, "--from")) {
            if (!parse_seconds(value, film_seconds, &options->from_seconds))
                CLI_FAIL("--from '%s': expected seconds from 0 to %g", value, film_seconds);
            span = true;
        } else if (!strcmp(arg, "--to")) {
            if (!parse_seconds(value, film_seconds, &options->to_seconds))
                CLI_FAIL("--to '%s': expected seconds from 0 to %g", value, film_seconds);
            span = true;
        } else if (arg[0] == '-') {
            CLI_FAIL("unknown option '%s'", arg);
        } else {
            CLI_FAIL("unexpected argument '%s'", arg);
        }
    }
    bool capture = options->capture_path, sheet = options->contact_sheet_path, wav = options->wav_path;
    /* --wav takes its start from --from, or from --start as a player would. */
    if (wav && !span && options->start_seconds > 0) {
        options->from_seconds = options->start_seconds;
        span = true;
    }
    bool list = options->object && !strcmp(options->object, "list");
    if (still && !options->out_path)
        CLI_FAIL("--still needs --out FILE.png");
    if (!still && options->out_path)
        CLI_FAIL("--out is only used with --still");
    if (still + timeline + help + capture + sheet + list + wav > 1)
        CLI_FAIL("--still, --capture, --wav, --contact-sheet, --timeline, --object list and --help cannot be combined");
    if (span && !capture && !wav)
        CLI_FAIL("--from and --to are only used with --capture or --wav");
    if (options->fps && !capture)
        CLI_FAIL("--fps is only used with --capture");
    if ((capture || wav) && options->to_seconds <= options->from_seconds)
        CLI_FAIL("--to %g must come after --from %g", options->to_seconds, options->from_seconds);
    if (options->object && (capture || sheet) && !list)
        CLI_FAIL("--object shows one object live or as a --still, not in a capture");
#undef CLI_FAIL
    options->action = help       ? CLI_HELP
                      : timeline ? CLI_TIMELINE
                      : list     ? CLI_OBJECT_LIST
                      : still    ? CLI_STILL
                      : capture  ? CLI_CAPTURE
                      : wav      ? CLI_WAV
                      : sheet    ? CLI_CONTACT_SHEET
                                 : CLI_PLAY;
    return CLI_OK;
}
#endif
