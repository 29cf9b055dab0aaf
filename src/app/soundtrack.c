#include "app/soundtrack.h"

void soundtrack_seek(soundtrack *track, int64_t frame)
{
    if (!track->ready) {
        synth_player_init(&track->player, &song_missing_mesh);
        track->ready = true;
    }
    synth_player_seek(&track->player, frame);
    track->frame = frame;
}

void soundtrack_render(soundtrack *track, float *stereo, int frames)
{
    if (!track->ready)
        soundtrack_seek(track, 0);
    synth_player_render(&track->player, stereo, frames);
    track->frame += frames;
}
