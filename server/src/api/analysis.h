/* One analysis of one request: the prepared case, every method's results
 * and the diagnostics stream, computed once. The writers (JSON, and the
 * reports of `aerod check`) only format what is here. */
#ifndef AEROD_ANALYSIS_H
#define AEROD_ANALYSIS_H

#include <stdbool.h>
#include <stddef.h>
#include "aero/aero.h"
#include "api/errors.h"
#include "api/request.h"

/* Notes merge by code and place, and the stability rules raise each code at
 * most once per place: far more than any vehicle raises. */
#define AEROD_MAX_DIAGS 192

typedef enum {
    AEROD_RUN_VALIDATE,   /* geometry and the extended method's setup notes */
    AEROD_RUN_CHECK,      /* every method but drag, and the stability verdict */
    AEROD_RUN_ANALYZE     /* everything */
} aerod_run;

struct aerod_analysis {
    const aerod_unit *unit;        /* the request's */
    char name[AEROD_MAX_NAME + 1];
    aero_barrowman_result barrowman;
    size_t n_mach, n_alpha;        /* the sweeps in force */
    double *mach_values, *alpha_values;   /* the sweeps, owned here */
    aero_extended_point *mach;
    aero_extended_alpha_point *alpha;
    aero_margin *mach_margins;     /* the stability result's per-CG margins */
    double *alpha_margins;
    bool has_drag;
    aero_drag_setup drag_setup;
    aero_drag_point *drag;         /* aligned with the Mach sweep */
    double drag_factor;            /* the calibration, 1 without one */
    /* The margins' uncertainty (aero/uncertainty.h), with a CG: Barrowman's
     * point, then the envelope's Mach points; the sensitivities and changes
     * only when the perturbed analyses ran (has_sensitivities). */
    bool has_unc, has_sensitivities;
    size_t n_unc;
    aero_unc_point *unc;
    aero_extended_point *envelope;   /* the envelope's points when the peak Mach cuts the sweep */
    aero_uncertainty_summary unc_summary;
    /* Written whole by the core (aero_case_prepare, aero_extended_prepare,
     * the stability analysis), and zeroed where it did not write them: so
     * not zeroed with the fields above (aerod_analysis_run). */
    aero_prepared p;               /* the case with its defaults, geometry, drag inputs */
    aero_extended_setup setup;
    aero_stability_result stab;
    aero_diag diag_store[AEROD_MAX_DIAGS];
    aero_diags diags;
};

/* A length of the analysis as its client reads it (the request's unit). */
static inline double aerod_len(const aerod_analysis *a, double metres)
{
    return aerod_shown(a->unit, AEROD_Q_LENGTH, metres);
}

/* The index of the sweep's lowest Mach: the launch condition of the
 * summary and the side view. */
size_t aerod_lowest_mach(const aerod_analysis *a);

/* Runs the core on a request. Returns 0 with *out filled, 400 with errs
 * (the case broke a limit or rule, the vehicle has no CP, or its tolerances
 * cannot be propagated), or 500 with errs (out of memory, or a method
 * failed on a valid case). *out is heap-allocated and owned by the caller
 * either way: aerod_analysis_free. The margins' sensitivities run when
 * asked (sensitivities), for a check, with any tolerance, or when the
 * margin rule does not pass (its finding names the change). */
int aerod_analysis_run(aerod_run run, const aerod_request *req, bool sensitivities,
                       aerod_analysis **out, aerod_errors *errs);
void aerod_analysis_free(aerod_analysis *a);

#endif
