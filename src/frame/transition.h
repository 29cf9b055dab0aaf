/* transition.h — how the picture passes from shot to shot: the cut keys of
 * the story table (story/story.h) that carry STORY_FADE_BLACK,
 * STORY_FADE_WHITE or STORY_GLITCH get an overlay centred on the cut
 * (which the table puts on a bar of the music): a fade that reaches full
 * black or white on the cut, after which the new shot starts half veiled
 * and clears (so the picture still changes on the cut's own frame), or a
 * flicker of a broken signal's colours, strongest on it. A pure function of
 * film time, drawn over everything.
 *
 *     transition_draw(t_seconds, viewport);   // last, over the frame
 */
#ifndef MM_FRAME_TRANSITION_H
#define MM_FRAME_TRANSITION_H

#include "gfx/gfx.h"

#define TRANSITION_FADE_HALF_S 0.6f     /* a beat each side of the cut */
#define TRANSITION_GLITCH_HALF_S 0.36f
#define TRANSITION_FADE_IN_FROM 0.5f     /* the veil over the new shot's first frame */

void transition_draw(float seconds, gfx_viewport view);

#endif
