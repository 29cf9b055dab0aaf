static const char *const captions_eszett[] = {
    "STRASSE", /* fine */
    "STRAßE",
};
