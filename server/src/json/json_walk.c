#include "json/json_walk.h"
#include "json/jw.h"

#include "text/messages.h"
#include "text/suggest.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void walk_init(walk *w, aerod_errors *errs)
{
    w->errs = errs;
    w->ptr[0] = '\0';
    w->ptr_len = 0;
    w->overflow = false;
}

static size_t push(walk *w, const char *seg, bool escape)
{
    size_t saved = w->ptr_len;
    /* Most segments need no escape and fit: one copy (every field of a
     * request passes here, and few pointers are ever read). */
    size_t plain = escape ? strcspn(seg, "~/") : strlen(seg);
    if (seg[plain] == '\0' && saved + plain + 1 < sizeof w->ptr) {
        w->ptr[saved] = '/';
        memcpy(w->ptr + saved + 1, seg, plain + 1);
        w->ptr_len = saved + plain + 1;
        return saved;
    }
    char buf[AEROD_POINTER_MAX];
    size_t n = 0;
    buf[n++] = '/';
    const char *p = seg;
    for (; *p && n + 2 < sizeof buf; ++p) {
        if (escape && (*p == '~' || *p == '/')) {   /* RFC 6901 escapes */
            buf[n++] = '~';
            buf[n++] = *p == '~' ? '0' : '1';
        } else {
            buf[n++] = *p;
        }
    }
    /* A key cut short must not end inside a UTF-8 sequence. */
    if (*p)
        while (n > 1 && ((unsigned char)buf[n - 1] & 0xc0) == 0x80)
            --n;
    if (*p && n > 1 && ((unsigned char)buf[n - 1] & 0xc0) == 0xc0)
        --n;
    if (w->ptr_len + n >= sizeof w->ptr) {
        w->overflow = true;
        return saved;
    }
    memcpy(w->ptr + w->ptr_len, buf, n);
    w->ptr_len += n;
    w->ptr[w->ptr_len] = '\0';
    return saved;
}

size_t walk_push_key(walk *w, const char *key) { return push(w, key, true); }

size_t walk_push_index(walk *w, size_t index)
{
    char buf[24];
    jw_indexed(buf, sizeof buf, "", index, "");
    return push(w, buf, false);
}

void walk_pop(walk *w, size_t saved)
{
    w->ptr_len = saved;
    w->ptr[saved] = '\0';
}

void walk_error(walk *w, const char *code, const char *fmt, ...)
{
    char msg[384];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    aerod_errors_add(w->errs, code, NULL, w->ptr, "%s", msg);
}

const char *walk_type_name(const cJSON *item)
{
    if (!item || cJSON_IsNull(item))
        return "null";
    if (cJSON_IsBool(item))
        return "boolean";
    if (cJSON_IsNumber(item))
        return "number";
    if (cJSON_IsString(item))
        return "string";
    if (cJSON_IsArray(item))
        return "array";
    if (cJSON_IsObject(item))
        return "object";
    return "unknown";
}

bool walk_object(walk *w, const cJSON *obj, const char *const *allowed, size_t n,
                 const cJSON **found)
{
    for (size_t i = 0; i < n; ++i)
        found[i] = NULL;
    if (!cJSON_IsObject(obj)) {
        walk_error(w, "wrong_type", AEROD_MSG_MUST_BE_AN_OBJECT_GOT, walk_type_name(obj));
        return false;
    }
    for (const cJSON *m = obj->child; m; m = m->next) {
        const char *key = m->string;
        size_t i = 0;   /* the first bytes differ for most keys: no call for those */
        while (i < n && (allowed[i][0] != key[0] || strcmp(allowed[i], key) != 0))
            ++i;
        if (i < n && !found[i]) {
            found[i] = m;
            continue;
        }
        size_t saved = walk_push_key(w, key);
        if (i < n) {
            walk_error(w, "duplicate_key", AEROD_MSG_APPEARS_MORE_THAN_ONCE);
        } else {
            const char *hint = aerod_suggest(key, allowed, n);
            if (hint)
                walk_error(w, "unknown_field", AEROD_MSG_UNKNOWN_FIELD AEROD_MSG_DID_YOU_MEAN,
                           hint);
            else
                walk_error(w, "unknown_field", AEROD_MSG_UNKNOWN_FIELD);
        }
        walk_pop(w, saved);
        if (w->errs->n >= AEROD_MAX_ERRORS)
            return true;   /* the list is full; stop scanning hostile objects */
    }
    return true;
}

void walk_missing(walk *w, const char *key) { walk_missing_because(w, key, AEROD_MSG_IS_REQUIRED); }

void walk_missing_because(walk *w, const char *key, const char *message)
{
    size_t saved = walk_push_key(w, key);
    walk_error(w, "missing_field", "%s", message);
    walk_pop(w, saved);
}

/* An absent member is an error only when required. */
static bool walk_present(walk *w, const cJSON *item, const char *key, bool required)
{
    if (!item && required)
        walk_missing(w, key);
    return item != NULL;
}

bool walk_number(walk *w, const cJSON *item, const char *key, bool required, double lo, double hi,
                 double *out)
{
    if (!walk_present(w, item, key, required))
        return false;
    size_t saved = walk_push_key(w, key);
    bool ok = false;
    if (!cJSON_IsNumber(item))
        walk_error(w, "wrong_type", AEROD_MSG_MUST_BE_A_NUMBER_GOT, walk_type_name(item));
    else if (!isfinite(item->valuedouble))
        walk_error(w, "not_finite", AEROD_MSG_MUST_BE_A_FINITE_NUMBER);
    else if (item->valuedouble < lo || item->valuedouble > hi)
        walk_error(w, "out_of_range", AEROD_MSG_MUST_LIE_IN_GOT, lo, hi, item->valuedouble);
    else {
        *out = item->valuedouble;
        ok = true;
    }
    walk_pop(w, saved);
    return ok;
}

bool walk_real(walk *w, const cJSON *item, const char *key, bool required, double *out)
{
    return walk_number(w, item, key, required, -HUGE_VAL, HUGE_VAL, out);
}

bool walk_int(walk *w, const cJSON *item, const char *key, bool required, long *out)
{
    double v;
    if (!walk_real(w, item, key, required, &v))
        return false;
    /* Past a billion no count is meant; the bound keeps the conversion defined. */
    if (v != floor(v) || fabs(v) > 1e9) {
        size_t saved = walk_push_key(w, key);
        walk_error(w, "wrong_type", AEROD_MSG_MUST_BE_AN_INTEGER_GOT, v);
        walk_pop(w, saved);
        return false;
    }
    *out = (long)v;
    return true;
}

bool walk_bool(walk *w, const cJSON *item, const char *key, bool required, bool *out)
{
    if (!walk_present(w, item, key, required))
        return false;
    if (!cJSON_IsBool(item)) {
        size_t saved = walk_push_key(w, key);
        walk_error(w, "wrong_type", AEROD_MSG_MUST_BE_A_BOOLEAN_GOT, walk_type_name(item));
        walk_pop(w, saved);
        return false;
    }
    *out = cJSON_IsTrue(item);
    return true;
}

bool walk_string(walk *w, const cJSON *item, const char *key, bool required, size_t max_len,
                 const char **out)
{
    if (!walk_present(w, item, key, required))
        return false;
    size_t saved = walk_push_key(w, key);
    bool ok = false;
    if (!cJSON_IsString(item))
        walk_error(w, "wrong_type", AEROD_MSG_MUST_BE_A_STRING_GOT, walk_type_name(item));
    else if (strlen(item->valuestring) > max_len)
        walk_error(w, "out_of_range", AEROD_MSG_MUST_BE_AT_MOST_BYTES, max_len);
    else {
        *out = item->valuestring;
        ok = true;
    }
    walk_pop(w, saved);
    return ok;
}

bool walk_enum(walk *w, const cJSON *item, const char *key, bool required,
               const char *const *choices, size_t n, size_t *out)
{
    return walk_enum_hint(w, item, key, required, choices, n, out, aerod_suggest);
}

bool walk_enum_hint(walk *w, const cJSON *item, const char *key, bool required,
                    const char *const *choices, size_t n, size_t *out, walk_suggest suggest)
{
    const char *s;
    if (!walk_string(w, item, key, required, 64, &s))
        return false;
    for (size_t i = 0; i < n; ++i) {
        if (strcmp(s, choices[i]) == 0) {
            *out = i;
            return true;
        }
    }
    char list[256];
    size_t len = 0;
    list[0] = '\0';
    for (size_t i = 0; i < n && len + 1 < sizeof list; ++i)
        len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", i ? ", " : "", choices[i]);
    const char *hint = suggest(s, choices, n);
    size_t saved = walk_push_key(w, key);
    if (hint)
        walk_error(w, "invalid_value", AEROD_MSG_MUST_BE_ONE_OF AEROD_MSG_DID_YOU_MEAN, list, hint);
    else
        walk_error(w, "invalid_value", AEROD_MSG_MUST_BE_ONE_OF, list);
    walk_pop(w, saved);
    return false;
}
