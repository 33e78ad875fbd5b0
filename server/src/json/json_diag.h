/* Diagnostics -> reply JSON: the items of "warnings" (schemas/warning.json). */
#ifndef AEROD_JSON_DIAG_H
#define AEROD_JSON_DIAG_H

#include "aero/diag.h"
#include "text/diag_text.h"
#include "json/jw.h"

/* One diagnostic as a warning object. */
void aerod_write_diag(jw *w, const aero_diag *d, const aerod_text_ctx *ctx);
/* The "warnings" array of every diagnostic of the stream. */
/* The "warnings" array: the diagnostics of severity min and above. */
void aerod_write_diags(jw *w, const aero_diags *diags, const aerod_text_ctx *ctx,
                       aero_severity min);

#endif
