/* The formulas of the stability analysis: the suggested-margin table, the
 * gust angle (3.2), margin vs angle interpolation, and the single-plane
 * pitch oscillation (4.2, 4.3, 4.9, 4.19, 4.20, section 7). */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "aero/constants.h"
#include "aero/stability.h"
#include "methods/stability_series.h"

aero_margin_range aero_suggested_margin(aero_profile p, int stage)
{
    /* Section 4, "a table of suggested values from Ref. 5":
     *                           1st stage    2nd stage
     *   Dead calm               1.0 - 1.5    1.0
     *   Windy                   1.5 - 2.0    1.0
     *   Encounters the Jetstream  2.0        2.0
     *   Goes transonic            2.0        2.0
     *   Very long, slender vehicle: add 1.0 to either. */
    static const aero_margin_range FIRST[AERO_PROFILE_COUNT] = {
        {1.0, 1.5}, {1.5, 2.0}, {2.0, 2.0}, {2.0, 2.0}};
    static const aero_margin_range SECOND[AERO_PROFILE_COUNT] = {
        {1.0, 1.0}, {1.0, 1.0}, {2.0, 2.0}, {2.0, 2.0}};
    if (p < 0 || p >= AERO_PROFILE_COUNT) {
        aero_margin_range none = {(double)NAN, (double)NAN};
        return none;
    }
    return stage == 2 ? SECOND[p] : FIRST[p];
}

const char *aero_profile_name(aero_profile p)
{
    static const char *const NAMES[AERO_PROFILE_COUNT] = {"calm", "windy", "jetstream",
                                                          "transonic"};
    return (p >= 0 && p < AERO_PROFILE_COUNT) ? NAMES[p] : "unknown";
}

const char *aero_verdict_name(aero_verdict v)
{
    switch (v) {
    case AERO_VERDICT_PASS: return "pass";
    case AERO_VERDICT_WARN: return "warn";
    case AERO_VERDICT_FAIL: return "fail";
    }
    return "unknown";
}

double aero_gust_angle_deg(double gust_speed, double vehicle_speed)
{
    /* equ. 3.2: alpha = atan(U / V); atan2 gives 90 degrees at V = 0. */
    return atan2(gust_speed, vehicle_speed) * 180.0 / AERO_PI;
}

double aero_min_rail_exit_speed(double gust_speed, double limit_deg)
{
    return gust_speed / tan(limit_deg * AERO_PI / 180.0);
}

/* ---- Margin vs angle -------------------------------------------------- */

double aeroi_series_angle(const aeroi_series *s, size_t i)
{
    return s->pts ? fabs(s->pts[i].alpha) * 180.0 / AERO_PI : fabs(s->alpha_deg[i]);
}

double aeroi_series_margin(const aeroi_series *s, size_t i)
{
    return s->pts ? (s->pts[i].cp - s->cg) / s->d : s->margin[i];
}

/* Whether point i comes before point j: by angle, then by index. */
static bool before(const aeroi_series *s, size_t i, size_t j)
{
    double ai = aeroi_series_angle(s, i), aj = aeroi_series_angle(s, j);
    return ai < aj || (ai == aj && i < j);
}

/* Restores the max-heap order[0..n) below position at. */
static void sift_down(const aeroi_series *s, size_t *order, size_t at, size_t n)
{
    for (size_t child; (child = 2 * at + 1) < n; at = child) {
        if (child + 1 < n && before(s, order[child], order[child + 1]))
            ++child;
        if (!before(s, order[at], order[child]))
            return;
        size_t t = order[at];
        order[at] = order[child];
        order[child] = t;
    }
}

void aeroi_series_order(const aeroi_series *s, size_t *order)
{
    for (size_t i = 0; i < s->n; ++i)
        order[i] = i;
    for (size_t i = s->n / 2; i-- > 0;)
        sift_down(s, order, i, s->n);
    for (size_t end = s->n; end-- > 1;) {
        size_t t = order[0];
        order[0] = order[end];
        order[end] = t;
        sift_down(s, order, 0, end);
    }
}

/* The walk visits each angle once, at its first point, in increasing
 * order; the crossing interpolates between two visited points. */
bool aeroi_series_crossing(const aeroi_series *s, double threshold, double *out_deg)
{
    if (s->n == 0)
        return false;
    size_t i = s->order[0];
    double a0 = aeroi_series_angle(s, i), m0 = aeroi_series_margin(s, i);
    if (m0 <= threshold) {
        *out_deg = a0;
        return true;
    }
    for (size_t k = 1; k < s->n; ++k) {
        size_t j = s->order[k];
        double a1 = aeroi_series_angle(s, j);
        if (a1 <= a0)
            continue;   /* a later point of the same angle */
        double m1 = aeroi_series_margin(s, j);
        if (m1 <= threshold) {
            /* m0 > threshold >= m1: the denominator is positive. */
            *out_deg = a0 + (m0 - threshold) * (a1 - a0) / (m0 - m1);
            return true;
        }
        a0 = a1;
        m0 = m1;
    }
    return false;
}

bool aeroi_series_at(const aeroi_series *s, double at_deg, double *out)
{
    size_t lo = SIZE_MAX, hi = SIZE_MAX;
    double alo = 0.0, ahi = 0.0;
    for (size_t i = 0; i < s->n; ++i) {
        double a = aeroi_series_angle(s, i);
        if (a <= at_deg && (lo == SIZE_MAX || a > alo)) {
            lo = i;
            alo = a;
        }
        if (a >= at_deg && (hi == SIZE_MAX || a < ahi)) {
            hi = i;
            ahi = a;
        }
    }
    if (hi == SIZE_MAX)
        return false;
    if (lo == SIZE_MAX || ahi == alo) {
        *out = aeroi_series_margin(s, lo == SIZE_MAX ? hi : lo);
        return true;
    }
    double mlo = aeroi_series_margin(s, lo), mhi = aeroi_series_margin(s, hi);
    *out = mlo + (mhi - mlo) * (at_deg - alo) / (ahi - alo);
    return true;
}

bool aero_margin_crossing(const double *alpha_deg, const double *margin, size_t n, double threshold,
                          double *out_deg)
{
    if ((n && (!alpha_deg || !margin)) || !out_deg || n > AERO_STAB_MAX_ALPHA)
        return false;
    size_t order[AERO_STAB_MAX_ALPHA];
    aeroi_series s = {n, alpha_deg, margin, NULL, 0.0, 1.0, order};
    aeroi_series_order(&s, order);
    return aeroi_series_crossing(&s, threshold, out_deg);
}

bool aero_margin_at_angle(const double *alpha_deg, const double *margin, size_t n, double at_deg,
                          double *out)
{
    if ((n && (!alpha_deg || !margin)) || !out)
        return false;
    aeroi_series s = {n, alpha_deg, margin, NULL, 0.0, 1.0, NULL};   /* a scan: no order */
    return aeroi_series_at(&s, at_deg, out);
}

/* ---- The pitch oscillation ------------------------------------------- */

static bool finite_positive(double x) { return isfinite(x) && x > 0.0; }

aero_status aero_damping_compute(const aero_lift_term *terms, size_t n, double cg, double d,
                                 double area, double density, double speed, bool has_inertia,
                                 double inertia, aero_damping *out)
{
    if (!out || (n && !terms) || n > AERO_MAX_EXT_COMPONENTS || !isfinite(cg) ||
        !finite_positive(d) || !finite_positive(area) || !finite_positive(density) ||
        !isfinite(speed) || speed < 0.0)
        return AERO_E_ARG;
    memset(out, 0, sizeof *out);
    double v = speed;
    /* equ. 4.9: "limit V to be always greater than or equal to 1.0". */
    double vg = fmax(v, AERO_STAB_DAMPING_MIN_SPEED);
    double q = 0.5 * density * v * v;
    out->speed = v;
    out->guarded_speed = vg;
    out->density = density;
    out->cg = cg;
    out->d = d;
    out->area = area;
    out->dynamic_pressure = q;

    double cn = 0.0, first = 0.0, second = 0.0;
    for (size_t i = 0; i < n; ++i) {
        if (!isfinite(terms[i].cn_alpha) || !isfinite(terms[i].cp))
            return AERO_E_ARG;
        double l = terms[i].cp - cg;   /* l_1 (fins, aft) > 0; l_2 (forebody) < 0 */
        aero_damping_term *t = &out->terms[i];
        t->cn_alpha = terms[i].cn_alpha;
        t->cp = terms[i].cp;
        t->arm = l;
        /* 4.2/4.3: the moment of this term's lift per radian, restoring
         * (nose-down for a nose-up alpha) when the CP lies aft of the CG. */
        t->corrective = q * area * terms[i].cn_alpha * l;
        /* 4.19: 1/2 rho V^2 S l CN_alpha (l theta_dot / V), per theta_dot,
         * with V of the angle guarded as 4.9 says; = 4.20 for V >= 1. */
        t->damping = q * area * terms[i].cn_alpha * l * l / vg;
        cn += terms[i].cn_alpha;
        first += terms[i].cn_alpha * l;
        second += terms[i].cn_alpha * l * l;
    }
    out->n_terms = n;
    out->cn_alpha = cn;
    out->cm_alpha = -first / d;                 /* 4.2 */
    out->corrective_moment = q * area * first;  /* C1 = q S d (-CM_alpha) */
    out->damping_moment = q * area * second / vg;
    out->has_inertia = has_inertia && finite_positive(inertia);
    out->inertia = out->has_inertia ? inertia : 0.0;
    out->valid = true;
    if (!out->has_inertia || !(out->cm_alpha < 0.0))
        return AERO_OK;
    /* Section 7: sigma = 2 pi sqrt(I / (1/2 rho S d CM_CG)), CM_CG the
     * restoring slope per radian; no airspeed in it. */
    out->has_wavelength = true;
    out->wavelength = 2.0 * AERO_PI * sqrt(inertia / (0.5 * density * area * d * -out->cm_alpha));
    if (!(v > 0.0))
        return AERO_OK;
    /* I theta'' + C2A theta' + C1 theta = 0 (one plane, the vehicle held on
     * its flight path): omega = sqrt(C1 / I), zeta = C2A / (2 sqrt(I C1)). */
    out->oscillates = true;
    out->natural_frequency = sqrt(out->corrective_moment / inertia);
    out->natural_frequency_hz = out->natural_frequency / (2.0 * AERO_PI);
    out->damping_ratio = out->damping_moment / (2.0 * sqrt(inertia * out->corrective_moment));
    return AERO_OK;
}
