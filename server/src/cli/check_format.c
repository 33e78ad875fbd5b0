/* The reports of `aerod check`: text, GitHub workflow annotations, JUnit
 * XML, formatted from the analysis each vehicle got (or the errors of its
 * request): the same results and sentences the JSON reply holds. */
#define _POSIX_C_SOURCE 200809L   /* open_memstream */

#include <stdio.h>

#include <cjson/cJSON.h>
#include <stdlib.h>
#include <string.h>

#include "cli/check.h"
#include "json/jw.h"
#include "text/diag_text.h"

static const char *vehicle_name(const check_item *it) { return it->a ? it->a->name : ""; }

/* Whether a diagnostic is shown: the verdict's reasons always, the methods'
 * notes when they are warnings or errors, or all when verbose. */
static bool shown(const aero_diag *d, const check_options *o)
{
    return o->verbose || d->severity != AERO_INFO || d->verdict;
}

/* A diagnostic's sentence and pointer, as the reply words them. */
static void words(const check_item *it, const aero_diag *d, char *msg, size_t msg_cap, char *ptr,
                  size_t ptr_cap)
{
    aerod_text_ctx ctx = aerod_text_ctx_of(it->a);
    aerod_diag_message(d, &ctx, msg, msg_cap);
    aerod_diag_pointer(d, ptr, ptr_cap);
}

static const aero_diags *diags_of(const check_item *it) { return &it->a->diags; }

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

/* "worst case 0.829 cal by Barrowman (nominal 1.34, band 0.514 cal: subsonic
 * validation error); the verdict read the worst case". */
static void text_worst_case(FILE *f, const check_item *it)
{
    const aerod_analysis *a = it->a;
    const aero_uncertainty_summary *u = &a->unc_summary;
    const aero_unc_point *p = &a->unc[u->worst_point];
    char where[32] = "by Barrowman";
    if (p->method == AERO_METHOD_EXTENDED)
        snprintf(where, sizeof where, "at Mach %g", p->mach);
    const char *regime = p->mach <= 0.8 ? "subsonic" : p->mach < 1.2 ? "transonic" : "supersonic";
    fprintf(f, "  worst case: %.3g cal %s (nominal %.3g there, band %.3g cal: ", u->worst_min,
            where, p->margin, u->band_at_worst);
    if (p->method_source == AERO_UNC_SOURCE_VALIDATION)
        fprintf(f, "%s validation error %.3g", regime, p->method_band);
    else if (p->method_source == AERO_UNC_SOURCE_PAPER)
        fprintf(f, "paper section 8 %.3g", p->method_band);
    else
        fprintf(f, "no method band");
    if (p->input_band > 0.0)
        fprintf(f, ", tolerances %.3g", p->input_band);
    fprintf(f, "); the verdict read the %s margin\n",
            a->p.c.limits.nominal_margin ? "nominal" : "worst-case");
}

static void text_summary(FILE *f, const check_item *it)
{
    const aero_stability_result *s = &it->a->stab;
    const char *units = it->a->unit->name;
    if (s->has_margin) {
        const aero_cg_stability *c = &s->cg[s->min_cg];
        char src[32];
        aerod_cg_source(c, src, sizeof src);
        if (s->min_method == AERO_METHOD_EXTENDED)
            fprintf(f,
                    "  static margin: min %.3g cal (%.3g %% of the length) at Mach %g, "
                    "extended method, %s at %g %s\n",
                    s->min.calibers, s->min.percent_length, s->min_mach, src,
                    aerod_len(it->a, c->x), units);
        else
            fprintf(f,
                    "  static margin: min %.3g cal (%.3g %% of the length), Barrowman, "
                    "%s at %g %s\n",
                    s->min.calibers, s->min.percent_length, src, aerod_len(it->a, c->x), units);
    }
    if (it->a->has_unc)
        text_worst_case(f, it);
    const aero_stab_recommendation *rec = &s->rec;
    fprintf(f, "  recommended margin %g cal (%s, stage %d%s%s), minimum %g cal\n", rec->recommended,
            aero_profile_name(rec->governing), rec->stage, rec->slender ? ", slender +1.0" : "",
            rec->overridden ? ", overridden" : "", s->limits.min_margin);
    const aero_stab_gust *g = &s->gust;
    if (g->has_angle)
        fprintf(f,
                "  gust at rail exit: %.3g deg (gust %g m/s, rail exit %g m/s), limit %g deg, "
                "rail-exit speed needed %.3g m/s\n",
                g->angle_deg, g->gust_speed, g->rail_exit_speed, s->limits.gust_limit_deg,
                g->min_rail_exit_speed);
    const aero_damping *d = &s->damping;
    if (d->valid && d->oscillates) {
        fprintf(f, "  damping: ratio %.3g, natural frequency %.3g Hz at %g m/s", d->damping_ratio,
                d->natural_frequency_hz, d->speed);
        if (d->has_wavelength) {
            double wl = aerod_len(it->a, d->wavelength);
            fprintf(f, wl >= 1000.0 ? ", wavelength of yaw %.0f %s" : ", wavelength of yaw %.4g %s",
                    wl, units);
        }
        fprintf(f, " (single-plane: underestimates the damping)\n");
    }
}

/* The import's warnings of a design file (its request's import.warnings):
 * fn once for each, with its code, component and message. */
static void import_warnings(FILE *f, const check_item *it,
                            void (*fn)(FILE *, const check_item *, const char *, const char *,
                                       const char *))
{
    if (!it->text || !strstr(it->text, "\"import\""))
        return;
    cJSON *doc = cJSON_ParseWithLength(it->text, it->len);
    const cJSON *w;
    cJSON_ArrayForEach(w, cJSON_GetObjectItem(cJSON_GetObjectItem(doc, "import"), "warnings"))
    {
        const char *code = cJSON_GetStringValue(cJSON_GetObjectItem(w, "code"));
        const char *comp = cJSON_GetStringValue(cJSON_GetObjectItem(w, "component"));
        const char *msg = cJSON_GetStringValue(cJSON_GetObjectItem(w, "message"));
        if (code && comp && msg)
            fn(f, it, code, comp, msg);
    }
    cJSON_Delete(doc);
}

static void text_import_warning(FILE *f, const check_item *it, const char *code,
                                const char *component, const char *message)
{
    (void)it;
    fprintf(f, "  import %s%s%s: %s\n", code, *component ? " at " : "", component, message);
}

static void text_errors(FILE *f, const check_item *it)
{
    fprintf(f, "%s: ERROR (%s)\n", it->path,
            it->status == 400 ? "not a valid request" : "internal error");
    for (size_t i = 0; it->errs && i < it->errs->n; ++i) {
        const aerod_error *e = &it->errs->e[i];
        fprintf(f, "  error %s at %s: %s\n", e->code, *e->pointer ? e->pointer : "/", e->message);
    }
    if (!it->errs || it->errs->n == 0)
        fprintf(f, "  error: %s\n", it->read_error);
}

static void text_item(FILE *f, const check_item *it, const check_options *o)
{
    const char *name = vehicle_name(it);
    if (it->verdict != CHECK_ERROR) {
        fprintf(f, "%s: %s%s%s%s\n", it->path, upper(it->verdict), *name ? " (" : "", name,
                *name ? ")" : "");
        text_summary(f, it);
        import_warnings(f, it, text_import_warning);
        const aero_diags *ds = diags_of(it);
        for (size_t i = 0; i < ds->n; ++i) {
            const aero_diag *d = &ds->items[i];
            if (!shown(d, o))
                continue;
            char msg[640], ptr[256];
            words(it, d, msg, sizeof msg, ptr, sizeof ptr);
            fprintf(f, "  %s %s at %s: %s\n", aero_severity_name(d->severity),
                    aero_code_name(d->code), *ptr ? ptr : "/", msg);
        }
        return;
    }
    if (!it->text) {
        fprintf(f, "%s: ERROR (cannot read the file: %s)\n", it->path, it->read_error);
        return;
    }
    text_errors(f, it);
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
    fprintf(f,
            "aerod check: %zu vehicle%s: %zu pass, %zu warn, %zu fail, %zu bad input%s; "
            "exit status %d\n",
            n, n == 1 ? "" : "s", c[CHECK_PASS], c[CHECK_WARN], c[CHECK_FAIL], c[CHECK_ERROR],
            o->strict ? " (--strict: warn fails)" : "", exit_status);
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
    gh_escape(f, it->file, true);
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

/* The line of an error: the byte an invalid_json error names, or its
 * pointer's. */
static size_t error_line(const check_item *it, const aerod_error *e)
{
    if (!it->text)
        return 0;
    if (e->has_offset) {
        size_t line = 1;
        for (size_t i = 0; i < e->offset && i < it->len; ++i)
            line += it->text[i] == '\n';
        return line;
    }
    return check_pointer_line(it->text, it->len, e->pointer);
}

static void github_errors(FILE *f, const check_item *it)
{
    if (!it->text) {
        gh_line(f, "error", it, 0, "aerod check: unreadable_file", it->read_error, NULL);
        return;
    }
    for (size_t i = 0; it->errs && i < it->errs->n; ++i) {
        const aerod_error *e = &it->errs->e[i];
        char title[96];
        snprintf(title, sizeof title, "aerod check: %s", e->code);
        gh_line(f, "error", it, error_line(it, e), title, e->message, e->pointer);
    }
    if (!it->errs || it->errs->n == 0)
        gh_line(f, "error", it, 0, "aerod check: internal_error", it->read_error, NULL);
}

static void github_import_warning(FILE *f, const check_item *it, const char *code,
                                  const char *component, const char *message)
{
    char title[96], msg[640];
    snprintf(title, sizeof title, "aerod check: %s", code);
    snprintf(msg, sizeof msg, "%s%s%s", component, *component ? ": " : "", message);
    gh_line(f, "warning", it, 0, title, msg, NULL);
}

static void github_diags(FILE *f, const check_item *it, const check_options *o)
{
    import_warnings(f, it, github_import_warning);
    const aero_diags *ds = diags_of(it);
    for (size_t i = 0; i < ds->n; ++i) {
        const aero_diag *d = &ds->items[i];
        /* The verdict's reasons always; info and the methods' notes on
         * request (a runner shows only so many annotations). */
        if (!o->verbose && (!d->verdict || d->severity == AERO_INFO))
            continue;
        const char *level = d->severity == AERO_ERROR     ? "error"
                            : d->severity != AERO_WARNING ? "notice"
                            : (o->strict && d->verdict)   ? "error"
                                                          : "warning";
        char title[96], msg[640], ptr[256];
        snprintf(title, sizeof title, "aerod check: %s", aero_code_name(d->code));
        words(it, d, msg, sizeof msg, ptr, sizeof ptr);
        gh_line(f, level, it, it->text ? check_pointer_line(it->text, it->len, ptr) : 0, title, msg,
                ptr);
    }
}

void check_write_github(FILE *f, const check_item *items, size_t n, const check_options *o,
                        int exit_status)
{
    for (size_t i = 0; i < n; ++i) {
        const check_item *it = &items[i];
        if (it->verdict == CHECK_ERROR) {
            github_errors(f, it);
            continue;
        }
        github_diags(f, it, o);
        fprintf(f, "%s: %s%s%s%s\n", it->path, upper(it->verdict), *vehicle_name(it) ? " (" : "",
                vehicle_name(it), *vehicle_name(it) ? ")" : "");
        if (it->a->has_unc)
            text_worst_case(f, it);
    }
    summary_line(f, items, n, o, exit_status);
}

/* ---- JUnit XML ---------------------------------------------------------- */
/* The Apache Ant JUnit format as its XML Schema (windyroad JUnit.xsd) has
 * it: <testsuites> of <testsuite name timestamp hostname tests failures
 * errors time id package> holding <properties>, the <testcase name
 * classname time> elements (each with at most one <failure type message> or
 * <error type message>), <system-out> and <system-err>. A test case also
 * carries its own <properties> (before the outcome) and <system-out>
 * (after it), as Jenkins, GitLab and pytest's writer have them, so that a
 * vehicle that passes with warnings shows them in the test report. */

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

/* The error of a test case whose request is not valid or unreadable. */
static void junit_error(FILE *f, const check_item *it)
{
    const aerod_error *first = it->errs && it->errs->n ? &it->errs->e[0] : NULL;
    char why[512];
    snprintf(why, sizeof why, "%s", it->text && first ? first->message : it->read_error);
    fputs("      <error", f);
    xml_attr(f, "type", !it->text ? "unreadable_file" : first ? first->code : "internal_error");
    xml_attr(f, "message", why);
    fputs(">", f);
    for (size_t i = 0; it->errs && i < it->errs->n; ++i) {
        const aerod_error *e = &it->errs->e[i];
        fprintf(f, "%s at ", e->code);
        xml_escape(f, *e->pointer ? e->pointer : "/");
        fputs(": ", f);
        xml_escape(f, e->message);
        fputc('\n', f);
    }
    fputs("</error>\n", f);
}

/* One shown diagnostic of a vehicle as one line: severity, code, pointer,
 * message (the text report's words). */
static void junit_diag_line(FILE *f, const check_item *it, const aero_diag *d)
{
    char msg[640], ptr[256];
    words(it, d, msg, sizeof msg, ptr, sizeof ptr);
    fprintf(f, "%s %s at ", aero_severity_name(d->severity), aero_code_name(d->code));
    xml_escape(f, *ptr ? ptr : "/");
    fputs(": ", f);
    xml_escape(f, msg);
}

/* An import warning of a design as one line of the same form. */
static void junit_import_text(FILE *f, const char *code, const char *component, const char *message)
{
    fprintf(f, "warning %s at ", code);
    xml_escape(f, *component ? component : "/");
    fputs(": ", f);
    xml_escape(f, message);
}

static void junit_import_property(FILE *f, const check_item *it, const char *code,
                                  const char *component, const char *message)
{
    (void)it;
    fputs("        <property name=\"warning\" value=\"", f);
    junit_import_text(f, code, component, message);
    fputs("\"/>\n", f);
}

static void junit_import_line(FILE *f, const check_item *it, const char *code,
                              const char *component, const char *message)
{
    (void)it;
    junit_import_text(f, code, component, message);
    fputc('\n', f);
}

/* The nominal and worst-case margins, the band and which one the verdict
 * read, as properties of the test case. */
static void junit_margin_properties(FILE *f, const aerod_analysis *a)
{
    const aero_uncertainty_summary *u = &a->unc_summary;
    char v[JW_NUMBER_MAX + 1];
    const struct {
        const char *name;
        double x;
    } P[] = {{"static_margin_calibers", a->stab.min.calibers},
             {"worst_case_margin_calibers", u->worst_min},
             {"band_calibers", u->band_at_worst}};
    for (size_t i = 0; i < sizeof P / sizeof P[0]; ++i) {
        v[jw_format_number(P[i].x, v)] = '\0';
        fprintf(f, "        <property name=\"%s\" value=\"%s\"/>\n", P[i].name, v);
    }
    fprintf(f, "        <property name=\"verdict_margin\" value=\"%s\"/>\n",
            a->p.c.limits.nominal_margin ? "nominal" : "worst_case");
}

/* A checked vehicle's verdict and warnings as the test case's <properties>
 * (verdict, then one "warning" property per line) and the same lines in its
 * <system-out>: the design's import warnings, then every diagnostic the text
 * report shows. `props` chooses which of the two is written. */
static void junit_case_warnings(FILE *f, const check_item *it, const check_options *o, bool props)
{
    if (it->verdict == CHECK_ERROR)
        return;
    const aero_diags *ds = diags_of(it);
    if (props) {
        fputs("      <properties>\n", f);
        fprintf(f, "        <property name=\"verdict\" value=\"%s\"/>\n",
                check_verdict_name(it->verdict));
        if (it->a->has_unc)
            junit_margin_properties(f, it->a);
        import_warnings(f, it, junit_import_property);
        for (size_t i = 0; i < ds->n; ++i) {
            if (!shown(&ds->items[i], o))
                continue;
            fputs("        <property name=\"warning\" value=\"", f);
            junit_diag_line(f, it, &ds->items[i]);
            fputs("\"/>\n", f);
        }
        fputs("      </properties>\n", f);
        return;
    }
    fputs("      <system-out>", f);
    import_warnings(f, it, junit_import_line);
    for (size_t i = 0; i < ds->n; ++i) {
        if (!shown(&ds->items[i], o))
            continue;
        junit_diag_line(f, it, &ds->items[i]);
        fputc('\n', f);
    }
    fputs("</system-out>\n", f);
}

/* The failure or error of one test case, if any. */
static void junit_outcome(FILE *f, const check_item *it, const check_options *o)
{
    if (it->verdict == CHECK_ERROR) {
        junit_error(f, it);
        return;
    }
    if (!check_item_failed(it, o))
        return;
    const aero_diags *ds = diags_of(it);
    const aero_diag *first = NULL;
    for (size_t i = 0; i < ds->n && !first; ++i)
        if (ds->items[i].verdict && ds->items[i].severity != AERO_INFO)
            first = &ds->items[i];
    char msg[640], ptr[256];
    if (first)
        words(it, first, msg, sizeof msg, ptr, sizeof ptr);
    fputs("      <failure", f);
    xml_attr(f, "type", first ? aero_code_name(first->code) : "FAIL");
    xml_attr(f, "message", first ? msg : "the vehicle fails the stability check");
    fputs(">", f);
    fprintf(f, "verdict %s%s\n", check_verdict_name(it->verdict),
            it->verdict == CHECK_WARN ? " (fails under --strict)" : "");
    for (size_t i = 0; i < ds->n; ++i) {
        const aero_diag *r = &ds->items[i];
        if (!r->verdict || r->severity == AERO_INFO)
            continue;
        words(it, r, msg, sizeof msg, ptr, sizeof ptr);
        fprintf(f, "%s %s at ", aero_severity_name(r->severity), aero_code_name(r->code));
        xml_escape(f, ptr);
        fputs(": ", f);
        xml_escape(f, msg);
        fputc('\n', f);
    }
    fputs("</failure>\n", f);
}

void check_write_junit(FILE *f, const check_item *items, size_t n, const check_options *o,
                       int exit_status)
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
    fprintf(f,
            " tests=\"%zu\" failures=\"%zu\" errors=\"%zu\" skipped=\"0\" time=\"%.3f\" "
            "id=\"0\" package=\"aerod\">\n",
            n, failures, errors, total);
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
        junit_case_warnings(f, it, o, true);
        junit_outcome(f, it, o);
        junit_case_warnings(f, it, o, false);
        fputs("    </testcase>\n", f);
    }
    /* The text report, for the CI server's console view. */
    fputs("    <system-out>", f);
    char *buf = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&buf, &len);
    if (mem) {
        check_write_text(mem, items, n, o, exit_status);
        fclose(mem);
        if (buf)
            xml_escape(f, buf);
    }
    free(buf); /* open_memstream's, from libc */
    fputs("</system-out>\n", f);
    fputs("    <system-err></system-err>\n", f);
    fputs("  </testsuite>\n</testsuites>\n", f);
}
