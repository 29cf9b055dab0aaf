/* libc_web.c — the two C library calls of the film that would cost the web
 * release most: Emscripten's musl snprintf and atof carry 128-bit long
 * double arithmetic and float formatting into the WebAssembly (measured:
 * 11 KB of the gzipped download). The film formats one line with %d and %s
 * (the blue screen's counter) and reads numbers like "12.5" from the page's
 * query; these do exactly that much. The linker takes them before libc's.
 */
#include <stdarg.h>
#include <stddef.h>

static size_t libc_web_put(char *out, size_t size, size_t at, char c)
{
    if (at + 1 < size)
        out[at] = c;
    return at + 1;
}

int snprintf(char *out, size_t size, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    size_t at = 0;
    for (const char *f = format; *f; f++) {
        if (*f != '%' || (f[1] != 'd' && f[1] != 's')) {
            at = libc_web_put(out, size, at, *f);
            continue;
        }
        if (*++f == 's') {
            for (const char *s = va_arg(args, const char *); *s; s++)
                at = libc_web_put(out, size, at, *s);
            continue;
        }
        int value = va_arg(args, int);
        unsigned magnitude = value < 0 ? 0u - (unsigned)value : (unsigned)value;
        char digits[12];
        int count = 0;
        do {
            digits[count++] = (char)('0' + magnitude % 10);
            magnitude /= 10;
        } while (magnitude);
        if (value < 0)
            at = libc_web_put(out, size, at, '-');
        while (count)
            at = libc_web_put(out, size, at, digits[--count]);
    }
    va_end(args);
    if (size)
        out[at < size ? at : size - 1] = 0;
    return (int)at;
}

/* Decimal numbers only: [-]digits[.digits]; anything else ends the number. */
double atof(const char *text)
{
    double sign = 1, value = 0, scale = 0;
    if (*text == '-') {
        sign = -1;
        text++;
    }
    for (; (*text >= '0' && *text <= '9') || (*text == '.' && !scale); text++) {
        if (*text == '.') {
            scale = 1;
            continue;
        }
        value = value * 10 + (*text - '0');
        scale *= 10;
    }
    return sign * (scale > 0 ? value / scale : value);
}
