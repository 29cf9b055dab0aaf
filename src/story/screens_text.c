/* screens_text.c — the blue screen's and the credits' lines as data, in an
 * object of their own so the size report counts them as text. */
#include "story/story.h"

#include "story/screens_text.h"

const char *const story_crash_lines[] = {STORY_CRASH_LINES};
const int story_crash_line_count = sizeof story_crash_lines / sizeof story_crash_lines[0];
const char *const story_credits_lines[] = {STORY_CREDITS_LINES};
const int story_credits_line_count = sizeof story_credits_lines / sizeof story_credits_lines[0];
