# SPDX-License-Identifier: GPL-3.0-or-later
# Turn core/cli/plugin_templates/KIND.c into one C file with a function returning
# each (the starting files `cellclutch new-plugin` writes).
set(out "/* Generated from core/cli/plugin_templates/KIND.c; do not edit. */\n#include <string.h>\n\n#include \"plugin_templates.h\"\n\n")
set(body "")
string(REPLACE "," ";" KINDS "${KINDS}")
foreach(kind ${KINDS})
  file(READ ${INPUT_DIR}/${kind}.c hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
  string(APPEND out "static const char template_${kind}[] = {${bytes} 0x00};\n")
  string(APPEND body "    if (strcmp(kind, \"${kind}\") == 0)\n        return template_${kind};\n")
endforeach()
string(APPEND out "\nconst char *cc_plugin_template(const char *kind)\n{\n${body}    return NULL;\n}\n")
file(WRITE ${OUTPUT} "${out}")
