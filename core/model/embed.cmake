# SPDX-License-Identifier: GPL-3.0-or-later
# Turn a text file into a C function returning it (the embedded default model).
file(READ ${INPUT} hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
file(WRITE ${OUTPUT} "/* Generated from ${INPUT}; do not edit. */\n"
  "const char *cc_model_default_text(void);\n"
  "static const char cc_default_model_text[] = {${bytes} 0x00};\n"
  "const char *cc_model_default_text(void) { return cc_default_model_text; }\n")
