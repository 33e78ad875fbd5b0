/* `aerod check FILE...`: the stability verdict of vehicle files for CI, as
 * text, JSON, JUnit XML or GitHub workflow annotations. Exit status 0 when
 * every vehicle passes (warn passes unless --strict), 1 when one fails, 2
 * for bad input (a file that cannot be read or is not a valid request, or a
 * bad option). */
#ifndef AEROD_CHECK_H
#define AEROD_CHECK_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include "api/analysis.h"
#include "api/api.h"
#include "cli/design_args.h"

typedef enum { CHECK_PASS, CHECK_WARN, CHECK_FAIL, CHECK_ERROR } check_verdict;

typedef enum { CHECK_TEXT, CHECK_JSON, CHECK_JUNIT, CHECK_GITHUB } check_format;

/* One vehicle file, checked. */
typedef struct {
    const char *path;       /* how the reports name it: the file, and the stages of a design */
    const char *file;       /* the file read */
    int stage;              /* a design's stack down to this stage; -1: all */
    char *owned_file;       /* what of file and path the item owns (NULL: argv's) */
    char *owned_label;
    char *text;             /* the file (a design's imported request), or NULL when unreadable */
    size_t len;
    int status;             /* the API's: 200, 400 (bad input), 500; 0 unreadable */
    char read_error[256];   /* status 0: why */
    char *reply;            /* the check document (200) or the error document */
    size_t reply_len;
    aerod_analysis *a;      /* 200: what the reply was written from */
    aerod_errors *errs;     /* 400, 500: the error document's errors */
    check_verdict verdict;
    double seconds;
} check_item;

typedef struct {
    check_format format;
    design_args design;     /* --motor, --config for design files */
    bool strict;            /* warn fails too */
    bool verbose;           /* text: every note of the methods as well */
    aerod_check_overrides overrides;
    const char *timestamp;  /* JUnit: ISO 8601 without zone */
    const char *hostname;   /* JUnit */
} check_options;

/* Runs the command; argv[0] is "check". */
int aerod_check_main(int argc, char **argv);

/* Whether an item counts as failed under the options (fail, error, or warn
 * when strict). */
bool check_item_failed(const check_item *it, const check_options *o);
/* "pass", "warn", "fail", "error". */
const char *check_verdict_name(check_verdict v);

/* The formats, each writing the whole report of n items to f. */
void check_write_text(FILE *f, const check_item *items, size_t n, const check_options *o,
                      int exit_status);
void check_write_github(FILE *f, const check_item *items, size_t n, const check_options *o,
                        int exit_status);
void check_write_junit(FILE *f, const check_item *items, size_t n, const check_options *o,
                       int exit_status);
void check_write_json(FILE *f, const check_item *items, size_t n, const check_options *o,
                      int exit_status);

/* The 1-based line of text where the member at JSON pointer lies, or of its
 * deepest member that exists (1 for "" or none). Never reads past len. */
size_t check_pointer_line(const char *text, size_t len, const char *pointer);

#endif
