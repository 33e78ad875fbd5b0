/* The vehicle model's internal functions. */
#ifndef AERO_MODEL_H
#define AERO_MODEL_H

#include "aero/diag.h"
#include "aero/case.h"
#include "aero/geometry.h"

/* The derived geometry of a vehicle that passed aero_validate(); it is not
 * checked again (aero_case_prepare() is the public way in). */
aero_status aeroi_geometry_compute(const aero_vehicle *v, aero_variant variant, aero_geometry *out);

/* The fin sets' part of aeroi_geometry_compute, into g (whose body part
 * is v's). */
void aeroi_geometry_fins(const aero_vehicle *v, aero_geometry *g);

/* A copy of a prepared case that points into itself (its default sweeps). */
void aeroi_prepared_copy(aero_prepared *dst, const aero_prepared *src);

/* p prepared again after a change of its fin sets alone (the perturbed
 * cases of aero/uncertainty.h): validated as aero_case_prepare validates a
 * case (no diagnostics), the fins' outlines and geometry derived again,
 * the rest kept: what aero_case_prepare would give for the changed case.
 * AERO_E_INVALID when it breaks a rule. */
aero_status aeroi_case_reprepare_fins(aero_prepared *p);

/* p prepared again after a change of its lengths and positions alone (the
 * nose-length cases): validated as aero_case_prepare validates a case (no
 * diagnostics) and its geometry derived again, the rest kept (the fins'
 * outlines, the drag's inputs and the air do not read them). AERO_E_INVALID
 * when it breaks a rule. */
aero_status aeroi_case_reprepare_geometry(aero_prepared *p);

/* The slope dr/dx of the nose profile aero_nose_radius() at x in
 * [0, length] (clamped outside), in closed form for every shape; +infinity
 * at the tip of a profile that leaves it at a right angle (ellipse, power
 * series below 1, Haack). */
double aeroi_nose_slope(const aero_nose *nose, double x);

/* A body component's outer radius and its slope dr/dx at x from its fore
 * end (aero_body_component_radius with the derivative). */
void aeroi_body_component_profile(const aero_body *b, double x, double *r, double *slope);

/* Merges a repeat of a method's note (code, place, source and parameter as
 * aero_diag_add matches them) into sink without building the diagnostic:
 * false when it is not a repeat (or sink is NULL), for a note raised at
 * every Mach number. */
bool aeroi_diag_merge(aero_diags *sink, aero_code code, aero_path at, const char *source,
                      const char *parameter, double value, double lo, double hi);

/* Relative tolerance on matching diameters and on positions along the
 * body: inputs converted from inches or millimetres are not exact. */
#define AEROI_MATCH_TOL 1e-6

/* The validation errors found so far: they go to diags (which may be
 * NULL) and are counted either way. */
typedef struct {
    aero_diags *diags;
    size_t n;
} aeroi_errors;

/* One error of a validation code about at, with its value and range. */
void aeroi_error(aeroi_errors *e, aero_code code, aero_path at, double value, double lo, double hi);

#endif
