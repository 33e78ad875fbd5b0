/* "Did you mean": the edit distance and the choice suggested, on examples
 * worked by hand. */
#include "test_util.h"

#include <stdint.h>
#include <string.h>

#include "api/units.h"
#include "text/suggest.h"

static const char *const SHAPES[] = {"conical",    "tangent_ogive", "secant_ogive",
                                     "elliptical", "parabolic",     "power_series",
                                     "haack",      "von_karman",    "lv_haack"};
static const char *const FIN_KEYS[] = {"count",         "root_chord",      "tip_chord", "span",
                                       "sweep_length",  "sweep_angle_deg", "thickness", "position",
                                       "cross_section", "planform",        "points"};
static const char *const UNITS[] = {"m", "cm", "mm", "in", "ft"};

static void edit_distance(void **state)
{
    (void)state;
    assert_int_equal(aerod_edit_distance("", ""), 0);
    assert_int_equal(aerod_edit_distance("abc", ""), 3);     /* three deletions */
    assert_int_equal(aerod_edit_distance("", "abc"), 3);     /* three insertions */
    assert_int_equal(aerod_edit_distance("haack", "haack"), 0);
    /* kitten -> sitten -> sittin -> sitting */
    assert_int_equal(aerod_edit_distance("kitten", "sitting"), 3);
    /* '-' for '_' */
    assert_int_equal(aerod_edit_distance("tangent-ogive", "tangent_ogive"), 1);
    /* "ht" swapped to "th": one edit, not two substitutions */
    assert_int_equal(aerod_edit_distance("sweep_lenght", "sweep_length"), 1);
    /* case counts in the distance itself */
    assert_int_equal(aerod_edit_distance("Tube", "tube"), 1);
    /* optimal string alignment: "ca" -> "ac" -> "abc" would edit the swapped
     * pair again, so it is 3 (delete c, insert b, insert c), not 2 */
    assert_int_equal(aerod_edit_distance("ca", "abc"), 3);
    char longer[AEROD_SUGGEST_MAX + 2];
    memset(longer, 'a', sizeof longer - 1);
    longer[sizeof longer - 1] = '\0';
    assert_true(aerod_edit_distance(longer, "a") == SIZE_MAX);
    longer[AEROD_SUGGEST_MAX] = '\0';   /* 64 bytes: compared */
    assert_int_equal(aerod_edit_distance(longer, "a"), AEROD_SUGGEST_MAX - 1);
}

static void suggestions(void **state)
{
    (void)state;
    assert_string_equal(aerod_suggest("tangent-ogive", SHAPES, COUNT(SHAPES)), "tangent_ogive");
    assert_string_equal(aerod_suggest("Tangent_Ogive", SHAPES, COUNT(SHAPES)), "tangent_ogive");
    assert_string_equal(aerod_suggest("vonkarman", SHAPES, COUNT(SHAPES)), "von_karman");
    /* a prefix of one choice only */
    assert_string_equal(aerod_suggest("tangent", SHAPES, COUNT(SHAPES)), "tangent_ogive");
    assert_string_equal(aerod_suggest("sweep_lenght", FIN_KEYS, COUNT(FIN_KEYS)), "sweep_length");
    assert_string_equal(aerod_suggest("Span", FIN_KEYS, COUNT(FIN_KEYS)), "span");
    /* nothing close */
    assert_null(aerod_suggest("xyz", SHAPES, COUNT(SHAPES)));
    assert_null(aerod_suggest("xyz", FIN_KEYS, COUNT(FIN_KEYS)));
    assert_null(aerod_suggest("ogive", SHAPES, COUNT(SHAPES)));
    assert_null(aerod_suggest("", SHAPES, COUNT(SHAPES)));
    /* "sweep" begins two choices: a tie is no suggestion */
    assert_null(aerod_suggest("sweep", FIN_KEYS, COUNT(FIN_KEYS)));
    /* "fr": one edit from "ft", two from the others */
    assert_string_equal(aerod_suggest("fr", UNITS, COUNT(UNITS)), "ft");
    /* "mn": one edit from "mm" and from "in" (and from "m", but that edit
     * would be all of it): a tie */
    assert_null(aerod_suggest("mn", UNITS, COUNT(UNITS)));
    /* "yd": 2 edits from every unit, over the 1 allowed for 2 bytes */
    assert_null(aerod_suggest("yd", UNITS, COUNT(UNITS)));
}

static void unit_words(void **state)
{
    (void)state;
    assert_string_equal(aerod_unit_suggest("millimetres", UNITS, COUNT(UNITS)), "mm");
    assert_string_equal(aerod_unit_suggest("Millimeter", UNITS, COUNT(UNITS)), "mm");
    assert_string_equal(aerod_unit_suggest("inches", UNITS, COUNT(UNITS)), "in");
    assert_string_equal(aerod_unit_suggest("feet", UNITS, COUNT(UNITS)), "ft");
    assert_string_equal(aerod_unit_suggest("METRES", UNITS, COUNT(UNITS)), "m");
    assert_string_equal(aerod_unit_suggest("MM", UNITS, COUNT(UNITS)), "mm");
    assert_null(aerod_unit_suggest("furlong", UNITS, COUNT(UNITS)));
    assert_null(aerod_unit_suggest("metres!", UNITS, COUNT(UNITS)));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(edit_distance),
        cmocka_unit_test(suggestions),
        cmocka_unit_test(unit_words),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
