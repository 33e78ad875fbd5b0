/* Diagnostics: one type and one code list for everything the core reports,
 * from validation, every method and the stability rules alike. Each carries
 * a stable code, a severity, the input it concerns as a path the caller
 * turns into its own names (the daemon: a JSON pointer), the numbers
 * involved, the Mach number or angle where it applies, and its source. The
 * core emits codes and numbers; the caller words them. */
#ifndef AERO_DIAG_H
#define AERO_DIAG_H

#include <stdbool.h>
#include <stddef.h>
#include "aero/export.h"

AERO_BEGIN_DECLS

typedef enum { AERO_INFO, AERO_WARNING, AERO_ERROR } aero_severity;

/* The part of the case an input belongs to. */
typedef enum {
    AERO_PART_VEHICLE,      /* index unused */
    AERO_PART_NOSE,         /* index unused */
    AERO_PART_BODY,         /* index: position in vehicle.body */
    AERO_PART_FIN_SET,      /* index: position in vehicle.fin_sets */
    AERO_PART_MASS,         /* index unused */
    AERO_PART_SURFACE,
    AERO_PART_LAUNCH_LUG,
    AERO_PART_RAIL_BUTTONS,
    AERO_PART_CONDITIONS,   /* index: the point of a Mach or angle list */
    AERO_PART_CALIBRATION,  /* conditions.drag_calibration */
    AERO_PART_LAUNCH,
    AERO_PART_FLIGHT,       /* index: the CG position of cg_positions */
    AERO_PART_TOLERANCES    /* vehicle.tolerances; index unused */
} aero_part;

/* The field of that part; NONE is the part as a whole. */
typedef enum {
    AERO_FIELD_NONE,
    AERO_FIELD_REFERENCE_DIAMETER,
    AERO_FIELD_BODY,              /* the body list as a whole */
    AERO_FIELD_FIN_SETS,          /* the fin set list as a whole */
    AERO_FIELD_SHAPE_PARAMETER,
    AERO_FIELD_LENGTH,
    AERO_FIELD_DIAMETER,          /* nose base, tube, rail button */
    AERO_FIELD_FORE_DIAMETER,
    AERO_FIELD_AFT_DIAMETER,
    AERO_FIELD_COUNT,
    AERO_FIELD_ROOT_CHORD,
    AERO_FIELD_TIP_CHORD,
    AERO_FIELD_SPAN,
    AERO_FIELD_SWEEP_LENGTH,
    AERO_FIELD_SWEEP_ANGLE,
    AERO_FIELD_THICKNESS,
    AERO_FIELD_POSITION,
    AERO_FIELD_PLANFORM,          /* a fin set's outline kind */
    AERO_FIELD_POINTS,            /* a free-form outline; with an item, one point */
    AERO_FIELD_CG,
    AERO_FIELD_CG_BURNOUT,
    AERO_FIELD_MASS,
    AERO_FIELD_PITCH_INERTIA,
    AERO_FIELD_NOZZLE_EXIT_DIAMETER,
    AERO_FIELD_ROUGHNESS,
    AERO_FIELD_OUTER_DIAMETER,
    AERO_FIELD_INNER_DIAMETER,
    AERO_FIELD_HEIGHT,
    AERO_FIELD_MACH,
    AERO_FIELD_ALPHA,
    AERO_FIELD_ALTITUDE,
    AERO_FIELD_ALPHA_MACH,
    AERO_FIELD_TRANSITION_REYNOLDS,
    AERO_FIELD_EXCRESCENCE,
    AERO_FIELD_FACTOR,
    AERO_FIELD_CD,
    AERO_FIELD_WIND_SPEED,
    AERO_FIELD_RAIL_EXIT_SPEED,
    AERO_FIELD_GUST_SPEED,
    AERO_FIELD_PROFILE,
    AERO_FIELD_STAGE,
    AERO_FIELD_PEAK_MACH,
    AERO_FIELD_PEAK_ALTITUDE,
    AERO_FIELD_CG_POSITIONS,
    AERO_FIELD_MIN_MARGIN,
    AERO_FIELD_RECOMMENDED_MARGIN,
    AERO_FIELD_WEATHERCOCK,
    AERO_FIELD_SLENDER_CALIBERS,
    AERO_FIELD_GUST_LIMIT,
    AERO_FIELD_DAMPING_SPEED,
    AERO_FIELD_UNITS,             /* the vehicle's length unit (the caller's: the core is SI) */
    AERO_FIELD_FIN_POSITION,      /* tolerances: every fin set's position */
    AERO_FIELD_FIN_SPAN,
    AERO_FIELD_FIN_THICKNESS
} aero_field;

/* An input of the case: part, index, field, and for a field that is a list
 * of its own (a fin set's points) the entry. */
typedef struct {
    aero_part part;
    size_t index;
    aero_field field;
    bool has_item;
    size_t item;
} aero_path;

/* The one code list. The names (aero_code_name) are the stable codes of the
 * wire; docs/warnings.md explains each. */
typedef enum {
    /* Validation: the case is not analysed (severity error). */
    AERO_D_NOT_FINITE,            /* NaN or infinite */
    AERO_D_NOT_POSITIVE,          /* must be > 0 */
    AERO_D_NEGATIVE,              /* must be >= 0 */
    AERO_D_OUT_OF_RANGE,          /* outside [lo, hi] */
    AERO_D_DIAMETER_MISMATCH,     /* differs from the neighbour fore of it (value vs lo) */
    AERO_D_FINS_OFF_AFT_END,      /* root chord runs past the aft end of the body */
    AERO_D_FINS_ON_NOSE,          /* root leading edge lies on the nose */
    AERO_D_OUTSIDE_VEHICLE,       /* a position outside [0, total length] */
    AERO_D_TOO_MANY,              /* more components than the model holds */
    AERO_D_MISSING,               /* a required component is absent */
    AERO_D_TUBE_DIAMETERS,        /* a tube whose fore and aft diameters differ */
    AERO_D_LIMIT,                 /* an input outside the accepted range [lo, hi] */
    AERO_D_LIMIT_POSITIVE,        /* an input that must be greater than zero */
    AERO_D_NOZZLE_TOO_LARGE,      /* the nozzle exit exceeds the base (hi) */
    AERO_D_LUG_BORE,              /* a launch lug's bore not less than its outer diameter */
    AERO_D_DEGENERATE,            /* the total CN_alpha is not positive: no CP exists */
    AERO_D_NOT_FOR_PLANFORM,      /* a fin input its planform does not take */
    AERO_D_OUTLINE_START,         /* first point not the root LE (0, 0): value x, lo y */
    AERO_D_OUTLINE_END,           /* last point not (x > 0, 0): value x, lo y */
    AERO_D_OUTLINE_CROSSING,      /* the edge from this point meets the one from point value */
    AERO_D_SWEEP_TOO_STEEP,       /* a sweep length over the angle limit for the span (hi) */
    AERO_D_FINS_CROWDED,          /* more than AERO_MAX_FINS fins around one station (value) */
    AERO_D_FIN_BEYOND_VEHICLE,    /* a fin reaching beyond [lo, hi] (value: its x) */
    AERO_D_LONGER_THAN_BODY,      /* a fitting longer than the body (value vs hi) */
    AERO_D_NO_FIN_THICKNESS,      /* a thickness tolerance while no fin set has a thickness */
    /* The methods' applicability notes. */
    AERO_D_TABLE_CLAMPED,         /* an input lay outside a data table: held at its edge */
    AERO_D_NOSE_FINENESS,         /* L_N/d outside an ESDU sheet's range */
    AERO_D_BODY_LENGTH,           /* cylinder length in calibres outside 89008's 10-20 */
    AERO_D_VEHICLE_LENGTH,        /* vehicle length in calibres outside 89014's 6-22.3 */
    AERO_D_BOATTAIL_LENGTH,       /* 87033: 0.5-1.9 calibres */
    AERO_D_BOATTAIL_RATIO,        /* 87033: d_R/d 0.6-0.91 */
    AERO_D_BOATTAIL_SLOPE,        /* 87033: 2.5-10 degrees */
    AERO_D_BOATTAIL_SEPARATION,   /* half-angle over 10 degrees: the flow separates */
    AERO_D_MACH_RANGE,            /* a Mach number outside a sheet's range */
    AERO_D_REYNOLDS_RANGE,        /* body Reynolds number outside 89008's 1e5-1e9 */
    AERO_D_NOSE_NOT_TANGENT_OGIVE,/* Barrowman CP with the tangent-ogive Mach variation */
    AERO_D_FIN_MODEL_ASPIRE,      /* the fin set is the Aspire planform: its ESDU tables */
    AERO_D_FIN_MODEL_GENERAL,     /* another planform: the general fin model */
    AERO_D_FINS_ROLL_DEPENDENT,   /* 1 or 2 fins: lift depends on roll, averaged */
    AERO_D_FIN_FIN_INTERFERENCE,  /* 5..8 fins: the fin-fin factor applied */
    AERO_D_TRANSITION_BARROWMAN,  /* a mid-body transition: Barrowman, no ESDU data */
    AERO_D_CARRY_OVER_ASPIRE_DATA,/* K_B(T) / X_B(T) supersonic graphs are the Aspire fin's */
    AERO_D_CARRY_OVER_SEPARATED,  /* part of the root chord over a separated boat-tail */
    AERO_D_TRANSONIC_CP,          /* CP movement in the transonic zone is not modelled */
    AERO_D_VISCOUS_TURBULENT,     /* viscous terms assume a fully turbulent boundary layer */
    AERO_D_ALPHA_RANGE,           /* an angle outside the data of a table */
    AERO_D_FIN_THICKNESS_MISSING, /* drag: a fin set without thickness has no thickness terms */
    AERO_D_NOSE_WAVE_DRAG_CONE, /* drag: a non-conical nose's wave drag from its equivalent cone */
    AERO_D_DRAG_FLIGHT_AVERAGE, /* drag: the paper's caution that flown drag runs higher */
    AERO_D_FINS_FRONTAL_AREA, /* drag: the fins' edges present over half the body's area */
    AERO_D_DRAG_ABOVE_GENERIC, /* drag: the build-up far above the generic curve, and why */
    AERO_D_UNITS_SUSPECT, /* the caller's: implausible size in the request's unit (value length,
                             extra diameter, parameter the unit that fits) */
    /* Implausible inputs, from aero_case_prepare (warnings; value vs limit). */
    AERO_D_FIN_SETS_SHARE_STATION, /* root chords overlap fin set extra's, over value metres */
    AERO_D_FIN_SPAN_LARGE, /* a semi-span over the vehicle's length (limit) */
    AERO_D_LAUNCH_GUIDE_LARGE, /* a lug or button size over the body diameter (limit) */
    AERO_D_ROUGHNESS_LARGE, /* roughness over limit, 1/30 of the body diameter (extra) */
    /* The stability rules (reasons of the verdict). */
    AERO_D_NO_CG, /* error: no CG, no margin */
    AERO_D_NO_FINS, /* error: a body alone is not statically stable */
    AERO_D_MARGIN_NEGATIVE, /* error: CP ahead of the CG: unstable */
    AERO_D_MARGIN_BELOW_MINIMUM, /* error: under the one-calibre minimum */
    AERO_D_MARGIN_BELOW_RECOMMENDED, /* warning: under the table's suggested margin */
    AERO_D_MARGIN_WEATHERCOCK, /* info: over the weathercocking threshold */
    AERO_D_CG_MOVES_AFT, /* info: a later CG gives less margin than launch */
    AERO_D_TRANSONIC_MARGIN_LOSS, /* warning >= 0.5 calibres, else info */
    AERO_D_TRANSONIC_NOT_ANALYSED, /* warning: goes transonic, no point in 0.8..1.2 */
    AERO_D_PEAK_MACH_BEYOND_SWEEP, /* warning: the sweep stops short of the peak */
    AERO_D_SLENDER_VEHICLE, /* info: the table's +1.0 applies */
    AERO_D_ALPHA_MARGIN_BELOW_MINIMUM, /* info: the margin falls under the minimum at angle */
    AERO_D_ALPHA_MARGIN_ZERO, /* warning: the margin reaches zero at angle */
    AERO_D_GUST_ANGLE_HIGH, /* warning: gust angle over the limit */
    AERO_D_GUST_MARGIN_NEGATIVE, /* error: unstable at the gust angle */
    AERO_D_GUST_MARGIN_BELOW_MINIMUM, /* warning: under the minimum at the gust angle */
    AERO_D_GUST_ANGLE_OUTSIDE_SWEEP, /* warning: the angle list stops short of the gust */
    AERO_D_FIN_ASPECT_RATIO, /* warning: fin aspect ratio outside the data */
    AERO_D_FIN_THICKNESS, /* warning: fin thickness outside the data */
    AERO_D_DAMPING_SINGLE_PLANE, /* info: the analysis underestimates damping */
    AERO_D_DAMPING_NEGATIVE, /* warning: C2A <= 0 */
    AERO_D_NO_PITCH_INERTIA, /* info: no frequency, damping ratio, wavelength */
    AERO_D_COUNT
} aero_code;

/* Which list a code belongs to. */
typedef enum { AERO_KIND_VALIDATION, AERO_KIND_NOTE, AERO_KIND_STABILITY } aero_code_kind;

typedef enum { AERO_METHOD_BARROWMAN, AERO_METHOD_EXTENDED } aero_method;

/* The sweep a diagnostic is about, when it is a Mach number or an angle of
 * the request's lists rather than one of the vehicle's inputs. */
typedef enum { AERO_AXIS_NONE, AERO_AXIS_MACH, AERO_AXIS_ALPHA } aero_axis;

typedef struct {
    aero_code code;
    aero_severity severity;
    aero_path at; /* the input (for notes: the component concerned) */
    aero_axis axis; /* set: the input is that sweep instead of at's field */
    const char *source; /* the ESDU sheet, table or equation, or NULL */
    const char *parameter; /* "L_N/d", "Mach", "log10 Re", ... or NULL */
    double value; /* the offending value (the worst seen), SI */
    double lo, hi; /* the allowed range, where there is one */
    double limit, extra; /* the rule's threshold and a second number (stability) */
    bool has_mach;
    double mach; /* where it applies (the first Mach seen) */
    bool has_alpha;
    double alpha_deg;
    bool has_cg;
    size_t cg; /* stability: the index into the result's cg[] */
    aero_method method; /* stability margin rules: which method */
    bool verdict; /* a reason of the stability verdict */
    size_t count; /* how many times it was raised (merged) */
} aero_diag;

/* A caller-owned sink. */
typedef struct {
    aero_diag *items;
    size_t cap;
    size_t n;
    size_t dropped; /* diagnostics that did not fit */
} aero_diags;

/* A sink over store[cap]. */
AERO_API aero_diags aero_diags_over(aero_diag *store, size_t cap);
/* A diagnostic of code and severity about at, every number zero. */
AERO_API aero_diag aero_diag_make(aero_code code, aero_severity severity, aero_path at);
/* Adds d, or merges it into an earlier one with the same code, part, index,
 * source and parameter (keeping the value furthest outside [lo, hi], the
 * higher severity, and the verdict flag of either). NULL sink: discarded. */
AERO_API void aero_diag_add(aero_diags *sink, const aero_diag *d);

/* The stable name of a code: lower case for validation rules
 * ("not_positive"), upper case for notes and stability ("TABLE_CLAMPED"). */
AERO_API const char *aero_code_name(aero_code c);
AERO_API aero_code_kind aero_code_kind_of(aero_code c);
/* "info", "warning", "error". */
AERO_API const char *aero_severity_name(aero_severity s);

AERO_END_DECLS

#endif
