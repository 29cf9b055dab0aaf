/* player.h — plays the film in a window, in real time.
 *
 * Shared by both builds: the release calls it with the defaults (fullscreen
 * at the desktop resolution, from the start); the dev build passes its
 * command-line choices and gets the developer keys (space pauses, arrows
 * seek, Home restarts). The platform runs it (sys_run): one call per
 * display frame does a slice of precalc with the progress bar, or draws
 * the film at the audio clock's time.
 */
#ifndef MM_APP_PLAYER_H
#define MM_APP_PLAYER_H

#include <stdbool.h>
#include <stdint.h>

#include "config.h"

typedef struct player_desc {
    bool windowed;          /* false = fullscreen at the desktop resolution */
    int width, height;      /* window size; 0 = 1280x720 when windowed */
    int64_t start_us;       /* film time to start at */
#if MM_DEV
    int object;             /* -1: the film; otherwise show this object alone */
    bool mute;              /* no audio device: the timer is the clock */
#endif
} player_desc;

/* Returns the process exit status: 0 when the film ended or the viewer
 * quit, 128 + N after signal N (SIGTERM, SIGINT), 1 when no window or
 * OpenGL 3.3 context could be had (after saying so in one line on stderr). */
int player_run(const player_desc *desc);

/* Film length in microseconds; MM_FILM_END in the environment shortens it
 * (tests of the release play a short film to the end). */
int64_t player_end_us(void);

/* One line on stderr, prefixed with the program name, in both builds. */
void player_say(const char *message);

#endif
