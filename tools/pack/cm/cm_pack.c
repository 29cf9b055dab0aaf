/*
 * cm_pack FILE — writes FILE compressed for cm_unpack to standard output:
 * its length (4 bytes, little-endian) and the arithmetic-coded bits, each
 * coded with cm_model.h's probability.
 */
#include <stdio.h>
#include <stdlib.h>

#include "cm_model.h"

static void put(uint8_t byte)
{
    if (putchar(byte) == EOF) {
        fputs("cm_pack: cannot write the output\n", stderr);
        exit(1);
    }
}

int main(int argc, char **argv)
{
    static uint8_t file[CM_LARGEST + 1];
    FILE *in = argc == 2 ? fopen(argv[1], "rb") : NULL;
    if (!in) {
        fprintf(stderr, "cm_pack: %s\n", argc == 2 ? "cannot open the file" : "usage: cm_pack FILE");
        return 1;
    }
    size_t length = fread(file, 1, sizeof file, in);
    fclose(in);
    if (length > CM_LARGEST) {
        fprintf(stderr, "cm_pack: %s is over %d bytes\n", argv[1], CM_LARGEST);
        return 1;
    }
    for (int k = 0; k < 4; k++)
        put((uint8_t)(length >> 8 * k));
    cm_branches(file, (uint32_t)length, 1);
    cm_start();
    for (size_t i = 0; i < length; i++) {
        for (int b = 7; b >= 0; b--) {
            cm_code(file[i] >> b & 1, cm_split());
            for (uint8_t top = (uint8_t)(cm.high >> 24); cm_shift(); top = (uint8_t)(cm.high >> 24))
                put(top);
        }
    }
    for (int k = 3; k >= 0; k--)
        put((uint8_t)(cm.low >> 8 * k));
    return fflush(stdout) == 0 ? 0 : 1;
}
