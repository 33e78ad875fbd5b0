/* The request reader: strictness (every error with its pointer), units; and
 * the core's limits and rules on what it read, as the request's errors. */
#include "test_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api/analysis.h"
#include "json/json_in.h"

static aerod_request REQ;
static aerod_errors ERRS;

static bool parse(const char *text)
{
    aerod_api_limits lim = aerod_api_default_limits();
    return aerod_parse_request(text, strlen(text), &lim, &REQ, &ERRS);
}

/* Read and validated by the core, as a request is. */
static bool accept(const char *text)
{
    if (!parse(text))
        return false;
    aerod_analysis *a = NULL;
    int status = aerod_analysis_run(AEROD_RUN_VALIDATE, &REQ, false, &a, &ERRS);
    aerod_analysis_free(a);
    return status == 0;
}

/* The vehicle of the contract core, with a hole %s for one more field. */
#define VEHICLE(extra_nose, extra_fin, extra_vehicle)                                         \
    "{\"vehicle\": {\"units\": \"mm\", \"nose\": {\"shape\": \"tangent_ogive\", \"length\": 70, " \
    "\"diameter\": 24" extra_nose "}, \"body\": [{\"type\": \"tube\", \"length\": 230, "          \
    "\"diameter\": 24}], \"fin_sets\": [{\"count\": 3, \"root_chord\": 50, \"tip_chord\": 30, "   \
    "\"span\": 50, \"sweep_length\": 20, \"position\": 250" extra_fin "}]" extra_vehicle "}}"

static void expect_error(const char *text, const char *code, const char *pointer)
{
    assert_false(accept(text));
    for (size_t i = 0; i < ERRS.n; ++i)
        if (strcmp(ERRS.e[i].code, code) == 0 && strcmp(ERRS.e[i].pointer, pointer) == 0)
            return;
    fail_msg("no %s at '%s'; first error: %s at '%s': %s", code, pointer,
             ERRS.n ? ERRS.e[0].code : "-", ERRS.n ? ERRS.e[0].pointer : "-",
             ERRS.n ? ERRS.e[0].message : "-");
}

static void minimal_vehicle_in_mm(void **state)
{
    (void)state;
    assert_true(parse(VEHICLE("", "", "")));
    assert_string_equal(REQ.unit->name, "mm");
    assert_rel(REQ.c.vehicle.nose.length, 0.070, 1e-12);
    assert_rel(REQ.c.vehicle.fin_sets[0].position, 0.250, 1e-12);
    assert_int_equal(REQ.c.vehicle.n_body, 1);
    assert_int_equal(REQ.c.vehicle.fin_sets[0].count, 3);
    assert_false(REQ.c.vehicle.mass.has_cg);
}

/* Without fin_sets the vehicle is a body alone, and the core takes it. */
static void body_alone(void **state)
{
    (void)state;
    assert_true(
        accept("{\"vehicle\": {\"units\": \"m\", \"nose\": {\"shape\": \"conical\", \"length\": 1, "
               "\"diameter\": 0.1}, \"body\": [{\"type\": \"tube\", \"length\": 2, "
               "\"diameter\": 0.1}]}}"));
    assert_int_equal(REQ.c.vehicle.n_fin_sets, 0);
    assert_true(
        accept("{\"vehicle\": {\"units\": \"m\", \"nose\": {\"shape\": \"conical\", \"length\": 1, "
               "\"diameter\": 0.1}, \"body\": [{\"type\": \"tube\", \"length\": 2, "
               "\"diameter\": 0.1}], \"fin_sets\": []}}"));
}

static void units_convert(void **state)
{
    (void)state;
    assert_true(parse("{\"vehicle\": {\"units\": \"in\", \"nose\": {\"shape\": \"conical\", "
                      "\"length\": 10, \"diameter\": 2}, \"body\": [{\"type\": \"tube\", "
                      "\"length\": 20, \"diameter\": 2}], \"fin_sets\": [{\"count\": 4, "
                      "\"root_chord\": 4, \"tip_chord\": 2, \"span\": 3, \"sweep_angle_deg\": 30, "
                      "\"position\": 26}], \"mass\": {\"cg\": 18}}}"));
    assert_rel(REQ.c.vehicle.nose.length, 0.254, 1e-12);
    assert_rel(REQ.c.vehicle.mass.cg, 18 * 0.0254, 1e-12);
    assert_int_equal(REQ.c.vehicle.fin_sets[0].sweep_kind, AERO_SWEEP_ANGLE);
    assert_rel(REQ.c.vehicle.fin_sets[0].sweep, PI / 6.0, 1e-12);
}

/* The contract vehicle in millimetres under another units value, with its
 * fittings in millimetres too: figures that break the metre limits of a
 * roughness (0.01 m), a launch lug (10 m long, 1 m across) and a rail button
 * (0.2 m) when read as metres. */
#define MM_FITTINGS(units, count)                                                             \
    "{\"vehicle\": {" units "\"nose\": {\"shape\": \"tangent_ogive\", \"length\": 70, "         \
    "\"diameter\": 24}, \"body\": [{\"type\": \"tube\", \"length\": 230, \"diameter\": 24}], "  \
    "\"fin_sets\": [{\"count\": 3, \"root_chord\": 50, \"tip_chord\": 30, \"span\": 50, "       \
    "\"position\": 250}], \"surface\": {\"roughness\": 0.05}, \"launch_lug\": {\"length\": 30, " \
    "\"outer_diameter\": 5}, \"rail_buttons\": {\"count\": " count ", \"diameter\": 10, "       \
    "\"height\": 8}}}"

/* vehicle.units is required; absent or not a unit, its error is the only
 * one about the lengths: no metre limit is applied to figures whose unit is
 * not known. Limits that do not depend on the unit are still reported. */
static void units_required(void **state)
{
    (void)state;
    assert_true(parse(MM_FITTINGS("\"units\": \"mm\", ", "2")));
    /* the same figures in metres break five limits: the check is live */
    assert_false(accept(MM_FITTINGS("\"units\": \"m\", ", "2")));
    assert_int_equal(ERRS.total, 5);
    assert_string_equal(ERRS.e[0].code, "out_of_range");

    assert_false(parse(MM_FITTINGS("", "2")));
    assert_int_equal(ERRS.total, 1);
    assert_string_equal(ERRS.e[0].code, "missing_field");
    assert_string_equal(ERRS.e[0].pointer, "/vehicle/units");
    assert_non_null(strstr(ERRS.e[0].message, "one of m, cm, mm, in, ft"));

    assert_false(parse(MM_FITTINGS("\"units\": \"millimetres\", ", "2")));
    assert_int_equal(ERRS.total, 1);
    assert_string_equal(ERRS.e[0].code, "invalid_value");
    assert_string_equal(ERRS.e[0].pointer, "/vehicle/units");

    /* a count's limit is no length's: still judged */
    assert_false(parse(MM_FITTINGS("\"units\": \"millimetres\", ", "17")));
    assert_int_equal(ERRS.total, 2);
    assert_string_equal(ERRS.e[1].code, "out_of_range");
    assert_string_equal(ERRS.e[1].pointer, "/vehicle/rail_buttons/count");
}

/* A vehicle sent as the request itself: one error, that it must be wrapped,
 * and not an unknown_field for each of its fields first. */
static void bare_vehicle(void **state)
{
    (void)state;
    assert_false(parse("{\"units\": \"mm\", \"nose\": {\"shape\": \"conical\", \"length\": 70, "
                       "\"diameter\": 24}, \"body\": [{\"type\": \"tube\", \"length\": 230, "
                       "\"diameter\": 24}], \"fin_sets\": [], \"conditions\": {}}"));
    assert_int_equal(ERRS.total, 1);
    assert_string_equal(ERRS.e[0].code, "missing_field");
    assert_string_equal(ERRS.e[0].pointer, "/vehicle");
    assert_non_null(strstr(ERRS.e[0].message, "wrapped in {\"vehicle\": ...}"));
    /* without any vehicle field it is an unknown key and a missing vehicle */
    assert_false(parse("{\"rocket\": {}}"));
    assert_int_equal(ERRS.total, 2);
    assert_string_equal(ERRS.e[0].code, "unknown_field");
    assert_string_equal(ERRS.e[1].pointer, "/vehicle");
    assert_null(strstr(ERRS.e[1].message, "wrapped"));
}

/* An unknown key or a value not of an enum names the valid one close to it. */
static void did_you_mean(void **state)
{
    (void)state;
    expect_error(VEHICLE("", ", \"sweep_lenght\": 20", ""), "unknown_field",
                 "/vehicle/fin_sets/0/sweep_lenght");
    assert_string_equal(ERRS.e[0].message,
                        "is not a field of this object (did you mean \"sweep_length\"?)");
    expect_error(VEHICLE(", \"xyz\": 1", "", ""), "unknown_field", "/vehicle/nose/xyz");
    assert_string_equal(ERRS.e[0].message, "is not a field of this object");
    expect_error("{\"vehicle\": {\"units\": \"mm\", \"nose\": {\"shape\": \"tangent-ogive\", "
                 "\"length\": 70, \"diameter\": 24}}}",
                 "invalid_value", "/vehicle/nose/shape");
    assert_non_null(strstr(ERRS.e[0].message, "lv_haack (did you mean \"tangent_ogive\"?)"));
    expect_error("{\"vehicle\": {\"units\": \"millimetres\"}}", "invalid_value", "/vehicle/units");
    assert_string_equal(ERRS.e[0].message,
                        "must be one of: m, cm, mm, in, ft (did you mean \"mm\"?)");
    expect_error("{\"vehicle\": {\"units\": \"furlong\"}}", "invalid_value", "/vehicle/units");
    assert_string_equal(ERRS.e[0].message, "must be one of: m, cm, mm, in, ft");
    expect_error("{\"vehicles\": {}}", "unknown_field", "/vehicles");
    assert_non_null(strstr(ERRS.e[0].message, "(did you mean \"vehicle\"?)"));
}

static void conditions_ranges_and_lists(void **state)
{
    (void)state;
    assert_true(
        parse("{\"vehicle\": {\"units\": \"m\", \"nose\": {\"shape\": \"conical\", \"length\": 1, "
              "\"diameter\": 0.1}, \"body\": [{\"type\": \"tube\", \"length\": 2, "
              "\"diameter\": 0.1}], \"fin_sets\": [{\"count\": 4, \"root_chord\": 0.2, "
              "\"tip_chord\": 0.1, \"span\": 0.1, \"position\": 2.7}]}, "
              "\"conditions\": {\"mach\": {\"from\": 0.1, \"to\": 2.0, \"step\": 0.1}, "
              "\"alpha_deg\": [0, 2, 4], \"altitude\": 1000, \"power\": \"on\"}}"));
    assert_int_equal(REQ.c.conditions.n_mach, 20);
    assert_rel(REQ.c.conditions.mach[19], 2.0, 1e-12);
    assert_int_equal(REQ.c.conditions.n_alpha, 3);
    assert_rel(REQ.c.conditions.alpha[2], 4.0 * PI / 180.0, 1e-12);
    assert_int_equal(REQ.c.conditions.power, AERO_POWER_ON);
    assert_rel(REQ.c.conditions.altitude, 1000.0, 0.0);
}

static void strictness(void **state)
{
    (void)state;
    expect_error(VEHICLE(", \"colour\": \"red\"", "", ""), "unknown_field", "/vehicle/nose/colour");
    expect_error(VEHICLE(", \"Length\": 3", "", ""), "unknown_field", "/vehicle/nose/Length");
    expect_error(VEHICLE(", \"length\": 71", "", ""), "duplicate_key", "/vehicle/nose/length");
    expect_error(VEHICLE("", ", \"span\": \"50\"", ""), "duplicate_key",
                 "/vehicle/fin_sets/0/span");
    expect_error(VEHICLE("", "", ", \"reference_diameter\": 1e999"), "not_finite",
                 "/vehicle/reference_diameter");
    expect_error(VEHICLE("", "", ", \"reference_diameter\": true"), "wrong_type",
                 "/vehicle/reference_diameter");
    expect_error("{\"vehicle\": {\"units\": \"furlong\"}}", "invalid_value", "/vehicle/units");
    expect_error("{\"vehicle\": {\"fin_sets\": [{\"count\": 2.5}]}}", "wrong_type",
                 "/vehicle/fin_sets/0/count");
    expect_error(VEHICLE("", ", \"cross_section\": 1", ""), "wrong_type",
                 "/vehicle/fin_sets/0/cross_section");
    expect_error(VEHICLE("", ", \"sweep_angle_deg\": 10", ""), "conflicting_fields",
                 "/vehicle/fin_sets/0/sweep_angle_deg");
    expect_error("{\"vehicle\": {}}", "missing_field", "/vehicle/nose");
    expect_error("{}", "missing_field", "/vehicle");
    expect_error("[]", "wrong_type", "");
    expect_error("{\"vehicle\": 1, \"x~/y\": 2}", "unknown_field", "/x~0~1y");
    expect_error(VEHICLE("", "", ", \"mass\": {\"cg\": 175.5, \"cg\": 1}"), "duplicate_key",
                 "/vehicle/mass/cg");
    expect_error("{\"vehicle\": {\"units\": \"m\", \"nose\": {\"shape\": \"conical\", \"length\": "
                 "1, \"diameter\": 1}, "
                 "\"body\": [{\"type\": \"tube\", \"length\": 1, \"diameter\": 1, "
                 "\"aft_diameter\": 1}], \"fin_sets\": []}}",
                 "unknown_field", "/vehicle/body/0/aft_diameter");
}

static void lexical(void **state)
{
    (void)state;
    expect_error("{\"vehicle\": 01}", "invalid_json", "");
    expect_error("{\"vehicle\": \"a\x01\"}", "invalid_json", "");
    expect_error("{\"vehicle\": \"\xff\"}", "invalid_json", "");
    expect_error("{\"vehicle\": ", "invalid_json", "");
    expect_error("{\"vehicle\": {}} trailing", "invalid_json", "");
    /* a NUL inside the length */
    aerod_api_limits lim = aerod_api_default_limits();
    const char nul[] = "{\"vehicle\": {}}\0{}";
    assert_false(aerod_parse_request(nul, sizeof nul - 1, &lim, &REQ, &ERRS));
    assert_string_equal(ERRS.e[0].code, "invalid_json");
    /* exponents may have leading zeros; -0.5 and 10 are fine */
    assert_true(parse(VEHICLE("", "", ", \"mass\": {\"cg\": 1.75e02, \"mass\": 0.5}")));
    assert_rel(REQ.c.vehicle.mass.cg, 0.175, 1e-12);
}

/* JSON's number grammar (RFC 8259 section 6), which cJSON is laxer than. */
static void number_grammar(void **state)
{
    (void)state;
    static const char *const bad[] = {"50.", ".5", "+1",    "01",  "-01",   "1.", "1e",
                                      "1e+", "-",  "1.2.3", "1-2", "1E5.0", "--1"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char body[64];
        snprintf(body, sizeof body, "{\"vehicle\": %s}", bad[i]);
        expect_error(body, "invalid_json", "");
        assert_non_null(strstr(ERRS.e[0].message, "grammar"));
    }
    expect_error("{\"vehicle\": 0x10}", "invalid_json", ""); /* 0, then no JSON */
    /* -0.5e-3, 0, 1E+2 and 10 are numbers: the vehicle is the wrong type */
    static const char *const good[] = {"-0.5e-3", "0", "1E+2", "10", "-0", "0.25"};
    for (size_t i = 0; i < sizeof good / sizeof good[0]; i++) {
        char body[64];
        snprintf(body, sizeof body, "{\"vehicle\": %s}", good[i]);
        expect_error(body, "wrong_type", "/vehicle");
    }
}

/* \u escapes: four hex digits, surrogates in pairs, never U+0000 (which
 * would cut a C string: "span\u0000evil" read as span). */
static void unicode_escapes(void **state)
{
    (void)state;
    static const char *const bad[] = {"\"span\\u0000evil\"", "\"tangent_ogive\\uZZZZjunk\"",
                                      "\"\\u12\"",           "\"\\ud800\"",
                                      "\"\\ud800\\u0041\"",  "\"\\udc00\"",
                                      "\"\\x41\"",           "\"\\U0041\""};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char body[96];
        snprintf(body, sizeof body, "{\"vehicle\": {%s: 1}}", bad[i]);
        expect_error(body, "invalid_json", "");
    }
    /* a pair, a BMP letter and every simple escape are fine: the key is unknown */
    assert_false(accept("{\"vehicle\": {\"units\": \"m\", "
                        "\"\\ud83d\\ude00\\u00e9\\\"\\\\\\/\\b\\f\\n\\r\\t\": 1}}"));
    assert_string_equal(ERRS.e[0].code, "unknown_field");
}

/* A syntax error's place as line and column, worked by hand. */
static void syntax_error_line_column(void **state)
{
    (void)state;
    /* Line 4 is 4 spaces, "nose": (col 5-11), a space, { (13), "shape":
     * (14-21), a space, "conical" (23-31), a space: the missing comma leaves
     * "length" at column 33, byte 2 + 15 + 19 + 32 = 68. */
    expect_error("{\n"
                 "  \"vehicle\": {\n"
                 "    \"units\": \"mm\",\n"
                 "    \"nose\": {\"shape\": \"conical\" \"length\": 1}\n"
                 "  }\n"
                 "}\n",
                 "invalid_json", "");
    assert_int_equal(ERRS.total, 1);
    assert_int_equal(ERRS.e[0].line, 4);
    assert_int_equal(ERRS.e[0].column, 33);
    assert_int_equal(ERRS.e[0].offset, 68);
    assert_string_equal(ERRS.e[0].message, "malformed JSON at line 4, column 33 (byte 68)");
    /* A lexical error: line 2 is a tab, a quote, e-acute (two bytes, one
     * character) and the raw control character, at column 4, byte 13 + 4 */
    expect_error("{\"vehicle\": \n\t\"\xc3\xa9\x01\"}", "invalid_json", "");
    assert_int_equal(ERRS.e[0].line, 2);
    assert_int_equal(ERRS.e[0].column, 4);
    assert_string_equal(ERRS.e[0].message,
                        "raw control character in a string at line 2, column 4 (byte 17)");
    /* the end of a truncated body: just past its last byte */
    expect_error("{\"vehicle\": ", "invalid_json", "");
    assert_int_equal(ERRS.e[0].line, 1);
    assert_int_equal(ERRS.e[0].column, 13);
}

/* The core's rules come back as invalid_vehicle errors with pointers and
 * values in the request's units. */
static void physics_errors_point_at_fields(void **state)
{
    (void)state;
    expect_error(VEHICLE("", ", \"thickness\": 0", ""), "invalid_vehicle",
                 "/vehicle/fin_sets/0/thickness");
    expect_error(VEHICLE("", "", ", \"mass\": {\"cg\": 400}"), "invalid_vehicle",
                 "/vehicle/mass/cg");
    assert_non_null(strstr(ERRS.e[0].message, "400 mm"));
    assert_string_equal(ERRS.e[0].rule, "outside_vehicle");
    expect_error("{\"vehicle\": {\"units\": \"m\", \"nose\": {\"shape\": \"conical\", \"length\": "
                 "1, \"diameter\": 1}, "
                 "\"body\": [{\"type\": \"tube\", \"length\": 1, \"diameter\": 2}], "
                 "\"fin_sets\": [{\"count\": 4, \"root_chord\": 0.5, \"tip_chord\": 0.2, "
                 "\"span\": 0.5, \"position\": 1.6}]}}",
                 "invalid_vehicle", "/vehicle/body/0/diameter");
}

static void sweep_limits(void **state)
{
    (void)state;
    expect_error("{\"vehicle\": {}, \"conditions\": {\"mach\": {\"from\": 0, \"to\": 10, "
                 "\"step\": 0.001}}}",
                 "too_many_points", "/conditions/mach");
    expect_error("{\"vehicle\": {}, \"conditions\": {\"mach\": [0.5, 11]}}", "out_of_range",
                 "/conditions/mach/1");
    expect_error("{\"vehicle\": {}, \"conditions\": {\"mach\": {\"from\": 1, \"to\": 0.5, "
                 "\"step\": 0.1}}}",
                 "out_of_range", "/conditions/mach/to");
    expect_error("{\"vehicle\": {}, \"conditions\": {\"alpha_deg\": \"all\"}}", "wrong_type",
                 "/conditions/alpha_deg");
}

/* The vehicle of VEHICLE with the fin set given in full (its planform's own
 * fields). */
#define FINS(fin_set)                                                                          \
    "{\"vehicle\": {\"units\": \"mm\", \"nose\": {\"shape\": \"tangent_ogive\", \"length\": 70, " \
    "\"diameter\": 24}, \"body\": [{\"type\": \"tube\", \"length\": 230, \"diameter\": 24}], "  \
    "\"fin_sets\": [{\"count\": 3, \"position\": 250, " fin_set "}]}}"

/* planform (default trapezoidal) and points, in the request's length unit. */
static void planforms(void **state)
{
    (void)state;
    assert_true(accept(FINS("\"root_chord\": 50, \"tip_chord\": 30, \"span\": 50")));
    assert_int_equal(REQ.c.vehicle.fin_sets[0].planform, AERO_PLANFORM_TRAPEZOIDAL);
    assert_true(accept(FINS("\"planform\": \"trapezoidal\", \"root_chord\": 50, \"tip_chord\": 30, "
                            "\"span\": 50")));
    assert_true(accept(FINS("\"planform\": \"elliptical\", \"root_chord\": 50, \"span\": 40")));
    const aero_fin_set *f = &REQ.c.vehicle.fin_sets[0];
    assert_int_equal(f->planform, AERO_PLANFORM_ELLIPTICAL);
    assert_rel(f->root_chord, 0.050, 1e-12);
    assert_rel(f->span, 0.040, 1e-12);
    assert_int_equal(f->n_points, 0);
    assert_true(accept(FINS("\"planform\": \"free_form\", \"points\": [[0, 0], [20, 50], "
                            "[50, 50], [50, 0]]")));
    assert_int_equal(f->planform, AERO_PLANFORM_FREE_FORM);
    assert_int_equal(f->n_points, 4);
    assert_rel(f->points[1].x, 0.020, 1e-12);
    assert_rel(f->points[1].y, 0.050, 1e-12);
    assert_rel(f->points[3].x, 0.050, 1e-12);
    assert_exact(f->root_chord, 0.0); /* derived by the core, not read */
}

/* Fields a planform does not take, and malformed outlines. */
static void planform_strictness(void **state)
{
    (void)state;
    expect_error(FINS("\"planform\": \"elliptical\", \"root_chord\": 50, \"span\": 40, "
                      "\"tip_chord\": 10"),
                 "unknown_field", "/vehicle/fin_sets/0/tip_chord");
    expect_error(FINS("\"planform\": \"elliptical\", \"root_chord\": 50, \"span\": 40, "
                      "\"sweep_angle_deg\": 10"),
                 "unknown_field", "/vehicle/fin_sets/0/sweep_angle_deg");
    expect_error(FINS("\"planform\": \"elliptical\", \"root_chord\": 50"), "missing_field",
                 "/vehicle/fin_sets/0/span");
    expect_error(FINS("\"root_chord\": 50, \"tip_chord\": 30, \"span\": 50, \"points\": "
                      "[[0, 0], [20, 50], [50, 0]]"),
                 "unknown_field", "/vehicle/fin_sets/0/points");
    expect_error(FINS("\"planform\": \"free_form\", \"span\": 50, \"points\": [[0, 0], [20, "
                      "50], [50, 0]]"),
                 "unknown_field", "/vehicle/fin_sets/0/span");
    expect_error(FINS("\"planform\": \"free_form\""), "missing_field",
                 "/vehicle/fin_sets/0/points");
    expect_error(FINS("\"planform\": \"delta\", \"root_chord\": 50, \"span\": 40"), "invalid_value",
                 "/vehicle/fin_sets/0/planform");
    expect_error(FINS("\"planform\": \"free_form\", \"points\": [[0, 0], [50, 0]]"), "out_of_range",
                 "/vehicle/fin_sets/0/points");
    expect_error(FINS("\"planform\": \"free_form\", \"points\": {\"x\": 1}"), "wrong_type",
                 "/vehicle/fin_sets/0/points");
    expect_error(FINS("\"planform\": \"free_form\", \"points\": [[0, 0], [20, 50, 1], [50, 0]]"),
                 "wrong_type", "/vehicle/fin_sets/0/points/1");
    expect_error(FINS("\"planform\": \"free_form\", \"points\": [[0, 0], [20, \"50\"], [50, 0]]"),
                 "wrong_type", "/vehicle/fin_sets/0/points/1/1");
    expect_error(FINS("\"planform\": \"free_form\", \"points\": [[0, 0], [20, 5e7], [50, 0]]"),
                 "out_of_range", "/vehicle/fin_sets/0/points/1");
}

/* The core's outline rules, each at its point, with the numbers in the
 * request's unit. */
static void outline_errors_point_at_points(void **state)
{
    (void)state;
    expect_error(FINS("\"planform\": \"free_form\", \"points\": [[0, 0], [60, 50], [10, 50], "
                      "[50, 0]]"),
                 "invalid_vehicle", "/vehicle/fin_sets/0/points/0");
    assert_string_equal(ERRS.e[0].rule, "outline_self_intersecting");
    assert_non_null(strstr(ERRS.e[0].message, "point 2"));
    expect_error(FINS("\"planform\": \"free_form\", \"points\": [[1, 0], [20, 50], [50, 0]]"),
                 "invalid_vehicle", "/vehicle/fin_sets/0/points/0");
    assert_string_equal(ERRS.e[0].rule, "outline_start");
    assert_non_null(strstr(ERRS.e[0].message, "[1, 0] mm"));
    expect_error(FINS("\"planform\": \"free_form\", \"points\": [[0, 0], [20, 50], [50, 3]]"),
                 "invalid_vehicle", "/vehicle/fin_sets/0/points/2");
    assert_string_equal(ERRS.e[0].rule, "outline_end");
    expect_error(FINS("\"planform\": \"free_form\", \"points\": [[0, 0], [20, 0], [30, 40], "
                      "[50, 0]]"),
                 "invalid_vehicle", "/vehicle/fin_sets/0/points/1");
    assert_string_equal(ERRS.e[0].rule, "not_positive");
    assert_non_null(strstr(ERRS.e[0].message, "y = 0 mm"));
    /* the derived root chord must sit on the body: 250 + 60 > 300 */
    expect_error(FINS("\"planform\": \"free_form\", \"points\": [[0, 0], [20, 50], [60, 0]]"),
                 "invalid_vehicle", "/vehicle/fin_sets/0/position");
    assert_string_equal(ERRS.e[0].rule, "fins_off_aft_end");
    assert_non_null(strstr(ERRS.e[0].message, "310 mm"));
}

/* A hostile object with thousands of unknown keys stops at the error cap. */
static void error_list_is_bounded(void **state)
{
    (void)state;
    size_t cap = 200000, n = 0;
    char *s = malloc(cap);
    n += (size_t)snprintf(s + n, cap - n, "{");
    for (int i = 0; i < 10000; ++i)
        n += (size_t)snprintf(s + n, cap - n, "%s\"k%d\":1", i ? "," : "", i);
    snprintf(s + n, cap - n, "}");
    assert_false(parse(s));
    assert_int_equal(ERRS.n, AEROD_MAX_ERRORS);
    free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(minimal_vehicle_in_mm),
        cmocka_unit_test(body_alone),
        cmocka_unit_test(units_convert),
        cmocka_unit_test(units_required),
        cmocka_unit_test(bare_vehicle),
        cmocka_unit_test(did_you_mean),
        cmocka_unit_test(conditions_ranges_and_lists),
        cmocka_unit_test(strictness),
        cmocka_unit_test(lexical),
        cmocka_unit_test(number_grammar),
        cmocka_unit_test(unicode_escapes),
        cmocka_unit_test(syntax_error_line_column),
        cmocka_unit_test(physics_errors_point_at_fields),
        cmocka_unit_test(sweep_limits),
        cmocka_unit_test(error_list_is_bounded),
        cmocka_unit_test(planforms),
        cmocka_unit_test(planform_strictness),
        cmocka_unit_test(outline_errors_point_at_points),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
