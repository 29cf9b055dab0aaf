#include "frame/transition.h"

#include <math.h>

#include "render/render.h"
#include "story/story.h"

#define TRANSITION_KINDS (STORY_FADE_BLACK | STORY_FADE_WHITE | STORY_GLITCH)
#define GLITCH_BANDS 10
#define GLITCH_CHANGES_PER_S 24.0f      /* the bands jump this often */
#define GLITCH_SHIFT_OF_WIDTH 0.3f

/* The nearest transition: its cut's film time and flags (0 when none is
 * within its reach of t). */
static int transition_near(float seconds, float *cut_seconds)
{
    int kind = 0;
    float nearest = INFINITY;
    for (int k = 0; k < story_camera_key_count; k++) {
        int flags = story_camera_keys[k].cut & TRANSITION_KINDS;
        float at = STORY_BAR_SECONDS(story_camera_keys[k].bar), off = fabsf(seconds - at);
        float reach = flags & STORY_GLITCH ? TRANSITION_GLITCH_HALF_S : TRANSITION_FADE_HALF_S;
        if (flags && off < reach && off < nearest) {
            nearest = off;
            kind = flags;
            *cut_seconds = at;
        }
    }
    return kind;
}

/* The fractional part: golden-ratio steps of it scatter the bands. */
static float transition_fraction(float x)
{
    return x - floorf(x);
}

/* Torn lines of the picture: bands shifted sideways in the magenta and
 * green of a broken signal, more of them the nearer the cut. They jump to
 * new places GLITCH_CHANGES_PER_S times a second, counted from the cut
 * outwards, so never on it, and are the same at the same film time. */
static void transition_glitch(float since, float cut, float amount, gfx_viewport view)
{
    static const float colors[2][4] = {{1, 0, 1, 0.85f}, {0.2f, 1, 0.4f, 0.85f}};
    float slot = floorf(fabsf(since) * GLITCH_CHANGES_PER_S) * 2 + (since < 0) + cut;
    float w = (float)view.width, h = (float)view.height;
    for (int i = 0; i < GLITCH_BANDS; i++) {
        float scatter = transition_fraction((float)i * 0.618034f + slot * 0.414214f);
        if (transition_fraction(scatter * 7.3f) > amount)
            continue;
        float height = (0.006f + 0.045f * transition_fraction(scatter * 13.7f)) * h;
        float shift = (transition_fraction(scatter * 3.1f) - 0.5f) * GLITCH_SHIFT_OF_WIDTH * w;
        render_screen_rect(view, shift, scatter * h, w, height, colors[i & 1]);
    }
}

void transition_draw(float seconds, gfx_viewport view)
{
    float cut = 0;
    int kind = transition_near(seconds, &cut);
    if (!kind)
        return;
    float reach = kind & STORY_GLITCH ? TRANSITION_GLITCH_HALF_S : TRANSITION_FADE_HALF_S;
    float amount = 1 - fabsf(seconds - cut) / reach;
    amount = amount * amount * (3 - 2 * amount);
    if (kind & STORY_GLITCH) {
        transition_glitch(seconds - cut, cut, amount, view);
        return;
    }
    /* A fade is whole on the cut and the new shot comes out of it already
     * half clear: the picture still jumps on the cut's frame. */
    if (seconds >= cut)
        amount *= TRANSITION_FADE_IN_FROM;
    float shade = kind & STORY_FADE_WHITE ? 1.0f : 0.0f;
    const float veil[4] = {shade, shade, shade, amount};
    render_screen_rect(view, 0, 0, (float)view.width, (float)view.height, veil);
}
