/* `aerod check`: options, reading the files, running POST /v1/check on
 * each through the shared API, the exit status. */
#define _POSIX_C_SOURCE 200809L   /* clock_gettime, gethostname, gmtime_r */

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "aero/case.h"
#include "mem/alloc.h"
#include "aero/stability.h"
#include "cli/check.h"
#include "cli/read_file.h"
#include "import/import.h"

#define MAX_OUTPUT (64u << 20)

static void usage(FILE *f)
{
    fputs("usage: aerod check [OPTIONS] FILE|DIR...   stability verdict of each vehicle: request\n"
          "       JSON or OpenRocket .ork / RockSim .rkt design (by content; - is stdin); a DIR\n"
          "       is walked for *.json, *.ork and *.rkt. A design of several stages is checked\n"
          "       as the full stack and as each upper stack after a separation.\n"
          "  --motor FILE.eng|.rse      motor file for the designs' mounts (repeatable)\n"
          "  --config NAME              the designs' motor configuration (default: each one's)\n"
          "  --format text|json|junit|github  report format (default text)\n"
          "  --strict                  a warn verdict fails the check too\n"
          "  --verbose                 every note of the methods too (text, junit, github)\n"
          "  --nominal                 the margin thresholds on the nominal margin, not the\n"
          "                            worst case (nominal less its band; flight.verdict_margin)\n"
          "  --min-margin CAL          minimum static margin, calibres (default 1.0, the paper's "
          "one calibre)\n"
          "  --recommended-margin CAL  replaces the suggested-margin table's value\n"
          "  --profile calm|windy|jetstream|transonic   flight profile of the table\n"
          "  --stage 1|2               stage column of the table\n"
          "  --peak-mach M             limits the Mach envelope; >= 0.8 is transonic\n"
          "  --peak-altitude METRES    >= 9000 m encounters the jetstream\n"
          "  --weathercock CAL         margin above which weathercocking is reported (default 3)\n"
          "  --slender-calibers L/D    length above which the table adds 1.0 (default 20)\n"
          "  --gust-limit DEG          gust angle limit at rail exit (default 5)\n"
          "  --wind-speed M/S          replaces launch.wind_speed\n"
          "  --rail-exit-speed M/S     replaces launch.rail_exit_speed\n"
          "Each option replaces the file's own value (its flight object, its launch block).\n"
          "exit status: 0 every vehicle passes (warn passes unless --strict), 1 a vehicle\n"
          "fails, 2 bad input (unreadable or invalid file, bad option)\n",
          f);
}

const char *check_verdict_name(check_verdict v)
{
    switch (v) {
    case CHECK_PASS: return "pass";
    case CHECK_WARN: return "warn";
    case CHECK_FAIL: return "fail";
    case CHECK_ERROR: return "error";
    }
    return "error";
}

bool check_item_failed(const check_item *it, const check_options *o)
{
    return it->verdict == CHECK_FAIL || it->verdict == CHECK_ERROR ||
           (o->strict && it->verdict == CHECK_WARN);
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static check_verdict verdict_of(const aerod_analysis *a)
{
    switch (a->stab.verdict) {
    case AERO_VERDICT_PASS: return CHECK_PASS;
    case AERO_VERDICT_WARN: return CHECK_WARN;
    case AERO_VERDICT_FAIL: return CHECK_FAIL;
    }
    return CHECK_ERROR;
}

static void check_one(check_item *it, const check_options *o)
{
    double t0 = now_seconds();
    it->text = aerod_read_file(it->file, &it->len, it->read_error, sizeof it->read_error);
    it->verdict = CHECK_ERROR;
    it->errs = aerod_calloc(1, sizeof *it->errs);
    if (it->text && aerod_import_sniff(it->text, it->len)) {
        design_args d = o->design;
        d.opt.motors = d.motors;
        d.opt.stage = it->stage;
        design_args_import(&d, it->path, &it->text, &it->len, it->read_error,
                           sizeof it->read_error);
    }
    if (it->text && it->errs) {
        aerod_outbuf out;
        aerod_outbuf_init(&out, MAX_OUTPUT);
        aerod_api_limits limits = aerod_api_default_limits();
        it->status = aerod_api_check(&limits, &o->overrides, it->text, it->len, &out, it->errs,
                                     &it->a);
        if (out.data && !out.failed)
            it->reply = aerod_outbuf_take(&out, &it->reply_len);
        aerod_outbuf_free(&out);
        if (it->a)
            it->verdict = verdict_of(it->a);
        else if (!it->reply)
            snprintf(it->read_error, sizeof it->read_error, "internal error: no reply");
    } else if (it->text) {
        snprintf(it->read_error, sizeof it->read_error, "internal error: out of memory");
    }
    it->seconds = now_seconds() - t0;
}

/* A number option: finite, in [lo, hi]. */
static bool number(const char *opt, const char *s, double lo, double hi, double *out)
{
    char *end = NULL;
    errno = 0;
    double v = s ? strtod(s, &end) : (double)NAN;
    if (!s || end == s || *end != '\0' || errno != 0 || !isfinite(v) || v < lo || v > hi) {
        fprintf(stderr, "aerod check: %s needs a number in [%g, %g] (got %s)\n", opt, lo, hi,
                s ? s : "nothing");
        return false;
    }
    *out = v;
    return true;
}

static bool parse_profile(const char *s, int *out)
{
    for (int p = 0; s && p < AERO_PROFILE_COUNT; ++p)
        if (strcmp(s, aero_profile_name((aero_profile)p)) == 0) {
            *out = p;
            return true;
        }
    fprintf(stderr, "aerod check: --profile takes calm, windy, jetstream or transonic (got %s)\n",
            s ? s : "nothing");
    return false;
}

static bool parse_format(const char *s, check_format *out)
{
    static const char *const NAMES[] = {"text", "json", "junit", "github"};
    for (int i = 0; s && i < 4; ++i)
        if (strcmp(s, NAMES[i]) == 0) {
            *out = (check_format)i;
            return true;
        }
    fprintf(stderr, "aerod check: --format takes text, json, junit or github (got %s)\n",
            s ? s : "nothing");
    return false;
}

/* One option with its value; *used is how many argv entries it took. */
static bool option(check_options *o, const char *arg, const char *next, int *used)
{
    aerod_check_overrides *ov = &o->overrides;
    const char *eq = strchr(arg, '=');
    char name[40];
    size_t nl = eq ? (size_t)(eq - arg) : strlen(arg);
    if (nl >= sizeof name) {
        fprintf(stderr, "aerod check: unknown option %s\n", arg);
        return false;
    }
    memcpy(name, arg, nl);
    name[nl] = '\0';
    const char *val = eq ? eq + 1 : next;
    *used = eq ? 1 : 2;
    if (strcmp(name, "--strict") == 0 || strcmp(name, "--verbose") == 0 ||
        strcmp(name, "--nominal") == 0) {
        if (eq) {
            fprintf(stderr, "aerod check: %s takes no value\n", name);
            return false;
        }
        *used = 1;
        if (name[2] == 's')
            o->strict = true;
        else if (name[2] == 'v')
            o->verbose = true;
        else
            ov->nominal = true;
        return true;
    }
    double v = 0.0;
    if (strcmp(name, "--format") == 0)
        return parse_format(val, &o->format);
    if (strcmp(name, "--profile") == 0)
        return (ov->has_profile = parse_profile(val, &ov->profile));
    if (strcmp(name, "--stage") == 0) {
        if (!number(name, val, 1, 2, &v))
            return false;
        if (v != 1.0 && v != 2.0) {
            fprintf(stderr, "aerod check: --stage takes 1 or 2 (got %s)\n", val);
            return false;
        }
        ov->has_stage = true;
        ov->stage = (int)v;
        return true;
    }
    struct {
        const char *name;
        double lo, hi;
        bool *has;
        double *out;
    } nums[] = {
        /* the core's limits (aero/case.h); the positive ones from just above zero */
        {"--min-margin", 0, AERO_LIMIT_MARGIN, &ov->has_min_margin, &ov->min_margin},
        {"--recommended-margin", 0, AERO_LIMIT_MARGIN, &ov->has_recommended_margin,
         &ov->recommended_margin},
        {"--weathercock", 0, AERO_LIMIT_MARGIN, &ov->has_weathercock, &ov->weathercock},
        {"--slender-calibers", 1e-6, AERO_LIMIT_SLENDER_CALIBERS, &ov->has_slender_calibers,
         &ov->slender_calibers},
        {"--gust-limit", 1e-6, AERO_LIMIT_GUST_LIMIT_DEG, &ov->has_gust_limit, &ov->gust_limit_deg},
        {"--peak-mach", 0, AERO_LIMIT_MACH, &ov->has_peak_mach, &ov->peak_mach},
        {"--peak-altitude", AERO_ATMOSPHERE_MIN_ALTITUDE, AERO_LIMIT_PEAK_ALTITUDE,
         &ov->has_peak_altitude, &ov->peak_altitude},
        {"--wind-speed", 0, AERO_LIMIT_WIND_SPEED, &ov->has_wind_speed, &ov->wind_speed},
        {"--rail-exit-speed", 0, AERO_LIMIT_RAIL_EXIT_SPEED, &ov->has_rail_exit_speed,
         &ov->rail_exit_speed},
    };
    for (size_t i = 0; i < sizeof nums / sizeof nums[0]; ++i) {
        if (strcmp(name, nums[i].name) != 0)
            continue;
        if (!number(name, val, nums[i].lo, nums[i].hi, nums[i].out))
            return false;
        *nums[i].has = true;
        return true;
    }
    fprintf(stderr, "aerod check: unknown option %s (aerod check --help)\n", arg);
    return false;
}

static void stamp(char *ts, size_t ts_cap, char *host, size_t host_cap)
{
    /* SOURCE_DATE_EPOCH (reproducible-builds.org) fixes the JUnit timestamp. */
    const char *env = getenv("SOURCE_DATE_EPOCH");
    time_t t = time(NULL);
    if (env && *env) {
        char *end = NULL;
        long long e = strtoll(env, &end, 10);
        if (end && *end == '\0' && e >= 0)
            t = (time_t)e;
    }
    struct tm tm;
    if (gmtime_r(&t, &tm) == NULL || strftime(ts, ts_cap, "%Y-%m-%dT%H:%M:%S", &tm) == 0)
        snprintf(ts, ts_cap, "1970-01-01T00:00:00");
    if (gethostname(host, host_cap) != 0 || host[0] == '\0')
        snprintf(host, host_cap, "localhost");
    host[host_cap - 1] = '\0';
}

/* The files and stacks to check, in order. */
typedef struct {
    check_item *items;
    size_t n, cap;
} item_list;

/* Appends an item; it owns the strings in owned (NULL or malloc'd), which
 * are freed with it, on failure too. */
static bool push(item_list *l, const char *file, const char *label, int stage, char *owned_file,
                 char *owned_label)
{
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 16;
        check_item *g = aerod_realloc(l->items, cap * sizeof *g);
        if (!g) {
            aerod_free(owned_file);
            aerod_free(owned_label);
            return false;
        }
        l->items = g;
        l->cap = cap;
    }
    check_item *it = &l->items[l->n++];
    memset(it, 0, sizeof *it);
    it->file = file;
    it->path = label;
    it->stage = stage;
    it->owned_file = owned_file;
    it->owned_label = owned_label;
    return true;
}

/* A file (its name owned when `owned`), and for a design of several
 * stages each upper stack too. */
static bool add_file(item_list *l, const char *file, char *owned)
{
    int stages = strcmp(file, "-") == 0 ? 0 : design_args_stages(file);
    if (!push(l, file, file, -1, owned, NULL))
        return false;
    for (int k = stages - 2; k >= 0; --k) {
        char label[1024];
        snprintf(label, sizeof label, "%s (stages 0-%d of %d)", file, k, stages);
        char *s = aerod_strdup(label);
        if (!s || !push(l, file, s, k, NULL, s))
            return false;
    }
    return true;
}

static bool wanted(const char *name)
{
    size_t n = strlen(name);
    return name[0] != '.' &&
           ((n > 5 && strcmp(name + n - 5, ".json") == 0) ||
            (n > 4 && (strcmp(name + n - 4, ".ork") == 0 || strcmp(name + n - 4, ".rkt") == 0)));
}

/* A directory's request and design files, sorted, its subdirectories
 * walked (to a depth of 16). */
static bool add_dir(item_list *l, const char *dir, int depth)
{
    struct dirent **names;
    int n = scandir(dir, &names, NULL, alphasort);
    if (n < 0) {
        fprintf(stderr, "aerod check: %s: %s\n", dir, strerror(errno));
        return false;
    }
    bool ok = true;
    for (int i = 0; i < n; ++i) {
        const char *name = names[i]->d_name;
        char path[4096];
        struct stat st;
        if (ok && name[0] != '.' &&
            (size_t)snprintf(path, sizeof path, "%s/%s", dir, name) < sizeof path &&
            stat(path, &st) == 0) {
            if (S_ISDIR(st.st_mode) && depth < 16) {
                ok = add_dir(l, path, depth + 1);
            } else if (S_ISREG(st.st_mode) && wanted(name)) {
                char *copy = aerod_strdup(path);
                ok = copy && add_file(l, copy, copy);
            }
        }
        free(names[i]); /* scandir's, from libc */
    }
    free(names);
    return ok;
}

static bool add_arg(item_list *l, const char *arg)
{
    struct stat st;
    if (strcmp(arg, "-") != 0 && stat(arg, &st) == 0 && S_ISDIR(st.st_mode))
        return add_dir(l, arg, 0);
    return add_file(l, arg, NULL);
}

static void free_list(item_list *l)
{
    for (size_t i = 0; i < l->n; ++i) {
        aerod_free(l->items[i].owned_file);
        aerod_free(l->items[i].owned_label);
    }
    aerod_free(l->items);
}

int aerod_check_main(int argc, char **argv)
{
    check_options o;
    memset(&o, 0, sizeof o);
    o.format = CHECK_TEXT;
    design_args_init(&o.design);
    item_list list = {0};
    const char **files = aerod_calloc((size_t)(argc > 0 ? argc : 1), sizeof *files);
    if (!files)
        return 2;
    size_t n = 0;
    bool only_files = false;
    for (int i = 1; i < argc; ++i) {
        const char *a = argv[i];
        if (!only_files && (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)) {
            usage(stdout);
            aerod_free(files);
            return 0;
        }
        if (!only_files && strcmp(a, "--") == 0) {
            only_files = true;
        } else if (!only_files && strncmp(a, "--", 2) == 0) {
            int taken = design_args_take(&o.design, argc, argv, &i, false, "check");
            if (taken < 0) {
                aerod_free(files);
                return 2;
            }
            if (taken > 0)
                continue;
            int used = 1;
            if (!option(&o, a, i + 1 < argc ? argv[i + 1] : NULL, &used)) {
                aerod_free(files);
                return 2;
            }
            i += used - 1;
        } else {
            files[n++] = a;
        }
    }
    if (n == 0) {
        usage(stderr);
        aerod_free(files);
        return 2;
    }
    char ts[32], host[256];
    stamp(ts, sizeof ts, host, sizeof host);
    o.timestamp = ts;
    o.hostname = host;

    for (size_t i = 0; i < n; ++i)
        if (!add_arg(&list, files[i])) {
            free_list(&list);
            aerod_free(files);
            return 2;
        }
    check_item *items = list.items;
    n = list.n;
    if (n == 0) {
        fprintf(stderr, "aerod check: no request or design files found\n");
        free_list(&list);
        aerod_free(files);
        return 2;
    }
    bool any_error = false, any_fail = false;
    for (size_t i = 0; i < n; ++i) {
        check_one(&items[i], &o);
        any_error |= items[i].verdict == CHECK_ERROR;
        any_fail |= check_item_failed(&items[i], &o);
    }
    int status = any_error ? 2 : any_fail ? 1 : 0;
    switch (o.format) {
    case CHECK_TEXT: check_write_text(stdout, items, n, &o, status); break;
    case CHECK_JSON: check_write_json(stdout, items, n, &o, status); break;
    case CHECK_JUNIT: check_write_junit(stdout, items, n, &o, status); break;
    case CHECK_GITHUB: check_write_github(stdout, items, n, &o, status); break;
    }
    if (fflush(stdout) != 0)
        status = 2;
    for (size_t i = 0; i < n; ++i) {
        aerod_free(items[i].text);
        aerod_free(items[i].reply);
        aerod_analysis_free(items[i].a);
        aerod_free(items[i].errs);
    }
    free_list(&list);
    aerod_free(files);
    return status;
}
