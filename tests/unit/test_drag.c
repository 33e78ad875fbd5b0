/* The drag build-up: hand calculations, the generic curves at every
 * breakpoint, continuity across the regime boundaries, and its invariants. */
#include "test_util.h"

#include "aero/aero.h"
#include "aero/drag.h"
#include "components/components.h"
#include "data/tables.h"
#include "vehicles.h"

typedef struct {
    aero_prepared p;
    aero_drag_setup s;
    aero_air air;
} fixture;

/* The drag inputs are the case's derived ones; the tests set them directly
 * (a transition Reynolds number of 0 meaning the case's default). */
static void prepare(fixture *f, aero_vehicle v, aero_drag_input in)
{
    prepare_case(&f->p, v);
    if (!(in.transition_reynolds > 0.0))
        in.transition_reynolds = AERO_DEFAULT_TRANSITION_RE;
    f->p.drag = in;
    assert_int_equal(aero_drag_prepare(&f->p, &f->s, NULL), AERO_OK);
    assert_int_equal(aero_atmosphere(0.0, &f->air), AERO_OK);
}

static aero_drag_point at(const fixture *f, double mach)
{
    aero_drag_point p;
    assert_int_equal(aero_drag_at_mach(&f->s, &f->air, mach, &p), AERO_OK);
    return p;
}

/* Flat plates by hand:
 *   Blasius at Re 1e5: 1.328 / 316.228 = 4.19950e-3;
 *   Schlichting at Re 1e7: 0.455 / 7^2.58 = 0.455 / 151.4792 = 3.00371e-3;
 *   joined at 5e5: A = 5e5 (0.455 / 5.69897^2.58 - 1.328 / 707.107)
 *     = 5e5 (5.10572e-3 - 1.87808e-3) = 1613.8 (Prandtl's classic 1700),
 *     so at 1e7: 3.00371e-3 - 1613.8 / 1e7 = 2.84233e-3;
 *   fully rough, eps/L = 1e-5: 0.032 x 10^-1 = 3.2e-3. */
static void flat_plate_friction(void **state)
{
    (void)state;
    assert_rel(aeroi_cf_laminar(1e5), 4.19950e-3, 1e-5);
    assert_rel(aeroi_cf_turbulent(1e7), 0.455 / pow(7.0, 2.58), 1e-12);
    assert_rel(aeroi_cf_turbulent(1e7), 3.00371e-3, 1e-5);
    double a = 5e5 * (aeroi_cf_turbulent(5e5) - aeroi_cf_laminar(5e5));
    assert_near(a, 1613.8, 0.5);
    assert_rel(aeroi_cf_transitional(1e7, 5e5), 2.84233e-3, 1e-5);
    assert_rel(aeroi_cf_transitional(1e5, 5e5), aeroi_cf_laminar(1e5), 0.0);
    /* continuous at the transition Reynolds number */
    assert_rel(aeroi_cf_transitional(5e5 * (1 + 1e-9), 5e5), aeroi_cf_laminar(5e5), 1e-6);
    assert_rel(aeroi_cf_rough(1e-5), 3.2e-3, 1e-12);
    /* compressibility: (1 - 0.1 M^2) subsonic; at Mach 2 / (1 + 0.6)^0.58 */
    aero_drag_roughness smooth = aeroi_roughness(0.0);
    assert_rel(aeroi_cf(aeroi_cf_turbulent(1e7), 1e7, &smooth, 0.5), 3.00371e-3 * 0.975, 1e-5);
    assert_rel(aeroi_cf(aeroi_cf_turbulent(1e7), 1e7, &smooth, 2.0), 3.00371e-3 / pow(1.6, 0.58),
               1e-5);
    /* Prandtl's A once, as a sweep takes it, gives the hand value above:
     * 3.00371e-3 - 1613.8 / 1e7 = 2.84233e-3; no transition, no A */
    assert_near(aeroi_transition_offset(5e5), 1613.8, 0.5);
    assert_true(aeroi_transition_offset(0.0) == 0.0);
    assert_rel(aeroi_cf_transitional_with(1e7, 5e5, aeroi_transition_offset(5e5)), 2.84233e-3,
               1e-5);
    assert_rel(aeroi_cf_transitional_with(1e7, 0.0, 0.0), 3.00371e-3, 1e-5);
}

/* The roughness terms by hand, eps/L = 1e-5: the critical Reynolds number
 * 51 x (1e-5)^-1.039 = 51 x 10^5.195 = 7.99043e6, the fully rough Cf
 * 3.2e-3 (above). Below it the surface is smooth; above, at Re = 1e8 and
 * Mach 0.5, the smooth 0.455 / 8^2.58 x 0.975 = 2.07512e-3 is under the
 * rough 3.2e-3 / (1 + 0.18 x 0.25) = 3.06220e-3, which wins. */
static void roughness_terms(void **state)
{
    (void)state;
    aero_drag_roughness r = aeroi_roughness(1e-5);
    assert_rel(r.critical_re, 7.99043e6, 1e-5);
    assert_rel(r.cf_rough, 3.2e-3, 1e-12);
    double below = 7.9e6;
    assert_rel(aeroi_cf(aeroi_cf_turbulent(below), below, &r, 0.5),
               aeroi_cf_turbulent(below) * 0.975, 1e-15);
    assert_rel(aeroi_cf(aeroi_cf_turbulent(1e8), 1e8, &r, 0.5), 3.06220e-3, 1e-5);
    assert_rel(aeroi_cf_turbulent(1e8) * 0.975, 2.07512e-3, 1e-5);
}

/* Friction grows with roughness, and never falls below the smooth value. */
static void friction_monotonic_in_roughness(void **state)
{
    (void)state;
    double last = 0.0;
    for (double eps = 0.0; eps < 1e-3; eps = eps * 3.0 + 1e-7) {
        aero_drag_roughness r = aeroi_roughness(eps);
        double cf = aeroi_cf(aeroi_cf_transitional(3e7, 1e6), 3e7, &r, 0.5);
        assert_true(cf >= last);
        last = cf;
    }
    double cd_last = 0.0;
    for (double eps = 0.0; eps < 1e-3; eps = eps * 3.0 + 1e-7) {
        fixture f;
        aero_drag_input in = {.roughness = eps};
        prepare(&f, hpr_boattail(), in);
        aero_drag_point p = at(&f, 0.5);
        assert_true(p.skin_friction >= cd_last);
        cd_last = p.skin_friction;
    }
}

/* Wetted areas by hand. alpha3's three fins: 2 faces x 3 x (0.05 + 0.03) / 2
 * x 0.05 = 0.012 m^2. Its tube: pi 0.024 x 0.23 = 0.0173416 m^2. The
 * tangent ogive in closed form, an arc of revolution about its centre:
 * 2 pi rho (L + yc (asin(u1/rho) - asin(u0/rho))), rho = (R^2 + L^2)/(2R),
 * yc = R - rho, u0 = -L, u1 = 0. An elliptical nose is the half prolate
 * spheroid, pi R^2 (1 + L/(R e) asin e), e = sqrt(1 - R^2/L^2), in closed
 * form now (the 1000-frustum chain before held it to 1e-4). */
static void wetted_areas(void **state)
{
    (void)state;
    fixture f;
    aero_drag_input in = {0};
    prepare(&f, alpha3(), in);
    assert_rel(f.s.fins[0].wetted, 0.012, 1e-12);
    double L = 0.07, R = 0.012, rho = (R * R + L * L) / (2.0 * R), yc = R - rho;
    double exact = 2.0 * PI * rho * (L + yc * (asin(0.0) - asin(-L / rho)));
    assert_rel(f.s.nose_wetted, exact, 1e-9);
    assert_rel(f.s.body_wetted - f.s.nose_wetted, PI * 0.024 * 0.23, 1e-12);
    aero_vehicle v = alpha3();
    v.nose.shape = AERO_NOSE_ELLIPTICAL;
    prepare(&f, v, in);
    double e = sqrt(1.0 - R * R / (L * L));
    assert_rel(f.s.nose_wetted, PI * R * R * (1.0 + L / (R * e) * asin(e)), 1e-13);
}

/* Base drag: 0.14 on the base area subsonic (the paper), 0.25/M supersonic.
 * hpr_boattail's base (d 0.08) on S (d 0.1): 0.64, so 0.0896 at Mach 0.3 and
 * 0.25/2 x 0.64 = 0.08 at Mach 2; its airfoil fins add no trailing-edge base. */
static void base_drag_by_hand(void **state)
{
    (void)state;
    fixture f;
    aero_drag_input in = {0};
    prepare(&f, hpr_boattail(), in);
    assert_rel(at(&f, 0.3).base, 0.14 * 0.64, 1e-12);
    assert_rel(at(&f, 2.0).base, 0.25 / 2.0 * 0.64, 1e-12);
    assert_rel(at(&f, 1.0).base, 0.25 * 0.64, 1e-12);
}

/* Power on: below power off at every Mach, and the jet's exit area counts. */
static void power_on_below_power_off(void **state)
{
    (void)state;
    fixture off, on, nozzle;
    aero_drag_input a = {0}, b = {.power = AERO_POWER_ON},
                    c = {.power = AERO_POWER_ON, .has_nozzle = true, .nozzle_exit_diameter = 0.05};
    prepare(&off, hpr_boattail(), a);
    prepare(&on, hpr_boattail(), b);
    prepare(&nozzle, hpr_boattail(), c);
    for (double m = 0.1; m < 5.0; m += 0.1) {
        aero_drag_point p0 = at(&off, m), p1 = at(&on, m), p2 = at(&nozzle, m);
        assert_true(p1.base < p0.base);
        assert_true(p2.base <= p1.base);
        assert_true(p1.total < p0.total);
    }
}

/* The generic curves at every breakpoint of the paper's table. */
static void generic_curves_at_breakpoints(void **state)
{
    (void)state;
    const double mach[] = {0.00, 0.20, 0.40, 0.60, 0.70, 0.75, 0.80, 0.85, 0.90,
                           0.95, 1.00, 1.07, 1.10, 1.15, 1.20, 1.30, 1.50, 1.75,
                           2.20, 2.50, 3.00, 3.50, 4.00, 4.50, 5.00, 8.00};
    const double off[] = {0.548, 0.518, 0.503, 0.496, 0.498, 0.500, 0.508, 0.517, 0.536,
                          0.570, 0.632, 0.727, 0.743, 0.733, 0.718, 0.693, 0.661, 0.624,
                          0.563, 0.528, 0.475, 0.432, 0.405, 0.385, 0.375, 0.35};
    const double on[] = {0.476, 0.458, 0.444, 0.435, 0.434, 0.434, 0.434, 0.442, 0.460,
                         0.488, 0.516, 0.551, 0.556, 0.556, 0.550, 0.535, 0.510, 0.488,
                         0.452, 0.433, 0.407, 0.388, 0.374, 0.365, 0.36,  0.35};
    fixture f;
    aero_drag_input in = {0};
    prepare(&f, hpr_boattail(), in);
    assert_int_equal(AEROI_T_DRAG_GENERIC_OFF.n, 26);
    for (size_t i = 0; i < 26; ++i) {
        aero_drag_point p = at(&f, mach[i]);
        assert_rel(p.generic_off, off[i], 1e-12);
        assert_rel(p.generic_on, on[i], 1e-12);
    }
    /* between: Mach 1.05 is 5/7 of the way from 0.632 to 0.727 */
    assert_rel(at(&f, 1.05).generic_off, 0.632 + (0.727 - 0.632) * 5.0 / 7.0, 1e-9);
}

/* Continuity: no jump across the regime boundaries (laminar fade 0.7-0.8,
 * base law 0.6-1.0, wave 0.8-1.3, friction 0.9-1.1, excrescence 0.75-0.85 and
 * 1.15-1.25): at every boundary the total moves less than 0.1 % for a step
 * of 1e-6 in Mach. */
static void continuity_across_regimes(void **state)
{
    (void)state;
    const double bounds[] = {0.6, 0.7, 0.75, 0.8, 0.85, 0.9, 1.0, 1.1, 1.15, 1.2, 1.25, 1.3};
    aero_vehicle vs[] = {hpr_boattail(), alpha3(), aspire_vehicle()};
    for (size_t k = 0; k < 3; ++k) {
        fixture f;
        aero_drag_input in = {.roughness = 20e-6};
        prepare(&f, vs[k], in);
        for (size_t i = 0; i < sizeof bounds / sizeof bounds[0]; ++i) {
            double lo = at(&f, bounds[i] - 1e-6).total, hi = at(&f, bounds[i] + 1e-6).total;
            assert_rel(hi, lo, 1e-3);
        }
    }
}

/* A boat-tail steeper than 10 degrees separates: the base area grows back to
 * the fore diameter's by 15 degrees. */
static void boattail_separation_penalty(void **state)
{
    (void)state;
    aero_vehicle gentle = hpr_boattail(), steep = hpr_boattail();
    steep.body[1].length = 0.03;   /* atan(0.01 / 0.03) = 18.4 deg */
    steep.body[0].length += 0.07;
    fixture a, b;
    aero_drag_input in = {0};
    prepare(&a, gentle, in);
    prepare(&b, steep, in);
    assert_rel(a.s.base_area, 0.25 * PI * 0.08 * 0.08, 1e-12);
    assert_rel(b.s.base_area, 0.25 * PI * 0.1 * 0.1, 1e-12);
    assert_true(at(&b, 0.5).base > at(&a, 0.5).base);
}

/* Sharp airfoil fins have no leading-edge pressure drag; square ones do. */
static void fin_sections(void **state)
{
    (void)state;
    aero_vehicle sq = hpr_boattail(), af = hpr_boattail();
    sq.fin_sets[0].cross_section = AERO_FIN_SQUARE;
    fixture a, b;
    aero_drag_input in = {0};
    prepare(&a, sq, in);
    prepare(&b, af, in);
    aero_drag_point pa = at(&a, 0.5), pb = at(&b, 0.5);
    /* square: 0.85 q_stag/q (1 + 0.0625 + 0.0015625) cos^2 45 x 4 x 0.12 x 0.004 / S */
    double le = 0.85 * (1.0 + 0.25 / 4.0 + 0.0625 / 40.0) * 0.5 * 4 * 0.12 * 0.004 / (PI * 0.0025);
    assert_rel(pa.form - pb.form, le, 1e-9);
    assert_true(at(&b, 2.0).wave > at(&b, 0.5).wave);
}

/* Every term is on the reference area: doubling the reference diameter
 * quarters each of them, the nose's wave drag (whose cone coefficient is on
 * the nose's base area) included. */
static void reference_area_scaling(void **state)
{
    (void)state;
    aero_vehicle big = hpr_boattail();
    big.has_reference_diameter = true;
    big.reference_diameter = 0.2;
    fixture a, b;
    aero_drag_input in = {0};
    prepare(&a, hpr_boattail(), in);
    prepare(&b, big, in);
    aero_drag_point pa = at(&a, 2.0), pb = at(&b, 2.0);
    assert_rel(pb.wave, pa.wave / 4.0, 1e-12);
    assert_rel(pb.skin_friction, pa.skin_friction / 4.0, 1e-12);
    assert_rel(pb.base, pa.base / 4.0, 1e-12);
}

/* Calibration: the factor that makes the build-up hit a measured CD. */
static void calibration(void **state)
{
    (void)state;
    fixture f;
    aero_drag_input in = {0};
    prepare(&f, hpr_boattail(), in);
    double k;
    assert_int_equal(aero_drag_calibration(&f.s, &f.air, 0.3, 0.55, &k), AERO_OK);
    assert_rel(k * at(&f, 0.3).total, 0.55, 1e-12);
    assert_int_equal(aero_drag_calibration(&f.s, &f.air, 0.3, -1.0, &k), AERO_E_ARG);
}

/* The paper's excrescence allowances: 10 % subsonic, 20 % transonic, 15 % supersonic. */
static void excrescence_allowances(void **state)
{
    (void)state;
    fixture f;
    aero_drag_input in = {0};
    prepare(&f, hpr_boattail(), in);
    assert_rel(at(&f, 0.5).excrescence_fraction, 0.10, 0.0);
    assert_rel(at(&f, 1.0).excrescence_fraction, 0.20, 0.0);
    assert_rel(at(&f, 2.0).excrescence_fraction, 0.15, 0.0);
    /* hpr_boattail's fins are airfoils: no edge pressure drag in p.form */
    aero_drag_point p = at(&f, 0.5);
    assert_rel(p.excrescence, 0.10 * (p.skin_friction + p.form + p.wave), 1e-12);
}

/* The allowance as an input, and what it is on: alpha3's square fins (three,
 * span 50 mm, 2.4 mm thick, leading edge swept atan(20/50)) at Mach 0.5 have
 * a leading-edge pressure drag of 0.85 (1 + 0.5^2/4 + 0.5^4/40) cos^2 21.80 deg
 * x 0.00036 m^2 / (pi 0.024^2 / 4) = 0.904453 x 0.862069 x 0.795775 =
 * 0.620466 in p.form, which the allowance leaves out, as it does the base. */
static void excrescence_allowance_input(void **state)
{
    (void)state;
    fixture f;
    aero_vehicle v = alpha3();
    v.fin_sets[0].cross_section = AERO_FIN_SQUARE;
    aero_drag_input in = {0};
    in.has_excrescence_allowance = true;
    in.excrescence_allowance = 0.0;
    prepare(&f, v, in);
    assert_exact(at(&f, 0.5).excrescence, 0.0);
    in.excrescence_allowance = 0.5;
    prepare(&f, v, in);
    aero_drag_point p = at(&f, 0.5);
    assert_exact(p.excrescence_fraction, 0.5);
    assert_rel(p.excrescence, 0.5 * (p.skin_friction + p.form - 0.620466 + p.wave), 1e-5);
}

/* A rounded trailing edge has half a square one's base drag: alpha3's fins
 * at Mach 0.5, 0.14 x 0.00036 / 4.52389e-4 = 0.111408 square, 0.055704
 * rounded (the body's base is the same). */
static void rounded_trailing_edge_base(void **state)
{
    (void)state;
    fixture f;
    aero_vehicle v = alpha3();
    aero_drag_input in = {0};
    v.fin_sets[0].cross_section = AERO_FIN_SQUARE;
    prepare(&f, v, in);
    double square = at(&f, 0.5).base;
    v.fin_sets[0].cross_section = AERO_FIN_ROUNDED;
    prepare(&f, v, in);
    assert_rel(square - at(&f, 0.5).base, 0.055704, 1e-5);
}

/* Wedge sections by linear theory at Mach 2 (beta = sqrt 3) on alpha3's fins:
 * t/c = 2.4 mm over the 40.8333 mm mean aerodynamic chord = 0.0587755, the
 * three fins' planform over the reference area 0.006 / 4.52389e-4 =
 * 13.26291. Against the biconvex airfoil's (16/3) (t/c)^2 / beta: a double
 * wedge's 4 (t/c)^2 / beta is (4 - 16/3) x 0.0587755^2 / sqrt 3 x 13.26291 =
 * -0.0352704 less, a single wedge's (t/c)^2 / beta -0.1146286 less, and the
 * single wedge adds its blunt trailing edge's base drag, 0.25/2 x 3 x 0.05 x
 * 0.0024 / 4.52389e-4 = 0.0994718. Sharp leading edges: no edge pressure. */
static void wedge_sections(void **state)
{
    (void)state;
    fixture f;
    aero_vehicle v = alpha3();
    aero_drag_input in = {0};
    aero_drag_point p[3];
    const aero_fin_section sections[3] = {AERO_FIN_AIRFOIL, AERO_FIN_DOUBLE_WEDGE, AERO_FIN_WEDGE};
    for (int i = 0; i < 3; ++i) {
        v.fin_sets[0].cross_section = sections[i];
        prepare(&f, v, in);
        p[i] = at(&f, 2.0);
    }
    assert_rel(p[1].wave - p[0].wave, -0.0352704, 1e-5);
    assert_rel(p[2].wave - p[0].wave, -0.1146286, 1e-5);
    assert_rel(p[2].base - p[0].base, 0.0994718, 1e-5);
    assert_rel(p[1].base, p[0].base, 1e-12);
    assert_rel(p[1].form, p[0].form, 1e-12);
    assert_rel(p[2].form, p[0].form, 1e-12);
}

/* The fins' drag inputs of any planform: alpha3's elliptical fins (three,
 * C_R 0.05, s 0.05, rounded, 2.4 mm thick): planform n A = 3 pi 0.05^2 / 4 =
 * 5.8904862e-3, both faces 1.1780972e-2, MAC 8 C_R / (3 pi) = 0.042441318,
 * t/c = 0.0024 / 0.042441318 = 0.056549, leading edges n s t = 3.6e-4 (a
 * rounded trailing edge half that), the leading edge root to tip at atan(0.5):
 * cos^2 = 0.8. alpha3's trapezoid given as an outline has the trapezoid's
 * drag at every Mach. */
static void fins_of_any_planform(void **state)
{
    (void)state;
    fixture f, t, o;
    aero_drag_input in = {0};
    prepare(&f, alpha3_elliptical(), in);
    const struct aero_drag_fin *d = &f.s.fins[0];
    assert_rel(d->planform, 5.8904862e-3, 1e-7);
    assert_rel(d->wetted, 1.1780972e-2, 1e-7);
    assert_rel(d->mac, 0.042441318, 1e-7);
    assert_rel(d->t_c, 0.0024 / 0.042441318, 1e-7);
    assert_rel(d->le_area, 3.6e-4, 1e-12);
    assert_rel(d->te_area, 1.8e-4, 1e-12);
    assert_rel(d->cos2_le, 0.8, 1e-14);
    prepare(&t, alpha3(), in);
    prepare(&o, alpha3_outline(), in);
    for (double m = 0.1; m <= 3.0; m += 0.1) {
        aero_drag_point a = at(&t, m), b = at(&o, m);
        assert_rel(b.total, a.total, 1e-12);
        assert_rel(b.skin_friction, a.skin_friction, 1e-12);
        assert_rel(b.wave + b.base + b.form, a.wave + a.base + a.form, 1e-12);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(flat_plate_friction),
        cmocka_unit_test(roughness_terms),
        cmocka_unit_test(friction_monotonic_in_roughness),
        cmocka_unit_test(wetted_areas),
        cmocka_unit_test(base_drag_by_hand),
        cmocka_unit_test(power_on_below_power_off),
        cmocka_unit_test(generic_curves_at_breakpoints),
        cmocka_unit_test(continuity_across_regimes),
        cmocka_unit_test(boattail_separation_penalty),
        cmocka_unit_test(fin_sections),
        cmocka_unit_test(reference_area_scaling),
        cmocka_unit_test(calibration),
        cmocka_unit_test(excrescence_allowances),
        cmocka_unit_test(excrescence_allowance_input),
        cmocka_unit_test(rounded_trailing_edge_base),
        cmocka_unit_test(wedge_sections),
        cmocka_unit_test(fins_of_any_planform),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
