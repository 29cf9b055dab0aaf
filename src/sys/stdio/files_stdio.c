/* files_stdio.c — files published whole (sys/dev.h) on the C library, for
 * every platform: written under NAME.part, then moved to NAME with the
 * platform's sys_file_rename (which replaces an existing file on POSIX and
 * Windows alike). */
#include "sys/dev.h"

#if MM_DEV
#include <stdio.h>
#include <stdlib.h>

#define SYS_FILE_PATH_MAX 4096

struct sys_file {
    FILE *stream;
    bool failed;
    char path[SYS_FILE_PATH_MAX], temporary[SYS_FILE_PATH_MAX];
};

sys_file *sys_file_create(const char *path)
{
    sys_file *file = calloc(1, sizeof *file);
    if (!file)
        return 0;
    snprintf(file->path, sizeof file->path, "%s", path);
    snprintf(file->temporary, sizeof file->temporary, "%s.part", path);
    file->stream = fopen(file->temporary, "wb");
    if (!file->stream) {
        free(file);
        return 0;
    }
    return file;
}

bool sys_file_write(sys_file *file, const void *bytes, size_t size)
{
    if (!file->failed && size)
        file->failed = fwrite(bytes, 1, size, file->stream) != size;
    return !file->failed;
}

bool sys_file_publish(sys_file *file)
{
    bool closed = fclose(file->stream) == 0;
    bool ok = !file->failed && closed && sys_file_rename(file->temporary, file->path);
    if (!ok)
        remove(file->temporary);
    free(file);
    return ok;
}

void sys_file_discard(sys_file *file)
{
    fclose(file->stream);
    remove(file->temporary);
    free(file);
}

void sys_file_remove(const char *path)
{
    remove(path);
}
#endif
