/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What `cellclutch --version` prints after the version line: one
 * "KEY: VALUE" line per provenance field, the keys and values every output
 * records (README "Output"). */
#include <stdio.h>

#include "cli.h"
#include "provenance.h"

void cc_cli_print_provenance(FILE *out)
{
    cc_provenance p;
    cc_provenance_get(&p);
    for (int i = 0; i < CC_PROVENANCE_FIELDS; i++)
        fprintf(out, "%s: %s\n", p.key[i], p.value[i]);
}
