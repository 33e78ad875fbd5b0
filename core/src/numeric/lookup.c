#include "numeric/lookup.h"

#include <math.h>

#include "model/model.h"

const char AEROI_P_MACH[] = "Mach";
const char AEROI_P_ALPHA[] = "alpha_deg";

static aero_axis axis_of(const char *param)
{
    return param == AEROI_P_MACH    ? AERO_AXIS_MACH
           : param == AEROI_P_ALPHA ? AERO_AXIS_ALPHA
                                    : AERO_AXIS_NONE;
}

/* A clamp is reported at the lookup's place (with its Mach number, if any). */
static void clamp_note(const char *source, const char *param, const aeroi_clamp *cl,
                       const aeroi_lookup_ctx *c)
{
    if (cl->clamped)
        aeroi_note_at(AERO_D_TABLE_CLAMPED, AERO_WARNING, source, param, cl->input, cl->lo, cl->hi,
                      c);
}

double aeroi_lookup1(const aeroi_table1 *t, double x, const char *param, const aeroi_lookup_ctx *c)
{
    double y = (double)NAN;
    aeroi_clamp cl;
    if (aeroi_interp1(t, x, &y, &cl) != AERO_OK)
        return (double)NAN;
    clamp_note(t->source, param, &cl, c);
    return y;
}

double aeroi_lookup2(const aeroi_table2 *t, double x, const char *param_x, double y,
                     const char *param_y, const aeroi_lookup_ctx *c)
{
    double z = (double)NAN;
    aeroi_clamp cx, cy;
    if (aeroi_interp2(t, x, y, &z, &cx, &cy) != AERO_OK)
        return (double)NAN;
    clamp_note(t->source, param_x, &cx, c);
    clamp_note(t->source, param_y, &cy, c);
    return z;
}

double aeroi_lookup2_value(const aeroi_table2 *t, double x, double y)
{
    double z = (double)NAN;
    aeroi_clamp cx, cy;
    return aeroi_interp2(t, x, y, &z, &cx, &cy) == AERO_OK ? z : (double)NAN;
}

void aeroi_lookup2_notes(const aeroi_table2 *t, double x, const char *param_x, double y,
                         const char *param_y, const aeroi_lookup_ctx *c)
{
    aeroi_clamp cx, cy;
    if (aeroi_clamps2(t, x, y, &cx, &cy) != AERO_OK)
        return;
    clamp_note(t->source, param_x, &cx, c);
    clamp_note(t->source, param_y, &cy, c);
}

/* A position's clamp, noted as clamp_note notes a clamp report. */
static void pos_note(const char *source, const char *param, const aero_table_pos *p,
                     const aeroi_lookup_ctx *c)
{
    if (p->clamped)
        aeroi_note_at(AERO_D_TABLE_CLAMPED, AERO_WARNING, source, param, p->input, p->lo, p->hi, c);
}

void aeroi_lookup2_at_notes(const aeroi_table2 *t, const aero_table_pos *x, const char *param_x,
                            const aero_table_pos *y, const char *param_y, const aeroi_lookup_ctx *c)
{
    if (!x->ok || !y->ok)
        return;
    pos_note(t->source, param_x, x, c);
    pos_note(t->source, param_y, y, c);
}

void aeroi_check_range(aero_code code, aero_severity sev, const char *source, const char *param,
                       double value, double lo, double hi, const aeroi_lookup_ctx *c)
{
    if (!(value >= lo && value <= hi))
        aeroi_note_at(code, sev, source, param, value, lo, hi, c);
}

static aero_diag note(aero_code code, aero_severity sev, aero_part part, size_t index,
                      aero_field field, const char *source, const char *param, double value,
                      double lo, double hi)
{
    aero_path at = {.part = part, .index = index, .field = field};
    aero_diag d = aero_diag_make(code, sev, at);
    d.axis = axis_of(param);
    d.source = source;
    d.parameter = param;
    d.value = value;
    d.lo = lo;
    d.hi = hi;
    return d;
}

void aeroi_note_at(aero_code code, aero_severity sev, const char *source, const char *param,
                   double value, double lo, double hi, const aeroi_lookup_ctx *c)
{
    aero_path at = {.part = c->part, .index = c->index, .field = c->field};
    if (!c->diags || aeroi_diag_merge(c->diags, code, at, source, param, value, lo, hi))
        return;   /* no sink, or a repeat: nothing to build */
    aero_diag d = note(code, sev, c->part, c->index, c->field, source, param, value, lo, hi);
    d.has_mach = c->mach >= 0.0;
    d.mach = c->mach;
    d.has_alpha = c->has_alpha;
    d.alpha_deg = c->alpha_deg;
    aero_diag_add(c->diags, &d);
}

void aeroi_note_put(aero_diags *sink, aero_code code, aero_severity severity, aero_part part,
                    size_t index, aero_field field, const char *source, const char *parameter,
                    double value, double lo, double hi)
{
    if (!sink)
        return;   /* a preparation run for the uncertainty's perturbed cases wants none */
    aero_diag d = note(code, severity, part, index, field, source, parameter, value, lo, hi);
    aero_diag_add(sink, &d);
}
