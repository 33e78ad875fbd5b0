/* Drag (paper section 6): the paper's generic curves and a component
 * build-up (skin friction, form, base, wave, excrescence) at any Mach number,
 * power off and power on. Coefficients on the reference area. */
#ifndef AERO_DRAG_H
#define AERO_DRAG_H

#include <stdbool.h>
#include "aero/atmosphere.h"
#include "aero/case.h"
#include "aero/geometry.h"
#include "aero/diag.h"
#include "aero/vehicle.h"
#include "aero/export.h"

AERO_BEGIN_DECLS

/* A surface's roughness over its Reynolds length, which no Mach number
 * changes: prepared once, so a sweep's points take none of its powers. */
typedef struct {
    double relative;     /* roughness / length; 0 for a smooth surface */
    double critical_re;  /* 51 (eps/L)^-1.039: hydraulically smooth up to it */
    double cf_rough;     /* the fully rough friction 0.032 (eps/L)^0.2 */
} aero_drag_roughness;

/* Vehicle-dependent quantities, filled once by aero_drag_prepare(). */
typedef struct {
    aero_drag_input in;
    double length, area;          /* vehicle length, reference area */
    double nose_wetted, body_wetted;   /* body_wetted includes the nose */
    double fineness;              /* L / d */
    double body_form_factor;      /* 60/f^3 + f/400 of that fineness */
    aero_drag_roughness body_roughness;
    double transition_offset;     /* Prandtl's A at the transition Reynolds number */
    double base_area;             /* aft end, after any separation penalty */
    double nozzle_area;
    double nose_half_angle;       /* equivalent cone atan(R / L_N) */
    double nose_area;             /* the nose's base area */
    size_t n_fin_sets;
    struct aero_drag_fin {
        double wetted;            /* both faces of every fin */
        double mac;               /* Reynolds length */
        double t_c;               /* thickness / mean aerodynamic chord */
        double form_factor;       /* 2 t/c + 60 (t/c)^4 */
        aero_drag_roughness roughness;   /* over the mean aerodynamic chord */
        double le_area;           /* frontal area of the leading edges (span x thickness x n) */
        double te_area;           /* blunt trailing edges (square and rounded sections) */
        double cos2_le;           /* cos^2 of the leading-edge sweep */
        double planform;          /* n x A */
        aero_fin_section section;
    } fins[AERO_MAX_FIN_SETS];
} aero_drag_setup;

typedef struct {
    double mach;
    double reynolds;              /* body length */
    double x_transition; /* nose tip to transition, m; (double)NAN when turbulent from the nose */
    double skin_friction, form, base, wave, excrescence;
    double total; /* the build-up for the requested power state */
    double generic_off, generic_on;
    double excrescence_fraction; /* the allowance applied (0.10 / 0.20 / 0.15) */
} aero_drag_point;

/* Prepares a validated vehicle with its geometry. Notes (notes may be NULL):
 * missing fin thicknesses, the nose wave-drag model, the paper's caution
 * that flown drag runs higher. */
AERO_API aero_status aero_drag_prepare(const aero_prepared *p, aero_drag_setup *s,
                                       aero_diags *diags);

/* The build-up and the generic curves at one Mach number (0..10) in air. */
AERO_API aero_status aero_drag_at_mach(const aero_drag_setup *s, const aero_air *air, double mach,
                                       aero_drag_point *out);

/* Where the build-up lies far above the paper's generic curve for the power
 * state (over 1.5 times, up to Mach 0.8 where the curves are flat), a
 * DRAG_ABOVE_GENERIC warning at the worst Mach naming the largest term and
 * its share: why a small rocket's build-up runs high. */
AERO_API void aero_drag_explain(const aero_drag_setup *s, const aero_drag_point *pts, size_t n,
                                aero_diags *diags);

/* The calibration factor that makes the build-up give cd_measured at mach. */
AERO_API aero_status aero_drag_calibration(const aero_drag_setup *s, const aero_air *air,
                                           double mach, double cd_measured, double *factor);

AERO_END_DECLS

#endif
