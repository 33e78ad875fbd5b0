/* The extended method's results and the methods' notes -> reply JSON. */
#ifndef AEROD_JSON_EXT_H
#define AEROD_JSON_EXT_H

#include "aero/extended.h"
#include "jw.h"
#include "request.h"

/* The "extended" object: Mach table, components, tolerances, alpha block. */
void aerod_write_extended(jw *w, const aerod_request *req, const aero_extended_setup *s,
                          const aero_extended_point *pts, size_t n_pts,
                          const aero_extended_alpha_point *apts, size_t n_apts);

/* One note as a warning object (an item of the "warnings" array). */
void aerod_write_note(jw *w, const aero_note *note);
/* The "warnings" array from the core's notes. */
void aerod_write_notes(jw *w, const aerod_request *req, const aero_notes *notes);

#endif
