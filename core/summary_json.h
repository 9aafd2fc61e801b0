/* The --summary JSON file (keys in README "Summary"). Written to a temporary
 * name and renamed when complete. */
#ifndef CC_SUMMARY_JSON_H
#define CC_SUMMARY_JSON_H

#include <stddef.h>

#include "cellclutch/error.h"
#include "model.h"
#include "record.h"

int cc_summary_write(const char *path, const cc_model *model, unsigned long long seed,
                     double wall_seconds, const cc_sample_summary *samples, size_t n_samples,
                     cc_error *err);

#endif
