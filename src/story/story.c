#include "story/story.h"

/* Bars are the first cut's pacing (the story issue refines it); the song is
 * written to the same bars. Sky colours give every beat its own mood. */
const story_beat story_beats[BEAT_COUNT] = {
    /* bar, id, title, sky zenith, sky horizon */
    {0, STORY_LABELS("prologue", "The engine fails and the narrator bails out")
     {0.10f, 0.14f, 0.30f}, {0.55f, 0.45f, 0.45f}},
    {6, STORY_LABELS("flight", "A flight low over the mountains, ending in the fall")
     {0.16f, 0.30f, 0.62f}, {0.78f, 0.84f, 0.90f}},
    {13, STORY_LABELS("wilderness", "Alone in the snowy wilderness: find the chalet")
     {0.20f, 0.34f, 0.60f}, {0.82f, 0.87f, 0.92f}},
    {19, STORY_LABELS("journey", "The journey through the mountains, and its mishaps")
     {0.22f, 0.30f, 0.46f}, {0.70f, 0.74f, 0.80f}},
    {34, STORY_LABELS("missing-mesh", "Where the chalet should be: CHALET: MISSING MESH")
     {0.20f, 0.30f, 0.55f}, {0.80f, 0.84f, 0.90f}},
    {41, STORY_LABELS("memory", "The search for the place: UNINITIALIZED MEMORY")
     {0.12f, 0.16f, 0.30f}, {0.50f, 0.52f, 0.60f}},
    {47, STORY_LABELS("fall", "A fall through black space full of ones and zeros")
     {0.0f, 0.0f, 0.0f}, {0.02f, 0.03f, 0.02f}},
    {53, STORY_LABELS("segfault", "Landing on the digit 2: SEGMENTATION FAULT")
     {0.0f, 0.0f, 0.0f}, {0.10f, 0.02f, 0.02f}},
    {56, STORY_LABELS("crash", "A fake system crash: the blue screen")
     {0.0f, 0.0f, 0.67f}, {0.0f, 0.0f, 0.67f}},
    {60, STORY_LABELS("credits", "Closing credits. The end")
     {0.02f, 0.02f, 0.04f}, {0.08f, 0.08f, 0.12f}},
};

const float story_end_seconds = STORY_BAR_SECONDS(STORY_END_BAR);

story_beat_id story_beat_at(float seconds)
{
    int beat = 0;
    while (beat + 1 < BEAT_COUNT && seconds >= story_beat_start_seconds(beat + 1))
        beat++;
    return (story_beat_id)beat;
}
