/* Physical-consistency checks of a vehicle. Each problem names the component
 * and the field at fault so that a caller can point at its own input
 * (the daemon turns them into JSON pointers such as /vehicle/fin_sets/0/span). */
#ifndef AERO_VALIDATE_H
#define AERO_VALIDATE_H

#include <stddef.h>
#include "aero/status.h"
#include "aero/vehicle.h"

typedef enum {
    AERO_PART_VEHICLE,   /* index unused */
    AERO_PART_NOSE,      /* index unused */
    AERO_PART_BODY,      /* index: position in vehicle.body */
    AERO_PART_FIN_SET,   /* index: position in vehicle.fin_sets */
    AERO_PART_MASS       /* index unused */
} aero_part;

typedef enum {
    AERO_FIELD_NONE,              /* the component as a whole */
    AERO_FIELD_REFERENCE_DIAMETER,
    AERO_FIELD_BODY,              /* the body list as a whole */
    AERO_FIELD_FIN_SETS,          /* the fin set list as a whole */
    AERO_FIELD_SHAPE_PARAMETER,
    AERO_FIELD_LENGTH,
    AERO_FIELD_DIAMETER,          /* nose base, or tube diameter */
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
    AERO_FIELD_CG,
    AERO_FIELD_CG_BURNOUT,
    AERO_FIELD_MASS,
    AERO_FIELD_PITCH_INERTIA
} aero_field;

typedef enum {
    AERO_RULE_NOT_FINITE,         /* NaN or infinite */
    AERO_RULE_NOT_POSITIVE,       /* must be > 0 */
    AERO_RULE_NEGATIVE,           /* must be >= 0 */
    AERO_RULE_OUT_OF_RANGE,       /* outside [lo, hi] */
    AERO_RULE_DIAMETER_MISMATCH,  /* differs from the neighbour fore of it (value vs lo) */
    AERO_RULE_FINS_OFF_AFT_END,   /* root chord runs past the aft end of the body */
    AERO_RULE_FINS_ON_NOSE,       /* root leading edge lies on the nose */
    AERO_RULE_OUTSIDE_VEHICLE,    /* a position outside [0, total length] */
    AERO_RULE_TOO_MANY,           /* more components than the model holds */
    AERO_RULE_MISSING,            /* a required component is absent */
    AERO_RULE_TUBE_DIAMETERS      /* a tube whose fore and aft diameters differ */
} aero_rule;

typedef struct {
    aero_part part;
    size_t index;
    aero_field field;
    aero_rule rule;
    double value;     /* the offending value (SI) */
    double lo, hi;    /* the allowed range or the value it must match, where the rule has one */
} aero_issue;

/* Checks every rule and writes up to cap issues into out; *n_issues receives
 * the number found (which may exceed cap: only the first cap are written).
 * Returns AERO_OK when there are none, AERO_E_INVALID when there are any,
 * AERO_E_ARG for NULL arguments. */
aero_status aero_validate(const aero_vehicle *v, aero_issue *out, size_t cap,
                          size_t *n_issues);

/* The request's name of a field ("span", "root_chord", ...); "" for NONE. */
const char *aero_field_name(aero_field f);
/* A stable machine name for a rule ("not_positive", ...). */
const char *aero_rule_name(aero_rule r);
/* A one-line English explanation of a rule ("must be greater than zero"). */
const char *aero_rule_text(aero_rule r);

#endif
