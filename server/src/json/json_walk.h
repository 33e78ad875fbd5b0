/* Strict reading of cJSON trees: exact-case keys, no unknown or duplicate
 * keys, exact types, finite numbers; every failure recorded with its
 * JSON pointer. */
#ifndef AEROD_JSON_WALK_H
#define AEROD_JSON_WALK_H

#include <cjson/cJSON.h>
#include <stdbool.h>
#include <stddef.h>
#include "api/errors.h"

#define WALK_MAX_KEYS 16

typedef struct {
    aerod_errors *errs;
    char ptr[AEROD_POINTER_MAX];
    size_t ptr_len;
    bool overflow;   /* the pointer did not fit: errors below it are reported at the prefix */
} walk;

void walk_init(walk *w, aerod_errors *errs);
/* Appends a key or an index to the current pointer; returns the previous
 * length for walk_pop. */
size_t walk_push_key(walk *w, const char *key);
size_t walk_push_index(walk *w, size_t index);
void walk_pop(walk *w, size_t saved);

/* Records an error at the current pointer. */
void walk_error(walk *w, const char *code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Checks obj is an object whose keys are all in allowed[0..n) and appear
 * once (an unknown key's error names the allowed key close to it, if any); found[i] receives the member for allowed[i] (or NULL). Returns false
 * (with an error) when obj is not an object. */
bool walk_object(walk *w, const cJSON *obj, const char *const *allowed, size_t n,
                 const cJSON **found);

/* The member found[i] under key allowed[i]: required-ness and type (a
 * finite number, an integer); walk_number also a range, for the inputs the
 * reader itself needs in range (a sweep's from, to and step). The case's
 * limits are the core's (aero_case_prepare). Each returns true when *out
 * was set. */
bool walk_number(walk *w, const cJSON *item, const char *key, bool required, double lo, double hi,
                 double *out);
bool walk_real(walk *w, const cJSON *item, const char *key, bool required, double *out);
bool walk_int(walk *w, const cJSON *item, const char *key, bool required, long *out);
bool walk_bool(walk *w, const cJSON *item, const char *key, bool required, bool *out);
/* A string that must be one of choices[0..n); *out is its index. Not one
 * of them, the error names the choice aerod_suggest finds close to it
 * ("did you mean"); walk_enum_hint with another way of finding it. */
typedef const char *(*walk_suggest)(const char *given, const char *const *choices, size_t n);
bool walk_enum(walk *w, const cJSON *item, const char *key, bool required,
               const char *const *choices, size_t n, size_t *out);
bool walk_enum_hint(walk *w, const cJSON *item, const char *key, bool required,
                    const char *const *choices, size_t n, size_t *out, walk_suggest suggest);
bool walk_string(walk *w, const cJSON *item, const char *key, bool required, size_t max_len,
                 const char **out);
/* Reports a missing required member; _because with its own message. */
void walk_missing(walk *w, const char *key);
void walk_missing_because(walk *w, const char *key, const char *message);
/* The JSON type name of an item, for messages. */
const char *walk_type_name(const cJSON *item);

#endif
