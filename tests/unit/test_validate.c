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
    v.fin_sets[0].sweep = 0.0; /* 20 mm over a 10 um span is swept 89.97 deg */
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

/* The diagnostic (code, part, index, field) among d[0..n), or NULL. */
static const aero_diag *find_diag(const aero_diag *d, size_t n, aero_code code, aero_part part,
                                  size_t index, aero_field field)
{
    for (size_t i = 0; i < n; ++i)
        if (d[i].code == code && d[i].at.part == part && d[i].at.index == index &&
            d[i].at.field == field)
            return &d[i];
    return NULL;
}

/* The issues of v: its count, into d[0..32). */
static size_t vehicle_issues(const aero_vehicle *v, aero_diag *d)
{
    aero_diags sink = aero_diags_over(d, 32);
    size_t n = 0;
    aero_validate(v, &sink, &n);
    return sink.n;
}

/* Issue 14: a sweep of 9.9 km on the 300 mm Alpha III. A sweep length
 * takes the limit of a sweep angle, 89 deg, for its span: at most
 * 0.05 m x tan 89 deg = 0.05 x 57.28996 = 2.864498 m either way. */
static void sweep_length_has_the_angle_limit(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.fin_sets[0].sweep = 9900.0;
    aero_diag d[32];
    size_t n = vehicle_issues(&v, d);
    const aero_diag *e = find_diag(d, n, AERO_D_SWEEP_TOO_STEEP, AERO_PART_FIN_SET, 0,
                                   AERO_FIELD_SWEEP_LENGTH);
    assert_non_null(e);
    assert_int_equal(n, 1);
    assert_rel(e->hi, 2.864498, 1e-6);
    assert_rel(e->lo, -2.864498, 1e-6);
    v.fin_sets[0].sweep = -2.87;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_SWEEP_LENGTH, AERO_D_SWEEP_TOO_STEEP);
    /* 2.86 m is 88.999 deg: not too steep, but its tip, 0.25 + 2.86 = 3.11 m
     * from the nose tip, lies beyond the vehicle (below) */
    v.fin_sets[0].sweep = 2.86;
    n = vehicle_issues(&v, d);
    assert_null(
        find_diag(d, n, AERO_D_SWEEP_TOO_STEEP, AERO_PART_FIN_SET, 0, AERO_FIELD_SWEEP_LENGTH));
    assert_non_null(
        find_diag(d, n, AERO_D_FIN_BEYOND_VEHICLE, AERO_PART_FIN_SET, 0, AERO_FIELD_SWEEP_LENGTH));
}

/* Issue 14: eight identical fin sets at one station (CN_alpha 191.8
 * instead of 25.7): 8 x 3 = 24 fins around the body at 0.25 m, over the 8
 * one set may have; one error for the station, at the first set. Two sets
 * of four there (8 fins), or two of eight end to end (0.20 to 0.25 and
 * 0.25 to 0.30: no station has more than 8), are valid. */
static void fins_around_one_station(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.n_fin_sets = 8;
    for (size_t i = 1; i < 8; ++i)
        v.fin_sets[i] = v.fin_sets[0];
    aero_diag d[32];
    size_t n = vehicle_issues(&v, d);
    assert_int_equal(n, 1);
    const aero_diag *e = find_diag(d, n, AERO_D_FINS_CROWDED, AERO_PART_FIN_SET, 0,
                                   AERO_FIELD_POSITION);
    assert_non_null(e);
    assert_exact(e->value, 24.0);
    assert_exact(e->hi, 8.0);
    v.n_fin_sets = 2;
    v.fin_sets[0].count = v.fin_sets[1].count = 4;
    assert_int_equal(vehicle_issues(&v, d), 0);
    v.fin_sets[1].count = 5; /* 9 */
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_POSITION, AERO_D_FINS_CROWDED);
    v.fin_sets[0].count = v.fin_sets[1].count = 8;
    v.fin_sets[0].position = 0.20;
    assert_int_equal(vehicle_issues(&v, d), 0);
    /* 1 mm of overlap is a shared station: the error names the later set */
    v.fin_sets[0].position = 0.201;
    expect_issue(&v, AERO_PART_FIN_SET, 1, AERO_FIELD_POSITION, AERO_D_FINS_CROWDED);
}

/* A fin reaching beyond either end of the 0.30 m Alpha III by more than
 * its length, outside -0.30 to 0.60 m, names the input that puts it there;
 * a tip overhanging the base by less is valid. */
static void fins_within_reach_of_the_vehicle(void **state)
{
    (void)state;
    aero_vehicle v = alpha3();
    v.fin_sets[0].sweep = 0.9; /* tip leading edge at 0.25 + 0.9 = 1.15 m, aft of 0.60 */
    aero_diag d[32];
    size_t n = vehicle_issues(&v, d);
    const aero_diag *e = find_diag(d, n, AERO_D_FIN_BEYOND_VEHICLE, AERO_PART_FIN_SET, 0,
                                   AERO_FIELD_SWEEP_LENGTH);
    assert_non_null(e);
    assert_rel(e->value, 1.18, 1e-12); /* the tip trailing edge, 1.15 + 0.03 */
    assert_rel(e->lo, -0.30, 1e-12);
    assert_rel(e->hi, 0.60, 1e-12);
    v = alpha3();
    v.fin_sets[0].tip_chord = 0.7; /* tip trailing edge 0.25 + 0.02 + 0.7 = 0.97 m */
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_TIP_CHORD, AERO_D_FIN_BEYOND_VEHICLE);
    v.fin_sets[0].sweep = 0.3; /* tip leading edge at 0.55, within: still the tip chord */
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_TIP_CHORD, AERO_D_FIN_BEYOND_VEHICLE);
    v = alpha3();
    v.fin_sets[0].sweep_kind = AERO_SWEEP_ANGLE; /* 0.05 tan(-88 deg) = -1.432 m: at -1.18 m */
    v.fin_sets[0].sweep = -88.0 * PI / 180.0;
    expect_issue(&v, AERO_PART_FIN_SET, 0, AERO_FIELD_SWEEP_ANGLE, AERO_D_FIN_BEYOND_VEHICLE);
    v = alpha3_outline();
    v.fin_sets[0].points[2].x = 0.40; /* 0.25 + 0.40 = 0.65 m */
    expect_point_issue(&v, 2, AERO_D_FIN_BEYOND_VEHICLE);
    v = alpha3();
    v.fin_sets[0].sweep = 0.2; /* tip trailing edge at 0.48 m, 0.18 m past the base */
    assert_int_equal(vehicle_issues(&v, d), 0);
}

/* The case of v with defaults, prepared into a static case: its status,
 * and its diagnostics in d[0..32) (their count in *n). */
static aero_status prepare_with(const aero_case *c, aero_diag *d, size_t *n)
{
    static aero_prepared p;
    aero_diags sink = aero_diags_over(d, 32);
    aero_status st = aero_case_prepare(c, &p, &sink);
    *n = sink.n;
    return st;
}

static aero_case alpha3_case(void)
{
    aero_case c;
    aero_case_defaults(&c);
    c.vehicle = alpha3();
    return c;
}

/* Issue 15: each tolerance in [0, AERO_LIMIT_TOLERANCE = 0.1 m], and a
 * thickness tolerance only with a fin thickness. */
static void tolerances_have_limits(void **state)
{
    (void)state;
    aero_case c = alpha3_case();
    aero_diag d[32];
    size_t n;
    c.tolerances = (aero_tolerances){.cg = 0.1, .fin_position = 0.1, .fin_span = 0.1};
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    c.tolerances = (aero_tolerances){.cg = 0.1000001, .fin_span = -1e-9};
    assert_int_equal(prepare_with(&c, d, &n), AERO_E_INVALID);
    assert_int_equal(n, 2);
    const aero_diag *e = find_diag(d, n, AERO_D_LIMIT, AERO_PART_TOLERANCES, 0, AERO_FIELD_CG);
    assert_non_null(e);
    assert_exact(e->hi, 0.1);
    assert_non_null(find_diag(d, n, AERO_D_LIMIT, AERO_PART_TOLERANCES, 0, AERO_FIELD_FIN_SPAN));
    c.tolerances = (aero_tolerances){.fin_thickness = 0.0005};
    c.vehicle.fin_sets[0].has_thickness = false;
    assert_int_equal(prepare_with(&c, d, &n), AERO_E_INVALID);
    assert_non_null(find_diag(d, n, AERO_D_NO_FIN_THICKNESS, AERO_PART_TOLERANCES, 0,
                              AERO_FIELD_FIN_THICKNESS));
    c.vehicle.fin_sets[0].has_thickness = true;
    c.vehicle.fin_sets[0].thickness = 0.002;
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
}

/* aero_case_validate: the rules of aero_case_prepare without preparing,
 * the case-level ones too (a CG aft of the 0.30 m vehicle is no vehicle
 * rule), with the same problems reported. */
static void validate_alone_is_prepare_s_rules(void **state)
{
    (void)state;
    aero_case c = alpha3_case();
    assert_int_equal(aero_case_validate(&c, NULL), AERO_OK);
    c.vehicle.mass.has_cg = true;
    c.vehicle.mass.cg = 0.31;
    c.vehicle.fin_sets[0].span = -0.01;
    aero_diag d[32], e[32];
    size_t n_prepare;
    aero_diags sink = aero_diags_over(e, 32);
    assert_int_equal(prepare_with(&c, d, &n_prepare), AERO_E_INVALID);
    assert_int_equal(aero_case_validate(&c, &sink), AERO_E_INVALID);
    assert_int_equal(sink.n, n_prepare);
    for (size_t i = 0; i < n_prepare; ++i) {
        assert_int_equal(e[i].code, d[i].code);
        assert_int_equal(e[i].at.part, d[i].at.part);
        assert_int_equal(e[i].at.field, d[i].at.field);
    }
    assert_int_equal(e[0].at.part, AERO_PART_FIN_SET);
    assert_int_equal(e[0].at.field, AERO_FIELD_SPAN);
    c.vehicle.fin_sets[0].span = 0.05;
    sink = aero_diags_over(e, 32);
    assert_int_equal(aero_case_validate(&c, &sink), AERO_E_INVALID);
    assert_int_equal(sink.n, 1);
    assert_int_equal(e[0].at.field, AERO_FIELD_CG);
    assert_int_equal(aero_case_validate(NULL, NULL), AERO_E_ARG);
}

/* Issue 14: a 10 m launch lug on the 24 mm Alpha III (CD 808) and 16 rail
 * buttons of 200 mm (CD 1698): longer than its body, 0.30 - 0.07 = 0.23 m,
 * the buttons in their row 16 x 0.2 = 3.2 m. */
static void fittings_along_the_body(void **state)
{
    (void)state;
    aero_case c = alpha3_case();
    c.fittings.has_launch_lug = true;
    c.fittings.lug_length = 10.0;
    c.fittings.lug_outer_diameter = 0.005;
    c.fittings.lug_inner_diameter = 0.0035;
    aero_diag d[32];
    size_t n;
    assert_int_equal(prepare_with(&c, d, &n), AERO_E_INVALID);
    const aero_diag *e = find_diag(d, n, AERO_D_LONGER_THAN_BODY, AERO_PART_LAUNCH_LUG, 0,
                                   AERO_FIELD_LENGTH);
    assert_non_null(e);
    assert_exact(e->value, 10.0);
    assert_rel(e->hi, 0.23, 1e-12);
    c.fittings.lug_length = 0.23 * (1.0 - 1e-9);
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    c = alpha3_case();
    c.fittings.has_rail_buttons = true;
    c.fittings.rail_buttons = 16;
    c.fittings.button_diameter = c.fittings.button_height = 0.2;
    assert_int_equal(prepare_with(&c, d, &n), AERO_E_INVALID);
    e = find_diag(d, n, AERO_D_LONGER_THAN_BODY, AERO_PART_RAIL_BUTTONS, 0, AERO_FIELD_DIAMETER);
    assert_non_null(e);
    assert_rel(e->value, 3.2, 1e-12);
    /* two 10 mm buttons: 20 mm of the 230 */
    c.fittings.rail_buttons = 2;
    c.fittings.button_diameter = 0.010;
    c.fittings.button_height = 0.008;
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    assert_int_equal(n, 0);
}

/* The warnings of parts out of proportion: none for the examples. */
static void proportionate_examples(void **state)
{
    (void)state;
    aero_case c = alpha3_case();
    aero_diag d[32];
    size_t n;
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    assert_int_equal(n, 0);
    c.vehicle = hpr_boattail();
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    assert_int_equal(n, 0);
}

/* Issue 14: a roughness of 10 mm on the 24 mm tube, over 1/30 of its
 * diameter, 0.024 / 30 = 0.8 mm: a warning at the roughness. The rough
 * finish (500 um) is under it (0.021 of 24 mm), over it on a 13 mm tube
 * (0.433 mm): a warning at the surface. */
static void roughness_against_the_diameter(void **state)
{
    (void)state;
    aero_case c = alpha3_case();
    c.fittings.has_roughness = true;
    c.fittings.roughness = 0.01;
    aero_diag d[32];
    size_t n;
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    const aero_diag *w = find_diag(d, n, AERO_D_ROUGHNESS_LARGE, AERO_PART_SURFACE, 0,
                                   AERO_FIELD_ROUGHNESS);
    assert_non_null(w);
    assert_int_equal(w->severity, AERO_WARNING);
    assert_exact(w->value, 0.01);
    assert_rel(w->limit, 0.0008, 1e-12);
    assert_exact(w->extra, 0.024);
    c = alpha3_case();
    c.fittings.has_finish = true;
    c.fittings.finish = AERO_FINISH_ROUGH;
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    assert_int_equal(n, 0);
    scale_vehicle(&c.vehicle, 0.013 / 0.024);
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    w = find_diag(d, n, AERO_D_ROUGHNESS_LARGE, AERO_PART_SURFACE, 0, AERO_FIELD_NONE);
    assert_non_null(w);
    assert_rel(w->limit, 0.013 / 30.0, 1e-9);
}

/* Launch guides wider or taller than the 24 mm body: a 200 mm button, a
 * 30 mm tall one, a 30 mm lug; each a warning at its field. */
static void launch_guides_against_the_body(void **state)
{
    (void)state;
    aero_case c = alpha3_case();
    c.fittings.has_rail_buttons = true;
    c.fittings.rail_buttons = 1;
    c.fittings.button_diameter = c.fittings.button_height = 0.2;
    aero_diag d[32];
    size_t n;
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    const aero_diag *w = find_diag(d, n, AERO_D_LAUNCH_GUIDE_LARGE, AERO_PART_RAIL_BUTTONS, 0,
                                   AERO_FIELD_DIAMETER);
    assert_non_null(w);
    assert_exact(w->value, 0.2);
    assert_exact(w->limit, 0.024);
    c.fittings.button_diameter = 0.010;
    c.fittings.button_height = 0.030;
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    assert_non_null(
        find_diag(d, n, AERO_D_LAUNCH_GUIDE_LARGE, AERO_PART_RAIL_BUTTONS, 0, AERO_FIELD_HEIGHT));
    c = alpha3_case();
    c.fittings.has_launch_lug = true;
    c.fittings.lug_length = 0.1;
    c.fittings.lug_outer_diameter = 0.030;
    c.fittings.lug_inner_diameter = 0.020;
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    assert_non_null(find_diag(d, n, AERO_D_LAUNCH_GUIDE_LARGE, AERO_PART_LAUNCH_LUG, 0,
                              AERO_FIELD_OUTER_DIAMETER));
    c.fittings.lug_outer_diameter = 0.024; /* as wide as the body: not over it */
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    assert_int_equal(n, 0);
}

/* Two fin sets sharing the station from 0.25 m (overlap 0.05 m), a warning
 * at the later one naming the earlier; end to end they share nothing. A
 * semi-span of 0.5 m on the 0.30 m vehicle is a warning at the span. */
static void fin_sets_in_proportion(void **state)
{
    (void)state;
    aero_case c = alpha3_case();
    c.vehicle.n_fin_sets = 2;
    c.vehicle.fin_sets[1] = c.vehicle.fin_sets[0];
    aero_diag d[32];
    size_t n;
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    const aero_diag *w = find_diag(d, n, AERO_D_FIN_SETS_SHARE_STATION, AERO_PART_FIN_SET, 1,
                                   AERO_FIELD_POSITION);
    assert_non_null(w);
    assert_rel(w->value, 0.05, 1e-12);
    assert_exact(w->extra, 0.0);
    c.vehicle.fin_sets[0].position = 0.20;
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    assert_int_equal(n, 0);
    c = alpha3_case();
    c.vehicle.fin_sets[0].span = 0.5;
    assert_int_equal(prepare_with(&c, d, &n), AERO_OK);
    w = find_diag(d, n, AERO_D_FIN_SPAN_LARGE, AERO_PART_FIN_SET, 0, AERO_FIELD_SPAN);
    assert_non_null(w);
    assert_rel(w->limit, 0.30, 1e-12);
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
        cmocka_unit_test(sweep_length_has_the_angle_limit),
        cmocka_unit_test(fins_around_one_station),
        cmocka_unit_test(fins_within_reach_of_the_vehicle),
        cmocka_unit_test(fittings_along_the_body),
        cmocka_unit_test(tolerances_have_limits),
        cmocka_unit_test(validate_alone_is_prepare_s_rules),
        cmocka_unit_test(proportionate_examples),
        cmocka_unit_test(roughness_against_the_diameter),
        cmocka_unit_test(launch_guides_against_the_body),
        cmocka_unit_test(fin_sets_in_proportion),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
