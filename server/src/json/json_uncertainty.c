#include "json/json_uncertainty.h"

#include "json/json_stability.h"

const char *aerod_verdict_margin_name(const aerod_analysis *a)
{
    return a->p.c.limits.nominal_margin ? "nominal" : "worst_case";
}

void aerod_write_worst_case(jw *w, const aerod_analysis *a)
{
    const aero_uncertainty_summary *s = &a->unc_summary;
    const aero_unc_point *u = &a->unc[s->worst_point];
    jw_knumber(w, "worst_case_margin_calibers", s->worst_min);
    jw_knumber(w, "worst_case_at_mach", u->mach);
    jw_kstring(w, "worst_case_method", aerod_method_name(u->method));
    jw_knumber(w, "band_calibers", s->band_at_worst);
    jw_kstring(w, "verdict_margin", aerod_verdict_margin_name(a));
}

/* A per-metre quantity per request length unit. */
static double per_unit(const aerod_analysis *a, double per_metre)
{
    return per_metre / aerod_len(a, 1.0);
}

/* The columns of the points, by name. */
typedef enum {
    COL_MACH,
    COL_CP,
    COL_MARGIN,
    COL_WORST,
    COL_BAND,
    COL_METHOD_BAND,
    COL_INPUT_BAND
} col;

static double value_of(const aero_unc_point *u, col c)
{
    switch (c) {
    case COL_MACH: return u->mach;
    case COL_CP: return u->cp;
    case COL_MARGIN: return u->margin;
    case COL_WORST: return u->worst;
    case COL_BAND: return u->band;
    case COL_METHOD_BAND: return u->method_band;
    case COL_INPUT_BAND: return u->input_band;
    }
    return 0.0;
}

/* One column of the points; the CP is a length (the request's unit). */
static void column(jw *w, const aerod_analysis *a, const char *key, col c)
{
    jw_key(w, key);
    jw_array(w);
    for (size_t k = 0; k < a->n_unc; ++k) {
        double v = value_of(&a->unc[k], c);
        jw_number(w, c == COL_CP ? aerod_len(a, v) : v);
    }
    jw_array_end(w);
}

static const char *method_of(const aero_unc_point *u) { return aerod_method_name(u->method); }

static const char *source_of(const aero_unc_point *u)
{
    return aero_unc_source_name(u->method_source);
}

/* A column of names, one per point. */
static void names(jw *w, const aerod_analysis *a, const char *key,
                  const char *(*name)(const aero_unc_point *u))
{
    jw_key(w, key);
    jw_array(w);
    for (size_t k = 0; k < a->n_unc; ++k)
        jw_string(w, name(&a->unc[k]));
    jw_array_end(w);
}

static void write_points(jw *w, const aerod_analysis *a)
{
    jw_key(w, "points");
    jw_object(w);
    names(w, a, "method", method_of);
    column(w, a, "mach", COL_MACH);
    column(w, a, "cp", COL_CP);
    column(w, a, "margin_calibers", COL_MARGIN);
    column(w, a, "worst_case_calibers", COL_WORST);
    column(w, a, "band_calibers", COL_BAND);
    column(w, a, "method_band_calibers", COL_METHOD_BAND);
    names(w, a, "method_band_source", source_of);
    column(w, a, "input_band_calibers", COL_INPUT_BAND);
    jw_object_end(w);
}

static void write_tolerances(jw *w, const aerod_analysis *a)
{
    const aero_tolerances *t = &a->p.c.tolerances;
    const struct {
        const char *name;
        double v;
    } T[] = {{"cg", t->cg},
             {"fin_position", t->fin_position},
             {"fin_span", t->fin_span},
             {"fin_thickness", t->fin_thickness}};
    bool any = false;
    for (size_t i = 0; i < sizeof T / sizeof T[0]; ++i)
        any |= T[i].v > 0.0;
    if (!any)
        return;
    jw_key(w, "tolerances");
    jw_object(w);
    for (size_t i = 0; i < sizeof T / sizeof T[0]; ++i)
        if (T[i].v > 0.0)
            jw_knumber(w, T[i].name, aerod_len(a, T[i].v));
    jw_object_end(w);
}

static void write_sensitivities(jw *w, const aerod_analysis *a)
{
    jw_key(w, "sensitivities");
    jw_object(w);
    for (int i = 0; i < AERO_UNC_INPUT_COUNT; ++i) {
        if (!a->unc[0].has_sensitivity[i])
            continue;
        jw_key(w, aero_unc_input_name((aero_unc_input)i));
        jw_array(w);
        for (size_t k = 0; k < a->n_unc; ++k)
            jw_number(w, per_unit(a, a->unc[k].sensitivity[i]));
        jw_array_end(w);
    }
    jw_object_end(w);
    const aero_uncertainty_summary *s = &a->unc_summary;
    jw_key(w, "changes");
    jw_array(w);
    for (int i = 0; i < AERO_UNC_INPUT_COUNT; ++i) {
        if (!s->has_change[i])
            continue;
        jw_object(w);
        jw_kstring(w, "input", aero_unc_input_name((aero_unc_input)i));
        jw_knumber(w, "change", aerod_len(a, s->change[i]));
        jw_knumber(w, "threshold_calibers", s->threshold);
        jw_object_end(w);
    }
    jw_array_end(w);
}

void aerod_write_uncertainty(jw *w, const aerod_analysis *a)
{
    jw_key(w, "uncertainty");
    jw_object(w);
    jw_kstring(w, "propagation", "linear");
    jw_knumber(w, "step_calibers", AERO_UNC_STEP_FRACTION);
    jw_kstring(w, "combination", "root_sum_square");
    write_tolerances(w, a);
    write_points(w, a);
    if (a->has_sensitivities)
        write_sensitivities(w, a);
    jw_object_end(w);
}
