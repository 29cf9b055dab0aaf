/* narration.c — the captions as data, in their own object so the size
 * report counts them as text. */
#include "story/narration.h"

#include <string.h>

const char *const narration_lines[NARRATION_LANGUAGE_COUNT][BEAT_COUNT] = {
    [NARRATION_ENGLISH] = {
#include "story/narration_text.h"
    },
#if MM_DEV
    [NARRATION_CZECH] = {
#include "story/narration_text_cs.h"
    },
#endif
};

#if MM_DEV
/* A presentation setting like the window size, chosen once on the command
 * line before anything is drawn. */
static narration_language narration_shown = NARRATION_ENGLISH;

void narration_set_language(narration_language language)
{
    narration_shown = language;
}

int narration_language_from_code(const char *code)
{
    if (!strcmp(code, "en"))
        return NARRATION_ENGLISH;
    if (!strcmp(code, "cs"))
        return NARRATION_CZECH;
    return -1;
}
#endif

const char *narration_line(int beat)
{
#if MM_DEV
    return narration_lines[narration_shown][beat];
#else
    return narration_lines[NARRATION_ENGLISH][beat];
#endif
}
