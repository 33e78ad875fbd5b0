/* Linear and bilinear interpolation in the paper's tables (numeric/interp.h).
 * Every NULL pointer, including a clamp report, is an AERO_E_ARG: a caller
 * must always learn whether its input left the table. On an error nothing is
 * written. */
#include <math.h>

#include "numeric/interp.h"

aero_status aeroi_interp1(const aeroi_table1 *t, double x, double *out, aeroi_clamp *clamp)
{
    if (t == NULL || out == NULL || clamp == NULL || t->y == NULL || !aeroi_axis_ok(t->x, t->n, x))
        return AERO_E_ARG;
    double f;
    size_t i = aeroi_locate_in(t->x, t->n, aeroi_clamp_to(t->x, t->n, x, clamp), &f);
    *out = aeroi_lerp(t->y[i], t->y[i + 1], f);
    return AERO_OK;
}

static bool table2_ok(const aeroi_table2 *t, double x, double y, const aeroi_clamp *clamp_x,
                      const aeroi_clamp *clamp_y)
{
    return t != NULL && clamp_x != NULL && clamp_y != NULL && t->z != NULL &&
           aeroi_axis_ok(t->x, t->nx, x) && aeroi_axis_ok(t->y, t->ny, y);
}

aero_status aeroi_clamps2(const aeroi_table2 *t, double x, double y, aeroi_clamp *clamp_x,
                          aeroi_clamp *clamp_y)
{
    if (!table2_ok(t, x, y, clamp_x, clamp_y))
        return AERO_E_ARG;
    aeroi_clamp_to(t->x, t->nx, x, clamp_x);
    aeroi_clamp_to(t->y, t->ny, y, clamp_y);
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
