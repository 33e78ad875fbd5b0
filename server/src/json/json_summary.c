#include "json/json_summary.h"

#include <math.h>
#include <string.h>

#include "json/json_stability.h"
#include "json/json_uncertainty.h"
#include "text/diag_text.h"

static size_t nearest_mach(const aerod_analysis *a, double mach)
{
    size_t best = 0;
    for (size_t i = 1; i < a->n_mach; ++i)
        if (fabs(a->mach[i].mach - mach) < fabs(a->mach[best].mach - mach))
            best = i;
    return best;
}

/* The verdict's margin: the most conservative over the CGs, the methods and
 * the envelope, with where it comes from. */
static void write_margin(jw *w, const aerod_analysis *a)
{
    const aero_stability_result *s = &a->stab;
    const aero_cg_stability *c = &s->cg[s->min_cg];
    char src[32];
    aerod_cg_source(c, src, sizeof src);
    jw_kstring(w, "verdict", aero_verdict_name(s->verdict));
    jw_key(w, "static_margin");
    jw_object(w);
    jw_knumber(w, "calibers", s->min.calibers);
    jw_knumber(w, "percent", s->min.percent_length);
    jw_kstring(w, "method", aerod_method_name(s->min_method));
    if (s->min_method == AERO_METHOD_EXTENDED)
        jw_knumber(w, "at_mach", s->min_mach);
    jw_kstring(w, "cg", src);
    jw_knumber(w, "cg_position", aerod_len(a, c->x));
    if (a->has_unc) {
        jw_knumber(w, "worst_case_calibers", a->unc_summary.worst_min);
        jw_knumber(w, "band_calibers", a->unc_summary.band_at_worst);
        jw_kstring(w, "verdict_margin", aerod_verdict_margin_name(a));
    }
    jw_object_end(w);
}

static void write_counts(jw *w, const aerod_analysis *a, aero_severity min)
{
    size_t n[3] = {0, 0, 0}, withheld = 0;
    for (size_t i = 0; i < a->diags.n; ++i) {
        aero_severity s = a->diags.items[i].severity;
        n[s]++;
        withheld += s < min;
    }
    jw_key(w, "warnings");
    jw_object(w);
    jw_kint(w, "error", (long long)n[AERO_ERROR]);
    jw_kint(w, "warning", (long long)n[AERO_WARNING]);
    jw_kint(w, "info", (long long)n[AERO_INFO]);
    jw_kint(w, "withheld", (long long)withheld);
    jw_kstring(w, "min_severity", aero_severity_name(min));
    jw_object_end(w);
}

void aerod_write_summary(jw *w, const aerod_analysis *a, aero_severity min)
{
    jw_key(w, "summary");
    jw_object(w);
    if (a->stab.has_margin)
        write_margin(w, a);
    const aero_extended_point *lo = &a->mach[aerod_lowest_mach(a)];
    jw_key(w, "launch");
    jw_object(w);
    jw_knumber(w, "mach", lo->mach);
    jw_knumber(w, "cp", aerod_len(a, lo->cp));
    jw_knumber(w, "cp_calibers", lo->cp / a->p.geometry.reference_diameter);
    jw_knumber(w, "cn_alpha", lo->cn_alpha);
    jw_kstring(w, "method", "extended");
    jw_object_end(w);
    if (a->has_drag) {
        size_t i = nearest_mach(a, AEROD_SUMMARY_CD_MACH);
        jw_key(w, "drag");
        jw_object(w);
        jw_knumber(w, "mach", a->drag[i].mach);
        jw_key(w, "cd");
        jw_number_or_null(w, a->drag[i].total * a->drag_factor);
        jw_object_end(w);
    }
    write_counts(w, a, min);
    jw_object_end(w);
}

/* Whether an earlier Mach of the sweep writes as the same key. */
static bool key_taken(const aerod_analysis *a, size_t i, const char *key, size_t n)
{
    for (size_t j = 0; j < i; ++j) {
        char other[JW_NUMBER_MAX];
        if (jw_format_number(a->mach[j].mach, other) == n && memcmp(other, key, n) == 0)
            return true;
    }
    return false;
}

/* {"0.3": {...}, ...}: each Mach's values under the Mach as the reply
 * writes it, so a client reads the CP at Mach 0.3 as at_mach["0.3"].cp.
 * Machs that write alike (6 significant digits) keep the first's row. */
void aerod_write_at_mach(jw *w, const aerod_analysis *a)
{
    const aero_vehicle *v = &a->p.c.vehicle;
    jw_key(w, "at_mach");
    jw_object(w);
    for (size_t i = 0; i < a->n_mach; ++i) {
        const aero_extended_point *p = &a->mach[i];
        char key[JW_NUMBER_MAX + 1];
        size_t n = jw_format_number(p->mach, key);
        key[n] = '\0';
        if (key_taken(a, i, key, n))
            continue;
        jw_key(w, key);
        jw_object(w);
        jw_knumber(w, "cn_alpha", p->cn_alpha);
        jw_knumber(w, "cp", aerod_len(a, p->cp));
        jw_key(w, "cn_alpha_tolerance"); /* null: the paper states none */
        jw_number_or_null(w, p->cn_alpha_tolerance);
        jw_key(w, "cp_tolerance");
        jw_number_or_null(w, aerod_len(a, p->cp_tolerance));
        if (v->mass.has_cg)
            jw_knumber(w, "static_margin_calibers", p->margin.calibers);
        if (v->mass.has_cg_burnout)
            jw_knumber(w, "static_margin_burnout_calibers", p->margin_burnout.calibers);
        if (a->has_drag) {
            jw_key(w, "cd");
            jw_number_or_null(w, a->drag[i].total * a->drag_factor);
        }
        jw_object_end(w);
    }
    jw_object_end(w);
}
