/* still.h — renders one frame of the film headless and writes it as PNG.
 *
 * The world is brought to film time t by the same fixed steps as live
 * playback, so a still shows exactly what a viewer sees at t. No window or
 * display is needed (see sys/headless/offscreen.h).
 */
#ifndef MM_DEV_STILL_H
#define MM_DEV_STILL_H

#include <stdint.h>

/* object: -1 for the film, or a film_object_id to show that object alone.
 * Returns the process exit status: 0 written, 1 failed (said on stderr). */
int still_render(int64_t time_us, int width, int height, const char *png_path, int object);

#endif
