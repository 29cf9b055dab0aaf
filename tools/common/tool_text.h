/* tool_text.h — what the build-time converters (ggr2c, song2c, font2c)
 * share for reading text sources: a line reader over a text in memory that
 * counts lines, and the "FILE:LINE: message" error every one of them gives.
 *
 *     tool_lines lines = {.next = text};
 *     const char *start;
 *     size_t length;
 *     while (tool_next_line(&lines, &start, &length))
 *         if (bad) return tool_fail_at(error, ERROR_MAX, path, lines.line, "bad '%.*s'", (int)length, start);
 */
#ifndef MM_TOOL_TEXT_H
#define MM_TOOL_TEXT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

typedef struct tool_lines {
    const char *next;   /* start of the next line; 0 or "" at the end */
    int line;           /* number of the line last read, 1-based */
} tool_lines;

/* The next line, [*start, *start + *length), without its '\n' (a '\r'
 * before it stays: callers that trim blanks drop it); false at the end. */
bool tool_next_line(tool_lines *lines, const char **start, size_t *length);

/* Writes "PATH:LINE: message" into error (size bytes). Returns false, so a
 * parser can `return tool_fail_at(...)`. */
bool tool_fail_at(char *error, size_t size, const char *path, int line, const char *format, ...)
    __attribute__((format(printf, 5, 6)));

/* The same message on a stream; the format carries its own line end. */
void tool_say_at(FILE *stream, const char *path, int line, const char *format, ...)
    __attribute__((format(printf, 4, 5)));

#endif
