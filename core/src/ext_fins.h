/* Fins in the extended method: the Aspire fin's ESDU tables or the general
 * fin model, and the fin-body interference (3.35-3.43, ESDU 91007, 92024). */
#ifndef AERO_EXT_FINS_H
#define AERO_EXT_FINS_H

#include "aero/extended.h"
#include "ext_lookup.h"

/* CN_alpha0 per radian on two fins' planform area (one ESDU wing). */
double aero_ext_fin_raw_cna(const aero_extended_setup *s, size_t i, double mach,
                            const aero_lookup_ctx *c);
/* Fin CP, metres from the nose tip, at angle alpha_deg (>= 0). */
double aero_ext_fin_cp(const aero_extended_setup *s, size_t i, double mach, double alpha_deg,
                       const aero_lookup_ctx *c);
/* K_B(T) at Mach: 3.41 up to the Mach of 3.43, graphs 2a/2c/2e above. */
double aero_ext_k_bt(const aero_extended_setup *s, size_t i, double mach, double raw_cna,
                     const aero_lookup_ctx *c);
/* Carry-over CP X_B(T), metres from the nose tip. */
double aero_ext_carry_cp(const aero_extended_setup *s, size_t i, double mach,
                         const aero_lookup_ctx *c);
/* K_T(B) of equ. 3.40 for r/(s+r). */
double aero_ext_k_tb(double r_over_sr, const aero_lookup_ctx *c);

#endif
