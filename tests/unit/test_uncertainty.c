/* The uncertainty of the CP and the margin (aero/uncertainty.h): a linear
 * propagation worked by hand from the paper's Barrowman equations (3.8,
 * 3.9, 3.13) for a cone and three fins; the sampled propagation against the
 * linear one within its sampling error; the sensitivities of the extended
 * method against finite differences of ten times the step; and a design
 * that passes on its nominal margin, fails on its worst case, and passes
 * after the change the analysis names. */
#include "test_util.h"

#include <stdlib.h>
#include <string.h>

#include "aero/aero.h"
#include "components/components.h"
#include "methods/extended_cp.h"
#include "model/model.h"
#include "vehicles.h"

/* ---- The hand-worked vehicle --------------------------------------------
 * Cone L_N = 0.3 m on a d = 0.1 m tube of 1.0 m; three trapezoidal fins
 * C_R = a = 0.2, C_T = b = 0.1, span s = 0.1, sweep length X_R = m = 0.1,
 * root leading edge at x_f = 1.1 (their trailing edge at the aft end); CG at
 * 0.8 m. */
static aero_vehicle cone_three_fins(void)
{
    aero_vehicle v = {0};
    v.nose = (aero_nose){AERO_NOSE_CONICAL, false, 0.0, 0.3, 0.1};
    v.n_body = 1;
    v.body[0] = (aero_body){
        .type = AERO_BODY_TUBE, .length = 1.0, .fore_diameter = 0.1, .aft_diameter = 0.1};
    v.n_fin_sets = 1;
    v.fin_sets[0] = (aero_fin_set){.count = 3,
                                   .root_chord = 0.2,
                                   .tip_chord = 0.1,
                                   .span = 0.1,
                                   .sweep_kind = AERO_SWEEP_LENGTH,
                                   .sweep = 0.1,
                                   .position = 1.1};
    v.mass.has_cg = true;
    v.mass.cg = 0.8;
    return v;
}

/* Barrowman by hand. Nose (cone): CN_N = 2, X_N = 2/3 L_N = 0.2. Fins
 * (3.8, 3.9): mid-chord line L_F = sqrt(s^2 + (m + b/2 - a/2)^2) =
 * sqrt(0.0125) = 0.111803; u = 2 L_F / (a + b) = 0.745356; D = 1 +
 * sqrt(1 + u^2) = 2.247219; F = 4 n (s/d)^2 / D = 5.339934; K = 1 + r/(s+r)
 * = 4/3; CN_F = K F = 7.119912. X_F (3.13) = x_f + m (a + 2b) / (3 (a + b))
 * + (a + b - a b / (a + b)) / 6 = 1.1 + 0.044444 + 0.038889 = 1.183333.
 * CN = 9.119912; CP = (2 X_N + CN_F X_F) / CN = 0.967688; margin (CP -
 * CG)/d = 1.67688 cal.
 *
 * Derivatives. X_F does not depend on s; the nose does not depend on x_f:
 *   dCP/dx_f = CN_F / CN = 0.780699
 *   dCP/ds = dCN_F/ds (X_F - CP) / CN, with dCN_F/ds = dK/ds F + K dF/ds,
 *     dK/ds = -r / (s + r)^2 = -2.222222,
 *     dF/ds = 4 n / d^2 (2 s / D - s^2 (u / sqrt(1 + u^2)) (du/ds) / D^2),
 *     du/ds = 2 s / ((a + b) L_F) = 5.962848:
 *     dF/ds = 98.3309, dCN_F/ds = 119.2414, dCP/ds = 2.81953
 *   The nose 1 m longer moves fins and CG 1 m aft: dCP/dL_N = (2 (2/3) +
 *   CN_F) / CN, so d(margin)/dL_N = (4/3 - 2) / (CN d) = -0.730999 cal/m;
 *   d(margin)/dCG = -1/d = -10 cal/m. */
typedef struct {
    double cn, cp, cn_f, x_f, dcp_dxf, dcp_ds, dmargin_dnose;
} hand;

static hand by_hand(void)
{
    const double d = 0.1, r = 0.05, ln = 0.3, a = 0.2, b = 0.1, s = 0.1, m = 0.1, xf = 1.1;
    const double n = 3.0;
    double lf = sqrt(s * s + (m + b / 2 - a / 2) * (m + b / 2 - a / 2));
    double u = 2 * lf / (a + b), root = sqrt(1 + u * u), den = 1 + root;
    double f = 4 * n * (s / d) * (s / d) / den, k = 1 + r / (s + r);
    hand h = {.cn_f = k * f,
              .x_f = xf + m * (a + 2 * b) / (3 * (a + b)) + (a + b - a * b / (a + b)) / 6};
    h.cn = 2.0 + h.cn_f;
    h.cp = (2.0 * (2.0 / 3.0) * ln + h.cn_f * h.x_f) / h.cn;
    double du = 2 * s / ((a + b) * lf);
    double df = 4 * n / (d * d) * (2 * s / den - s * s * (u / root) * du / (den * den));
    double dcnf = -r / ((s + r) * (s + r)) * f + k * df;
    h.dcp_dxf = h.cn_f / h.cn;
    h.dcp_ds = dcnf * (h.x_f - h.cp) / h.cn;
    h.dmargin_dnose = (4.0 / 3.0 - 2.0) / (h.cn * d);
    return h;
}

typedef struct {
    aero_prepared p;
    aero_barrowman_result b;
    aero_extended_setup s;
    aero_extended_point mach[8];
    size_t n_mach;
    aero_uncertainty_work w;
    aero_unc_point pts[8];
    aero_uncertainty_summary sum;
    aero_unc_sample samples[8];
} fixture;

static fixture *fixture_of(const aero_case *c, const double *mach, size_t n_mach)
{
    fixture *f = calloc(1, sizeof *f);
    assert_non_null(f);
    assert_int_equal(aero_case_prepare(c, &f->p, NULL), AERO_OK);
    assert_int_equal(aero_barrowman(&f->p, &f->b), AERO_OK);
    assert_int_equal(aero_extended_prepare(&f->p, &f->s, NULL), AERO_OK);
    f->n_mach = n_mach;
    for (size_t k = 0; k < n_mach; ++k)
        assert_int_equal(aero_extended_at_mach(&f->s, &f->p, mach[k], &f->mach[k], NULL), AERO_OK);
    return f;
}

static aero_uncertainty_input input_of(const fixture *f, aero_method m, double threshold)
{
    bool ext = m == AERO_METHOD_EXTENDED;
    return (aero_uncertainty_input){.prepared = &f->p,
                                    .barrowman = ext ? NULL : &f->b,
                                    .mach = ext ? f->mach : NULL,
                                    .n_mach = ext ? f->n_mach : 0,
                                    .threshold = threshold};
}

static aero_case hand_case(void)
{
    aero_case c;
    aero_case_defaults(&c);
    c.vehicle = cone_three_fins();
    c.tolerances = (aero_tolerances){.cg = 0.003, .fin_position = 0.002, .fin_span = 0.001};
    return c;
}

/* The linear band of the hand vehicle's Barrowman margin:
 *   method: the paper gives Barrowman no tolerance; validation/'s mean
 *     subsonic CP error of Barrowman is 0.51 cal (docs/validation.md,
 *     "Summary over all cases": 0.5144 in validation/bounds.json);
 *   inputs: sqrt((0.780699 x 0.002)^2 + (2.81953 x 0.001)^2) = 3.2230 mm
 *     of CP, with the CG's 3 mm: hypot(3.2230, 3) mm / d = 0.044032 cal;
 *   combined: hypot(0.5144, 0.044032) = 0.516281 cal;
 *   worst case 1.67688 - 0.516281 = 1.16060 cal. */
static void hand_worked_linear_propagation(void **state)
{
    (void)state;
    aero_case c = hand_case();
    fixture *f = fixture_of(&c, NULL, 0);
    hand h = by_hand();
    assert_rel(f->b.cp, h.cp, 1e-9);   /* the vehicle is the hand one */
    aero_uncertainty_input in = input_of(f, AERO_METHOD_BARROWMAN, 1.5);
    assert_int_equal(aero_uncertainty_linear(&in, &f->w, f->pts, &f->sum), AERO_OK);
    const aero_unc_point *u = &f->pts[0];
    assert_rel(u->cp_sensitivity[AERO_UNC_FIN_POSITION], 0.780699, 1e-5);
    assert_rel(u->cp_sensitivity[AERO_UNC_FIN_POSITION], h.dcp_dxf, 1e-5);
    assert_rel(u->cp_sensitivity[AERO_UNC_FIN_SPAN], 2.81953, 1e-5);
    assert_rel(u->cp_sensitivity[AERO_UNC_FIN_SPAN], h.dcp_ds, 1e-5);
    assert_rel(u->sensitivity[AERO_UNC_NOSE_LENGTH], h.dmargin_dnose, 1e-5);
    assert_rel(u->sensitivity[AERO_UNC_CG], -10.0, 1e-12);
    assert_int_equal(u->method_source, AERO_UNC_SOURCE_VALIDATION);
    assert_near(u->method_band, 0.51, 0.005);
    double in_cp = hypot(h.dcp_dxf * 0.002, h.dcp_ds * 0.001);
    assert_rel(u->input_cp_band, 3.2230e-3, 1e-4);
    assert_rel(u->input_band, hypot(in_cp, 0.003) / 0.1, 1e-6);
    assert_rel(u->band, hypot(0.5144, hypot(in_cp, 0.003) / 0.1), 1e-6);
    assert_rel(u->margin, 1.67688, 1e-5);
    assert_rel(u->worst, 1.16060, 1e-5);
    /* The CG change to a worst case of 1.5 cal: (1.5 - 1.16060) cal forward. */
    assert_true(f->sum.has_change[AERO_UNC_CG]);
    assert_rel(f->sum.change[AERO_UNC_CG], -(1.5 - (h.cp - 0.8) / 0.1 + u->band) * 0.1, 1e-9);
    free(f);
}

/* ---- The extended method on the boat-tail vehicle ----------------------- */

static const double MACH[] = {0.3, 0.9, 1.5, 2.5};

static aero_case hpr_case(double cg)
{
    aero_case c;
    aero_case_defaults(&c);
    c.vehicle = hpr_boattail();
    c.vehicle.mass.cg = cg;
    c.tolerances = (aero_tolerances){
        .cg = 0.01, .fin_position = 0.005, .fin_span = 0.003, .fin_thickness = 0.0005};
    return c;
}

/* N = 400 drawn cases. For a normal response the sample standard deviation
 * has a standard error of sigma / sqrt(2 (N - 1)) = 3.5 % of sigma; the
 * sampled and linear bands must agree within three of them (a test that
 * fails about once in 370 runs for a linear response; the generator is
 * seeded, so it is deterministic). Uniform draws of the same half-widths
 * would give 1/sqrt(3) of the band and fail. Not at Mach 1.5: there the
 * extended method's CP jumps by about 4.6 mm when the span falls 1 to 2 mm
 * below this vehicle's (docs/uncertainty.md), a step no linearisation sees,
 * and 4000 draws settle 8 % under the linear band of the fins. */
static const double SMOOTH_MACH[] = {0.3, 0.9, 2.5};

static void sampled_agrees_with_linear(void **state)
{
    (void)state;
    aero_case c = hpr_case(1.15);
    fixture *f = fixture_of(&c, SMOOTH_MACH, COUNT(SMOOTH_MACH));
    aero_uncertainty_input in = input_of(f, AERO_METHOD_EXTENDED, 1.0);
    assert_int_equal(aero_uncertainty_linear(&in, &f->w, f->pts, &f->sum), AERO_OK);
    const size_t n = 400;
    aero_rng rng = aero_rng_seed(20261219);
    assert_int_equal(aero_uncertainty_sample(&in, f->pts, n, &rng, &f->w, f->samples), AERO_OK);
    double se = 1.0 / sqrt(2.0 * (double)(n - 1));
    for (size_t k = 0; k < COUNT(SMOOTH_MACH); ++k) {
        const aero_unc_point *u = &f->pts[k];
        const aero_unc_sample *s = &f->samples[k];
        assert_int_equal(s->n, n);
        assert_true(u->input_cp_band > 1e-3);   /* the fins' tolerances matter here */
        assert_near(s->input_cp_sd, u->input_cp_band, 3.0 * se * u->input_cp_band);
        assert_near(s->margin_sd, u->band, 3.0 * se * u->band);
    }
    free(f);
}

/* The test's own perturbation of c by h for one input, by the builder's
 * meaning of each (aero/uncertainty.h). */
static void perturbed(aero_case *c, aero_unc_input i, double h)
{
    aero_fin_set *fin = &c->vehicle.fin_sets[0];
    switch (i) {
    case AERO_UNC_FIN_SPAN: fin->span += h; break;
    case AERO_UNC_ROOT_CHORD: fin->root_chord += h; break;
    case AERO_UNC_FIN_POSITION: fin->position += h; break;
    case AERO_UNC_NOSE_LENGTH:
        c->vehicle.nose.length += h;
        fin->position += h;
        c->vehicle.mass.cg += h;
        break;
    default: break;
    }
}

static double margin_at(const aero_case *c, double mach)
{
    aero_prepared *p = calloc(1, sizeof *p);
    aero_extended_setup *s = calloc(1, sizeof *s);
    aero_extended_point *pt = calloc(1, sizeof *pt);
    assert_true(p && s && pt);
    assert_int_equal(aero_case_prepare(c, p, NULL), AERO_OK);
    assert_int_equal(aero_extended_prepare(p, s, NULL), AERO_OK);
    assert_int_equal(aero_extended_at_mach(s, p, mach, pt, NULL), AERO_OK);
    double m = pt->margin.calibers;
    free(p);
    free(s);
    free(pt);
    return m;
}

/* Central differences of 1e-2 d (1 mm; the analysis uses 0.1 mm): the two
 * agree to 1 % (or 0.01 cal/m where a slope is near zero). The CG's is
 * exact. */
static void sensitivities_match_finite_differences(void **state)
{
    (void)state;
    aero_case c = hpr_case(1.15);
    fixture *f = fixture_of(&c, MACH, COUNT(MACH));
    aero_uncertainty_input in = input_of(f, AERO_METHOD_EXTENDED, 1.0);
    assert_int_equal(aero_uncertainty_linear(&in, &f->w, f->pts, &f->sum), AERO_OK);
    const aero_unc_input inputs[] = {AERO_UNC_FIN_SPAN, AERO_UNC_ROOT_CHORD, AERO_UNC_FIN_POSITION,
                                     AERO_UNC_NOSE_LENGTH};
    const double h = 1e-3;
    for (size_t k = 0; k < COUNT(MACH); ++k) {
        assert_exact(f->pts[k].sensitivity[AERO_UNC_CG], -1.0 / 0.1);
        for (size_t j = 0; j < COUNT(inputs); ++j) {
            aero_case hi = c, lo = c;
            perturbed(&hi, inputs[j], h);
            perturbed(&lo, inputs[j], -h);
            double fd = (margin_at(&hi, MACH[k]) - margin_at(&lo, MACH[k])) / (2 * h);
            assert_true(f->pts[k].has_sensitivity[inputs[j]]);
            assert_near(f->pts[k].sensitivity[inputs[j]], fd, fmax(0.01, 0.01 * fabs(fd)));
        }
    }
    free(f);
}

/* The boat-tail vehicle with a shoulder (a transition from 0.10 to 0.12 m
 * ahead of its fins) and canards ahead of the shoulder: two fin sets and
 * two transitions, for the terms the nose-length path moves aft. */
static aero_vehicle shouldered_with_canards(void)
{
    aero_vehicle v = hpr_boattail();
    v.n_body = 4;
    v.body[0] = (aero_body){
        .type = AERO_BODY_TUBE, .length = 0.60, .fore_diameter = 0.10, .aft_diameter = 0.10};
    v.body[1] = (aero_body){
        .type = AERO_BODY_TRANSITION, .length = 0.10, .fore_diameter = 0.10, .aft_diameter = 0.12};
    v.body[2] = (aero_body){
        .type = AERO_BODY_TUBE, .length = 0.70, .fore_diameter = 0.12, .aft_diameter = 0.12};
    v.body[3] = (aero_body){
        .type = AERO_BODY_TRANSITION, .length = 0.10, .fore_diameter = 0.12, .aft_diameter = 0.10};
    v.n_fin_sets = 2;
    v.fin_sets[1] = (aero_fin_set){.count = 4,
                                   .root_chord = 0.08,
                                   .tip_chord = 0.04,
                                   .span = 0.05,
                                   .sweep_kind = AERO_SWEEP_ANGLE,
                                   .sweep = 30.0 * AERO_PI / 180.0,
                                   .cross_section = AERO_FIN_SQUARE,
                                   .position = 0.70};
    return v;
}

/* The vehicles the fast paths are held to whole analyses on, and the Mach
 * numbers: every regime of the tables. */
static aero_vehicle (*const PATH_VEHICLES[])(void) = {alpha3,         hpr_boattail,
                                                      aspire_vehicle, alpha3_elliptical,
                                                      alpha3_outline, shouldered_with_canards};
static const double PATH_MACH[] = {0.0, 0.5, 0.95, 1.05, 1.15, 1.3, 2.0, 4.0};

/* Vehicle v with every default, prepared into p with its setup s. */
static void prepare_nominal(size_t v, aero_prepared *p, aero_extended_setup *s)
{
    aero_case c;
    aero_case_defaults(&c);
    c.vehicle = PATH_VEHICLES[v]();
    assert_int_equal(aero_case_prepare(&c, p, NULL), AERO_OK);
    assert_int_equal(aero_extended_prepare(p, s, NULL), AERO_OK);
}

/* A fin perturbation's fast path against a full analysis of the perturbed
 * case (aero_case_prepare, aero_extended_prepare, aero_extended_at_mach):
 * the fins' geometry and the CP at every Mach equal bit for bit, for
 * every vehicle of PATH_VEHICLES and a span, chord and position change; the
 * fins of hpr_boattail moved 1 m aft, off the body, are invalid in both. */
static void fin_path_is_a_full_analysis(void **state)
{
    (void)state;
    aero_prepared *p = calloc(3, sizeof *p);
    aero_extended_setup *s = calloc(3, sizeof *s);
    aero_extended_point *pt = calloc(2, sizeof *pt);
    assert_true(p && s && pt);
    for (size_t v = 0; v < COUNT(PATH_VEHICLES); ++v) {
        prepare_nominal(v, &p[0], &s[0]);
        const aero_unc_input inputs[] = {AERO_UNC_FIN_SPAN, AERO_UNC_ROOT_CHORD,
                                         AERO_UNC_FIN_POSITION};
        for (size_t j = 0; j < COUNT(inputs); ++j) {
            double h = j == 1 ? -2e-3 : 1e-3;
            aero_case full = p[0].c;
            perturbed(&full, inputs[j], h);
            aeroi_prepared_copy(&p[2], &p[0]);
            p[2].c.vehicle.fin_sets[0] = full.vehicle.fin_sets[0];
            s[2] = s[0];
            aero_status st = aero_case_prepare(&full, &p[1], NULL);
            assert_int_equal(aeroi_case_reprepare_fins(&p[2]), st);
            if (st != AERO_OK)
                continue;
            assert_memory_equal(&p[1].geometry.fin_sets[0], &p[2].geometry.fin_sets[0],
                                sizeof p[1].geometry.fin_sets[0]);
            assert_int_equal(aero_extended_prepare(&p[1], &s[1], NULL), AERO_OK);
            aeroi_fins_prepare(&p[2].c.vehicle, &p[2].geometry, &s[2], NULL);
            for (size_t k = 0; k < COUNT(PATH_MACH); ++k) {
                double fast = 0.0;
                assert_int_equal(aero_extended_at_mach(&s[0], &p[0], PATH_MACH[k], &pt[0], NULL),
                                 AERO_OK);
                assert_int_equal(aero_extended_at_mach(&s[1], &p[1], PATH_MACH[k], &pt[1], NULL),
                                 AERO_OK);
                assert_int_equal(aeroi_extended_cp_fins(&s[2], &pt[0], &fast), AERO_OK);
                assert_memory_equal(&fast, &pt[1].cp, sizeof fast);
            }
        }
    }
    aero_case off;
    aero_case_defaults(&off);
    off.vehicle = hpr_boattail();
    assert_int_equal(aero_case_prepare(&off, &p[0], NULL), AERO_OK);
    aeroi_prepared_copy(&p[2], &p[0]);
    p[2].c.vehicle.fin_sets[0].position += 1.0;
    off.vehicle.fin_sets[0].position += 1.0;
    assert_int_equal(aero_case_prepare(&off, &p[1], NULL), AERO_E_INVALID);
    assert_int_equal(aeroi_case_reprepare_fins(&p[2]), AERO_E_INVALID);
    free(p);
    free(s);
    free(pt);
}

/* The nose-length path against a full analysis of the longer vehicle (its
 * nose longer by h, every fin set and CG moved aft by h): the geometry
 * equals bit for bit, and the CP at every Mach within 1e-14 of it (its
 * terms aft of the nose are the nominal ones moved aft, so their CPs round
 * differently), for every vehicle of PATH_VEHICLES: vehicles.h's (a
 * boat-tail, free-form and elliptical fins, ogive and von Karman noses) and
 * one with canards and a shoulder. */
static void nose_path_is_a_full_analysis(void **state)
{
    (void)state;
    const double steps[] = {1e-3, -2e-3};
    aero_prepared *p = calloc(3, sizeof *p);
    aero_extended_setup *s = calloc(3, sizeof *s);
    aero_extended_point *pt = calloc(2, sizeof *pt);
    assert_true(p && s && pt);
    for (size_t v = 0; v < COUNT(PATH_VEHICLES); ++v) {
        prepare_nominal(v, &p[0], &s[0]);
        for (size_t j = 0; j < COUNT(steps); ++j) {
            double h = steps[j];
            aero_case full = p[0].c;
            full.vehicle.nose.length += h;
            for (size_t f = 0; f < full.vehicle.n_fin_sets; ++f)
                full.vehicle.fin_sets[f].position += h;
            full.vehicle.mass.cg += h;
            full.vehicle.mass.cg_burnout += h;
            aeroi_prepared_copy(&p[2], &p[0]);
            p[2].c.vehicle = full.vehicle;
            assert_int_equal(aero_case_prepare(&full, &p[1], NULL), AERO_OK);
            assert_int_equal(aeroi_case_reprepare_geometry(&p[2]), AERO_OK);
            assert_memory_equal(&p[1].geometry, &p[2].geometry, sizeof p[1].geometry);
            assert_int_equal(aero_extended_prepare(&p[1], &s[1], NULL), AERO_OK);
            aeroi_extended_prepare_body(&p[2], &s[2], NULL);
            for (size_t k = 0; k < COUNT(PATH_MACH); ++k) {
                double fast = 0.0;
                assert_int_equal(aero_extended_at_mach(&s[0], &p[0], PATH_MACH[k], &pt[0], NULL),
                                 AERO_OK);
                assert_int_equal(aero_extended_at_mach(&s[1], &p[1], PATH_MACH[k], &pt[1], NULL),
                                 AERO_OK);
                assert_int_equal(aeroi_extended_cp_nose(&s[2], &pt[0], h, &fast), AERO_OK);
                assert_rel(fast, pt[1].cp, 1e-14);
            }
        }
    }
    free(p);
    free(s);
    free(pt);
}

/* The boat-tail vehicle with its CG at 1.40 m: about 1.35 cal of nominal
 * margin at its lowest, a calm flight's 1.0 recommended, and a band of
 * several tenths (the extended method's transonic CP band): it passes on
 * the nominal margin and fails on the worst case. Moving the CG forward by
 * the change named brings the worst case exactly to 1.0 (the margin is
 * linear in the CG); adding the span named brings it to 1.0 within the
 * linearisation's error. */
static void passes_nominally_fails_worst_case(void **state)
{
    (void)state;
    aero_case c = hpr_case(1.40);
    fixture *f = fixture_of(&c, MACH, COUNT(MACH));
    aero_uncertainty_input in = input_of(f, AERO_METHOD_EXTENDED, 1.0);
    assert_int_equal(aero_uncertainty_linear(&in, &f->w, f->pts, &f->sum), AERO_OK);
    double used;
    assert_int_equal(aero_uncertainty_verdict(&f->sum, 1.0, 1.0, true, &used), AERO_VERDICT_PASS);
    assert_exact(used, f->sum.nominal_min);
    assert_int_equal(aero_uncertainty_verdict(&f->sum, 1.0, 1.0, false, &used), AERO_VERDICT_FAIL);
    assert_exact(used, f->sum.worst_min);
    assert_true(f->sum.worst_min < 1.0 && f->sum.nominal_min >= 1.0);

    assert_true(f->sum.has_change[AERO_UNC_CG] && f->sum.change[AERO_UNC_CG] < 0.0);
    aero_case moved = c;
    moved.vehicle.mass.cg += f->sum.change[AERO_UNC_CG];
    fixture *g = fixture_of(&moved, MACH, COUNT(MACH));
    aero_uncertainty_input gin = input_of(g, AERO_METHOD_EXTENDED, 1.0);
    assert_int_equal(aero_uncertainty_linear(&gin, &g->w, g->pts, &g->sum), AERO_OK);
    assert_near(g->sum.worst_min, 1.0, 1e-9);
    free(g);

    assert_true(f->sum.has_change[AERO_UNC_FIN_SPAN] && f->sum.change[AERO_UNC_FIN_SPAN] > 0.0);
    aero_case wider = c;
    wider.vehicle.fin_sets[0].span += f->sum.change[AERO_UNC_FIN_SPAN];
    g = fixture_of(&wider, MACH, COUNT(MACH));
    gin = input_of(g, AERO_METHOD_EXTENDED, 1.0);
    assert_int_equal(aero_uncertainty_linear(&gin, &g->w, g->pts, &g->sum), AERO_OK);
    assert_near(g->sum.worst_min, 1.0, 0.05);
    free(g);
    free(f);
}

static void rejects_bad_tolerances(void **state)
{
    (void)state;
    aero_case c = hand_case();
    fixture *f = fixture_of(&c, NULL, 0);
    aero_uncertainty_input in = input_of(f, AERO_METHOD_BARROWMAN, 1.0);
    f->p.c.tolerances.fin_span = -0.001;
    assert_int_equal(aero_uncertainty_linear(&in, &f->w, f->pts, &f->sum), AERO_E_ARG);
    f->p.c.tolerances.fin_span = AERO_LIMIT_TOLERANCE * 2;
    assert_int_equal(aero_uncertainty_linear(&in, &f->w, f->pts, &f->sum), AERO_E_ARG);
    f->p.c.tolerances.fin_span = 0.0;
    aero_rng rng = aero_rng_seed(1);
    assert_int_equal(aero_uncertainty_sample(&in, f->pts, 1, &rng, &f->w, f->samples), AERO_E_ARG);
    free(f);
}

/* splitmix64's published first outputs for seed 0 (the reference
 * implementation, prng.di.unimi.it/splitmix64.c): 0xE220A8397B1DCDAF. */
static void generator_is_splitmix64(void **state)
{
    (void)state;
    aero_rng r = aero_rng_seed(0);
    double u = aero_rng_uniform(&r);
    assert_exact(u, ((double)(0xE220A8397B1DCDAFu >> 11) + 0.5) * 0x1.0p-53);
    /* The normal draws: mean 0 and variance 1 within 3 standard errors. */
    double sum = 0.0, sq = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        double z = aero_rng_normal(&r);
        sum += z;
        sq += z * z;
    }
    assert_near(sum / n, 0.0, 3.0 / sqrt(n));
    assert_near(sq / n, 1.0, 3.0 * sqrt(2.0 / n));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(hand_worked_linear_propagation),
        cmocka_unit_test(sampled_agrees_with_linear),
        cmocka_unit_test(sensitivities_match_finite_differences),
        cmocka_unit_test(fin_path_is_a_full_analysis),
        cmocka_unit_test(nose_path_is_a_full_analysis),
        cmocka_unit_test(passes_nominally_fails_worst_case),
        cmocka_unit_test(rejects_bad_tolerances),
        cmocka_unit_test(generator_is_splitmix64),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
