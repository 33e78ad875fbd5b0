#include "json/outbuf.h"
#include "mem/alloc.h"

#include <stdlib.h>
#include <string.h>

void aerod_outbuf_init(aerod_outbuf *b, size_t limit)
{
    b->data = NULL;
    b->len = 0;
    b->cap = 0;
    b->limit = limit;
    b->failed = false;
    b->no_memory = false;
    b->room = 0;
}

void aerod_outbuf_free(aerod_outbuf *b)
{
    aerod_free(b->data);
    aerod_outbuf_init(b, b->limit);
}

/* What an extend may take without the checks: below the capacity, which
 * keeps a byte for the NUL, and below the limit. */
static void set_room(aerod_outbuf *b)
{
    size_t end = b->cap < b->limit ? b->cap : b->limit;
    b->room = b->failed || end <= b->len ? 0 : end - b->len;
}

void aerod_outbuf_reset(aerod_outbuf *b)
{
    b->len = 0;
    b->failed = false;
    b->no_memory = false;
    if (b->data)
        b->data[0] = '\0';
    set_room(b);
}

void aerod_outbuf_fail(aerod_outbuf *b, bool no_memory)
{
    b->failed = true;
    b->no_memory = b->no_memory || no_memory;
    b->room = 0;
}

/* Capacity for need bytes, doubling from 4096 (at most the limit). */
static bool grow(aerod_outbuf *b, size_t need)
{
    size_t cap = b->cap ? b->cap : 4096;
    while (cap < need)
        cap *= 2;
    if (cap > b->limit)
        cap = b->limit;
    char *p = aerod_realloc(b->data, cap);
    if (!p)
        return false;
    b->data = p;
    b->cap = cap;
    set_room(b);
    return true;
}

char *aerod_outbuf_extend_slow(aerod_outbuf *b, size_t n)
{
    if (b->failed)
        return NULL;
    if (n >= b->limit - b->len || b->len >= b->limit) {
        aerod_outbuf_fail(b, false);
        return NULL;
    }
    size_t need = b->len + n + 1;
    if (need > b->cap && !grow(b, need)) {
        aerod_outbuf_fail(b, true);
        return NULL;
    }
    char *at = b->data + b->len;
    b->len += n;
    b->data[b->len] = '\0';
    set_room(b);
    return at;
}

bool aerod_outbuf_append(aerod_outbuf *b, const char *s, size_t n)
{
    char *at = aerod_outbuf_extend(b, n);
    if (!at)
        return false;
    memcpy(at, s, n);
    return true;
}

void aerod_outbuf_reserve(aerod_outbuf *b, size_t bytes)
{
    if (bytes > b->limit)
        bytes = b->limit;
    if (bytes > b->cap && !b->failed)
        grow(b, bytes);   /* on failure the next append tries again */
}

char *aerod_outbuf_take(aerod_outbuf *b, size_t *len)
{
    char *p = b->data;
    if (len)
        *len = b->len;
    b->data = NULL;
    b->len = 0;
    b->cap = 0;
    b->room = 0;
    return p;
}
