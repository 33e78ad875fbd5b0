#include "ext_fins.h"

#include <math.h>

#include "tables.h"

/* The transonic bridge of the general fin model runs from the end of the
 * subsonic formula to the start of linear theory (see aero_general_fin_cna). */
#define SUBSONIC_END 0.9
#define BETA_SUPERSONIC_MIN 0.8
#define LE_MACH_MARGIN 1.3

/* Diederich's planform formula (NACA TN 2335), as Barrowman and OpenRocket
 * use it: CN_alpha = 2 pi AR / (2 + sqrt(4 + (beta AR / cos Gamma_c)^2)) on
 * the wing area, beta = sqrt(1 - M^2). At Mach 0 with AR = 2 s^2 / A and
 * cos Gamma_c = s / L_F it is exactly Barrowman's 3.8. */
static double diederich(double mach, double ar, double cos_mid)
{
    double beta = sqrt(fmax(1.0 - mach * mach, 0.0));
    double q = beta * ar / cos_mid;
    return 2.0 * 3.14159265358979323846 * ar / (2.0 + sqrt(4.0 + q * q));
}

/* Linear (Ackeret) supersonic theory, both surfaces: 4/beta per unit area,
 * less the lift lost in the Mach cones from the two tips, where it halves:
 * a fraction C_T^2 / (4 beta A) of the two fins' area 2A (the rectangular
 * wing's 1 - 1/(2 beta AR) for a trapezoid). tip_loss = C_T^2 / (4A). */
static double linear_theory(double beta, double tip_loss)
{
    /* Where the tip cones overlap (beta AR < 1 for a rectangle) the formula
     * overcounts; the loss cannot exceed half the lift, which the whole wing
     * inside the cones would lose. */
    return 4.0 / beta * (1.0 - fmin(tip_loss / beta, 0.5));
}

/* Start of linear theory: the leading edge comfortably supersonic
 * (beta cot Lambda >= 1.3) and beta >= 0.8, so 4/beta is not near its pole. */
static double supersonic_start(double tan_le)
{
    double beta = fmax(LE_MACH_MARGIN * fabs(tan_le), BETA_SUPERSONIC_MIN);
    return sqrt(1.0 + beta * beta);
}

double aero_general_fin_cna(double mach, double aspect_ratio, double cos_mid_chord_sweep,
                            double tan_le_sweep, double tip_loss)
{
    double m2 = supersonic_start(tan_le_sweep);
    if (mach <= SUBSONIC_END)
        return diederich(mach, aspect_ratio, cos_mid_chord_sweep);
    if (mach >= m2)
        return linear_theory(sqrt(mach * mach - 1.0), tip_loss);
    /* Cubic Hermite bridge matching values and slopes at both ends: it rises
     * through Mach 1 from the subsonic slope and falls into linear theory,
     * the transonic peak the peers miss. */
    double m1 = SUBSONIC_END, h = 1e-4;
    double y0 = diederich(m1, aspect_ratio, cos_mid_chord_sweep);
    double d0 = (y0 - diederich(m1 - h, aspect_ratio, cos_mid_chord_sweep)) / h;
    double b2 = sqrt(m2 * m2 - 1.0);
    double y1 = linear_theory(b2, tip_loss);
    double d1 = (linear_theory(sqrt((m2 + h) * (m2 + h) - 1.0), tip_loss) - y1) / h;
    double w = m2 - m1, t = (mach - m1) / w;
    double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + t) * w * d0 + (-2 * t3 + 3 * t2) * y1 +
           (t3 - t2) * w * d1;
}

/* The CP moves from the subsonic value (Barrowman 3.13) to the planform
 * centroid, where linear theory puts a flat fin's CP, over Mach 0.8-1.6
 * with a smoothstep (no jump in value or slope); it reproduces the Aspire
 * fin's CP table within its +-0.05 root chords (tests). */
double aero_general_fin_cp(double mach, double cp_subsonic, double cp_centroid)
{
    double t = fmin(fmax((mach - 0.8) / 0.8, 0.0), 1.0);
    return cp_subsonic + (cp_centroid - cp_subsonic) * t * t * (3.0 - 2.0 * t);
}

double aero_ext_fin_raw_cna(const aero_extended_setup *s, size_t i, double mach,
                            const aero_lookup_ctx *c)
{
    if (s->fins[i].model == AERO_FIN_MODEL_ASPIRE)
        return aero_lookup1(&AERO_T_ASPIRE_FIN_CNA, mach, "Mach", c);
    return aero_general_fin_cna(mach, s->fins[i].aspect_ratio, s->fins[i].cos_mid,
                                s->fins[i].tan_le, s->fins[i].tip_loss);
}

double aero_ext_fin_cp(const aero_extended_setup *s, size_t i, double mach, double alpha_deg,
                       const aero_lookup_ctx *c)
{
    double frac;
    if (alpha_deg > 0.0) {
        /* At angle (low subsonic): the table of the Aspire fin; other fins
         * take its CP shift with angle on top of their own zero-angle CP. */
        double at = aero_lookup2(&AERO_T_FIN_CP_LOW_MACH, mach, "Mach", alpha_deg, "alpha_deg", c);
        if (s->fins[i].model == AERO_FIN_MODEL_ASPIRE) {
            frac = at;
        } else {
            double at0 = aero_lookup2(&AERO_T_FIN_CP_LOW_MACH, mach, "Mach", 0.0, "alpha_deg", c);
            frac = s->fins[i].cp_sub + (at - at0);
        }
    } else if (s->fins[i].model == AERO_FIN_MODEL_ASPIRE) {
        frac = aero_lookup2(&AERO_T_FIN_CP, mach, "Mach", 0.0, "alpha_deg", c);
    } else {
        frac = aero_general_fin_cp(mach, s->fins[i].cp_sub, s->fins[i].cp_centroid);
    }
    return s->fins[i].x_le + frac * s->fins[i].root_chord;
}

double aero_ext_k_tb(double r_over_sr, const aero_lookup_ctx *c)
{
    /* equ. 3.40: K_T(B) = 1 + A (r/(s+r)), the ESDU 91007 correction of 3.9. */
    return 1.0 + aero_lookup1(&AERO_T_KTB_A, r_over_sr, "r/(s+r)", c) * r_over_sr;
}

/* The graphs' value at L_T/(2 r beta) = p: 2a at 0, 2c at 0.5, 2e at >= 1,
 * linear between (the paper's instruction). */
static double kbt_graph(double mach, double d_cr, double p, const aero_lookup_ctx *c)
{
    double a = aero_lookup2(&AERO_T_KBT_2A, mach, "Mach", d_cr, "d/C_R", c);
    double m = aero_lookup2(&AERO_T_KBT_2C, mach, "Mach", d_cr, "d/C_R", c);
    double e = aero_lookup2(&AERO_T_KBT_2E, mach, "Mach", d_cr, "d/C_R", c);
    if (p <= 0.5)
        return a + (m - a) * p / 0.5;
    if (p < 1.0)
        return m + (e - m) * (p - 0.5) / 0.5;
    return e;
}

double aero_ext_k_bt(const aero_extended_setup *s, size_t i, double mach, double raw_cna,
                     const aero_lookup_ctx *c)
{
    const aero_ext_fin *f = &s->fins[i];
    /* equ. 3.41 holds while the Mach line from the fin tip meets the body
     * within the root chord: up to the Mach of equ. 3.43. */
    if (mach <= f->mach_star)
        return f->k_sum - f->k_tb;
    double beta = sqrt(mach * mach - 1.0);
    double g = kbt_graph(mach, 2.0 * f->radius / f->root_chord,
                         f->afterbody / (2.0 * f->radius * beta), c);
    /* The paper's division rule: graph / (CN_alpha0 raw x ((s+r)/r - 1)),
     * with the raw slope on two fins' planform area. */
    double s_over_r = 1.0 / f->r_over_sr - 1.0;
    return g / (raw_cna * s_over_r);
}

double aero_ext_carry_cp(const aero_extended_setup *s, size_t i, double mach,
                         const aero_lookup_ctx *c)
{
    const aero_ext_fin *f = &s->fins[i];
    const double M_B = 1.1117, M_C = 1.2, M_A = 1.403;   /* tables B, C, and A's start */
    double two_r = 2.0 * f->radius;
    /* The tables' last row is "L_T/(2r) >= 1": longer afterbodies are in
     * the data, not clamped. */
    double lt2r = fmin(f->afterbody / two_r, 1.0), d_cr = two_r / f->root_chord;
    double frac;
    if (mach <= 1.0) {
        frac = aero_lookup2(&AERO_T_XBT_SUBSONIC, mach, "Mach", f->r_over_sr, "r/(s+r)", c);
    } else if (mach < M_A) {
        double b = aero_lookup2(&AERO_T_XBT_B, lt2r, "L_T/(2r)", d_cr, "2r/C_R", c);
        if (mach < M_B) {
            /* between Mach 1 and table B: linear in Mach from the subsonic value */
            double sub = aero_lookup2(&AERO_T_XBT_SUBSONIC, 1.0, "Mach", f->r_over_sr, "r/(s+r)", c);
            frac = sub + (b - sub) * (mach - 1.0) / (M_B - 1.0);
        } else {
            double cc = aero_lookup2(&AERO_T_XBT_C, lt2r, "L_T/(2r)", d_cr, "2r/C_R", c);
            if (mach < M_C) {
                frac = b + (cc - b) * (mach - M_B) / (M_C - M_B);
            } else {
                double ba = sqrt(M_A * M_A - 1.0);
                double a = aero_lookup2(&AERO_T_XBT_A, fmin(f->afterbody / (two_r * ba), 1.0),
                                        "L_T/(2 r beta)", d_cr * ba,
                                        "2 r beta/C_R", c);
                frac = cc + (a - cc) * (mach - M_C) / (M_A - M_C);
            }
        }
    } else {
        double beta = sqrt(mach * mach - 1.0);
        frac = aero_lookup2(&AERO_T_XBT_A, fmin(f->afterbody / (two_r * beta), 1.0),
                            "L_T/(2 r beta)", d_cr * beta,
                            "2 r beta/C_R", c);
    }
    return f->x_le + frac * f->root_chord;
}
