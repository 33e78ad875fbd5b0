/* A small streaming JSON writer into an aerod_outbuf: no tree, no re-parsing
 * of numbers, never emits NaN or infinity (they become null and mark the
 * writer as failed, since the core must never produce them). */
#ifndef AEROD_JW_H
#define AEROD_JW_H

#include <stdbool.h>
#include <stddef.h>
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
void jw_key(jw *w, const char *key);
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
/* Key-value shorthands. */
void jw_kstring(jw *w, const char *key, const char *s);
void jw_knumber(jw *w, const char *key, double v);
void jw_kint(jw *w, const char *key, long long v);
void jw_kbool(jw *w, const char *key, bool v);
/* True when everything was written and the document is complete. */
bool jw_ok(const jw *w);

#endif
