/* ggr2c: GIMP .ggr gradients to a C header (see ggr.h).
   Usage: ggr2c -o OUT.h FILE.ggr... */
#include <stdio.h>

#include "ggr.h"

int main(int argc, char **argv)
{
    return ggr_tool_run(argc, argv, stderr);
}
