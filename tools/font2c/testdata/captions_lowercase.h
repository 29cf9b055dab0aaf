/* Two unsupported lowercase letters, on lines 5 and 7;
 * this comment spans lines so that counting must follow it. */
static const char *const captions_lowercase[] = {
    "SEGMENTATION FAULT",
    "THE END. Fin",
    "NOTHING WRONG HERE",
    "KONEC \"FILMU\" " "ž",
};
