/* screens_text.h — the words on the film's two screens, in capitals (the
 * font has no lowercase; font2c --check guards this file too).
 *
 * The blue screen of the crash beat: what the narrator's world shows when
 * it falls over. A line of at most 52 characters.
 */
#define STORY_CRASH_LINES                                              \
    "A PROBLEM HAS BEEN DETECTED AND THE WORLD HAS BEEN",              \
    "SHUT DOWN TO PREVENT DAMAGE TO YOUR NARRATOR.",                   \
    "",                                                                \
    "CHALET_MODEL_NOT_FOUND",                                          \
    "",                                                                \
    "IF THIS IS THE FIRST TIME YOU HAVE SEEN THIS STOP",               \
    "ERROR SCREEN, RESTART YOUR STORY. IF THIS SCREEN",                \
    "APPEARS AGAIN, CHECK FOR MISSING MESHES.",                        \
    "",                                                                \
    "TECHNICAL INFORMATION:",                                          \
    "",                                                                \
    "*** STOP: 0X0000000B (0X00000002, 0X00000000,",                   \
    "0XC0DE0064, 0X00000000)",                                         \
    "",                                                                \
    "*** CHALET.MDL - ADDRESS 0X00000002 BASE AT 0X00000000",          \
    "",                                                                \
    "BEGINNING DUMP OF PHYSICAL MEMORY",                               \
    "0000: CD CD CD CD 00 00 00 02 DE AD BE EF 4D 45 53 48",           \
    "0010: 43 48 41 4C 45 54 00 00 BA AD F0 0D CC CC CC CC",           \
    "0020: 00 00 00 00 6E 6F 20 6D 65 73 68 00 FE EE FE EE",

/* The closing credits, scrolling up; the first line is the title. */
#define STORY_CREDITS_LINES                                            \
    "MISSING MESH",                                                    \
    "",                                                                \
    "A 64 KILOBYTE INTRO",                                             \
    "",                                                                \
    "CODE, PICTURES AND MUSIC",                                        \
    "GENERATED AT START-UP",                                           \
    "",                                                                \
    "AFTER A CZECH BACHELOR'S THESIS",                                 \
    "ON A 64 KB OPENGL INTRO",                                         \
    "",                                                                \
    "NO CHALETS WERE HARMED",                                          \
    "IN THE MAKING OF THIS FILM",                                      \
    "",                                                                \
    "THANK YOU FOR WATCHING",                                         \
    "",                                                                \
    "",                                                                \
    "THE END",
