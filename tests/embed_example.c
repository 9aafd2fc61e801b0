/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A program that embeds the engine: load a model from a file with a --set,
 * run two samples keeping their frames, and print what came back. Built
 * against the installed libcellclutch (tests/cli/embed_install.sh).
 * Usage: embed_example MODEL.yaml */
#include <stdio.h>

#include <cellclutch/engine.h>

static void print_messages(const cellclutch_messages *msg)
{
    for (size_t i = 0; i < cellclutch_messages_count(msg); i++)
        fprintf(stderr, "%s\n", cellclutch_message(msg, i));
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: embed_example MODEL.yaml\n");
        return 2;
    }
    printf("libcellclutch %s (API %d)\n", cellclutch_version(), cellclutch_api_major());
    const char *sets[] = {"run.steps=300"};
    cellclutch_model *model = NULL;
    cellclutch_messages *msg = NULL;
    int status = cellclutch_model_from_file(argv[1], sets, 1, NULL, &model, &msg);
    print_messages(msg);
    cellclutch_messages_free(msg);
    if (status != CELLCLUTCH_OK) return 2;

    cellclutch_run_request rq;
    cellclutch_run_request_init(&rq);
    rq.samples = 2;
    rq.seed = 7;
    rq.seed_given = 1;
    rq.keep_frames = 1;
    cellclutch_result *result = NULL;
    status = cellclutch_run(model, &rq, &result, &msg);
    print_messages(msg);
    cellclutch_messages_free(msg);
    if (status != CELLCLUTCH_OK) {
        cellclutch_model_free(model);
        return 1;
    }
    for (long s = 0; s < cellclutch_result_samples(result); s++) {
        cellclutch_sample_summary sum;
        cellclutch_result_summary(result, s, &sum);
        size_t frames, rows;
        cellclutch_frame_steps(result, s, &frames);
        const double *x = cellclutch_cell_doubles(result, s, CELLCLUTCH_CELL_X, &rows);
        printf("sample %ld: %ld steps, %ld cells, %zu frames, %zu cell rows, x[0] %.6g\n",
               sum.sample, sum.steps, sum.cells_final, frames, rows, rows ? x[0] : 0.0);
    }
    cellclutch_result_free(result);
    cellclutch_model_free(model);
    return 0;
}
