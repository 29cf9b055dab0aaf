/* dev_win32.c — the dev build's OS services (sys/dev.h) on Windows. Files
 * (with sys/stdio/) and the clock work as on POSIX; starting a child
 * process (capture's ffmpeg) is Linux-only, so --capture says ffmpeg is
 * missing. */
#include "sys/dev.h"

#if MM_DEV
#include <stdio.h>

/* The Makefile sets APIENTRY for glcorearb.h; windows.h sets its own. */
#undef APIENTRY
#define WIN32_LEAN_AND_MEAN
#include <windows.h>

const char sys_dev_limits[] = "on Windows --capture is not available (Linux only)\n";

/* MoveFileEx replaces an existing file, which rename() on Windows refuses;
 * sys/stdio/files_stdio.c publishes files through it. */
bool sys_file_rename(const char *from, const char *to)
{
    return MoveFileExA(from, to, MOVEFILE_REPLACE_EXISTING) != 0;
}

bool sys_temp_file(const char *beside, char *name, size_t name_size)
{
    for (unsigned attempt = 0; attempt < 1000; attempt++) {
        snprintf(name, name_size, "%s.audio-%lu-%u", beside, (unsigned long)GetCurrentProcessId(), attempt);
        HANDLE handle = CreateFileA(name, GENERIC_WRITE, 0, 0, CREATE_NEW, FILE_ATTRIBUTE_NORMAL, 0);
        if (handle != INVALID_HANDLE_VALUE) {
            CloseHandle(handle);
            return true;
        }
    }
    return false;
}

bool sys_program_on_path(const char *program)
{
    return false;
}

sys_process *sys_process_start(char *const argv[])
{
    return 0;
}

bool sys_process_write(sys_process *process, const void *bytes, size_t size)
{
    return false;
}

bool sys_process_write_async(sys_process *process, const void *bytes, size_t size)
{
    return false;
}

bool sys_process_flush(sys_process *process)
{
    return false;
}

int sys_process_finish(sys_process *process, bool abort)
{
    return -1;
}

static volatile LONG sys_signal;

/* Ctrl-C and Ctrl-Break come as console events, not signals. */
static BOOL WINAPI sys_on_console_event(DWORD event)
{
    sys_signal = event == CTRL_C_EVENT ? 2 : 15;
    return TRUE;
}

void sys_interrupts_watch(bool on)
{
    if (on)
        sys_signal = 0;
    SetConsoleCtrlHandler(sys_on_console_event, on);
}

int sys_interrupted(void)
{
    return (int)sys_signal;
}

uint64_t sys_clock_us(void)
{
    LARGE_INTEGER now, hz;
    QueryPerformanceCounter(&now);
    QueryPerformanceFrequency(&hz);
    uint64_t ticks = (uint64_t)now.QuadPart, rate = (uint64_t)hz.QuadPart;
    return ticks / rate * 1000000u + ticks % rate * 1000000u / rate;
}
#endif
