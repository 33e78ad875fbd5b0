/* aerod: `aerod analyze FILE`, `aerod check FILE...`, `aerod serve`. */
#define _POSIX_C_SOURCE 200809L /* mkdir */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <libxml/parser.h>

#include "api/analysis.h"
#include "mem/alloc.h"
#include "api/api.h"
#include "cli/check.h"
#include "cli/design_args.h"
#include "cli/read_file.h"
#include "http/serve.h"
#include "import/import.h"
#include "render/render.h"
#include "version.h"

#define MAX_OUTPUT (64u << 20)

static void usage(FILE *f)
{
    fputs("usage: aerod analyze FILE|- [DESIGN OPTIONS] [--format json|csv [--table "
          "mach|alpha|drag]]\n"
          "                                [--include BLOCK,...] [--min-severity "
          "info|warning|error]\n"
          "                                analyse one request or design file, print the reply\n"
          "                                JSON or a CSV table (drag: \"mach,cd\" rows for "
          "RocketPy)\n"
          "       aerod validate FILE|- [DESIGN OPTIONS]  validate it, print the derived geometry\n"
          "       aerod render FILE|- --out DIR [DESIGN OPTIONS]  the pictures of POST\n"
          "                                /v1/render: DIR/side_view.svg, DIR/<plot>.svg\n"
          "       aerod import DESIGN|- [DESIGN OPTIONS]  the request JSON of an OpenRocket .ork\n"
          "                                or RockSim .rkt design (by content, not by name)\n"
          "         DESIGN OPTIONS: --motor FILE.eng|.rse (repeatable; matched to the mounts by\n"
          "         designation), --config NAME (motor configuration, default the design's),\n"
          "         --stage N (the stack from the top stage 0 down to N; default all)\n"
          "       aerod check [OPTIONS] FILE...  stability verdict of vehicle files for CI\n"
          "                                (aerod check --help; exit 0 pass, 1 fail, 2 bad input)\n"
          "       aerod serve [OPTIONS]    run the HTTP daemon (aerod serve --help)\n"
          "       aerod --version          print the version and the build\n"
          "exit status: 0 success, 2 bad input or usage, 1 internal error\n",
          f);
}

/* `aerod analyze`'s output: the JSON reply (its blocks and warnings as
 * view chooses), or a CSV table. */
typedef struct {
    bool csv;
    bool has_table;
    aerod_csv_table table;
    aerod_view view;
} output_args;

/* --format json|csv and --table NAME (as --opt VALUE or --opt=VALUE): 1 when
 * argv[*i] was one (its value consumed), 0 when not, -1 on a bad value. */
static int output_take(output_args *o, int argc, char **argv, int *i)
{
    const char *arg = argv[*i], *eq = strchr(arg, '=');
    size_t nl = eq ? (size_t)(eq - arg) : strlen(arg);
    bool format = nl == 8 && strncmp(arg, "--format", 8) == 0;
    bool table = nl == 7 && strncmp(arg, "--table", 7) == 0;
    bool include = nl == 9 && strncmp(arg, "--include", 9) == 0;
    bool severity = nl == 14 && strncmp(arg, "--min-severity", 14) == 0;
    if (!format && !table && !include && !severity)
        return 0;
    const char *val = eq ? eq + 1 : *i + 1 < argc ? argv[*i + 1] : NULL;
    if (!val) {
        fprintf(stderr, "aerod analyze: %.*s needs a value\n", (int)nl, arg);
        return -1;
    }
    if (!eq)
        ++*i;
    if (include) {
        if (!(o->view.has_blocks = aerod_block_list(val, &o->view.blocks))) {
            fprintf(stderr, "aerod analyze: --include takes a list of: %s (got %s)\n",
                    AEROD_BLOCK_NAMES, val);
            return -1;
        }
        return 1;
    }
    if (severity) {
        if (!(o->view.has_min_severity = aerod_severity_find(val, &o->view.min_severity))) {
            fprintf(stderr, "aerod analyze: --min-severity takes info, warning or error (got %s)\n",
                    val);
            return -1;
        }
        return 1;
    }
    if (format) {
        if (strcmp(val, "csv") != 0 && strcmp(val, "json") != 0) {
            fprintf(stderr, "aerod analyze: --format takes json or csv (got %s)\n", val);
            return -1;
        }
        o->csv = strcmp(val, "csv") == 0;
        return 1;
    }
    if (!aerod_csv_table_find(val, &o->table)) {
        fprintf(stderr, "aerod analyze: --table takes mach, alpha or drag (got %s)\n", val);
        return -1;
    }
    o->has_table = true;
    return 1;
}

/* FILE and the design options after a command (and for analyze, o's
 * options; o is NULL for the others); NULL path on a bad option. */
static const char *file_and_options(int argc, char **argv, design_args *a, output_args *o)
{
    const char *path = NULL;
    design_args_init(a);
    for (int i = 2; i < argc; ++i) {
        int r = o ? output_take(o, argc, argv, &i) : 0;
        if (r < 0)
            return NULL;
        if (r > 0)
            continue;
        r = design_args_take(a, argc, argv, &i, true, argv[1]);
        if (r < 0)
            return NULL;
        if (r == 0 && (path || (argv[i][0] == '-' && argv[i][1] != '\0'))) {
            fprintf(stderr, "aerod %s: unexpected argument %s\n", argv[1], argv[i]);
            return NULL;
        }
        if (r == 0)
            path = argv[i];
    }
    if (o && o->has_table && !o->csv) {
        fprintf(stderr, "aerod analyze: --table chooses a CSV table: give --format csv\n");
        return NULL;
    }
    if (!path)
        fprintf(stderr, "aerod %s: which file? (aerod --help)\n", argv[1]);
    return path;
}

static char *read_input(const char *path, size_t *len)
{
    char why[128];
    char *body = aerod_read_file(path, len, why, sizeof why);
    if (!body)
        fprintf(stderr, "aerod: %s: %s\n", path, why);
    return body;
}

/* Prints the API's reply (freeing it), a JSON document with a newline or a
 * table as it is (it ends with its own), and turns its status into the
 * exit status: 0, 2 for bad input, 1 for an internal error (out of memory
 * said on stderr: the input was not at fault). */
static int print_reply(int status, aerod_outbuf *out, bool table)
{
    if (status == AEROD_STATUS_OUT_OF_MEMORY)
        fputs("aerod: out of memory\n", stderr);
    else if (status >= 500 && (!out->data || out->failed))
        fputs("aerod: the reply could not be produced\n", stderr);
    bool whole = out->data && !out->failed;
    if (whole && table)
        fputs(out->data, stdout);
    else if (whole)
        printf("%s\n", out->data);
    aerod_outbuf_free(out);
    if (fflush(stdout) != 0)
        return 1;
    return status == 200 ? 0 : status < 500 ? 2 : 1;
}

static int run_import(const char *path, const design_args *a)
{
    size_t len;
    char *body = read_input(path, &len);
    if (!body)
        return 2;
    aerod_outbuf out;
    aerod_outbuf_init(&out, MAX_OUTPUT);
    int status = aerod_import(body, len, &a->opt, true, &out);
    aerod_free(body);
    return print_reply(status, &out, false);
}

static int run_route(aerod_route route, const char *path, const design_args *a,
                     const output_args *o)
{
    size_t len;
    char *body = read_input(path, &len);
    if (!body)
        return 2;
    int imported = design_args_import(a, path, &body, &len, NULL, 0);
    if (imported != 0)
        return imported;
    aerod_outbuf out;
    aerod_outbuf_init(&out, MAX_OUTPUT);
    aerod_api_limits limits = aerod_api_default_limits();
    bool csv = o && o->csv;
    int status = csv ? aerod_api_analyze_csv(&limits, o->table, body, len, &out)
                 : o ? aerod_api_analyze(&limits, &o->view, body, len, &out)
                     : aerod_api_handle(route, &limits, body, len, &out);
    aerod_free(body);
    return print_reply(status, &out, csv && status == 200);
}

/* One picture into DIR/NAME.svg: 0, 2 when the file cannot be written (a
 * missing directory is the caller's), 1 when the picture cannot be drawn;
 * the reason on stderr. */
static int write_image(const aerod_analysis *an, aerod_image img, const char *dir)
{
    aerod_outbuf svg;
    aerod_outbuf_init(&svg, MAX_OUTPUT);
    if (!aerod_render_image(an, img, &svg)) {
        fprintf(stderr, "aerod render: the %s image could not be drawn\n", aerod_image_name(img));
        aerod_outbuf_free(&svg);
        return 1;
    }
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.svg", dir, aerod_image_name(img));
    FILE *f = fopen(path, "wb");
    bool ok = f && fwrite(svg.data, 1, svg.len, f) == svg.len;
    if (f && fclose(f) != 0)
        ok = false;
    if (!ok)
        fprintf(stderr, "aerod render: %s: cannot write\n", path);
    aerod_outbuf_free(&svg);
    return ok ? 0 : 2;
}

/* `aerod render FILE --out DIR`: the images of POST /v1/render as files,
 * the error document on stdout for a bad request (exit 2). */
static int run_render(const char *path, const char *dir, const design_args *a)
{
    size_t len;
    char *body = read_input(path, &len);
    if (!body)
        return 2;
    int imported = design_args_import(a, path, &body, &len, NULL, 0);
    if (imported != 0)
        return imported;
    aerod_outbuf out;
    aerod_outbuf_init(&out, MAX_OUTPUT);
    aerod_api_limits limits = aerod_api_default_limits();
    aerod_analysis *an;
    int status = aerod_api_analysis(&limits, body, len, &out, &an);
    aerod_free(body);
    if (status != 200) {
        if (out.data)
            printf("%s\n", out.data);
        aerod_outbuf_free(&out);
        return fflush(stdout) != 0 ? 1 : status < 500 ? 2 : 1;
    }
    aerod_outbuf_free(&out);
    /* The folder is made when missing (its parent must exist): a CI job
     * names a fresh one. */
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "aerod render: %s: %s\n", dir, strerror(errno));
        aerod_analysis_free(an);
        return 2;
    }
    int rc = 0;
    for (int i = 0; i < AEROD_IMAGE_COUNT && rc == 0; ++i)
        if (aerod_image_available(an, (aerod_image)i))
            rc = write_image(an, (aerod_image)i, dir);
    aerod_analysis_free(an);
    return rc;
}

/* `aerod render`: --out DIR taken out, the rest as `aerod analyze` reads it. */
static int render_main(int argc, char **argv)
{
    char **rest = aerod_malloc(sizeof *rest * (size_t)argc);
    if (!rest)
        return 1;
    const char *dir = NULL;
    int n = 0;
    for (int i = 0; i < argc; ++i) {
        if (i >= 2 && strncmp(argv[i], "--out=", 6) == 0)
            dir = argv[i] + 6;
        else if (i >= 2 && strcmp(argv[i], "--out") == 0 && i + 1 < argc)
            dir = argv[++i];
        else
            rest[n++] = argv[i];
    }
    design_args a;
    const char *path = file_and_options(n, rest, &a, NULL);
    int rc = 2;
    if (path && (!dir || !dir[0]))
        fprintf(stderr, "aerod render: where to? --out DIR\n");
    else if (path)
        rc = run_render(path, dir, &a);
    aerod_free(rest);
    return rc;
}

/* An allocation that failed is never the input's fault, whatever the code
 * that met it made of it (mem/alloc.h), and a run that met one may have
 * printed less than it should (a design's stages counted as none, say):
 * its status is 1, whatever it would have been. */
static int not_blamed_on_input(int rc)
{
    if (aerod_alloc_now().failures == 0)
        return rc;
    fputs("aerod: out of memory\n", stderr);
    return 1;
}

static int run_command(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    const char *cmd = argv[1];
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
        usage(stdout);
        return 0;
    }
    if (strcmp(cmd, "--version") == 0) {
        /* The project's version (CMakeLists.txt) and git describe of the build. */
        printf("aerod %s (build %s)\n", AEROD_VERSION, AEROD_BUILD);
        return fflush(stdout) != 0 ? 1 : 0;
    }
    /* cJSON's and libxml2's allocator hooks and libxml2's one-time setup,
     * before any thread may parse. */
    aerod_alloc_init();
    xmlInitParser();
    if (strcmp(cmd, "serve") == 0)
        return aerod_serve_main(argc - 1, argv + 1);
    if (strcmp(cmd, "check") == 0)
        return aerod_check_main(argc - 1, argv + 1);
    if (strcmp(cmd, "render") == 0)
        return render_main(argc, argv);
    bool analyze = strcmp(cmd, "analyze") == 0, validate = strcmp(cmd, "validate") == 0;
    if (analyze || validate || strcmp(cmd, "import") == 0) {
        design_args a;
        output_args o = {.table = AEROD_CSV_MACH};
        const char *path = file_and_options(argc, argv, &a, analyze ? &o : NULL);
        if (!path)
            return 2;
        if (!analyze && !validate)
            return run_import(path, &a);
        return run_route(analyze ? AEROD_ROUTE_ANALYZE : AEROD_ROUTE_VALIDATE, path, &a,
                         analyze ? &o : NULL);
    }
    usage(stderr);
    return 2;
}

int main(int argc, char **argv) { return not_blamed_on_input(run_command(argc, argv)); }
