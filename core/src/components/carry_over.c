/* Fin-body interference: the fins' lift raised by the body, K_T(B) (3.40,
 * ESDU 91007), and the lift the fins carry over onto the body, K_B(T) (3.41,
 * then the supersonic graphs of ESDU 91007) at its CP X_B(T) (ESDU 92024). */
#include <math.h>

#include "components/components.h"
#include "data/tables.h"

/* The Mach numbers of X_B(T) tables B and C, and where table A starts. */
#define XBT_M_B 1.1117
#define XBT_M_C 1.2
#define XBT_M_A 1.403

double aeroi_k_tb(double r_over_sr, const aeroi_lookup_ctx *c)
{
    /* equ. 3.40: K_T(B) = 1 + A (r/(s+r)), the ESDU 91007 correction of 3.9. */
    return 1.0 + aeroi_lookup1(&AEROI_T_KTB_A, r_over_sr, "r/(s+r)", c) * r_over_sr;
}

/* The graphs' value at L_T/(2 r beta) = p: 2a at 0, 2c at 0.5, 2e at >= 1,
 * linear between (the paper's instruction). The three graphs share one
 * grid (tables.c): Mach is located once, d/C_R in the setup. */
static double kbt_graph(const aero_ext_fin *f, double mach, double p, const aeroi_lookup_ctx *c)
{
    const aeroi_table2 *ga = &AEROI_T_KBT_2A;
    aero_table_pos pm = aeroi_locate(ga->x, ga->nx, mach);
    const aero_table_pos *pd = &f->kbt_d_cr;
    double a = aeroi_lookup2_at(ga, &pm, AEROI_P_MACH, pd, "d/C_R", c);
    double m = aeroi_lookup2_at(&AEROI_T_KBT_2C, &pm, AEROI_P_MACH, pd, "d/C_R", c);
    double e = aeroi_lookup2_at(&AEROI_T_KBT_2E, &pm, AEROI_P_MACH, pd, "d/C_R", c);
    if (p <= 0.5)
        return a + (m - a) * p / 0.5;
    if (p < 1.0)
        return m + (e - m) * (p - 0.5) / 0.5;
    return e;
}

double aeroi_k_bt(const aero_extended_setup *s, size_t i, double mach, double raw_cna,
                  const aeroi_lookup_ctx *c)
{
    const aero_ext_fin *f = &s->fins[i];
    /* equ. 3.41 holds while the Mach line from the fin tip meets the body
     * within the root chord: up to the Mach of equ. 3.43. */
    if (mach <= f->mach_star)
        return f->attached_root * (f->k_sum - f->k_tb);
    double beta = sqrt(mach * mach - 1.0);
    double g = kbt_graph(f, mach, f->afterbody / (2.0 * f->radius * beta), c);
    /* The paper's division rule (docs/method-notes.md §4.9): graph / (CN_alpha0
     * raw x ((s+r)/r - 1)), with the raw slope on two fins' planform area. */
    double s_over_r = 1.0 / f->r_over_sr - 1.0;
    return f->attached_root * g / (raw_cna * s_over_r);
}

/* X_B(T)/C_R from table A at Mach with beta. */
static double xbt_table_a(const aero_ext_fin *f, double beta, const aeroi_lookup_ctx *c)
{
    double two_r = 2.0 * f->radius, d_cr = two_r / f->root_chord;
    return aeroi_lookup2(&AEROI_T_XBT_A, fmin(f->afterbody / (two_r * beta), 1.0), "L_T/(2 r beta)",
                         d_cr * beta, "2 r beta/C_R", c);
}

/* Tables B, C and A's start take no Mach: their values are the setup's,
 * their clamps reported at each use as the look-ups would. */
void aeroi_carry_over_prepare(aero_ext_fin *f)
{
    const aeroi_table2 *sub = &AEROI_T_XBT_SUBSONIC, *kbt = &AEROI_T_KBT_2A;
    double two_r = 2.0 * f->radius;
    double lt2r = fmin(f->afterbody / two_r, 1.0), d_cr = two_r / f->root_chord;
    f->xbt_mach1 = aeroi_lookup2_value(sub, 1.0, f->r_over_sr);
    f->xbt_ratio = aeroi_locate(sub->y, sub->ny, f->r_over_sr);
    f->kbt_d_cr = aeroi_locate(kbt->y, kbt->ny, d_cr);
    f->xbt_b = aeroi_lookup2_value(&AEROI_T_XBT_B, lt2r, d_cr);
    f->xbt_c = aeroi_lookup2_value(&AEROI_T_XBT_C, lt2r, d_cr);
    double beta_a = sqrt(XBT_M_A * XBT_M_A - 1.0);
    f->xbt_a_start = aeroi_lookup2_value(&AEROI_T_XBT_A, fmin(f->afterbody / (two_r * beta_a), 1.0),
                                         d_cr * beta_a);
}

double aeroi_carry_over_cp(const aero_extended_setup *s, size_t i, double mach,
                           const aeroi_lookup_ctx *c)
{
    const aero_ext_fin *f = &s->fins[i];
    double two_r = 2.0 * f->radius;
    /* The tables' last row is "L_T/(2r) >= 1": longer afterbodies are in
     * the data, not clamped. */
    double lt2r = fmin(f->afterbody / two_r, 1.0), d_cr = two_r / f->root_chord;
    double frac;
    if (mach <= 1.0) {
        const aeroi_table2 *sub = &AEROI_T_XBT_SUBSONIC;
        aero_table_pos pm = aeroi_locate(sub->x, sub->nx, mach);
        frac = aeroi_lookup2_at(sub, &pm, AEROI_P_MACH, &f->xbt_ratio, "r/(s+r)", c);
    } else if (mach < XBT_M_A) {
        aeroi_lookup2_notes(&AEROI_T_XBT_B, lt2r, "L_T/(2r)", d_cr, "2r/C_R", c);
        double b = f->xbt_b;
        if (mach < XBT_M_B) {
            /* between Mach 1 and table B: linear in Mach from the subsonic value */
            aeroi_lookup2_notes(&AEROI_T_XBT_SUBSONIC, 1.0, AEROI_P_MACH, f->r_over_sr, "r/(s+r)",
                                c);
            frac = f->xbt_mach1 + (b - f->xbt_mach1) * (mach - 1.0) / (XBT_M_B - 1.0);
        } else {
            aeroi_lookup2_notes(&AEROI_T_XBT_C, lt2r, "L_T/(2r)", d_cr, "2r/C_R", c);
            double cc = f->xbt_c;
            if (mach < XBT_M_C) {
                frac = b + (cc - b) * (mach - XBT_M_B) / (XBT_M_C - XBT_M_B);
            } else {
                double beta_a = sqrt(XBT_M_A * XBT_M_A - 1.0);
                aeroi_lookup2_notes(&AEROI_T_XBT_A, fmin(f->afterbody / (two_r * beta_a), 1.0),
                                    "L_T/(2 r beta)", d_cr * beta_a, "2 r beta/C_R", c);
                frac = cc + (f->xbt_a_start - cc) * (mach - XBT_M_C) / (XBT_M_A - XBT_M_C);
            }
        }
    } else {
        frac = xbt_table_a(f, sqrt(mach * mach - 1.0), c);
    }
    return f->x_le + frac * f->root_chord;
}
