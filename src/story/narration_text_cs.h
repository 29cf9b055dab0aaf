/* narration_text_cs.h — the narrator's captions in Czech, one per beat, in
 * the order of narration_text.h (the dev build's --lang cs).
 *
 * Written as Czech, with its diacritics, in capitals: the font has the
 * accented capitals. Lines of at most 40 characters, as in English.
 */
"MOTOR MÉHO LETADLA SELHAL.\nMUSEL JSEM VYSKOČIT.",
"DLOUHO JSEM PADAL\nNAD HORAMI.",
"VŠUDE SNÍH. MOJE JEDINÁ NADĚJE:\nHORSKÁ CHATA.",
"ŠEL JSEM CELÉ HODINY.\nHORY MĚ TAM NECHTĚLY.",
"CHATA TAM NEBYLA.\nNĚKDO SI HRAJE S MÝM OSUDEM.",
"HLEDAL JSEM SPRÁVNÉ MÍSTO,\nKDE TO SKONČIT. NAŠEL JSEM HO.",
"JEDNIČKY A NULY. NIC JINÉHO.",
"DOPADL JSEM NA DVOJKU.",
"",
"",
