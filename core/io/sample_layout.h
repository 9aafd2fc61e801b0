/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The datasets of one sample of an output file (README "Output"), for the
 * writer (output_h5.c) and the reader (h5_read.c) alike: the groups
 * (frames, the ragged groups of record.h's CC_RECORD_GROUPS, events), and
 * every dataset's group, name, stored type and unit, in the order the
 * writer creates them. The frames hold each ragged group's offsets; those
 * of the cells and the springs are always there (as files have always had
 * them), those of a later group only with it. */
#ifndef CC_SAMPLE_LAYOUT_H
#define CC_SAMPLE_LAYOUT_H

#include "h5_util.h"
#include "record.h"

/* The groups: the frames, those of record.h (CC_SG_ROWS + CC_GROUP_...),
 * the events. */
enum { CC_SG_FRAMES, CC_SG_ROWS, CC_SG_EVENTS = CC_SG_ROWS + CC_GROUP_COUNT, CC_SG_COUNT };

/* The datasets. */
enum {
    CC_COL_STEP,
    CC_COL_TIME,
#define CC_COL_OFFSET(group, count, COLUMNS, offset) CC_COL_OFFSET_##group,
    CC_RECORD_GROUPS(CC_COL_OFFSET)
#undef CC_COL_OFFSET
#define CC_COL_ROW(field, name, type, store, unit)  CC_COL_ROW_##field,
#define CC_COL_GROUP(group, count, COLUMNS, offset) COLUMNS(CC_COL_ROW)
        CC_RECORD_GROUPS(CC_COL_GROUP)
#undef CC_COL_GROUP
#undef CC_COL_ROW
            CC_COL_EV_STEP,
    CC_COL_EV_TIME,
    CC_COL_EV_KIND,
    CC_COL_EV_CELL,
    CC_COL_EV_OTHER,
    CC_COL_COUNT
};
enum { CC_COL_FIRST_ROW = CC_COL_TIME + 1 + CC_GROUP_COUNT };

typedef struct cc_sample_column {
    const char *name;
    cc_h5u_type type;
    const char *unit; /* NULL: none */
} cc_sample_column;

static const cc_sample_column cc_sample_columns[CC_COL_COUNT] = {
    [CC_COL_STEP] = {"step", CC_H5U_I64, NULL},
    [CC_COL_TIME] = {"time", CC_H5U_F64, "min"},
#define CC_COL_OFFSET(group, count, COLUMNS, offset)                                               \
    [CC_COL_OFFSET_##group] = {offset, CC_H5U_I64, NULL},
    CC_RECORD_GROUPS(CC_COL_OFFSET)
#undef CC_COL_OFFSET
#define CC_COL_ROW(field, name, type, store, unit)                                                 \
    [CC_COL_ROW_##field] = {name, CC_H5U_##store, unit},
#define CC_COL_GROUP(group, count, COLUMNS, offset) COLUMNS(CC_COL_ROW)
        CC_RECORD_GROUPS(CC_COL_GROUP)
#undef CC_COL_GROUP
#undef CC_COL_ROW
            [CC_COL_EV_STEP] = {"step", CC_H5U_I64, NULL},
    [CC_COL_EV_TIME] = {"time", CC_H5U_F64, "min"},
    [CC_COL_EV_KIND] = {"kind", CC_H5U_I32, NULL},
    [CC_COL_EV_CELL] = {"cell", CC_H5U_I64, NULL},
    [CC_COL_EV_OTHER] = {"other", CC_H5U_I64, NULL},
};

static const char *const cc_sample_group_names[CC_SG_COUNT] = {"frames",
#define CC_SG_NAME(group, count, COLUMNS, offset) #group,
                                                               CC_RECORD_GROUPS(CC_SG_NAME)
#undef CC_SG_NAME
                                                                   "events"};

/* The columns of each group of record.h. */
static const int cc_sample_group_columns[CC_GROUP_COUNT] = {
#define CC_ONE(field, name, type, store, unit)       +1
#define CC_SG_COLUMNS(group, count, COLUMNS, offset) (0 COLUMNS(CC_ONE)),
    CC_RECORD_GROUPS(CC_SG_COLUMNS)
#undef CC_SG_COLUMNS
#undef CC_ONE
};

/* The group dataset c belongs to. */
static inline int cc_sample_column_group(int c)
{
    if (c < CC_COL_FIRST_ROW) return CC_SG_FRAMES;
    if (c >= CC_COL_EV_STEP) return CC_SG_EVENTS;
    int at = CC_COL_FIRST_ROW, g = 0;
    while (c >= at + cc_sample_group_columns[g])
        at += cc_sample_group_columns[g++];
    return CC_SG_ROWS + g;
}

/* The first dataset of group g (the one whose presence says it is there). */
static inline int cc_sample_group_first(int g)
{
    if (g == CC_SG_FRAMES) return CC_COL_STEP;
    if (g == CC_SG_EVENTS) return CC_COL_EV_STEP;
    int c = CC_COL_FIRST_ROW;
    for (int i = CC_SG_ROWS; i < g; i++)
        c += cc_sample_group_columns[i - CC_SG_ROWS];
    return c;
}

/* Whether dataset c is an offset of the frames. */
static inline int cc_sample_column_is_offset(int c)
{
    return c >= CC_COL_OFFSET_cells && c < CC_COL_FIRST_ROW;
}

/* The group dataset c is there with: its own, but for an offset of a
 * group after the springs, which goes with that group. */
static inline int cc_sample_column_needs(int c)
{
    int g = c - CC_COL_OFFSET_cells;
    if (cc_sample_column_is_offset(c)) return g <= CC_GROUP_springs ? CC_SG_FRAMES : CC_SG_ROWS + g;
    return cc_sample_column_group(c);
}

#endif
