/* The one allocation point (alloc.h). */
#include "mem/alloc.h"

#include <cjson/cJSON.h>
#include <libxml/xmlmemory.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

/* Per thread: the daemon's threads count their own requests, and a test
 * that arms a failure fails its own thread's allocation only. The failure
 * injection is compiled into every build on purpose: it costs one
 * thread-local compare per allocation, nothing next to malloc's own work,
 * and the tests then walk the very code that ships rather than a variant
 * built for them. Only aerod_alloc_fail_nth arms it, and only tests call it. */
static _Thread_local aerod_alloc_stats stats;
static _Thread_local unsigned long fail_at; /* the call (by stats.calls) that fails; 0: none */

/* Counts one call; false when it is the one armed to fail. */
static bool admit(size_t bytes)
{
    stats.calls++;
    stats.bytes += bytes;
    if (fail_at != 0 && stats.calls == fail_at) {
        fail_at = 0;
        return false;
    }
    return true;
}

static void *counted(void *p, bool fresh)
{
    if (!p)
        stats.failures++;
    else if (fresh)
        stats.live++;
    return p;
}

/* libxml2's: counted, and a real failure is answered out_of_memory, but never
 * made to fail by aerod_alloc_fail_nth: Debian 12's libxml2 (2.9.14) leaks
 * and can crash when one of its own allocations fails (its failure paths
 * were made sound upstream in 2.11 and 2.12), and the tests assert that
 * nothing leaks. */
static void *xml_malloc(size_t n)
{
    stats.xml_calls++;
    stats.bytes += n;
    return counted(malloc(n ? n : 1), true);
}

static void *xml_realloc(void *p, size_t n)
{
    stats.xml_calls++;
    stats.bytes += n;
    return counted(realloc(p, n ? n : 1), p == NULL);
}

static char *xml_strdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = xml_malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

/* A size of 0 asks for 1 byte (malloc(0) may return NULL): NULL always
 * means "no memory". */
void *aerod_malloc(size_t n) { return counted(admit(n) ? malloc(n ? n : 1) : NULL, true); }

void *aerod_calloc(size_t count, size_t size)
{
    if (count == 0 || size == 0)
        count = size = 1;
    size_t bytes = count > (size_t)-1 / size ? (size_t)-1 : count * size;
    return counted(admit(bytes) ? calloc(count, size) : NULL, true);
}

void *aerod_realloc(void *p, size_t n)
{
    return counted(admit(n) ? realloc(p, n ? n : 1) : NULL, p == NULL);
}

char *aerod_strdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = aerod_malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

void aerod_free(void *p)
{
    if (p)
        stats.live--;
    free(p);
}

void *aerod_zalloc(void *opaque, unsigned items, unsigned size)
{
    (void)opaque;
    return (size_t)items > (size_t)-1 / (size ? size : 1) ? NULL
                                                          : aerod_malloc((size_t)items * size);
}

void aerod_zfree(void *opaque, void *p)
{
    (void)opaque;
    aerod_free(p);
}

/* One parse's cJSON nodes and strings come from a few large blocks of this
 * thread (aerod_json_arena_begin): a request's hundred-odd nodes then cost
 * one or two allocations instead of a malloc and a free each. The blocks
 * come from aerod_malloc, so they are counted and can be made to fail. */
typedef struct arena_block {
    struct arena_block *next;
    size_t used, cap;
    max_align_t data[];
} arena_block;

static _Thread_local arena_block *arena_head;   /* the newest block */
static _Thread_local size_t arena_next_cap;       /* the size of the next block */
static _Thread_local bool arena_on;

/* A node is 64 bytes and a key or string a few more: about 16 bytes of tree
 * per byte of JSON; later blocks double. */
#define ARENA_BYTES_PER_BYTE 16
#define ARENA_FIRST_MIN 1024
#define ARENA_FIRST_MAX 65536
#define ARENA_ALIGN sizeof(max_align_t)

void aerod_json_arena_begin(size_t text_len)
{
    size_t cap = ARENA_FIRST_MAX;
    if (text_len < (ARENA_FIRST_MAX - ARENA_FIRST_MIN) / ARENA_BYTES_PER_BYTE)
        cap = ARENA_FIRST_MIN + ARENA_BYTES_PER_BYTE * text_len;
    arena_head = NULL;
    arena_next_cap = cap;
    arena_on = true;
}

void aerod_json_arena_end(void)
{
    while (arena_head) {
        arena_block *next = arena_head->next;
        aerod_free(arena_head);
        arena_head = next;
    }
    arena_on = false;
}

static arena_block *arena_grow(size_t need)
{
    size_t cap = arena_next_cap;
    while (cap < need && cap <= (size_t)-1 / 4)
        cap *= 2;
    if (cap < need || cap > (size_t)-1 - sizeof(arena_block))
        return NULL;
    arena_block *b = aerod_malloc(sizeof *b + cap);
    if (!b)
        return NULL;
    b->next = arena_head;
    b->used = 0;
    b->cap = cap;
    arena_head = b;
    arena_next_cap = cap <= (size_t)-1 / 4 ? 2 * cap : cap;
    return b;
}

static void *json_malloc(size_t n)
{
    if (!arena_on)
        return aerod_malloc(n);
    if (n > (size_t)-1 - ARENA_ALIGN)
        return NULL;
    size_t need = (n + ARENA_ALIGN - 1) / ARENA_ALIGN * ARENA_ALIGN;
    arena_block *b = arena_head;
    if ((!b || b->cap - b->used < need) && !(b = arena_grow(need)))
        return NULL;
    void *p = (char *)b->data + b->used;
    b->used += need;
    return p;
}

static bool in_arena(const void *p)
{
    for (const arena_block *b = arena_head; b; b = b->next) {
        const char *lo = (const char *)b->data;
        if ((const char *)p >= lo && (const char *)p < lo + b->cap)
            return true;
    }
    return false;
}

/* The arena's blocks are freed whole, at its end. */
static void json_free(void *p)
{
    if (!arena_on || !in_arena(p))
        aerod_free(p);
}

void aerod_alloc_init(void)
{
    cJSON_Hooks hooks = {.malloc_fn = json_malloc, .free_fn = json_free};
    cJSON_InitHooks(&hooks);
    xmlMemSetup(aerod_free, xml_malloc, xml_realloc, xml_strdup);
}

aerod_alloc_stats aerod_alloc_now(void) { return stats; }

void aerod_alloc_fail_nth(unsigned long n) { fail_at = n ? stats.calls + n : 0; }
