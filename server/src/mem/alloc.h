/* The one allocation point of the server's code (server/src/): every heap
 * block the API, the JSON edge, the importers and the HTTP layer take comes
 * from here, and so do cJSON's and libxml2's (aerod_alloc_init) and zlib's
 * (aerod_zalloc and aerod_zfree, for the importers' gunzip and the replies'
 * gzip). libzip has no allocator hook
 * and allocates with libc directly. The core (core/) allocates nothing.
 *
 * Each thread counts its allocations, so that a test can make the Nth fail
 * and a caller can tell "out of memory" from bad input: a request that saw
 * a failed allocation is answered out_of_memory (503, exit 1), whatever the
 * code that met the NULL made of it. */
#ifndef AEROD_MEM_ALLOC_H
#define AEROD_MEM_ALLOC_H

#include <stddef.h>

void *aerod_malloc(size_t n);
void *aerod_calloc(size_t count, size_t size);
void *aerod_realloc(void *p, size_t n);
char *aerod_strdup(const char *s);
void aerod_free(void *p);

/* zlib's allocator hooks, for a z_stream's zalloc and zfree: its window
 * and state come from here too. */
void *aerod_zalloc(void *opaque, unsigned items, unsigned size);
void aerod_zfree(void *opaque, void *p);

/* Routes cJSON's and libxml2's allocations through the functions above.
 * Both libraries keep their hooks in process-wide state, so this is called
 * once, before any thread parses (main, and a test's setup); harmless when
 * repeated. */
void aerod_alloc_init(void);

/* Between these, on this thread, cJSON's nodes and strings come from large
 * blocks freed together at the end (cJSON_Delete frees nothing of them):
 * for one parse and walk of a document of text_len bytes, whose tree must
 * not outlive the end. Not nested. */
void aerod_json_arena_begin(size_t text_len);
void aerod_json_arena_end(void);

/* This thread's allocations so far: calls (malloc, calloc, strdup, realloc)
 * but libxml2's, libxml2's, bytes asked for, blocks taken and not yet freed,
 * and calls that failed (returned NULL), whether injected or real. */
typedef struct {
    unsigned long calls;
    unsigned long xml_calls;
    unsigned long long bytes;
    long live;
    unsigned long failures;
} aerod_alloc_stats;

aerod_alloc_stats aerod_alloc_now(void);

/* For tests only: the nth allocation call of this thread from now on fails
 * (1: the next; libxml2's are not among them, alloc.c says why), once; 0
 * disarms. Nothing else arms it. */
void aerod_alloc_fail_nth(unsigned long n);

#endif
