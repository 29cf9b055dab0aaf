#include "frame/transition.h"

#include <math.h>

#include "render/render.h"
#include "story/story.h"

#define TRANSITION_KINDS (STORY_FADE_BLACK | STORY_FADE_WHITE | STORY_GLITCH)
#define GLITCH_FLICKERS_PER_S 20.0f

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

void transition_draw(float seconds, gfx_viewport view)
{
    float cut = 0;
    int kind = transition_near(seconds, &cut);
    if (!kind)
        return;
    float reach = kind & STORY_GLITCH ? TRANSITION_GLITCH_HALF_S : TRANSITION_FADE_HALF_S;
    float amount = 1 - fabsf(seconds - cut) / reach;
    amount = amount * amount * (3 - 2 * amount);
    /* A glitch: the picture flickers between the magenta and the green of
     * a broken signal, GLITCH_FLICKERS_PER_S times a second, counted from
     * the cut outwards so the colour never changes on it. */
    if (kind & STORY_GLITCH) {
        int flicker = (int)(fabsf(seconds - cut) * GLITCH_FLICKERS_PER_S) + (seconds < cut);
        const float torn[2][4] = {{1, 0, 1, 0.85f * amount}, {0.2f, 1, 0.4f, 0.85f * amount}};
        render_screen_rect(view, 0, 0, (float)view.width, (float)view.height, torn[flicker & 1]);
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
