/* The verdict on the worst-case margin (issue 15): aero_uncertainty_bands
 * (no perturbed analysis) and aero_stability_analyze_uncertain, on
 * Barrowman's point of the hand-worked cone and three fins of
 * test_uncertainty.c: nominal margin 1.67688 cal (3.8, 3.9, 3.13 by hand
 * there). Barrowman's method band at Mach 0 is its subsonic validation
 * error, 0.5144 cal (validation/bounds.json); with a CG tolerance of 10 mm
 * on d = 0.1 m (0.1 cal) the band is sqrt(0.5144^2 + 0.1^2) = 0.524030
 * cal and the worst case 1.67688 - 0.524030 = 1.15285 cal. */
#include "test_util.h"

#include <stdlib.h>

#include "aero/aero.h"

static aero_case cone_case(void)
{
    aero_case c;
    aero_case_defaults(&c);
    aero_vehicle *v = &c.vehicle;
    v->nose = (aero_nose){AERO_NOSE_CONICAL, false, 0.0, 0.3, 0.1};
    v->n_body = 1;
    v->body[0] = (aero_body){
        .type = AERO_BODY_TUBE, .length = 1.0, .fore_diameter = 0.1, .aft_diameter = 0.1};
    v->n_fin_sets = 1;
    v->fin_sets[0] = (aero_fin_set){.count = 3,
                                    .root_chord = 0.2,
                                    .tip_chord = 0.1,
                                    .span = 0.1,
                                    .sweep_kind = AERO_SWEEP_LENGTH,
                                    .sweep = 0.1,
                                    .position = 1.1};
    v->mass.has_cg = true;
    v->mass.cg = 0.8;
    return c;
}

typedef struct {
    aero_prepared p;
    aero_barrowman_result b;
    aero_extended_setup s;
    aero_unc_point pts[1];
    aero_uncertainty_summary sum;
    aero_stability_result r;
    aero_diag store[64];
    aero_diags diags;
} fixture;

static fixture *run(const aero_case *c, bool uncertain)
{
    fixture *f = calloc(1, sizeof *f);
    assert_non_null(f);
    assert_int_equal(aero_case_prepare(c, &f->p, NULL), AERO_OK);
    assert_int_equal(aero_barrowman(&f->p, &f->b), AERO_OK);
    assert_int_equal(aero_extended_prepare(&f->p, &f->s, NULL), AERO_OK);
    aero_uncertainty_input in = {.prepared = &f->p,
                                 .barrowman = &f->b,
                                 .threshold = aero_stability_recommend(&f->p).recommended,
                                 .nominal = c->limits.nominal_margin};
    assert_int_equal(aero_uncertainty_bands(&in, f->pts, &f->sum), AERO_OK);
    f->diags = aero_diags_over(f->store, 64);
    aero_stability_input si = {.prepared = &f->p, .barrowman = &f->b, .setup = &f->s};
    assert_int_equal(
        aero_stability_analyze_uncertain(&si, uncertain ? &f->sum : NULL, f->pts, &f->r, &f->diags),
        AERO_OK);
    return f;
}

static const aero_diag *find(const fixture *f, aero_code code)
{
    for (size_t i = 0; i < f->diags.n; ++i)
        if (f->store[i].code == code)
            return &f->store[i];
    return NULL;
}

static void bands_without_reanalysis(void **state)
{
    (void)state;
    aero_case c = cone_case();
    c.tolerances.cg = 0.01;
    fixture *f = run(&c, true);
    assert_rel(f->pts[0].margin, 1.67688, 1e-5);
    assert_rel(f->pts[0].method_band, 0.5144, 1e-12);
    assert_int_equal(f->pts[0].method_source, AERO_UNC_SOURCE_VALIDATION);
    assert_rel(f->pts[0].band, 0.524030, 1e-6);
    assert_rel(f->sum.worst_min, 1.67688 - 0.524030, 1e-5);
    /* only the CG is known: d(margin)/dCG = -1/d, and the change to 1 cal */
    assert_true(f->pts[0].has_sensitivity[AERO_UNC_CG]);
    assert_false(f->pts[0].has_sensitivity[AERO_UNC_FIN_SPAN]);
    assert_true(f->sum.has_change[AERO_UNC_CG]);
    assert_false(f->sum.has_change[AERO_UNC_FIN_SPAN]);
    assert_true(f->sum.change[AERO_UNC_CG] == 0.0); /* 1.15 cal is over 1 already */
    /* a fin tolerance needs the perturbed analyses */
    c.tolerances.fin_span = 0.001;
    aero_prepared *p = malloc(sizeof *p);
    assert_non_null(p);
    assert_int_equal(aero_case_prepare(&c, p, NULL), AERO_OK);
    aero_uncertainty_input in = {.prepared = p, .barrowman = &f->b, .threshold = 1.0};
    assert_int_equal(aero_uncertainty_bands(&in, f->pts, &f->sum), AERO_E_ARG);
    free(p);
    free(f);
}

/* The cone with a CG tolerance of 10 mm and the recommended margin
 * overridden to r calibres. */
static aero_case cone_recommending(double r)
{
    aero_case c = cone_case();
    c.tolerances.cg = 0.01;
    c.limits.has_recommended_margin = true;
    c.limits.recommended_margin = r;
    return c;
}

/* The recommended margin 1.5 (the override): nominal 1.68 passes it, the
 * worst case 1.15 warns; min 1.2 makes the worst case fail, the nominal
 * pass. The finding's value is the margin the thresholds used. */
static void verdict_on_the_worst_case(void **state)
{
    (void)state;
    aero_case c = cone_recommending(1.5);
    fixture *f = run(&c, false);
    assert_int_equal(f->r.verdict, AERO_VERDICT_PASS);
    assert_null(find(f, AERO_D_MARGIN_BELOW_RECOMMENDED));
    free(f);
    f = run(&c, true);
    assert_true(f->r.has_uncertainty);
    assert_rel(f->r.margin_used, 1.67688 - 0.524030, 1e-5);
    const aero_diag *d = find(f, AERO_D_MARGIN_BELOW_RECOMMENDED);
    assert_non_null(d);
    assert_int_equal(d->severity, AERO_WARNING);
    assert_rel(d->value, 1.15285, 1e-5);
    assert_exact(d->limit, 1.5);
    /* percent of the length, 1.3 m: 1.15285 x 0.1 / 1.3 x 100 */
    assert_rel(d->extra, 8.86808, 1e-5);
    assert_int_equal(f->r.verdict, AERO_VERDICT_WARN);
    free(f);
    c.limits.min_margin = 1.2;
    f = run(&c, true);
    assert_non_null(find(f, AERO_D_MARGIN_BELOW_MINIMUM));
    assert_int_equal(f->r.verdict, AERO_VERDICT_FAIL);
    free(f);
    c.limits.nominal_margin = true;
    f = run(&c, true);
    assert_rel(f->r.margin_used, 1.67688, 1e-5);
    assert_null(find(f, AERO_D_MARGIN_BELOW_MINIMUM));
    assert_int_equal(f->r.verdict, AERO_VERDICT_PASS);
    free(f);
}

/* The change named is for the margin the verdict reads. A recommended
 * margin of 2 cal, d = 0.1 m, d(margin)/d(CG) = -1/d: the worst case
 * 1.15285 cal needs the CG (2 - 1.15285) x 0.1 = 84.715 mm forward, the
 * nominal 1.67688 cal (2 - 1.67688) x 0.1 = 32.312 mm. */
static void changes_for_the_margin_the_verdict_reads(void **state)
{
    (void)state;
    aero_case c = cone_recommending(2.0);
    fixture *f = run(&c, true);
    assert_false(f->sum.nominal);
    assert_rel(f->sum.change[AERO_UNC_CG], -0.084715, 1e-4);
    free(f);
    c.limits.nominal_margin = true;
    f = run(&c, true);
    assert_true(f->sum.nominal);
    assert_rel(f->sum.change[AERO_UNC_CG], -0.032312, 1e-4);
    free(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bands_without_reanalysis),
        cmocka_unit_test(verdict_on_the_worst_case),
        cmocka_unit_test(changes_for_the_margin_the_verdict_reads),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
