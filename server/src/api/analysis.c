#include "api/analysis.h"
#include "mem/alloc.h"

#include "text/messages.h"

#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "text/diag_text.h"

static int internal_error(aerod_errors *errs, const char *message)
{
    aerod_errors_add(errs, "internal_error", NULL, "", "%s", message);
    return 500;
}

static int degenerate(const aerod_analysis *a, aerod_errors *errs)
{
    aero_path vehicle = {.part = AERO_PART_VEHICLE, .field = AERO_FIELD_NONE};
    aero_diag d = aero_diag_make(AERO_D_DEGENERATE, AERO_ERROR, vehicle);
    aerod_diag_error(&d, a->unit, errs);
    return 400;
}

/* The case's limits and rules, as the request's errors. */
static int invalid(const aerod_analysis *a, aerod_errors *errs)
{
    for (size_t i = 0; i < a->diags.n; ++i)
        aerod_diag_error(&a->diags.items[i], a->unit, errs);
    errs->total += a->diags.dropped;
    return 400;
}

/* The sweep and margin arrays, sized to the case. */
static bool allocate(aerod_analysis *a)
{
    size_t nm = a->n_mach ? a->n_mach : 1, na = a->n_alpha ? a->n_alpha : 1;
    size_t n_cg = aero_stability_cg_count(&a->p);
    a->mach = aerod_calloc(nm, sizeof a->mach[0]);
    a->alpha = aerod_calloc(na, sizeof a->alpha[0]);
    a->drag = aerod_calloc(nm, sizeof a->drag[0]);
    a->mach_margins = aerod_calloc(nm * (n_cg ? n_cg : 1), sizeof a->mach_margins[0]);
    a->alpha_margins = aerod_calloc(na * (n_cg ? n_cg : 1), sizeof a->alpha_margins[0]);
    a->mach_values = aerod_calloc(nm, sizeof a->mach_values[0]);
    a->alpha_values = aerod_calloc(na, sizeof a->alpha_values[0]);
    if (!a->mach || !a->alpha || !a->drag || !a->mach_margins || !a->alpha_margins ||
        !a->mach_values || !a->alpha_values)
        return false;
    /* The analysis outlives the request: it keeps its own sweeps. */
    aero_conditions *c = &a->p.c.conditions;
    memcpy(a->mach_values, c->mach, a->n_mach * sizeof c->mach[0]);
    memcpy(a->alpha_values, c->alpha, a->n_alpha * sizeof c->alpha[0]);
    c->mach = a->mach_values;
    c->alpha = a->alpha_values;
    return true;
}

/* The drag build-up at every Mach, and its calibration. */
static int run_drag(aerod_analysis *a, aerod_errors *errs)
{
    const aero_conditions *c = &a->p.c.conditions;
    if (aero_drag_prepare(&a->p, &a->drag_setup, &a->diags) != AERO_OK)
        return internal_error(errs, AEROD_MSG_THE_DRAG_BUILD_UP_COULD);
    aero_status st = AERO_OK;
    for (size_t i = 0; st == AERO_OK && i < a->n_mach; ++i)
        st = aero_drag_at_mach(&a->drag_setup, &a->p.air, c->mach[i], &a->drag[i]);
    a->drag_factor = c->calibration == AERO_CALIBRATION_FACTOR ? c->calibration_factor : 1.0;
    if (st == AERO_OK && c->calibration == AERO_CALIBRATION_MEASURED)
        st = aero_drag_calibration(&a->drag_setup, &a->p.air, c->calibration_mach,
                                   c->calibration_cd, &a->drag_factor);
    a->has_drag = st == AERO_OK;
    if (a->has_drag)
        aero_drag_explain(&a->drag_setup, a->drag, a->n_mach, &a->diags);
    return st == AERO_OK ? 0 : internal_error(errs, AEROD_MSG_THE_DRAG_BUILD_UP_FAILED);
}

/* Barrowman and the extended method over both sweeps. */
static aero_status run_lift(aerod_analysis *a)
{
    const aero_conditions *c = &a->p.c.conditions;
    aero_status st = aero_barrowman(&a->p, &a->barrowman);
    for (size_t i = 0; st == AERO_OK && i < a->n_mach; ++i)
        st = aero_extended_at_mach(&a->setup, &a->p, c->mach[i], &a->mach[i], &a->diags);
    aero_extended_point base;
    if (st == AERO_OK && a->n_alpha)
        st = aero_extended_at_mach(&a->setup, &a->p, a->setup.alpha_mach, &base, &a->diags);
    for (size_t i = 0; st == AERO_OK && i < a->n_alpha; ++i)
        st = aero_extended_at_alpha(&a->setup, &a->p, &base, c->alpha[i], &a->alpha[i], &a->diags);
    return st;
}

/* Mach numbers compare to the peak as the stability rules compare them. */
#define ENVELOPE_EPS 1e-9

/* The extended points of the envelope: the sweep itself, or a copy of the
 * points up to the peak Mach. NULL with *n = 0 for none, or out of memory
 * (a->envelope unset). */
static const aero_extended_point *envelope(aerod_analysis *a, size_t *n)
{
    const aero_flight *fl = &a->p.c.flight;
    size_t k = 0;
    for (size_t i = 0; i < a->n_mach; ++i)
        k += !fl->has_peak_mach || a->mach[i].mach <= fl->peak_mach + ENVELOPE_EPS;
    *n = k;
    if (k == a->n_mach || k == 0)
        return k ? a->mach : NULL;
    a->envelope = aerod_malloc(k * sizeof a->envelope[0]);
    if (!a->envelope)
        return NULL;
    k = 0;
    for (size_t i = 0; i < a->n_mach; ++i)
        if (a->mach[i].mach <= fl->peak_mach + ENVELOPE_EPS)
            a->envelope[k++] = a->mach[i];
    return a->envelope;
}

static bool has_tolerance(const aero_tolerances *t)
{
    return t->cg > 0.0 || t->fin_position > 0.0 || t->fin_span > 0.0 || t->fin_thickness > 0.0;
}

/* The tolerances whose perturbed vehicles break a rule or lose their CP. */
static int unpropagated(aerod_errors *errs)
{
    aerod_errors_add(errs, "invalid_vehicle", "tolerance_not_propagated", "/vehicle/tolerances",
                     "%s", AEROD_MSG_TOLERANCE_NOT_PROPAGATED);
    return 400;
}

/* Whether the vehicle with change x of input i is still a valid case: a
 * change that moves fins flush with the aft end further aft, say, is no
 * fix to offer. The fin inputs change every fin set (uncertainty.h). */
static bool feasible(const aerod_analysis *a, aero_unc_input i, double x, aero_uncertainty_work *w)
{
    w->c = a->p.c;
    aero_vehicle *v = &w->c.vehicle;
    for (size_t j = 0; j < v->n_fin_sets; ++j) {
        aero_fin_set *f = &v->fin_sets[j];
        bool outline = f->planform == AERO_PLANFORM_FREE_FORM;
        if (i == AERO_UNC_FIN_POSITION)
            f->position += x;
        else if (i == AERO_UNC_FIN_SPAN && !outline)
            f->span += x;
        else if (i == AERO_UNC_ROOT_CHORD && !outline)
            f->root_chord += x;
    }
    return aero_case_validate(&w->c, NULL) == AERO_OK;
}

/* The perturbed analyses, in heap room (about 57 kB: not on a worker's
 * stack). A case whose perturbation breaks a rule keeps the bands alone,
 * unless a fin tolerance needed it. */
static int run_sensitivities(aerod_analysis *a, const aero_uncertainty_input *in,
                             aerod_errors *errs)
{
    aero_uncertainty_work *work = aerod_malloc(sizeof *work);
    if (!work)
        return internal_error(errs, AEROD_MSG_OUT_OF_MEMORY);
    aero_uncertainty_summary s;
    aero_status st = aero_uncertainty_linear(in, work, a->unc, &s);
    static const aero_unc_input FINS[] = {AERO_UNC_FIN_POSITION, AERO_UNC_FIN_SPAN,
                                          AERO_UNC_ROOT_CHORD};
    for (size_t j = 0; st == AERO_OK && j < sizeof FINS / sizeof FINS[0]; ++j)
        if (s.has_change[FINS[j]] && !feasible(a, FINS[j], s.change[FINS[j]], work))
            s.has_change[FINS[j]] = false;
    aerod_free(work);
    const aero_tolerances *t = &a->p.c.tolerances;
    bool fins = t->fin_position > 0.0 || t->fin_span > 0.0 || t->fin_thickness > 0.0;
    if (st == AERO_OK) {
        a->unc_summary = s;
        a->has_sensitivities = true;
        return 0;
    }
    if (st != AERO_E_INVALID && st != AERO_E_DEGENERATE)
        return internal_error(errs, AEROD_MSG_THE_UNCERTAINTY_FAILED);
    if (fins)
        return unpropagated(errs);
    /* the bands again: linear wrote over the points */
    return aero_uncertainty_bands(in, a->unc, &a->unc_summary) == AERO_OK
               ? 0
               : internal_error(errs, AEROD_MSG_THE_UNCERTAINTY_FAILED);
}

/* The margins' bands and worst case over Barrowman's point and the
 * envelope's (docs/uncertainty.md, "when it runs"), with a CG. */
static int run_uncertainty(aerod_run run, bool sensitivities, aerod_analysis *a, aerod_errors *errs)
{
    if (aero_stability_cg_count(&a->p) == 0)
        return 0;
    size_t n_env;
    const aero_extended_point *env = envelope(a, &n_env);
    if (n_env && !env)
        return internal_error(errs, AEROD_MSG_OUT_OF_MEMORY);
    a->unc = aerod_calloc(n_env + 1, sizeof a->unc[0]);
    if (!a->unc)
        return internal_error(errs, AEROD_MSG_OUT_OF_MEMORY);
    a->n_unc = n_env + 1;
    const aero_stability_limits *l = &a->p.c.limits;
    aero_uncertainty_input in = {.prepared = &a->p,
                                 .barrowman = &a->barrowman,
                                 .mach = env,
                                 .n_mach = n_env,
                                 .threshold = aero_stability_recommend(&a->p).recommended,
                                 .nominal = a->p.c.limits.nominal_margin};
    const aero_tolerances *t = &a->p.c.tolerances;
    if (!has_tolerance(t)) {
        if (aero_uncertainty_bands(&in, a->unc, &a->unc_summary) != AERO_OK)
            return internal_error(errs, AEROD_MSG_THE_UNCERTAINTY_FAILED);
        a->has_unc = true;
        aero_verdict v = aero_uncertainty_verdict(&a->unc_summary, l->min_margin, in.threshold,
                                                  l->nominal_margin, NULL);
        if (!sensitivities && run != AEROD_RUN_CHECK && v == AERO_VERDICT_PASS)
            return 0;
    }
    a->has_unc = true;
    return run_sensitivities(a, &in, errs);
}

static int run_steps(aerod_run run, bool sensitivities, aerod_analysis *a, aerod_errors *errs)
{
    if (aero_extended_prepare(&a->p, &a->setup, &a->diags) != AERO_OK)
        return internal_error(errs, AEROD_MSG_THE_EXTENDED_METHOD_COULD_NOT);
    if (run == AEROD_RUN_VALIDATE)
        return 0;
    aero_status st = run_lift(a);
    if (st == AERO_E_DEGENERATE)
        return degenerate(a, errs);
    if (st != AERO_OK)
        return internal_error(errs, AEROD_MSG_A_METHOD_FAILED_ON_A);
    /* Drag before stability, so the stream holds the methods' notes first,
     * then the verdict's findings. */
    int status = run == AEROD_RUN_ANALYZE ? run_drag(a, errs) : 0;
    if (status == 0)
        status = run_uncertainty(run, sensitivities, a, errs);
    if (status)
        return status;
    aero_stability_input si = {&a->p,    &a->barrowman, &a->setup,       a->mach,         a->n_mach,
                               a->alpha, a->n_alpha,    a->mach_margins, a->alpha_margins};
    if (aero_stability_analyze_uncertain(&si, a->has_unc ? &a->unc_summary : NULL, a->unc, &a->stab,
                                         &a->diags) != AERO_OK)
        return internal_error(errs, AEROD_MSG_THE_STABILITY_ANALYSIS_FAILED_ON);
    return 0;
}

/* The steps; the stability result zeroed where its analysis, the last
 * step, did not run to the end. */
static int run_methods(aerod_run run, bool sensitivities, aerod_analysis *a, aerod_errors *errs)
{
    int status = run_steps(run, sensitivities, a, errs);
    if (status != 0 || run == AEROD_RUN_VALIDATE)
        memset(&a->stab, 0, sizeof a->stab);
    return status;
}

/* A size no rocket has, in the request's unit, that another unit makes
 * plausible: the warning names that unit. The core is SI and knows no unit,
 * so this check is the edge's. */
static void check_units(aerod_analysis *a)
{
    const aero_geometry *g = &a->p.geometry;
    const aerod_unit *likely = aerod_unit_suspect(a->unit, g->length, g->reference_diameter);
    if (!likely)
        return;
    aero_path units = {.part = AERO_PART_VEHICLE, .field = AERO_FIELD_UNITS};
    aero_diag d = aero_diag_make(AERO_D_UNITS_SUSPECT, AERO_WARNING, units);
    d.value = g->length;
    d.extra = g->reference_diameter;
    d.parameter = likely->name;
    aero_diag_add(&a->diags, &d);
}

/* No method will run: the core's parts it would have written hold nothing
 * (the prepared case too unless it was prepared). */
static void no_methods(aerod_analysis *a, bool prepared)
{
    if (!prepared)
        memset(&a->p, 0, sizeof a->p);
    memset(&a->setup, 0, sizeof a->setup);
    memset(&a->stab, 0, sizeof a->stab);
}

int aerod_analysis_run(aerod_run run, const aerod_request *req, bool sensitivities,
                       aerod_analysis **out, aerod_errors *errs)
{
    aerod_analysis *a = aerod_malloc(sizeof *a);
    *out = a;
    if (!a)
        return internal_error(errs, AEROD_MSG_OUT_OF_MEMORY);
    /* The diagnostics' store is written before it is read, and the prepared
     * case, the extended setup and the stability result are written whole by
     * the core (or zeroed where it did not): 67 kB not zeroed. */
    memset(a, 0, offsetof(aerod_analysis, p));
    a->unit = req->unit;
    memcpy(a->name, req->name, sizeof a->name);
    a->diags = aero_diags_over(a->diag_store, AEROD_MAX_DIAGS);
    aero_status st = aero_case_prepare(&req->c, &a->p, &a->diags);
    if (st != AERO_OK) {
        no_methods(a, false);
        return st == AERO_E_INVALID ? invalid(a, errs)
                                    : internal_error(errs, AEROD_MSG_THE_CASE_COULD_NOT_BE);
    }
    check_units(a);
    a->n_mach = a->p.c.conditions.n_mach;
    a->n_alpha = a->p.c.conditions.n_alpha;
    if (!allocate(a)) {
        no_methods(a, true);
        return internal_error(errs, AEROD_MSG_OUT_OF_MEMORY);
    }
    return run_methods(run, sensitivities, a, errs);
}

void aerod_analysis_free(aerod_analysis *a)
{
    if (!a)
        return;
    aerod_free(a->mach);
    aerod_free(a->alpha);
    aerod_free(a->drag);
    aerod_free(a->mach_margins);
    aerod_free(a->alpha_margins);
    aerod_free(a->mach_values);
    aerod_free(a->alpha_values);
    aerod_free(a->unc);
    aerod_free(a->envelope);
    aerod_free(a);
}

size_t aerod_lowest_mach(const aerod_analysis *a)
{
    size_t lo = 0;
    for (size_t i = 1; i < a->n_mach; ++i)
        if (a->mach[i].mach < a->mach[lo].mach)
            lo = i;
    return lo;
}
