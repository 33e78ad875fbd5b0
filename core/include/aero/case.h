/* The analysis case: everything one analysis needs (the vehicle, its
 * surface and fittings, the conditions, the launch and flight, the verdict's
 * thresholds), SI inside. aero_case_defaults() fills what a caller may leave
 * out; aero_case_prepare() validates the whole case once, against every
 * limit and physical rule, into the prepared form every method takes. The
 * limits below are the only copy of each; callers read them from here. */
#ifndef AERO_CASE_H
#define AERO_CASE_H

#include <stdbool.h>
#include <stddef.h>
#include "aero/atmosphere.h"
#include "aero/diag.h"
#include "aero/export.h"
#include "aero/geometry.h"
#include "aero/status.h"
#include "aero/vehicle.h"

AERO_BEGIN_DECLS

/* ---- Thresholds and their sources ------------------------------------ */

/* "One calibre of Barrowman static stability has been found from trial and
 * error to be a good minimum margin" (section 4, "One calibre"). */
#define AERO_STAB_MIN_MARGIN 1.0
/* Margin above which the vehicle weathercocks into the wind: aerod's
 * default, not the paper's (docs/method-notes.md §7.2), configurable, 3
 * calibres; reported as info. */
#define AERO_STAB_WEATHERCOCK 3.0
/* "Very long, slender vehicle: add 1.0" (the table of section 4). The paper
 * gives no number for "very long"; aerod calls a vehicle slender above 20
 * calibres of length: the top of ESDU 89008's cylinder range (10 to 20
 * calibres of cylinder) and just short of the end of ESDU 89014's range of
 * vehicle lengths (6 to 22.3 calibres, section 8), past which the crossflow
 * lift that grows with L/d, and body bending, leave the data behind. */
#define AERO_STAB_SLENDER_CALIBERS 20.0
#define AERO_STAB_SLENDER_ADDITION 1.0
/* Gust angle above which Barrowman's small-angle assumption fails and the
 * launcher is too short (section 3, equ. 3.2; docs/method-notes.md §7.2): 5 degrees. */
#define AERO_STAB_GUST_LIMIT_DEG 5.0
/* Mean wind from which a flight counts as "windy": Beaufort force 3 (gentle
 * breeze, 3.4 m/s and up; leaves and twigs in constant motion). */
#define AERO_STAB_WINDY_WIND_SPEED 3.4
/* Peak altitude from which a flight "encounters the jetstream": jet streams
 * blow near the tropopause, 9 to 16 km up. */
#define AERO_STAB_JETSTREAM_ALTITUDE 9000.0
/* The transonic zone of the paper: 0.8 < Mach < 1.2 (section 6, and the
 * ESDU 89008 caveat of section 8). */
#define AERO_STAB_TRANSONIC_LO 0.8
#define AERO_STAB_TRANSONIC_HI 1.2
/* A transonic loss of this many calibres or more is a warning ("a large part
 * of one calibre can vanish here", section 4); a smaller loss is info. */
#define AERO_STAB_TRANSONIC_LOSS_WARNING 0.5
/* The guard of equ. 4.9: V is limited to >= 1.0 m/s in the damping angles. */
#define AERO_STAB_DAMPING_MIN_SPEED 1.0
/* Fin sets outside the data: the fin lift vs angle and the CP shift with
 * angle are the Aspire fin's (aspect ratio 2.029) applied to every planform;
 * outside a factor of about two of it (1.0 to 4.0) a planform's own
 * non-linear lift (leading-edge vortex lift at low aspect ratio, earlier
 * stall at high) differs markedly from that shape. The ESDU fin sheets
 * (93034, 90013) are for thin wings; thin-wing theory is taken to hold up
 * to 10 % thickness over the mean aerodynamic chord. */
#define AERO_STAB_FIN_AR_LO 1.0
#define AERO_STAB_FIN_AR_HI 4.0
#define AERO_STAB_FIN_THICKNESS_RATIO 0.10
/* "For slope of boat-tail angles greater than about 10 degrees, the flow
 * separates" (section 8, ESDU 87033). */
#define AERO_STAB_BOATTAIL_SEPARATION_DEG 10.0

#define AERO_MAX_CG_POSITIONS 32
#define AERO_STAB_MAX_CG (2 + AERO_MAX_CG_POSITIONS)

/* The flight profiles of the suggested-margin table (section 4). */
typedef enum {
    AERO_PROFILE_CALM,        /* "Dead calm" */
    AERO_PROFILE_WINDY,       /* "Windy" */
    AERO_PROFILE_JETSTREAM,   /* "Encounters the Jetstream" */
    AERO_PROFILE_TRANSONIC,   /* "Goes transonic" */
    AERO_PROFILE_COUNT
} aero_profile;

/* ---- The flight and the verdict's thresholds ---------------------------- */

/* The flight the vehicle is checked for. */
typedef struct {
    bool has_profile;
    aero_profile profile;      /* declared; rows implied by the numbers below are added */
    int stage;                 /* 1 or 2 */
    bool has_peak_mach;
    double peak_mach;          /* limits the Mach envelope; >= 0.8 adds "transonic" */
    bool has_peak_altitude;
    double peak_altitude;      /* m; >= the jetstream altitude adds "jetstream" */
    bool has_wind_speed;
    double wind_speed;         /* m/s, the mean wind at the pad; adds "windy" */
    bool has_gust_speed;
    double gust_speed;         /* m/s, U of equ. 3.2 (default: the wind speed) */
    bool has_rail_exit_speed;
    double rail_exit_speed;    /* m/s, V of equ. 3.2 */
    bool has_damping_speed;
    double damping_speed;      /* m/s (default: the rail-exit speed, else alpha_mach) */
    size_t n_cg_positions;
    double cg_positions[AERO_MAX_CG_POSITIONS];   /* CG over the burn, nose tip to CG */
} aero_flight;

/* The thresholds of the verdict. */
typedef struct {
    double min_margin;              /* calibres: below it the vehicle fails */
    bool has_recommended_margin;    /* replaces the table's suggested margin */
    double recommended_margin;
    double weathercock;             /* calibres: above it, info */
    double slender_calibers;        /* L/d above which the table adds 1.0 */
    double gust_limit_deg;
    double windy_wind_speed;        /* m/s */
    double jetstream_altitude;      /* m */
    /* The margin thresholds apply to the nominal margin instead of the
     * worst case (nominal less its band, aero/uncertainty.h). */
    bool nominal_margin;
} aero_stability_limits;

/* The defaults above; a flight with stage 1 and nothing else. */
AERO_API aero_stability_limits aero_stability_default_limits(void);
AERO_API aero_flight aero_flight_default(void);

/* ---- Drag inputs ------------------------------------------------------- */

typedef enum { AERO_POWER_OFF, AERO_POWER_ON } aero_power;

/* What drag needs beyond the geometry. */
typedef struct {
    double roughness;             /* equivalent sand-grain height, m; 0 = smooth */
    aero_power power;
    bool has_nozzle;
    double nozzle_exit_diameter;  /* power-on: the jet fills this part of the base */
    bool has_launch_lug;
    double lug_length, lug_outer_diameter, lug_inner_diameter;
    int rail_buttons;             /* count; 0 = none */
    double button_diameter, button_height;
    double transition_reynolds;   /* laminar up to this Re_x */
    bool has_excrescence_allowance;   /* else the paper's 10/20/15 % schedule */
    double excrescence_allowance;     /* fraction of the friction, form and wave drag */
} aero_drag_input;

/* ---- Limits of the inputs, SI ------------------------------------------ */

/* Any length: far past any rocket, and it keeps every product of lengths
 * finite. Lengths may be given negative; the rules say which must be > 0. */
#define AERO_LIMIT_LENGTH 1e4
/* The smallest length that must be > 0 (a diameter, a chord, a span, a
 * thickness): 10 micrometres, thinner than any fin, tube wall or coat of
 * paint, and it keeps every ratio of lengths (at most 1e9) and its powers
 * finite (a span of 1e-300 m made the fin formulas overflow). */
#define AERO_LIMIT_LENGTH_MIN 1e-5
/* Shape parameters, masses and inertias: a guard against absurd numbers;
 * the physical rules (aero_validate) are stricter. */
#define AERO_LIMIT_SHAPE_PARAMETER 1e6
#define AERO_LIMIT_MASS 1e9                 /* kg */
#define AERO_LIMIT_PITCH_INERTIA 1e12       /* kg m^2 */
/* A fin's leading-edge sweep: +-90 degrees is an infinitely long edge. */
#define AERO_LIMIT_SWEEP_ANGLE_DEG 89.0
/* A free-form fin's outline: a polygon has at least three vertices (the
 * root leading edge, one point above the root, the root trailing edge); at
 * most AERO_MAX_FIN_POINTS (aero/vehicle.h), the storage. Each coordinate
 * is a length (AERO_LIMIT_LENGTH). */
#define AERO_LIMIT_FIN_POINTS_MIN 3
/* Surface roughness: 10 mm, beyond any finish (Niskanen table 3.2 ends at
 * 0.5 mm for a rough surface). */
#define AERO_LIMIT_ROUGHNESS 0.01
/* Launch lug and rail buttons. */
#define AERO_LIMIT_LUG_LENGTH 10.0
#define AERO_LIMIT_LUG_DIAMETER 1.0
#define AERO_LIMIT_RAIL_BUTTONS 16
#define AERO_LIMIT_BUTTON_SIZE 0.2
/* ---- Rules relating one part to the vehicle ---------------------------- */

/* Errors (the part cannot be built on the vehicle):
 * - a trapezoid's sweep length steeper than AERO_LIMIT_SWEEP_ANGLE_DEG for
 *   its span, the limit a sweep angle has;
 * - fins around one station: at most AERO_MAX_FINS in all, as in one set;
 *   the fin-fin interference data end at 8 fins (Niskanen, OpenRocket
 *   technical documentation, table 3.3) and sets whose root chords overlap
 *   share the body's circumference there;
 * - a fin reaching beyond the nose tip or the aft end by more than the
 *   vehicle's length (AERO_LIMIT_FIN_OVERHANG_LENGTHS): tips aft of the
 *   base are common, a fin mostly outside the vehicle is none;
 * - a launch lug longer than the body it lies along (nose excluded), and
 *   rail buttons whose diameters, in their row along the rail, add up to
 *   more than that body. */
#define AERO_LIMIT_FIN_OVERHANG_LENGTHS 1.0
/* Warnings (possible, but no rocket's; the analysis runs):
 * - fin sets whose root chords overlap: taken as interleaved, each set's
 *   lift computed alone, without the interference between the sets;
 * - a fin semi-span longer than the vehicle (AERO_PLAUSIBLE_FIN_SPAN_LENGTHS);
 * - a launch lug's outer diameter, or a rail button's diameter or height,
 *   over the body's largest diameter (AERO_PLAUSIBLE_GUIDE_DIAMETERS): a
 *   launch guide is a small fitting sized to the launcher, a lug to a rod of
 *   1/8 to 1/2 inch, a button to the slot of a 1010 or 1515 rail (1 or 1.5
 *   inch profiles), and the excrescence drag model (a cylinder in
 *   crossflow, CD 1.2, Hoerner ch. 3) is that of a small protuberance;
 * - a roughness height over 1/30 of the body's largest diameter
 *   (AERO_PLAUSIBLE_ROUGHNESS_DIAMETERS): Nikuradse's sand-grain
 *   experiments, on which the equivalent sand-grain roughness rests, span
 *   k/r = 1/507 to 1/15 (J. Nikuradse, "Stromungsgesetze in rauhen Rohren",
 *   VDI-Forschungsheft 361, 1933; NACA TM 1292); a coarser "roughness" is
 *   a change of the body's shape, not a finish. */
#define AERO_PLAUSIBLE_FIN_SPAN_LENGTHS 1.0
#define AERO_PLAUSIBLE_GUIDE_DIAMETERS 1.0
#define AERO_PLAUSIBLE_ROUGHNESS_DIAMETERS (1.0 / 30.0)

/* Mach 0 to 10: the paper's tables stop at Mach 6 and the methods warn past
 * the data; beyond 10 the model (no real-gas effects) is meaningless. */
#define AERO_LIMIT_MACH 10.0
/* Angles of attack, degrees. */
#define AERO_LIMIT_ALPHA_DEG 90.0
/* The paper's angle-of-attack data are low subsonic: Mach <= 0.5. */
#define AERO_LIMIT_ALPHA_MACH 0.5
/* Transition Reynolds number: the paper has transition between Re 1e5 and
 * 1e6; a decade more either way is allowed. */
#define AERO_LIMIT_TRANSITION_RE_LO 1e4
#define AERO_LIMIT_TRANSITION_RE_HI 1e7
/* The excrescence allowance as a fraction: up to the drag it is added to. */
#define AERO_LIMIT_EXCRESCENCE 1.0
/* Drag calibration. */
#define AERO_LIMIT_CALIBRATION_FACTOR_LO 0.1
#define AERO_LIMIT_CALIBRATION_FACTOR_HI 10.0
#define AERO_LIMIT_CALIBRATION_CD_LO 0.01
#define AERO_LIMIT_CALIBRATION_CD_HI 10.0
/* Launch speeds, m/s: wind and gusts to hurricane force, rail exit to any
 * amateur vehicle's. */
#define AERO_LIMIT_WIND_SPEED 100.0
#define AERO_LIMIT_RAIL_EXIT_SPEED 3000.0
/* The least rail-exit and damping speed: equ. 4.9's own guard (V >= 1 m/s,
 * AERO_STAB_DAMPING_MIN_SPEED); a speed of 1e-300 m/s made the restoring
 * and damping moments underflow to 0/0. */
#define AERO_LIMIT_SPEED_MIN AERO_STAB_DAMPING_MIN_SPEED
/* Flight: peak altitude in metres (only compared with the jetstream's). */
#define AERO_LIMIT_PEAK_ALTITUDE 1e6
/* Margins in calibres, and the slender-vehicle length in calibres. */
#define AERO_LIMIT_MARGIN 100.0
#define AERO_LIMIT_SLENDER_CALIBERS 1000.0
#define AERO_LIMIT_GUST_LIMIT_DEG 89.0
#define AERO_LIMIT_DAMPING_SPEED 3000.0

/* ---- Defaults ----------------------------------------------------------- */

/* The angle-of-attack block's Mach: inside the paper's low-subsonic data. */
#define AERO_DEFAULT_ALPHA_MACH 0.3
/* Transition Reynolds number: the paper's drag assumptions, Re_x of about 1e6. */
#define AERO_DEFAULT_TRANSITION_RE 1e6
/* Without a sweep: Mach 0.1 to 2.0 by 0.1 and 0 to 10 degrees by 2, the range
 * most vehicles fly and the paper's angle data cover. */
#define AERO_DEFAULT_MACH_POINTS 20
#define AERO_DEFAULT_ALPHA_POINTS 6

/* ---- The case ----------------------------------------------------------- */

/* Named surface finishes. */
typedef enum {
    AERO_FINISH_POLISHED,
    AERO_FINISH_SMOOTH_PAINT,
    AERO_FINISH_PAINT,            /* the default: a regular paint job */
    AERO_FINISH_UNFINISHED,
    AERO_FINISH_ROUGH,
    AERO_FINISH_COUNT
} aero_finish;

/* The equivalent sand-grain roughness height of a finish, metres. */
AERO_API double aero_finish_roughness(aero_finish f);

/* The vehicle's surface and the fittings that add drag. */
typedef struct {
    bool has_finish;
    aero_finish finish;
    bool has_roughness;           /* a roughness height instead of a finish */
    double roughness;
    bool has_nozzle;
    double nozzle_exit_diameter;
    bool has_launch_lug;
    double lug_length, lug_outer_diameter, lug_inner_diameter;
    bool has_rail_buttons;
    int rail_buttons;
    double button_diameter, button_height;
} aero_fittings;

typedef enum {
    AERO_CALIBRATION_NONE,
    AERO_CALIBRATION_FACTOR,
    AERO_CALIBRATION_MEASURED
} aero_calibration;

/* The extended method as corrected from the published literature (the
 * default; each correction cites its source where it is made), or exactly
 * as the paper writes it, for comparison. */
typedef enum { AERO_VARIANT_CORRECTED, AERO_VARIANT_PAPER } aero_variant;

/* "corrected", "paper". */
AERO_API const char *aero_variant_name(aero_variant v);

typedef struct {
    const double *mach;           /* the Mach sweep (caller-owned); n_mach 0: the default */
    size_t n_mach;
    const double *alpha;          /* angles of attack, radians; n_alpha 0: the default */
    size_t n_alpha;
    double altitude;              /* m */
    double alpha_mach;            /* the angle block's Mach */
    aero_variant variant;         /* of the extended method */
    aero_power power;
    bool has_transition_reynolds;
    double transition_reynolds;
    bool has_excrescence_allowance;   /* else the paper's 10/20/15 % schedule (section 6) */
    double excrescence_allowance;     /* a fraction, at every Mach */
    aero_calibration calibration;
    double calibration_factor;    /* FACTOR */
    double calibration_mach, calibration_cd;   /* MEASURED */
} aero_conditions;

/* The design's own tolerances (docs/uncertainty.md): half-widths of a
 * band, in metres, 0 = not given. The fin tolerances apply to every fin set
 * together (one error shared by all sets, as from one jig). Each is at most
 * AERO_LIMIT_TOLERANCE (AERO_PART_TOLERANCES diagnostics); a thickness
 * tolerance needs a fin set with a thickness. */
typedef struct {
    double cg;                    /* every CG position */
    double fin_position;          /* the root leading edge's station */
    double fin_span;
    double fin_thickness;         /* sets with a thickness only */
} aero_tolerances;

/* A tenth of a metre: past any build or weighing error of an amateur
 * vehicle; a wider spread is another design, not a tolerance. */
#define AERO_LIMIT_TOLERANCE 0.1

typedef struct {
    aero_vehicle vehicle;
    aero_fittings fittings;
    aero_conditions conditions;
    aero_flight flight;           /* with the launch speeds */
    aero_stability_limits limits;
    aero_tolerances tolerances;   /* of the uncertainty analysis (aero/uncertainty.h) */
} aero_case;

/* The validated case with its defaults applied and what every method
 * derives from it once. It points into itself: prepare it in place, do not
 * copy it. */
typedef struct {
    aero_case c;                  /* conditions.mach/alpha: the sweeps in force */
    aero_geometry geometry;
    aero_drag_input drag;
    aero_air air;                 /* at conditions.altitude */
    double default_mach[AERO_DEFAULT_MACH_POINTS];
    double default_alpha[AERO_DEFAULT_ALPHA_POINTS];
} aero_prepared;

/* Every default: an empty vehicle, no sweeps (the defaults then), sea level,
 * the alpha block at AERO_DEFAULT_ALPHA_MACH, power off, stage 1, the
 * verdict's default thresholds. */
AERO_API void aero_case_defaults(aero_case *c);

/* Validates c: every limit above, then (when they all hold) the vehicle's
 * physical rules (aero_validate), the CG positions on the vehicle, the
 * nozzle within the base, the lug's bore within its outer diameter and the
 * fittings along the body. Each problem goes to diags (which may be NULL)
 * as an error. On success fills out (defaults applied, geometry and drag
 * inputs derived) and adds the warnings of parts out of proportion to the
 * vehicle ("Rules relating one part to the vehicle" above). Returns
 * AERO_OK, AERO_E_INVALID with the problems, AERO_E_ARG for NULL c or out. */
AERO_API aero_status aero_case_prepare(const aero_case *c, aero_prepared *out, aero_diags *diags);

/* The rules of aero_case_prepare alone, nothing prepared: for a caller
 * asking whether a changed case is still valid. Each problem goes to diags
 * (which may be NULL). Returns AERO_OK, AERO_E_INVALID with the problems,
 * AERO_E_ARG for a NULL c. */
AERO_API aero_status aero_case_validate(const aero_case *c, aero_diags *diags);

/* The limits alone, for a caller that reports them together with its own
 * errors about a case it could read only in part (the rules need a whole
 * case). Returns the number of problems. */
AERO_API size_t aero_case_check_limits(const aero_case *c, aero_diags *diags);

AERO_END_DECLS

#endif
