/* `cellclutch resume`, and what run and resume say when a signal stopped
 * them. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "interrupt.h"
#include "model.h"
#include "run.h"

int cc_cli_report_interrupted(const cc_model *m, const char *output_path, const char *summary_path,
                              const char *checkpoint, const cc_run_result *r)
{
    const char *name = r->signal == SIGINT    ? "SIGINT"
                       : r->signal == SIGTERM ? "SIGTERM"
                                              : "a signal";
    fprintf(stderr, "cellclutch: %s: stopped by %s", m->name, name);
    if (r->n_samples > 0)
        fprintf(stderr, " at step %ld of %ld in sample %ld", r->samples[r->n_samples - 1].steps,
                m->steps, r->samples[r->n_samples - 1].sample);
    else
        fprintf(stderr, " before any sample started");
    fprintf(stderr, "; %ld sample(s) kept\n", r->n_samples);
    if (output_path)
        fprintf(stderr, "  output: %s (incomplete: complete = 0, stopped_at_step per sample)\n",
                output_path);
    if (summary_path) fprintf(stderr, "  summary: %s (\"interrupted\": true)\n", summary_path);
    if (checkpoint) fprintf(stderr, "  continue with: cellclutch resume %s\n", checkpoint);
    return cc_interrupt_exit_code(r->signal);
}
