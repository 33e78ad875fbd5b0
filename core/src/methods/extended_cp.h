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

#endif
