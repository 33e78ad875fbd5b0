/* The paper's extended method: the components' terms at one Mach number
 * summed by equ. 4.8 with 5.7, with section 8's tolerances; and the normal
 * force at angle of attack, low subsonic, where the paper's data lie. */
#include <math.h>
#include <string.h>

#include "aero/constants.h"
#include "components/components.h"
#include "methods/extended_cp.h"

void aeroi_extended_prepare_body(const aero_prepared *p, aero_extended_setup *s, aero_diags *notes)
{
    const aero_vehicle *v = &p->c.vehicle;
    const aero_geometry *g = &p->geometry;
    memset(s, 0, sizeof *s);
    s->air = p->air;
    s->alpha_mach = p->c.conditions.alpha_mach;
    s->variant = p->c.conditions.variant;
    s->length = g->length;
    s->d = g->reference_diameter;
    s->area = g->reference_area;
    aeroi_forebody_prepare(v, g, s);
    aeroi_boattail_prepare(v, g, s, notes);
    aeroi_body_prepare(v, g, s);
}

aero_status aero_extended_prepare(const aero_prepared *p, aero_extended_setup *s, aero_diags *notes)
{
    if (!p || !s)
        return AERO_E_ARG;
    const aero_vehicle *v = &p->c.vehicle;
    const aero_geometry *g = &p->geometry;
    aeroi_extended_prepare_body(p, s, notes);
    aeroi_transitions_prepare(v, g, s, notes);
    aeroi_fins_prepare(v, g, s, notes);
    aeroi_forebody_applicability(s, notes);
    aeroi_body_applicability(v, s, notes);
    aeroi_forebody_shape_note(s, notes);
    aeroi_viscous_note(notes);
    return AERO_OK;
}

/* The sums of equ. 4.8: with the viscous terms as 5.7, and without them
 * (inviscid). Each sum adds its terms in the components' order. */
typedef struct {
    double sum, mom, sum_i, mom_i;
} sums;

static void add_term(sums *t, const aero_ext_component *c)
{
    t->sum += c->cn_alpha;
    t->mom += c->cn_alpha * c->cp;
    if (c->kind != AERO_EXT_VISCOUS_DISPLACEMENT && c->kind != AERO_EXT_VISCOUS_FRICTION) {
        t->sum_i += c->cn_alpha;
        t->mom_i += c->cn_alpha * c->cp;
    }
}

/* Both totals in one pass. */
static void totals(aero_extended_point *p)
{
    sums t = {0.0, 0.0, 0.0, 0.0};
    for (size_t i = 0; i < p->n; ++i)
        add_term(&t, &p->c[i]);
    p->cn_alpha = t.sum;
    p->cp = t.mom / t.sum;
    p->cn_alpha_inviscid = t.sum_i;
    p->cp_inviscid = t.mom_i / t.sum_i;
}

/* A point's CP from its sums, as aero_extended_at_mach gives it or fails. */
static aero_status cp_of(const sums *t, double *cp)
{
    if (!(t->sum > 0.0) || !(t->sum_i > 0.0))
        return AERO_E_DEGENERATE;
    *cp = t->mom / t->sum;
    return AERO_OK;
}

/* Worst-case bands of the totals: the CN_alpha band is the sum of the
 * components' absolute bands; the CP band adds each component's CP band
 * weighted by its share and the moment its CN_alpha band could shift. */
static void total_tolerances(aero_extended_point *p)
{
    double dcn = 0.0, dcp = 0.0, cn = p->cn_alpha;
    for (size_t i = 0; i < p->n; ++i) {
        const aero_ext_component *c = &p->c[i];
        double a = fabs(c->cn_alpha);
        if (isfinite(c->cn_alpha_tolerance)) {
            dcn += a * c->cn_alpha_tolerance;
            dcp += a * c->cn_alpha_tolerance * fabs(c->cp - p->cp) / cn;
        }
        if (isfinite(c->cp_tolerance))
            dcp += a / cn * c->cp_tolerance;
    }
    p->cn_alpha_tolerance = dcn / cn;
    p->cp_tolerance = dcp;
}

/* Fin set i's own lift and its carry-over onto the body (3.36, 3.38) into
 * k[0] and k[1], with K_B(T). */
static void fin_terms(const aero_extended_setup *s, size_t i, double mach, aero_ext_component k[2],
                      double *k_bt, aeroi_lookup_ctx *c)
{
    const aero_ext_fin *f = &s->fins[i];
    c->part = AERO_PART_FIN_SET;
    c->index = i;
    c->field = AERO_FIELD_NONE;
    double raw = aeroi_fin_raw_cna(s, i, mach, c);
    double fins = aeroi_fin_lift(f, raw);
    double kbt = aeroi_k_bt(s, i, mach, raw, c);
    *k_bt = kbt;
    double cp_tol = (mach < 1.0 ? AEROI_TOL_FIN_CP_SUB : AEROI_TOL_FIN_CP_SUP) * f->root_chord;
    k[0] = aeroi_ext_term(AERO_EXT_FIN_SET, i, f->k_tb * fins, aeroi_fin_cp(s, i, mach, 0.0, c),
                          AEROI_TOL_FIN_CNA, cp_tol);
    k[1] = aeroi_ext_term(AERO_EXT_CARRY_OVER, i, kbt * fins, aeroi_carry_over_cp(s, i, mach, c),
                          (double)NAN, (double)NAN);
}

/* Every component's term at the Mach into out (c's place and notes). */
static void components(const aero_extended_setup *s, double mach, aero_extended_point *out,
                       aeroi_lookup_ctx *c)
{
    size_t n = 0;
    out->mach = mach;
    out->c[n++] = aeroi_forebody_at_mach(s, mach, c);
    out->c[n++] = aeroi_crossflow_at_mach(s, mach, c);
    aeroi_viscous_at_mach(s, mach, &out->c[n], &out->reynolds, c);
    n += 2;
    for (size_t i = 0; i < s->n_fin_sets; ++i, n += 2)
        fin_terms(s, i, mach, &out->c[n], &out->k_bt[i], c);
    if (s->has_boattail)
        out->c[n++] = aeroi_boattail_at_mach(s, mach);
    for (size_t i = 0; i < s->n_transitions; ++i)
        out->c[n++] = aeroi_transition_at_mach(s, i);
    out->n = n;
}

/* The Mach ranges of the sheets (section 8) and the transonic caveats. */
static void mach_notes(const aero_extended_setup *s, double mach, aeroi_lookup_ctx *c)
{
    c->part = AERO_PART_VEHICLE;
    c->field = AERO_FIELD_NONE;
    aeroi_check_range(AERO_D_MACH_RANGE, AERO_WARNING, "ESDU 89008", AEROI_P_MACH, mach, 0.0, 5.0,
                      c);
    aeroi_check_range(AERO_D_MACH_RANGE, AERO_WARNING, "ESDU 89014", AEROI_P_MACH, mach, 0.0, 4.5,
                      c);
    if (mach > 0.8 && mach < 1.2)
        aeroi_note_at(AERO_D_TRANSONIC_CP, AERO_INFO, "ESDU 89008", AEROI_P_MACH, mach, 0.8, 1.2,
                      c);
    for (size_t i = 0; i < s->n_fin_sets && mach > 1.0; ++i) {
        c->part = AERO_PART_FIN_SET;
        c->index = i;
        aeroi_note_at(AERO_D_CARRY_OVER_ASPIRE_DATA, AERO_INFO, "ESDU 91007/92024", AEROI_P_MACH,
                      mach, 0.0, 1.0, c);
    }
}

static aero_margin margin_at(double cp, bool has_cg, double cg, const aero_extended_setup *s)
{
    aero_margin none = {false, 0.0, 0.0};
    return has_cg ? aero_margin_of(cp, cg, s->d, s->length) : none;
}

aero_status aero_extended_at_mach(const aero_extended_setup *s, const aero_prepared *p, double mach,
                                  aero_extended_point *out, aero_diags *notes)
{
    if (!s || !p || !out || !(mach >= 0.0 && mach <= AERO_LIMIT_MACH))
        return AERO_E_ARG;
    aeroi_lookup_ctx c = {notes, AERO_PART_VEHICLE, 0, AERO_FIELD_NONE, mach, false, 0.0};
    components(s, mach, out, &c);
    mach_notes(s, mach, &c);

    totals(out);
    if (!(out->cn_alpha > 0.0) || !(out->cn_alpha_inviscid > 0.0))
        return AERO_E_DEGENERATE;
    total_tolerances(out);
    const aero_mass *m = &p->c.vehicle.mass;
    out->margin = margin_at(out->cp, m->has_cg, m->cg, s);
    out->margin_burnout = margin_at(out->cp, m->has_cg_burnout, m->cg_burnout, s);
    out->margin_inviscid = margin_at(out->cp_inviscid, m->has_cg, m->cg, s);
    return AERO_OK;
}

aero_status aeroi_extended_cp(const aero_extended_setup *s, double mach,
                              aero_extended_point *scratch, double *cp)
{
    aeroi_lookup_ctx c = {NULL, AERO_PART_VEHICLE, 0, AERO_FIELD_NONE, mach, false, 0.0};
    components(s, mach, scratch, &c);
    sums t = {0.0, 0.0, 0.0, 0.0};
    for (size_t i = 0; i < scratch->n; ++i)
        add_term(&t, &scratch->c[i]);
    return cp_of(&t, cp);
}

aero_status aeroi_extended_cp_nose(const aero_extended_setup *s, const aero_extended_point *base,
                                   double shift, double *cp)
{
    aeroi_lookup_ctx c = {NULL, AERO_PART_VEHICLE, 0, AERO_FIELD_NONE, base->mach, false, 0.0};
    aero_ext_component body[4];
    double reynolds;
    body[0] = aeroi_forebody_at_mach(s, base->mach, &c);
    body[1] = aeroi_crossflow_at_mach(s, base->mach, &c);
    aeroi_viscous_at_mach(s, base->mach, &body[2], &reynolds, &c);
    sums t = {0.0, 0.0, 0.0, 0.0};
    for (size_t i = 0; i < base->n; ++i) {
        aero_ext_component k = base->c[i];
        switch (k.kind) {
        case AERO_EXT_FOREBODY: k = body[0]; break;
        case AERO_EXT_CROSSFLOW: k = body[1]; break;
        case AERO_EXT_VISCOUS_DISPLACEMENT: k = body[2]; break;
        case AERO_EXT_VISCOUS_FRICTION: k = body[3]; break;
        default: k.cp += shift; break;   /* aft of the nose: moved with it */
        }
        add_term(&t, &k);
    }
    return cp_of(&t, cp);
}

aero_status aeroi_extended_cp_fins(const aero_extended_setup *s, const aero_extended_point *base,
                                   double *cp)
{
    aeroi_lookup_ctx c = {NULL, AERO_PART_VEHICLE, 0, AERO_FIELD_NONE, base->mach, false, 0.0};
    sums t = {0.0, 0.0, 0.0, 0.0};
    aero_ext_component fin[2];
    double k_bt;
    for (size_t i = 0; i < base->n; ++i) {
        const aero_ext_component *k = &base->c[i];
        /* a fin set's term comes first, its carry-over's next */
        if (k->kind == AERO_EXT_FIN_SET) {
            fin_terms(s, k->index, base->mach, fin, &k_bt, &c);
            k = &fin[0];
        } else if (k->kind == AERO_EXT_CARRY_OVER) {
            k = &fin[1];
        }
        add_term(&t, k);
    }
    return cp_of(&t, cp);
}

/* One component's normal force at the angle, from its zero-angle term k
 * of the base point. */
static aero_alpha_component component_at_alpha(const aero_extended_setup *s,
                                               const aero_extended_point *base,
                                               const aeroi_angle *a, const aero_ext_component *k,
                                               aeroi_lookup_ctx *c)
{
    aero_alpha_component out = {k->kind, k->index, 0.0, k->cp};
    switch (k->kind) {
    case AERO_EXT_FOREBODY:               /* 3.15; CP fixed with angle, 3.27 */
    case AERO_EXT_VISCOUS_DISPLACEMENT:   /* 5.4 */
    case AERO_EXT_VISCOUS_FRICTION:
    case AERO_EXT_TRANSITION: out.cn = k->cn_alpha * (a->sin_a * a->cos_a); break;
    case AERO_EXT_CROSSFLOW: /* 3.16; CP 3.28 */ out.cn = aeroi_crossflow_cn(s, a, c); break;
    case AERO_EXT_BOATTAIL: out.cn = aeroi_boattail_cn(s, k->cn_alpha, a); break;
    case AERO_EXT_FIN_SET:
    case AERO_EXT_CARRY_OVER: {
        const aero_ext_fin *f = &s->fins[k->index];
        c->part = AERO_PART_FIN_SET;
        c->index = k->index;
        double fins = aeroi_fin_lift(f, aeroi_fin_raw_cn(s, k->index, a, c));
        if (k->kind == AERO_EXT_FIN_SET) {
            out.cn = f->k_tb * fins;                                            /* 3.37 */
            out.cp = aeroi_fin_cp(s, k->index, s->alpha_mach, fabs(a->deg), c);
        } else {
            out.cn = base->k_bt[k->index] * fins;                               /* 3.39 */
        }
        c->part = AERO_PART_VEHICLE;
        break;
    }
    }
    return out;
}

aero_status aero_extended_at_alpha(const aero_extended_setup *s, const aero_prepared *p,
                                   const aero_extended_point *base, double alpha,
                                   aero_extended_alpha_point *out, aero_diags *notes)
{
    if (!s || !p || !base || !out || !(fabs(alpha) <= 0.5 * AERO_PI) || base->mach != s->alpha_mach)
        return AERO_E_ARG;
    out->alpha = alpha;
    out->n = base->n;
    /* At zero angle every C_N is zero and the CP is their limit: evaluate the
     * same formulas at a vanishing angle, so the CP is continuous in alpha.
     * (It differs a little from the Mach sweep's CP, which uses the dC_NC/da
     * table of 3.17 where the angle formulas use the C_NC table.) */
    bool zero = fabs(alpha) < 1e-9;
    double eval = zero ? 1e-7 : alpha;
    aeroi_angle a = {alpha, sin(eval), cos(eval), eval * 180.0 / AERO_PI};
    aeroi_lookup_ctx c = {notes, AERO_PART_VEHICLE,      0, AERO_FIELD_NONE, s->alpha_mach,
                          true,  alpha * 180.0 / AERO_PI};
    double sum = 0.0, mom = 0.0;
    for (size_t i = 0; i < base->n; ++i) {
        aero_alpha_component k = component_at_alpha(s, base, &a, &base->c[i], &c);
        sum += k.cn;
        mom += k.cn * k.cp;
        if (zero)
            k.cn = 0.0;
        out->c[i] = k;
    }
    out->cn = zero ? 0.0 : sum;
    if (!(fabs(sum) > 0.0))
        return AERO_E_DEGENERATE;
    out->cp = mom / sum;
    const aero_mass *m = &p->c.vehicle.mass;
    out->margin = margin_at(out->cp, m->has_cg, m->cg, s);
    out->margin_burnout = margin_at(out->cp, m->has_cg_burnout, m->cg_burnout, s);
    return AERO_OK;
}
