/* The stability analysis -> reply JSON: the "stability" object of the
 * analyze reply, the combined "warnings" array (the methods' notes and the
 * stability findings), and the document of POST /v1/check. */
#ifndef AEROD_JSON_STABILITY_H
#define AEROD_JSON_STABILITY_H

#include "aero/extended.h"
#include "aero/diag.h"
#include "aero/stability.h"
#include "json/jw.h"
#include "api/analysis.h"

/* The "stability" object. */
void aerod_write_stability(jw *w, const aerod_analysis *v);

/* The "warnings" array: the diagnostics of severity min and above. */
void aerod_write_warnings(jw *w, const aerod_analysis *v, aero_severity min);
/* "barrowman" or "extended". */
const char *aerod_method_name(aero_method m);

/* The whole reply of POST /v1/check (and of one vehicle of `aerod check
 * --format json`): verdict, units, a vehicle summary, stability, warnings. */
void aerod_write_check(jw *w, const aerod_analysis *v);

#endif
