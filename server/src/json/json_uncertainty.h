/* The margins' uncertainty -> reply JSON (docs/uncertainty.md): the worst
 * case beside the nominal margin in the stability block and the summary,
 * and the stability block's "uncertainty" object. Lengths in the request's
 * unit, sensitivities in calibres per request unit. */
#ifndef AEROD_JSON_UNCERTAINTY_H
#define AEROD_JSON_UNCERTAINTY_H

#include "api/analysis.h"
#include "json/jw.h"

/* "worst_case" or "nominal": the margin the verdict's thresholds read. */
const char *aerod_verdict_margin_name(const aerod_analysis *a);

/* worst_case_margin_calibers, worst_case_at_mach, worst_case_method,
 * band_calibers and verdict_margin, as members of the open object. */
void aerod_write_worst_case(jw *w, const aerod_analysis *a);

/* The "uncertainty" member: propagation, tolerances, points, and the
 * sensitivities and changes when they were computed. */
void aerod_write_uncertainty(jw *w, const aerod_analysis *a);

#endif
