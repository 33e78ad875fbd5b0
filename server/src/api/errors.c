#include "api/errors.h"

#include "text/messages.h"

#include <stdarg.h>
#include <stdio.h>

bool aerod_errors_add(aerod_errors *errs, const char *code, const char *rule, const char *pointer,
                      const char *fmt, ...)
{
    errs->total++;
    if (errs->n >= AEROD_MAX_ERRORS)
        return false;
    aerod_error *e = &errs->e[errs->n++];
    e->code = code;
    e->rule = rule;
    e->has_offset = false;
    e->offset = 0;
    e->line = e->column = 0;
    snprintf(e->pointer, sizeof e->pointer, "%s", pointer);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->message, sizeof e->message, fmt, ap);
    va_end(ap);
    return errs->n < AEROD_MAX_ERRORS;
}

/* The line and column of text[offset], from 1: lines end at '\n', and the
 * column counts characters (UTF-8 continuation bytes are not counted). */
static void line_column(const char *text, size_t len, size_t offset, size_t *line, size_t *column)
{
    *line = 1;
    *column = 1;
    for (size_t i = 0; i < offset && i < len; ++i) {
        unsigned char c = (unsigned char)text[i];
        if (c == '\n') {
            ++*line;
            *column = 1;
        } else if ((c & 0xc0) != 0x80) {
            ++*column;
        }
    }
}

void aerod_errors_add_json(aerod_errors *errs, const char *text, size_t len, size_t offset,
                           const char *what)
{
    size_t before = errs->n, line, column;
    line_column(text, len, offset, &line, &column);
    aerod_errors_add(errs, "invalid_json", NULL, "", AEROD_MSG_JSON_AT, what, line, column, offset);
    if (errs->n > before) {
        aerod_error *e = &errs->e[before];
        e->has_offset = true;
        e->offset = offset;
        e->line = line;
        e->column = column;
    }
}
