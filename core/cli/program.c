/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The cellclutch executable: the command line of libcellclutch. */
#include "cellclutch/engine.h"

int main(int argc, char **argv)
{
    return cellclutch_main(argc, argv);
}
