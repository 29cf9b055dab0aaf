/* narration.h — what the narrator says in each beat (story/narration_text.h). */
#ifndef MM_STORY_NARRATION_H
#define MM_STORY_NARRATION_H

#include "story/story.h"

/* One caption per beat, UTF-8 capitals; "" = silence. */
extern const char *const narration_lines[BEAT_COUNT];

#endif
