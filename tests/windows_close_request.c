/* windows_close_request.c — a helper the Windows release test builds with
 * mingw and runs under Wine: it asks the window titled argv[1] to close the
 * way Windows' own close commands do (WM_SYSCOMMAND SC_CLOSE: the taskbar's
 * "Close window", the system menu), then waits for the window's process to
 * end and prints how many ms that took, or exits 1 if it does not within
 * argv[2] ms (or the window never appears). */
#include <stdio.h>
#include <stdlib.h>
#include <windows.h>

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: windows_close_request TITLE TIMEOUT_MS\n");
        return 2;
    }
    HWND window = 0;
    for (int tries = 0; !window && tries < 600; tries++) {
        window = FindWindowA(0, argv[1]);
        if (!window)
            Sleep(100);
    }
    DWORD process_id = 0;
    if (!window || !GetWindowThreadProcessId(window, &process_id)) {
        fprintf(stderr, "no window titled %s\n", argv[1]);
        return 1;
    }
    HANDLE process = OpenProcess(SYNCHRONIZE, FALSE, process_id);
    if (!process) {
        fprintf(stderr, "cannot wait for process %lu\n", (unsigned long)process_id);
        return 1;
    }
    LARGE_INTEGER hz, start, end;
    QueryPerformanceFrequency(&hz);
    QueryPerformanceCounter(&start);
    PostMessageA(window, WM_SYSCOMMAND, SC_CLOSE, 0);
    DWORD waited = WaitForSingleObject(process, (DWORD)atoi(argv[2]));
    QueryPerformanceCounter(&end);
    if (waited != WAIT_OBJECT_0) {
        fprintf(stderr, "the window's process did not end\n");
        return 1;
    }
    printf("%d\n", (int)((end.QuadPart - start.QuadPart) * 1000 / hz.QuadPart));
    return 0;
}
