/* The request's units: the plausibility of a vehicle's size (UNITS_SUSPECT),
 * on examples worked by hand. */
#include "test_util.h"

#include <string.h>

#include "api/analysis.h"
#include "api/units.h"
#include "json/json_in.h"
#include "text/diag_text.h"

static const aerod_unit *unit(const char *name)
{
    const aerod_unit *u = aerod_unit_find(name);
    assert_non_null(u);
    return u;
}

/* The ranges' geometric middles: sqrt(0.05 * 20) = 1 m long and
 * sqrt(0.005 * 1.5) = 0.0866 m across; a candidate's score is
 * |ln(L / 1)| + |ln(D / 0.0866)|. */
static void suspect_unit(void **state)
{
    (void)state;
    /* Written 1450 and 24 in "m": 1450 m by 24 m. Read in cm: 14.5 m by 0.24 m
     * (in range, score 2.674 + 1.019 = 3.69); in mm: 1.45 m by 0.024 m (in
     * range, 0.372 + 1.283 = 1.66); in in: 36.8 m long, in ft 442 m: out.
     * mm is nearer the middles. */
    assert_ptr_equal(aerod_unit_suspect(unit("m"), 1450.0, 24.0), unit("mm"));
    /* Written 0.3 and 0.024 in "mm": 0.0003 m by 0.000024 m. Read in m: 0.3 m
     * by 0.024 m (1.204 + 1.283 = 2.49); in ft: 0.0914 m by 0.0073 m, in range
     * too (2.392 + 2.473 = 4.87); in cm 3 mm and in in 7.6 mm long: out. */
    assert_ptr_equal(aerod_unit_suspect(unit("mm"), 0.0003, 0.000024), unit("m"));
    /* Written 40 and 3 (inches) in "m": 40 m by 3 m. In cm 0.4 by 0.03 m
     * (0.916 + 1.060 = 1.98), in in 1.016 by 0.0762 m (0.016 + 0.128 = 0.14),
     * in ft 12.2 by 0.914 m (2.50 + 2.36 = 4.86), in mm 0.04 m long: out. */
    assert_ptr_equal(aerod_unit_suspect(unit("m"), 40.0, 3.0), unit("in"));
    /* Plausible as it is: 0.3 m by 0.024 m; 20 m by 1.5 m, the upper ends */
    assert_null(aerod_unit_suspect(unit("mm"), 0.3, 0.024));
    assert_null(aerod_unit_suspect(unit("m"), 20.0, 1.5));
    assert_null(aerod_unit_suspect(unit("m"), 0.05, 0.005));
    /* 5 km by 20 mm: no unit brings both into range (in cm 50 m long; in mm
     * 0.02 mm across): proportions no unit changes */
    assert_null(aerod_unit_suspect(unit("m"), 5000.0, 0.02));
    /* a millimetre vehicle declared in inches is 7.6 m by 0.61 m: plausible,
     * so not caught */
    assert_null(aerod_unit_suspect(unit("in"), 300 * 0.0254, 24 * 0.0254));
}

static aerod_request REQ;
static aerod_errors ERRS;

/* The request of tests/data/alpha3.json's vehicle in a unit and a factor. */
static const aero_diag *analyse(const char *text, aerod_analysis **a)
{
    aerod_api_limits lim = aerod_api_default_limits();
    assert_true(aerod_parse_request(text, strlen(text), &lim, &REQ, &ERRS));
    assert_int_equal(aerod_analysis_run(AEROD_RUN_VALIDATE, &REQ, false, a, &ERRS), 0);
    for (size_t i = 0; i < (*a)->diags.n; ++i)
        if ((*a)->diags.items[i].code == AERO_D_UNITS_SUSPECT)
            return &(*a)->diags.items[i];
    return NULL;
}

#define ROCKET(units, nose, body, diameter, root, tip, span, position)                         \
    "{\"vehicle\": {\"units\": \"" units "\", \"nose\": {\"shape\": \"tangent_ogive\", "     \
    "\"length\": " nose ", \"diameter\": " diameter "}, \"body\": [{\"type\": \"tube\", "       \
    "\"length\": " body ", \"diameter\": " diameter "}], \"fin_sets\": [{\"count\": 3, "        \
    "\"root_chord\": " root ", \"tip_chord\": " tip ", \"span\": " span ", \"position\": " position \
    "}]}}"

static void warning_through_the_analysis(void **state)
{
    (void)state;
    aerod_analysis *a = NULL;
    /* 1450 m long (nose 350 + tube 1100) and 24 m across in "m": mm */
    const aero_diag *d = analyse(ROCKET("m", "350", "1100", "24", "100", "50", "60", "1350"), &a);
    assert_non_null(d);
    assert_int_equal(d->severity, AERO_WARNING);
    assert_string_equal(d->parameter, "mm");
    char buf[640];
    aerod_diag_pointer(d, buf, sizeof buf);
    assert_string_equal(buf, "/vehicle/units");
    aerod_text_ctx ctx = {.unit = a->unit, .stab = NULL};
    aerod_diag_message(d, &ctx, buf, sizeof buf);
    assert_non_null(strstr(buf, "the vehicle is 1450 m long with a reference diameter of 24 m"));
    assert_non_null(strstr(buf, "read in mm it is 1.45 m long and 24 mm across"));
    assert_non_null(strstr(buf, "are its lengths in \"mm\", not \"m\"?"));
    aerod_analysis_free(a);
    /* 0.3 mm long and 0.024 mm across in "mm": m */
    d = analyse(ROCKET("mm", "0.07", "0.23", "0.024", "0.05", "0.03", "0.05", "0.25"), &a);
    assert_non_null(d);
    assert_string_equal(d->parameter, "m");
    aerod_analysis_free(a);
    /* the same vehicle in m: no warning */
    d = analyse(ROCKET("m", "0.07", "0.23", "0.024", "0.05", "0.03", "0.05", "0.25"), &a);
    assert_null(d);
    aerod_analysis_free(a);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(suspect_unit),
        cmocka_unit_test(warning_through_the_analysis),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
