/* story.h — the film as a table (SPEC section 2).
 *
 * Ten beats in the order they play. Each beat starts at a time in seconds and
 * runs until the next one; the film ends at story_end_seconds. Scene code
 * reads this table and never hides a time of its own.
 */
#ifndef MM_STORY_H
#define MM_STORY_H

typedef enum story_beat_id {
    BEAT_PROLOGUE,
    BEAT_FLIGHT,
    BEAT_WILDERNESS,
    BEAT_JOURNEY,
    BEAT_MISSING_MESH,
    BEAT_MEMORY,
    BEAT_FALL,
    BEAT_SEGFAULT,
    BEAT_CRASH,
    BEAT_CREDITS,
    BEAT_COUNT
} story_beat_id;

typedef struct story_beat {
    float start_seconds;
    const char *id;     /* stable name for tools and tests: "journey" */
    const char *title;  /* one line for --timeline */
    /* Placeholder-scene look until each beat has its own scene. */
    float sky_zenith[3], sky_horizon[3];
    float object_tint[3];
} story_beat;

extern const story_beat story_beats[BEAT_COUNT];
extern const float story_end_seconds;

/* The beat playing at film time t (the last beat after the end). */
story_beat_id story_beat_at(float seconds);

#endif
