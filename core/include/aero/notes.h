/* Warnings of the methods: stable codes with the numbers that explain them.
 * The core fills them into a caller-owned sink; the caller words them. */
#ifndef AERO_NOTES_H
#define AERO_NOTES_H

#include <stdbool.h>
#include <stddef.h>
#include "aero/validate.h"

typedef enum { AERO_INFO, AERO_WARNING, AERO_ERROR } aero_severity;

typedef enum {
    AERO_NOTE_TABLE_CLAMPED,          /* an input lay outside a data table: held at its edge */
    AERO_NOTE_NOSE_FINENESS,          /* L_N/d outside an ESDU sheet's range */
    AERO_NOTE_BODY_LENGTH,            /* cylinder length in calibres outside 89008's 10-20 */
    AERO_NOTE_VEHICLE_LENGTH,         /* vehicle length in calibres outside 89014's 6-22.3 */
    AERO_NOTE_BOATTAIL_LENGTH,        /* 87033: 0.5-1.9 calibres */
    AERO_NOTE_BOATTAIL_RATIO,         /* 87033: d_R/d 0.6-0.91 */
    AERO_NOTE_BOATTAIL_SLOPE,         /* 87033: 2.5-10 degrees */
    AERO_NOTE_BOATTAIL_SEPARATION,    /* half-angle over 10 degrees: the flow separates */
    AERO_NOTE_MACH_RANGE,             /* a Mach number outside a sheet's range */
    AERO_NOTE_REYNOLDS_RANGE,         /* body Reynolds number outside 89008's 1e5-1e9 */
    AERO_NOTE_NOSE_NOT_TANGENT_OGIVE, /* Barrowman CP with the tangent-ogive Mach variation */
    AERO_NOTE_FIN_MODEL_ASPIRE,       /* the fin set is the Aspire planform: its ESDU tables */
    AERO_NOTE_FIN_MODEL_GENERAL,      /* another planform: the general fin model */
    AERO_NOTE_FINS_ROLL_DEPENDENT,    /* 1 or 2 fins: lift depends on roll, averaged */
    AERO_NOTE_FIN_FIN_INTERFERENCE,   /* 5..8 fins: the fin-fin factor applied */
    AERO_NOTE_TRANSITION_BARROWMAN,   /* a mid-body transition: Barrowman, no ESDU data */
    AERO_NOTE_CARRY_OVER_ASPIRE_DATA, /* K_B(T) / X_B(T) supersonic graphs are the Aspire fin's */
    AERO_NOTE_TRANSONIC_CP,           /* CP movement in the transonic zone is not modelled */
    AERO_NOTE_VISCOUS_TURBULENT,      /* viscous terms assume a fully turbulent boundary layer */
    AERO_NOTE_ALPHA_RANGE,            /* an angle outside the data of a table */
    AERO_NOTE_FIN_THICKNESS_MISSING,  /* drag: a fin set without thickness has no thickness terms */
    AERO_NOTE_NOSE_WAVE_DRAG_CONE,    /* drag: a non-conical nose's wave drag from its equivalent cone */
    AERO_NOTE_DRAG_FLIGHT_AVERAGE,    /* drag: the paper's caution that flown drag runs higher */
    AERO_NOTE_COUNT
} aero_note_code;

typedef struct {
    aero_note_code code;
    aero_severity severity;
    aero_part part;          /* what it is about (pointer for the caller) */
    size_t index;
    aero_field field;
    const char *source;      /* the ESDU sheet or table, or NULL */
    const char *parameter;   /* "L_N/d", "Mach", "log10 Re", ... or NULL */
    double value;            /* the offending value (worst seen) */
    double lo, hi;           /* the valid range, where there is one */
    bool has_mach;
    double mach;             /* first Mach where it applies */
    bool has_alpha;
    double alpha_deg;
    size_t count;            /* how many times it was seen (one note per kind and source) */
} aero_note;

typedef struct {
    aero_note *notes;
    size_t cap;
    size_t n;
    size_t dropped;          /* notes that did not fit */
} aero_notes;

/* A stable upper-case code ("TABLE_CLAMPED"). */
const char *aero_note_code_name(aero_note_code c);
/* Adds a note, or merges it into an existing one with the same code, part,
 * index, source and parameter (keeping the value furthest outside the range). */
void aero_notes_add(aero_notes *sink, const aero_note *note);

/* Adds a note without Mach or angle: aero_notes_add() of the fields given. */
void aero_notes_put(aero_notes *sink, aero_note_code code, aero_severity severity, aero_part part,
                    size_t index, aero_field field, const char *source, const char *parameter,
                    double value, double lo, double hi);

#endif
