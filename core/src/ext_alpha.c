/* The extended method at angle of attack, low subsonic (Mach <= 0.5, where
 * the paper's data lie): normal force and CP per component, CP and margin. */
#include <math.h>

#include "aero/extended.h"
#include "ext_fins.h"
#include "tables.h"

#define PI 3.14159265358979323846

/* The Aspire fin's CN at |alpha| (two fins' area), with the sign of alpha:
 * ESDU 93034 fig. 1 as tabulated in the paper. */
static double aspire_cn(double alpha_deg, const aero_lookup_ctx *c)
{
    double cn = aero_lookup1(&AERO_T_ASPIRE_FIN_CN_ALPHA, fabs(alpha_deg), "alpha_deg", c);
    return alpha_deg < 0.0 ? -cn : cn;
}

aero_status aero_extended_at_alpha(const aero_extended_setup *s, const aero_vehicle *v,
                                   const aero_extended_point *base, double alpha,
                                   aero_extended_alpha_point *out, aero_notes *notes)
{
    if (!s || !v || !base || !out || !(fabs(alpha) <= 0.5 * PI) || base->mach != s->alpha_mach)
        return AERO_E_ARG;
    const aero_extended_point z = *base;
    out->alpha = alpha;
    out->n = z.n;
    /* At zero angle every C_N is zero and the CP is their limit: evaluate the
     * same formulas at a vanishing angle, so the CP is continuous in alpha.
     * (It differs a little from the Mach sweep's CP, which uses the dC_NC/da
     * table of 3.17 where the angle formulas use the C_NC table.) */
    bool zero = fabs(alpha) < 1e-9;
    double eval = zero ? 1e-7 : alpha;
    double deg = eval * 180.0 / PI, sa = sin(eval), ca = cos(eval);
    aero_lookup_ctx c = {notes, AERO_PART_VEHICLE, 0, AERO_FIELD_NONE, s->alpha_mach, true,
                         alpha * 180.0 / PI};
    double sum = 0.0, mom = 0.0;
    for (size_t i = 0; i < z.n; ++i) {
        aero_ext_component k = z.c[i];
        switch (k.kind) {
        case AERO_EXT_FOREBODY:               /* 3.15; CP fixed with angle, 3.27 */
        case AERO_EXT_VISCOUS_DISPLACEMENT:   /* 5.4 */
        case AERO_EXT_VISCOUS_FRICTION:
        case AERO_EXT_TRANSITION:
            k.cn_alpha *= sa * ca;
            break;
        case AERO_EXT_CROSSFLOW: {            /* 3.16, odd in alpha; CP 3.28 */
            double cnc = aero_lookup1(&AERO_T_CNC_ALPHA, fabs(deg), "alpha_deg", &c);
            k.cn_alpha = 4.0 / PI * s->length / s->d * (alpha < 0.0 ? -cnc : cnc) * s->c_pl;
            break;
        }
        case AERO_EXT_BOATTAIL: {
            /* 3.32 with sin^0.6 on |alpha| (sign from sin alpha), plus the
             * viscous crossflow 5.5/5.6 made odd in alpha (the paper's last
             * paragraph there). */
            double df = v->body[s->boattail_body].fore_diameter / s->d;
            k.cn_alpha = k.cn_alpha * sa * ca * (1.0 - pow(fabs(sa), 0.6)) +
                         s->boattail_cdc * sa * fabs(sa) * df * df;
            break;
        }
        case AERO_EXT_FIN_SET:
        case AERO_EXT_CARRY_OVER: {
            const aero_ext_fin *f = &s->fins[k.index];
            c.part = AERO_PART_FIN_SET;
            c.index = k.index;
            /* The Aspire fin's CN(alpha); other planforms take its shape,
             * normalised by its CN_alpha0 of 2.50, on their own slope. */
            double raw = aspire_cn(deg, &c);
            if (f->model == AERO_FIN_MODEL_GENERAL)
                raw *= aero_ext_fin_raw_cna(s, k.index, s->alpha_mach, &c) /
                       AERO_T_ASPIRE_FIN_CNA.y[0];
            double fins = raw * f->area_ratio * f->roll_factor;
            if (k.kind == AERO_EXT_FIN_SET) {
                k.cn_alpha = f->k_tb * fins;                                    /* 3.37 */
                k.cp = aero_ext_fin_cp(s, k.index, s->alpha_mach, fabs(deg), &c);
            } else {
                k.cn_alpha = z.k_bt[k.index] * fins;                            /* 3.39 */
            }
            c.part = AERO_PART_VEHICLE;
            break;
        }
        }
        sum += k.cn_alpha;
        mom += k.cn_alpha * k.cp;
        if (zero)
            k.cn_alpha = 0.0;
        out->c[i] = k;
    }
    out->cn = zero ? 0.0 : sum;
    if (!(fabs(sum) > 0.0))
        return AERO_E_DEGENERATE;
    out->cp = mom / sum;
    aero_margin none = {false, 0.0, 0.0};
    const aero_mass *m = &v->mass;
    out->margin = m->has_cg ? aero_margin_of(out->cp, m->cg, s->d, s->length) : none;
    out->margin_burnout = m->has_cg_burnout ? aero_margin_of(out->cp, m->cg_burnout, s->d, s->length) : none;
    return AERO_OK;
}
