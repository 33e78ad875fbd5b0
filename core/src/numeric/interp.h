/* Linear interpolation in the paper's tables, in one and two dimensions.
 * An input outside a table is clamped to its edge and reported, so the caller
 * can turn it into an applicability warning: clamping is never silent. */
#ifndef AERO_INTERP_H
#define AERO_INTERP_H

#include <stdbool.h>
#include <stddef.h>
#include "aero/extended.h"   /* aero_table_pos: the setup holds positions */
#include "aero/status.h"

/* y(x) at n strictly increasing breakpoints. */
typedef struct {
    const char *source;   /* the paper's table and its ESDU sheet */
    size_t n;
    const double *x;
    const double *y;
} aeroi_table1;

/* z(x, y) on a grid: z[i * ny + j] at (x[i], y[j]), both axes strictly increasing. */
typedef struct {
    const char *source;
    size_t nx, ny;
    const double *x;
    const double *y;
    const double *z;
} aeroi_table2;

/* What happened on one axis. */
typedef struct {
    bool clamped;     /* the input was outside [lo, hi] and was moved to the edge */
    double input;     /* the value asked for */
    double lo, hi;    /* the table's extent on this axis */
} aeroi_clamp;

/* Interpolates t at x. Returns AERO_E_ARG, writing nothing, for any NULL
 * argument (the clamp report is required), a table with fewer than two
 * points, or a NaN input. */
aero_status aeroi_interp1(const aeroi_table1 *t, double x, double *out, aeroi_clamp *clamp);

/* Bilinear interpolation of t at (x, y); one clamp report per axis, both
 * required. Errors as aeroi_interp1. */
aero_status aeroi_interp2(const aeroi_table2 *t, double x, double y, double *out,
                          aeroi_clamp *clamp_x, aeroi_clamp *clamp_y);

/* The clamp reports aeroi_interp2 gives at (x, y), without interpolating:
 * for a value interpolated once whose clamps are reported at every use.
 * Errors as aeroi_interp2. */
aero_status aeroi_clamps2(const aeroi_table2 *t, double x, double y, aeroi_clamp *clamp_x,
                          aeroi_clamp *clamp_y);

/* v located on the axis x[0..n-1] (clamped into it, the clamp reported in
 * the position): what aeroi_interp2 finds on each axis. A NaN v or a short
 * axis gives a position that is not ok. */
aero_table_pos aeroi_locate(const double *x, size_t n, double v);

/* The bilinear value of t at positions located on its axes (aeroi_locate
 * on t->x and t->y, or on equal axes): bit for bit aeroi_interp2's. NaN
 * when a position is not ok. */
double aeroi_interp2_at(const aeroi_table2 *t, const aero_table_pos *x, const aero_table_pos *y);

#endif
