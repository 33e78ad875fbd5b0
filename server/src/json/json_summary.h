/* The analyze reply's "summary" (the numbers to quote, first in the reply)
 * and its "at_mach" rows (every Mach's values under its own key). */
#ifndef AEROD_JSON_SUMMARY_H
#define AEROD_JSON_SUMMARY_H

#include "aero/diag.h"
#include "api/analysis.h"
#include "json/jw.h"

/* The Mach of the summary's CD: the sweep's point nearest to it. */
#define AEROD_SUMMARY_CD_MACH 0.3

/* min: the least severity the reply's warnings hold (the rest are counted
 * as withheld). */
void aerod_write_summary(jw *w, const aerod_analysis *a, aero_severity min);
void aerod_write_at_mach(jw *w, const aerod_analysis *a);

#endif
