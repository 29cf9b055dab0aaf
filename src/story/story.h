/* story.h — the film as a table (SPEC section 2).
 *
 * Ten beats in the order they play. Each beat starts on a bar of the music
 * and runs until the next one; the film ends at STORY_END_BAR. Times in
 * seconds follow from the tempo, so picture and soundtrack share one grid:
 * story events can be placed in bars and beats or in seconds. Scene code
 * reads this table and never hides a time of its own.
 */
#ifndef MM_STORY_H
#define MM_STORY_H

#include "config.h"

/* Musical time: 100 beats a minute in 4/4, so a bar is 2.4 s. */
#define STORY_BPM 100
#define STORY_BEATS_PER_BAR 4
#define STORY_SECONDS_PER_BAR (60.0f * STORY_BEATS_PER_BAR / STORY_BPM)
#define STORY_END_BAR 66

/* The prologue's two moments the flight is built on: the engine fails,
 * then the narrator jumps out of the plane (stage/flight.h). */
#define STORY_ENGINE_FAILS_BAR 1.0f
#define STORY_NARRATOR_JUMPS_BAR 2.25f

/* Film time of a bar (and a beat inside it), in seconds. */
#define STORY_BAR_SECONDS(bar) ((bar) * STORY_SECONDS_PER_BAR)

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

/* Names are for the dev build's tools only; the release leaves them out. */
#if MM_DEV
#define STORY_LABELS(id, title) id, title,
#else
#define STORY_LABELS(id, title)
#endif

/* Where a beat happens: which set of objects is on, which sky. */
typedef enum story_setting {
    STORY_OUTDOOR,          /* the mountains: land, snow, the objects on it */
    STORY_SKY,              /* the mountains with the plane flying over them */
    STORY_ARRIVAL,          /* the mountains where the chalet should be: its placeholder */
    STORY_VOID,             /* black space: the ones and zeros, nothing else */
    STORY_LANDING,          /* black space and the digit 2: SEGMENTATION FAULT */
    STORY_SCREEN,           /* the fake system crash: a full blue screen */
    STORY_CREDITS,          /* black, the credits scrolling up */
} story_setting;

typedef struct story_beat {
    int start_bar;
    story_setting setting;
#if MM_DEV
    const char *id;     /* stable name for tools and tests: "journey" */
    const char *title;  /* one line for --timeline */
#endif
    float sky_zenith[3], sky_horizon[3];    /* the sky's mood in this beat */
    float grade[3];                         /* its colour grade: a gain per channel */
} story_beat;

extern const story_beat story_beats[BEAT_COUNT];
extern const float story_end_seconds;

/* The camera as keys in musical time. Within a shot the camera glides
 * through its keys on a smooth curve; a key marked STORY_CUT starts a new
 * shot (the one deliberate jump). Positions are map x and z in metres with
 * y as metres above the ground there. */
#define STORY_CUT 1
/* With STORY_FOLLOW_PLANE on a shot's first key, the shot's eye and target
 * are in the plane's own space (x left, y up, z forward), not on the map:
 * a camera flying with the aircraft. */
#define STORY_FOLLOW_PLANE 2
/* With STORY_FOLLOW_NARRATOR, eye and target are in the narrator's own
 * space (x left, y up, z the way they face), as story_narrator_keys place
 * them: a camera that rides along with the figure. */
#define STORY_FOLLOW_NARRATOR 4
/* How the picture passes into the shot a cut starts, centred on the cut
 * (a plain cut has none of these): through black, through white, or the
 * bands of a broken picture, for the computer's beats. */
#define STORY_FADE_BLACK 8
#define STORY_FADE_WHITE 16
#define STORY_GLITCH 32
typedef struct story_camera_key {
    float bar;              /* film time in bars (fractions are beats) */
    int cut;                /* STORY_CUT | a space | a transition: a new shot starts here */
    float eye[3];           /* x, height above ground, z */
    float target[3];        /* x, height above ground, z */
} story_camera_key;

extern const story_camera_key story_camera_keys[];
extern const int story_camera_key_count;

/* The narrator as a figure: what they do and where, as keys in musical
 * time. A key's pose holds until the next key; the figure glides through
 * the keys' places on a smooth curve, which starts anew at a key marked
 * STORY_CUT. Places are map x, z and a height of the pelvis above the
 * standing figure's (0: on their feet on the snow or the ice), yaw the way
 * they face from the key on (degrees about y, 0 towards +z) where they
 * stand still; moving, they face the way they go. */
typedef enum story_pose {
    STORY_POSE_HIDDEN,      /* not in the picture (still in the plane) */
    STORY_POSE_JUMPING,     /* out of the plane's door: the path is stage/flight.h's */
    STORY_POSE_HANGING,     /* under the open canopy, hands on the lines */
    STORY_POSE_FALLING,     /* spread-eagled, the canopy gone */
    STORY_POSE_STANDING,
    STORY_POSE_WALKING,     /* a stride, footprints behind */
    STORY_POSE_SLIPPING,    /* feet gone forward on the ice, arms flung */
    STORY_POSE_STEPPING,    /* one foot into the hole */
    STORY_POSE_TUMBLING,    /* turning over and over through the memory */
    STORY_POSE_LYING,       /* on the back, arms out */
    STORY_POSE_SITTING,     /* sat up in the snow, propped on the hands (the key's
                             * height brings the pelvis down to it) */
    STORY_POSE_LOOKING,     /* standing, turning to look round, an arm up and waving */
    STORY_POSE_BRAVING,     /* a stride bent into the wind, footprints behind */
} story_pose;

typedef struct story_narrator_key {
    float bar;
    int cut;                /* STORY_CUT: the path starts anew here */
    story_pose pose;
    float at[3];            /* x, pelvis height above standing, z */
    float yaw_deg;
} story_narrator_key;

extern const story_narrator_key story_narrator_keys[];
extern const int story_narrator_key_count;

/* Things that happen at a moment of the story, in musical time, besides
 * the beats themselves: the journey's mishaps, changes of weather. */
typedef enum story_event_kind {
    STORY_EVENT_BLIZZARD,   /* value 1: a blizzard blows up; 0: it dies down */
} story_event_kind;

typedef struct story_event {
    float bar;
    story_event_kind kind;
    int value;
} story_event;

extern const story_event story_events[];
extern const int story_event_count;

/* The words of the blue screen and of the credits (story/screens_text.h). */
extern const char *const story_crash_lines[];
extern const int story_crash_line_count;
extern const char *const story_credits_lines[];
extern const int story_credits_line_count;

static inline float story_beat_start_seconds(int beat)
{
    return STORY_BAR_SECONDS(story_beats[beat].start_bar);
}

/* Film time the beat ends at: the next beat's start, or the film's end. */
static inline float story_beat_end_seconds(int beat)
{
    return beat + 1 < BEAT_COUNT ? story_beat_start_seconds(beat + 1) : story_end_seconds;
}

/* The beat playing at film time t (the last beat after the end). */
story_beat_id story_beat_at(float seconds);

#endif
