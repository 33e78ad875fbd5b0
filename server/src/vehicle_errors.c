#include "vehicle_errors.h"

#include <stdio.h>

#include "aero/validate.h"

#define PI 3.14159265358979323846

/* How a field's SI value is shown to the client. */
typedef enum { SHOW_LENGTH, SHOW_DEGREES, SHOW_PLAIN, SHOW_KG, SHOW_KGM2 } show;

static show field_show(aero_field f)
{
    switch (f) {
    case AERO_FIELD_SWEEP_ANGLE: return SHOW_DEGREES;
    case AERO_FIELD_COUNT:
    case AERO_FIELD_SHAPE_PARAMETER:
    case AERO_FIELD_NONE:
    case AERO_FIELD_BODY:
    case AERO_FIELD_FIN_SETS: return SHOW_PLAIN;
    case AERO_FIELD_MASS: return SHOW_KG;
    case AERO_FIELD_PITCH_INERTIA: return SHOW_KGM2;
    default: return SHOW_LENGTH;
    }
}

static double shown(show s, double v, const aerod_unit *u)
{
    switch (s) {
    case SHOW_LENGTH: return v / u->metres;
    case SHOW_DEGREES: return v * 180.0 / PI;
    default: return v;
    }
}

static const char *unit_text(show s, const aerod_unit *u)
{
    switch (s) {
    case SHOW_LENGTH: return u->name;
    case SHOW_DEGREES: return "deg";
    case SHOW_KG: return "kg";
    case SHOW_KGM2: return "kg m^2";
    default: return "";
    }
}

void aerod_part_pointer(aero_part part, size_t index, aero_field f, char *buf, size_t cap)
{
    const char *field = aero_field_name(f);
    const char *sep = *field ? "/" : "";
    switch (part) {
    case AERO_PART_NOSE:
        snprintf(buf, cap, "/vehicle/nose%s%s", sep, field);
        break;
    case AERO_PART_BODY:
        snprintf(buf, cap, "/vehicle/body/%zu%s%s", index, sep, field);
        break;
    case AERO_PART_FIN_SET:
        snprintf(buf, cap, "/vehicle/fin_sets/%zu%s%s", index, sep, field);
        break;
    case AERO_PART_MASS:
        snprintf(buf, cap, "/vehicle/mass%s%s", sep, field);
        break;
    case AERO_PART_VEHICLE:
        snprintf(buf, cap, "/vehicle%s%s", sep, field);
        break;
    }
}

/* The sentence after the rule text: the value and the limit it broke. */
static void detail(const aero_issue *is, const aerod_unit *u, char *buf, size_t cap)
{
    show s = field_show(is->field);
    const char *ut = unit_text(s, u);
    const char *sp = *ut ? " " : "";
    double v = shown(s, is->value, u), lo = shown(s, is->lo, u), hi = shown(s, is->hi, u);
    switch (is->rule) {
    case AERO_RULE_OUT_OF_RANGE:
    case AERO_RULE_OUTSIDE_VEHICLE:
    case AERO_RULE_TOO_MANY:
        snprintf(buf, cap, " (got %g%s%s; allowed %g to %g%s%s)", v, sp, ut, lo, hi, sp, ut);
        break;
    case AERO_RULE_DIAMETER_MISMATCH:
    case AERO_RULE_TUBE_DIAMETERS:
        snprintf(buf, cap, " (got %g%s%s, expected %g%s%s)", v, sp, ut, lo, sp, ut);
        break;
    case AERO_RULE_FINS_ON_NOSE:
        snprintf(buf, cap, " (root leading edge at %g%s%s; the nose ends at %g%s%s)", v, sp, ut,
                 lo, sp, ut);
        break;
    case AERO_RULE_FINS_OFF_AFT_END:
        snprintf(buf, cap, " (root trailing edge at %g%s%s; the body ends at %g%s%s)", v, sp, ut,
                 hi, sp, ut);
        break;
    case AERO_RULE_MISSING:
        buf[0] = '\0';
        break;
    default:
        snprintf(buf, cap, " (got %g%s%s)", v, sp, ut);
        break;
    }
}

void aerod_vehicle_errors(const aerod_request *req, aerod_errors *errs)
{
    aero_issue issues[AEROD_MAX_ERRORS];
    size_t n = 0;
    if (aero_validate(&req->vehicle, issues, AEROD_MAX_ERRORS, &n) == AERO_OK)
        return;
    size_t shown_n = n < AEROD_MAX_ERRORS ? n : AEROD_MAX_ERRORS;
    for (size_t i = 0; i < shown_n; ++i) {
        char ptr[AEROD_POINTER_MAX], more[160];
        aerod_part_pointer(issues[i].part, issues[i].index, issues[i].field, ptr, sizeof ptr);
        detail(&issues[i], req->unit, more, sizeof more);
        aerod_errors_add(errs, "invalid_vehicle", aero_rule_name(issues[i].rule), ptr, "%s%s",
                         aero_rule_text(issues[i].rule), more);
    }
    errs->total += n - shown_n;
}
