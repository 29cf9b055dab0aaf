/* dev_posix.c — the dev build's OS services (sys/dev.h) on POSIX. */
/* pipe2 (close-on-exec pipes) is a GNU/BSD extension. */
#define _GNU_SOURCE
#include "sys/dev.h"

#if MM_DEV
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define SYS_PATH_MAX 4096

extern char **environ;

const char sys_dev_limits[] = "";

/* ------------------------------------------------------------ files
 * (sys_file_create and the rest: sys/stdio/files_stdio.c) */

bool sys_file_rename(const char *from, const char *to)
{
    return rename(from, to) == 0;
}

bool sys_temp_file(const char *near, char *name, size_t name_size)
{
    snprintf(name, name_size, "%s.audio-XXXXXX", near);
    int fd = mkstemp(name);
    if (fd < 0)
        return false;
    close(fd);
    return true;
}

/* ------------------------------------------------------------ interrupts */

static volatile sig_atomic_t sys_signal;
static struct sigaction sys_old_int, sys_old_term, sys_old_pipe;

static void sys_on_signal(int signal_number)
{
    sys_signal = signal_number;
}

void sys_interrupts_watch(bool on)
{
    if (on) {
        struct sigaction action = {0};
        action.sa_handler = sys_on_signal;
        sigaction(SIGINT, &action, &sys_old_int);
        sigaction(SIGTERM, &action, &sys_old_term);
        sigaction(SIGPIPE, &action, &sys_old_pipe);
        sys_signal = 0;
    } else {
        sigaction(SIGINT, &sys_old_int, 0);
        sigaction(SIGTERM, &sys_old_term, 0);
        sigaction(SIGPIPE, &sys_old_pipe, 0);
    }
}

int sys_interrupted(void)
{
    return sys_signal;
}

/* ------------------------------------------------------------ processes */

/* The writer thread takes one buffer at a time from `pending`; the
 * caller waits only while the previous one is still being written. */
struct sys_process {
    pid_t pid;
    int input;
    bool writer_started, busy, closing, failed;
    const void *pending;
    size_t pending_size;
    pthread_t writer;
    pthread_mutex_t lock;
    pthread_cond_t changed;
};

/* As posix_spawnp would find it. */
bool sys_program_on_path(const char *program)
{
    const char *path = getenv("PATH");
    if (!path)
        return false;
    char candidate[SYS_PATH_MAX];
    while (*path) {
        size_t n = strcspn(path, ":");
        snprintf(candidate, sizeof candidate, "%.*s/%s", (int)n, path, program);
        if (n && access(candidate, X_OK) == 0)
            return true;
        path += n + (path[n] == ':');
    }
    return false;
}

sys_process *sys_process_start(char *const argv[])
{
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0)
        return 0;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
    pid_t pid = -1;
    int error = posix_spawnp(&pid, argv[0], &actions, 0, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[0]);
    sys_process *process = error ? 0 : malloc(sizeof *process);
    if (!process) {
        close(fds[1]);
        errno = error;
        return 0;
    }
    *process = (sys_process){.pid = pid, .input = fds[1]};
    pthread_mutex_init(&process->lock, 0);
    pthread_cond_init(&process->changed, 0);
    return process;
}

bool sys_process_write(sys_process *process, const void *bytes, size_t size)
{
    const uint8_t *at = bytes;
    while (size) {
        ssize_t n = write(process->input, at, size);
        if (n < 0 && errno == EINTR && !sys_signal)
            continue;
        if (n <= 0)
            return false;
        at += n;
        size -= (size_t)n;
    }
    return true;
}

static void *sys_process_writer(void *context)
{
    sys_process *process = context;
    pthread_mutex_lock(&process->lock);
    for (;;) {
        while (!process->busy && !process->closing)
            pthread_cond_wait(&process->changed, &process->lock);
        if (!process->busy)
            break;
        const void *bytes = process->pending;
        size_t size = process->pending_size;
        pthread_mutex_unlock(&process->lock);
        bool written = sys_process_write(process, bytes, size);
        pthread_mutex_lock(&process->lock);
        process->failed |= !written;
        process->busy = false;
        pthread_cond_broadcast(&process->changed);
    }
    pthread_mutex_unlock(&process->lock);
    return 0;
}

/* Waits until the writer holds no buffer; false if a write failed. */
static bool sys_process_idle(sys_process *process)
{
    pthread_mutex_lock(&process->lock);
    while (process->busy)
        pthread_cond_wait(&process->changed, &process->lock);
    bool ok = !process->failed;
    pthread_mutex_unlock(&process->lock);
    return ok;
}

bool sys_process_write_async(sys_process *process, const void *bytes, size_t size)
{
    if (!process->writer_started) {
        if (pthread_create(&process->writer, 0, sys_process_writer, process) != 0)
            return sys_process_write(process, bytes, size);
        process->writer_started = true;
    }
    if (!sys_process_idle(process))
        return false;
    pthread_mutex_lock(&process->lock);
    process->pending = bytes;
    process->pending_size = size;
    process->busy = true;
    pthread_cond_broadcast(&process->changed);
    pthread_mutex_unlock(&process->lock);
    return true;
}

bool sys_process_flush(sys_process *process)
{
    return !process->writer_started || sys_process_idle(process);
}

int sys_process_finish(sys_process *process, bool abort)
{
    /* A writer blocked on a child that stopped reading ends when the
     * child does. */
    if (abort)
        kill(process->pid, SIGTERM);
    if (process->writer_started) {
        pthread_mutex_lock(&process->lock);
        process->closing = true;
        pthread_cond_broadcast(&process->changed);
        pthread_mutex_unlock(&process->lock);
        pthread_join(process->writer, 0);
    }
    pthread_mutex_destroy(&process->lock);
    pthread_cond_destroy(&process->changed);
    close(process->input);
    int status = 0;
    while (waitpid(process->pid, &status, 0) < 0 && errno == EINTR) {
    }
    free(process);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* ------------------------------------------------------------ time */

uint64_t sys_clock_us(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (uint64_t)now.tv_sec * 1000000u + (uint64_t)now.tv_nsec / 1000u;
}
#endif
