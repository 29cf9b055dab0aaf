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

/* The camera over the stage (the clearing at about x 84, z -4, the frozen
 * pond west of it, the valley running north to south between the
 * mountains); shots that follow the narrator keep the figure in frame.
 * Every cut says how the picture passes into it. */
#define FOLLOW (STORY_CUT | STORY_FOLLOW_NARRATOR)
const story_camera_key story_camera_keys[] = {
    /* bar, cut, eye (x, above ground, z), target (x, above ground, z) */
    /* prologue: flying with the plane over the valley; then beside the
     * engine as it fails and smokes, and the door the narrator jumps from
     * at the jump (the plane's own space: x left, z ahead); falling with
     * the narrator, looking up past them at the smoking plane flying on
     * (their space, the plane's heading at the jump), the beat's middle,
     * where a single frame must say "bailed out"; then beside the plane
     * flying on alone over the haze */
    {0, STORY_CUT | STORY_FOLLOW_PLANE, {5, 3, -16}, {0, 0.5f, 8}},
    {1.25f, 0, {9, 2.5f, -9}, {0, 0, 4}},
    {1.25f, STORY_CUT | STORY_FOLLOW_PLANE, {8, 1.2f, 5}, {0, -0.2f, 1}},
    {STORY_NARRATOR_JUMPS_BAR, 0, {10, 1.5f, 1}, {0.6f, 0, 0}},
    {STORY_NARRATOR_JUMPS_BAR, FOLLOW, {7, -6, -8}, {-1, 4.5f, 8}},
    {3.75f, 0, {7.5f, -6, -8.5f}, {-1, 5.5f, 8}},
    {3.75f, STORY_CUT | STORY_FOLLOW_PLANE, {7.5f, 1.2f, 1}, {0.3f, -0.3f, -1}},
    {6, 0, {10, 2.2f, -4}, {1.5f, -4, 0}},
    /* flight: riding along with the narrator under the canopy, up the
     * valley past the eastern peaks (the narrator's space: x left, z
     * ahead), then looking down as the canopy folds and they fall */
    {6, FOLLOW | STORY_FADE_WHITE, {-7, -0.5f, 13}, {0.5f, 1.2f, 0}},
    {8, 0, {-9, 0.5f, -9}, {4, 0, 12}},
    {9.5f, 0, {6, 1, -11}, {-3, -0.5f, 12}},
    {11.5f, 0, {-7, 2, -8}, {5, -2, 12}},
    {12.25f, 0, {2, 6, -6}, {0, -3, 3}},
    {13, 0, {2, 5, -5}, {0, -1, 2}},
    /* wilderness: come to, alone, in the snow, side-lit by the low sun:
     * low beside them lying where they fell, the mountains beyond; far
     * behind them as they sit up, small in the empty snowfield, facing
     * the sunlit mountains; behind them as they stand, an arm up, and
     * look round an empty land */
    {13, STORY_CUT | STORY_FADE_WHITE, {93.4f, 1.5f, -36}, {103.3f, 0.6f, -42}},
    {14, 0, {93.6f, 1.6f, -36.2f}, {103.3f, 0.6f, -42}},
    {14, STORY_CUT, {92.5f, 1.7f, -33.5f}, {117, 1.8f, -41}},
    {17, 0, {92, 1.9f, -33.2f}, {117, 1.8f, -41}},
    {17, STORY_CUT, {93, 1.9f, -35.5f}, {124.6f, 1.5f, -55}},
    {19, 0, {92, 2.3f, -34.5f}, {124.6f, 1.8f, -55}},
    /* journey: bent into a blizzard, the footprints behind them: from
     * beside and ahead; the first mishap, a slip on the ice at bar 22.5,
     * cut to from the side; beside and ahead of them, looking back
     * across them at the trail they leave into the storm; from ahead
     * as they come to the clearing (the blizzard is in story_events) */
    {19, FOLLOW | STORY_FADE_BLACK, {3.5f, 0.5f, 3}, {0, 0.1f, -1}},
    {22.5f, 0, {3.2f, 0.5f, 2.6f}, {0, 0.1f, -1}},
    {22.5f, STORY_CUT, {33, 1.0f, 20}, {37.6f, 0.3f, 14.6f}},
    {24.5f, 0, {33.5f, 1.2f, 20.5f}, {38, 0.5f, 14.2f}},
    {24.5f, FOLLOW, {4.5f, 1.9f, 1.8f}, {-1, -0.5f, -3}},
    {30, 0, {4.6f, 1.9f, 1.7f}, {-1, -0.5f, -3}},
    {30, FOLLOW, {2.5f, 0.9f, 4.5f}, {0, 0, -1}},
    {34, 0, {2.2f, 0.9f, 4.8f}, {0, 0, -1}},
    /* missing-mesh: the placeholder where the chalet should be, the
     * narrator before it */
    {34, STORY_CUT, {75, 1.7f, 19}, {84, 2.5f, -4}},
    {41, 0, {86, 2.2f, 20}, {83, 2.5f, -4}},
    /* memory: searching along the shore, finding the marked spot, seen
     * from behind and beside them so the label over it stands clear of
     * their head; a cut to the side as they step into it and the bar of
     * the fall comes */
    {41, FOLLOW | STORY_FADE_BLACK, {3.5f, 0.9f, -5}, {-1.2f, 0.9f, 8}},
    {45, 0, {3.2f, 0.9f, -4.6f}, {-1, 0.7f, 6}},
    {46.5f, 0, {3, 0.9f, -4.5f}, {-0.8f, 0.6f, 6}},
    {46.5f, FOLLOW, {-4, 1.6f, 0.5f}, {0, -0.8f, 1}},
    {47, 0, {-3.5f, 1.8f, 0.5f}, {0, -1.8f, 0.5f}},
    /* fall: turning over and over with the narrator, the ones and zeros
     * streaming past */
    {47, FOLLOW | STORY_GLITCH, {-4.5f, 3, 0}, {0, 0, 0}},
    {49, 0, {0, -2.5f, 4.5f}, {0, 0.3f, 0}},
    {51, 0, {4.5f, 3, 0}, {0, 0, 0}},
    {53, 0, {0, 2, -4.5f}, {0, -0.3f, 0}},
    /* segfault: high over the giant 2 lying below, whole and the right
     * way up, the narrator falling away onto it; the impact is a flash
     * and a cut to high over the whole 2 again, coming down to them
     * lying on it */
    {53, STORY_CUT, {84, 36, 6}, {84, 0, -2.5f}},
    {54, 0, {84, 30, 4.5f}, {84, 0, -2.5f}},
    {54, STORY_CUT | STORY_FADE_WHITE, {84, 24, 7}, {84, 0, -3}},
    {56, 0, {84, 10, 3}, {84, 0, -2.5f}},
    /* crash and credits are screens: the camera only waits */
    {56, STORY_CUT | STORY_GLITCH, {84, 12, 30}, {84, 1, -4}},
    {60, 0, {84, 12, 30}, {84, 1, -4}},
    {60, STORY_CUT | STORY_GLITCH, {84, 12, 30}, {84, 1, -4}},
    {STORY_END_BAR, 0, {100, 20, 40}, {84, 1, -4}},
};

const int story_camera_key_count = sizeof story_camera_keys / sizeof story_camera_keys[0];

/* The narrator: in the plane, out of its door, under the canopy up the
 * valley until it folds, then through the film on foot. */
const story_narrator_key story_narrator_keys[] = {
    /* bar, cut, pose, at (x, pelvis above standing, z), yaw (degrees) */
    {0, STORY_CUT, STORY_POSE_HIDDEN, {0, 0, 0}, 0},
    {STORY_NARRATOR_JUMPS_BAR, STORY_CUT, STORY_POSE_JUMPING, {0, 0, 0}, 0},
    /* far below the plane, out of its shots, until the canopy opens */
    {3.75f, STORY_CUT, STORY_POSE_HIDDEN, {0, 0, 0}, 0},
    /* flight: weaving north up the valley, low over the snow */
    {6, STORY_CUT, STORY_POSE_HANGING, {60, 55, -300}, 0},
    {8, 0, STORY_POSE_HANGING, {118, 30, -215}, 0},
    {10, 0, STORY_POSE_HANGING, {72, 20, -135}, 0},
    {12, 0, STORY_POSE_FALLING, {104, 26, -62}, 0},
    {13, 0, STORY_POSE_FALLING, {86, 0, -20}, 0},
    /* wilderness: lying where they fell, sitting up, standing to look
     * round */
    {13, STORY_CUT, STORY_POSE_LYING, {100, 0, -40}, 120},
    {14, STORY_CUT, STORY_POSE_SITTING, {100, -0.8f, -40}, 120},
    {17, STORY_CUT, STORY_POSE_LOOKING, {100, 0, -40}, 120},
    /* journey: round the pond bent into the blizzard, slipping on the
     * ice, on through the snow */
    {19, STORY_CUT, STORY_POSE_BRAVING, {19, 0, 4}, 60},
    {22.5f, 0, STORY_POSE_SLIPPING, {37.3f, 0, 14.6f}, 150},
    {24.5f, 0, STORY_POSE_BRAVING, {38, 0, 14}, 110},
    {26, 0, STORY_POSE_BRAVING, {45, 0, 11}, 100},
    {30, 0, STORY_POSE_BRAVING, {63, 0, 18}, 80},
    {34, 0, STORY_POSE_BRAVING, {76, 0, 16}, 110},
    /* missing-mesh: before the placeholder */
    {34, STORY_CUT, STORY_POSE_STANDING, {79, 0, 11}, 160},
    /* memory: along the shore to the marked spot, and in */
    {41, STORY_CUT, STORY_POSE_WALKING, {56, 0, 22}, 300},
    {44, 0, STORY_POSE_WALKING, {40, 0, 31}, 290},
    {46.5f, 0, STORY_POSE_WALKING, {29.5f, 0, 34}, 270},
    {46.5f, STORY_CUT, STORY_POSE_STEPPING, {29.5f, 0, 34}, 270},
    {47, 0, STORY_POSE_STEPPING, {28.2f, -2.4f, 34}, 270},
    /* fall: turning over in the ones and zeros */
    {47, STORY_CUT, STORY_POSE_TUMBLING, {84, 40, 10}, 0},
    /* segfault: onto the 2, head first towards its top (-z) */
    {53, STORY_CUT, STORY_POSE_FALLING, {84, 28, 1}, 180},
    {54, 0, STORY_POSE_LYING, {84, 0.35f, -2}, 180},
    {56, STORY_CUT, STORY_POSE_HIDDEN, {84, 0, -2}, 180},
};

const int story_narrator_key_count = sizeof story_narrator_keys / sizeof story_narrator_keys[0];

const story_event story_events[] = {
    /* The journey's mishap: a blizzard blows up as they set out and
     * dies down only as the missing mesh comes into sight (the snow, the
     * wind, the flag and a whiteout fog tell it). */
    {19, STORY_EVENT_BLIZZARD, 1},
    {34, STORY_EVENT_BLIZZARD, 0},
};

const int story_event_count = sizeof story_events / sizeof story_events[0];
