/* Nose profiles and solids: closed forms against hand values and against the
 * numerical integration of the profile (to 1e-6 relative). */
#include "test_util.h"

#include "aero/geometry.h"
#include "model/haack_rule.h"
#include "model/model.h"

static aero_nose nose(aero_nose_shape s, double L, double d)
{
    aero_nose n = {s, false, 0.0, L, d};
    return n;
}

static aero_nose nose_p(aero_nose_shape s, double L, double d, double p)
{
    aero_nose n = {s, true, p, L, d};
    return n;
}

/* Cone L = 0.3, R = 0.05: V = pi R^2 L / 3 = 7.853982e-4; planform = R L = 0.015;
 * centroid 2L/3 = 0.2. */
static void cone_hand_values(void **state)
{
    (void)state;
    aero_nose n = nose(AERO_NOSE_CONICAL, 0.3, 0.1);
    aero_solid s;
    assert_int_equal(aero_nose_solid(&n, &s), AERO_OK);
    assert_rel(s.volume, PI * 0.05 * 0.05 * 0.3 / 3.0, 1e-12);
    assert_rel(s.volume, 7.853982e-4, 1e-6);
    assert_rel(s.planform_area, 0.015, 1e-12);
    assert_rel(s.planform_centroid, 0.2, 1e-12);
}

/* Tangent ogive: the profile meets the base at radius R with zero slope, and
 * its volume for L/d = 3 (L = 3, R = 0.5): rho = (R^2 + L^2)/(2R) = 9.25,
 * V = pi [ (rho^2 + a^2) L - L^3/3 - 2 a I ], a = rho - R = 8.75,
 * I = integral_0^L sqrt(rho^2 - u^2) du = (L sqrt(rho^2 - L^2) + rho^2 asin(L/rho))/2. */
static void tangent_ogive_hand_values(void **state)
{
    (void)state;
    aero_nose n = nose(AERO_NOSE_TANGENT_OGIVE, 3.0, 1.0);
    double rho = 9.25, a = 8.75, L = 3.0;
    double I = 0.5 * (L * sqrt(rho * rho - L * L) + rho * rho * asin(L / rho));
    double v = PI * ((rho * rho + a * a) * L - L * L * L / 3.0 - 2.0 * a * I);
    aero_solid s;
    assert_int_equal(aero_nose_solid(&n, &s), AERO_OK);
    assert_rel(s.volume, v, 1e-12);
    assert_rel(aero_nose_radius(&n, 3.0), 0.5, 1e-12);
    assert_rel(aero_nose_radius(&n, 0.0) + 1.0, 1.0, 1e-12);
    /* zero slope at the base: r(L - h) = R - h^2 / (2 rho) + O(h^4) */
    double h = 1e-3;
    assert_rel(aero_nose_radius(&n, 3.0 - h), 0.5 - h * h / (2.0 * rho), 1e-9);
}

/* A secant ogive with rho/rho_t = 1 is the tangent ogive; a large ratio tends to a cone. */
static void secant_ogive_limits(void **state)
{
    (void)state;
    aero_nose t = nose(AERO_NOSE_TANGENT_OGIVE, 0.4, 0.1);
    aero_nose s1 = nose_p(AERO_NOSE_SECANT_OGIVE, 0.4, 0.1, 1.0);
    aero_nose sbig = nose_p(AERO_NOSE_SECANT_OGIVE, 0.4, 0.1, 1000.0);
    aero_nose cone = nose(AERO_NOSE_CONICAL, 0.4, 0.1);
    aero_solid a, b, c, d;
    aero_nose_solid(&t, &a);
    aero_nose_solid(&s1, &b);
    aero_nose_solid(&sbig, &c);
    aero_nose_solid(&cone, &d);
    assert_rel(b.volume, a.volume, 1e-12);
    assert_rel(b.planform_centroid, a.planform_centroid, 1e-12);
    assert_rel(c.volume, d.volume, 1e-3);
    for (int i = 0; i <= 10; ++i)
        assert_rel(aero_nose_radius(&s1, 0.04 * i) + 1.0, aero_nose_radius(&t, 0.04 * i) + 1.0,
                   1e-12);
}

/* Ellipsoid: V = 2/3 pi R^2 L, planform pi R L / 2, centroid L (1 - 4/(3 pi)). */
static void ellipsoid_hand_values(void **state)
{
    (void)state;
    aero_nose n = nose(AERO_NOSE_ELLIPTICAL, 0.2, 0.1);
    aero_solid s;
    aero_nose_solid(&n, &s);
    assert_rel(s.volume, 2.0 / 3.0 * PI * 0.0025 * 0.2, 1e-12);
    assert_rel(s.planform_area, PI * 0.05 * 0.2 / 2.0, 1e-12);
    assert_rel(s.planform_centroid, 0.2 * (1.0 - 4.0 / (3.0 * PI)), 1e-12);
}

/* Power series n = 1/2 (r = R sqrt(xi)): V = pi R^2 L / 2, planform 4/3 R L,
 * centroid 3/5 L. Parabolic K = 0 is the cone. */
static void series_hand_values(void **state)
{
    (void)state;
    aero_nose p = nose_p(AERO_NOSE_POWER_SERIES, 1.0, 0.2, 0.5);
    aero_solid s;
    aero_nose_solid(&p, &s);
    assert_rel(s.volume, PI * 0.01 / 2.0, 1e-12);
    assert_rel(s.planform_area, 4.0 / 3.0 * 0.1, 1e-12);
    assert_rel(s.planform_centroid, 0.6, 1e-12);
    aero_nose k0 = nose_p(AERO_NOSE_PARABOLIC, 1.0, 0.2, 0.0);
    aero_nose cone = nose(AERO_NOSE_CONICAL, 1.0, 0.2);
    aero_solid a, b;
    aero_nose_solid(&k0, &a);
    aero_nose_solid(&cone, &b);
    assert_rel(a.volume, b.volume, 1e-12);
    assert_rel(a.planform_centroid, b.planform_centroid, 1e-12);
}

/* Haack: V = pi R^2 L (1 + 3C/8) / 2; von Karman (C = 0) is pi R^2 L / 2, and
 * the profile reaches R at the base. */
static void haack_hand_values(void **state)
{
    (void)state;
    aero_nose vk = nose(AERO_NOSE_VON_KARMAN, 0.5, 0.1);
    aero_nose lv = nose(AERO_NOSE_LV_HAACK, 0.5, 0.1);
    aero_solid a, b;
    aero_nose_solid(&vk, &a);
    aero_nose_solid(&lv, &b);
    assert_rel(a.volume, PI * 0.0025 * 0.5 / 2.0, 1e-12);
    assert_rel(b.volume, PI * 0.0025 * 0.5 / 2.0 * (1.0 + 1.0 / 8.0), 1e-12);
    assert_rel(aero_nose_radius(&vk, 0.5), 0.05, 1e-12);
}

/* The tabulated Haack rule (haack_rule.c) is a Gauss rule on [0, sqrt(pi)]:
 * 16 points on each of 3 panels integrate u^k exactly for k <= 31, to
 * pi^((k+1)/2) / (k+1). Its sines and cosines belong to its nodes: with
 * th = u^2, dth = 2u du, the integral of sin th over [0, pi] is 2 and that
 * of cos th is 0; and each is libm's value at u^2. */
static void haack_rule(void **state)
{
    (void)state;
    for (int k = 0; k <= 31; ++k) {
        double sum = 0.0;
        for (int i = 0; i < AEROI_HAACK_PAIRS; ++i) {
            const aeroi_haack_pair *p = &AEROI_HAACK_RULE[i];
            sum += p->w * (pow(p->node[0].u, k) + pow(p->node[1].u, k));
        }
        assert_rel(sum, pow(PI, 0.5 * (k + 1)) / (k + 1), 1e-14);
    }
    double sin_sum = 0.0, cos_sum = 0.0;
    for (int i = 0; i < AEROI_HAACK_PAIRS; ++i) {
        for (int j = 0; j < 2; ++j) {
            const aeroi_haack_node *n = &AEROI_HAACK_RULE[i].node[j];
            sin_sum += AEROI_HAACK_RULE[i].w * 2.0 * n->u * n->sin_th;
            cos_sum += AEROI_HAACK_RULE[i].w * 2.0 * n->u * n->cos_th;
            assert_rel(n->sin_th, sin(n->u * n->u), 1e-15);
            assert_rel(n->cos_th, cos(n->u * n->u), 1e-15);
        }
    }
    assert_rel(sin_sum, 2.0, 1e-13);
    assert_true(fabs(cos_sum) < 1e-13);
}

/* Every closed form agrees with the numerical integration of its own profile. */
static void closed_forms_match_integration(void **state)
{
    (void)state;
    const aero_nose cases[] = {
        nose(AERO_NOSE_CONICAL, 0.3, 0.1),
        nose(AERO_NOSE_TANGENT_OGIVE, 0.3, 0.1),
        nose(AERO_NOSE_TANGENT_OGIVE, 0.05, 0.1),
        nose_p(AERO_NOSE_SECANT_OGIVE, 0.3, 0.1, 0.5),
        nose_p(AERO_NOSE_SECANT_OGIVE, 0.3, 0.1, 2.5),
        nose(AERO_NOSE_ELLIPTICAL, 0.3, 0.1),
        nose_p(AERO_NOSE_PARABOLIC, 0.3, 0.1, 0.5),
        nose_p(AERO_NOSE_PARABOLIC, 0.3, 0.1, 1.0),
        nose_p(AERO_NOSE_POWER_SERIES, 0.3, 0.1, 0.75),
        nose_p(AERO_NOSE_POWER_SERIES, 0.3, 0.1, 0.3),
        nose(AERO_NOSE_VON_KARMAN, 0.3, 0.1),
        nose(AERO_NOSE_LV_HAACK, 0.3, 0.1),
        nose_p(AERO_NOSE_HAACK, 0.3, 0.1, 2.0 / 3.0),
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        aero_solid c, num;
        assert_int_equal(aero_nose_solid(&cases[i], &c), AERO_OK);
        assert_int_equal(aero_nose_solid_numeric(&cases[i], &num), AERO_OK);
        print_message("shape %s: V %.9g / %.9g\n", aero_nose_shape_name(cases[i].shape), c.volume,
                      num.volume);
        assert_rel(num.volume, c.volume, 1e-6);
        assert_rel(num.planform_area, c.planform_area, 1e-6);
        assert_rel(num.planform_centroid, c.planform_centroid, 1e-6);
    }
}

/* The closed-form slopes against a central difference of the profile
 * (step 1e-5 L: truncation and rounding both near 1e-9 of the slope) at
 * interior stations, every shape; the base's slope 0 where the profile
 * meets the body tangentially, the tip's infinite where it leaves the axis
 * at a right angle. */
static void slopes_match_the_profile(void **state)
{
    (void)state;
    const aero_nose cases[] = {
        nose(AERO_NOSE_CONICAL, 0.3, 0.1),
        nose(AERO_NOSE_TANGENT_OGIVE, 0.3, 0.1),
        nose_p(AERO_NOSE_SECANT_OGIVE, 0.3, 0.1, 0.5),
        nose_p(AERO_NOSE_SECANT_OGIVE, 0.3, 0.1, 2.5),
        nose(AERO_NOSE_ELLIPTICAL, 0.3, 0.1),
        nose_p(AERO_NOSE_PARABOLIC, 0.3, 0.1, 0.5),
        nose_p(AERO_NOSE_POWER_SERIES, 0.3, 0.1, 0.3),
        nose(AERO_NOSE_VON_KARMAN, 0.3, 0.1),
        nose(AERO_NOSE_LV_HAACK, 0.3, 0.1),
        nose_p(AERO_NOSE_HAACK, 0.3, 0.1, 2.0 / 3.0),
    };
    for (size_t i = 0; i < COUNT(cases); ++i) {
        const aero_nose *n = &cases[i];
        double h = 1e-5 * n->length;
        for (int k = 1; k < 20; ++k) {
            double x = n->length * k / 20.0;
            double fd = (aero_nose_radius(n, x + h) - aero_nose_radius(n, x - h)) / (2.0 * h);
            assert_rel(aeroi_nose_slope(n, x), fd, 1e-7);
        }
    }
    aero_nose t = nose(AERO_NOSE_TANGENT_OGIVE, 0.3, 0.1), e = nose(AERO_NOSE_ELLIPTICAL, 0.3, 0.1);
    aero_nose vk = nose(AERO_NOSE_VON_KARMAN, 0.3, 0.1);
    aero_nose ps = nose_p(AERO_NOSE_POWER_SERIES, 0.3, 0.1, 0.5);
    assert_near(aeroi_nose_slope(&t, 0.3), 0.0, 1e-15);
    assert_near(aeroi_nose_slope(&e, 0.3), 0.0, 1e-15);
    assert_near(aeroi_nose_slope(&vk, 0.3), 0.0, 1e-15);
    assert_true(isinf(aeroi_nose_slope(&e, 0.0)));
    assert_true(isinf(aeroi_nose_slope(&vk, 0.0)));
    assert_true(isinf(aeroi_nose_slope(&ps, 0.0)));
    /* the tangent ogive's tip: the arc's slope there, L/(rho - R) = 2 L R/(L^2 - R^2) */
    assert_rel(aeroi_nose_slope(&t, 0.0), 2.0 * 0.3 * 0.05 / (0.09 - 0.0025), 1e-12);
}

/* ---- Lateral (wetted) areas ------------------------------------------- */

static double wetted(aero_nose n)
{
    aero_solid s;
    assert_int_equal(aero_nose_solid(&n, &s), AERO_OK);
    return s.wetted_area;
}

/* Closed forms written out. Cone: pi R sqrt(R^2 + L^2); L = 0.3, R = 0.05:
 * 0.0477739. Tangent ogive, the arc r = yc + sqrt(rho^2 - (x - L)^2) about
 * its centre (L, yc = R - rho), ds = rho du / sqrt(rho^2 - u^2):
 * S = 2 pi (rho L - (rho - R) rho asin(L / rho)); L = 3, R = 0.5, rho = 9.25.
 * The power series n = 1/2 is the paraboloid, whose lateral area is
 * pi R / (6 L^2) ((R^2 + 4 L^2)^1.5 - R^3); n = 1 and the parabolic K = 0
 * are the cone. Half spheroids: the hemisphere 2 pi R^2, the prolate
 * pi R^2 (1 + L / (R e) asin e), e^2 = 1 - R^2/L^2, the oblate
 * pi R^2 + pi L^2 / (2 e) ln((1 + e) / (1 - e)), e^2 = 1 - L^2/R^2. The
 * 1000-frustum chain these replaced was 1e-6 to 1e-5 off each of them. */
static void wetted_closed_forms(void **state)
{
    (void)state;
    double cone = PI * 0.05 * sqrt(0.05 * 0.05 + 0.3 * 0.3);
    assert_rel(cone, 0.0477739, 1e-6);
    assert_rel(wetted(nose(AERO_NOSE_CONICAL, 0.3, 0.1)), cone, 1e-14);
    assert_rel(wetted(nose_p(AERO_NOSE_POWER_SERIES, 0.3, 0.1, 1.0)), cone, 1e-14);
    assert_rel(wetted(nose_p(AERO_NOSE_PARABOLIC, 0.3, 0.1, 0.0)), cone, 1e-13);

    double rho = 9.25, L = 3.0, R = 0.5;
    double ogive = 2.0 * PI * (rho * L - (rho - R) * rho * asin(L / rho));
    assert_rel(wetted(nose(AERO_NOSE_TANGENT_OGIVE, L, 2.0 * R)), ogive, 1e-13);
    assert_rel(wetted(nose_p(AERO_NOSE_SECANT_OGIVE, L, 2.0 * R, 1.0)), ogive, 1e-13);

    double paraboloid = PI * 0.05 / (6.0 * 0.09) * (pow(0.0025 + 4.0 * 0.09, 1.5) - pow(0.05, 3.0));
    assert_rel(wetted(nose_p(AERO_NOSE_POWER_SERIES, 0.3, 0.1, 0.5)), paraboloid, 1e-12);
    aero_nose paraboloid_default = nose(AERO_NOSE_POWER_SERIES, 0.3, 0.1);   /* n = 1/2 */
    assert_rel(wetted(paraboloid_default), paraboloid, 1e-12);

    assert_rel(wetted(nose(AERO_NOSE_ELLIPTICAL, 0.05, 0.1)), 2.0 * PI * 0.0025, 1e-14);
    double e = sqrt(1.0 - 0.0025 / 0.09);
    assert_rel(wetted(nose(AERO_NOSE_ELLIPTICAL, 0.3, 0.1)),
               PI * 0.0025 * (1.0 + 0.3 / (0.05 * e) * asin(e)), 1e-13);
    double eo = sqrt(1.0 - 0.0009 / 0.0025);
    assert_rel(wetted(nose(AERO_NOSE_ELLIPTICAL, 0.03, 0.1)),
               PI * 0.0025 + PI * 0.0009 / (2.0 * eo) * log((1.0 + eo) / (1.0 - eo)), 1e-13);
}

/* A chain of n frustums through the profile: it converges for every shape,
 * an infinite slope at the tip included. */
static double frustum_chain(const aero_nose *n, long segments)
{
    double area = 0.0, x0 = 0.0, r0 = aero_nose_radius(n, 0.0);
    for (long i = 1; i <= segments; ++i) {
        double x1 = n->length * (double)i / (double)segments, r1 = aero_nose_radius(n, x1);
        area += PI * (r0 + r1) * hypot(x1 - x0, r1 - r0);
        x0 = x1;
        r0 = r1;
    }
    return area;
}

/* The shapes without a closed form (Haack, whose slope is infinite at the
 * tip like x^-1/4; the power series, like x^(n-1), down to n = 0.01; the
 * parabolic series) against a chain of 2^20 frustums, which itself
 * converges to 1e-9 here (it moves by less between 2^19 and 2^20): the
 * quadrature is held to 1e-9, where the 1000 frustums were 1e-7 to 1e-4
 * off; aero_nose_solid_numeric's 2^14 frustums to 1e-6. Secondary to the
 * closed forms above. */
static void wetted_against_a_fine_chain(void **state)
{
    (void)state;
    const aero_nose cases[] = {
        nose(AERO_NOSE_VON_KARMAN, 0.5, 0.1),
        nose(AERO_NOSE_VON_KARMAN, 0.05, 0.1),
        nose(AERO_NOSE_LV_HAACK, 0.5, 0.1),
        nose_p(AERO_NOSE_HAACK, 0.3, 0.1, 2.0 / 3.0),
        nose_p(AERO_NOSE_POWER_SERIES, 0.3, 0.1, 0.75),
        nose_p(AERO_NOSE_POWER_SERIES, 0.3, 0.1, 0.3),
        nose_p(AERO_NOSE_POWER_SERIES, 0.3, 0.1, 0.1),
        nose_p(AERO_NOSE_POWER_SERIES, 0.3, 0.1, 0.01),
        nose_p(AERO_NOSE_PARABOLIC, 0.3, 0.1, 0.5),
        nose_p(AERO_NOSE_PARABOLIC, 0.3, 0.1, 1.0),
    };
    for (size_t i = 0; i < COUNT(cases); ++i) {
        double fine = frustum_chain(&cases[i], 1L << 20);
        assert_rel(frustum_chain(&cases[i], 1L << 19), fine, 1e-9);
        assert_rel(wetted(cases[i]), fine, 1e-9);
        aero_solid num;
        assert_int_equal(aero_nose_solid_numeric(&cases[i], &num), AERO_OK);
        assert_rel(num.wetted_area, fine, 1e-6);
    }
}

/* The smallest power the validation allows, n = 0.001: nearly a disc of
 * radius R on a cylinder, pi R^2 + 2 pi R L less the rounded corner; held
 * within 1e-5 of a 2^22-frustum chain (the 1000 frustums: 6e-4). */
static void wetted_blunt_power_series(void **state)
{
    (void)state;
    aero_nose n = nose_p(AERO_NOSE_POWER_SERIES, 0.3, 0.1, 0.001);
    double fine = frustum_chain(&n, 1L << 22);
    assert_rel(fine, PI * 0.0025 + 2.0 * PI * 0.05 * 0.3, 1e-2);
    assert_rel(wetted(n), fine, 1e-5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(cone_hand_values),
        cmocka_unit_test(tangent_ogive_hand_values),
        cmocka_unit_test(secant_ogive_limits),
        cmocka_unit_test(ellipsoid_hand_values),
        cmocka_unit_test(series_hand_values),
        cmocka_unit_test(haack_hand_values),
        cmocka_unit_test(haack_rule),
        cmocka_unit_test(closed_forms_match_integration),
        cmocka_unit_test(slopes_match_the_profile),
        cmocka_unit_test(wetted_closed_forms),
        cmocka_unit_test(wetted_against_a_fine_chain),
        cmocka_unit_test(wetted_blunt_power_series),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
