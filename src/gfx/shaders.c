/* shaders.c — the one place the embedded GLSL sources are defined, so the
 * size report can count them as one object. */
#define TEXT2C_IMPLEMENTATION
#include "shaders.h"
