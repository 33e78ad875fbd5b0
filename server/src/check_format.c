/* The reports of `aerod check`: text, GitHub workflow annotations, JUnit
 * XML. Each reads the JSON documents the API produced (the check document
 * of POST /v1/check, or the error document), so every format says what the
 * JSON says. */
#define _POSIX_C_SOURCE 200809L   /* open_memstream */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

static const cJSON *get(const cJSON *o, const char *k)
{
    return o ? cJSON_GetObjectItemCaseSensitive(o, k) : NULL;
}

static const char *str(const cJSON *o, const char *k, const char *def)
{
    const cJSON *v = get(o, k);
    return (v && cJSON_IsString(v) && v->valuestring) ? v->valuestring : def;
}

static bool num(const cJSON *o, const char *k, double *out)
{
    const cJSON *v = get(o, k);
    if (!v || !cJSON_IsNumber(v))
        return false;
    *out = v->valuedouble;
    return true;
}

static const char *vehicle_name(const check_item *it)
{
    return str(get(it->doc, "vehicle"), "name", "");
}

/* Whether a warning entry is shown: the stability findings always, the
 * methods' notes when they are warnings or errors, or all when verbose. */
static bool shown(const cJSON *wn, const check_options *o)
{
    const char *sev = str(wn, "severity", "info");
    return o->verbose || strcmp(sev, "info") != 0 || check_is_stability_code(str(wn, "code", ""));
}

static const char *upper(check_verdict v)
{
    switch (v) {
    case CHECK_PASS: return "PASS";
    case CHECK_WARN: return "WARN";
    case CHECK_FAIL: return "FAIL";
    case CHECK_ERROR: return "ERROR";
    }
    return "ERROR";
}

/* ---- Text ------------------------------------------------------------- */

static void text_summary(FILE *f, const check_item *it)
{
    const cJSON *s = get(it->doc, "stability");
    const char *units = str(it->doc, "units", "");
    double v, p, m, cg;
    if (num(s, "min_static_margin_calibers", &v) && num(s, "min_static_margin_percent", &p) &&
        num(s, "at_mach", &m) && num(s, "cg", &cg)) {
        const char *method = str(s, "method", "");
        if (strcmp(method, "extended") == 0)
            fprintf(f, "  static margin: min %.3g cal (%.3g %% of the length) at Mach %g, "
                    "extended method, %s at %g %s\n", v, p, m, str(s, "at_cg", ""), cg, units);
        else
            fprintf(f, "  static margin: min %.3g cal (%.3g %% of the length), Barrowman, "
                    "%s at %g %s\n", v, p, str(s, "at_cg", ""), cg, units);
    }
    const cJSON *rec = get(s, "recommendation");
    const cJSON *th = get(s, "thresholds");
    double r, mn, stage;
    if (num(rec, "recommended_margin_calibers", &r) && num(th, "min_margin_calibers", &mn) &&
        num(rec, "stage", &stage))
        fprintf(f, "  recommended margin %g cal (%s, stage %g%s%s), minimum %g cal\n", r,
                str(rec, "governing_profile", ""), stage,
                cJSON_IsTrue(get(rec, "slender")) ? ", slender +1.0" : "",
                cJSON_IsTrue(get(rec, "overridden")) ? ", overridden" : "", mn);
    const cJSON *g = get(s, "gust");
    double a, u, rail, lim, vmin;
    if (num(g, "angle_deg", &a) && num(g, "gust_speed", &u) && num(g, "rail_exit_speed", &rail) &&
        num(g, "limit_deg", &lim) && num(g, "min_rail_exit_speed", &vmin))
        fprintf(f, "  gust at rail exit: %.3g deg (gust %g m/s, rail exit %g m/s), limit %g deg, "
                "rail-exit speed needed %.3g m/s\n", a, u, rail, lim, vmin);
    const cJSON *d = get(s, "damping");
    double z, hz, spd, wl;
    if (num(d, "damping_ratio", &z) && num(d, "natural_frequency_hz", &hz) && num(d, "speed", &spd)) {
        fprintf(f, "  damping: ratio %.3g, natural frequency %.3g Hz at %g m/s", z, hz, spd);
        if (num(d, "wavelength_of_yaw", &wl))
            fprintf(f, wl >= 1000.0 ? ", wavelength of yaw %.0f %s" : ", wavelength of yaw %.4g %s",
                    wl, units);
        fprintf(f, " (single-plane: underestimates the damping)\n");
    }
}

static void text_item(FILE *f, const check_item *it, const check_options *o)
{
    const char *name = vehicle_name(it);
    if (it->verdict != CHECK_ERROR) {
        fprintf(f, "%s: %s%s%s%s\n", it->path, upper(it->verdict), *name ? " (" : "", name,
                *name ? ")" : "");
        text_summary(f, it);
        const cJSON *ws = get(it->doc, "warnings");
        const cJSON *wn;
        cJSON_ArrayForEach(wn, ws) {
            if (!shown(wn, o))
                continue;
            fprintf(f, "  %s %s at %s: %s\n", str(wn, "severity", ""), str(wn, "code", ""),
                    *str(wn, "pointer", "") ? str(wn, "pointer", "") : "/",
                    str(wn, "message", ""));
        }
        return;
    }
    if (!it->text) {
        fprintf(f, "%s: ERROR (cannot read the file: %s)\n", it->path, it->read_error);
        return;
    }
    const cJSON *errs = get(it->doc, "errors");
    fprintf(f, "%s: ERROR (%s)\n", it->path,
            it->status == 400 ? "not a valid request" : "internal error");
    const cJSON *e;
    cJSON_ArrayForEach(e, errs) {
        fprintf(f, "  error %s at %s: %s\n", str(e, "code", ""),
                *str(e, "pointer", "") ? str(e, "pointer", "") : "/", str(e, "message", ""));
    }
    if (!errs)
        fprintf(f, "  error: %s\n", it->read_error);
}

static void counts(const check_item *items, size_t n, size_t c[4])
{
    c[0] = c[1] = c[2] = c[3] = 0;
    for (size_t i = 0; i < n; ++i)
        c[items[i].verdict]++;
}

static void summary_line(FILE *f, const check_item *items, size_t n, const check_options *o,
                         int exit_status)
{
    size_t c[4];
    counts(items, n, c);
    fprintf(f, "aerod check: %zu vehicle%s: %zu pass, %zu warn, %zu fail, %zu bad input%s; "
            "exit status %d\n", n, n == 1 ? "" : "s", c[CHECK_PASS], c[CHECK_WARN], c[CHECK_FAIL],
            c[CHECK_ERROR], o->strict ? " (--strict: warn fails)" : "", exit_status);
}

void check_write_text(FILE *f, const check_item *items, size_t n, const check_options *o,
                      int exit_status)
{
    for (size_t i = 0; i < n; ++i)
        text_item(f, &items[i], o);
    summary_line(f, items, n, o, exit_status);
}

/* ---- GitHub workflow commands ----------------------------------------- */
/* ::error file=F,line=L,title=T::MESSAGE, with the escapes of the runner's
 * command format: % CR LF in the message; also : and , in properties. */

static void gh_escape(FILE *f, const char *s, bool property)
{
    for (; *s; ++s) {
        switch (*s) {
        case '%': fputs("%25", f); break;
        case '\r': fputs("%0D", f); break;
        case '\n': fputs("%0A", f); break;
        case ':': fputs(property ? "%3A" : ":", f); break;
        case ',': fputs(property ? "%2C" : ",", f); break;
        default: fputc(*s, f); break;
        }
    }
}

static void gh_line(FILE *f, const char *level, const check_item *it, size_t line,
                    const char *title, const char *message, const char *pointer)
{
    fprintf(f, "::%s file=", level);
    gh_escape(f, it->path, true);
    if (line)
        fprintf(f, ",line=%zu", line);
    fputs(",title=", f);
    gh_escape(f, title, true);
    fputs("::", f);
    gh_escape(f, message, false);
    if (pointer && *pointer) {
        fputs(" (", f);
        gh_escape(f, pointer, false);
        fputs(")", f);
    }
    fputc('\n', f);
}

/* The line of an error: its pointer's, or the byte offset an invalid_json
 * message names. */
static size_t error_line(const check_item *it, const cJSON *e)
{
    if (!it->text)
        return 0;
    const char *msg = str(e, "message", "");
    const char *at = strcmp(str(e, "code", ""), "invalid_json") == 0 ? strstr(msg, "byte ") : NULL;
    if (at) {
        size_t off = (size_t)strtoull(at + 5, NULL, 10), line = 1;
        for (size_t i = 0; i < off && i < it->len; ++i)
            line += it->text[i] == '\n';
        return line;
    }
    return check_pointer_line(it->text, it->len, str(e, "pointer", ""));
}

void check_write_github(FILE *f, const check_item *items, size_t n, const check_options *o,
                        int exit_status)
{
    for (size_t i = 0; i < n; ++i) {
        const check_item *it = &items[i];
        if (it->verdict == CHECK_ERROR) {
            if (!it->text) {
                gh_line(f, "error", it, 0, "aerod check: unreadable_file", it->read_error, NULL);
                continue;
            }
            const cJSON *e, *errs = get(it->doc, "errors");
            cJSON_ArrayForEach(e, errs) {
                char title[96];
                snprintf(title, sizeof title, "aerod check: %s", str(e, "code", "error"));
                gh_line(f, "error", it, error_line(it, e), title, str(e, "message", ""),
                        str(e, "pointer", ""));
            }
            if (!errs)
                gh_line(f, "error", it, 0, "aerod check: internal_error", it->read_error, NULL);
            continue;
        }
        const cJSON *wn, *ws = get(it->doc, "warnings");
        cJSON_ArrayForEach(wn, ws) {
            const char *sev = str(wn, "severity", "info");
            bool stab = check_is_stability_code(str(wn, "code", ""));
            /* The verdict's reasons always; info and the methods' notes on
             * request (a runner shows only so many annotations). */
            if (!o->verbose && (!stab || strcmp(sev, "info") == 0))
                continue;
            const char *level = strcmp(sev, "error") == 0     ? "error"
                                : strcmp(sev, "warning") != 0 ? "notice"
                                : (o->strict && stab)         ? "error"
                                                              : "warning";
            char title[96];
            snprintf(title, sizeof title, "aerod check: %s", str(wn, "code", ""));
            const char *ptr = str(wn, "pointer", "");
            gh_line(f, level, it, it->text ? check_pointer_line(it->text, it->len, ptr) : 0, title,
                    str(wn, "message", ""), ptr);
        }
        fprintf(f, "%s: %s%s%s%s\n", it->path, upper(it->verdict), *vehicle_name(it) ? " (" : "",
                vehicle_name(it), *vehicle_name(it) ? ")" : "");
    }
    summary_line(f, items, n, o, exit_status);
}

/* ---- JUnit XML ---------------------------------------------------------- */
/* The Apache Ant JUnit format as its XML Schema (windyroad JUnit.xsd) has
 * it: <testsuites> of <testsuite name timestamp hostname tests failures
 * errors time id package> holding <properties>, the <testcase name
 * classname time> elements (each with at most one <failure type message> or
 * <error type message>), <system-out> and <system-err>. */

static void xml_escape(FILE *f, const char *s)
{
    for (; *s; ++s) {
        unsigned char c = (unsigned char)*s;
        switch (c) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&apos;", f); break;
        default:
            /* XML 1.0 allows no other control character than tab, LF, CR. */
            if (c < 0x20 && c != '\t' && c != '\n' && c != '\r')
                fputc('?', f);
            else
                fputc(c, f);
            break;
        }
    }
}

static void xml_attr(FILE *f, const char *name, const char *value)
{
    fprintf(f, " %s=\"", name);
    xml_escape(f, value);
    fputc('"', f);
}

/* The failure or error of one test case, if any. */
static void junit_outcome(FILE *f, const check_item *it, const check_options *o)
{
    if (it->verdict == CHECK_ERROR) {
        const cJSON *first = get(it->doc, "error");
        char why[512];
        snprintf(why, sizeof why, "%s", it->text ? str(first, "message", it->read_error)
                                                 : it->read_error);
        fputs("      <error", f);
        xml_attr(f, "type", !it->text ? "unreadable_file" : str(first, "code", "internal_error"));
        xml_attr(f, "message", why);
        fputs(">", f);
        const cJSON *e, *errs = get(it->doc, "errors");
        cJSON_ArrayForEach(e, errs) {
            fprintf(f, "%s at ", str(e, "code", ""));
            xml_escape(f, *str(e, "pointer", "") ? str(e, "pointer", "") : "/");
            fputs(": ", f);
            xml_escape(f, str(e, "message", ""));
            fputc('\n', f);
        }
        fputs("</error>\n", f);
        return;
    }
    if (!check_item_failed(it, o))
        return;
    const cJSON *reasons = get(get(it->doc, "stability"), "reasons");
    const cJSON *first = cJSON_GetArrayItem(reasons, 0);
    fputs("      <failure", f);
    xml_attr(f, "type", str(first, "code", "FAIL"));
    xml_attr(f, "message", str(first, "message", "the vehicle fails the stability check"));
    fputs(">", f);
    fprintf(f, "verdict %s%s\n", check_verdict_name(it->verdict),
            it->verdict == CHECK_WARN ? " (fails under --strict)" : "");
    const cJSON *r;
    cJSON_ArrayForEach(r, reasons) {
        fprintf(f, "%s %s at ", str(r, "severity", ""), str(r, "code", ""));
        xml_escape(f, str(r, "pointer", ""));
        fputs(": ", f);
        xml_escape(f, str(r, "message", ""));
        fputc('\n', f);
    }
    fputs("</failure>\n", f);
}

void check_write_junit(FILE *f, const check_item *items, size_t n, const check_options *o)
{
    size_t failures = 0, errors = 0;
    double total = 0.0;
    for (size_t i = 0; i < n; ++i) {
        errors += items[i].verdict == CHECK_ERROR;
        failures += items[i].verdict != CHECK_ERROR && check_item_failed(&items[i], o);
        total += items[i].seconds;
    }
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", f);
    /* The schema's <testsuites> takes no attributes. */
    fputs("<testsuites>\n", f);
    fputs("  <testsuite", f);
    xml_attr(f, "name", "aerod check");
    xml_attr(f, "timestamp", o->timestamp ? o->timestamp : "1970-01-01T00:00:00");
    xml_attr(f, "hostname", o->hostname && *o->hostname ? o->hostname : "localhost");
    fprintf(f, " tests=\"%zu\" failures=\"%zu\" errors=\"%zu\" skipped=\"0\" time=\"%.3f\" "
            "id=\"0\" package=\"aerod\">\n", n, failures, errors, total);
    fputs("    <properties>\n", f);
    fprintf(f, "      <property name=\"strict\" value=\"%s\"/>\n", o->strict ? "true" : "false");
    fputs("    </properties>\n", f);
    for (size_t i = 0; i < n; ++i) {
        const check_item *it = &items[i];
        const char *name = vehicle_name(it);
        char tc[1024];
        snprintf(tc, sizeof tc, "%s%s%s%s", it->path, *name ? " (" : "", name, *name ? ")" : "");
        fputs("    <testcase", f);
        xml_attr(f, "name", tc);
        xml_attr(f, "classname", "aerod.check");
        fprintf(f, " time=\"%.3f\">\n", it->seconds);
        junit_outcome(f, it, o);
        fputs("    </testcase>\n", f);
    }
    /* The text report, for the CI server's console view. */
    fputs("    <system-out>", f);
    char *buf = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&buf, &len);
    if (mem) {
        check_write_text(mem, items, n, o, 0);
        fclose(mem);
        if (buf)
            xml_escape(f, buf);
    }
    free(buf);
    fputs("</system-out>\n", f);
    fputs("    <system-err></system-err>\n", f);
    fputs("  </testsuite>\n</testsuites>\n", f);
}
