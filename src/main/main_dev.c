/* main_dev.c — the developer's build: command line, stills, timeline, and
 * the film in a window with seek and pause. */
#include <math.h>
#include <stdio.h>

#include "config.h"
#include "dev/capture.h"
#include "dev/cli.h"
#include "dev/contact_sheet.h"
#include "dev/still.h"
#include "dev/wav.h"
#include "world/world.h"
#include "app/player.h"
#include "story/narration.h"
#include "story/story.h"
#include "sys/dev.h"

int main(int argc, char **argv)
{
    cli_options options;
    char error[512];
    double film_seconds = (double)player_end_us() * 1e-6;
    if (cli_parse(argc, argv, film_seconds, &options, error, sizeof error) != CLI_OK) {
        fprintf(stderr, MM_ERROR_PREFIX "%s\n%s", error, cli_usage);
        return CLI_ERROR;
    }
    if (options.language)
        narration_set_language((narration_language)narration_language_from_code(options.language));
    int object = -1;
    if (options.object && options.action != CLI_OBJECT_LIST) {
        object = film_object_find(options.object);
        if (object < 0) {
            fprintf(stderr, MM_ERROR_PREFIX "--object '%s': no such object (--object list shows them)\n%s",
                    options.object, cli_usage);
            return CLI_ERROR;
        }
    }
    switch (options.action) {
    case CLI_HELP:
        fputs(cli_usage, stdout);
        fputs(sys_dev_limits, stdout);
        return 0;
    case CLI_TIMELINE:
        for (int beat = 0; beat < BEAT_COUNT; beat++)
            printf("%.2f %s %s\n", story_beat_start_seconds(beat), story_beats[beat].id,
                   story_beats[beat].title);
        printf("%.2f end The film ends\n", story_end_seconds);
        return 0;
    case CLI_OBJECT_LIST:
        for (int i = 0; i < FILM_OBJECT_COUNT; i++)
            puts(film_object_name(i));
        return 0;
    case CLI_STILL:
        return still_render(llround(options.still_seconds * 1e6),
                            options.width ? options.width : CLI_DEFAULT_STILL_WIDTH,
                            options.height ? options.height : CLI_DEFAULT_STILL_HEIGHT, options.out_path, object);
    case CLI_CAPTURE: {
        capture_desc capture = {.path = options.capture_path,
                                .width = options.width ? options.width : CLI_DEFAULT_CAPTURE_WIDTH,
                                .height = options.height ? options.height : CLI_DEFAULT_CAPTURE_HEIGHT,
                                .fps = options.fps ? options.fps : CLI_DEFAULT_FPS,
                                .from_us = llround(options.from_seconds * 1e6),
                                .to_us = llround(options.to_seconds * 1e6)};
        return capture_run(&capture);
    }
    case CLI_WAV:
        return wav_render_song(options.wav_path, options.from_seconds, options.to_seconds) == 0 ? 0 : 1;
    case CLI_CONTACT_SHEET:
        return contact_sheet_render(options.contact_sheet_path);
    case CLI_PLAY:
        break;
    }
    player_desc desc = {.windowed = options.windowed || options.width > 0,
                        .width = options.width,
                        .height = options.height,
                        .start_us = llround(options.start_seconds * 1e6),
                        .object = object,
                        .mute = options.mute};
    return player_run(&desc);
}
