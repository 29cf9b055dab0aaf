/*
 * cm_unpack — the release's unpacker: a program without the C library
 * that reads its own file on standard input (the stub runs it as
 * `u <u`), where cm_pack's stream follows its last loaded byte, and writes
 * the unpacked program to standard output. Status 1 when a read or write
 * fails, 3 when the stream does not end where the program does (a file cut
 * short or with bytes added).
 */
#include "cm_model.h"

/* The first and one past the last byte of this program's file, which the
 * linker script (cm_unpack.ld) loads whole from the file's start. */
extern const uint8_t cm_file_start[], cm_file_end[];

static long cm_system(long number, long a, long b, long c)
{
    long result;
    __asm__ volatile("syscall" : "=a"(result) : "a"(number), "D"(a), "S"(b), "d"(c) : "rcx", "r11", "memory");
    return result;
}

static _Noreturn void cm_exit(int status)
{
    for (;;)
        cm_system(60, status, 0, 0);
}

static uint8_t cm_input[(CM_LARGEST + 1) * 2];

void cm_main(void)
{
    long length = 0, got;
    while ((got = cm_system(0, 0, (long)(cm_input + length), (long)(sizeof cm_input - length))) > 0)
        length += got;
    const uint8_t *stream = cm_input + (cm_file_end - cm_file_start);
    const uint8_t *end = cm_input + length;
    if (got < 0)
        cm_exit(1);
    if (end - stream < 8)
        cm_exit(3);
    uint32_t size = stream[0] | stream[1] << 8 | stream[2] << 16 | (uint32_t)stream[3] << 24;
    stream += 4;
    if (size > CM_LARGEST)
        cm_exit(3);
    uint32_t x = 0;
    for (int k = 0; k < 4; k++)
        x = x << 8 | *stream++;
    cm_start();
    for (uint32_t i = 0; i < size * 8; i++) {
        uint32_t split = cm_split();
        cm_code(x <= split, split);
        while (cm_shift()) {
            x = x << 8 | (stream < end ? *stream : 0);
            stream++;
        }
    }
    /* The coder reads the stream's every byte, and past its end zeros (the
     * input's slack). */
    if (stream != end)
        cm_exit(3);
    uint8_t *program = cm.bytes + CM_HISTORY;
    cm_branches(program, size, -1);
    while (size) {
        got = cm_system(1, 1, (long)program, size);
        if (got <= 0)
            cm_exit(1);
        program += got;
        size -= (uint32_t)got;
    }
    cm_exit(0);
}

/* The kernel enters with the stack 16-byte aligned; a call leaves it as a
 * function expects. */
__asm__(".globl _start\n_start:\n\tcall cm_main\n");
