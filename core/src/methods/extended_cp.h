/* The extended method's CP alone, for the perturbed cases of the
 * uncertainty analysis (uncertainty.c): what aero_extended_at_mach gives as
 * cp, or its AERO_E_DEGENERATE, without notes, tolerances or margins.
 * Internal to the core. */
#ifndef AERO_EXTENDED_CP_H
#define AERO_EXTENDED_CP_H

#include "aero/extended.h"

/* The CP of setup s at Mach mach; scratch holds the components. */
aero_status aeroi_extended_cp(const aero_extended_setup *s, double mach,
                              aero_extended_point *scratch, double *cp);

/* The CP at base's Mach of a setup s that differs from base's only in its
 * fin sets: base's other terms (aero_extended_at_mach's point of that
 * setup) with s's fin and carry-over terms in their places, summed in the
 * same order, so the CP is bit for bit the one of a full analysis of s. */
aero_status aeroi_extended_cp_fins(const aero_extended_setup *s, const aero_extended_point *base,
                                   double *cp);

/* The part of aero_extended_prepare that the body terms read: the setup's
 * flow and reference values, the forebody, the boat-tail and the body
 * (aero_extended_prepare itself starts with it); the transitions and the
 * fin sets are left zero. */
void aeroi_extended_prepare_body(const aero_prepared *p, aero_extended_setup *s, aero_diags *notes);

/* The CP at base's Mach of a vehicle whose nose is longer than base's by
 * shift, with everything aft of it moved aft by shift (the nose-length cases
 * of aero/uncertainty.h), s its aeroi_extended_prepare_body setup. Its
 * forebody, crossflow and viscous terms are s's: they read the nose and the
 * body's length. Every other term (fin sets, carry-over, boat-tail,
 * transitions) is base's with its CP moved by shift: each reads the nose
 * only through positions that all moved together (the local diameter, the
 * afterbody behind a fin set, the share of its root over attached flow),
 * so its normal force is base's and its CP base's plus shift, to rounding.
 * test_uncertainty.c holds it to a full analysis of the longer vehicle. */
aero_status aeroi_extended_cp_nose(const aero_extended_setup *s, const aero_extended_point *base,
                                   double shift, double *cp);

#endif
