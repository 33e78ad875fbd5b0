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
}

void aerod_outbuf_free(aerod_outbuf *b)
{
    aerod_free(b->data);
    aerod_outbuf_init(b, b->limit);
}

void aerod_outbuf_reset(aerod_outbuf *b)
{
    b->len = 0;
    b->failed = false;
    b->no_memory = false;
    if (b->data)
        b->data[0] = '\0';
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
    return true;
}

char *aerod_outbuf_extend(aerod_outbuf *b, size_t n)
{
    if (b->failed)
        return NULL;
    if (n >= b->limit - b->len || b->len >= b->limit) {
        b->failed = true;
        return NULL;
    }
    size_t need = b->len + n + 1;
    if (need > b->cap && !grow(b, need)) {
        b->failed = b->no_memory = true;
        return NULL;
    }
    char *at = b->data + b->len;
    b->len += n;
    b->data[b->len] = '\0';
    return at;
}

void aerod_outbuf_shrink(aerod_outbuf *b, size_t n)
{
    b->len -= n;
    b->data[b->len] = '\0';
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
    return p;
}
