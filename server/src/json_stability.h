/* The stability analysis -> reply JSON: the "stability" object of the
 * analyze reply, the combined "warnings" array (the methods' notes and the
 * stability findings), and the document of POST /v1/check. */
#ifndef AEROD_JSON_STABILITY_H
#define AEROD_JSON_STABILITY_H

#include "aero/extended.h"
#include "aero/notes.h"
#include "aero/stability.h"
#include "jw.h"
#include "request.h"

/* What the writers read: the request, the methods' results and the
 * stability analysis of them. */
typedef struct {
    const aerod_request *req;
    const aero_geometry *g;
    const aero_extended_setup *setup;
    const aero_extended_point *mach;          /* the request's Mach sweep */
    size_t n_mach;
    const aero_extended_alpha_point *alpha;   /* its angle sweep */
    size_t n_alpha;
    const aero_notes *notes;
    const aero_stability_result *stab;
} aerod_stability_view;

/* The "stability" object. */
void aerod_write_stability(jw *w, const aerod_stability_view *v);

/* The "warnings" array: the methods' notes (as aerod_write_notes words
 * them), then the stability findings that are not already among them. */
void aerod_write_all_warnings(jw *w, const aerod_stability_view *v);

/* The whole reply of POST /v1/check (and of one vehicle of `aerod check
 * --format json`): verdict, units, a vehicle summary, stability, warnings. */
void aerod_write_check(jw *w, const aerod_stability_view *v);

/* One finding's sentence (with its numbers, lengths in the request's unit)
 * and its JSON pointer. */
void aerod_stability_sentence(const aerod_request *req, const aero_stability_result *s,
                              const aero_stab_finding *f, char *buf, size_t cap);
void aerod_stability_pointer(const aero_stab_finding *f, char *buf, size_t cap);

#endif
