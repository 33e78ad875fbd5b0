/* Validation: each rule rejects a vehicle built to break it and names the
 * component and the field. */
#include "test_util.h"

#include "aero/case.h"
#include "aero/validate.h"
#include "vehicles.h"

/* Validates v and asserts that one of the issues is (part, index, field, rule). */
static void expect_issue(const aero_vehicle *v, aero_part part, size_t index, aero_field field,
                         aero_code rule)
{
    aero_diag issues[32];
    aero_diags sink = aero_diags_over(issues, 32);
    size_t n = 0;
    assert_int_equal(aero_validate(v, &sink, &n), AERO_E_INVALID);
    assert_true(n >= 1);
    for (size_t i = 0; i < n && i < 32; ++i)
        if (issues[i].at.part == part && issues[i].at.index == index &&
            issues[i].at.field == field && issues[i].code == rule)
            return;
    fail_msg("no issue (%d, %zu, %d, %s) among %zu (first: %d %zu %d %s)", (int)part, index,
             (int)field, aero_code_name(rule), n, (int)issues[0].at.part, issues[0].at.index,
             (int)issues[0].at.field, aero_code_name(issues[0].code));
}

static void examples_are_valid(void **state)
{
    (void)state;
    aero_vehicle a = alpha3(), b = hpr_boattail();
    size_t n = 99;
    assert_int_equal(aero_validate(&a, NULL, &n), AERO_OK);
    assert_int_equal(n, 0);
    assert_int_equal(aero_validate(&b, NULL, &n), AERO_OK);
    assert_int_equal(aero_validate(NULL, NULL, &n), AERO_E_ARG);
}

static void sizes_must_be_finite_and_positive(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.nose.length = -0.07;
    expect_issue(&v, AERO_PART_NOSE, 0, AERO_FIELD_LENGTH, AERO_D_NOT_POSITIVE);
    v = alpha3();
    v.nose.diameter = (double)NAN;
    expect_issue(&v, AERO_PART_NOSE, 0, AERO_FIELD_DIAMETER, AERO_D_NOT_FINITE);
    v = alpha3();
    v.body[0].length = (double)INFINITY;
    expect_issue(&v, AERO_PART_BODY, 0, AERO_FIELD_LENGTH, AERO_D_NOT_FINITE);
    v = alpha3();
    v.fin_sets[0].span = 0.0;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_SPAN, AERO_D_NOT_POSITIVE);
    v = alpha3();
    v.fin_sets[0].root_chord = 0.0;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_ROOT_CHORD, AERO_D_NOT_POSITIVE);
    v = alpha3();
    v.fin_sets[0].tip_chord = -0.001;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_TIP_CHORD, AERO_D_NEGATIVE);
    v = alpha3();
    v.fin_sets[0].thickness = 0.0;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_THICKNESS, AERO_D_NOT_POSITIVE);
    v = alpha3();
    v.has_reference_diameter = true;
    v.reference_diameter = -1.0;
    expect_issue(&v, AERO_PART_VEHICLE, 0, AERO_FIELD_REFERENCE_DIAMETER, AERO_D_NOT_POSITIVE);
    v = alpha3();
    v.mass.has_mass = true;
    v.mass.mass = 0.0;
    expect_issue(&v, AERO_PART_MASS, 0, AERO_FIELD_MASS, AERO_D_NOT_POSITIVE);
    v = alpha3();
    v.mass.has_pitch_inertia = true;
    v.mass.pitch_inertia = -2.0;
    expect_issue(&v, AERO_PART_MASS, 0, AERO_FIELD_PITCH_INERTIA, AERO_D_NOT_POSITIVE);
}

/* A positive length has a least value, AERO_LIMIT_LENGTH_MIN (1e-5 m): a
 * span or chord of 1e-300 m passed and overflowed the fin formulas into a
 * 500. 1e-5 m itself is accepted. */
static void lengths_have_a_minimum(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.fin_sets[0].span = 1e-300;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_SPAN, AERO_D_OUT_OF_RANGE);
    v = alpha3();
    v.fin_sets[0].root_chord = 9.9e-6;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_ROOT_CHORD, AERO_D_OUT_OF_RANGE);
    v = alpha3();
    v.fin_sets[0].tip_chord = 1e-300; /* 0 is a pointed tip; a speck is not */
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_TIP_CHORD, AERO_D_OUT_OF_RANGE);
    v = alpha3();
    v.has_reference_diameter = true;
    v.reference_diameter = 1e-300;
    expect_issue(&v, AERO_PART_VEHICLE, 0, AERO_FIELD_REFERENCE_DIAMETER, AERO_D_OUT_OF_RANGE);
    v = alpha3();
    v.fin_sets[0].span = AERO_LIMIT_LENGTH_MIN;
    size_t n = 99;
    assert_int_equal(aero_validate(&v, NULL, &n), AERO_OK);
}

/* A delta fin (tip chord 0) is valid. */
static void delta_fin_is_valid(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.fin_sets[0].tip_chord = 0.0;
    size_t n;
    assert_int_equal(aero_validate(&v, NULL, &n), AERO_OK);
}

static void diameters_must_match(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.body[0].fore_diameter = v.body[0].aft_diameter = 0.025;
    expect_issue(&v, AERO_PART_BODY, 0, AERO_FIELD_DIAMETER, AERO_D_DIAMETER_MISMATCH);
    v = hpr_boattail();
    v.body[1].fore_diameter = 0.09;
    expect_issue(&v, AERO_PART_BODY, 1, AERO_FIELD_FORE_DIAMETER, AERO_D_DIAMETER_MISMATCH);
    v = alpha3();
    v.body[0].aft_diameter = 0.020;
    expect_issue(&v, AERO_PART_BODY, 0, AERO_FIELD_DIAMETER, AERO_D_TUBE_DIAMETERS);
    /* 1e-7 relative (unit rounding) is a match */
    v = alpha3();
    v.body[0].fore_diameter = v.body[0].aft_diameter = 0.024 * (1.0 + 1e-7);
    size_t n;
    assert_int_equal(aero_validate(&v, NULL, &n), AERO_OK);
}

static void fins_must_sit_on_the_body(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.fin_sets[0].position = 0.26;   /* TE at 0.31 > 0.30 */
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_POSITION, AERO_D_FINS_OFF_AFT_END);
    v = alpha3();
    v.fin_sets[0].position = 0.05;   /* on the 0.07 nose */
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_POSITION, AERO_D_FINS_ON_NOSE);
    /* partly on a boat-tail is allowed */
    v = hpr_boattail();
    v.fin_sets[0].position = 1.75;   /* 1.75..2.0 over the boat-tail from 1.9 */
    size_t n;
    assert_int_equal(aero_validate(&v, NULL, &n), AERO_OK);
}

static void counts_and_angles(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.fin_sets[0].count = 9;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_COUNT, AERO_D_OUT_OF_RANGE);
    v.fin_sets[0].count = 0;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_COUNT, AERO_D_OUT_OF_RANGE);
    v = hpr_boattail();
    v.fin_sets[0].sweep = 1.6;   /* > 89 degrees */
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_SWEEP_ANGLE, AERO_D_OUT_OF_RANGE);
    v = alpha3();
    v.fin_sets[0].sweep = (double)NAN;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_SWEEP_LENGTH, AERO_D_NOT_FINITE);
}

static void cg_inside_vehicle(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.mass.cg = 0.31;
    expect_issue(&v, AERO_PART_MASS, 0, AERO_FIELD_CG, AERO_D_OUTSIDE_VEHICLE);
    v = alpha3();
    v.mass.cg_burnout = -0.01;
    expect_issue(&v, AERO_PART_MASS, 0, AERO_FIELD_CG_BURNOUT, AERO_D_OUTSIDE_VEHICLE);
}

static void shape_parameters(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.nose.shape = AERO_NOSE_PARABOLIC;
    v.nose.has_shape_parameter = true;
    v.nose.shape_parameter = 1.5;
    expect_issue(&v, AERO_PART_NOSE, 0, AERO_FIELD_SHAPE_PARAMETER, AERO_D_OUT_OF_RANGE);
    v.nose.shape = AERO_NOSE_HAACK;
    v.nose.shape_parameter = 0.7;
    expect_issue(&v, AERO_PART_NOSE, 0, AERO_FIELD_SHAPE_PARAMETER, AERO_D_OUT_OF_RANGE);
    v.nose.shape = AERO_NOSE_POWER_SERIES;
    v.nose.shape_parameter = 0.0;
    expect_issue(&v, AERO_PART_NOSE, 0, AERO_FIELD_SHAPE_PARAMETER, AERO_D_OUT_OF_RANGE);
    /* secant ogive: rho / rho_t below R / L = 0.012 / 0.07 is not an ogive */
    v.nose.shape = AERO_NOSE_SECANT_OGIVE;
    v.nose.shape_parameter = 0.1;
    expect_issue(&v, AERO_PART_NOSE, 0, AERO_FIELD_SHAPE_PARAMETER, AERO_D_OUT_OF_RANGE);
    v.nose.has_shape_parameter = false;
    expect_issue(&v, AERO_PART_NOSE, 0, AERO_FIELD_SHAPE_PARAMETER, AERO_D_MISSING);
    /* a cone takes no parameter */
    v.nose.shape = AERO_NOSE_CONICAL;
    v.nose.has_shape_parameter = true;
    v.nose.shape_parameter = 0.5;
    expect_issue(&v, AERO_PART_NOSE, 0, AERO_FIELD_SHAPE_PARAMETER, AERO_D_OUT_OF_RANGE);
}

static void lists(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    size_t n;
    v.n_fin_sets = 0;   /* a body alone is a vehicle */
    assert_int_equal(aero_validate(&v, NULL, &n), AERO_OK);
    v.n_fin_sets = AERO_MAX_FIN_SETS + 1;
    expect_issue(&v, AERO_PART_VEHICLE, 0, AERO_FIELD_FIN_SETS, AERO_D_TOO_MANY);
    v = alpha3();
    v.n_body = 0;
    expect_issue(&v, AERO_PART_VEHICLE, 0, AERO_FIELD_BODY, AERO_D_MISSING);
    v.n_body = AERO_MAX_BODY + 1;
    expect_issue(&v, AERO_PART_VEHICLE, 0, AERO_FIELD_BODY, AERO_D_TOO_MANY);
}

/* Every problem is reported, not just the first; more than cap are counted. */
static void all_problems_counted(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.nose.length = -1;
    v.fin_sets[0].span = 0;
    v.fin_sets[0].root_chord = 0;
    v.mass.cg = 5.0;
    aero_diag one[1];
    aero_diags sink = aero_diags_over(one, 1);
    size_t n;
    assert_int_equal(aero_validate(&v, &sink, &n), AERO_E_INVALID);
    assert_true(n >= 3);
    assert_int_equal(sink.n, 1);
    assert_int_equal(sink.dropped, n - 1);
    assert_int_equal(one[0].at.part, AERO_PART_NOSE);
}

/* Validates v and asserts that one of the issues is rule at point `point`
 * of fin set 0's outline. */
static void expect_point_issue(const aero_vehicle *v, size_t point, aero_code rule)
{
    aero_diag issues[32];
    aero_diags sink = aero_diags_over(issues, 32);
    size_t n = 0;
    assert_int_equal(aero_validate(v, &sink, &n), AERO_E_INVALID);
    for (size_t i = 0; i < n && i < 32; ++i)
        if (issues[i].at.part == AERO_PART_FIN_SET && issues[i].at.field == AERO_FIELD_POINTS &&
            issues[i].at.has_item && issues[i].at.item == point && issues[i].code == rule)
            return;
    fail_msg("no %s at point %zu among %zu (first: %s, field %d, item %zu)", aero_code_name(rule),
             point, n, aero_code_name(issues[0].code), (int)issues[0].at.field, issues[0].at.item);
}

/* An elliptical fin set takes its root chord and span; a tip chord, a sweep
 * or points are errors naming the field. */
static void elliptical_inputs(void **state)
{
    (void)state;
    aero_vehicle v = alpha3_elliptical();
    size_t n = 99;
    assert_int_equal(aero_validate(&v, NULL, &n), AERO_OK);
    assert_int_equal(n, 0);
    v.fin_sets[0].span = 0.0;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_SPAN, AERO_D_NOT_POSITIVE);
    v = alpha3_elliptical();
    v.fin_sets[0].tip_chord = 0.01;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_TIP_CHORD, AERO_D_NOT_FOR_PLANFORM);
    v = alpha3_elliptical();
    v.fin_sets[0].sweep = 0.01;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_SWEEP_LENGTH, AERO_D_NOT_FOR_PLANFORM);
    v = alpha3_elliptical();
    v.fin_sets[0].sweep_kind = AERO_SWEEP_ANGLE;
    v.fin_sets[0].sweep = 0.3;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_SWEEP_ANGLE, AERO_D_NOT_FOR_PLANFORM);
    v = alpha3_elliptical();
    v.fin_sets[0].n_points = 3;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_POINTS, AERO_D_NOT_FOR_PLANFORM);
    /* points on a trapezoid, and a planform that does not exist */
    v = alpha3();
    v.fin_sets[0].n_points = 4;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_POINTS, AERO_D_NOT_FOR_PLANFORM);
    v = alpha3();
    v.fin_sets[0].planform = (aero_planform_kind)7;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_PLANFORM, AERO_D_OUT_OF_RANGE);
}

/* A free-form outline: its count, every point finite, from (0, 0) round to
 * (x > 0, 0) with every other point above the root. */
static void outline_points(void **state)
{
    (void)state;
    aero_vehicle v = alpha3_outline();
    size_t n = 99;
    assert_int_equal(aero_validate(&v, NULL, &n), AERO_OK);
    v.fin_sets[0].n_points = 2;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_POINTS, AERO_D_OUT_OF_RANGE);
    v.fin_sets[0].n_points = AERO_MAX_FIN_POINTS + 1;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_POINTS, AERO_D_TOO_MANY);
    v = alpha3_outline();
    v.fin_sets[0].points[2].y = (double)NAN;
    expect_point_issue(&v, 2, AERO_D_NOT_FINITE);
    v = alpha3_outline();
    v.fin_sets[0].points[0].x = 0.001;
    expect_point_issue(&v, 0, AERO_D_OUTLINE_START);
    v = alpha3_outline();
    v.fin_sets[0].points[3].y = 0.002; /* the last point off the root */
    expect_point_issue(&v, 3, AERO_D_OUTLINE_END);
    v = alpha3_outline();
    v.fin_sets[0].points[3].x = 0.0; /* a root chord of nothing */
    expect_point_issue(&v, 3, AERO_D_OUTLINE_END);
    v = alpha3_outline();
    v.fin_sets[0].points[1].y = 0.0; /* on the root */
    expect_point_issue(&v, 1, AERO_D_NOT_POSITIVE);
    v = alpha3_outline();
    v.fin_sets[0].points[2].y = -0.01;
    expect_point_issue(&v, 2, AERO_D_NOT_POSITIVE);
}

/* Not a simple polygon: a bow tie (the edge from point 0 crosses the one
 * from point 2 at (0.03, 0.025)), an edge that runs back over the one
 * before it, a repeated point (the edges either side of it touch). */
static void outline_self_intersecting(void **state)
{
    (void)state;
    aero_vehicle v = alpha3_outline();
    aero_fin_set *f = &v.fin_sets[0];
    f->points[1] = (aero_point2){0.06, 0.05};
    f->points[2] = (aero_point2){0.01, 0.05};
    expect_point_issue(&v, 0, AERO_D_OUTLINE_CROSSING);
    aero_diag d[4];
    aero_diags sink = aero_diags_over(d, 4);
    size_t n;
    assert_int_equal(aero_validate(&v, &sink, &n), AERO_E_INVALID);
    assert_int_equal(n, 1);
    assert_exact(d[0].value, 2.0); /* the other edge */
    v = alpha3_outline();
    f->n_points = 4;
    f->points[1] = (aero_point2){0.02, 0.04};
    f->points[2] = (aero_point2){0.01, 0.02}; /* back down the edge from (0, 0) */
    expect_point_issue(&v, 0, AERO_D_OUTLINE_CROSSING);
    v = alpha3_outline();
    f->n_points = 5;
    f->points[2] = f->points[1];
    f->points[3] = (aero_point2){0.05, 0.05};
    f->points[4] = (aero_point2){0.05, 0.0};
    expect_point_issue(&v, 0, AERO_D_OUTLINE_CROSSING);
    /* a non-convex outline is simple: the L of test_planform */
    v = alpha3_outline();
    const aero_point2 l[] = {{0, 0},        {0, 0.03},     {0.02, 0.03},
                             {0.02, 0.015}, {0.05, 0.015}, {0.05, 0}};
    f->n_points = COUNT(l);
    for (size_t i = 0; i < COUNT(l); ++i)
        f->points[i] = l[i];
    assert_int_equal(aero_validate(&v, NULL, &n), AERO_OK);
}

/* What a free-form outline derives (root chord, tip chord, span, sweep) may
 * be left out or given as derived, not otherwise; the root chord it derives
 * must sit on the body. The prepared case carries the derived values and
 * validates again. */
static void outline_derived_inputs(void **state)
{
    (void)state;
    aero_vehicle v = alpha3_outline();
    v.fin_sets[0].root_chord = 0.07;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_ROOT_CHORD, AERO_D_NOT_FOR_PLANFORM);
    v = alpha3_outline();
    v.fin_sets[0].span = 0.05 * (1.0 + 1e-9);
    size_t n;
    assert_int_equal(aero_validate(&v, NULL, &n), AERO_OK);
    v.fin_sets[0].sweep = 0.03;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_SWEEP_LENGTH, AERO_D_NOT_FOR_PLANFORM);
    v = alpha3_outline();
    v.fin_sets[0].position = 0.26; /* the derived root chord 0.05 ends at 0.31 > 0.30 */
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_POSITION, AERO_D_FINS_OFF_AFT_END);

    static aero_prepared p;
    prepare_case(&p, alpha3_outline());
    const aero_fin_set *f = &p.c.vehicle.fin_sets[0];
    assert_exact(f->root_chord, 0.05);
    assert_exact(f->tip_chord, 0.05 - 0.02);
    assert_exact(f->span, 0.05);
    assert_int_equal(f->sweep_kind, AERO_SWEEP_LENGTH);
    assert_exact(f->sweep, 0.02);
    assert_int_equal(aero_validate(&p.c.vehicle, NULL, &n), AERO_OK);
    prepare_case(&p, alpha3_elliptical());
    f = &p.c.vehicle.fin_sets[0];
    assert_exact(f->tip_chord, 0.0);
    assert_exact(f->sweep, 0.025); /* the tip above the root's mid-chord */
    assert_int_equal(aero_validate(&p.c.vehicle, NULL, &n), AERO_OK);
}

/* The limits of a point's coordinates, with the point named. */
static void outline_limits(void **state)
{
    (void)state;
    aero_case c;
    aero_case_defaults(&c);
    c.vehicle = alpha3_outline();
    c.vehicle.fin_sets[0].points[2].x = 2e4;
    aero_diag d[4];
    aero_diags sink = aero_diags_over(d, 4);
    assert_int_equal(aero_case_check_limits(&c, &sink), 1);
    assert_int_equal(d[0].code, AERO_D_LIMIT);
    assert_int_equal(d[0].at.field, AERO_FIELD_POINTS);
    assert_true(d[0].at.has_item);
    assert_int_equal(d[0].at.item, 2);
    /* a trapezoid's unused points are not read */
    c.vehicle = alpha3();
    c.vehicle.fin_sets[0].points[0].x = 2e4;
    assert_int_equal(aero_case_check_limits(&c, NULL), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(examples_are_valid),
        cmocka_unit_test(sizes_must_be_finite_and_positive),
        cmocka_unit_test(lengths_have_a_minimum),
        cmocka_unit_test(delta_fin_is_valid),
        cmocka_unit_test(diameters_must_match),
        cmocka_unit_test(fins_must_sit_on_the_body),
        cmocka_unit_test(counts_and_angles),
        cmocka_unit_test(cg_inside_vehicle),
        cmocka_unit_test(shape_parameters),
        cmocka_unit_test(lists),
        cmocka_unit_test(all_problems_counted),
        cmocka_unit_test(elliptical_inputs),
        cmocka_unit_test(outline_points),
        cmocka_unit_test(outline_self_intersecting),
        cmocka_unit_test(outline_derived_inputs),
        cmocka_unit_test(outline_limits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
