/* The English of the core's diagnostics, and the JSON pointers of the
 * inputs they concern. The one module where codes become sentences. */
#ifndef AEROD_DIAG_TEXT_H
#define AEROD_DIAG_TEXT_H

#include <stdbool.h>
#include <stddef.h>
#include "aero/diag.h"
#include "aero/extended.h"
#include "aero/stability.h"
#include "aero/uncertainty.h"
#include "api/analysis.h"
#include "api/errors.h"
#include "api/units.h"

/* What the sentences need besides the diagnostic. */
typedef struct {
    const aerod_unit *unit;               /* lengths are shown in it */
    const aero_stability_result *stab;    /* the stability findings' context, or NULL */
    /* the margins' uncertainty the margin findings read (stab->has_uncertainty), or NULL */
    const aero_uncertainty_summary *unc;
    const aero_unc_point *unc_points;
} aerod_text_ctx;

/* The context of an analysis' findings. */
aerod_text_ctx aerod_text_ctx_of(const aerod_analysis *a);

/* The request's name of a field ("span", "sweep_angle_deg"); "" for NONE. */
const char *aerod_field_name(aero_field f);
/* The JSON pointer of an input ("/vehicle/fin_sets/0/span"). */
void aerod_path_pointer(aero_path at, char *buf, size_t cap);
/* The pointer of what a diagnostic concerns: its sweep, or its input. */
void aerod_diag_pointer(const aero_diag *d, char *buf, size_t cap);
/* The sentence of any diagnostic (a stability finding needs ctx->stab). */
void aerod_diag_message(const aero_diag *d, const aerod_text_ctx *ctx, char *buf, size_t cap);
/* A validation diagnostic's sentence: the rule, the value and its limit. */
void aerod_validation_message(const aero_diag *d, const aerod_unit *u, char *buf, size_t cap);
/* Whether a validation diagnostic depends on the request's length unit: a
 * length against a limit in metres (not a sign, nor a comparison of two
 * lengths). */
bool aerod_diag_unit_dependent(const aero_diag *d);
/* A validation diagnostic as an error of the error document. */
void aerod_diag_error(const aero_diag *d, const aerod_unit *u, aerod_errors *errs);

/* Why a fin set gets the model it gets. */
void aerod_fin_model_reason(const aero_ext_fin *f, char *buf, size_t cap);
/* A CG's name in the reply: "cg", "cg_burnout", "cg_positions[3]". */
void aerod_cg_source(const aero_cg_stability *c, char *buf, size_t cap);
/* The caveat of the damping block. */
const char *aerod_damping_note(void);

#endif
