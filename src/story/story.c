#include "story/story.h"

/* Bars are the first cut's pacing (the story issue refines it); the song is
 * written to the same bars. Sky colours give every beat its own mood. */
const story_beat story_beats[BEAT_COUNT] = {
    /* bar, setting, id, title, sky zenith, sky horizon, grade (warm for the
     * afternoon, cold as the day goes, a dusk blue at the memory) */
    {0, STORY_SKY, STORY_LABELS("prologue", "The engine fails and the narrator bails out")
     {0.18f, 0.32f, 0.66f}, {0.72f, 0.78f, 0.90f}, {1.08f, 1.0f, 0.92f}},
    {6, STORY_OUTDOOR, STORY_LABELS("flight", "A flight low over the mountains, ending in the fall")
     {0.16f, 0.30f, 0.62f}, {0.66f, 0.76f, 0.92f}, {1.1f, 1.0f, 0.88f}},
    {13, STORY_OUTDOOR, STORY_LABELS("wilderness", "Alone in the snowy wilderness: find the chalet")
     {0.20f, 0.34f, 0.60f}, {0.82f, 0.87f, 0.92f}, {1.0f, 1.0f, 1.02f}},
    {19, STORY_OUTDOOR, STORY_LABELS("journey", "The journey through the mountains, and its mishaps")
     {0.22f, 0.30f, 0.46f}, {0.62f, 0.70f, 0.84f}, {0.96f, 0.97f, 1.04f}},
    {34, STORY_ARRIVAL, STORY_LABELS("missing-mesh", "Where the chalet should be: CHALET: MISSING MESH")
     {0.20f, 0.30f, 0.55f}, {0.80f, 0.84f, 0.90f}, {1.04f, 1.0f, 0.94f}},
    {41, STORY_ARRIVAL, STORY_LABELS("memory", "The search for the place: UNINITIALIZED MEMORY")
     {0.12f, 0.16f, 0.30f}, {0.50f, 0.52f, 0.60f}, {0.84f, 0.88f, 1.1f}},
    {47, STORY_VOID, STORY_LABELS("fall", "A fall through black space full of ones and zeros")
     {0.0f, 0.0f, 0.0f}, {0.02f, 0.03f, 0.02f}, {1.0f, 1.0f, 1.0f}},
    {53, STORY_LANDING, STORY_LABELS("segfault", "Landing on the digit 2: SEGMENTATION FAULT")
     {0.0f, 0.0f, 0.0f}, {0.10f, 0.02f, 0.02f}, {1.1f, 0.95f, 0.9f}},
    {56, STORY_SCREEN, STORY_LABELS("crash", "A fake system crash: the blue screen")
     {0.0f, 0.0f, 0.67f}, {0.0f, 0.0f, 0.67f}, {1.0f, 1.0f, 1.0f}},
    {60, STORY_CREDITS, STORY_LABELS("credits", "Closing credits. The end")
     {0.02f, 0.02f, 0.04f}, {0.08f, 0.08f, 0.12f}, {1.0f, 1.0f, 1.0f}},
};

const float story_end_seconds = STORY_BAR_SECONDS(STORY_END_BAR);

story_beat_id story_beat_at(float seconds)
{
    int beat = 0;
    while (beat + 1 < BEAT_COUNT && seconds >= story_beat_start_seconds(beat + 1))
        beat++;
    return (story_beat_id)beat;
}

/* A first cut of the camera over the placeholder stage (the clearing at
 * about x 84, z -4, the frozen pond west of it); the story issue frames the
 * real shots. */
const story_camera_key story_camera_keys[] = {
    /* bar, cut, eye (x, above ground, z), target (x, above ground, z) */
    /* prologue: flying with the plane over the valley; then beside the
     * engine as it fails and smokes, and the door the narrator jumps from
     * at the jump (the plane's own space: x left, z ahead) */
    {0, STORY_CUT | STORY_FOLLOW_PLANE, {5, 3, -16}, {0, 0.5f, 8}},
    {2.5f, 0, {9, 2.5f, -9}, {0, 0, 4}},
    {2.5f, STORY_CUT | STORY_FOLLOW_PLANE, {8, 1.2f, 5}, {0, -0.2f, 1}},
    {STORY_NARRATOR_JUMPS_BAR, 0, {10, 1.5f, 1}, {0.6f, 0, 0}},
    {6, 0, {13, 2.5f, -6}, {2, -6, 2}},
    /* flight: hanging under the canopy, low and fast over the snow, then
     * the fall: the last bar drops 20 m to the ground */
    {6, STORY_CUT, {-320, 30, 240}, {-150, 15, 120}},
    {9.5f, 0, {-150, 22, 110}, {0, 10, 30}},
    {12, 0, {10, 22, 30}, {84, 2, -4}},
    {13, 0, {36, 1.2f, 16}, {84, 1, -4}},
    /* wilderness: standing in the snow, looking round */
    {13, STORY_CUT, {70, 1.7f, 12}, {84, 1.5f, -4}},
    {16, 0, {72, 1.7f, 10}, {110, 8, -40}},
    {19, 0, {74, 1.7f, 8}, {40, 4, -30}},
    /* journey: across the frozen pond, past the stone and the bushes. The
     * first mishap: a slip on the ice at bar 22.5, the view thrown up at
     * the sky as the narrator falls back, then slowly up again. (The
     * second, the blizzard, is in story_events.) */
    {19, STORY_CUT, {24, 1.8f, 40}, {44, 1.2f, 0}},
    {22.5f, 0, {36, 1.8f, 16}, {56, 0.8f, -6}},
    {23.0f, 0, {37, 0.5f, 15}, {52, 9.0f, 4}},
    {24.5f, 0, {38, 0.6f, 14}, {60, 2.0f, -6}},
    {26, 0, {44, 1.8f, 12}, {63, 1.0f, -6}},
    {30, 0, {62, 1.8f, 20}, {90, 1.2f, 0}},
    {34, 0, {74, 1.8f, 20}, {84, 2.0f, -4}},
    /* missing-mesh: the placeholder where the chalet should be */
    {34, STORY_CUT, {76, 1.7f, 18}, {84, 2.5f, -4}},
    {41, 0, {94, 2.2f, 14}, {84, 2.5f, -4}},
    /* memory: searching along the shore, finding the marked spot and
     * stepping into it as the bar of the fall comes */
    {41, STORY_CUT, {60, 2.0f, 18}, {40, 0.5f, -10}},
    {44, 0, {48, 2.0f, 36}, {28, 0.8f, 34}},
    {47, 0, {29, 0.9f, 34.5f}, {28, -2.0f, 33}},
    /* fall: black space, the ones and zeros streaming past */
    {47, STORY_CUT, {84, 40, 30}, {84, 30, -4}},
    {53, 0, {84, 48, 20}, {84, 38, -4}},
    /* segfault: dropping onto the giant 2 lying below; the impact is a
     * cut to the narrator lying on it */
    {53, STORY_CUT, {84, 70, 14}, {84, 0, -6}},
    {54, 0, {84, 3, 4}, {84, 0, -10}},
    {54, STORY_CUT, {84, 2.2f, 4}, {84, 0.5f, -10}},
    {56, 0, {84, 2.0f, 3.5f}, {84, 0.8f, -12}},
    /* crash and credits are screens: the camera only waits */
    {56, STORY_CUT, {84, 12, 30}, {84, 1, -4}},
    {STORY_END_BAR, 0, {100, 20, 40}, {84, 1, -4}},
};

const int story_camera_key_count = sizeof story_camera_keys / sizeof story_camera_keys[0];

const story_event story_events[] = {
    /* The journey's mishap: a blizzard catches the narrator on the way
     * round the pond (the camera keys stay on the path; the snow, the
     * wind, the flag and a whiteout fog tell it). */
    {26, STORY_EVENT_BLIZZARD, 1},
    {30, STORY_EVENT_BLIZZARD, 0},
};

const int story_event_count = sizeof story_events / sizeof story_events[0];
