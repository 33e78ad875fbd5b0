/* A growable output buffer with a hard size limit, for JSON replies. */
#ifndef AEROD_OUTBUF_H
#define AEROD_OUTBUF_H

#include <stdbool.h>
#include <stddef.h>

typedef struct {
    char *data;      /* NUL-terminated while !failed */
    size_t len;
    size_t cap;
    size_t limit;    /* the buffer never grows past this many bytes */
    bool failed;     /* out of memory or over the limit: contents are incomplete */
    bool no_memory;  /* failed for want of memory, not over the limit */
    size_t room;     /* an extend of fewer bytes fits as it is: 0 once failed */
} aerod_outbuf;

void aerod_outbuf_init(aerod_outbuf *b, size_t limit);
void aerod_outbuf_free(aerod_outbuf *b);
void aerod_outbuf_reset(aerod_outbuf *b);
/* Appends n bytes; on failure sets b->failed and returns false. */
bool aerod_outbuf_append(aerod_outbuf *b, const char *s, size_t n);
/* Marks the contents incomplete (for want of memory when no_memory). */
void aerod_outbuf_fail(aerod_outbuf *b, bool no_memory);
char *aerod_outbuf_extend_slow(aerod_outbuf *b, size_t n);
/* Room for n more bytes, counted in b->len at once: where to write them, or
 * NULL with b->failed set (as aerod_outbuf_append would fail). The caller
 * writes all n bytes before the next call. Inline: a reply makes thousands,
 * and nearly all fit in what is allocated, under the limit, which b->room
 * says in one comparison. */
static inline char *aerod_outbuf_extend(aerod_outbuf *b, size_t n)
{
    if (n >= b->room)
        return aerod_outbuf_extend_slow(b, n);
    char *at = b->data + b->len;
    b->len += n;
    b->room -= n;
    b->data[b->len] = '\0';
    return at;
}
/* Gives back the last n bytes of the latest extend (n at most its size). */
static inline void aerod_outbuf_shrink(aerod_outbuf *b, size_t n)
{
    b->len -= n;
    b->room += n;
    b->data[b->len] = '\0';
}
/* Allocates room for a document of about bytes bytes (at most the limit) at
 * once, so that a reply of known size is not copied while it grows; the
 * limit and the contents stay as they were. */
void aerod_outbuf_reserve(aerod_outbuf *b, size_t bytes);
/* Hands the data to the caller (who frees it with aerod_free); leaves b empty. */
char *aerod_outbuf_take(aerod_outbuf *b, size_t *len);

#endif
