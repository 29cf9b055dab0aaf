/* main_release.c — the party build: no arguments, fullscreen at the desktop
 * resolution, plays the film once and exits. The platform layer starts it
 * (sys/sdl/sys_sdl_start.c on Linux) and ends the process with its status. */
#include "app/player.h"
#include "sys/sys.h"

int main(void)
{
    /* The stub runs it once with MM_PROBE set to learn whether the
     * temporary directory allows executing files. */
    if (sys_getenv("MM_PROBE"))
        return 0;
    /* Static: in a browser the player reads it after main has returned. */
    static const player_desc film = {0};
    return player_run(&film);
}
