/* config.h — the one switch between the dev build and the release build.
 *
 * MM_DEV is set by the Makefile: 1 for build/missing-mesh-dev, 0 for the
 * packed release. Every developer feature (logging, the command line, seeking,
 * stills, capture) derives from it, so the two builds never fork into two
 * codebases: release code simply compiles those paths out.
 */
#ifndef MM_CONFIG_H
#define MM_CONFIG_H

#ifndef MM_DEV
#define MM_DEV 1
#endif

/* Every error line of a program starts with its own name. */
#if MM_DEV
#define MM_ERROR_PREFIX "missing-mesh-dev: "
#else
#define MM_ERROR_PREFIX "missing-mesh: "
#endif

/* Dev-only diagnostics. In the release build the message strings vanish with
 * the call, which is where a size-limited intro saves its error texts. */
#if MM_DEV
#include <stdio.h>
#define MM_LOG(...) (fprintf(stderr, MM_ERROR_PREFIX __VA_ARGS__), fputc('\n', stderr))
#else
#define MM_LOG(...) ((void)0)
#endif

/* The film is authored for this picture shape; other window shapes get black
 * bars rather than a stretched picture. */
#define MM_ASPECT_W 16
#define MM_ASPECT_H 9

/* Fixed simulation step (SPEC 3.13): the clock counts milliseconds and every
 * step advances the world by exactly this much. */
#define MM_STEP_MS 10

#endif
