/* song2c: a song text to the C header the intro compiles (see song2c.h).
   Usage: song2c -o OUT.h SONG_FILE */
#include <stdio.h>

#include "song2c.h"

int main(int argc, char **argv)
{
    return song2c_tool_run(argc, argv, stderr);
}
