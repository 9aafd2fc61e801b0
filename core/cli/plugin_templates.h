/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The starting file of each plugin kind, written by `cellclutch new-plugin`
 * (core/cli/plugin_templates/KIND.c, embedded by the build). In a template the
 * plugin's name is spelled `template_name`; new-plugin replaces it. */
#ifndef CC_PLUGIN_TEMPLATES_H
#define CC_PLUGIN_TEMPLATES_H

#define CC_PLUGIN_TEMPLATE_NAME "template_name"

/* The template text for "speed_load", "cil", ...; NULL for another kind. */
const char *cc_plugin_template(const char *kind);

#endif
