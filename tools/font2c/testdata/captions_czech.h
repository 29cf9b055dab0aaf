/* Valid captions with traps for the lexer: "lowercase inside comments" is
 * fine, and so are 'q' character constants and #include file names. */
#include "lowercase/name.h"
// a line comment with "lowercase" too
static const char quote_mark = '"';
static const char *const captions_czech[] = {
    "PŘÍLIŠ ŽLUŤOUČKÝ KŮŇ ÚPĚL ĎÁBELSKÉ ÓDY.",
    "CHALET: \"MISSING MESH\"\n(100% <OK>)",
    "\xC5\xBD" "IVOT \u0160EL D\u00C1L", /* escapes that spell Czech capitals */
    "UNINITIALIZED_MEMORY = 0X1F * 2 # @ ' / + - , : ? !",
};
