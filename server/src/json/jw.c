#include "json/jw.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* Significant digits of every number: the physics is good to a few per cent,
 * the geometry to micrometres on metre-sized vehicles. */
#define JW_DIGITS 6

void jw_init(jw *w, aerod_outbuf *out)
{
    memset(w, 0, sizeof *w);
    w->out = out;
}

static void put(jw *w, const char *s, size_t n) { aerod_outbuf_append(w->out, s, n); }

/* The comma before a value or key (1) or none (0): none after a key or
 * first in its container. */
static size_t comma(jw *w)
{
    if (w->after_key) {
        w->after_key = false;
        return 0;
    }
    size_t c = w->need_comma[w->depth];
    w->need_comma[w->depth] = true;
    return c;
}

static void open(jw *w, char c)
{
    char s[2] = {',', c};
    size_t k = comma(w);
    put(w, s + 1 - k, 1 + k);
    if (w->depth + 1 >= JW_MAX_DEPTH) {
        aerod_outbuf_fail(w->out, false);
        return;
    }
    w->need_comma[++w->depth] = false;
}

static void close(jw *w, char c)
{
    put(w, &c, 1);
    if (w->depth > 0)
        w->depth--;
}

void jw_object(jw *w) { open(w, '{'); }
void jw_object_end(jw *w) { close(w, '}'); }
void jw_array(jw *w) { open(w, '['); }
void jw_array_end(jw *w) { close(w, ']'); }

/* Whether any of s's n bytes must be escaped (a control character, '"' or
 * '\\'): a loop without an exit, which the compiler vectorises, so that a
 * message's hundred bytes cost a few instructions, not a few each. */
static bool needs_escape(const char *s, size_t n)
{
    unsigned bad = 0;
    for (size_t i = 0; i < n; ++i) {
        unsigned char c = (unsigned char)s[i];
        bad |= (unsigned)(c < 0x20) | (unsigned)(c == '"') | (unsigned)(c == '\\');
    }
    return bad != 0;
}

static void escaped(jw *w, const char *s)
{
    static const char hex[] = "0123456789abcdef";
    const char *run = s;
    for (; *s; ++s) {
        unsigned char c = (unsigned char)*s;
        if (c >= 0x20 && c != '"' && c != '\\')
            continue;
        put(w, run, (size_t)(s - run));
        run = s + 1;
        char esc[6] = {'\\', 'u', '0', '0', hex[c >> 4], hex[c & 15]};
        if (c == '"' || c == '\\') {
            esc[1] = (char)c;
            put(w, esc, 2);
        } else if (c == '\n') {
            put(w, "\\n", 2);
        } else {
            put(w, esc, 6);
        }
    }
    put(w, run, (size_t)(s - run));
}

/* The comma and s (n bytes that need no escapes) quoted, in one append. */
static void plain_quoted(jw *w, size_t k, const char *s, size_t n)
{
    char *at = aerod_outbuf_extend(w->out, k + n + 2);
    if (!at)
        return;
    *at = ',';
    at += k;
    *at++ = '"';
    memcpy(at, s, n);
    at[n] = '"';
}

void jw_string(jw *w, const char *s)
{
    size_t k = comma(w), n = strlen(s);
    if (!needs_escape(s, n)) {   /* most strings */
        plain_quoted(w, k, s, n);
        return;
    }
    put(w, &",\""[1 - k], 1 + k);
    escaped(w, s);
    put(w, "\"", 1);
}

char *jw_key_room(jw *w, size_t key_len, size_t extra)
{
    size_t k = comma(w);
    char *at = aerod_outbuf_extend(w->out, k + key_len + 3 + extra);
    if (!at)
        return NULL;
    *at = ',';
    at[k] = '"';
    return at + k + 1;
}

void jw_value_at(jw *w, char *at, double v)
{
    if (!isfinite(v)) {
        w->non_finite = true;
        memcpy(at, "null", 4);
        aerod_outbuf_shrink(w->out, JW_NUMBER_MAX - 4);
        return;
    }
    aerod_outbuf_shrink(w->out, JW_NUMBER_MAX - jw_format_number(v, at));
}

/* Exact powers of ten as doubles: every one up to 10^22 is representable, so
 * scaling by one is a single correctly rounded multiply or divide. */
static const double P10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
/* Decimal exponent thresholds 10^k for k = -17 .. 15: the fixed range, and
 * the small numbers whose scaling to six digits is by one exact power. */
static const double DECADE[] = {1e-17, 1e-16, 1e-15, 1e-14, 1e-13, 1e-12, 1e-11, 1e-10, 1e-9,
                                1e-8,  1e-7,  1e-6,  1e-5,  1e-4,  1e-3,  1e-2,  1e-1,  1e0,
                                1e1,   1e2,   1e3,   1e4,   1e5,   1e6,   1e7,   1e8,   1e9,
                                1e10,  1e11,  1e12,  1e13,  1e14,  1e15};

static uint64_t bits_of(double v)
{
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    return u;
}

/* floor(log10(a)) for 1e-17 <= a < 1e15, from the binary exponent e2 of a:
 * a lies in [2^e2, 2^(e2+1)), so its decimal exponent is floor(e2 log10 2) or
 * one more, and one comparison with a power of ten decides (the estimate
 * 78913 / 2^18 of log10 2 is the one of Adams, "Ryu: fast float-to-string
 * conversion", PLDI 2018). Off by one only for an a within an ulp of a
 * power of ten, where the carry of format_fixed() ends at the same digits. */
static int decimal_exponent(double a)
{
    int e2 = (int)(bits_of(a) >> 52) - 1023;   /* a > 0: no sign bit */
    /* floor(e2 78913 / 2^18) on a non-negative product: e2 + 2^18 adds
     * exactly 78913 to the quotient, and no branch on e2's sign (as
     * unpredictable along a reply as a number's being below one) */
    int64_t biased = ((int64_t)e2 + (1 << 18)) * 78913;
    int e10 = (int)(biased >> 18) - 78913;
    if (a >= DECADE[e10 + 18])
        e10++;
    return e10;
}

/* The nearest integer to x, halves up, for 1 <= x < 2^52, as llround()
 * without its call: x + 0.5 truncated. The sum is exact unless it reaches
 * the next power of two 2^k, where it may round by half an ulp; it then
 * lies in [2^k, 2^k + 0.5] either way, so its integer part is 2^k, exactly
 * the exact sum's. (Below 1 the rounding can reach the next integer, as for
 * 0.49999999999999994; x is never below 1 here.) */
static uint64_t round_half_up(double x) { return (uint64_t)(int64_t)(x + 0.5); }

/* a 10^shift, rounded to a double, then to an integer: the double rounding
 * the format has always had (docs/method-notes.md §9). */
static uint64_t scaled(double a, int shift)
{
    return round_half_up(shift >= 0 ? a * P10[shift] : a / P10[-shift]);
}

/* The digit words below hold characters lowest byte first, as a
 * little-endian machine (x86-64 and arm64, where aerod is built and tested)
 * loads and stores them whole: a big-endian build stops here. */
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "jw.c's number placing assumes a little-endian machine"
#endif

/* The two characters of 0 <= k <= 99, the first in the low byte. */
static uint64_t pair(uint64_t k)
{
    static const char pairs[] = "00010203040506070809101112131415161718192021222324"
                                "25262728293031323334353637383940414243444546474849"
                                "50515253545556575859606162636465666768697071727374"
                                "75767778798081828384858687888990919293949596979899";
    uint16_t two;
    memcpy(&two, pairs + 2 * k, 2);
    return two;
}

/* The JW_DIGITS (6) significant digits of m, 100000 <= m <= 999999, as
 * characters in the low six bytes of a word, the first in the lowest byte.
 * In a register, not in a buffer: the placing below takes them at a
 * varying offset, and a load spanning two earlier stores is not forwarded
 * from them but waits for them to reach the cache. The pairs come from one
 * fixed-point fraction, m / 10^4 with 32 fraction bits, each next pair one
 * multiply by 100 away (the scheme of J. Jeaiii's itoa): 2^32 / 10^4 rounded
 * up errs by 0.2704, so the fraction is high by at most 10^6 0.2704 / 2^32
 * = 6.3e-5, which the two multiplies by 100 grow to 0.63 of a unit of the
 * last pair: under one, so every pair is exact. */
static uint64_t six_digits(uint64_t m)
{
    const uint64_t low32 = (UINT64_C(1) << 32) - 1;
    uint64_t y = m * UINT64_C(429497);   /* ceil(2^32 / 10^4) */
    uint64_t d = pair(y >> 32);
    y = (y & low32) * 100;
    d |= pair(y >> 32) << 16;
    y = (y & low32) * 100;
    return d | pair(y >> 32) << 32;
}

/* How many of six_digits' characters are left without trailing zeros: the
 * place of the last non-zero digit, found without a loop (the first digit
 * is never zero). */
static int significant_digits(uint64_t d)
{
    uint64_t values = d ^ UINT64_C(0x303030303030);   /* each digit's value */
    return (63 - __builtin_clzll(values)) / 8 + 1;
}

/* The eight bytes of w at p, the lowest first: one store. */
static void store8(char *p, uint64_t w) { memcpy(p, &w, sizeof w); }

/* JW_DIGITS significant digits in plain decimal notation for 1e-4 <= |v| <
 * 1e15, without printf or libm: number formatting dominates the cost of a
 * large reply (docs/method-notes.md §9). The digits are those of Loitsch's
 * scheme ("Printing floating-point numbers quickly and accurately with
 * integers", PLDI 2010) cut to a fixed count: the decimal exponent from the
 * binary one, one scaling by an exact power of ten, an integer rounding.
 * Every store has a fixed size (buf has JW_NUMBER_MAX bytes; what lies past
 * the length returned is scratch). Returns the length, or 0 outside that
 * range. */
static size_t format_fixed(double v, char *buf)
{
    double a = fabs(v);
    if (!(a >= 1e-4 && a < 1e15))
        return 0;
    /* m: the JW_DIGITS significant digits as an integer; a = m 10^-shift */
    int shift = JW_DIGITS - 1 - decimal_exponent(a);   /* -9 .. 9 */
    uint64_t m = scaled(a, shift);
    if (m >= 1000000) {   /* rounding carried into a new digit */
        shift--;
        m = scaled(a, shift);
    }
    uint64_t d = six_digits(m);
    char *o = buf + (v < 0);
    buf[0] = '-';
    store8(o, d);
    if (shift <= 0) {   /* an integer: the digits, then up to 10 zeros */
        memset(o + JW_DIGITS, '0', 10);
        return (size_t)(o - buf) + JW_DIGITS + (size_t)-shift;
    }
    int keep = significant_digits(d);   /* no trailing zeros, and no bare point */
    int int_digits = JW_DIGITS - shift; /* <= 0 means "0.00ddd", down to -3 */
    if (int_digits <= 0) {
        memcpy(o, "0.000", 5);
        o += 2 - int_digits;
        store8(o, d);
        return (size_t)(o - buf) + (size_t)keep;
    }
    o[int_digits] = '.';
    store8(o + int_digits + 1, d >> (8 * int_digits));
    return (size_t)(o - buf) + (size_t)(keep > int_digits ? keep + 1 : int_digits);
}

/* The fraction x - floor(x) within this of a half leaves the rounding to
 * libc: x = a 10^s < 10^6 is one correctly rounded product, off by at most
 * 6e-11, so outside it the nearest integer is certain. */
#define JW_G_TIE 1e-7

/* The digits of %.*g (p <= JW_DIGITS) for 1e-17 <= a < 10^p as six digits
 * (p of them significant) and a's decimal exponent, or false where libc
 * decides: near a tie, or when the rounding carries into a new digit. */
static bool g_digits(double a, int p, uint64_t *d, int *exponent)
{
    int e10 = decimal_exponent(a), s = p - 1 - e10;
    if (s < 0)
        return false; /* 10^p or more: the exponent form */
    double x = a * P10[s], frac = x - floor(x);
    if (fabs(frac - 0.5) < JW_G_TIE)
        return false;
    uint64_t m = (uint64_t)(x + 0.5);
    uint64_t top = (uint64_t)P10[p];
    if (m >= top || m < top / 10)
        return false;
    *d = six_digits(m * (uint64_t)P10[JW_DIGITS - p]);
    *exponent = e10;
    return true;
}

/* "%.6g" of 1e-17 <= |v| < 1e-4, the exponent form ("9.80165e-07", a
 * reply's small terms), from the digits of g_digits where they are certain:
 * the scaling to six digits is then one multiply by an exact power of ten.
 * Returns the length, or 0 where libc decides. */
static size_t format_small(double v, char *buf)
{
    uint64_t d;
    int e10;
    if (!g_digits(fabs(v), JW_DIGITS, &d, &e10))
        return 0;
    char *o = buf;
    if (v < 0)
        *o++ = '-';
    int keep = significant_digits(d);
    store8(o, d);
    if (keep > 1) {   /* d.ddddd */
        o[1] = '.';
        store8(o + 2, d >> 8);
        o += keep + 1;
    } else {
        o += 1;
    }
    /* e-05 .. e-17: two digits, as printf writes them */
    uint64_t exp = UINT64_C(0x2d65) | pair((uint64_t)-e10) << 16;
    store8(o, exp);
    return (size_t)(o - buf) + 4;
}

size_t jw_format_number(double v, char *buf)
{
    if (v == 0.0) {
        buf[0] = '0'; /* no "-0" */
        return 1;
    }
    size_t n = format_fixed(v, buf);
    if (n == 0 && fabs(v) >= 1e-17 && fabs(v) < 1e-4)
        n = format_small(v, buf);
    if (n == 0)
        n = (size_t)snprintf(buf, JW_NUMBER_MAX, "%.*g", JW_DIGITS, v);
    return n;
}

const char *jw_g(char *buf, int digits, double v)
{
    double a = fabs(v);
    uint64_t d;
    int e10;
    if (digits < 1 || digits > JW_DIGITS || !(a >= 1e-4 && a < P10[digits]) ||
        !g_digits(a, digits, &d, &e10)) {
        snprintf(buf, JW_NUMBER_MAX, "%.*g", digits, v);
        return buf;
    }
    char *o = buf;
    if (v < 0)
        *o++ = '-';
    int keep = significant_digits(d); /* the digits past p are zeros */
    int int_digits = e10 + 1; /* <= 0 means "0.00ddd", down to -3 */
    if (int_digits <= 0) {
        memcpy(o, "0.000", 5);
        o += 2 - int_digits;
        store8(o, d);
        o += keep;
    } else {
        store8(o, d);
        if (keep > int_digits) {
            o[int_digits] = '.';
            store8(o + int_digits + 1, d >> (8 * int_digits));
            o += keep + 1;
        } else {
            o += int_digits;
        }
    }
    *o = '\0';
    return buf;
}

void jw_number(jw *w, double v)
{
    size_t k = comma(w);
    /* Formatted in place: room for the longest, the rest given back. */
    char *at = aerod_outbuf_extend(w->out, k + JW_NUMBER_MAX);
    if (!at)
        return;
    *at = ',';
    jw_value_at(w, at + k, v);
}

void jw_number_or_null(jw *w, double v)
{
    if (isfinite(v))
        jw_number(w, v);
    else
        jw_null(w);
}

void jw_int(jw *w, long long v)
{
    size_t k = comma(w);
    char buf[24]; /* a comma, a sign and 19 digits */
    char *p = buf + sizeof buf;
    unsigned long long u = v < 0 ? 0ull - (unsigned long long)v : (unsigned long long)v;
    do
        *--p = (char)('0' + u % 10);
    while (u /= 10);
    if (v < 0)
        *--p = '-';
    if (k)
        *--p = ',';
    put(w, p, (size_t)(buf + sizeof buf - p));
}

/* Appends n bytes of s to buf (used of cap, the NUL kept room for). */
static size_t append_cut(char *buf, size_t cap, size_t used, const char *s, size_t n)
{
    size_t room = cap - 1 - used;
    n = n < room ? n : room;
    memcpy(buf + used, s, n);
    return used + n;
}

size_t jw_indexed(char *buf, size_t cap, const char *prefix, size_t index, const char *suffix)
{
    if (cap == 0)
        return 0;
    char digits[24];
    char *p = digits + sizeof digits;
    do
        *--p = (char)('0' + index % 10);
    while (index /= 10);
    size_t n = append_cut(buf, cap, 0, prefix, strlen(prefix));
    n = append_cut(buf, cap, n, p, (size_t)(digits + sizeof digits - p));
    n = append_cut(buf, cap, n, suffix, strlen(suffix));
    buf[n] = '\0';
    return n;
}

void jw_bool(jw *w, bool v)
{
    size_t k = comma(w);
    put(w, (v ? ",true" : ",false") + 1 - k, (v ? 4 : 5) + k);
}

void jw_null(jw *w)
{
    size_t k = comma(w);
    put(w, &",null"[1 - k], 4 + k);
}

bool jw_ok(const jw *w) { return !w->out->failed && !w->non_finite && w->depth == 0; }
