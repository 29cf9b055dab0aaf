/* narration_text.h — the narrator's captions, one per beat, in beat order.
 *
 * English, in capitals: the font (SPEC 3.5) has no lowercase, and the build
 * runs font2c --check over this file, so a character the font lacks stops
 * the build instead of drawing a blank. A line holds at most 40 characters
 * so a caption fits a 640x360 screen at the caption scale. The crash and
 * the credits speak for themselves: their captions are empty. This is the first draft of the
 * script; the story issue times it line by line and adds Czech.
 */
"MY PLANE'S ENGINE FAILED.\nI HAD TO JUMP.",
"I FELL ABOVE THE MOUNTAINS\nFOR A LONG TIME.",
"SNOW EVERYWHERE. MY ONLY HOPE:\nTHE MOUNTAIN CHALET.",
"I WALKED FOR HOURS. THE MOUNTAINS\nDID NOT WANT ME THERE.",
"THE CHALET WAS NOT THERE.\nSOMEONE IS PLAYING WITH MY FATE.",
"I LOOKED FOR THE RIGHT PLACE TO END IT.\nI FOUND IT.",
"ONES AND ZEROS. NOTHING ELSE.",
"I LANDED ON A TWO.",
"",
"",
