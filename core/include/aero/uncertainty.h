/* How sure the CP and the static margin are (docs/uncertainty.md): at each
 * Mach point, the method's error band (the paper's section 8 tolerances,
 * or the method's measured error in that speed regime from validation/,
 * whichever is larger, its source named) and the design's own tolerances
 * (aero_tolerances in aero/case.h) propagated to the CP, each reported
 * alone and combined by root-sum-square (the sources are independent); the
 * worst-case margin at the unfavourable edge; the margin's sensitivities to
 * what a builder controls, and the change of each that brings the worst
 * case to a threshold.
 *
 * Every band is a half-width in metres of CP or calibres of margin, the
 * tolerances' own convention. The linear propagation takes the
 * sensitivities by central differences of the core's own analysis on a
 * copy of the case in the caller's work space; the sampled one draws each
 * source from a normal distribution whose standard deviation is its
 * half-width, with a caller-owned generator, so its standard deviation
 * estimates the linear band. Pure: no I/O, no globals, no allocation. */
#ifndef AERO_UNCERTAINTY_H
#define AERO_UNCERTAINTY_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "aero/barrowman.h"
#include "aero/case.h"
#include "aero/diag.h"
#include "aero/extended.h"
#include "aero/stability.h"
#include "aero/status.h"
#include "aero/export.h"

AERO_BEGIN_DECLS

/* Where a method band comes from. */
typedef enum {
    AERO_UNC_SOURCE_NONE,         /* neither gives one */
    AERO_UNC_SOURCE_PAPER,        /* the section 8 tolerances, summed over the components */
    AERO_UNC_SOURCE_VALIDATION    /* the method's mean error in the regime, validation/ */
} aero_unc_source;

/* "none", "paper_section_8", "validation". */
AERO_API const char *aero_unc_source_name(aero_unc_source s);

/* The inputs the margin is differentiated by. Moving the nose length moves
 * everything aft of the nose with it, fins and CG included; the fin inputs
 * change every fin set together; span, chord, position and thickness hold
 * the CG (the model does not know the fins' mass). */
typedef enum {
    AERO_UNC_CG,
    AERO_UNC_FIN_SPAN,
    AERO_UNC_ROOT_CHORD,
    AERO_UNC_FIN_POSITION,
    AERO_UNC_NOSE_LENGTH,
    AERO_UNC_FIN_THICKNESS,
    AERO_UNC_INPUT_COUNT
} aero_unc_input;

/* "cg", "fin_span", "root_chord", "fin_position", "nose_length", "fin_thickness". */
AERO_API const char *aero_unc_input_name(aero_unc_input i);

/* The uncertainty at one point: Barrowman's (Mach 0) or the extended
 * method's at one Mach number. */
typedef struct aero_unc_point {
    aero_method method;
    double mach;
    double cp;                    /* nominal, nose tip to CP */
    /* CN_alpha, relative: the paper's band (0 for Barrowman: it gives
     * none), the measured one, and the larger. */
    double paper_cn_alpha_band, validation_cn_alpha_band, cn_alpha_band;
    aero_unc_source cn_alpha_source;
    /* The CP's method band, metres: the same three. */
    double paper_cp_band, validation_cp_band, method_cp_band;
    aero_unc_source method_source;
    double input_cp_band;         /* RSS of dCP/dx_i x tolerance_i over the fin tolerances */
    /* Calibres of margin: the method's, the inputs' (fins and CG) and both. */
    double method_band, input_band, band;
    bool has_margin;              /* a CG is given */
    double margin;                /* nominal, at the aft-most CG (the lowest margin) */
    double worst;                 /* margin - band */
    /* d(CP)/d(input) (metres per metre, 0 for the CG) and d(margin)/d(input)
     * (calibres per metre), where the analysis of both perturbed cases ran. */
    bool has_sensitivity[AERO_UNC_INPUT_COUNT];
    double cp_sensitivity[AERO_UNC_INPUT_COUNT];
    double sensitivity[AERO_UNC_INPUT_COUNT];
} aero_unc_point;

/* Over every point of both methods, as the verdict takes the lower. */
typedef struct aero_uncertainty_summary {
    size_t n;
    bool has_margin;
    double cg;                    /* the aft-most CG position */
    size_t nominal_point, worst_point;   /* the lowest nominal and worst-case margins */
    double nominal_min, worst_min, band_at_worst;
    double threshold;             /* calibres, as given */
    bool nominal;                 /* as given: the changes are the nominal margin's */
    /* The change of each input (metres; negative is forward or smaller)
     * bringing the lowest worst-case margin over the points (the nominal
     * one when nominal) up to the threshold, linearly with the band held:
     * 0 when it is already there; absent when no change of that input
     * alone does. */
    bool has_change[AERO_UNC_INPUT_COUNT];
    double change[AERO_UNC_INPUT_COUNT];
} aero_uncertainty_summary;

typedef struct {
    const aero_prepared *prepared;   /* its c.tolerances are the design's */
    /* The nominal results of the prepared case, either or both: Barrowman's
     * (NULL: none), then the extended method's points (the envelope). */
    const aero_barrowman_result *barrowman;
    const aero_extended_point *mach;
    size_t n_mach;
    double threshold;             /* calibres the worst case should keep */
    /* The verdict reads the nominal margin (flight.verdict_margin): the
     * changes bring the nominal margin to the threshold, not the worst case. */
    bool nominal;
} aero_uncertainty_input;

/* Room for the perturbed analyses: caller-owned, about 57 kB. A case whose
 * fins alone are perturbed (span, root chord, position, thickness) is the
 * nominal one prepared again where the fins enter: fin_p, a copy of the
 * nominal prepared case with its fin sets changed, and fin_s, its setup,
 * whose body terms are the nominal point's. The nose length's cases are
 * copies of it in p whose geometry and body setup s are derived again, their
 * terms aft of the nose the nominal point's moved aft; a sampled case is
 * prepared whole in c, p and s (point holds its terms). */
typedef struct {
    aero_case c;
    aero_prepared p;
    aero_extended_setup s;
    aero_extended_point point;
    aero_barrowman_result barrowman;
    aero_prepared fin_p;
    aero_extended_setup fin_s;
} aero_uncertainty_work;

/* The linear propagation: points[] has room for n_mach points, plus one
 * first for Barrowman when given; one perturbed case serves both methods.
 * Differences of the step AERO_UNC_STEP_FRACTION of the reference diameter
 * (a thickness: that fraction of the thinnest fin), central, one-sided
 * where the other side breaks a rule (fins flush with the aft end moved
 * aft); the CG's sensitivity is exact, -1/d.
 * AERO_E_ARG for NULL pointers, a tolerance out of 0..AERO_LIMIT_TOLERANCE
 * or not finite, or no result; AERO_E_INVALID when a tolerance's perturbed
 * cases both break a rule; AERO_E_DEGENERATE when one has no CP. */
AERO_API aero_status aero_uncertainty_linear(const aero_uncertainty_input *in,
                                             aero_uncertainty_work *work, aero_unc_point *points,
                                             aero_uncertainty_summary *summary);

/* The method bands, the CG's tolerance and the worst case alone, with no
 * perturbed analysis (the cheap part of linear): every fin tolerance of
 * the case must be 0 (AERO_E_ARG otherwise, as for linear's checks). Only
 * the CG's sensitivity (exact) is given, so only its change. */
AERO_API aero_status aero_uncertainty_bands(const aero_uncertainty_input *in,
                                            aero_unc_point *points,
                                            aero_uncertainty_summary *summary);

/* Central differences over 1e-3 reference diameters: the CP is piecewise
 * smooth in the geometry (the tables interpolate linearly), so the
 * truncation error is of order (h/d)^2 = 1e-6 of the slope away from a
 * table's knot (and the mean of both sides across one), while rounding is
 * of order 1e-16 L / h, below 1e-11 for any vehicle under 1e4 calibres. */
#define AERO_UNC_STEP_FRACTION 1e-3

/* The verdict's margin rule over the uncertainty: the margin used is the
 * lowest worst-case margin, or the lowest nominal one when nominal; fail
 * below min_margin (or below 0), warn below recommended, else pass. */
AERO_API aero_verdict aero_uncertainty_verdict(const aero_uncertainty_summary *s, double min_margin,
                                               double recommended, bool nominal,
                                               double *margin_used);

/* A small deterministic generator (splitmix64), its state the caller's. */
typedef struct {
    uint64_t state;
} aero_rng;

AERO_API aero_rng aero_rng_seed(uint64_t seed);
/* Uniform in (0, 1). */
AERO_API double aero_rng_uniform(aero_rng *r);
/* Standard normal (Box-Muller). */
AERO_API double aero_rng_normal(aero_rng *r);

/* The sampled margin at one Mach point. */
typedef struct {
    size_t n;
    double cp_mean;
    double input_cp_sd;           /* of the CP from the fin tolerances alone, metres */
    double margin_mean;
    double margin_sd;             /* every source, calibres: estimates the linear band */
    double cp_m2, margin_m2;      /* the running sums of squared deviations (Welford) */
} aero_unc_sample;

/* The sampled propagation, over linear's points (for their method bands
 * and CG): n_samples >= 2 cases with every fin tolerance drawn, each
 * analysed, plus a drawn CG error and method error at each point.
 * The sample standard deviation s of N draws has a standard error of about
 * s / sqrt(2 (N - 1)) for a normal response. AERO_E_ARG as for linear or
 * for n_samples < 2; AERO_E_INVALID when a drawn case breaks a rule. */
AERO_API aero_status aero_uncertainty_sample(const aero_uncertainty_input *in,
                                             const aero_unc_point *points, size_t n_samples,
                                             aero_rng *rng, aero_uncertainty_work *work,
                                             aero_unc_sample *out);

AERO_END_DECLS

#endif
