/* The paper's ESDU-based extension of Barrowman (sections 3 "Extending the
 * Barrowman results", 4 and 5): normal-force slopes and centres of pressure
 * per component at any Mach number, and normal force and CP at angle of attack
 * at low subsonic speed, with the tolerances of section 8. */
#ifndef AERO_EXTENDED_H
#define AERO_EXTENDED_H

#include <stdbool.h>
#include <stddef.h>
#include "aero/atmosphere.h"
#include "aero/barrowman.h"
#include "aero/case.h"
#include "aero/geometry.h"
#include "aero/diag.h"
#include "aero/vehicle.h"
#include "aero/export.h"

AERO_BEGIN_DECLS

typedef enum {
    AERO_EXT_FOREBODY,
    AERO_EXT_CROSSFLOW,
    AERO_EXT_VISCOUS_DISPLACEMENT,
    AERO_EXT_VISCOUS_FRICTION,
    AERO_EXT_FIN_SET,        /* index: fin set */
    AERO_EXT_CARRY_OVER,     /* index: fin set */
    AERO_EXT_BOATTAIL,
    AERO_EXT_TRANSITION      /* index: n-th transition that is not the boat-tail */
} aero_ext_kind;

#define AERO_MAX_EXT_COMPONENTS (4 + 2 * AERO_MAX_FIN_SETS + AERO_MAX_BODY)

/* Which fin model a fin set gets, and why. */
typedef enum { AERO_FIN_MODEL_ASPIRE, AERO_FIN_MODEL_GENERAL } aero_fin_model;

/* Tolerances on the Aspire planform for its ESDU tables to apply. */
#define AERO_ASPIRE_AR_TOLERANCE 0.05      /* relative, on aspect ratio */
#define AERO_ASPIRE_TAPER_TOLERANCE 0.05   /* absolute, on taper ratio */
#define AERO_ASPIRE_TE_SWEEP_DEG 2.0       /* trailing edge within this of unswept */

/* A look-up's place on one axis of one of the paper's tables, found once
 * in the setup for a look-up made at every Mach number or angle: the
 * interval [x[i], x[i+1]] holding the value and its fraction t there, and
 * the clamp to the axis [lo, hi] (reported at every use, as the look-up
 * itself reports it). ok is false for a NaN value: the look-up is NaN. */
typedef struct {
    bool ok;
    size_t i;
    double t;
    bool clamped;
    double input, lo, hi;
} aero_table_pos;

/* One fin set's Mach-independent quantities. */
typedef struct {
    aero_fin_model model;
    aero_planform_kind planform;  /* only a trapezoid can be the Aspire fin */
    int count;
    double area_ratio;        /* 2 A_fin / S_ref: re-reference of equ. 3.35 */
    double roll_factor;       /* (n/4) x fin-fin factor: the share of one ESDU fin pair */
    double r_over_sr;         /* r / (s + r) */
    double k_tb;              /* equ. 3.40 */
    double k_sum;             /* (1 + r/(s+r))^2, equ. 3.41 */
    double mach_star;         /* equ. 3.43 */
    double afterbody;         /* L_T of the K_B(T) graphs: fin TE to the aft end */
    double radius;            /* body radius at the fins */
    double root_chord, x_le;
    double aspect_ratio, taper, tan_le, cos_mid;
    double cp_sub, cp_centroid;   /* fractions of the root chord aft of the root LE */
    double tip_loss;          /* C_T^2 / (4 A): supersonic tip-cone loss x beta */
    double wedge_base;        /* t s / A for a wedge section (its mean face slope), else 0 */
    double attached_root;     /* share of the root chord over attached body flow (1 paper) */
    double xbt_mach1;         /* the subsonic X_B(T)/C_R table at Mach 1 */
    /* The general model's transonic bridge: it ends at bridge_end (the
     * start of linear theory) and matches the values y and slopes d of
     * both ends, all fixed by the planform. */
    double bridge_end, bridge_y0, bridge_d0, bridge_y1, bridge_d1;
    double cna_alpha_mach;    /* the general model's CN_alpha0 at the angle block's Mach */
    double cp_alpha0;         /* the fin CP table at that Mach and zero angle */
    aero_table_pos kbt_d_cr;  /* d/C_R on the K_B(T) graphs */
    aero_table_pos xbt_ratio; /* r/(s+r) on the subsonic X_B(T)/C_R table */
    /* X_B(T)/C_R of tables B and C, and of table A at its first Mach: the
     * same at every Mach between 1 and table A's */
    double xbt_b, xbt_c, xbt_a_start;
} aero_ext_fin;

/* Vehicle-dependent, Mach-independent quantities; aero_extended_prepare()
 * fills it once, the per-Mach and per-angle functions only read it. */
typedef struct {
    double length, d, area;       /* vehicle length, reference diameter and area */
    double nose_fineness;         /* L_N / d_nose */
    double nose_diameter;         /* d_nose */
    bool nose_tangent_ogive;
    double nose_barrowman_cp;     /* Barrowman's nose CP (metres), for other shapes */
    double nose_area_ratio;       /* (d_nose / d)^2 */
    double nose_cp_mach0;         /* the forebody CP table at Mach 0, calibres */
    /* L_N/d on the forebody tables, and Mach 0 on the CP table's */
    aero_table_pos fineness_cna, fineness_cp, cp_mach0;
    /* On the fin CP tables: zero angle on the one for every Mach; the angle
     * block's Mach and zero angle on the low-Mach one */
    aero_table_pos fin_cp_alpha0, fin_cp_low_mach, fin_cp_low_alpha0;
    double c_pl, c_cl, c_pf, c_cf;/* planform coefficients, 3.18-3.31 */
    double crossflow_cp;          /* (L/2) C_CL, 3.28 */
    bool has_boattail;
    size_t boattail_body;
    double boattail_lt_d;         /* L_T / d */
    double boattail_ratio;        /* d_R / d */
    double boattail_cp;           /* 3.14 */
    double boattail_cdc;          /* C_DC of 5.6 */
    double boattail_fore_ratio;   /* its fore diameter / d */
    size_t n_transitions;         /* mid-body transitions (not the boat-tail) */
    size_t transition_body[AERO_MAX_BODY];
    aero_component_result transition[AERO_MAX_BODY];   /* Barrowman 3.10 / 3.14 */
    size_t n_fin_sets;
    aero_ext_fin fins[AERO_MAX_FIN_SETS];
    double alpha_mach;            /* Mach of the angle-of-attack block */
    aero_variant variant;         /* corrected, or the paper's as written */
    aero_air air;                 /* the atmosphere at the requested altitude */
} aero_extended_setup;

typedef struct {
    aero_ext_kind kind;
    size_t index;
    double cn_alpha;              /* per radian on the reference area */
    double cp;                    /* metres from the nose tip */
    double cn_alpha_tolerance;    /* relative (0.10 = +-10 %) */
    double cp_tolerance;          /* metres; (double)NAN where the paper gives none */
} aero_ext_component;

/* All of the extended method at one Mach number. */
typedef struct {
    double mach;
    double reynolds;              /* body-length Reynolds number */
    size_t n;
    aero_ext_component c[AERO_MAX_EXT_COMPONENTS];
    double cn_alpha, cp;          /* equ. 4.8 with 5.7 */
    double cn_alpha_tolerance;    /* relative, worst case over the components */
    double cp_tolerance;          /* metres, worst case */
    double cn_alpha_inviscid, cp_inviscid;   /* without the viscous terms (section 4) */
    double k_bt[AERO_MAX_FIN_SETS];
    aero_margin margin, margin_burnout, margin_inviscid;
} aero_extended_point;

/* One component's normal force at an angle of attack. */
typedef struct {
    aero_ext_kind kind;
    size_t index;
    double cn;                    /* C_N on the reference area */
    double cp;                    /* metres from the nose tip */
} aero_alpha_component;

/* The normal force at one angle of attack (low subsonic). */
typedef struct {
    double alpha;                 /* radians */
    size_t n;
    aero_alpha_component c[AERO_MAX_EXT_COMPONENTS];
    double cn, cp;
    aero_margin margin, margin_burnout;
} aero_extended_alpha_point;

/* Prepares a validated vehicle with its geometry: the atmosphere at altitude
 * (metres), and the Mach of the angle-of-attack block (<= 0.5, where the
 * paper's data lie). Vehicle-level applicability notes go into notes. */
AERO_API aero_status aero_extended_prepare(const aero_prepared *p, aero_extended_setup *setup,
                                           aero_diags *diags);

/* Every component at Mach number mach (0..10). */
AERO_API aero_status aero_extended_at_mach(const aero_extended_setup *s, const aero_prepared *p,
                                           double mach, aero_extended_point *out,
                                           aero_diags *diags);

/* Normal force and CP at angle of attack alpha (radians, |alpha| <= pi/2)
 * at s->alpha_mach; base is aero_extended_at_mach()'s result at that Mach
 * (computed once for the whole angle sweep). AERO_E_ARG if it is not. */
AERO_API aero_status aero_extended_at_alpha(const aero_extended_setup *s, const aero_prepared *p,
                                            const aero_extended_point *base, double alpha,
                                            aero_extended_alpha_point *out, aero_diags *diags);

AERO_END_DECLS

#endif
