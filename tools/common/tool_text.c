#include "tool_text.h"

#include <stdarg.h>
#include <string.h>

bool tool_next_line(tool_lines *lines, const char **start, size_t *length)
{
    if (!lines->next || !*lines->next)
        return false;
    const char *at = lines->next, *end = strchr(at, '\n');
    lines->next = end ? end + 1 : 0;
    if (!end)
        end = at + strlen(at);
    lines->line++;
    *start = at;
    *length = (size_t)(end - at);
    return true;
}

bool tool_fail_at(char *error, size_t size, const char *path, int line, const char *format, ...)
{
    int used = snprintf(error, size, "%s:%d: ", path, line);
    if (used < 0 || (size_t)used >= size)
        return false;
    va_list args;
    va_start(args, format);
    vsnprintf(error + used, size - (size_t)used, format, args);
    va_end(args);
    return false;
}

void tool_say_at(FILE *stream, const char *path, int line, const char *format, ...)
{
    fprintf(stream, "%s:%d: ", path, line);
    va_list args;
    va_start(args, format);
    vfprintf(stream, format, args);
    va_end(args);
}
