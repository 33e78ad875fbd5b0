/* The stability analysis: the paper's table, the gust angle
 * (3.2), margin vs angle interpolation, the damping block (4.2, 4.9, 4.19,
 * 4.20, section 7) by hand, and every verdict rule with a case that trips
 * it and one that does not. */
#include "test_util.h"

#include <stdlib.h>
#include <string.h>

#include "aero/aero.h"
#include "aero/extended.h"
#include "aero/stability.h"
#include "vehicles.h"

/* ---- Fixture: every method on a vehicle, as api.c runs them ----------- */

#define MAX_PTS 32

typedef struct {
    aero_prepared p;
    aero_barrowman_result b;
    aero_extended_setup s;
    aero_diag store[128];
    aero_diags notes;
    size_t n_mach;
    aero_extended_point mach[MAX_PTS];
    size_t n_alpha;
    aero_extended_alpha_point alpha[MAX_PTS];
    aero_stability_result r;
    aero_diag stream_store[192];
    aero_diags stream;   /* the methods' notes, then the last run's findings */
} fixture;

static fixture *prepare(aero_vehicle v, const double *mach, size_t n_mach, const double *alpha_deg,
                        size_t n_alpha)
{
    fixture *f = calloc(1, sizeof *f);
    assert_non_null(f);
    prepare_case(&f->p, v);
    f->notes = aero_diags_over(f->store, 128);
    assert_int_equal(aero_barrowman(&f->p, &f->b), AERO_OK);
    assert_int_equal(aero_extended_prepare(&f->p, &f->s, &f->notes), AERO_OK);
    f->n_mach = n_mach;
    for (size_t i = 0; i < n_mach; ++i)
        assert_int_equal(aero_extended_at_mach(&f->s, &f->p, mach[i], &f->mach[i], &f->notes),
                         AERO_OK);
    aero_extended_point base;
    assert_int_equal(aero_extended_at_mach(&f->s, &f->p, 0.3, &base, &f->notes), AERO_OK);
    f->n_alpha = n_alpha;
    for (size_t i = 0; i < n_alpha; ++i)
        assert_int_equal(aero_extended_at_alpha(&f->s, &f->p, &base, alpha_deg[i] * PI / 180.0,
                                                &f->alpha[i], &f->notes),
                         AERO_OK);
    return f;
}

static const double MACH[] = {0.1, 0.3, 0.5, 0.7, 0.9, 1.0, 1.1, 1.2, 1.5, 2.0};
static const double ALPHA[] = {0, 2, 4, 6, 8, 10};
#define N(a) (sizeof(a) / sizeof((a)[0]))

static fixture *standard(aero_vehicle v) { return prepare(v, MACH, N(MACH), ALPHA, N(ALPHA)); }

static void run(fixture *f)
{
    aero_stability_input in = {&f->p,    &f->b,      &f->s, f->mach, f->n_mach,
                               f->alpha, f->n_alpha, NULL,  NULL};
    f->stream = aero_diags_over(f->stream_store, 192);
    for (size_t i = 0; i < f->notes.n; ++i)
        aero_diag_add(&f->stream, &f->notes.items[i]);
    assert_int_equal(aero_stability_analyze(&in, &f->r, &f->stream), AERO_OK);
}

static bool has(const fixture *f, aero_code c)
{
    for (size_t i = 0; i < f->stream.n; ++i)
        if (f->stream.items[i].verdict && f->stream.items[i].code == c)
            return true;
    return false;
}

/* The finding with code c; fails the test when there is none. */
static aero_diag need(const fixture *f, aero_code c)
{
    for (size_t i = 0; i < f->stream.n; ++i)
        if (f->stream.items[i].verdict && f->stream.items[i].code == c)
            return f->stream.items[i];
    fail_msg("no finding %s", aero_code_name(c));
    aero_diag none;
    memset(&none, 0, sizeof none);
    return none;
}

/* Moves every CG so that the Barrowman margin is m calibres. */
static void cg_for_margin(fixture *f, double m)
{
    f->p.c.vehicle.mass.has_cg = true;
    f->p.c.vehicle.mass.cg = f->b.cp - m * f->p.geometry.reference_diameter;
    f->p.c.vehicle.mass.has_cg_burnout = false;
}

/* Replaces the Mach sweep by points whose margins about the launch CG are
 * margin[i] (only mach and cp are read by the analysis). */
static void synthetic_mach(fixture *f, const double *mach, const double *margin, size_t n)
{
    f->n_mach = n;
    for (size_t i = 0; i < n; ++i) {
        memset(&f->mach[i], 0, sizeof f->mach[i]);
        f->mach[i].mach = mach[i];
        f->mach[i].cp = f->p.c.vehicle.mass.cg + margin[i] * f->p.geometry.reference_diameter;
    }
}

static void synthetic_alpha(fixture *f, const double *deg, const double *margin, size_t n)
{
    f->n_alpha = n;
    for (size_t i = 0; i < n; ++i) {
        memset(&f->alpha[i], 0, sizeof f->alpha[i]);
        f->alpha[i].alpha = deg[i] * PI / 180.0;
        f->alpha[i].cp = f->p.c.vehicle.mass.cg + margin[i] * f->p.geometry.reference_diameter;
    }
}

/* ---- The formulas ------------------------------------------------------ */

/* Section 4, the table "from Ref. 5". */
static void suggested_margin_table(void **state)
{
    (void)state;
    aero_margin_range m = aero_suggested_margin(AERO_PROFILE_CALM, 1);
    assert_near(m.lo, 1.0, 0);
    assert_near(m.hi, 1.5, 0);
    m = aero_suggested_margin(AERO_PROFILE_WINDY, 1);
    assert_near(m.lo, 1.5, 0);
    assert_near(m.hi, 2.0, 0);
    m = aero_suggested_margin(AERO_PROFILE_JETSTREAM, 1);
    assert_near(m.lo, 2.0, 0);
    m = aero_suggested_margin(AERO_PROFILE_TRANSONIC, 1);
    assert_near(m.lo, 2.0, 0);
    m = aero_suggested_margin(AERO_PROFILE_CALM, 2);
    assert_near(m.lo, 1.0, 0);
    assert_near(m.hi, 1.0, 0);
    m = aero_suggested_margin(AERO_PROFILE_WINDY, 2);
    assert_near(m.lo, 1.0, 0);
    m = aero_suggested_margin(AERO_PROFILE_JETSTREAM, 2);
    assert_near(m.lo, 2.0, 0);
    m = aero_suggested_margin(AERO_PROFILE_TRANSONIC, 2);
    assert_near(m.hi, 2.0, 0);
    assert_true(isnan(aero_suggested_margin(AERO_PROFILE_COUNT, 1).lo));
    assert_string_equal(aero_profile_name(AERO_PROFILE_JETSTREAM), "jetstream");
    assert_string_equal(aero_verdict_name(AERO_VERDICT_WARN), "warn");
    assert_string_equal(aero_code_name(AERO_D_MARGIN_BELOW_RECOMMENDED),
                        "MARGIN_BELOW_RECOMMENDED");
    for (int c = 0; c < AERO_D_COUNT; ++c)
        assert_string_not_equal(aero_code_name((aero_code)c), "UNKNOWN");
}

/* equ. 3.2 by hand: U = 5 m/s, V = 25 m/s: alpha = atan(0.2) = 11.3099325 deg;
 * the rail-exit speed for 5 deg: 5 / tan(5 deg) = 5 / 0.08748866 = 57.15026
 * m/s; for a 3 m/s gust 34.29016 m/s. At V = 0 the gust is side-on: 90 deg. */
static void gust_angle_hand_calculation(void **state)
{
    (void)state;
    assert_rel(aero_gust_angle_deg(5.0, 25.0), 11.3099325, 1e-8);
    assert_rel(aero_min_rail_exit_speed(5.0, 5.0), 57.15026, 1e-6);
    assert_rel(aero_min_rail_exit_speed(3.0, 5.0), 34.29016, 1e-6);
    assert_near(aero_gust_angle_deg(5.0, 0.0), 90.0, 1e-12);
    assert_near(aero_gust_angle_deg(0.0, 25.0), 0.0, 1e-12);
    /* At the minimum speed the angle is the limit. */
    assert_rel(aero_gust_angle_deg(5.0, aero_min_rail_exit_speed(5.0, 5.0)), 5.0, 1e-12);
}

/* Margins 2.0, 1.6, 0.8, -0.4 at 0, 5, 10, 15 deg. To 1.0: between 5 and 10,
 * 5 + (1.6 - 1.0) x 5 / 0.8 = 8.75 deg; to 0: 10 + 0.8 x 5 / 1.2 = 13.333 deg.
 * Never to -1; at the first point for 3. The order and sign of the angles
 * do not matter. */
static void crossing_interpolation(void **state)
{
    (void)state;
    const double a[] = {0, 5, 10, 15}, m[] = {2.0, 1.6, 0.8, -0.4};
    double at = -1;
    assert_true(aero_margin_crossing(a, m, 4, 1.0, &at));
    assert_near(at, 8.75, 1e-12);
    assert_true(aero_margin_crossing(a, m, 4, 0.0, &at));
    assert_near(at, 10.0 + 0.8 * 5.0 / 1.2, 1e-12);
    assert_true(aero_margin_crossing(a, m, 4, 3.0, &at));
    assert_near(at, 0.0, 0);
    assert_false(aero_margin_crossing(a, m, 4, -1.0, &at));
    const double a2[] = {-10, 15, 0, -5}, m2[] = {0.8, -0.4, 2.0, 1.6};
    assert_true(aero_margin_crossing(a2, m2, 4, 1.0, &at));
    assert_near(at, 8.75, 1e-12);
    const double a3[] = {0, 5, 5, 10, 15}, m3[] = {2.0, 1.6, 1.6, 0.8, -0.4};   /* a repeat */
    assert_true(aero_margin_crossing(a3, m3, 5, 1.0, &at));
    assert_near(at, 8.75, 1e-12);
    assert_false(aero_margin_crossing(a, m, 0, 1.0, &at));
    assert_false(aero_margin_crossing(NULL, m, 4, 1.0, &at));
}

/* The longest list the analysis takes, shuffled, with signs: angles of
 * 0.09 k degrees (k = 0..1000, to 90) given as position 7919 k mod 1001,
 * odd k negative, margins 3 - 0.05 |angle| (linear, so the interpolated
 * crossing is exact): to 1.0 at 40 degrees, to 0 at 60. Of equal angles the
 * first given counts (5 before -5 below). One angle more is refused: the
 * order is sorted on the stack, AERO_STAB_MAX_ALPHA long. */
static void crossing_long_shuffled(void **state)
{
    (void)state;
    enum { N = AERO_STAB_MAX_ALPHA };
    static double a[N + 1], m[N + 1];
    for (size_t k = 0; k < N; ++k) {
        size_t at = k * 7919u % N;
        a[at] = (k % 2 ? -0.09 : 0.09) * (double)k;
        m[at] = 3.0 - 0.05 * 0.09 * (double)k;
    }
    double deg = -1;
    assert_true(aero_margin_crossing(a, m, N, 1.0, &deg));
    assert_near(deg, 40.0, 1e-9);
    assert_true(aero_margin_crossing(a, m, N, 0.0, &deg));
    assert_near(deg, 60.0, 1e-9);
    a[N] = 1.0;
    m[N] = 2.95;
    assert_false(aero_margin_crossing(a, m, N + 1, 1.0, &deg));
    const double t[] = {5, -5, 0, 10}, tm[] = {1.6, 9.9, 2.0, 0.8};
    assert_true(aero_margin_crossing(t, tm, 4, 1.0, &deg));
    assert_near(deg, 8.75, 1e-12);
}

static void margin_at_angle(void **state)
{
    (void)state;
    const double a[] = {0, 5, 10, 15}, m[] = {2.0, 1.6, 0.8, -0.4};
    double v = 0;
    assert_true(aero_margin_at_angle(a, m, 4, 7.0, &v));
    assert_near(v, 1.6 + (0.8 - 1.6) * 2.0 / 5.0, 1e-12);
    assert_true(aero_margin_at_angle(a, m, 4, 10.0, &v));
    assert_near(v, 0.8, 1e-12);
    assert_true(aero_margin_at_angle(a, m, 4, 15.0, &v));
    assert_near(v, -0.4, 1e-12);
    assert_false(aero_margin_at_angle(a, m, 4, 15.5, &v));
    const double a1[] = {4, 8}, m1[] = {3.0, 2.0};
    assert_true(aero_margin_at_angle(a1, m1, 2, 1.0, &v));   /* below the first: held */
    assert_near(v, 3.0, 0);
}

/* The damping block by hand. Three lift terms about a CG at 0.30 m on a
 * 0.05 m body (S = pi 0.025^2 = 1.963495e-3 m^2), sea-level air 1.225
 * kg/m^3, V = 30 m/s, I = 0.02 kg m^2:
 *   nose  CN_a  2.0 at 0.05 m: l = -0.25
 *   fins  CN_a 20.0 at 0.45 m: l = +0.15
 *   tail  CN_a -0.5 at 0.48 m: l = +0.18
 * sum CN_a l   = -0.5 + 3.0 - 0.09        = 2.41 m
 * sum CN_a l^2 = 0.125 + 0.45 - 0.0162    = 0.5588 m^2
 * CM_alpha (4.2) = -2.41 / 0.05           = -48.2 per rad
 * q = 1/2 1.225 30^2                      = 551.25 Pa
 * C1 = q S sum CN_a l = 551.25 x 1.963495e-3 x 2.41 = 2.608528 N m/rad
 * C2A (4.20) = 1/2 rho V S sum CN_a l^2 = 18.375 x 1.963495e-3 x 0.5588
 *            = 0.02016107 N m s/rad (= q S sum / V, 4.19 with 4.9)
 * omega = sqrt(C1 / I) = sqrt(130.4264)   = 11.42044 rad/s
 * zeta = C2A / (2 sqrt(I C1)) = 0.02016107 / (2 x 0.2284082) = 0.04413375
 * sigma = 2 pi sqrt(I / (1/2 rho S d 48.2)) = 2 pi sqrt(0.02 / 2.898365e-3)
 *       = 2 pi x 2.626871 = 16.50511 m, which is V x 2 pi / omega. */
static void damping_hand_calculation(void **state)
{
    (void)state;
    const aero_lift_term t[] = {{2.0, 0.05}, {20.0, 0.45}, {-0.5, 0.48}};
    double S = PI * 0.025 * 0.025;
    aero_damping d;
    assert_int_equal(aero_damping_compute(t, 3, 0.30, 0.05, S, 1.225, 30.0, true, 0.02, &d),
                     AERO_OK);
    assert_true(d.valid);
    assert_rel(d.cn_alpha, 21.5, 1e-12);
    assert_rel(d.cm_alpha, -48.2, 1e-12);
    assert_rel(d.dynamic_pressure, 551.25, 1e-12);
    assert_rel(d.corrective_moment, 2.608528, 1e-6);
    assert_rel(d.damping_moment, 0.02016107, 1e-6);
    assert_rel(d.damping_moment, 0.5 * 1.225 * 30.0 * S * 0.5588, 1e-12);   /* 4.20 */
    assert_true(d.oscillates);
    assert_rel(d.natural_frequency, 11.42044, 1e-6);
    assert_rel(d.damping_ratio, 0.04413375, 1e-6);
    assert_true(d.has_wavelength);
    assert_rel(d.wavelength, 16.50511, 1e-6);
    assert_rel(d.wavelength, 30.0 * 2.0 * PI / d.natural_frequency, 1e-12);
    /* The terms: their shares add up, the forebody's corrective share is
     * destabilising (its CP is ahead of the CG) and every l^2 term of a
     * lifting component damps. */
    double c1 = 0, c2 = 0;
    for (size_t i = 0; i < d.n_terms; ++i) {
        c1 += d.terms[i].corrective;
        c2 += d.terms[i].damping;
    }
    assert_rel(c1, d.corrective_moment, 1e-12);
    assert_rel(c2, d.damping_moment, 1e-12);
    assert_true(d.terms[0].corrective < 0 && d.terms[0].damping > 0);
    assert_true(d.terms[2].damping < 0);   /* the boat-tail's negative lift */
    /* The frequency scales with V, the ratio and the wavelength do not. */
    aero_damping d2;
    assert_int_equal(aero_damping_compute(t, 3, 0.30, 0.05, S, 1.225, 60.0, true, 0.02, &d2),
                     AERO_OK);
    assert_rel(d2.natural_frequency, 2.0 * d.natural_frequency, 1e-12);
    assert_rel(d2.damping_ratio, d.damping_ratio, 1e-12);
    assert_rel(d2.wavelength, d.wavelength, 1e-12);
}

/* 4.9: V is held at >= 1 m/s in the damping angles. At V = 0.5 m/s,
 * C2A = 1/2 rho V^2 S sum / 1.0 = 0.5 x 1.225 x 0.25 x S x 0.5588
 *     = 1.680089e-4 N m s/rad, half of 4.20's 1/2 rho V S sum. */
static void damping_speed_guard(void **state)
{
    (void)state;
    const aero_lift_term t[] = {{2.0, 0.05}, {20.0, 0.45}, {-0.5, 0.48}};
    double S = PI * 0.025 * 0.025;
    aero_damping d;
    assert_int_equal(aero_damping_compute(t, 3, 0.30, 0.05, S, 1.225, 0.5, true, 0.02, &d),
                     AERO_OK);
    assert_near(d.guarded_speed, 1.0, 0);
    assert_rel(d.damping_moment, 1.680089e-4, 1e-6);
    assert_rel(d.damping_moment, 0.5 * (0.5 * 1.225 * 0.5 * S * 0.5588), 1e-12);
    /* At rest: no oscillation, but the wavelength (no airspeed in it). */
    assert_int_equal(aero_damping_compute(t, 3, 0.30, 0.05, S, 1.225, 0.0, true, 0.02, &d),
                     AERO_OK);
    assert_false(d.oscillates);
    assert_true(d.has_wavelength);
    assert_rel(d.wavelength, 16.50511, 1e-6);
    assert_near(d.damping_moment, 0.0, 0);
}

static void damping_unstable_and_arguments(void **state)
{
    (void)state;
    /* The CG aft of the CP: cm_alpha > 0, nothing oscillates. */
    const aero_lift_term t[] = {{2.0, 0.05}, {20.0, 0.45}};
    double S = PI * 0.025 * 0.025;
    aero_damping d;
    assert_int_equal(aero_damping_compute(t, 2, 0.47, 0.05, S, 1.225, 30.0, true, 0.02, &d),
                     AERO_OK);
    assert_true(d.cm_alpha > 0);
    assert_false(d.oscillates);
    assert_false(d.has_wavelength);
    /* No inertia: the moments, nothing else. */
    assert_int_equal(aero_damping_compute(t, 2, 0.30, 0.05, S, 1.225, 30.0, false, 0.0, &d),
                     AERO_OK);
    assert_true(d.valid && !d.has_inertia && !d.oscillates && !d.has_wavelength);
    assert_int_equal(aero_damping_compute(t, 2, 0.30, 0.0, S, 1.225, 30.0, true, 0.02, &d),
                     AERO_E_ARG);
    assert_int_equal(aero_damping_compute(t, 2, 0.30, 0.05, S, 1.225, -1.0, true, 0.02, &d),
                     AERO_E_ARG);
    assert_int_equal(aero_damping_compute(NULL, 2, 0.30, 0.05, S, 1.225, 30.0, true, 0.02, &d),
                     AERO_E_ARG);
    assert_int_equal(
        aero_damping_compute(t, 2, (double)NAN, 0.05, S, 1.225, 30.0, true, 0.02, NULL),
        AERO_E_ARG);
}

/* ---- The analysis ------------------------------------------------------- */

/* alpha3 as it is: margins from both methods, the minimum and where; a pass
 * with the weathercock note only (no launch given). */
static void margins_both_methods(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());
    run(f);
    const aero_stability_result *r = &f->r;
    assert_int_equal(r->n_cg, 2);   /* cg and cg_burnout */
    assert_int_equal(r->cg[0].kind, AERO_CG_LAUNCH);
    assert_int_equal(r->cg[1].kind, AERO_CG_BURNOUT);
    assert_rel(r->cg[0].barrowman.calibers, f->b.margin.calibers, 1e-12);
    assert_rel(r->cg[1].barrowman.calibers, f->b.margin_burnout.calibers, 1e-12);
    double lo = 1e9, at = -1;
    for (size_t i = 0; i < f->n_mach; ++i)
        if (f->mach[i].margin.calibers < lo) {
            lo = f->mach[i].margin.calibers;
            at = f->mach[i].mach;
        }
    assert_rel(r->cg[0].ext_min.calibers, lo, 1e-12);
    assert_near(r->cg[0].ext_min_mach, at, 0);
    /* The governing minimum is the lower of the two methods over both CGs:
     * here the launch CG (the burnout CG lies further forward). */
    assert_true(r->has_margin);
    assert_int_equal(r->min_cg, 0);
    assert_rel(r->min.calibers, fmin(lo, f->b.margin.calibers), 1e-12);
    assert_rel(r->min.percent_length,
               r->min.calibers * f->p.geometry.reference_diameter / f->p.geometry.length * 100.0,
               1e-9);
    /* At angle: the alpha block's margins, in calibres about the CG. */
    assert_true(r->cg[0].has_alpha);
    for (size_t i = 0; i < f->n_alpha; ++i)
        assert_true(f->alpha[i].margin.calibers >= r->cg[0].alpha_min_margin - 1e-12);
    assert_int_equal(r->verdict, AERO_VERDICT_PASS);
    assert_true(has(f, AERO_D_MARGIN_WEATHERCOCK));
    assert_false(has(f, AERO_D_GUST_ANGLE_HIGH));
    free(f);
}

static void rule_no_cg(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.mass.has_cg = v.mass.has_cg_burnout = false;
    fixture *f = standard(v);
    run(f);
    aero_diag x = need(f, AERO_D_NO_CG);
    assert_int_equal(x.severity, AERO_ERROR);
    assert_int_equal(x.at.part, AERO_PART_MASS);
    assert_int_equal(x.at.field, AERO_FIELD_CG);
    assert_false(f->r.has_margin);
    assert_int_equal(f->r.verdict, AERO_VERDICT_FAIL);
    /* CG positions over the burn alone are enough. */
    f->p.c.flight.n_cg_positions = 1;
    f->p.c.flight.cg_positions[0] = 0.175;
    run(f);
    assert_false(has(f, AERO_D_NO_CG));
    assert_int_equal(f->r.cg[0].kind, AERO_CG_POSITION);
    free(f);
}

/* The CG aft of the CP: unstable, fail; the pointer is the CG. */
static void rule_margin_negative(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());
    cg_for_margin(f, -0.3);
    run(f);
    aero_diag x = need(f, AERO_D_MARGIN_NEGATIVE);
    assert_int_equal(x.severity, AERO_ERROR);
    assert_true(x.value < 0);
    assert_int_equal(x.at.field, AERO_FIELD_CG);
    assert_false(has(f, AERO_D_MARGIN_BELOW_MINIMUM));   /* the worst one only */
    assert_int_equal(f->r.verdict, AERO_VERDICT_FAIL);
    free(f);
}

/* Barrowman 0.6 calibres, the extended method 0.9, 0.7, 0.55 and 0.8 at
 * Mach 0.3, 0.9, 1.1 and 2.0: the minimum is 0.55 at Mach 1.1 (extended),
 * under the paper's one calibre: fail; with the minimum at 0.4 it passes
 * that rule (and is still under the table's 1.0: warn). */
/* A body alone (alpha3 without its fins): analysed, and failed with the
 * reason. Its Barrowman CP is the nose's, 0.466 x 70 mm = 32.62 mm (3.12),
 * and with the CG at 175 mm the margin is (32.62 - 175) / 24 = -5.9325
 * calibres. */
static void rule_no_fins(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.n_fin_sets = 0;
    fixture *f = standard(v);
    run(f);
    aero_diag x = need(f, AERO_D_NO_FINS);
    assert_int_equal(x.severity, AERO_ERROR);
    assert_rel(x.value, 0.03262, 1e-9);
    assert_true(has(f, AERO_D_MARGIN_NEGATIVE));
    assert_rel(f->r.cg[0].barrowman.calibers, (0.03262 - 0.175) / 0.024, 1e-9);
    assert_int_equal(f->r.verdict, AERO_VERDICT_FAIL);
    free(f);
}

static void rule_margin_below_minimum(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());
    cg_for_margin(f, 0.6);
    static const double mach[] = {0.3, 0.9, 1.1, 2.0}, margin[] = {0.9, 0.7, 0.55, 0.8};
    synthetic_mach(f, mach, margin, N(mach));
    run(f);
    aero_diag x = need(f, AERO_D_MARGIN_BELOW_MINIMUM);
    assert_int_equal(x.severity, AERO_ERROR);
    assert_near(x.limit, 1.0, 0);
    assert_rel(x.value, 0.55, 1e-12);
    assert_int_equal(x.method, AERO_METHOD_EXTENDED);
    assert_rel(x.mach, 1.1, 0);
    assert_int_equal(f->r.verdict, AERO_VERDICT_FAIL);
    f->p.c.limits.min_margin = 0.4;
    run(f);
    assert_false(has(f, AERO_D_MARGIN_BELOW_MINIMUM));
    assert_true(has(f, AERO_D_MARGIN_BELOW_RECOMMENDED));
    assert_int_equal(f->r.verdict, AERO_VERDICT_WARN);
    free(f);
}

/* 1.3 calibres: passes calm (1.0), warns windy (1.5) whether declared or
 * derived from the wind, passes windy in stage 2 (1.0), warns for an
 * override of 2. */
static void rule_margin_below_recommended(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());
    cg_for_margin(f, 1.45);
    run(f);
    double m = f->r.min.calibers;
    assert_true(m > 1.2 && m < 1.5);
    assert_false(has(f, AERO_D_MARGIN_BELOW_RECOMMENDED));
    assert_int_equal(f->r.rec.governing, AERO_PROFILE_CALM);
    assert_int_equal(f->r.verdict, AERO_VERDICT_PASS);

    f->p.c.flight.has_profile = true;
    f->p.c.flight.profile = AERO_PROFILE_WINDY;
    run(f);
    aero_diag x = need(f, AERO_D_MARGIN_BELOW_RECOMMENDED);
    assert_int_equal(x.severity, AERO_WARNING);
    assert_near(x.limit, 1.5, 0);
    assert_int_equal(f->r.verdict, AERO_VERDICT_WARN);

    f->p.c.flight.has_profile = false;
    f->p.c.flight.has_wind_speed = true;
    f->p.c.flight.wind_speed = 3.3;   /* under Beaufort 3 */
    run(f);
    assert_false(has(f, AERO_D_MARGIN_BELOW_RECOMMENDED));
    f->p.c.flight.wind_speed = 3.4;
    run(f);
    assert_true(f->r.rec.derived[AERO_PROFILE_WINDY]);
    assert_true(has(f, AERO_D_MARGIN_BELOW_RECOMMENDED));

    f->p.c.flight.stage = 2;
    run(f);
    assert_near(f->r.rec.recommended, 1.0, 0);
    assert_false(has(f, AERO_D_MARGIN_BELOW_RECOMMENDED));

    f->p.c.flight.stage = 1;
    f->p.c.flight.has_wind_speed = false;
    f->p.c.flight.has_peak_altitude = true;
    f->p.c.flight.peak_altitude = 12000;   /* the jetstream: 2.0 */
    run(f);
    assert_int_equal(f->r.rec.governing, AERO_PROFILE_JETSTREAM);
    assert_true(has(f, AERO_D_MARGIN_BELOW_RECOMMENDED));

    f->p.c.flight.has_peak_altitude = false;
    f->p.c.limits.has_recommended_margin = true;
    f->p.c.limits.recommended_margin = 2.0;
    run(f);
    assert_true(f->r.rec.overridden);
    assert_true(has(f, AERO_D_MARGIN_BELOW_RECOMMENDED));
    free(f);
}

/* Over 3 calibres: info, and the verdict stays pass; a threshold of 4
 * silences it. */
static void rule_weathercock(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());
    cg_for_margin(f, 3.5);
    run(f);
    aero_diag x = need(f, AERO_D_MARGIN_WEATHERCOCK);
    assert_int_equal(x.severity, AERO_INFO);
    assert_rel(x.value, 3.5, 1e-9);
    assert_int_equal(f->r.verdict, AERO_VERDICT_PASS);
    f->p.c.limits.weathercock = 4.0;
    run(f);
    assert_false(has(f, AERO_D_MARGIN_WEATHERCOCK));
    cg_for_margin(f, 2.0);
    f->p.c.limits.weathercock = 3.0;
    run(f);
    assert_false(has(f, AERO_D_MARGIN_WEATHERCOCK));
    free(f);
}

/* A hybrid: the CG over the burn moves aft, the last position governs. */
static void rule_cg_moves_aft(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());
    cg_for_margin(f, 2.0);
    double cg0 = f->p.c.vehicle.mass.cg, d = f->p.geometry.reference_diameter;
    f->p.c.flight.n_cg_positions = 3;
    f->p.c.flight.cg_positions[0] = cg0;
    f->p.c.flight.cg_positions[1] = cg0 + 0.3 * d;
    f->p.c.flight.cg_positions[2] = cg0 + 0.6 * d;
    run(f);
    assert_int_equal(f->r.n_cg, 4);
    aero_diag x = need(f, AERO_D_CG_MOVES_AFT);
    assert_int_equal(x.at.part, AERO_PART_FLIGHT);
    assert_int_equal(x.at.index, 2);
    assert_rel(x.extra, 0.6 * d, 1e-9);
    assert_rel(f->r.cg[3].barrowman.calibers, 1.4, 1e-9);
    assert_int_equal(f->r.min_cg, 3);
    assert_false(has(f, AERO_D_MARGIN_BELOW_RECOMMENDED));   /* 1.4 > 1.0 */
    /* Moved further, the last position fails. */
    f->p.c.flight.cg_positions[2] = cg0 + 1.5 * d;
    run(f);
    x = need(f, AERO_D_MARGIN_BELOW_MINIMUM);
    assert_int_equal(x.at.part, AERO_PART_FLIGHT);
    /* Forward over the burn (a solid motor): nothing. */
    f->p.c.flight.cg_positions[1] = cg0 - 0.3 * d;
    f->p.c.flight.cg_positions[2] = cg0 - 0.6 * d;
    run(f);
    assert_false(has(f, AERO_D_CG_MOVES_AFT));
    free(f);
}

/* Transonic loss: margins 2.0, 2.1 before Mach 0.8, 1.5, 1.2 in the zone:
 * loss 2.1 - 1.2 = 0.9 calibres at Mach 1.1, a warning; 0.3 is info; a
 * margin that grows is nothing. */
static void rule_transonic_loss(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());
    cg_for_margin(f, 2.5);
    const double m[] = {0.5, 0.7, 0.9, 1.1, 1.5};
    const double sm[] = {2.0, 2.1, 1.5, 1.2, 1.8};
    synthetic_mach(f, m, sm, 5);
    run(f);
    const aero_cg_stability *c = &f->r.cg[0];
    assert_true(c->has_transonic);
    assert_rel(c->subsonic_max, 2.1, 1e-9);
    assert_near(c->subsonic_max_mach, 0.7, 0);
    assert_rel(c->transonic_min, 1.2, 1e-9);
    assert_near(c->transonic_min_mach, 1.1, 0);
    assert_rel(c->transonic_loss, 0.9, 1e-9);
    aero_diag x = need(f, AERO_D_TRANSONIC_MARGIN_LOSS);
    assert_int_equal(x.severity, AERO_WARNING);
    assert_true(x.has_mach);
    assert_near(x.mach, 1.1, 0);
    assert_int_equal(x.axis, AERO_AXIS_MACH);
    /* The minimum is the extended method's, at Mach 1.1. */
    assert_int_equal(f->r.min_method, AERO_METHOD_EXTENDED);
    assert_near(f->r.min_mach, 1.1, 0);

    const double sm2[] = {2.0, 2.1, 2.0, 1.8, 1.9};
    synthetic_mach(f, m, sm2, 5);
    run(f);
    x = need(f, AERO_D_TRANSONIC_MARGIN_LOSS);
    assert_int_equal(x.severity, AERO_INFO);
    assert_rel(x.value, 0.3, 1e-9);

    const double sm3[] = {2.0, 2.1, 2.3, 2.6, 2.9};
    synthetic_mach(f, m, sm3, 5);
    run(f);
    assert_false(has(f, AERO_D_TRANSONIC_MARGIN_LOSS));
    assert_true(f->r.cg[0].transonic_loss < 0);   /* a gain, reported as such */
    free(f);
}

/* The envelope: a peak Mach limits the points; beyond the sweep it warns;
 * a transonic flight without a point in 0.8..1.2 warns. */
static void rule_envelope(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());
    cg_for_margin(f, 2.5);
    const double m[] = {0.1, 0.3, 0.5, 1.1, 1.5};
    const double sm[] = {2.4, 2.4, 2.4, 0.5, 2.0};
    synthetic_mach(f, m, sm, 5);
    f->p.c.flight.has_peak_mach = true;
    f->p.c.flight.peak_mach = 0.6;   /* never reaches the dip at 1.1 */
    run(f);
    assert_int_equal(f->r.n_envelope, 3);
    assert_false(has(f, AERO_D_MARGIN_BELOW_MINIMUM));
    assert_false(has(f, AERO_D_PEAK_MACH_BEYOND_SWEEP));
    assert_false(has(f, AERO_D_TRANSONIC_NOT_ANALYSED));
    f->p.c.flight.peak_mach = 1.2;   /* transonic: 2.0 recommended, and the dip counts */
    run(f);
    assert_true(f->r.rec.derived[AERO_PROFILE_TRANSONIC]);
    assert_true(has(f, AERO_D_MARGIN_BELOW_MINIMUM));
    assert_near(f->r.min_mach, 1.1, 0);

    const double m2[] = {0.1, 0.3, 0.5};
    const double sm2[] = {2.4, 2.4, 2.4};
    synthetic_mach(f, m2, sm2, 3);
    f->p.c.flight.peak_mach = 1.5;
    run(f);
    aero_diag x = need(f, AERO_D_PEAK_MACH_BEYOND_SWEEP);
    assert_near(x.value, 1.5, 0);
    assert_near(x.limit, 0.5, 0);
    x = need(f, AERO_D_TRANSONIC_NOT_ANALYSED);
    assert_int_equal(x.severity, AERO_WARNING);
    assert_int_equal(f->r.verdict, AERO_VERDICT_WARN);
    /* A declared transonic profile without a peak Mach: the same. */
    f->p.c.flight.has_peak_mach = false;
    f->p.c.flight.has_profile = true;
    f->p.c.flight.profile = AERO_PROFILE_TRANSONIC;
    run(f);
    assert_true(has(f, AERO_D_TRANSONIC_NOT_ANALYSED));
    assert_false(has(f, AERO_D_PEAK_MACH_BEYOND_SWEEP));
    free(f);
}

/* L/d over 20: the table adds 1.0; at 20 it does not. */
static void rule_slender(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.body[0].length = 0.70;   /* 0.77 m on 24 mm: 32 calibres */
    v.fin_sets[0].position = 0.72;
    fixture *f = standard(v);
    cg_for_margin(f, 1.5);   /* Barrowman 1.5, the extended method above it: */
    static const double mach[] = {0.3, 0.5}, margin[] = {1.6, 1.55};
    synthetic_mach(f, mach, margin, N(mach));
    run(f);
    aero_diag x = need(f, AERO_D_SLENDER_VEHICLE);
    assert_int_equal(x.severity, AERO_INFO);
    assert_rel(x.value, 0.77 / 0.024, 1e-9);
    assert_true(f->r.rec.slender);
    assert_near(f->r.rec.recommended, 2.0, 1e-12);
    if (!has(f, AERO_D_MARGIN_BELOW_RECOMMENDED))
        fail_msg("min %g (%s at Mach %g), recommended %g; first finding %s", f->r.min.calibers,
                 f->r.min_method == AERO_METHOD_BARROWMAN ? "Barrowman" : "extended", f->r.min_mach,
                 f->r.rec.recommended, aero_code_name(f->stream.items[f->notes.n].code));
    f->p.c.limits.slender_calibers = 40.0;
    run(f);
    assert_false(has(f, AERO_D_SLENDER_VEHICLE));
    assert_near(f->r.rec.recommended, 1.0, 1e-12);
    free(f);

    f = standard(hpr_boattail());   /* 2.0 m on 0.1 m: exactly 20 */
    run(f);
    assert_false(has(f, AERO_D_SLENDER_VEHICLE));
    free(f);
}

/* Margin vs angle: falls to the minimum at 8.75 deg and to zero at 13.3
 * deg (the hand calculation above, on the vehicle). */
static void rule_alpha_margin(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());
    cg_for_margin(f, 2.0);
    const double a[] = {0, 5, 10, 15}, m[] = {2.0, 1.6, 0.8, -0.4};
    synthetic_alpha(f, a, m, 4);
    run(f);
    const aero_cg_stability *c = &f->r.cg[0];
    assert_true(c->has_alpha_at_min_margin);
    assert_near(c->alpha_at_min_margin_deg, 8.75, 1e-9);
    assert_true(c->has_alpha_at_zero);
    assert_near(c->alpha_at_zero_deg, 10.0 + 0.8 * 5.0 / 1.2, 1e-9);
    assert_near(c->alpha_min_margin, -0.4, 1e-9);
    assert_near(c->alpha_min_at_deg, 15.0, 1e-9);
    aero_diag x = need(f, AERO_D_ALPHA_MARGIN_ZERO);
    assert_int_equal(x.severity, AERO_WARNING);
    assert_true(x.has_alpha);
    assert_near(x.alpha_deg, 13.3333333333, 1e-6);
    x = need(f, AERO_D_ALPHA_MARGIN_BELOW_MINIMUM);
    assert_int_equal(x.severity, AERO_INFO);
    assert_near(x.alpha_deg, 8.75, 1e-9);
    assert_int_equal(f->r.verdict, AERO_VERDICT_WARN);
    /* The real alpha3: its margin grows with angle. */
    free(f);
    f = standard(alpha3());
    run(f);
    assert_false(has(f, AERO_D_ALPHA_MARGIN_ZERO));
    assert_false(has(f, AERO_D_ALPHA_MARGIN_BELOW_MINIMUM));
    free(f);
}

/* The gust at rail exit on the same margins: 5 m/s at 25 m/s is 11.31 deg:
 * over 5 deg (warning, with the 57.15 m/s needed); the margin there is
 * 0.8 + (-1.2) x 1.31 / 5 = 0.4856: under the minimum (warning). A 8 m/s
 * gust at 25 m/s (17.7 deg) lies beyond the sweep; at 20 m/s, 5 m/s gives
 * 14.04 deg, margin -0.31: fail. */
static void rule_gust(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());
    cg_for_margin(f, 2.0);
    const double a[] = {0, 5, 10, 15}, m[] = {2.0, 1.6, 0.8, -0.4};
    synthetic_alpha(f, a, m, 4);
    f->p.c.flight.has_wind_speed = f->p.c.flight.has_rail_exit_speed = true;
    f->p.c.flight.wind_speed = 5.0;
    f->p.c.flight.rail_exit_speed = 25.0;
    run(f);
    assert_true(f->r.gust.has_angle);
    assert_rel(f->r.gust.angle_deg, 11.3099325, 1e-8);
    assert_rel(f->r.gust.min_rail_exit_speed, 57.15026, 1e-6);
    aero_diag x = need(f, AERO_D_GUST_ANGLE_HIGH);
    assert_int_equal(x.severity, AERO_WARNING);
    assert_int_equal(x.at.field, AERO_FIELD_RAIL_EXIT_SPEED);
    assert_rel(x.extra, 57.15026, 1e-6);
    assert_true(f->r.gust.has_margin);
    double want = 0.8 + (-0.4 - 0.8) * (11.3099325 - 10.0) / 5.0;
    assert_rel(f->r.gust.margin, want, 1e-6);
    x = need(f, AERO_D_GUST_MARGIN_BELOW_MINIMUM);
    assert_near(x.alpha_deg, 11.3099325, 1e-6);

    f->p.c.flight.rail_exit_speed = 20.0;   /* atan(0.25) = 14.036 deg */
    run(f);
    x = need(f, AERO_D_GUST_MARGIN_NEGATIVE);
    assert_int_equal(x.severity, AERO_ERROR);
    assert_false(has(f, AERO_D_ALPHA_MARGIN_ZERO));   /* said by the gust finding */
    assert_int_equal(f->r.verdict, AERO_VERDICT_FAIL);

    f->p.c.flight.wind_speed = 8.0;
    f->p.c.flight.rail_exit_speed = 25.0;   /* 17.7 deg */
    run(f);
    x = need(f, AERO_D_GUST_ANGLE_OUTSIDE_SWEEP);
    assert_near(x.limit, 15.0, 1e-9);
    assert_false(f->r.gust.has_margin);

    /* A gust speed over the mean wind is U; a fast rail exit passes. */
    f->p.c.flight.wind_speed = 2.0;
    f->p.c.flight.has_gust_speed = true;
    f->p.c.flight.gust_speed = 3.0;
    f->p.c.flight.rail_exit_speed = 40.0;   /* 4.29 deg */
    run(f);
    assert_rel(f->r.gust.angle_deg, atan(3.0 / 40.0) * 180.0 / PI, 1e-12);
    assert_false(has(f, AERO_D_GUST_ANGLE_HIGH));
    assert_false(has(f, AERO_D_GUST_MARGIN_BELOW_MINIMUM));
    assert_false(has(f, AERO_D_GUST_MARGIN_NEGATIVE));
    /* Wind without a rail-exit speed: the speed needed, no angle. */
    f->p.c.flight.has_rail_exit_speed = false;
    run(f);
    assert_false(f->r.gust.has_angle);
    assert_true(f->r.gust.has_min_rail_exit_speed);
    free(f);
}

/* A 14 deg boat-tail half-angle separates (section 8); the 5.7 deg one of
 * hpr_boattail does not. */
static void rule_boattail_separation(void **state)
{
    (void)state;
    fixture *f = standard(hpr_boattail());
    run(f);
    assert_false(has(f, AERO_D_BOATTAIL_SEPARATION));
    free(f);
    aero_vehicle v = hpr_boattail();
    v.body[1].length = 0.04;   /* 0.01 m over 0.04 m: 14.0 deg */
    v.fin_sets[0].position = 1.62 - 0.06;
    fixture *g = standard(v);
    run(g);
    aero_diag x = need(g, AERO_D_BOATTAIL_SEPARATION);
    assert_int_equal(x.severity, AERO_WARNING);
    /* one diagnostic: the extended method's note, taken up as a reason */
    size_t same = 0;
    for (size_t i = 0; i < g->stream.n; ++i)
        same += g->stream.items[i].code == AERO_D_BOATTAIL_SEPARATION;
    assert_int_equal(same, 1);
    assert_int_equal(x.count, 1);
    assert_int_equal(x.at.part, AERO_PART_BODY);
    assert_int_equal(x.at.index, 1);
    assert_rel(x.value, atan(0.01 / 0.04) * 180.0 / PI, 1e-9);
    free(g);
}

/* Fin aspect ratio outside 1..4 and thickness over 10 % of the MAC. */
static void rule_fins_outside_data(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());   /* AR 2.5, 2.4 mm on a 41 mm MAC */
    run(f);
    assert_false(has(f, AERO_D_FIN_ASPECT_RATIO));
    assert_false(has(f, AERO_D_FIN_THICKNESS));
    free(f);
    aero_vehicle v = alpha3();
    v.fin_sets[0].span = 0.09;   /* AR 2 x 0.0081 / 0.0036 = 4.5 */
    v.fin_sets[0].thickness = 0.006;
    fixture *g = standard(v);
    run(g);
    aero_diag x = need(g, AERO_D_FIN_ASPECT_RATIO);
    assert_rel(x.value, 4.5, 1e-9);
    assert_int_equal(x.at.field, AERO_FIELD_SPAN);
    x = need(g, AERO_D_FIN_THICKNESS);
    /* MAC = 2/3 x 50 x (1 + 0.6 + 0.36) / 1.6 = 40.833 mm: 6 / 40.833 = 0.147 */
    assert_rel(x.value, 0.006 / (2.0 / 3.0 * 0.05 * 1.96 / 1.6), 1e-9);
    assert_int_equal(x.at.field, AERO_FIELD_THICKNESS);
    assert_int_equal(g->r.verdict, AERO_VERDICT_WARN);
    free(g);
}

/* The damping block on the vehicle: the speed it is taken at, its terms
 * against the extended method at that Mach, the notes. */
static void damping_on_vehicle(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());
    f->p.c.vehicle.mass.has_pitch_inertia = true;
    f->p.c.vehicle.mass.pitch_inertia = 4e-4;
    f->p.c.flight.has_rail_exit_speed = true;
    f->p.c.flight.rail_exit_speed = 15.0;
    run(f);
    const aero_damping *d = &f->r.damping;
    assert_true(d->valid);
    assert_int_equal(d->source, AERO_SPEED_RAIL_EXIT);
    assert_near(d->speed, 15.0, 0);
    assert_rel(d->mach, 15.0 / f->s.air.speed_of_sound, 1e-12);
    assert_rel(d->density, 1.225, 1e-3);
    aero_extended_point p;
    assert_int_equal(aero_extended_at_mach(&f->s, &f->p, d->mach, &p, NULL), AERO_OK);
    assert_int_equal(d->n_terms, p.n);
    assert_rel(d->cn_alpha, p.cn_alpha, 1e-12);
    /* 4.2 about the CG is -CN_alpha x the static margin. */
    assert_rel(d->cm_alpha,
               -p.cn_alpha * (p.cp - f->p.c.vehicle.mass.cg) / f->p.geometry.reference_diameter,
               1e-9);
    assert_true(d->oscillates);
    assert_true(d->damping_ratio > 0 && d->damping_ratio < 1);
    assert_rel(d->wavelength, 15.0 * 2.0 * PI / d->natural_frequency, 1e-9);
    assert_true(has(f, AERO_D_DAMPING_SINGLE_PLANE));
    assert_false(has(f, AERO_D_NO_PITCH_INERTIA));
    assert_false(has(f, AERO_D_DAMPING_NEGATIVE));

    f->p.c.flight.has_damping_speed = true;
    f->p.c.flight.damping_speed = 60.0;
    run(f);
    assert_int_equal(f->r.damping.source, AERO_SPEED_DAMPING_SPEED);
    assert_near(f->r.damping.speed, 60.0, 0);

    f->p.c.flight.has_damping_speed = f->p.c.flight.has_rail_exit_speed = false;
    f->p.c.vehicle.mass.has_pitch_inertia = false;
    run(f);
    assert_int_equal(f->r.damping.source, AERO_SPEED_ALPHA_MACH);
    assert_rel(f->r.damping.speed, 0.3 * f->s.air.speed_of_sound, 1e-12);
    assert_false(f->r.damping.oscillates);
    assert_true(has(f, AERO_D_NO_PITCH_INERTIA));
    assert_true(has(f, AERO_D_DAMPING_SINGLE_PLANE));
    free(f);
}

/* A long boat-tail far aft of the CG and small fins: its negative lift,
 * weighted by l^2, outweighs the rest: C2A < 0 (the vehicle is unstable
 * too, as such a vehicle is). */
static void rule_damping_negative(void **state)
{
    (void)state;
    aero_vehicle v = {0};
    v.nose = (aero_nose){AERO_NOSE_TANGENT_OGIVE, false, 0.0, 0.30, 0.10};
    v.n_body = 2;
    v.body[0] = (aero_body){
        .type = AERO_BODY_TUBE, .length = 0.30, .fore_diameter = 0.10, .aft_diameter = 0.10};
    v.body[1] = (aero_body){
        .type = AERO_BODY_TRANSITION, .length = 0.40, .fore_diameter = 0.10, .aft_diameter = 0.03};
    v.n_fin_sets = 1;
    v.fin_sets[0] = (aero_fin_set){.count = 4,
                                   .root_chord = 0.10,
                                   .tip_chord = 0.05,
                                   .span = 0.05,
                                   .sweep_kind = AERO_SWEEP_LENGTH,
                                   .sweep = 0.05,
                                   .has_thickness = true,
                                   .thickness = 0.003,
                                   .cross_section = AERO_FIN_SQUARE,
                                   .position = 0.45};
    v.mass.has_cg = true;
    v.mass.cg = 0.30;
    fixture *f = standard(v);
    run(f);
    assert_true(f->r.damping.valid);
    assert_true(f->r.damping.damping_moment < 0);
    aero_diag x = need(f, AERO_D_DAMPING_NEGATIVE);
    assert_int_equal(x.severity, AERO_WARNING);
    free(f);
}

/* Errors come first, then warnings, then info; the verdict follows the
 * worst. */
static void ordering_and_verdict(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());
    cg_for_margin(f, 0.5);
    f->p.c.flight.has_wind_speed = f->p.c.flight.has_rail_exit_speed = true;
    f->p.c.flight.wind_speed = 5.0;
    f->p.c.flight.rail_exit_speed = 15.0;
    run(f);
    const aero_diag *prev = NULL;
    size_t n = 0;
    for (size_t i = 0; i < f->stream.n; ++i) {
        const aero_diag *d = &f->stream.items[i];
        if (!d->verdict)
            continue;
        assert_true(!prev || prev->severity >= d->severity);
        if (!prev)
            assert_int_equal(d->severity, AERO_ERROR);
        prev = d;
        ++n;
    }
    assert_true(n >= 3);
    assert_int_equal(f->r.verdict, AERO_VERDICT_FAIL);
    free(f);
}

static void arguments(void **state)
{
    (void)state;
    fixture *f = standard(alpha3());
    aero_stability_input in = {&f->p,    &f->b,      &f->s, f->mach, f->n_mach,
                               f->alpha, f->n_alpha, NULL,  NULL};
    assert_int_equal(aero_stability_analyze(NULL, &f->r, NULL), AERO_E_ARG);
    assert_int_equal(aero_stability_analyze(&in, NULL, NULL), AERO_E_ARG);
    f->p.c.limits.gust_limit_deg = 0.0;
    assert_int_equal(aero_stability_analyze(&in, &f->r, NULL), AERO_E_ARG);
    f->p.c.limits = aero_stability_default_limits();
    f->p.c.limits.min_margin = (double)NAN;
    assert_int_equal(aero_stability_analyze(&in, &f->r, NULL), AERO_E_ARG);
    f->p.c.limits = aero_stability_default_limits();
    f->p.c.flight.n_cg_positions = AERO_MAX_CG_POSITIONS + 1;
    assert_int_equal(aero_stability_analyze(&in, &f->r, NULL), AERO_E_ARG);
    f->p.c.flight.n_cg_positions = 0;
    in.barrowman = NULL;
    assert_int_equal(aero_stability_analyze(&in, &f->r, NULL), AERO_E_ARG);
    /* No sweeps at all: Barrowman alone. */
    in.barrowman = &f->b;
    in.n_mach = in.n_alpha = 0;
    assert_int_equal(aero_stability_analyze(&in, &f->r, NULL), AERO_OK);
    assert_int_equal(f->r.min_method, AERO_METHOD_BARROWMAN);
    assert_rel(f->r.min.calibers, f->b.margin.calibers, 1e-12);
    free(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(suggested_margin_table),
        cmocka_unit_test(gust_angle_hand_calculation),
        cmocka_unit_test(crossing_interpolation),
        cmocka_unit_test(crossing_long_shuffled),
        cmocka_unit_test(margin_at_angle),
        cmocka_unit_test(damping_hand_calculation),
        cmocka_unit_test(damping_speed_guard),
        cmocka_unit_test(damping_unstable_and_arguments),
        cmocka_unit_test(margins_both_methods),
        cmocka_unit_test(rule_no_cg),
        cmocka_unit_test(rule_margin_negative),
        cmocka_unit_test(rule_no_fins),
        cmocka_unit_test(rule_margin_below_minimum),
        cmocka_unit_test(rule_margin_below_recommended),
        cmocka_unit_test(rule_weathercock),
        cmocka_unit_test(rule_cg_moves_aft),
        cmocka_unit_test(rule_transonic_loss),
        cmocka_unit_test(rule_envelope),
        cmocka_unit_test(rule_slender),
        cmocka_unit_test(rule_alpha_margin),
        cmocka_unit_test(rule_gust),
        cmocka_unit_test(rule_boattail_separation),
        cmocka_unit_test(rule_fins_outside_data),
        cmocka_unit_test(damping_on_vehicle),
        cmocka_unit_test(rule_damping_negative),
        cmocka_unit_test(ordering_and_verdict),
        cmocka_unit_test(arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
