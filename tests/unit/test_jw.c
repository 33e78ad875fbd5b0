/* The JSON writer: structure, escaping, numbers, limits. */
#include "test_util.h"

#include <float.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "json/jw.h"

static void structure_and_escapes(void **state)
{
    (void)state;
    aerod_outbuf b;
    aerod_outbuf_init(&b, 1 << 16);
    jw w;
    jw_init(&w, &b);
    jw_object(&w);
    jw_kstring(&w, "s", "a\"b\\c\n\x01");
    jw_key(&w, "a");
    jw_array(&w);
    jw_number(&w, 1.5);
    jw_number(&w, -0.0);
    jw_number(&w, 0.000452389342);
    jw_int(&w, -3);
    jw_bool(&w, true);
    jw_null(&w);
    jw_array_end(&w);
    jw_key(&w, "o");
    jw_object(&w);
    jw_object_end(&w);
    jw_object_end(&w);
    assert_true(jw_ok(&w));
    assert_string_equal(
        b.data,
        "{\"s\":\"a\\\"b\\\\c\\n\\u0001\",\"a\":[1.5,0,0.000452389,-3,true,null],\"o\":{}}");
    aerod_outbuf_free(&b);
}

static void non_finite_becomes_null_and_fails(void **state)
{
    (void)state;
    aerod_outbuf b;
    aerod_outbuf_init(&b, 1 << 16);
    jw w;
    jw_init(&w, &b);
    jw_array(&w);
    jw_number(&w, (double)NAN);
    jw_number(&w, (double)INFINITY);
    jw_array_end(&w);
    assert_string_equal(b.data, "[null,null]");
    assert_false(jw_ok(&w));
    aerod_outbuf_free(&b);
}

/* The number format of docs/method-notes.md §9, from libc's conversions
 * alone, as the oracle of jw_format_number. In 1e-4 <= |v| < 1e15 the six
 * digits are those of llround(v 10^s) with v 10^s first rounded to a double
 * (the writer's rounding since its first version: a decimal tie as typed,
 * such as 0.001000635, rounds up although the double is a little below it);
 * they differ from the correctly rounded digits (of "%.17e", rounded at the
 * seventh) only within an ulp of such a tie, where the oracle takes the exact
 * digits ("%.70e" holds every digit of a double of that range), moves the
 * point and lets strtod round. Outside the range the format is "%.6g". */
static void oracle_layout(bool neg, const char *d, int x, char *out)
{
    char *o = out;
    if (neg)
        *o++ = '-';
    int keep = 6;   /* the digits without trailing zeros */
    while (keep > 1 && d[keep - 1] == '0')
        keep--;
    if (x >= 5) {
        o += sprintf(o, "%.6s%.*s", d, x - 5, "0000000000");
    } else if (x >= 0) {
        o += sprintf(o, "%.*s", x + 1, d);
        if (keep > x + 1)
            o += sprintf(o, ".%.*s", keep - (x + 1), d + x + 1);
    } else {
        o += sprintf(o, "0.%.*s%.*s", -x - 1, "0000", keep, d);
    }
    *o = '\0';
}

/* Near a tie (s: "%.17e" of a): the digits after the sixth significant one
 * start 49999999 or 50000000, within 1e-8 of a half, far wider than the
 * 2^-33 a double rounding can move it. */
static bool near_tie(const char *s)
{
    return strncmp(s + 7, "49999999", 8) == 0 || strncmp(s + 7, "50000000", 8) == 0;
}

/* The six digits and the exponent of s ("%.17e", not near a tie) rounded
 * at the seventh digit, halves up. */
static void oracle_rounded(const char *s, char *d, int *x)
{
    d[0] = s[0];
    memcpy(d + 1, s + 2, 5);
    *x = atoi(s + 20);
    if (s[7] < '5')
        return;
    int i = 5;
    for (; i >= 0 && d[i] == '9'; --i)
        d[i] = '0';
    if (i >= 0) {
        d[i]++;
    } else {   /* 999999.5 and up: 100000, one decade higher */
        d[0] = '1';
        ++*x;
    }
}

/* The six digits (d) and exponent (x) of the exact value of a rounded as
 * the writer does: llround of the double nearest a 10^(5 - x). */
static void oracle_near_tie(double a, char *d, int *x)
{
    char e[96];
    snprintf(e, sizeof e, "%.70e", a);   /* exact: at most 63 digits here */
    int ex = atoi(strchr(e, 'e') + 1);
    char digits[80];
    size_t n = 0;
    for (const char *c = e; *c != 'e'; ++c)
        if (*c != '.')
            digits[n++] = *c;
    digits[n] = '\0';
    for (int int_digits = 6; int_digits >= 5; --int_digits) {
        char scaled[96];
        snprintf(scaled, sizeof scaled, "%.*s.%s", int_digits, digits, digits + int_digits);
        long long m = llround(strtod(scaled, NULL));
        if (m < 1000000) {
            char six[24];
            snprintf(six, sizeof six, "%06lld", m);
            memcpy(d, six, 6);
            *x = ex + 6 - int_digits;
            return;
        }
    }
    fail_msg("oracle: %.17g rounds past six digits twice", a);
}

static void oracle(double v, char *out)
{
    double a = fabs(v);
    if (v == 0.0) {
        strcpy(out, "0");
        return;
    }
    if (!(a >= 1e-4 && a < 1e15)) {
        snprintf(out, 40, "%.6g", v);
        return;
    }
    char e[32], d[8];
    int x;
    snprintf(e, sizeof e, "%.17e", a);   /* d.ddddd|dddddddddddde+XX */
    if (near_tie(e))
        oracle_near_tie(a, d, &x);
    else
        oracle_rounded(e, d, &x);
    oracle_layout(v < 0, d, x, out);
}

/* Checks one value and its negation (the oracle's digits with a minus);
 * counts the values checked. */
static void check_number(double v, long *checked)
{
    if (!isfinite(v))
        return;
    char want[64], got[JW_NUMBER_MAX + 1];
    want[0] = '-';
    oracle(fabs(v), want + 1);
    for (int sign = 0; sign < 2; ++sign) {
        double x = sign ? -fabs(v) : fabs(v);
        const char *w = want + 1 - (sign && x != 0.0);
        got[jw_format_number(x, got)] = '\0';
        if (strcmp(got, w) != 0)
            fail_msg("%a (%.17g): jw \"%s\", oracle \"%s\"", x, x, got, w);
        ++*checked;
    }
}

/* splitmix64 (Steele, Lea and Flood, OOPSLA 2014): a fixed sequence. */
static uint64_t next_random(uint64_t *state)
{
    uint64_t z = (*state += UINT64_C(0x9e3779b97f4a7c15));
    z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
    return z ^ (z >> 31);
}

static double from_bits(uint64_t u)
{
    double v;
    memcpy(&v, &u, sizeof v);
    return v;
}

/* check(v), then check of the 3 doubles either side of v. */
static void with_neighbours(double v, void (*check)(double, long *), long *checked)
{
    double up = v, down = v;
    check(v, checked);
    for (int j = 0; j < 3; ++j) {
        up = nextafter(up, HUGE_VAL);
        down = nextafter(down, 0);
        check(up, checked);
        check(down, checked);
    }
}

/* The worked examples of docs/method-notes.md §9 and the format's edges. */
static void number_examples(void **state)
{
    (void)state;
    static const struct {
        double v;
        const char *want;
    } cases[] = {
        {1234567, "1234570"},
        {999999.7, "1000000"},
        {2.0 / 3.0, "0.666667"},
        {26.15, "26.15"},
        {-0.0, "0"},
        {1e-4, "0.0001"},
        {9.99999e-5, "9.99999e-05"},
        {9.999995e-5, "0.0001"},
        {1.234e-5, "1.234e-05"},
        {9.80165e-07, "9.80165e-07"},
        {-1.5e-10, "-1.5e-10"},
        {1e-17, "1e-17"},
        {1.23456789e-12, "1.23457e-12"},
        {9.9999996e-17, "1e-16"},
        {1e15, "1e+15"},
        {999999999999999.9, "1000000000000000"},
        {123456789012345, "123457000000000"},
        {0.1234565, "0.123457"},
        {0.001000635, "0.00100064"},
        {0.5, "0.5"},
        {-42, "-42"},
        {100, "100"},
        {1.5e300, "1.5e+300"},
        {DBL_TRUE_MIN, "4.94066e-324"},
    };
    for (size_t i = 0; i < COUNT(cases); ++i) {
        char got[JW_NUMBER_MAX + 1];
        got[jw_format_number(cases[i].v, got)] = '\0';
        if (strcmp(got, cases[i].want) != 0)
            fail_msg("%.17g: jw \"%s\", want \"%s\"", cases[i].v, got, cases[i].want);
    }
}

/* Millions of values against the oracle: random bit patterns over every
 * exponent and over those of the plain range, decimal ties of six digits
 * and their neighbours, powers of ten, subnormals, integers. */
static void numbers_match_the_oracle(void **state)
{
    (void)state;
    uint64_t rng = 20261219;
    long checked = 0;
    for (int i = 0; i < 400000; ++i)   /* any double */
        check_number(from_bits(next_random(&rng)), &checked);
    for (int i = 0; i < 600000; ++i) {   /* the plain range, 2^-14 .. 2^50 */
        uint64_t r = next_random(&rng);
        uint64_t biased = 1023 - 14 + r % 64;
        check_number(from_bits((biased << 52) | (r >> 12)), &checked);
    }
    for (int i = 0; i < 300000; ++i) {   /* the exponent form written by jw, 2^-57 .. 2^-13 */
        uint64_t r = next_random(&rng);
        uint64_t biased = 1023 - 57 + r % 44;
        check_number(from_bits((biased << 52) | (r >> 12)), &checked);
    }
    for (int i = 0; i < 200000; ++i) {   /* ddddd.d5 10^k and the doubles either side */
        uint64_t r = next_random(&rng);
        char s[32];
        snprintf(s, sizeof s, "%06d5e%d", (int)(100000 + r % 900000), (int)((r >> 32) % 35) - 22);
        double v = strtod(s, NULL);
        check_number(v, &checked);
        check_number(nextafter(v, 0), &checked);
        check_number(nextafter(v, HUGE_VAL), &checked);
    }
    for (int k = -330; k <= 308; ++k) {   /* 10^k and 3 doubles either side */
        char s[16];
        snprintf(s, sizeof s, "1e%d", k);
        with_neighbours(strtod(s, NULL), check_number, &checked);
    }
    for (int i = 0; i < 20000; ++i)   /* subnormals */
        check_number(from_bits(next_random(&rng) >> 12), &checked);
    for (long i = 1; i <= 200000; ++i)   /* small integers, then any up to 2^53 */
        check_number((double)i, &checked);
    for (int i = 0; i < 100000; ++i)
        check_number((double)(next_random(&rng) >> 11), &checked);
    check_number(DBL_MAX, &checked);
    check_number(DBL_MIN, &checked);
    assert_true(checked > 3800000);
}

static void limit_is_enforced(void **state)
{
    (void)state;
    aerod_outbuf b;
    aerod_outbuf_init(&b, 64);
    jw w;
    jw_init(&w, &b);
    jw_array(&w);
    for (int i = 0; i < 100; ++i)
        jw_number(&w, 123.456);
    jw_array_end(&w);
    assert_true(b.failed);
    assert_false(jw_ok(&w));
    assert_true(b.len < 64);
    aerod_outbuf_free(&b);
}

/* jw_g against printf itself, for each digit count: random doubles over
 * every exponent and over the messages' range, decimal ties of the count
 * and their neighbours, powers of ten and their neighbours, zeros and the
 * non-finite. */
static void check_g(double v, long *checked)
{
    char got[JW_NUMBER_MAX], want[JW_NUMBER_MAX];
    for (int p = 1; p <= 6; ++p) {
        snprintf(want, sizeof want, "%.*g", p, v);
        jw_g(got, p, v);
        if (strcmp(got, want) != 0)
            fail_msg("%a (%.17g), %d digits: jw_g \"%s\", printf \"%s\"", v, v, p, got, want);
        ++*checked;
    }
}

static void g_matches_printf(void **state)
{
    (void)state;
    uint64_t rng = 20261220;
    long checked = 0;
    for (int i = 0; i < 100000; ++i)
        check_g(from_bits(next_random(&rng)), &checked);
    for (int i = 0; i < 300000; ++i) {   /* 2^-16 .. 2^24, either sign */
        uint64_t r = next_random(&rng);
        uint64_t biased = 1023 - 16 + r % 40;
        check_g(from_bits((r & (UINT64_C(1) << 63)) | (biased << 52) |
                          ((r >> 12) & ((UINT64_C(1) << 52) - 1))),
                &checked);
    }
    for (int i = 0; i < 100000; ++i) {   /* d.dd5 10^k ties of 1 to 6 digits, either side */
        uint64_t r = next_random(&rng);
        char t[32];
        int p = 1 + (int)(r % 6);
        snprintf(t, sizeof t, "%.*f5e%d", p - 1, 1.0 + (double)((r >> 8) % 900000) / 100000.0,
                 (int)((r >> 32) % 12) - 6);
        double v = strtod(t, NULL);
        check_g(v, &checked);
        check_g(nextafter(v, 0), &checked);
        check_g(nextafter(v, HUGE_VAL), &checked);
    }
    for (int k = -6; k <= 8; ++k) {   /* 10^k, 9.99..95 10^k and their neighbours */
        for (int j = 0; j < 2; ++j) {
            char t[32];
            snprintf(t, sizeof t, j ? "9.999995e%d" : "1e%d", k);
            with_neighbours(strtod(t, NULL), check_g, &checked);
        }
    }
    const double edges[] = {0.0,    -0.0,     1e-4,     0.5,       1.0,        99.5,
                            123456, 999999.5, HUGE_VAL, -HUGE_VAL, (double)NAN};
    for (size_t i = 0; i < COUNT(edges); ++i)
        check_g(edges[i], &checked);
    assert_true(checked > 3000000);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(structure_and_escapes),
        cmocka_unit_test(non_finite_becomes_null_and_fails),
        cmocka_unit_test(limit_is_enforced),
        cmocka_unit_test(number_examples),
        cmocka_unit_test(numbers_match_the_oracle),
        cmocka_unit_test(g_matches_printf),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
