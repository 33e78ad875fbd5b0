#include "json/json_lex.h"

#include <stdbool.h>
#include <string.h>

/* Length of the UTF-8 sequence starting at s (at most n bytes), 0 if invalid
 * (overlong forms, surrogates and code points above U+10FFFF included). */
static size_t utf8_length(const unsigned char *s, size_t n)
{
    unsigned char c = s[0];
    size_t len;
    unsigned min;
    unsigned cp;
    if (c < 0x80)
        return 1;
    if (c >= 0xc2 && c <= 0xdf) {
        len = 2;
        cp = c & 0x1fu;
        min = 0x80;
    } else if (c >= 0xe0 && c <= 0xef) {
        len = 3;
        cp = c & 0x0fu;
        min = 0x800;
    } else if (c >= 0xf0 && c <= 0xf4) {
        len = 4;
        cp = c & 0x07u;
        min = 0x10000;
    } else
        return 0;
    if (len > n)
        return 0;
    for (size_t i = 1; i < len; ++i) {
        if ((s[i] & 0xc0) != 0x80)
            return 0;
        cp = (cp << 6) | (s[i] & 0x3fu);
    }
    if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff))
        return 0;
    return len;
}

static bool is_digit(unsigned char c) { return c >= '0' && c <= '9'; }

static int hex_value(unsigned char c)
{
    return c >= '0' && c <= '9'   ? c - '0'
           : c >= 'a' && c <= 'f' ? c - 'a' + 10
           : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                  : -1;
}

/* The code unit of "\uXXXX" at s (n bytes left), or -1. */
static long unit_at(const unsigned char *s, size_t n)
{
    if (n < 6 || s[0] != '\\' || s[1] != 'u')
        return -1;
    long v = 0;
    for (size_t k = 2; k < 6; ++k) {
        int h = hex_value(s[k]);
        if (h < 0)
            return -1;
        v = v * 16 + h;
    }
    return v;
}

/* An escape at s (s[0] is the backslash): its length, or 0 with *why set.
 * cJSON would turn a bad \u into a NUL and cut the string there, and a
 * string holding U+0000 cannot be a C string: both are refused here. */
static size_t escape_length(const unsigned char *s, size_t n, const char **why)
{
    static const char simple[] = "\"\\/bfnrt";
    if (n >= 2 && s[1] != 'u' && s[1] != '\0' && strchr(simple, s[1]) != NULL)
        return 2;
    long u = unit_at(s, n);
    *why = "invalid escape in a string (\\u needs four hex digits; the others are \\\" \\\\ \\/ "
           "\\b \\f \\n \\r \\t)";
    if (u < 0)
        return 0;
    if (u == 0) {
        *why = "\\u0000 in a string (a name or value may not hold U+0000)";
        return 0;
    }
    if (u >= 0xdc00 && u <= 0xdfff) {
        *why = "unpaired low surrogate \\u escape in a string";
        return 0;
    }
    if (u < 0xd800 || u > 0xdbff)
        return 6;
    long low = unit_at(s + 6, n - 6);
    if (low < 0xdc00 || low > 0xdfff) {
        *why = "high surrogate \\u escape not followed by a low one";
        return 0;
    }
    return 12;
}

/* A number at s in JSON's grammar, -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?,
 * not run on into more number characters: its length, or 0. */
static size_t number_length(const unsigned char *s, size_t n)
{
    size_t i = 0;
    if (i < n && s[i] == '-')
        i++;
    if (i < n && s[i] == '0')
        i++;
    else if (i < n && is_digit(s[i]))
        while (i < n && is_digit(s[i]))
            i++;
    else
        return 0;
    if (i < n && s[i] == '.') {
        if (++i >= n || !is_digit(s[i]))
            return 0;
        while (i < n && is_digit(s[i]))
            i++;
    }
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        i++;
        if (i < n && (s[i] == '+' || s[i] == '-'))
            i++;
        if (i >= n || !is_digit(s[i]))
            return 0;
        while (i < n && is_digit(s[i]))
            i++;
    }
    if (i < n &&
        (is_digit(s[i]) || s[i] == '.' || s[i] == 'e' || s[i] == 'E' || s[i] == '+' || s[i] == '-'))
        return 0;
    return i;
}

/* How many bytes from s (n left) need no check: in a string, printable
 * ASCII but the quote and the backslash; outside, JSON's whitespace. A body
 * is mostly such runs, which a loop this tight takes at a byte a cycle. */
static size_t string_run(const unsigned char *s, size_t n)
{
    size_t i = 0;
    while (i < n && s[i] >= 0x20 && s[i] < 0x80 && s[i] != '"' && s[i] != '\\')
        i++;
    return i;
}

static size_t space_run(const unsigned char *s, size_t n)
{
    size_t i = 0;
    while (i < n && (s[i] == ' ' || s[i] == '\n' || s[i] == '\t' || s[i] == '\r'))
        i++;
    return i;
}

const char *aerod_json_lex_check(const char *text, size_t len, size_t *offset)
{
    const unsigned char *s = (const unsigned char *)text;
    bool in_string = false;
    for (size_t i = 0; i < len;) {
        i += in_string ? string_run(s + i, len - i) : space_run(s + i, len - i);
        if (i == len)
            break;
        unsigned char c = s[i];
        *offset = i;
        if (c == 0)
            return "NUL byte in the body";
        if (in_string) {
            if (c < 0x20)
                return "raw control character in a string";
            if (c == '\\') {
                const char *why = NULL;
                size_t n = escape_length(s + i, len - i, &why);
                if (n == 0)
                    return why;
                i += n;
                continue;
            }
            if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') {
            return "control character outside a string";
        } else if (c == '-' || is_digit(c)) {
            size_t n = number_length(s + i, len - i);
            if (n == 0)
                return "number not in JSON's grammar (no leading zeros or +, digits on both "
                       "sides of the point, an exponent with digits)";
            i += n;
            continue;
        } else if (c == '.' || c == '+') {
            return "number not in JSON's grammar (no leading zeros or +, digits on both "
                   "sides of the point, an exponent with digits)";
        }
        size_t n = utf8_length(s + i, len - i);
        if (n == 0)
            return "invalid UTF-8";
        i += n;
    }
    return NULL;
}
