static const char *const captions_escape[] = {
    "A\tB",
    "\x61",
};
