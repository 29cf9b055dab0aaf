/* stb_win32.c — stb_image_write's code for the Windows dev build: Debian's
 * libstb is a Linux library, its header carries the implementation too. */
#include "config.h"

#if MM_DEV
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include "stb_image_write.h"
#endif
