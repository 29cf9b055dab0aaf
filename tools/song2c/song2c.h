/* song2c.h — the song text format to C data (prefix song2c_).

   What it does
     Reads a song written by hand (the format is described in
     assets/music/README.md) and writes the header the intro compiles:
     song2c -o build/gen/song_data.h assets/music/missing_mesh.song.
     Every number becomes the byte the runtime decodes (song.h,
     song_param_value): song2c picks the nearest byte, so what plays is
     what the file says to within the kind's resolution.

   Checks (each failure is one "FILE:LINE: what is wrong" message)
     Unknown statements and parameters, values out of range, notes that
     are not notes, lanes of different lengths, patterns that are not
     whole bars, bar lines inside a bar, unknown or duplicate names,
     arrangement rows out of order or with the wrong number of tracks, a
     "-" with nothing to continue, and limits (tracks, lanes, patterns,
     instruments, bars, cells).

   How to use
     static song2c_song song;                 // large: keep it static
     char error[SONG2C_ERROR_MAX];
     if (!song2c_load_file("assets/music/missing_mesh.song", &song, error))
         fprintf(stderr, "%s\n", error);
     song2c_write_header(stdout, &song, "assets/music/missing_mesh.song");

   Typical values
     A film score: 8 tracks, 20 instruments, 50 patterns, 66 bars; a few
     kilobytes of bytes that xz packs to well under a kilobyte. */
#ifndef MM_TOOLS_SONG2C_H
#define MM_TOOLS_SONG2C_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "synth/song.h"

#define SONG2C_ERROR_MAX 512
#define SONG2C_NAME_MAX 48
#define SONG2C_SYMBOL_MAX 64
#define SONG2C_PATTERN_MAX_STEPS 1024
#define SONG2C_MAX_CELLS 65535
#define SONG2C_NO_NOTE (-1)
#define SONG2C_MAX_SECTIONS 32

typedef struct song2c_instrument {
    char name[SONG2C_NAME_MAX];
    uint8_t bytes[SONG_PARAM_COUNT];
    int note; /* what "x" plays; SONG2C_NO_NOTE when not set */
    int line;
} song2c_instrument;

typedef struct song2c_pattern {
    char name[SONG2C_NAME_MAX];
    int instrument;
    int lanes, steps, step_ticks;
    int line;
    uint8_t notes[SONG_MAX_LANES][SONG2C_PATTERN_MAX_STEPS];
    uint8_t velocities[SONG_MAX_LANES][SONG2C_PATTERN_MAX_STEPS];
} song2c_pattern;

typedef struct song2c_song {
    char symbol[SONG2C_SYMBOL_MAX]; /* "missing_mesh": names song_missing_mesh */
    int tempo;
    int frames_per_bar;
    int bar_count;
    int track_count;
    char track_names[SONG_MAX_TRACKS][SONG2C_NAME_MAX];
    int delay_ticks;
    int delay_line; /* where the delay was set, 0 for the default */
    int delay_frames;
    uint8_t delay_feedback, delay_damping, reverb_time, reverb_damping, master_gain;
    uint8_t sidechain_track, sidechain_time;
    int instrument_count, pattern_count;
    song2c_instrument instruments[SONG_MAX_INSTRUMENTS];
    song2c_pattern patterns[SONG_MAX_PATTERNS];
    uint8_t arrangement[SONG_MAX_BARS][SONG_MAX_TRACKS]; /* pattern + 1, 0 none */
    uint8_t arrangement_bar[SONG_MAX_BARS][SONG_MAX_TRACKS];
    uint8_t bar_flags[SONG_MAX_BARS];
    int cell_count;
    /* The score's own sections ("section journey 19"), in bar order: what
       the music was written to, for tests that hold the story to it. They
       are not written to the header: they change no sound. */
    int section_count;
    char section_names[SONG2C_MAX_SECTIONS][SONG2C_NAME_MAX];
    int section_bars[SONG2C_MAX_SECTIONS];
} song2c_song;

/* Parses song text; path names it in messages and gives the symbol. On
   failure returns false with "path:line: message" in error. */
bool song2c_parse(const char *text, const char *path, song2c_song *out, char error[SONG2C_ERROR_MAX]);

/* Reads and parses a file ("path: cannot open ..." when unreadable). */
bool song2c_load_file(const char *path, song2c_song *out, char error[SONG2C_ERROR_MAX]);

/* The byte song2c stores for a value of a kind, and whether the value is
   in the kind's range (enumerated kinds take their index as value). */
bool song2c_encode(int kind, double value, uint8_t *byte);

/* Writes the generated header: static arrays, SONG_<NAME>_INIT (the song
   struct's initializer, used by src/synth/song_data.c) and
   SONG_<NAME>_BYTES (the size of all the arrays). False on a write error. */
bool song2c_write_header(FILE *out, const song2c_song *song, const char *path);

/* The whole program: "song2c -o OUT.h SONG_FILE". Messages go to err.
   Returns 0 success, 1 a bad song (OUT.h is then removed, never left
   half-written or stale), 2 a usage error. */
int song2c_tool_run(int argc, char **argv, FILE *err);

#endif
