/* dev.h — the operating-system services only the dev build uses.
 *
 * Files published whole (written under a temporary name, renamed when
 * complete), a child process fed through a pipe (capture's ffmpeg), a
 * monotonic clock for progress and precalc timings, and the interrupt
 * signals a long offline render stops on. src/sys/posix/ implements them;
 * a Windows dev build would add src/sys/win32/ behind the same calls.
 *
 *     sys_file *f = sys_file_create("frame.png");   // writes frame.png.part
 *     sys_file_write(f, bytes, size);
 *     if (!sys_file_publish(f)) ...                 // renamed, or removed
 *
 *     sys_process *ffmpeg = sys_process_start(argv);   // its stdin is ours
 *     sys_process_write(ffmpeg, pixels, size);    // or _async, double-buffered
 *     int status = sys_process_finish(ffmpeg, false);  // its exit status
 */
#ifndef MM_SYS_DEV_H
#define MM_SYS_DEV_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "config.h"

#if MM_DEV
/* ---- files published whole */
typedef struct sys_file sys_file;
/* 0 when the temporary file cannot be created. */
sys_file *sys_file_create(const char *path);
/* False once any write failed (later writes do nothing). */
bool sys_file_write(sys_file *file, const void *bytes, size_t size);
/* Closes and renames it to its name; false (and nothing left) on failure. */
bool sys_file_publish(sys_file *file);
/* Closes and removes the temporary file. */
void sys_file_discard(sys_file *file);
/* Renames a finished file made elsewhere (by a child process). */
bool sys_file_rename(const char *from, const char *to);
void sys_file_remove(const char *path);
/* A new empty file named after `near` (near.XXXXXX) for scratch data;
 * writes its name into `name`. */
bool sys_temp_file(const char *near, char *name, size_t name_size);

/* ---- a child process fed through a pipe */
typedef struct sys_process sys_process;
/* Whether `program` is an executable on PATH. */
bool sys_program_on_path(const char *program);
/* Starts argv[0] (searched on PATH) with its standard input a pipe from
 * us; 0 when it cannot be started. */
sys_process *sys_process_start(char *const argv[]);
/* False when the child stopped reading (or we were interrupted). */
bool sys_process_write(sys_process *process, const void *bytes, size_t size);
/* The same on a writer thread, so the caller can make the next buffer
 * while the child reads this one: returns once the previous buffer is
 * written (false if that failed), and `bytes` must stay untouched until
 * the next call or sys_process_flush returns. */
bool sys_process_write_async(sys_process *process, const void *bytes, size_t size);
/* Waits for the last asynchronous write; false if one failed. */
bool sys_process_flush(sys_process *process);
/* Closes the pipe (terminating the child first when `abort`) and waits:
 * the child's exit status, or -1 when it did not exit normally. */
int sys_process_finish(sys_process *process, bool abort);

/* ---- interrupts: SIGINT, SIGTERM (and a broken pipe) while watched */
void sys_interrupts_watch(bool on);
/* The signal number that arrived while watched, or 0. */
int sys_interrupted(void);

/* ---- what this platform's dev build lacks, for --help ("" where nothing) */
extern const char sys_dev_limits[];

/* ---- time */
/* Monotonic microseconds from an arbitrary start; needs no sys_open. */
uint64_t sys_clock_us(void);
#endif

#endif
