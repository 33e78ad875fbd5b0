/* Linear interpolation in the paper's tables, in one and two dimensions.
 * An input outside a table is clamped to its edge and reported, so the caller
 * can turn it into an applicability warning: clamping is never silent. */
#ifndef AERO_INTERP_H
#define AERO_INTERP_H

#include <math.h>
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

/* The rest is inline: the extended method locates and interpolates some
 * 300 times a vehicle, and a call's overhead was a third of each. The
 * aeroi_*_in helpers are the routines' parts, shared with interp.c. */

static inline bool aeroi_axis_ok(const double *x, size_t n, double v)
{
    return x != NULL && n >= 2 && !isnan(v);
}

/* v moved into [x[0], x[n-1]], with the report filled either way. */
static inline double aeroi_clamp_to(const double *x, size_t n, double v, aeroi_clamp *c)
{
    c->input = v;
    c->lo = x[0];
    c->hi = x[n - 1];
    c->clamped = v < c->lo || v > c->hi;
    return v < c->lo ? c->lo : v > c->hi ? c->hi : v;
}

/* The interval [x[i], x[i+1]] holding v (x[0] <= v <= x[n-1]) and v's
 * fraction t of it. A breakpoint starts its interval (t = 0), the last one
 * ends the last interval (t = 1), so breakpoints come back exactly. The
 * search halves the candidates [lo, lo + len) without a branch on the data
 * (a conditional move): a table's lookups land anywhere along it, so a
 * branching search mispredicts about half its steps. */
static inline size_t aeroi_locate_in(const double *x, size_t n, double v, double *t)
{
    size_t lo = 0, len = n - 1;   /* i = the last of 0 .. n-2 with x[i] <= v */
    while (len > 1) {
        size_t half = len / 2;
        lo = x[lo + half] <= v ? lo + half : lo;
        len -= half;
    }
    *t = (v - x[lo]) / (x[lo + 1] - x[lo]);
    return lo;
}

/* (1 - t) a + t b is exactly a at t = 0 and exactly b at t = 1, which keeps
 * the interpolant continuous at every breakpoint. */
static inline double aeroi_lerp(double a, double b, double t) { return (1.0 - t) * a + t * b; }

/* v located on the axis x[0..n-1] (clamped into it, the clamp reported in
 * the position): what aeroi_interp2 finds on each axis. A NaN v or a short
 * axis gives a position that is not ok. */
static inline aero_table_pos aeroi_locate(const double *x, size_t n, double v)
{
    aero_table_pos p = {.ok = false, .t = (double)NAN};
    if (!aeroi_axis_ok(x, n, v))
        return p;
    aeroi_clamp c;
    double in = aeroi_clamp_to(x, n, v, &c);
    p.ok = true;
    p.i = aeroi_locate_in(x, n, in, &p.t);
    p.clamped = c.clamped;
    p.input = c.input;
    p.lo = c.lo;
    p.hi = c.hi;
    return p;
}

/* The bilinear value of t at positions located on its axes (aeroi_locate
 * on t->x and t->y, or on equal axes): bit for bit aeroi_interp2's. NaN
 * when a position is not ok. */
static inline double aeroi_interp2_at(const aeroi_table2 *t, const aero_table_pos *x,
                                      const aero_table_pos *y)
{
    if (!x->ok || !y->ok)
        return (double)NAN;
    size_t j = y->i;
    const double *row0 = t->z + x->i * t->ny, *row1 = row0 + t->ny;
    double lower = aeroi_lerp(row0[j], row1[j], x->t);           /* at y[j] */
    double upper = aeroi_lerp(row0[j + 1], row1[j + 1], x->t);   /* at y[j + 1] */
    return aeroi_lerp(lower, upper, y->t);
}

#endif
