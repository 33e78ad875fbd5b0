/* The list of input errors of one request, each with a JSON pointer. */
#ifndef AEROD_ERRORS_H
#define AEROD_ERRORS_H

#include <stdbool.h>
#include <stddef.h>

#define AEROD_MAX_ERRORS 32
#define AEROD_POINTER_MAX 256

typedef struct {
    const char *code;                 /* stable: "wrong_type", "invalid_vehicle", ... */
    const char *rule;                 /* invalid_vehicle: the core's rule name; else NULL */
    char pointer[AEROD_POINTER_MAX];  /* RFC 6901 */
    char message[384];
    bool has_offset;                  /* invalid_json: the byte of the request at fault, */
    size_t offset;
    size_t line, column;              /* and its line and column, from 1 */
} aerod_error;

typedef struct {
    size_t n;        /* stored */
    size_t total;    /* found (may exceed AEROD_MAX_ERRORS) */
    aerod_error e[AEROD_MAX_ERRORS];
} aerod_errors;

/* Records an error; the message is printf-formatted. Returns false once the
 * list is full, so a caller may stop looking. */
bool aerod_errors_add(aerod_errors *errs, const char *code, const char *rule, const char *pointer,
                      const char *fmt, ...) __attribute__((format(printf, 5, 6)));
/* An invalid_json error "<what> at line L, column C (byte <offset>)" about
 * text[offset] of text[0..len). */
void aerod_errors_add_json(aerod_errors *errs, const char *text, size_t len, size_t offset,
                           const char *what);

#endif
