/* aeroi_interp1 / aeroi_interp2 against hand calculations. */
#include "test_util.h"

#include <stdbool.h>

#include "numeric/interp.h"
#include "numeric/lookup.h"

/* y = 2, 4, -2 at x = 0, 1, 3: slopes +2 then -3. */
static const double line_x[] = {0, 1, 3};
static const double line_y[] = {2, 4, -2};
static const aeroi_table1 line = {"test line", COUNT(line_x), line_x, line_y};

/* Values that are not exact in binary, to exercise rounding at breakpoints. */
static const double odd_x[] = {0.1, 0.3, 0.7, 1.1, 2.3};
static const double odd_y[] = {0.47, 0.49, 0.51, 0.63, 0.64};
static const aeroi_table1 odd = {"test odd", COUNT(odd_x), odd_x, odd_y};

/* z(x, y) rows x = 0, 2; columns y = 0, 1, 3. */
static const double grid_x[] = {0, 2};
static const double grid_y[] = {0, 1, 3};
static const double grid_z[] = {1, 3, 7, 5, 11, 3};
static const aeroi_table2 grid = {"test grid", 2, 3, grid_x, grid_y, grid_z};

static double at1(const aeroi_table1 *t, double x, aeroi_clamp *c)
{
    double v = (double)NAN;
    assert_int_equal(aeroi_interp1(t, x, &v, c), AERO_OK);
    return v;
}

static double at2(const aeroi_table2 *t, double x, double y, aeroi_clamp *cx, aeroi_clamp *cy)
{
    double v = (double)NAN;
    assert_int_equal(aeroi_interp2(t, x, y, &v, cx, cy), AERO_OK);
    return v;
}

static void assert_report(const aeroi_clamp *c, bool clamped, double input, double lo, double hi)
{
    assert_int_equal(c->clamped, clamped);
    assert_exact(c->input, input);
    assert_exact(c->lo, lo);
    assert_exact(c->hi, hi);
}

/* x = 0.5: 2 + 0.5 * 2 = 3.  x = 2: 4 + (1/2)(-6) = 1.  x = 2.5: 4 + (3/4)(-6) = -0.5. */
static void interp1_between_breakpoints(void **state)
{
    (void)state;
    aeroi_clamp c;
    assert_near(at1(&line, 0.5, &c), 3.0, 1e-15);
    assert_report(&c, false, 0.5, 0, 3);
    assert_near(at1(&line, 2.0, &c), 1.0, 1e-15);
    assert_near(at1(&line, 2.5, &c), -0.5, 1e-15);
    /* odd: x = 0.9 is half way from 0.7 to 1.1: (0.51 + 0.63) / 2 = 0.57. */
    assert_near(at1(&odd, 0.9, &c), 0.57, 1e-15);
}

/* Breakpoints, both ends included, give the stored value and no clamp. */
static void interp1_exact_at_breakpoints(void **state)
{
    (void)state;
    aeroi_clamp c;
    for (size_t i = 0; i < COUNT(odd_x); i++) {
        assert_exact(at1(&odd, odd_x[i], &c), odd_y[i]);
        assert_report(&c, false, odd_x[i], 0.1, 2.3);
    }
}

static void interp1_clamps_and_reports(void **state)
{
    (void)state;
    aeroi_clamp c;
    assert_exact(at1(&line, -1.0, &c), 2.0);
    assert_report(&c, true, -1.0, 0, 3);
    assert_exact(at1(&line, 10.0, &c), -2.0);
    assert_report(&c, true, 10.0, 0, 3);
    assert_exact(at1(&line, -(double)INFINITY, &c), 2.0);
    assert_report(&c, true, -(double)INFINITY, 0, 3);
    assert_exact(at1(&line, (double)INFINITY, &c), -2.0);
    assert_report(&c, true, (double)INFINITY, 0, 3);
    /* The smallest step outside is still reported. */
    assert_exact(at1(&odd, nextafter(2.3, 3.0), &c), 0.64);
    assert_true(c.clamped);
}

/* Left and right limits at every breakpoint meet the value there. */
static void interp1_continuous(void **state)
{
    (void)state;
    aeroi_clamp c;
    for (size_t i = 1; i + 1 < COUNT(odd_x); i++) {
        double left = at1(&odd, nextafter(odd_x[i], -(double)INFINITY), &c);
        double right = at1(&odd, nextafter(odd_x[i], (double)INFINITY), &c);
        assert_near(left, odd_y[i], 1e-12);
        assert_near(right, odd_y[i], 1e-12);
        assert_near(left, right, 1e-12);
    }
}

/* Errors leave the output untouched. */
static void interp1_errors(void **state)
{
    (void)state;
    aeroi_clamp c;
    double v = 42.0;
    aeroi_table1 one = {"one point", 1, line_x, line_y};
    aeroi_table1 none = {"no points", 0, line_x, line_y};
    aeroi_table1 no_x = {"no x", 3, NULL, line_y};
    aeroi_table1 no_y = {"no y", 3, line_x, NULL};
    assert_int_equal(aeroi_interp1(NULL, 0.5, &v, &c), AERO_E_ARG);
    assert_int_equal(aeroi_interp1(&line, 0.5, NULL, &c), AERO_E_ARG);
    assert_int_equal(aeroi_interp1(&line, 0.5, &v, NULL), AERO_E_ARG);
    assert_int_equal(aeroi_interp1(&one, 0.0, &v, &c), AERO_E_ARG);
    assert_int_equal(aeroi_interp1(&none, 0.0, &v, &c), AERO_E_ARG);
    assert_int_equal(aeroi_interp1(&no_x, 0.5, &v, &c), AERO_E_ARG);
    assert_int_equal(aeroi_interp1(&no_y, 0.5, &v, &c), AERO_E_ARG);
    assert_int_equal(aeroi_interp1(&line, (double)NAN, &v, &c), AERO_E_ARG);
    assert_exact(v, 42.0);
}

/* (1, 0.5): at y = 0 (1 + 5)/2 = 3, at y = 1 (3 + 11)/2 = 7, half way 5.
 * (0.5, 2): x weight 1/4; at y = 1 3 + 8/4 = 5, at y = 3 7 - 4/4 = 6, half way 5.5.
 * (2, 2): on the x = 2 edge, (11 + 3)/2 = 7. */
static void interp2_between_breakpoints(void **state)
{
    (void)state;
    aeroi_clamp cx, cy;
    assert_near(at2(&grid, 1.0, 0.5, &cx, &cy), 5.0, 1e-15);
    assert_report(&cx, false, 1.0, 0, 2);
    assert_report(&cy, false, 0.5, 0, 3);
    assert_near(at2(&grid, 0.5, 2.0, &cx, &cy), 5.5, 1e-15);
    assert_near(at2(&grid, 2.0, 2.0, &cx, &cy), 7.0, 1e-15);
}

/* Bilinear interpolation reproduces a bilinear function anywhere. */
static void interp2_reproduces_bilinear(void **state)
{
    (void)state;
    static const double x[] = {-1, 0.5, 2}, y[] = {0, 0.25, 1, 4};
    double z[COUNT(x) * COUNT(y)];
    for (size_t i = 0; i < COUNT(x); i++)
        for (size_t j = 0; j < COUNT(y); j++)
            z[i * COUNT(y) + j] = 1 + 2 * x[i] - 3 * y[j] + 4 * x[i] * y[j];
    aeroi_table2 t = {"bilinear", COUNT(x), COUNT(y), x, y, z};
    aeroi_clamp cx, cy;
    for (double u = -1; u <= 2; u += 0.125)
        for (double w = 0; w <= 4; w += 0.375)
            assert_near(at2(&t, u, w, &cx, &cy), 1 + 2 * u - 3 * w + 4 * u * w, 1e-12);
}

static void interp2_exact_at_grid_points(void **state)
{
    (void)state;
    aeroi_clamp cx, cy;
    for (size_t i = 0; i < COUNT(grid_x); i++)
        for (size_t j = 0; j < COUNT(grid_y); j++) {
            assert_exact(at2(&grid, grid_x[i], grid_y[j], &cx, &cy), grid_z[i * 3 + j]);
            assert_report(&cx, false, grid_x[i], 0, 2);
            assert_report(&cy, false, grid_y[j], 0, 3);
        }
}

/* Each axis is clamped and reported on its own. */
static void interp2_clamps_each_axis(void **state)
{
    (void)state;
    aeroi_clamp cx, cy;
    assert_exact(at2(&grid, -5.0, 9.0, &cx, &cy), 7.0);
    assert_report(&cx, true, -5.0, 0, 2);
    assert_report(&cy, true, 9.0, 0, 3);
    /* x inside (half way), y below: (1 + 5)/2 = 3. */
    assert_near(at2(&grid, 1.0, -0.5, &cx, &cy), 3.0, 1e-15);
    assert_report(&cx, false, 1.0, 0, 2);
    assert_report(&cy, true, -0.5, 0, 3);
    assert_exact(at2(&grid, 2.5, 1.0, &cx, &cy), 11.0);
    assert_report(&cx, true, 2.5, 0, 2);
    assert_report(&cy, false, 1.0, 0, 3);
}

/* Across each interior breakpoint of either axis, at several points along
 * the other axis, both one-sided limits meet the value on the grid line. */
static void interp2_continuous(void **state)
{
    (void)state;
    static const double x[] = {0.1, 0.3, 0.7, 1.1}, y[] = {0.2, 0.6, 1.3, 2.0};
    static const double z[] = {0.47, 0.48, 0.49, 0.52, 0.50, 0.56, 0.59, 0.60,
                               0.63, 0.64, 0.61, 0.62, 0.64, 0.63, 0.64, 0.66};
    aeroi_table2 t = {"continuity", 4, 4, x, y, z};
    aeroi_clamp cx, cy;
    for (size_t k = 1; k < 3; k++)
        for (double s = 0.0; s <= 1.0; s += 0.125) {
            double u = x[0] + s * (x[3] - x[0]), w = y[0] + s * (y[3] - y[0]);
            double on = at2(&t, u, y[k], &cx, &cy);
            assert_near(at2(&t, u, nextafter(y[k], -(double)INFINITY), &cx, &cy), on, 1e-12);
            assert_near(at2(&t, u, nextafter(y[k], (double)INFINITY), &cx, &cy), on, 1e-12);
            on = at2(&t, x[k], w, &cx, &cy);
            assert_near(at2(&t, nextafter(x[k], -(double)INFINITY), w, &cx, &cy), on, 1e-12);
            assert_near(at2(&t, nextafter(x[k], (double)INFINITY), w, &cx, &cy), on, 1e-12);
        }
}

static void interp2_errors(void **state)
{
    (void)state;
    aeroi_clamp cx, cy;
    double v = 42.0;
    aeroi_table2 narrow_x = {"nx 1", 1, 3, grid_x, grid_y, grid_z};
    aeroi_table2 narrow_y = {"ny 1", 2, 1, grid_x, grid_y, grid_z};
    aeroi_table2 no_x = {"no x", 2, 3, NULL, grid_y, grid_z};
    aeroi_table2 no_y = {"no y", 2, 3, grid_x, NULL, grid_z};
    aeroi_table2 no_z = {"no z", 2, 3, grid_x, grid_y, NULL};
    assert_int_equal(aeroi_interp2(NULL, 1, 1, &v, &cx, &cy), AERO_E_ARG);
    assert_int_equal(aeroi_interp2(&grid, 1, 1, NULL, &cx, &cy), AERO_E_ARG);
    assert_int_equal(aeroi_interp2(&grid, 1, 1, &v, NULL, &cy), AERO_E_ARG);
    assert_int_equal(aeroi_interp2(&grid, 1, 1, &v, &cx, NULL), AERO_E_ARG);
    assert_int_equal(aeroi_interp2(&narrow_x, 0, 1, &v, &cx, &cy), AERO_E_ARG);
    assert_int_equal(aeroi_interp2(&narrow_y, 1, 0, &v, &cx, &cy), AERO_E_ARG);
    assert_int_equal(aeroi_interp2(&no_x, 1, 1, &v, &cx, &cy), AERO_E_ARG);
    assert_int_equal(aeroi_interp2(&no_y, 1, 1, &v, &cx, &cy), AERO_E_ARG);
    assert_int_equal(aeroi_interp2(&no_z, 1, 1, &v, &cx, &cy), AERO_E_ARG);
    assert_int_equal(aeroi_interp2(&grid, (double)NAN, 1, &v, &cx, &cy), AERO_E_ARG);
    assert_int_equal(aeroi_interp2(&grid, 1, (double)NAN, &v, &cx, &cy), AERO_E_ARG);
    assert_exact(v, 42.0);
}

/* A look-up split in two, its value once (aeroi_lookup2_value) and its
 * notes at each use (aeroi_lookup2_notes), gives what aeroi_lookup2 gives:
 * the grid's corner 7 at (-5, 9), both axes clamped and reported at the
 * context's Mach; a repeat counted on the same note. */
static void lookup_split_reports_as_one(void **state)
{
    (void)state;
    aero_diag a_store[4], b_store[4];
    aero_diags a = aero_diags_over(a_store, 4), b = aero_diags_over(b_store, 4);
    aeroi_lookup_ctx ca = {&a, AERO_PART_NOSE, 0, AERO_FIELD_LENGTH, 0.7, false, 0.0};
    aeroi_lookup_ctx cb = ca;
    cb.diags = &b;
    for (int k = 0; k < 2; ++k) {
        assert_exact(aeroi_lookup2(&grid, -5.0, AEROI_P_MACH, 9.0, "y", &ca), 7.0);
        aeroi_lookup2_notes(&grid, -5.0, AEROI_P_MACH, 9.0, "y", &cb);
    }
    assert_exact(aeroi_lookup2_value(&grid, -5.0, 9.0), 7.0);
    assert_int_equal(a.n, 2);
    assert_int_equal(b.n, 2);
    for (size_t i = 0; i < 2; ++i) {
        assert_int_equal(b.items[i].code, AERO_D_TABLE_CLAMPED);
        assert_int_equal(b.items[i].count, 2);
        assert_int_equal(b.items[i].axis, a.items[i].axis);
        assert_string_equal(b.items[i].parameter, a.items[i].parameter);
        assert_exact(b.items[i].value, a.items[i].value);
        assert_exact(b.items[i].lo, a.items[i].lo);
        assert_exact(b.items[i].hi, a.items[i].hi);
        assert_exact(b.items[i].mach, 0.7);
    }
    assert_exact(b.items[0].value, -5.0);
    assert_exact(b.items[1].hi, 3.0);
    /* inside the table: no note */
    aeroi_lookup2_notes(&grid, 1.0, AEROI_P_MACH, 1.0, "y", &cb);
    assert_int_equal(b.n, 2);
    assert_true(isnan(aeroi_lookup2_value(&grid, (double)NAN, 1.0)));
}

/* A look-up at positions located once (aeroi_locate, aeroi_lookup2_at)
 * is aeroi_lookup2: the grid's value at (0.5, 2) by hand; clamps reported
 * alike at each use (a repeat counted); a NaN position gives NaN and no
 * note. */
static void lookup_at_positions(void **state)
{
    (void)state;
    /* at x = 0.5 (t = 0.25) between columns y = 1 (3 and 11) and 3 (7 and 3),
     * y = 2 (t = 0.5): lower 0.75 x 3 + 0.25 x 11 = 5, upper 0.75 x 7 +
     * 0.25 x 3 = 6, value 5.5 */
    aero_table_pos px = aeroi_locate(grid.x, grid.nx, 0.5), py = aeroi_locate(grid.y, grid.ny, 2.0);
    assert_true(px.ok && !px.clamped && px.i == 0);
    assert_exact(px.t, 0.25);
    assert_true(py.ok && py.i == 1);
    assert_exact(aeroi_interp2_at(&grid, &px, &py), 5.5);
    aero_diag a_store[4], b_store[4];
    aero_diags a = aero_diags_over(a_store, 4), b = aero_diags_over(b_store, 4);
    aeroi_lookup_ctx ca = {&a, AERO_PART_NOSE, 0, AERO_FIELD_LENGTH, 0.7, false, 0.0};
    aeroi_lookup_ctx cb = ca;
    cb.diags = &b;
    aero_table_pos qx = aeroi_locate(grid.x, grid.nx, -5.0),
                   qy = aeroi_locate(grid.y, grid.ny, 9.0);
    assert_true(qx.clamped && qy.clamped);
    for (int k = 0; k < 3; ++k) {
        assert_exact(aeroi_lookup2_at(&grid, &qx, AEROI_P_MACH, &qy, "y", &cb),
                     aeroi_lookup2(&grid, -5.0, AEROI_P_MACH, 9.0, "y", &ca));
    }
    assert_int_equal(b.n, 2);
    for (size_t i = 0; i < 2; ++i) {
        assert_int_equal(b.items[i].count, 3);
        assert_exact(b.items[i].value, a.items[i].value);
        assert_exact(b.items[i].lo, a.items[i].lo);
        assert_exact(b.items[i].hi, a.items[i].hi);
    }
    aero_table_pos bad = aeroi_locate(grid.y, grid.ny, (double)NAN);
    assert_false(bad.ok);
    assert_true(isnan(aeroi_lookup2_at(&grid, &qx, AEROI_P_MACH, &bad, "y", &cb)));
    assert_int_equal(b.n, 2);
    assert_int_equal(b.items[0].count, 3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(interp1_between_breakpoints),
        cmocka_unit_test(lookup_split_reports_as_one),
        cmocka_unit_test(lookup_at_positions),
        cmocka_unit_test(interp1_exact_at_breakpoints),
        cmocka_unit_test(interp1_clamps_and_reports),
        cmocka_unit_test(interp1_continuous),
        cmocka_unit_test(interp1_errors),
        cmocka_unit_test(interp2_between_breakpoints),
        cmocka_unit_test(interp2_reproduces_bilinear),
        cmocka_unit_test(interp2_exact_at_grid_points),
        cmocka_unit_test(interp2_clamps_each_axis),
        cmocka_unit_test(interp2_continuous),
        cmocka_unit_test(interp2_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
