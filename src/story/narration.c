/* narration.c — the captions as data, in their own object so the size
 * report counts them as text. */
#include "story/narration.h"

const char *const narration_lines[BEAT_COUNT] = {
#include "story/narration_text.h"
};
