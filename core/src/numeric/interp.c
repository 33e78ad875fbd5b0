/* Linear and bilinear interpolation in the paper's tables (numeric/interp.h).
 * Every NULL pointer, including a clamp report, is an AERO_E_ARG: a caller
 * must always learn whether its input left the table. On an error nothing is
 * written. */
#include <math.h>

#include "numeric/interp.h"

static bool axis_ok(const double *x, size_t n, double v)
{
    return x != NULL && n >= 2 && !isnan(v);
}

/* v moved into [x[0], x[n-1]], with the report filled either way. */
static double clamp_to(const double *x, size_t n, double v, aeroi_clamp *c)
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
static size_t locate(const double *x, size_t n, double v, double *t)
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
static double lerp(double a, double b, double t) { return (1.0 - t) * a + t * b; }

aero_status aeroi_interp1(const aeroi_table1 *t, double x, double *out, aeroi_clamp *clamp)
{
    if (t == NULL || out == NULL || clamp == NULL || t->y == NULL || !axis_ok(t->x, t->n, x))
        return AERO_E_ARG;
    double f;
    size_t i = locate(t->x, t->n, clamp_to(t->x, t->n, x, clamp), &f);
    *out = lerp(t->y[i], t->y[i + 1], f);
    return AERO_OK;
}

static bool table2_ok(const aeroi_table2 *t, double x, double y, const aeroi_clamp *clamp_x,
                      const aeroi_clamp *clamp_y)
{
    return t != NULL && clamp_x != NULL && clamp_y != NULL && t->z != NULL &&
           axis_ok(t->x, t->nx, x) && axis_ok(t->y, t->ny, y);
}

aero_status aeroi_clamps2(const aeroi_table2 *t, double x, double y, aeroi_clamp *clamp_x,
                          aeroi_clamp *clamp_y)
{
    if (!table2_ok(t, x, y, clamp_x, clamp_y))
        return AERO_E_ARG;
    clamp_to(t->x, t->nx, x, clamp_x);
    clamp_to(t->y, t->ny, y, clamp_y);
    return AERO_OK;
}

aero_status aeroi_interp2(const aeroi_table2 *t, double x, double y, double *out,
                          aeroi_clamp *clamp_x, aeroi_clamp *clamp_y)
{
    if (out == NULL || !table2_ok(t, x, y, clamp_x, clamp_y))
        return AERO_E_ARG;
    aero_table_pos px = aeroi_locate(t->x, t->nx, x), py = aeroi_locate(t->y, t->ny, y);
    *clamp_x = (aeroi_clamp){px.clamped, px.input, px.lo, px.hi};
    *clamp_y = (aeroi_clamp){py.clamped, py.input, py.lo, py.hi};
    *out = aeroi_interp2_at(t, &px, &py);
    return AERO_OK;
}

aero_table_pos aeroi_locate(const double *x, size_t n, double v)
{
    aero_table_pos p = {.ok = false, .t = (double)NAN};
    if (!axis_ok(x, n, v))
        return p;
    aeroi_clamp c;
    double in = clamp_to(x, n, v, &c);
    p.ok = true;
    p.i = locate(x, n, in, &p.t);
    p.clamped = c.clamped;
    p.input = c.input;
    p.lo = c.lo;
    p.hi = c.hi;
    return p;
}

double aeroi_interp2_at(const aeroi_table2 *t, const aero_table_pos *x, const aero_table_pos *y)
{
    if (!x->ok || !y->ok)
        return (double)NAN;
    size_t j = y->i;
    const double *row0 = t->z + x->i * t->ny, *row1 = row0 + t->ny;
    double lower = lerp(row0[j], row1[j], x->t);          /* at y[j] */
    double upper = lerp(row0[j + 1], row1[j + 1], x->t);  /* at y[j + 1] */
    return lerp(lower, upper, y->t);
}
