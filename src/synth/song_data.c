/* The film's song: the data tools/song2c makes of assets/music/missing_mesh.song. */
#include "synth/song.h"

#include "song_data.h" /* build/gen */

const song song_missing_mesh = SONG_MISSING_MESH_INIT;
