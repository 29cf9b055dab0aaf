/* narration.h — what the narrator says in each beat.
 *
 * English (story/narration_text.h) is the release's language; the dev build
 * also carries Czech (story/narration_text_cs.h), chosen with --lang cs.
 *
 *     const char *caption = narration_line(beat);   // UTF-8 capitals; "" = silence
 */
#ifndef MM_STORY_NARRATION_H
#define MM_STORY_NARRATION_H

#include "config.h"
#include "story/story.h"

typedef enum narration_language {
    NARRATION_ENGLISH,
#if MM_DEV
    NARRATION_CZECH,
#endif
    NARRATION_LANGUAGE_COUNT
} narration_language;

extern const char *const narration_lines[NARRATION_LANGUAGE_COUNT][BEAT_COUNT];

const char *narration_line(int beat);

#if MM_DEV
/* The language captions are shown in; English until set. */
void narration_set_language(narration_language language);
/* "en" or "cs" to a language; -1 for any other code. */
int narration_language_from_code(const char *code);
#endif

#endif
