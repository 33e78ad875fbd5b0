/* The extended method at one Mach number: every component's CN_alpha0 and
 * CP, the totals of equ. 4.8 with 5.7, and their tolerances (section 8). */
#include <math.h>

#include "aero/extended.h"
#include "ext_fins.h"
#include "tables.h"

/* Section 8's bands. */
#define TOL_89008_CNA 0.10     /* forebody and viscous terms */
#define TOL_89008_CP_L 0.05    /* of vehicle length */
#define TOL_89014_CN 0.15      /* crossflow */
#define TOL_87033_CNA 0.10     /* boat-tail; its CP band is unknown */
#define TOL_FIN_CNA 0.15       /* ESDU 93034 and 90013 */
#define TOL_FIN_CP_SUB 0.03    /* root chords, ESDU 95022 */
#define TOL_FIN_CP_SUP 0.05    /* root chords, ESDU 90013 */

static aero_ext_component comp(aero_ext_kind k, size_t index, double cn, double cp, double tol_cn,
                               double tol_cp)
{
    aero_ext_component c = {k, index, cn, cp, tol_cn, tol_cp};
    return c;
}

/* Forebody inviscid CN_alpha0 (ESDU 89008 table) and CP (ESDU 89009 table);
 * a nose other than the tangent ogive keeps its Barrowman CP scaled by the
 * table's Mach variation (issue: tangent-ogive Mach variation). */
static aero_ext_component forebody(const aero_extended_setup *s, const aero_vehicle *v,
                                   double mach, aero_lookup_ctx *c)
{
    double f = s->nose_fineness, dn = v->nose.diameter;
    c->part = AERO_PART_NOSE;
    c->field = AERO_FIELD_LENGTH;
    double cna = aero_lookup2(&AERO_T_FOREBODY_CNA, mach, "Mach", f, "L_N/d", c) * s->nose_area_ratio;
    double cp_cal = aero_lookup2(&AERO_T_FOREBODY_CP, mach, "Mach", f, "L_N/d", c);
    double cp = cp_cal * dn;
    if (!s->nose_tangent_ogive) {
        double cp0 = aero_lookup2(&AERO_T_FOREBODY_CP, 0.0, "Mach", f, "L_N/d", c);
        cp = s->nose_barrowman_cp * cp_cal / cp0;
    }
    return comp(AERO_EXT_FOREBODY, 0, cna, cp, TOL_89008_CNA, TOL_89008_CP_L * s->length);
}

/* Crossflow CN_alpha0 = 4/pi (L/d) C_PL (dC_NC/dalpha) (3.17), CP 3.28. */
static aero_ext_component crossflow(const aero_extended_setup *s, double mach, aero_lookup_ctx *c)
{
    c->part = AERO_PART_VEHICLE;
    c->field = AERO_FIELD_BODY;
    double dcnc = aero_lookup1(&AERO_T_DCNC_DALPHA, mach, "Mach", c);
    double cna = 4.0 / 3.14159265358979323846 * s->length / s->d * s->c_pl * dcnc;
    return comp(AERO_EXT_CROSSFLOW, 0, cna, s->crossflow_cp, TOL_89014_CN, TOL_89008_CP_L * s->length);
}

/* Boat-tail CN_alpha0: 3.10 subsonic, 3.33 with A of 3.34 supersonic (ESDU
 * 87033), on the boat-tail's fore diameter then on the reference area; CP 3.14. */
static double boattail_cna(const aero_extended_setup *s, const aero_vehicle *v, double mach)
{
    double q = s->boattail_ratio, lt = s->boattail_lt_d;
    double cna;
    if (mach <= 1.0) {
        cna = -2.0 * (1.0 - q * q);
    } else {
        double A = -1.3 * lt * lt + 6.35 * lt - 7.85;
        cna = (1.0 - q * q) * (-0.6 - 1.4 * exp(A * pow(mach - 1.0, 0.8)));
    }
    double df = v->body[s->boattail_body].fore_diameter / s->d;
    return cna * df * df;
}

/* Viscous corrections of ESDU 89008 at the body Reynolds number: 8 delta* / d
 * (5.2) and 4 C_F L/d (5.3), both acting at L/2. */
static void viscous(const aero_extended_setup *s, double mach, double *cna_disp, double *cna_fric,
                    double *reynolds, aero_lookup_ctx *c, aero_notes *notes)
{
    double re_m = 0.0;
    aero_reynolds_per_metre(&s->air, mach, &re_m);
    double re = re_m * s->length;
    *reynolds = re;
    c->part = AERO_PART_VEHICLE;
    c->field = AERO_FIELD_BODY;
    c->notes = notes;
    /* At Mach 0 there is no flow and no boundary layer: 5.2 and 5.3 are zero. */
    if (!(re > 0.0)) {
        *cna_disp = *cna_fric = 0.0;
        return;
    }
    aero_check_range(AERO_NOTE_REYNOLDS_RANGE, AERO_WARNING, "ESDU 89008", "Re_L", re, 1e5, 1e9, c);
    double lre = log10(re);
    double dstar = aero_lookup2(&AERO_T_DELTA_STAR, mach, "Mach", lre, "log10 Re_L", c) * 1e-3 * s->length;
    double cf = aero_lookup2(&AERO_T_CF, mach, "Mach", lre, "log10 Re_L", c) * 1e-3;
    *cna_disp = 8.0 * dstar / s->d;
    *cna_fric = 4.0 * cf * s->length / s->d;
}

/* Totals of equ. 4.8, with the viscous terms as 5.7 unless inviscid. */
static void totals(const aero_extended_point *p, bool inviscid, double *cn, double *cp)
{
    double sum = 0.0, mom = 0.0;
    for (size_t i = 0; i < p->n; ++i) {
        const aero_ext_component *c = &p->c[i];
        if (inviscid && (c->kind == AERO_EXT_VISCOUS_DISPLACEMENT || c->kind == AERO_EXT_VISCOUS_FRICTION))
            continue;
        sum += c->cn_alpha;
        mom += c->cn_alpha * c->cp;
    }
    *cn = sum;
    *cp = mom / sum;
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

aero_status aero_extended_at_mach(const aero_extended_setup *s, const aero_vehicle *v,
                                  double mach, aero_extended_point *out, aero_notes *notes)
{
    if (!s || !v || !out || !(mach >= 0.0 && mach <= 10.0))
        return AERO_E_ARG;
    aero_lookup_ctx c = {notes, AERO_PART_VEHICLE, 0, AERO_FIELD_NONE, mach, false, 0.0};
    aero_ext_component *k = out->c;
    size_t n = 0;
    out->mach = mach;

    k[n++] = forebody(s, v, mach, &c);
    k[n++] = crossflow(s, mach, &c);
    double cd, cf;
    viscous(s, mach, &cd, &cf, &out->reynolds, &c, notes);
    k[n++] = comp(AERO_EXT_VISCOUS_DISPLACEMENT, 0, cd, 0.5 * s->length, TOL_89008_CNA,
                  TOL_89008_CP_L * s->length);
    k[n++] = comp(AERO_EXT_VISCOUS_FRICTION, 0, cf, 0.5 * s->length, TOL_89008_CNA,
                  TOL_89008_CP_L * s->length);

    for (size_t i = 0; i < s->n_fin_sets; ++i) {
        const aero_ext_fin *f = &s->fins[i];
        c.part = AERO_PART_FIN_SET;
        c.index = i;
        c.field = AERO_FIELD_NONE;
        double raw = aero_ext_fin_raw_cna(s, i, mach, &c);
        double fins = raw * f->area_ratio * f->roll_factor;    /* 3.35 */
        double kbt = aero_ext_k_bt(s, i, mach, raw, &c);
        out->k_bt[i] = kbt;
        double cp_tol = (mach < 1.0 ? TOL_FIN_CP_SUB : TOL_FIN_CP_SUP) * f->root_chord;
        k[n++] = comp(AERO_EXT_FIN_SET, i, f->k_tb * fins, aero_ext_fin_cp(s, i, mach, 0.0, &c),
                      TOL_FIN_CNA, cp_tol);                     /* 3.36 */
        k[n++] = comp(AERO_EXT_CARRY_OVER, i, kbt * fins, aero_ext_carry_cp(s, i, mach, &c), NAN,
                      NAN);                                     /* 3.38 */
    }
    if (s->has_boattail)
        k[n++] = comp(AERO_EXT_BOATTAIL, 0, boattail_cna(s, v, mach), s->boattail_cp,
                      TOL_87033_CNA, NAN);
    for (size_t i = 0; i < s->n_transitions; ++i)
        k[n++] = comp(AERO_EXT_TRANSITION, i, s->transition[i].cn_alpha, s->transition[i].cp, NAN,
                      NAN);
    out->n = n;

    /* Mach ranges of the sheets (section 8) and the transonic CP caveat. */
    c.part = AERO_PART_VEHICLE;
    c.field = AERO_FIELD_NONE;
    aero_check_range(AERO_NOTE_MACH_RANGE, AERO_WARNING, "ESDU 89008", "Mach", mach, 0.0, 5.0, &c);
    aero_check_range(AERO_NOTE_MACH_RANGE, AERO_WARNING, "ESDU 89014", "Mach", mach, 0.0, 4.5, &c);
    if (mach > 0.8 && mach < 1.2)
        aero_note_at(AERO_NOTE_TRANSONIC_CP, AERO_INFO, "ESDU 89008", "Mach", mach, 0.8, 1.2, &c);
    for (size_t i = 0; i < s->n_fin_sets && mach > 1.0; ++i) {
        c.part = AERO_PART_FIN_SET;
        c.index = i;
        aero_note_at(AERO_NOTE_CARRY_OVER_ASPIRE_DATA, AERO_INFO, "ESDU 91007/92024", "Mach",
                     mach, 0.0, 1.0, &c);
    }

    totals(out, false, &out->cn_alpha, &out->cp);
    totals(out, true, &out->cn_alpha_inviscid, &out->cp_inviscid);
    if (!(out->cn_alpha > 0.0) || !(out->cn_alpha_inviscid > 0.0))
        return AERO_E_DEGENERATE;
    total_tolerances(out);
    aero_margin none = {false, 0.0, 0.0};
    const aero_mass *m = &v->mass;
    out->margin = m->has_cg ? aero_margin_of(out->cp, m->cg, s->d, s->length) : none;
    out->margin_burnout = m->has_cg_burnout ? aero_margin_of(out->cp, m->cg_burnout, s->d, s->length) : none;
    out->margin_inviscid = m->has_cg ? aero_margin_of(out->cp_inviscid, m->cg, s->d, s->length) : none;
    return AERO_OK;
}
