/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Broken on purpose: speed dies of a chosen fault on its call of step
 * `at_step`: 1 SIGBUS (a read past the end of a mapped empty file), 2
 * SIGFPE (an integer division by zero), 3 SIGILL (a trap instruction), 4
 * SIGABRT (abort), 5 SIGSEGV from a stack overflow (endless recursion). */
#define _DEFAULT_SOURCE /* MAP_SHARED with a file descriptor, fileno */
#include <limits.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/mman.h>

#include "cellclutch/cellclutch.h"

typedef struct step_fault_config {
    long fault, at_step;
} step_fault_config;

typedef struct step_fault_instance {
    long fault, at_step, calls;
} step_fault_instance;

static void bus_error(void)
{
    FILE *f = tmpfile();
    if (!f) return;
    volatile char *m = mmap(NULL, 4096, PROT_READ, MAP_SHARED, fileno(f), 0);
    if (m == MAP_FAILED) return;
    char c = m[0]; /* the file is empty: no page backs the mapping */
    (void)c;
}

/* The sanitizers would report the division themselves (and exit 1). */
__attribute__((no_sanitize("undefined"))) static void divide_by_zero(void)
{
    volatile int a = 1, b = 0;
    volatile int c = a / b;
    (void)c;
}

static volatile long depth_limit = LONG_MAX;

static __attribute__((noinline)) long dive(volatile char *above, long depth)
{
    volatile char frame[4096];
    frame[0] = (char)depth;
    frame[1] = above ? above[0] : 0;
    if (depth >= depth_limit) return frame[1];
    return dive(frame, depth + 1) + frame[0]; /* not a tail call */
}

static int step_fault_create(const void *config, const cc_params *model, const cc_host *host,
                             void **instance, cc_error *err)
{
    const step_fault_config *c = config;
    (void)model;
    (void)host;
    step_fault_instance *self = malloc(sizeof *self);
    if (!self) return cc_error_set(err, "out of memory");
    *self = (step_fault_instance){.fault = c->fault, .at_step = c->at_step};
    *instance = self;
    return 0;
}

static void step_fault_destroy(void *instance)
{
    free(instance);
}

static void step_fault_speed(void *instance, size_t n, const double *tension, double *speed)
{
    step_fault_instance *self = instance;
    (void)tension;
    if (self->calls++ == self->at_step) {
        switch (self->fault) {
        case 1:
            bus_error();
            break;
        case 2:
            divide_by_zero();
            break;
        case 3:
            __builtin_trap();
        case 4:
            abort();
        case 5:
            speed[0] = (double)dive(NULL, 0);
            break;
        }
    }
    for (size_t j = 0; j < n; j++)
        speed[j] = 1.0;
}

static const cc_speed_load_ops step_fault_ops = {.size = sizeof(cc_speed_load_ops),
                                                 .speed = step_fault_speed};

static const cc_param_spec step_fault_params[] = {
    {.name = "fault",
     .type = CC_PARAM_INT,
     .offset = offsetof(step_fault_config, fault),
     .default_value = 1,
     .min = 1,
     .max = 5,
     .unit = "",
     .help = "1 SIGBUS, 2 SIGFPE, 3 SIGILL, 4 SIGABRT, 5 stack overflow."},
    {.name = "at_step",
     .type = CC_PARAM_INT,
     .offset = offsetof(step_fault_config, at_step),
     .default_value = 1,
     .min = 0,
     .max = 1e9,
     .unit = "",
     .help = "The step whose speed call faults."},
};

static const cc_plugin_descriptor step_fault_descriptor = {
    .abi_major = CC_ABI_MAJOR,
    .size = sizeof(cc_plugin_descriptor),
    .kind = CC_KIND_SPEED_LOAD,
    .name = "step_fault",
    .summary = "Dies of a chosen fault in speed at a given step",
    .params = step_fault_params,
    .n_params = 2,
    .config_size = sizeof(step_fault_config),
    .create = step_fault_create,
    .destroy = step_fault_destroy,
    .ops = &step_fault_ops,
};

CC_PLUGIN_EXPORT(&step_fault_descriptor)
