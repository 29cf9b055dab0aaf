/* bench_util.h — what every benchmark program shares: a monotonic clock. */
#ifndef MM_BENCH_UTIL_H
#define MM_BENCH_UTIL_H

#include <time.h>

static inline double bench_seconds_now(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)now.tv_sec + (double)now.tv_nsec * 1e-9;
}

#endif
