/* The vehicle's aerodynamic components, one file each: its Barrowman term,
 * its extended-method terms (Mach-independent setup, per Mach, per angle of
 * attack) and its drag terms side by side. The methods (core/src/methods/)
 * loop over the components and sum. Internal to the core. */
#ifndef AERO_COMPONENTS_H
#define AERO_COMPONENTS_H

#include "aero/barrowman.h"
#include "aero/validate.h"
#include "aero/drag.h"
#include "aero/extended.h"
#include "numeric/lookup.h"

/* The angle of attack at which a component is evaluated: alpha in radians
 * as asked, and the sine, cosine and degrees of the angle evaluated (a
 * vanishing angle for zero, see extended.c). */
typedef struct {
    double alpha, sin_a, cos_a, deg;
} aeroi_angle;

/* ---- Forebody: the nose (forebody.c) ---------------------------------- */

aero_component_result aeroi_nose_barrowman(const aero_nose *n, const aero_geometry *g);
void aeroi_forebody_prepare(const aero_vehicle *v, const aero_geometry *g, aero_extended_setup *s);
void aeroi_forebody_applicability(const aero_extended_setup *s, aero_diags *notes);
void aeroi_forebody_shape_note(const aero_extended_setup *s, aero_diags *notes);
aero_ext_component aeroi_forebody_at_mach(const aero_extended_setup *s, double mach,
                                          aeroi_lookup_ctx *c);
/* The nose's wave drag (on the reference area). */
double aeroi_nose_wave_drag(const aero_drag_setup *s, double mach);
void aeroi_nose_drag_notes(const aero_vehicle *v, const aero_drag_setup *s, aero_diags *notes);

/* ---- Body: crossflow and viscous terms, body drag (body.c) ------------- */

void aeroi_body_prepare(const aero_vehicle *v, const aero_geometry *g, aero_extended_setup *s);
void aeroi_body_applicability(const aero_vehicle *v, const aero_extended_setup *s,
                              aero_diags *notes);
void aeroi_viscous_note(aero_diags *notes);
aero_ext_component aeroi_crossflow_at_mach(const aero_extended_setup *s, double mach,
                                           aeroi_lookup_ctx *c);
double aeroi_crossflow_cn(const aero_extended_setup *s, const aeroi_angle *a, aeroi_lookup_ctx *c);
/* The viscous displacement and friction terms (5.2, 5.3) into k[0], k[1]. */
void aeroi_viscous_at_mach(const aero_extended_setup *s, double mach, aero_ext_component k[2],
                           double *reynolds, aeroi_lookup_ctx *c);
/* Body-of-revolution drag terms at Mach m (>= 0.01) with body Cf cf_body. */
double aeroi_body_wetted_area(const aero_vehicle *v, const aero_geometry *g);
double aeroi_body_friction_drag(const aero_drag_setup *s, double cf_body);
double aeroi_body_form_drag(const aero_drag_setup *s, double cf_body);
double aeroi_base_drag_coefficient(double mach);
double aeroi_body_base_drag(const aero_drag_setup *s, const aero_drag_point *p, double mach);

/* ---- Fins (fins.c) ----------------------------------------------------- */

aero_component_result aeroi_fin_set_barrowman(const aero_vehicle *v, const aero_geometry *g,
                                              size_t index);
void aeroi_fins_prepare(const aero_vehicle *v, const aero_geometry *g, aero_extended_setup *s,
                        aero_diags *notes);
/* CN_alpha0 per radian on two fins' planform area (one ESDU wing). */
double aeroi_fin_raw_cna(const aero_extended_setup *s, size_t i, double mach,
                         const aeroi_lookup_ctx *c);
/* Fin CP, metres from the nose tip, at angle alpha_deg (>= 0); at an angle
 * mach must be the angle block's, s->alpha_mach (its zero-angle CP and
 * its place on the table are the setup's). */
double aeroi_fin_cp(const aero_extended_setup *s, size_t i, double mach, double alpha_deg,
                    const aeroi_lookup_ctx *c);
/* The fins' own lift (3.35 re-referenced) from the raw slope. */
double aeroi_fin_lift(const aero_ext_fin *f, double raw);
/* The raw CN of one ESDU wing at an angle (the Aspire fin's CN(alpha)). */
double aeroi_fin_raw_cn(const aero_extended_setup *s, size_t i, const aeroi_angle *a,
                        aeroi_lookup_ctx *c);
void aeroi_fin_drag_prepare(const aero_fin_set *f, const aero_fin_geometry *fg, double roughness,
                            struct aero_drag_fin *d);
/* The build-up's sums: friction and its form factors, the leading edges'
 * pressure drag, wave and base drag. */
typedef struct {
    double friction, form, pressure, wave, base;
} aeroi_drag_terms;
/* One fin set's drag terms at Mach m, added to the sums. */
void aeroi_fin_drag(const struct aero_drag_fin *f, double re_per_metre, double m, double area,
                    aeroi_drag_terms *t);

/* Tangent-ogive planform coefficients of ESDU 77028: C_Pf (equ. 3.19 with
 * F of 3.20) and C_cf (3.30), for nose fineness L_N/d. */
double aeroi_tangent_ogive_cpf(double fineness);
double aeroi_tangent_ogive_ccf(double fineness);

/* The general fin model's CN_alpha per radian on two fins' planform area
 * (one ESDU wing), and its CP as a fraction of the root chord. */
double aeroi_general_fin_cna(const aero_ext_fin *f, double mach);
double aeroi_general_fin_cp(double mach, double cp_subsonic, double cp_centroid);

/* ---- Skin friction (skin_friction.c) ----------------------------------- */

/* Flat-plate mean skin-friction coefficients at length Reynolds number re:
 * Blasius laminar, Schlichting turbulent, the two joined at re_tr, and the
 * roughness-limited value for relative roughness eps / L. */
double aeroi_cf_laminar(double re);
double aeroi_cf_turbulent(double re);
double aeroi_cf_transitional(double re, double re_tr);
double aeroi_cf_rough(double relative_roughness);
/* Prandtl's A of aeroi_cf_transitional for re_tr (0 for re_tr <= 0), and
 * the transitional Cf with it given: what a sweep computes once. */
double aeroi_transition_offset(double re_tr);
double aeroi_cf_transitional_with(double re, double re_tr, double offset);
/* The roughness terms of relative roughness eps / L. */
aero_drag_roughness aeroi_roughness(double relative_roughness);
/* The build-up's Cf from the smooth incompressible cf_smooth (transitional
 * or turbulent) at Reynolds number re: the larger of it and, above the
 * critical Reynolds number of the roughness r, the roughness-limited value,
 * each corrected for compressibility at mach. */
double aeroi_cf(double cf_smooth, double re, const aero_drag_roughness *r, double mach);

/* ---- Fin-body carry-over (carry_over.c) -------------------------------- */

double aeroi_k_tb(double r_over_sr, const aeroi_lookup_ctx *c);
double aeroi_k_bt(const aero_extended_setup *s, size_t i, double mach, double raw_cna,
                  const aeroi_lookup_ctx *c);
/* The carry-over's look-ups that take no Mach, into f (its radius, chord,
 * afterbody and r/(s+r) set). */
void aeroi_carry_over_prepare(aero_ext_fin *f);
double aeroi_carry_over_cp(const aero_extended_setup *s, size_t i, double mach,
                           const aeroi_lookup_ctx *c);

/* ---- Boat-tail (boattail.c) -------------------------------------------- */

void aeroi_boattail_prepare(const aero_vehicle *v, const aero_geometry *g, aero_extended_setup *s,
                            aero_diags *notes);
aero_ext_component aeroi_boattail_at_mach(const aero_extended_setup *s, double mach);
double aeroi_boattail_cn(const aero_extended_setup *s, double cn_alpha, const aeroi_angle *a);
/* The base diameter after any separation penalty of a steep boat-tail. */
double aeroi_base_diameter(const aero_vehicle *v, const aero_geometry *g);

/* ---- Transitions (transition.c) ---------------------------------------- */

aero_component_result aeroi_transition_barrowman(const aero_vehicle *v, const aero_geometry *g,
                                                 size_t body_index, aero_component_kind kind,
                                                 size_t index);
void aeroi_transitions_prepare(const aero_vehicle *v, const aero_geometry *g,
                               aero_extended_setup *s, aero_diags *notes);
aero_ext_component aeroi_transition_at_mach(const aero_extended_setup *s, size_t i);

/* ---- Section 8's tolerance bands, and the terms' helpers (terms.c) ------- */

#define AEROI_TOL_89008_CNA 0.10     /* forebody and viscous terms */
#define AEROI_TOL_89008_CP_L 0.05    /* of vehicle length */
#define AEROI_TOL_89014_CN 0.15      /* crossflow */
#define AEROI_TOL_87033_CNA 0.10     /* boat-tail; its CP band is unknown */
#define AEROI_TOL_FIN_CNA 0.15       /* ESDU 93034 and 90013 */
#define AEROI_TOL_FIN_CP_SUB 0.03    /* root chords, ESDU 95022 */
#define AEROI_TOL_FIN_CP_SUP 0.05    /* root chords, ESDU 90013 */

aero_ext_component aeroi_ext_term(aero_ext_kind k, size_t index, double cn, double cp,
                                  double tol_cn, double tol_cp);
/* A range note (code) when value lies outside [lo, hi]. */
void aeroi_range_note(aero_diags *notes, aero_code code, aero_part part, size_t index,
                      aero_field field, const char *source, const char *param, double value,
                      double lo, double hi);

#endif
