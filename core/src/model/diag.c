/* The diagnostics sink and the code list's names. */
#include "aero/diag.h"

#include <string.h>

static const char *const NAMES[AERO_D_COUNT] = {
    [AERO_D_NOT_FINITE] = "not_finite",
    [AERO_D_NOT_POSITIVE] = "not_positive",
    [AERO_D_NEGATIVE] = "negative",
    [AERO_D_OUT_OF_RANGE] = "out_of_range",
    [AERO_D_DIAMETER_MISMATCH] = "diameter_mismatch",
    [AERO_D_FINS_OFF_AFT_END] = "fins_off_aft_end",
    [AERO_D_FINS_ON_NOSE] = "fins_on_nose",
    [AERO_D_OUTSIDE_VEHICLE] = "outside_vehicle",
    [AERO_D_TOO_MANY] = "too_many",
    [AERO_D_MISSING] = "missing",
    [AERO_D_TUBE_DIAMETERS] = "tube_diameters",
    [AERO_D_LIMIT] = "limit",
    [AERO_D_LIMIT_POSITIVE] = "limit_positive",
    [AERO_D_NOZZLE_TOO_LARGE] = "nozzle_too_large",
    [AERO_D_LUG_BORE] = "lug_bore",
    [AERO_D_DEGENERATE] = "degenerate",
    [AERO_D_NOT_FOR_PLANFORM] = "not_for_planform",
    [AERO_D_OUTLINE_START] = "outline_start",
    [AERO_D_OUTLINE_END] = "outline_end",
    [AERO_D_OUTLINE_CROSSING] = "outline_self_intersecting",
    [AERO_D_SWEEP_TOO_STEEP] = "sweep_too_steep",
    [AERO_D_FINS_CROWDED] = "too_many_fins_at_station",
    [AERO_D_FIN_BEYOND_VEHICLE] = "fin_beyond_vehicle",
    [AERO_D_LONGER_THAN_BODY] = "longer_than_body",
    [AERO_D_NO_FIN_THICKNESS] = "no_fin_thickness",
    [AERO_D_TABLE_CLAMPED] = "TABLE_CLAMPED",
    [AERO_D_NOSE_FINENESS] = "NOSE_FINENESS_OUT_OF_RANGE",
    [AERO_D_BODY_LENGTH] = "BODY_LENGTH_OUT_OF_RANGE",
    [AERO_D_VEHICLE_LENGTH] = "VEHICLE_LENGTH_OUT_OF_RANGE",
    [AERO_D_BOATTAIL_LENGTH] = "BOATTAIL_LENGTH_OUT_OF_RANGE",
    [AERO_D_BOATTAIL_RATIO] = "BOATTAIL_RATIO_OUT_OF_RANGE",
    [AERO_D_BOATTAIL_SLOPE] = "BOATTAIL_SLOPE_OUT_OF_RANGE",
    [AERO_D_BOATTAIL_SEPARATION] = "BOATTAIL_FLOW_SEPARATION",
    [AERO_D_MACH_RANGE] = "MACH_OUT_OF_RANGE",
    [AERO_D_REYNOLDS_RANGE] = "REYNOLDS_OUT_OF_RANGE",
    [AERO_D_NOSE_NOT_TANGENT_OGIVE] = "NOSE_NOT_TANGENT_OGIVE",
    [AERO_D_FIN_MODEL_ASPIRE] = "FIN_MODEL_ASPIRE",
    [AERO_D_FIN_MODEL_GENERAL] = "FIN_MODEL_GENERAL",
    [AERO_D_FINS_ROLL_DEPENDENT] = "FINS_ROLL_DEPENDENT",
    [AERO_D_FIN_FIN_INTERFERENCE] = "FIN_FIN_INTERFERENCE",
    [AERO_D_TRANSITION_BARROWMAN] = "TRANSITION_BARROWMAN_ONLY",
    [AERO_D_CARRY_OVER_ASPIRE_DATA] = "CARRY_OVER_ASPIRE_DATA",
    [AERO_D_CARRY_OVER_SEPARATED] = "CARRY_OVER_SEPARATED",
    [AERO_D_TRANSONIC_CP] = "TRANSONIC_CP_NOT_MODELLED",
    [AERO_D_VISCOUS_TURBULENT] = "VISCOUS_TERMS_TURBULENT",
    [AERO_D_ALPHA_RANGE] = "ALPHA_OUT_OF_RANGE",
    [AERO_D_FIN_THICKNESS_MISSING] = "FIN_THICKNESS_MISSING",
    [AERO_D_NOSE_WAVE_DRAG_CONE] = "NOSE_WAVE_DRAG_EQUIVALENT_CONE",
    [AERO_D_DRAG_FLIGHT_AVERAGE] = "DRAG_FLIGHT_AVERAGE",
    [AERO_D_FINS_FRONTAL_AREA] = "FINS_FRONTAL_AREA",
    [AERO_D_DRAG_ABOVE_GENERIC] = "DRAG_ABOVE_GENERIC",
    [AERO_D_UNITS_SUSPECT] = "UNITS_SUSPECT",
    [AERO_D_FIN_SETS_SHARE_STATION] = "FIN_SETS_SHARE_STATION",
    [AERO_D_FIN_SPAN_LARGE] = "FIN_SPAN_LARGE",
    [AERO_D_LAUNCH_GUIDE_LARGE] = "LAUNCH_GUIDE_LARGE",
    [AERO_D_ROUGHNESS_LARGE] = "ROUGHNESS_LARGE",
    [AERO_D_NO_CG] = "NO_CG",
    [AERO_D_NO_FINS] = "NO_FINS",
    [AERO_D_MARGIN_NEGATIVE] = "MARGIN_NEGATIVE",
    [AERO_D_MARGIN_BELOW_MINIMUM] = "MARGIN_BELOW_MINIMUM",
    [AERO_D_MARGIN_BELOW_RECOMMENDED] = "MARGIN_BELOW_RECOMMENDED",
    [AERO_D_MARGIN_WEATHERCOCK] = "MARGIN_WEATHERCOCK",
    [AERO_D_CG_MOVES_AFT] = "CG_MOVES_AFT",
    [AERO_D_TRANSONIC_MARGIN_LOSS] = "TRANSONIC_MARGIN_LOSS",
    [AERO_D_TRANSONIC_NOT_ANALYSED] = "TRANSONIC_NOT_ANALYSED",
    [AERO_D_PEAK_MACH_BEYOND_SWEEP] = "PEAK_MACH_BEYOND_SWEEP",
    [AERO_D_SLENDER_VEHICLE] = "SLENDER_VEHICLE",
    [AERO_D_ALPHA_MARGIN_BELOW_MINIMUM] = "ALPHA_MARGIN_BELOW_MINIMUM",
    [AERO_D_ALPHA_MARGIN_ZERO] = "ALPHA_MARGIN_ZERO",
    [AERO_D_GUST_ANGLE_HIGH] = "GUST_ANGLE_HIGH",
    [AERO_D_GUST_MARGIN_NEGATIVE] = "GUST_MARGIN_NEGATIVE",
    [AERO_D_GUST_MARGIN_BELOW_MINIMUM] = "GUST_MARGIN_BELOW_MINIMUM",
    [AERO_D_GUST_ANGLE_OUTSIDE_SWEEP] = "GUST_ANGLE_OUTSIDE_SWEEP",
    [AERO_D_FIN_ASPECT_RATIO] = "FIN_ASPECT_RATIO_OUTSIDE_DATA",
    [AERO_D_FIN_THICKNESS] = "FIN_THICKNESS_OUTSIDE_DATA",
    [AERO_D_DAMPING_SINGLE_PLANE] = "DAMPING_SINGLE_PLANE",
    [AERO_D_DAMPING_NEGATIVE] = "DAMPING_NEGATIVE",
    [AERO_D_NO_PITCH_INERTIA] = "NO_PITCH_INERTIA",
};

const char *aero_code_name(aero_code c)
{
    return (c >= 0 && c < AERO_D_COUNT && NAMES[c]) ? NAMES[c] : "UNKNOWN";
}

aero_code_kind aero_code_kind_of(aero_code c)
{
    if (c < AERO_D_TABLE_CLAMPED)
        return AERO_KIND_VALIDATION;
    return c < AERO_D_NO_CG ? AERO_KIND_NOTE : AERO_KIND_STABILITY;
}

const char *aero_severity_name(aero_severity s)
{
    return s == AERO_INFO ? "info" : s == AERO_WARNING ? "warning" : "error";
}

aero_diags aero_diags_over(aero_diag *store, size_t cap)
{
    aero_diags s = {store, store ? cap : 0, 0, 0};
    return s;
}

aero_diag aero_diag_make(aero_code code, aero_severity severity, aero_path at)
{
    aero_diag d;
    memset(&d, 0, sizeof d);
    d.code = code;
    d.severity = severity;
    d.at = at;
    return d;
}

static bool same_text(const char *a, const char *b)
{
    return a == b || (a && b && strcmp(a, b) == 0);
}

/* How far v lies outside [lo, hi] (0 inside). */
static double excess(double v, double lo, double hi)
{
    return v < lo ? lo - v : v > hi ? v - hi : 0.0;
}

/* The earlier diagnostic d repeats, or NULL. Validation diagnostics are
 * each their own: every broken rule is reported. */
static aero_diag *repeated(aero_diags *sink, const aero_diag *d)
{
    if (aero_code_kind_of(d->code) == AERO_KIND_VALIDATION)
        return NULL;
    for (size_t i = 0; i < sink->n; ++i) {
        aero_diag *o = &sink->items[i];
        if (o->code == d->code && o->at.part == d->at.part && o->at.index == d->at.index &&
            same_text(o->source, d->source) && same_text(o->parameter, d->parameter))
            return o;
    }
    return NULL;
}

void aero_diag_add(aero_diags *sink, const aero_diag *d)
{
    if (!sink || !d)
        return;   /* a caller that wants no diagnostics passes no sink */
    aero_diag *o = repeated(sink, d);
    if (o) {
        if (d->verdict && !o->verdict) {
            /* a stability rule taking up a method's note as a reason */
            o->verdict = true;
            if (d->severity > o->severity)
                o->severity = d->severity;
            return;
        }
        if (excess(d->value, d->lo, d->hi) > excess(o->value, o->lo, o->hi))
            o->value = d->value;
        o->count++;
        return;
    }
    if (sink->n >= sink->cap) {
        sink->dropped++;
        return;
    }
    sink->items[sink->n] = *d;
    sink->items[sink->n].count = 1;
    sink->n++;
}
