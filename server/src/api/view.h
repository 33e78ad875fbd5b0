/* What an analyze reply holds: the blocks chosen by `include` and the
 * least severity of the warnings returned (`min_severity`), from the
 * request's fields, the query string or the command line (which win). */
#ifndef AEROD_VIEW_H
#define AEROD_VIEW_H

#include <stdbool.h>
#include "aero/diag.h"

typedef enum {
    AEROD_BLOCK_SUMMARY = 1u << 0,
    AEROD_BLOCK_VEHICLE = 1u << 1,
    AEROD_BLOCK_BARROWMAN = 1u << 2,
    AEROD_BLOCK_EXTENDED = 1u << 3,
    AEROD_BLOCK_DRAG = 1u << 4,
    AEROD_BLOCK_STABILITY = 1u << 5,
    AEROD_BLOCK_WARNINGS = 1u << 6,
    AEROD_BLOCK_AT_MACH = 1u << 7, /* rows keyed by Mach: asked for, never a default */
    /* the stability block with its margins' sensitivities and changes (the
     * perturbed analyses): asked for, never a default */
    AEROD_BLOCK_UNCERTAINTY = 1u << 8
} aerod_block;

#define AEROD_BLOCKS_DEFAULT 0x7fu   /* every block but at_mach and uncertainty */
#define AEROD_BLOCK_COUNT 9

/* The choice; has_* false: the default (or the request's, for an override). */
typedef struct {
    bool has_blocks;
    unsigned blocks;
    bool has_min_severity;
    aero_severity min_severity;
} aerod_view;

/* The blocks and the least severity in force: over's where it has them,
 * else req's, else the defaults (every block but at_mach; warning). */
unsigned aerod_view_blocks(const aerod_view *req, const aerod_view *over);
aero_severity aerod_view_min_severity(const aerod_view *req, const aerod_view *over);

/* The bit of a block's name ("summary", "at_mach", ...), or 0. */
unsigned aerod_block_find(const char *name, size_t len);
/* The block names, comma-separated, for messages. */
#define AEROD_BLOCK_NAMES                                                                       \
    "summary, vehicle, barrowman, extended, drag, stability, warnings, at_mach, uncertainty"

/* "a,b,c" (the query string's or the command line's form) into *blocks;
 * false for an unknown or empty name. */
bool aerod_block_list(const char *list, unsigned *blocks);

/* "info", "warning" or "error". */
bool aerod_severity_find(const char *name, aero_severity *out);

#endif
