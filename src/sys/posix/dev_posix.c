/* dev_posix.c — the dev build's OS services (sys/dev.h) on POSIX. */
/* pipe2 (close-on-exec pipes) is a GNU/BSD extension. */
#define _GNU_SOURCE
#include "sys/dev.h"

#if MM_DEV
#include <errno.h>
#include <fcntl.h>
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

struct sys_process {
    pid_t pid;
    int input;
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
    *process = (sys_process){pid, fds[1]};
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

int sys_process_finish(sys_process *process, bool abort)
{
    close(process->input);
    if (abort)
        kill(process->pid, SIGTERM);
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
