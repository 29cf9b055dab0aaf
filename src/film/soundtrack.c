#include "film/soundtrack.h"

#include <string.h>

/* Silence until the synthesizer is wired in: the clock, seeking and the
 * capture's audio track already run through here. */
void soundtrack_seek(soundtrack *track, int64_t frame)
{
    track->frame = frame;
}

void soundtrack_render(soundtrack *track, float *stereo, int frames)
{
    memset(stereo, 0, (size_t)frames * 2 * sizeof *stereo);
    track->frame += frames;
}
