/* cli.h — the dev build's command line.
 *
 *     missing-mesh-dev [--windowed] [--size WxH] [--start SECONDS]
 *     missing-mesh-dev --still SECONDS --out FILE.png [--size WxH]
 *     missing-mesh-dev --object NAME [--still SECONDS --out FILE.png]
 *     missing-mesh-dev --capture FILE.mp4 [--size WxH] [--fps N] [--from S] [--to S]
 *     missing-mesh-dev --wav FILE.wav [--from S | --start S] [--to S]
 *     missing-mesh-dev --contact-sheet FILE.png
 *     missing-mesh-dev --object list | --timeline | --help
 *
 * cli_parse never prints: it returns CLI_ERROR with a one-line message that
 * names the offending argument, and main prints it with the usage.
 */
#ifndef MM_DEV_CLI_H
#define MM_DEV_CLI_H

#include <stdbool.h>
#include <stddef.h>

#define CLI_MAX_SIDE 16384
#define CLI_MIN_SIDE 16
#define CLI_DEFAULT_STILL_WIDTH 1280
#define CLI_DEFAULT_STILL_HEIGHT 720
#define CLI_DEFAULT_CAPTURE_WIDTH 1920
#define CLI_DEFAULT_CAPTURE_HEIGHT 1080
#define CLI_DEFAULT_FPS 60
#define CLI_MIN_FPS 1
#define CLI_MAX_FPS 240

typedef enum cli_action {
    CLI_PLAY,
    CLI_STILL,
    CLI_TIMELINE,
    CLI_OBJECT_LIST,
    CLI_CAPTURE,
    CLI_WAV,
    CLI_CONTACT_SHEET,
    CLI_HELP,
} cli_action;

typedef struct cli_options {
    cli_action action;
    bool windowed;
    int width, height;      /* 0 = not given */
    double start_seconds;
    double still_seconds;
    const char *out_path;
    const char *object;     /* --object NAME: show one object alone; 0 = the film */
    const char *capture_path;
    const char *wav_path;
    bool mute;              /* play without opening the audio device */
    const char *language;   /* --lang CODE: "en" or "cs"; 0 = English */
    const char *contact_sheet_path;
    int fps;                /* 0 = not given */
    double from_seconds, to_seconds;    /* capture span; to defaults to the end */
} cli_options;

typedef enum cli_result {
    CLI_OK = 0,
    CLI_ERROR = 2,          /* also the exit status for a bad command line */
} cli_result;

/* film_seconds bounds --start and --still: a time past the end is an error. */
cli_result cli_parse(int argc, char **argv, double film_seconds, cli_options *options, char *error,
                     size_t error_size);

extern const char cli_usage[];

#endif
