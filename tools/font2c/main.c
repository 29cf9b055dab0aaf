/* font2c — the bitmap font to C data; see font2c.h. */
#include <stdio.h>

#include "font2c.h"

int main(int argc, char **argv)
{
    return font2c_main(argc, argv, stderr);
}
