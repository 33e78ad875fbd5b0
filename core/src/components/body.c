/* The body of revolution as a whole: its crossflow lift (ESDU 89014, equ.
 * 3.16-3.31), the viscous corrections of ESDU 89008 (5.2, 5.3), and its
 * skin-friction, form and base drag. */
#include <math.h>

#include "aero/constants.h"
#include "components/components.h"
#include "data/tables.h"

/* Tangent-ogive nose planform coefficient C_Pf = S_P / (d L_N), equ. 3.19,
 * with F of equ. 3.20 (ESDU 77028 A4.3, table 8.1). */
static double ogive_f(double fineness) { return 0.5 * (4.0 * fineness * fineness - 1.0); }

double aeroi_tangent_ogive_cpf(double fineness)
{
    double F = ogive_f(fineness), r = sqrt(2.0 * F + 1.0);
    return 0.5 * ((F + 1.0) * (F + 1.0) / r * asin(r / (F + 1.0)) - F);
}

/* Its centroid-of-planform coefficient C_cf = 2 X_p / L_N, equ. 3.30 (ESDU 77028 A5.3). */
double aeroi_tangent_ogive_ccf(double fineness)
{
    double F = ogive_f(fineness), r = sqrt(2.0 * F + 1.0);
    return ((F + 1.0) * (F + 1.0) / r * asin(r / (F + 1.0)) -
            2.0 / (2.0 * F + 1.0) * (F * F + F + 1.0 / 3.0)) /
           aeroi_tangent_ogive_cpf(fineness);
}

/* Planform coefficients 3.18-3.31 with C_Pa = C_ca = 1 (the ESDU sheets
 * treat the boat-tail as cylinder, then correct for it). Needs the
 * forebody's and the boat-tail's setup. */
void aeroi_body_prepare(const aero_vehicle *v, const aero_geometry *g, aero_extended_setup *s)
{
    const aero_nose *n = &v->nose;
    double L = s->length, LN = n->length;
    double LT = s->has_boattail ? v->body[s->boattail_body].length : 0.0;
    double Lm = L - LN - LT;
    if (s->nose_tangent_ogive) {
        s->c_pf = aeroi_tangent_ogive_cpf(s->nose_fineness);
        s->c_cf = aeroi_tangent_ogive_ccf(s->nose_fineness);
    } else {
        /* the definitions: C_P = S_P / (d L), C_C = 2 X_p / L (nomenclature) */
        s->c_pf = g->nose.planform_area / (n->diameter * LN);
        s->c_cf = 2.0 * g->nose.planform_centroid / LN;
    }
    s->c_pl = s->c_pf * LN / L + (Lm + LT) / L;   /* 3.21 */
    double a = LN / L, m = Lm / L, t = LT / L;
    s->c_cl = (s->c_pf * s->c_cf * a * a + m * m + 2.0 * m * a + 2.0 * t - t * t) /
              s->c_pl; /* 3.31 */
    s->crossflow_cp = 0.5 * L * s->c_cl;   /* 3.28 */
}

/* Section 8's length ranges of the body sheets; the viscous terms'
 * turbulent boundary layer. */
void aeroi_body_applicability(const aero_vehicle *v, const aero_extended_setup *s,
                              aero_diags *notes)
{
    double cyl = (s->length - v->nose.length) / s->d;
    aeroi_range_note(notes, AERO_D_BODY_LENGTH, AERO_PART_VEHICLE, 0, AERO_FIELD_BODY, "ESDU 89008",
                     "cylinder length / d", cyl, 10.0, 20.0);
    aeroi_range_note(notes, AERO_D_VEHICLE_LENGTH, AERO_PART_VEHICLE, 0, AERO_FIELD_BODY,
                     "ESDU 89014", "L/d", s->length / s->d, 6.0, 22.3);
}

/* Crossflow CN_alpha0, CP 3.28. The paper adds 4/pi (L/d) C_PL dC_NC/dalpha
 * (3.17) to the forebody's slope. Corrected: the viscous crossflow force
 * grows as eta C_dc (S_p/S) sin^2 alpha (Allen and Perkins, NACA Report
 * 1048, eq. 1; Jorgensen, NASA TR R-474, eq. 1), so its slope at zero angle
 * is zero, and ESDU 89008's forebody slope with the viscous terms is the
 * whole small-angle slope: the crossflow acts in the angle block only
 * (aeroi_crossflow_cn). */
aero_ext_component aeroi_crossflow_at_mach(const aero_extended_setup *s, double mach,
                                           aeroi_lookup_ctx *c)
{
    c->part = AERO_PART_VEHICLE;
    c->field = AERO_FIELD_BODY;
    double cna = 0.0;
    if (s->variant == AERO_VARIANT_PAPER) {
        double dcnc = aeroi_lookup1(&AEROI_T_DCNC_DALPHA, mach, AEROI_P_MACH, c);
        cna = 4.0 / AERO_PI * s->length / s->d * s->c_pl * dcnc;
    }
    return aeroi_ext_term(AERO_EXT_CROSSFLOW, 0, cna, s->crossflow_cp, AEROI_TOL_89014_CN,
                          AEROI_TOL_89008_CP_L * s->length);
}

/* Crossflow C_N at angle (3.16), odd in alpha; its CP stays at 3.28. */
double aeroi_crossflow_cn(const aero_extended_setup *s, const aeroi_angle *a, aeroi_lookup_ctx *c)
{
    double cnc = aeroi_lookup1(&AEROI_T_CNC_ALPHA, fabs(a->deg), AEROI_P_ALPHA, c);
    return 4.0 / AERO_PI * s->length / s->d * (a->alpha < 0.0 ? -cnc : cnc) * s->c_pl;
}

/* Viscous corrections of ESDU 89008 at the body Reynolds number: 8 delta* / d
 * (5.2) and 4 C_F L/d (5.3), both acting at L/2. */
void aeroi_viscous_at_mach(const aero_extended_setup *s, double mach, aero_ext_component k[2],
                           double *reynolds, aeroi_lookup_ctx *c)
{
    double re_m = 0.0;
    aero_reynolds_per_metre(&s->air, mach, &re_m);
    double re = re_m * s->length;
    *reynolds = re;
    c->part = AERO_PART_VEHICLE;
    c->field = AERO_FIELD_BODY;
    double cna_disp = 0.0, cna_fric = 0.0;
    /* At Mach 0 there is no flow and no boundary layer: 5.2 and 5.3 are zero. */
    if (re > 0.0) {
        aeroi_check_range(AERO_D_REYNOLDS_RANGE, AERO_WARNING, "ESDU 89008", "Re_L", re, 1e5, 1e9,
                          c);
        /* Both tables are on one grid (tables.c): located once. */
        const aeroi_table2 *ds = &AEROI_T_DELTA_STAR, *cft = &AEROI_T_CF;
        aero_table_pos pm = aeroi_locate(ds->x, ds->nx, mach);
        aero_table_pos pr = aeroi_locate(ds->y, ds->ny, log10(re));
        double dstar = aeroi_lookup2_at(ds, &pm, AEROI_P_MACH, &pr, "log10 Re_L", c) * 1e-3 *
                       s->length;
        double cf = aeroi_lookup2_at(cft, &pm, AEROI_P_MACH, &pr, "log10 Re_L", c) * 1e-3;
        cna_disp = 8.0 * dstar / s->d;
        cna_fric = 4.0 * cf * s->length / s->d;
    }
    k[0] = aeroi_ext_term(AERO_EXT_VISCOUS_DISPLACEMENT, 0, cna_disp, 0.5 * s->length,
                          AEROI_TOL_89008_CNA, AEROI_TOL_89008_CP_L * s->length);
    k[1] = aeroi_ext_term(AERO_EXT_VISCOUS_FRICTION, 0, cna_fric, 0.5 * s->length,
                          AEROI_TOL_89008_CNA, AEROI_TOL_89008_CP_L * s->length);
}

/* The nose's lateral area plus every body component's (the geometry's). */
double aeroi_body_wetted_area(const aero_vehicle *v, const aero_geometry *g)
{
    double area = g->nose.wetted_area;
    for (size_t i = 0; i < v->n_body; ++i)
        area += g->body[i].solid.wetted_area;
    return area;
}

/* Skin friction of the body on its length with the nose's 3-D factor 1.05
 * (the paper). */
double aeroi_body_friction_drag(const aero_drag_setup *s, double cf_body)
{
    return cf_body * (s->body_wetted + 0.05 * s->nose_wetted) / s->area;
}

/* The fuselage form factor 60/f^3 + f/400 (Raymer, "Aircraft design: a
 * conceptual approach", eq. 12.31, from Hoerner's data). */
double aeroi_body_form_drag(const aero_drag_setup *s, double cf_body)
{
    return cf_body * s->body_wetted / s->area * s->body_form_factor;
}

/* Base pressure drag on the base area, power off: the blunt base's
 * near-constant 0.14 subsonic (the paper, ESDU 76033), 0.25/M supersonic
 * (Niskanen eq. 3.94), joined by a smoothstep over Mach 0.6-1.0. */
double aeroi_base_drag_coefficient(double m)
{
    if (m <= 0.6)
        return 0.14;
    if (m >= 1.0)
        return 0.25 / m;
    double t = (m - 0.6) / 0.4;
    return 0.14 + (0.25 - 0.14) * t * t * (3.0 - 2.0 * t);
}

/* Base, power off on the base area; power on the jet fills the nozzle exit
 * and, as the paper advises, the generic curves' power-on saving is taken
 * off the rest. p holds the generic curves at this Mach. */
double aeroi_body_base_drag(const aero_drag_setup *s, const aero_drag_point *p, double m)
{
    double cd = aeroi_base_drag_coefficient(m);
    if (s->in.power == AERO_POWER_ON)
        return fmax(
            cd * (s->base_area - s->nozzle_area) / s->area - (p->generic_off - p->generic_on), 0.0);
    return cd * s->base_area / s->area;
}

/* ESDU 89008's viscous terms assume a turbulent boundary layer. */
void aeroi_viscous_note(aero_diags *notes)
{
    aeroi_note_put(notes, AERO_D_VISCOUS_TURBULENT, AERO_INFO, AERO_PART_VEHICLE, 0,
                   AERO_FIELD_NONE, "ESDU 89008", NULL, 0, 0, 0);
}
