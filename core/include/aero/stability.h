/* Stability over the flight envelope (paper sections 3.2, 4 and 7): static
 * margins vs Mach from both methods and vs angle of attack, at every CG
 * position; the suggested margins of the paper's table (its Ref. 5) applied
 * to a flight profile; the one-calibre minimum; the transonic loss; the gust
 * angle at rail exit (3.2); the corrective and damping moments (4.2, 4.9,
 * 4.19, 4.20); natural frequency, damping ratio and the wavelength of yaw
 * (section 7); a verdict with every reason.
 *
 * Pure functions over the other methods' results: no I/O, no allocation.
 * The findings name their input (a vehicle field, a flight or launch field,
 * the Mach or angle list) so the caller can point at it; the caller words
 * them. SI units throughout (metres, m/s, kg, radians unless _deg). */
#ifndef AERO_STABILITY_H
#define AERO_STABILITY_H

#include <stdbool.h>
#include <stddef.h>
#include "aero/barrowman.h"
#include "aero/case.h"
#include "aero/extended.h"
#include "aero/geometry.h"
#include "aero/diag.h"
#include "aero/status.h"
#include "aero/vehicle.h"
#include "aero/export.h"

AERO_BEGIN_DECLS

/* ---- The suggested-margin table (section 4, from the paper's Ref. 5) ---- */

typedef struct {
    double lo, hi;            /* calibres; lo == hi where the table gives one value */
} aero_margin_range;

/* The table's suggested margin for a profile and stage (1 or 2): calm
 * 1.0-1.5 / 1.0, windy 1.5-2.0 / 1.0, jetstream 2.0 / 2.0, transonic 2.0 /
 * 2.0. Any stage other than 2 reads the first-stage column. */
AERO_API aero_margin_range aero_suggested_margin(aero_profile p, int stage);
/* "calm", "windy", "jetstream", "transonic"; "unknown" otherwise. */
AERO_API const char *aero_profile_name(aero_profile p);

struct aero_uncertainty_summary; /* aero/uncertainty.h */
struct aero_unc_point;

/* The other methods' results the analysis reads. mach[] and alpha[] may be
 * empty (n = 0); alpha[] are at setup->alpha_mach. */
typedef struct {
    const aero_prepared *prepared;  /* the vehicle, flight and thresholds */
    const aero_barrowman_result *barrowman;
    const aero_extended_setup *setup;
    const aero_extended_point *mach;
    size_t n_mach;
    const aero_extended_alpha_point *alpha;
    size_t n_alpha;
    /* Caller-owned room for every CG's margins (aero_stability_cg_count()
     * CGs), or NULL: n_mach x n_cg margins over the Mach sweep and n_alpha x
     * n_cg margins in calibres over the angles. */
    aero_margin *mach_margins;
    double *alpha_margins;
} aero_stability_input;

/* The number of CG positions the analysis of p looks at: the launch CG, the
 * burnout CG and the flight's positions that are given. */
AERO_API size_t aero_stability_cg_count(const aero_prepared *p);

/* ---- Results ---------------------------------------------------------- */

typedef enum { AERO_VERDICT_PASS, AERO_VERDICT_WARN, AERO_VERDICT_FAIL } aero_verdict;
/* "pass", "warn", "fail". */
AERO_API const char *aero_verdict_name(aero_verdict v);

typedef enum {
    AERO_CG_LAUNCH,           /* vehicle.mass.cg */
    AERO_CG_BURNOUT,          /* vehicle.mass.cg_burnout */
    AERO_CG_POSITION          /* flight.cg_positions[index] */
} aero_cg_kind;

/* Margins at one CG position. */
typedef struct {
    aero_cg_kind kind;
    size_t index;
    double x;                       /* nose tip to CG */
    aero_margin barrowman;          /* Mach-independent (technically Mach 0) */
    const aero_margin *mach_margins;  /* the extended method's at each Mach, or NULL */
    const double *alpha_margins;    /* calibres at each angle of the alpha block, or NULL */
    bool has_mach;                  /* the Mach envelope holds points */
    aero_margin ext_min, ext_max;   /* extended, over the envelope */
    double ext_min_mach, ext_max_mach;
    aero_margin min;                /* the lower of both methods */
    aero_method min_method;
    double min_mach;                /* 0 for Barrowman */
    /* Transonic loss: the largest margin before Mach 0.8 less the smallest
     * in 0.8..1.2 (negative: the margin grows through the zone); both sides
     * of the envelope must hold points. */
    bool has_transonic;
    double subsonic_max, subsonic_max_mach;
    double transonic_min, transonic_min_mach;
    double transonic_loss;
    /* Margin vs angle of attack (low subsonic, the alpha block); the angles
     * are |alpha| (the method is symmetric in alpha). The crossings are the
     * first angles, by linear interpolation between the points in increasing
     * angle, where the margin falls to the threshold; absent if it never does
     * within the points (the first point, if it is already at or below). */
    bool has_alpha;
    double alpha_min_margin, alpha_min_at_deg;
    bool has_alpha_at_min_margin;
    double alpha_at_min_margin_deg;
    bool has_alpha_at_recommended;
    double alpha_at_recommended_deg;
    bool has_alpha_at_zero;
    double alpha_at_zero_deg;
    bool has_gust_margin;           /* the margin at the gust angle, interpolated */
    double gust_margin;
} aero_cg_stability;

typedef struct {
    int stage;
    bool applies[AERO_PROFILE_COUNT];   /* calm always; declared; derived */
    bool declared[AERO_PROFILE_COUNT];
    bool derived[AERO_PROFILE_COUNT];   /* implied by wind, peak altitude, peak Mach */
    aero_profile governing;             /* the applicable row with the largest margin */
    aero_margin_range table;            /* its row */
    double length_calibers;
    bool slender;
    double addition;                    /* AERO_STAB_SLENDER_ADDITION or 0 */
    double recommended;                 /* table.lo + addition, or the override */
    double recommended_hi;              /* table.hi + addition, or the override */
    bool overridden;
} aero_stab_recommendation;

typedef struct {
    bool has_angle;                 /* gust and rail-exit speeds known */
    double gust_speed, rail_exit_speed;
    double angle_deg;               /* atan(U / V), equ. 3.2 */
    bool has_min_rail_exit_speed;   /* a gust speed is known */
    double min_rail_exit_speed;     /* U / tan(limit) */
    bool has_margin;
    double margin;                  /* the lowest over the CG positions */
    size_t margin_cg;
} aero_stab_gust;

typedef enum {
    AERO_SPEED_DAMPING_SPEED,       /* flight.damping_speed */
    AERO_SPEED_RAIL_EXIT,           /* launch.rail_exit_speed */
    AERO_SPEED_ALPHA_MACH           /* the alpha block's Mach at the altitude */
} aero_speed_source;

/* One lift term of the damping sums: a component's CN_alpha at its CP. */
typedef struct {
    double cn_alpha;                /* per radian */
    double cp;                      /* nose tip to CP */
} aero_lift_term;

typedef struct {
    aero_ext_kind kind;             /* set by aero_stability_analyze (the extended */
    size_t index;                   /* method's components); 0 from aero_damping_compute */
    double cn_alpha, cp;
    double arm;                     /* cp - cg: aft positive */
    double corrective;              /* its share of C1, N m / rad */
    double damping;                 /* its share of C2A, N m s / rad */
} aero_damping_term;

/* The single-plane pitch oscillation about the CG. Sign convention of 4.2:
 * CM_CG = -sum CN_i (x_i - x_cg) / d, so cm_alpha < 0 restores. */
typedef struct {
    bool valid;
    double speed;                   /* V, m/s */
    double guarded_speed;           /* max(V, 1.0): the V of the angles 4.9 */
    double mach, density;
    aero_speed_source source;
    double cg;
    double d, area;
    double cn_alpha;                /* sum CN_alpha_i */
    double cm_alpha;                /* per radian, 4.2 */
    double dynamic_pressure;        /* 1/2 rho V^2 */
    /* C1 = q S d (-cm_alpha) = q S sum CN_alpha_i (x_i - x_cg), N m / rad:
     * the corrective (restoring) moment per radian (4.2, 4.3). */
    double corrective_moment;
    /* C2A = CH / theta_dot = 1/2 rho V^2 S sum CN_alpha_i l_i^2 / max(V, 1),
     * N m s / rad: 4.19 with the angles of 4.9; 4.20 when V >= 1. */
    double damping_moment;
    size_t n_terms;
    aero_damping_term terms[AERO_MAX_EXT_COMPONENTS];
    bool has_inertia;
    double inertia;                 /* kg m^2 about the CG */
    bool oscillates;                /* cm_alpha < 0 and V > 0 */
    double natural_frequency;       /* omega = sqrt(C1 / I), rad/s */
    double natural_frequency_hz;    /* omega / (2 pi) */
    double damping_ratio;           /* zeta = C2A / (2 sqrt(I C1)) */
    bool has_wavelength;            /* cm_alpha < 0 */
    double wavelength;              /* sigma = 2 pi sqrt(I / (1/2 rho S d (-cm_alpha))), m */
} aero_damping;

typedef struct {
    aero_verdict verdict;
    aero_stability_limits limits;   /* as applied */
    bool has_margin;                /* at least one CG */
    aero_margin min;                /* the governing minimum over CGs and methods */
    aero_method min_method;
    double min_mach;
    size_t min_cg;
    aero_stab_recommendation rec;
    bool has_peak_mach;
    double peak_mach;
    size_t n_envelope;              /* Mach points inside the envelope */
    double max_mach;                /* the largest Mach of the sweep (0 if none) */
    size_t n_cg;
    aero_cg_stability cg[AERO_STAB_MAX_CG];
    aero_stab_gust gust;
    aero_damping damping;
    /* The margin the thresholds applied to: the uncertainty's worst case
     * (or its nominal minimum, limits.nominal_margin) at point used_point
     * of it, or min.calibers without an uncertainty. */
    bool has_uncertainty;
    double margin_used;
    size_t used_point;
} aero_stability_result;

/* The suggested margin for p's flight and thresholds (section 4): what
 * aero_stability_analyze reports as rec. */
AERO_API aero_stab_recommendation aero_stability_recommend(const aero_prepared *p);

/* Runs every rule, adding each finding (a reason of the verdict) to diags
 * (which may be NULL), errors first. AERO_E_ARG for a NULL pointer or an input whose vehicle,
 * geometry, Barrowman result or setup is missing, or limits that are not
 * finite; otherwise AERO_OK (a vehicle without a CG gets a NO_CG finding
 * and the verdict fail). The damping block evaluates the extended method
 * once more, at the damping speed's Mach. */
AERO_API aero_status aero_stability_analyze(const aero_stability_input *in,
                                            aero_stability_result *out, aero_diags *diags);

/* The same with the margins' uncertainty over Barrowman's point and the
 * envelope's (aero_uncertainty_linear or _bands on the same results, with
 * aero_stability_recommend's margin as threshold; points as they gave
 * them): the margin rules apply the thresholds to its lowest worst-case
 * margin, or to its lowest nominal one with limits.nominal_margin
 * (aero_uncertainty_verdict), and their findings name that point. NULL
 * uncertainty: aero_stability_analyze. */
AERO_API aero_status aero_stability_analyze_uncertain(const aero_stability_input *in,
                                                      const struct aero_uncertainty_summary *u,
                                                      const struct aero_unc_point *points,
                                                      aero_stability_result *out,
                                                      aero_diags *diags);

/* ---- The formulas, exposed for the tests and other callers ------------ */

/* Gust angle atan(U / V) in degrees (equ. 3.2); 90 when V is 0. */
AERO_API double aero_gust_angle_deg(double gust_speed, double vehicle_speed);
/* The smallest rail-exit speed keeping the gust angle at or under
 * limit_deg: U / tan(limit). */
AERO_API double aero_min_rail_exit_speed(double gust_speed, double limit_deg);

/* The first angle (degrees, >= 0, taken as |alpha_deg[i]|, in increasing
 * order) at which margin[] falls to threshold, by linear interpolation;
 * false if it never does. The first angle itself when its margin is already
 * at or below. */
AERO_API bool aero_margin_crossing(const double *alpha_deg, const double *margin, size_t n,
                                   double threshold, double *out_deg);
/* margin[] at angle alpha_deg (>= 0) by linear interpolation over
 * |alpha_deg[i]|; false when alpha_deg lies beyond the largest angle. Below
 * the smallest angle the smallest angle's margin is used. */
AERO_API bool aero_margin_at_angle(const double *alpha_deg, const double *margin, size_t n,
                                   double at_deg, double *out);

/* The damping block from lift terms about a CG (d reference diameter, area
 * reference area, density kg/m^3, speed m/s >= 0). inertia <= 0 or
 * has_inertia false: no frequency, ratio or wavelength. AERO_E_ARG for NULL
 * pointers, n over AERO_MAX_EXT_COMPONENTS, or values not finite/positive. */
AERO_API aero_status aero_damping_compute(const aero_lift_term *terms, size_t n, double cg,
                                          double d, double area, double density, double speed,
                                          bool has_inertia, double inertia, aero_damping *out);

AERO_END_DECLS

#endif
