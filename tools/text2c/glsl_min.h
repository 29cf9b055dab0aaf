/* glsl_min.h — a GLSL minifier for the release's embedded shaders.
 *
 * It drops comments and every blank the grammar does not need, writes float
 * literals in their shortest form ("0.50" -> ".5") and gives every name the
 * shaders declare themselves (locals, parameters, functions, attributes,
 * varyings, outputs) the shortest free name, the most used first. One
 * renaming covers all the sources together, so a varying keeps matching
 * between its vertex and fragment shader. Uniforms (u_*) keep their names
 * because the C code looks them up; built-ins and main() are never touched.
 */
#ifndef GLSL_MIN_H
#define GLSL_MIN_H

#include <stddef.h>

#define GLSL_MIN_MAX_SOURCES 64

/* Minifies COUNT malloc'ed sources in place: each texts[i] (lengths[i]
 * bytes) is replaced by a new malloc'ed text. Returns 0 when out of memory
 * or given more than GLSL_MIN_MAX_SOURCES sources. */
int glsl_minify(char **texts, size_t *lengths, int count);

#endif
