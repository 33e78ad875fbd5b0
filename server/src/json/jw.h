/* A small streaming JSON writer into an aerod_outbuf: no tree, no re-parsing
 * of numbers, never emits NaN or infinity (they become null and mark the
 * writer as failed, since the core must never produce them). */
#ifndef AEROD_JW_H
#define AEROD_JW_H

#include <stdbool.h>
#include <stddef.h>
#include <string.h>
#include "json/outbuf.h"

#define JW_MAX_DEPTH 32

typedef struct {
    aerod_outbuf *out;
    int depth;
    bool after_key;
    bool need_comma[JW_MAX_DEPTH];
    bool non_finite;   /* a NaN or infinity was written as null */
} jw;

void jw_init(jw *w, aerod_outbuf *out);
void jw_object(jw *w);
void jw_object_end(jw *w);
void jw_array(jw *w);
void jw_array_end(jw *w);
void jw_string(jw *w, const char *s);
void jw_number(jw *w, double v);
/* The characters jw_number writes for a finite v (6 significant digits, no
 * "-0"), into buf of JW_NUMBER_MAX bytes, not NUL-terminated: the one number
 * format of every reply (the CSV tables use it too). Returns the length. */
#define JW_NUMBER_MAX 40
size_t jw_format_number(double v, char *buf);
/* printf's "%.*g" of v with digits (1 to 6) significant digits,
 * NUL-terminated in buf of JW_NUMBER_MAX bytes, for the messages: the
 * writer's digits where they are certain (plain notation, not near a
 * decimal tie), libc's conversion elsewhere. Returns buf. */
const char *jw_g(char *buf, int digits, double v);
/* A number, or null where the value is intentionally unknown (NaN). */
void jw_number_or_null(jw *w, double v);
void jw_int(jw *w, long long v);
/* prefix, the decimal digits of index, then suffix, NUL-terminated and cut
 * to cap bytes, as snprintf(buf, cap, "%s%zu%s", ...) writes them but
 * without printf's cost (array indices of keys and names). Returns the
 * length written. */
size_t jw_indexed(char *buf, size_t cap, const char *prefix, size_t index, const char *suffix);
void jw_bool(jw *w, bool v);
void jw_null(jw *w);
/* Keys are the writer's own names, the contract's identifiers: written as
 * given, never escaped. They are written inline, so that a literal key's
 * length is known where it is written and its bytes are copied by a few
 * moves rather than measured and copied by calls (a reply has hundreds).
 * jw_key_room writes the comma and the opening quote and returns where the
 * key goes, with room for key_len bytes, the closing quote and colon, and
 * extra bytes after them; NULL once the buffer failed. */
char *jw_key_room(jw *w, size_t key_len, size_t extra);
/* Writes the finite v, or null (marking the writer failed), at at, the
 * start of the JW_NUMBER_MAX bytes last made room for, and gives back the
 * room it did not use. */
void jw_value_at(jw *w, char *at, double v);

/* The key, its quotes and colon; returns where the extra bytes go. */
static inline char *jw_key_then(jw *w, const char *key, size_t extra)
{
    size_t n = strlen(key);
    char *at = jw_key_room(w, n, extra);
    if (!at)
        return NULL;
    memcpy(at, key, n);
    at[n] = '"';
    at[n + 1] = ':';
    return at + n + 2;
}
static inline void jw_key(jw *w, const char *key)
{
    jw_key_then(w, key, 0);
    w->after_key = true;
}
/* Key-value shorthands. */
static inline void jw_kstring(jw *w, const char *key, const char *s)
{
    jw_key(w, key);
    jw_string(w, s);
}
static inline void jw_knumber(jw *w, const char *key, double v)
{
    char *at = jw_key_then(w, key, JW_NUMBER_MAX);
    if (at)
        jw_value_at(w, at, v);
}
static inline void jw_kint(jw *w, const char *key, long long v)
{
    jw_key(w, key);
    jw_int(w, v);
}
static inline void jw_kbool(jw *w, const char *key, bool v)
{
    jw_key(w, key);
    jw_bool(w, v);
}
/* True when everything was written and the document is complete. */
bool jw_ok(const jw *w);

#endif
