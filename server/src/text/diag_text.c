/* The English of the diagnostics: every code's sentence with its numbers
 * (lengths in the request's unit), and the JSON pointer of the input it
 * concerns. The core emits codes and numbers; this is the one place they
 * are worded. */
#include "text/diag_text.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aero/constants.h"
#include "json/jw.h"
#include "text/messages.h"

/* printf's %.Pg of v for a message, by the number writer (jw_g): a reply's
 * messages otherwise spend most of their time in printf's floating-point
 * conversion. Each use is a buffer of its own, alive to the end of the
 * statement's block. */
#define G(p, v) jw_g((char[JW_NUMBER_MAX]){0}, (p), (v))

const char *aerod_field_name(aero_field f)
{
    switch (f) {
    case AERO_FIELD_NONE: return "";
    case AERO_FIELD_REFERENCE_DIAMETER: return "reference_diameter";
    case AERO_FIELD_BODY: return "body";
    case AERO_FIELD_FIN_SETS: return "fin_sets";
    case AERO_FIELD_SHAPE_PARAMETER: return "shape_parameter";
    case AERO_FIELD_LENGTH: return "length";
    case AERO_FIELD_DIAMETER: return "diameter";
    case AERO_FIELD_FORE_DIAMETER: return "fore_diameter";
    case AERO_FIELD_AFT_DIAMETER: return "aft_diameter";
    case AERO_FIELD_COUNT: return "count";
    case AERO_FIELD_ROOT_CHORD: return "root_chord";
    case AERO_FIELD_TIP_CHORD: return "tip_chord";
    case AERO_FIELD_SPAN: return "span";
    case AERO_FIELD_SWEEP_LENGTH: return "sweep_length";
    case AERO_FIELD_SWEEP_ANGLE: return "sweep_angle_deg";
    case AERO_FIELD_THICKNESS: return "thickness";
    case AERO_FIELD_POSITION: return "position";
    case AERO_FIELD_PLANFORM: return "planform";
    case AERO_FIELD_POINTS: return "points";
    case AERO_FIELD_CG: return "cg";
    case AERO_FIELD_CG_BURNOUT: return "cg_burnout";
    case AERO_FIELD_MASS: return "mass";
    case AERO_FIELD_PITCH_INERTIA: return "pitch_inertia";
    case AERO_FIELD_NOZZLE_EXIT_DIAMETER: return "nozzle_exit_diameter";
    case AERO_FIELD_ROUGHNESS: return "roughness";
    case AERO_FIELD_OUTER_DIAMETER: return "outer_diameter";
    case AERO_FIELD_INNER_DIAMETER: return "inner_diameter";
    case AERO_FIELD_HEIGHT: return "height";
    case AERO_FIELD_MACH: return "mach";
    case AERO_FIELD_ALPHA: return "alpha_deg";
    case AERO_FIELD_ALTITUDE: return "altitude";
    case AERO_FIELD_ALPHA_MACH: return "alpha_mach";
    case AERO_FIELD_TRANSITION_REYNOLDS: return "transition_reynolds";
    case AERO_FIELD_EXCRESCENCE: return "excrescence_allowance";
    case AERO_FIELD_FACTOR: return "factor";
    case AERO_FIELD_CD: return "cd";
    case AERO_FIELD_WIND_SPEED: return "wind_speed";
    case AERO_FIELD_RAIL_EXIT_SPEED: return "rail_exit_speed";
    case AERO_FIELD_GUST_SPEED: return "gust_speed";
    case AERO_FIELD_PROFILE: return "profile";
    case AERO_FIELD_STAGE: return "stage";
    case AERO_FIELD_PEAK_MACH: return "peak_mach";
    case AERO_FIELD_PEAK_ALTITUDE: return "peak_altitude";
    case AERO_FIELD_CG_POSITIONS: return "cg_positions";
    case AERO_FIELD_MIN_MARGIN: return "min_margin_calibers";
    case AERO_FIELD_RECOMMENDED_MARGIN: return "recommended_margin_calibers";
    case AERO_FIELD_WEATHERCOCK: return "weathercock_calibers";
    case AERO_FIELD_SLENDER_CALIBERS: return "slender_calibers";
    case AERO_FIELD_GUST_LIMIT: return "gust_limit_deg";
    case AERO_FIELD_DAMPING_SPEED: return "damping_speed";
    case AERO_FIELD_UNITS: return "units";
    case AERO_FIELD_FIN_POSITION: return "fin_position";
    case AERO_FIELD_FIN_SPAN: return "fin_span";
    case AERO_FIELD_FIN_THICKNESS: return "fin_thickness";
    }
    return "";
}

/* The JSON pointer of a part of the request. */
static int part_prefix(aero_path at, char *buf, size_t cap)
{
    switch (at.part) {
    case AERO_PART_VEHICLE: return snprintf(buf, cap, "/vehicle");
    case AERO_PART_NOSE: return snprintf(buf, cap, "/vehicle/nose");
    case AERO_PART_BODY: return snprintf(buf, cap, "/vehicle/body/%zu", at.index);
    case AERO_PART_FIN_SET: return snprintf(buf, cap, "/vehicle/fin_sets/%zu", at.index);
    case AERO_PART_MASS: return snprintf(buf, cap, "/vehicle/mass");
    case AERO_PART_SURFACE: return snprintf(buf, cap, "/vehicle/surface");
    case AERO_PART_LAUNCH_LUG: return snprintf(buf, cap, "/vehicle/launch_lug");
    case AERO_PART_RAIL_BUTTONS: return snprintf(buf, cap, "/vehicle/rail_buttons");
    case AERO_PART_CONDITIONS: return snprintf(buf, cap, "/conditions");
    case AERO_PART_CALIBRATION: return snprintf(buf, cap, "/conditions/drag_calibration");
    case AERO_PART_LAUNCH: return snprintf(buf, cap, "/launch");
    case AERO_PART_FLIGHT: return snprintf(buf, cap, "/flight");
    case AERO_PART_TOLERANCES: return snprintf(buf, cap, "/vehicle/tolerances");
    }
    return snprintf(buf, cap, "%s", "");
}

/* The list fields, whose path index is the item's. */
static bool is_list(aero_path at)
{
    return (at.part == AERO_PART_CONDITIONS &&
            (at.field == AERO_FIELD_MACH || at.field == AERO_FIELD_ALPHA)) ||
           (at.part == AERO_PART_FLIGHT && at.field == AERO_FIELD_CG_POSITIONS);
}

void aerod_path_pointer(aero_path at, char *buf, size_t cap)
{
    int n = part_prefix(at, buf, cap);
    if (n < 0 || (size_t)n >= cap || at.field == AERO_FIELD_NONE)
        return;
    if (at.has_item)
        snprintf(buf + n, cap - (size_t)n, "/%s/%zu", aerod_field_name(at.field), at.item);
    else if (is_list(at))
        snprintf(buf + n, cap - (size_t)n, "/%s/%zu", aerod_field_name(at.field), at.index);
    else
        snprintf(buf + n, cap - (size_t)n, "/%s", aerod_field_name(at.field));
}

void aerod_diag_pointer(const aero_diag *d, char *buf, size_t cap)
{
    switch (d->axis) {
    case AERO_AXIS_MACH: snprintf(buf, cap, "/conditions/mach"); break;
    case AERO_AXIS_ALPHA: snprintf(buf, cap, "/conditions/alpha_deg"); break;
    case AERO_AXIS_NONE: aerod_path_pointer(d->at, buf, cap); break;
    }
}

/* ---- Validation ------------------------------------------------------- */

static const char *rule_text(aero_code r)
{
    switch (r) {
    case AERO_D_NOT_FINITE: return "must be a finite number";
    case AERO_D_NOT_POSITIVE: return "must be greater than zero";
    case AERO_D_NEGATIVE: return "must not be negative";
    case AERO_D_OUT_OF_RANGE: return "is outside the allowed range";
    case AERO_D_DIAMETER_MISMATCH:
        return "does not match the aft diameter of the component ahead of it";
    case AERO_D_FINS_OFF_AFT_END:
        return "puts the root chord's trailing edge past the aft end of the body";
    case AERO_D_FINS_ON_NOSE: return "puts the root leading edge on the nose";
    case AERO_D_OUTSIDE_VEHICLE: return "lies outside the vehicle";
    case AERO_D_TOO_MANY: return "has more entries than the model holds";
    case AERO_D_MISSING: return "is required";
    case AERO_D_TUBE_DIAMETERS: return "a tube has one diameter";
    case AERO_D_NOT_FOR_PLANFORM:
        return "is not an input of this fin planform: a trapezoidal fin set takes root_chord, "
               "tip_chord, span and a sweep, an elliptical one root_chord and span, a "
               "free_form one points";
    case AERO_D_OUTLINE_START:
        return "must be the root leading edge, [0, 0]: the outline starts there";
    case AERO_D_OUTLINE_END:
        return "must lie on the root (y = 0) aft of its leading edge (x > 0): the outline "
               "ends at the root trailing edge";
    case AERO_D_OUTLINE_CROSSING:
        return "is the start of an edge that crosses or touches another: the outline must be a "
               "simple polygon";
    case AERO_D_SWEEP_TOO_STEEP:
        return "sweeps the leading edge back or forward more than 89 degrees for this span, "
               "the limit of sweep_angle_deg";
    case AERO_D_FINS_CROWDED:
        return "puts more fins around one station than the model holds: fin sets whose root "
               "chords overlap share the body's circumference there";
    case AERO_D_FIN_BEYOND_VEHICLE:
        return "puts the fin further beyond the nose tip or the aft end than the vehicle is long";
    case AERO_D_LONGER_THAN_BODY: return "is longer than the body it lies along";
    case AERO_D_NO_FIN_THICKNESS:
        return "is a tolerance on the fins' thickness, but no fin set has a thickness: give "
               "the fin sets' thickness or leave it out";
    default: break;
    }
    return "is invalid";
}

/* What a field holds, for showing its SI value to the client. */
static aerod_quantity field_quantity(aero_field f)
{
    switch (f) {
    case AERO_FIELD_PLANFORM:
    case AERO_FIELD_POINTS: return AEROD_Q_PLAIN;   /* a kind, a count of points */
    case AERO_FIELD_SWEEP_ANGLE:
    case AERO_FIELD_ALPHA: return AEROD_Q_ANGLE;
    case AERO_FIELD_NONE:
    case AERO_FIELD_BODY:
    case AERO_FIELD_FIN_SETS:
    case AERO_FIELD_SHAPE_PARAMETER:
    case AERO_FIELD_COUNT:
    case AERO_FIELD_MASS:
    case AERO_FIELD_PITCH_INERTIA:
    case AERO_FIELD_MACH:
    case AERO_FIELD_ALTITUDE:
    case AERO_FIELD_ALPHA_MACH:
    case AERO_FIELD_TRANSITION_REYNOLDS:
    case AERO_FIELD_EXCRESCENCE:
    case AERO_FIELD_FACTOR:
    case AERO_FIELD_CD:
    case AERO_FIELD_WIND_SPEED:
    case AERO_FIELD_RAIL_EXIT_SPEED:
    case AERO_FIELD_GUST_SPEED:
    case AERO_FIELD_PROFILE:
    case AERO_FIELD_STAGE:
    case AERO_FIELD_PEAK_MACH:
    case AERO_FIELD_PEAK_ALTITUDE:
    case AERO_FIELD_MIN_MARGIN:
    case AERO_FIELD_RECOMMENDED_MARGIN:
    case AERO_FIELD_WEATHERCOCK:
    case AERO_FIELD_SLENDER_CALIBERS:
    case AERO_FIELD_GUST_LIMIT:
    case AERO_FIELD_DAMPING_SPEED:
    case AERO_FIELD_UNITS: return AEROD_Q_PLAIN;
    default: return AEROD_Q_LENGTH;
    }
}

/* What the value of a diagnostic about at holds: a point of an outline is
 * lengths, the outline itself its count of points. */
static aerod_quantity path_quantity(aero_path at)
{
    return at.field == AERO_FIELD_POINTS && at.has_item ? AEROD_Q_LENGTH : field_quantity(at.field);
}

/* The unit a value about at is shown in, for sentences ("" for none). */
static const char *unit_text(aero_path at, const aerod_unit *u)
{
    switch (at.field) {
    case AERO_FIELD_MASS: return "kg";
    case AERO_FIELD_PITCH_INERTIA: return "kg m^2";
    default: break;
    }
    switch (path_quantity(at)) {
    case AEROD_Q_LENGTH: return u->name;
    case AEROD_Q_ANGLE: return "deg";
    default: return "";
    }
}

/* The sentence after the rule text: the value and the limit it broke. */
static void detail(const aero_diag *is, const aerod_unit *u, char *buf, size_t cap)
{
    aerod_quantity q = path_quantity(is->at);
    const char *ut = unit_text(is->at, u);
    const char *sp = *ut ? " " : "";
    double v = aerod_shown(u, q, is->value), lo = aerod_shown(u, q, is->lo);
    double hi = aerod_shown(u, q, is->hi);
    switch (is->code) {
    case AERO_D_OUT_OF_RANGE:
    case AERO_D_OUTSIDE_VEHICLE:
    case AERO_D_TOO_MANY:
    case AERO_D_SWEEP_TOO_STEEP:
        snprintf(buf, cap, " (got %s%s%s; allowed %s to %s%s%s)", G(6, v), sp, ut, G(6, lo),
                 G(6, hi), sp, ut);
        break;
    case AERO_D_FINS_CROWDED:
        snprintf(buf, cap, " (%.0f fins there; at most %.0f)", is->value, is->hi);
        break;
    case AERO_D_FIN_BEYOND_VEHICLE:
        /* the value is a station along the vehicle whatever the field */
        snprintf(buf, cap, " (it reaches %s %s from the nose tip; allowed %s to %s %s)",
                 G(6, aerod_shown(u, AEROD_Q_LENGTH, is->value)), u->name,
                 G(6, aerod_shown(u, AEROD_Q_LENGTH, is->lo)),
                 G(6, aerod_shown(u, AEROD_Q_LENGTH, is->hi)), u->name);
        break;
    case AERO_D_LONGER_THAN_BODY:
        snprintf(buf, cap, " (%s%s %s; the body, the nose excluded, is %s %s long)",
                 is->at.part == AERO_PART_RAIL_BUTTONS ? "count x diameter, the buttons in a row "
                                                         "along the rail: "
                                                       : "got ",
                 G(6, v), u->name, G(6, hi), u->name);
        break;
    case AERO_D_DIAMETER_MISMATCH:
    case AERO_D_TUBE_DIAMETERS:
        snprintf(buf, cap, " (got %s%s%s, expected %s%s%s)", G(6, v), sp, ut, G(6, lo), sp, ut);
        break;
    case AERO_D_FINS_ON_NOSE:
        snprintf(buf, cap, " (root leading edge at %s%s%s; the nose ends at %s%s%s)", G(6, v), sp,
                 ut, G(6, lo), sp, ut);
        break;
    case AERO_D_FINS_OFF_AFT_END:
        snprintf(buf, cap, " (root trailing edge at %s%s%s; the body ends at %s%s%s)", G(6, v), sp,
                 ut, G(6, hi), sp, ut);
        break;
    case AERO_D_OUTLINE_START:
    case AERO_D_OUTLINE_END:
        snprintf(buf, cap, " (got [%s, %s]%s%s)", G(6, v), G(6, lo), sp, ut);
        break;
    case AERO_D_OUTLINE_CROSSING:
        snprintf(buf, cap, " (it meets the edge from point %.0f)", is->value);
        break;
    case AERO_D_MISSING:
    case AERO_D_NO_FIN_THICKNESS:
    case AERO_D_NOT_FOR_PLANFORM: buf[0] = '\0'; break;
    default: snprintf(buf, cap, " (got %s%s%s)", G(6, v), sp, ut); break;
    }
}

void aerod_validation_message(const aero_diag *d, const aerod_unit *u, char *buf, size_t cap)
{
    aerod_quantity q = path_quantity(d->at);
    char more[160];
    switch (d->code) {
    case AERO_D_LIMIT:
        snprintf(buf, cap, AEROD_MSG_MUST_LIE_IN_GOT, aerod_shown(u, q, d->lo),
                 aerod_shown(u, q, d->hi), aerod_shown(u, q, d->value));
        break;
    case AERO_D_LIMIT_POSITIVE: snprintf(buf, cap, AEROD_MSG_MUST_BE_GREATER_THAN_ZERO); break;
    case AERO_D_NOZZLE_TOO_LARGE:
        snprintf(buf, cap, "must not exceed the aft diameter of the body (%s %s)",
                 G(6, aerod_shown(u, AEROD_Q_LENGTH, d->hi)), u->name);
        break;
    case AERO_D_LUG_BORE: snprintf(buf, cap, "must be less than outer_diameter"); break;
    case AERO_D_DEGENERATE:
        snprintf(buf, cap,
                 "the vehicle's total normal-force slope is not positive: it has no "
                 "centre of pressure (add or enlarge fins)");
        break;
    case AERO_D_NOT_POSITIVE:
        if (d->at.field == AERO_FIELD_POINTS && d->at.has_item) {
            snprintf(buf, cap,
                     "must lie above the root (y > 0): only the first and last points of the "
                     "outline lie on it (got y = %s %s)",
                     G(6, aerod_shown(u, q, d->value)), u->name);
            break;
        }
        detail(d, u, more, sizeof more);
        snprintf(buf, cap, "%s%s", rule_text(d->code), more);
        break;
    default:
        detail(d, u, more, sizeof more);
        snprintf(buf, cap, "%s%s", rule_text(d->code), more);
        break;
    }
}

bool aerod_diag_unit_dependent(const aero_diag *d)
{
    return d->code == AERO_D_LIMIT && path_quantity(d->at) != AEROD_Q_PLAIN &&
           path_quantity(d->at) != AEROD_Q_ANGLE;
}

void aerod_diag_error(const aero_diag *d, const aerod_unit *u, aerod_errors *errs)
{
    char ptr[AEROD_POINTER_MAX], msg[384];
    aerod_path_pointer(d->at, ptr, sizeof ptr);
    aerod_validation_message(d, u, msg, sizeof msg);
    switch (d->code) {
    case AERO_D_LIMIT:
    case AERO_D_LIMIT_POSITIVE:
    case AERO_D_NOZZLE_TOO_LARGE:
    case AERO_D_LUG_BORE:
        /* the input's accepted range: the request's own fault, not the vehicle's */
        aerod_errors_add(errs, "out_of_range", NULL, ptr, "%s", msg);
        break;
    case AERO_D_DEGENERATE:
        aerod_errors_add(errs, "degenerate_vehicle", NULL, ptr, "%s", msg);
        break;
    default:
        aerod_errors_add(errs, "invalid_vehicle", aero_code_name(d->code), ptr, "%s", msg);
        break;
    }
}

/* ---- The methods' notes ----------------------------------------------- */

/* A drag term's name in words ("skin_friction" -> "skin-friction"). */
static const char *drag_term_words(const char *term)
{
    if (strcmp(term, "skin_friction") == 0)
        return "skin-friction";
    if (strcmp(term, "form") == 0)
        return "form (thickness and blunt edges)";
    return term;
}

static void note_sentence(const aero_diag *n, char *b, size_t cap)
{
    const char *src = n->source ? n->source : "";
    const char *par = n->parameter ? n->parameter : "";
    switch (n->code) {
    case AERO_D_TABLE_CLAMPED:
        snprintf(b, cap,
                 "%s = %s lies outside the table %s (%s to %s): the value at its edge is used", par,
                 G(6, n->value), src, G(6, n->lo), G(6, n->hi));
        break;
    case AERO_D_NOSE_FINENESS:
    case AERO_D_BODY_LENGTH:
    case AERO_D_VEHICLE_LENGTH:
    case AERO_D_BOATTAIL_LENGTH:
    case AERO_D_BOATTAIL_RATIO:
    case AERO_D_BOATTAIL_SLOPE:
    case AERO_D_MACH_RANGE:
    case AERO_D_ALPHA_RANGE:
        snprintf(b, cap, "%s = %s is outside the range of %s (%s to %s, paper section 8)", par,
                 G(6, n->value), src, G(6, n->lo), G(6, n->hi));
        break;
    case AERO_D_REYNOLDS_RANGE:
        snprintf(b, cap, "body Reynolds number %s is outside the range of %s (%.0e to %.0e)",
                 G(3, n->value), src, n->lo, n->hi);
        break;
    case AERO_D_BOATTAIL_SEPARATION:
        snprintf(b, cap,
                 "boat-tail half-angle %s deg exceeds %s deg: the flow separates, which "
                 "the lift given (attached flow) does not model; the boat-tail then only adds "
                 "drag instead of relieving the base",
                 G(3, n->value), G(6, n->hi));
        break;
    case AERO_D_NOSE_NOT_TANGENT_OGIVE:
        snprintf(b, cap,
                 "the ESDU forebody tables are for tangent ogives: this nose takes their "
                 "CN_alpha and its own Barrowman CP scaled by the tangent ogive's Mach variation");
        break;
    case AERO_D_FIN_MODEL_ASPIRE:
        snprintf(b, cap,
                 "fin set %zu is the Aspire planform (aspect ratio %s, taper %s): "
                 "the paper's ESDU tables are used",
                 n->at.index, G(3, n->value), G(3, n->hi));
        break;
    case AERO_D_FIN_MODEL_GENERAL:
        snprintf(b, cap,
                 "fin set %zu (aspect ratio %s, taper %s) is not the Aspire planform "
                 "(2.029, 0.327): the general fin model is used",
                 n->at.index, G(3, n->value), G(3, n->hi));
        break;
    case AERO_D_FINS_ROLL_DEPENDENT:
        snprintf(b, cap,
                 "%.0f fin%s: the lift depends on the roll angle (none in the plane of the "
                 "fins); CN_alpha is the average over roll",
                 n->value, n->value > 1 ? "s" : "");
        break;
    case AERO_D_FIN_FIN_INTERFERENCE:
        snprintf(b, cap,
                 "%.0f fins: the fin-fin interference factor %s is applied (Niskanen, "
                 "OpenRocket technical documentation, table 3.3)",
                 n->value, G(3, n->lo));
        break;
    case AERO_D_TRANSITION_BARROWMAN:
        snprintf(b, cap,
                 "body component %zu is a mid-body transition: the paper has no ESDU data "
                 "for it; Barrowman's 3.10 and 3.14 are used at every Mach",
                 n->at.index);
        break;
    case AERO_D_CARRY_OVER_ASPIRE_DATA:
        snprintf(b, cap,
                 "above Mach 1 the fin-lift carry-over K_B(T) and its CP come from the "
                 "Aspire fin's %s graphs, used for this fin set too",
                 src);
        break;
    case AERO_D_CARRY_OVER_SEPARATED:
        snprintf(b, cap,
                 "only %.0f %% of this fin set's root chord lies over attached body flow; the "
                 "rest is over a boat-tail steeper than %s deg, where the flow separates, so "
                 "the fins' carry-over onto the body (K_B(T)) is reduced in proportion",
                 100.0 * n->value, G(6, n->hi));
        break;
    case AERO_D_TRANSONIC_CP:
        snprintf(b, cap,
                 "Mach %s is in the transonic zone (%s to %s), where the ESDU data are "
                 "sketchy: the CP movement there is not modelled and a large part of a calibre "
                 "of margin can vanish",
                 G(6, n->value), G(6, n->lo), G(6, n->hi));
        break;
    case AERO_D_VISCOUS_TURBULENT:
        snprintf(b, cap,
                 "the viscous corrections (equ. 5.2, 5.3) assume a fully turbulent "
                 "boundary layer: reasonable for supersonic flight and HPR vehicles, not for "
                 "small model rockets");
        break;
    case AERO_D_FIN_THICKNESS_MISSING:
        snprintf(b, cap,
                 "fin set %zu has no thickness: its drag has no thickness, leading-edge "
                 "or wave terms (give thickness)",
                 n->at.index);
        break;
    case AERO_D_NOSE_WAVE_DRAG_CONE:
        snprintf(b, cap,
                 "the nose's supersonic wave drag is that of its equivalent cone "
                 "(half-angle %s deg, %s): an upper estimate for ogive and Haack shapes",
                 G(3, n->value), src);
        break;
    case AERO_D_FINS_FRONTAL_AREA:
        snprintf(b, cap,
                 "the fins' edges present %.0f %% of the body's frontal area, over %.0f %%: "
                 "their pressure and base drag dominate the build-up (give thinner fins, or "
                 "rounded or airfoil sections)",
                 100.0 * n->value, 100.0 * n->hi);
        break;
    case AERO_D_DRAG_ABOVE_GENERIC:
        snprintf(b, cap,
                 "at Mach %s the build-up's CD is %s times the paper's generic curve (%s): its "
                 "largest term is the %s drag, %.0f %% of the total (drag.components)",
                 G(6, n->mach), G(2, n->value), src, drag_term_words(par), 100.0 * n->extra);
        break;
    case AERO_D_DRAG_FLIGHT_AVERAGE:
        snprintf(b, cap,
                 "flown drag has averaged about 0.5 subsonic and 0.6 supersonic, more than "
                 "build-ups predict (%s, 'the missing drag conundrum'): calibrate with flight data "
                 "(conditions.drag_calibration)",
                 src);
        break;
    default: snprintf(b, cap, "%s", aero_code_name(n->code)); break;
    }
}

/* ---- The stability findings ------------------------------------------ */

/* Lengths in the request's unit. */
static double L1(const aerod_text_ctx *r, double m)
{
    return aerod_shown(r->unit, AEROD_Q_LENGTH, m);
}

/* "the CG at 175 mm (vehicle.mass.cg)". */
static void cg_words(const aerod_text_ctx *r, const aero_cg_stability *c, char *buf, size_t cap)
{
    const char *u = r->unit->name;
    switch (c->kind) {
    case AERO_CG_LAUNCH:
        snprintf(buf, cap, "the CG at %s %s (vehicle.mass.cg)", G(6, L1(r, c->x)), u);
        break;
    case AERO_CG_BURNOUT:
        snprintf(buf, cap, "the burnout CG at %s %s (vehicle.mass.cg_burnout)", G(6, L1(r, c->x)),
                 u);
        break;
    case AERO_CG_POSITION:
        snprintf(buf, cap, "the CG at %s %s (flight.cg_positions[%zu])", G(6, L1(r, c->x)), u,
                 c->index);
        break;
    }
}

/* "at Mach 1.1 (extended method)" or "by the Barrowman method". */
static void where_words(const aero_diag *f, char *buf, size_t cap)
{
    if (f->method == AERO_METHOD_EXTENDED && f->has_mach)
        snprintf(buf, cap, "at Mach %s (extended method)", G(6, f->mach));
    else
        snprintf(buf, cap, "by the Barrowman method");
}

aerod_text_ctx aerod_text_ctx_of(const aerod_analysis *a)
{
    return (aerod_text_ctx){.unit = a->unit,
                            .stab = &a->stab,
                            .unc = a->has_unc ? &a->unc_summary : NULL,
                            .unc_points = a->has_unc ? a->unc : NULL};
}

/* Where a method band comes from: "the transonic validation error". The
 * regimes are the validation suite's (aeroi_regime_of, method_error.c). */
static void band_source_words(const aero_unc_point *u, char *buf, size_t cap)
{
    const char *regime = u->mach <= 0.8 ? "subsonic" : u->mach < 1.2 ? "transonic" : "supersonic";
    const char *tol = u->input_band > 0.0 ? " and the design's tolerances" : "";
    switch (u->method_source) {
    case AERO_UNC_SOURCE_VALIDATION:
        snprintf(buf, cap, "the %s validation error%s", regime, tol);
        break;
    case AERO_UNC_SOURCE_PAPER:
        snprintf(buf, cap, "the paper's section 8 tolerances%s", tol);
        break;
    case AERO_UNC_SOURCE_NONE: snprintf(buf, cap, "%s", *tol ? tol + 5 : "no source"); break;
    }
}

/* One change that brings the worst case (or the nominal margin) to the
 * threshold, in words. */
static int change_words(const aerod_text_ctx *r, aero_unc_input i, double x, char *b, size_t cap)
{
    double v = fabs(L1(r, x));
    const char *u = r->unit->name;
    switch (i) {
    case AERO_UNC_CG:
        return snprintf(b, cap, "move the CG %s %s %s", G(3, v), u, x < 0.0 ? "forward" : "aft");
    case AERO_UNC_FIN_SPAN:
        return snprintf(b, cap, x < 0.0 ? "cut %s %s of fin span" : "add %s %s of fin span",
                        G(3, v), u);
    case AERO_UNC_FIN_POSITION:
        return snprintf(b, cap, "move the fins %s %s %s", G(3, v), u, x < 0.0 ? "forward" : "aft");
    case AERO_UNC_ROOT_CHORD:
        return snprintf(b, cap, "%s the root chord by %s %s", x < 0.0 ? "shorten" : "lengthen",
                        G(3, v), u);
    case AERO_UNC_NOSE_LENGTH:
        return snprintf(b, cap, "%s the nose by %s %s", x < 0.0 ? "shorten" : "lengthen", G(3, v),
                        u);
    default: return snprintf(b, cap, "%s", "");
    }
}

/* "; for a worst case of 1 calibres, move the CG 28 mm forward, or add 11
 * mm of fin span, or ..." ("for a nominal margin" when the verdict reads
 * it): the nose length's change (which moves the CG too) is left to the
 * reply; the first three changes the analysis found, in the order a
 * builder reaches for them; the reply's stability.uncertainty.changes
 * holds every one. */
static void changes_words(const aerod_text_ctx *r, char *b, size_t cap)
{
    static const aero_unc_input ORDER[] = {AERO_UNC_CG, AERO_UNC_FIN_SPAN, AERO_UNC_FIN_POSITION,
                                           AERO_UNC_ROOT_CHORD};
    const aero_uncertainty_summary *s = r->unc;
    size_t n = 0, len = 0;
    b[0] = '\0';
    for (size_t j = 0; j < sizeof ORDER / sizeof ORDER[0] && n < 3; ++j) {
        aero_unc_input i = ORDER[j];
        if (!s->has_change[i] || !(s->change[i] != 0.0) || len >= cap)
            continue;
        if (n)
            len += (size_t)snprintf(b + len, cap - len, ", or ");
        else
            len += (size_t)snprintf(b + len, cap - len, "; for a %s of %s calibres, ",
                                    s->nominal ? "nominal margin" : "worst case",
                                    G(6, s->threshold));
        if (len < cap)
            len += (size_t)change_words(r, i, s->change[i], b + len, cap - len);
        ++n;
    }
}

/* The margin the thresholds used with its nominal value, band and its
 * source, and the changes that reach the threshold: "worst-case static
 * margin 0.72 calibres (5.1 % of the length) at Mach 0.9 (extended method)
 * with the CG at ... (nominal 1.4 there less a band of 0.68 calibres from
 * the transonic validation error; the lowest nominal 1.35)". */
static void uncertain_margin_words(const aerod_text_ctx *r, const aero_stability_result *s,
                                   const aero_diag *f, const char *where, const char *cgw, char *b,
                                   size_t cap)
{
    const aero_unc_point *u = &r->unc_points[s->used_point];
    const aero_unc_point *w = &r->unc_points[r->unc->worst_point];
    char src[96];
    band_source_words(u, src, sizeof src);
    char lowest[96] = "", at[32] = "by Barrowman";
    if (w->method == AERO_METHOD_EXTENDED)
        snprintf(at, sizeof at, "at Mach %s", G(6, w->mach));
    if (s->used_point != r->unc->nominal_point)
        snprintf(lowest, sizeof lowest, "; the nominal margin is lowest, %s calibres, %s",
                 G(3, r->unc->nominal_min),
                 r->unc->nominal_point == 0 ? "by Barrowman" : "elsewhere");
    if (s->limits.nominal_margin)
        snprintf(b, cap,
                 "the nominal static margin is %s calibres (%s %% of the length) %s with %s "
                 "(worst case %s calibres %s, less a band of %s from %s)",
                 G(3, f->value), G(3, f->extra), where, cgw, G(3, w->worst), at, G(3, w->band),
                 src);
    else
        snprintf(b, cap,
                 "the worst-case static margin is %s calibres (%s %% of the length) %s with "
                 "%s (nominal %s less a band of %s calibres from %s%s)",
                 G(3, f->value), G(3, f->extra), where, cgw, G(3, u->margin), G(3, u->band), src,
                 lowest);
}

static const char *const TABLE_ROWS[AERO_PROFILE_COUNT] = {"dead calm", "windy", "jetstream",
                                                           "transonic"};

/* The margin findings: the margin the thresholds used (with an
 * uncertainty, worst case or nominal, its band and source), the threshold
 * broken, and the changes that bring the worst case to the recommended
 * margin. */
static void margin_sentence(const aerod_text_ctx *r, const aero_stability_result *s,
                            const aero_diag *f, const char *where, const char *cgw, char *b,
                            size_t cap)
{
    const aero_stab_recommendation *rec = &s->rec;
    char head[384], changes[256] = "";
    if (s->has_uncertainty && r->unc && r->unc_points) {
        uncertain_margin_words(r, s, f, where, cgw, head, sizeof head);
        changes_words(r, changes, sizeof changes);
    } else {
        snprintf(head, sizeof head,
                 "the static margin %s %s calibres (%s %% of the length) %s with %s",
                 f->code == AERO_D_MARGIN_NEGATIVE ? "is" : "falls to", G(3, f->value),
                 G(3, f->extra), where, cgw);
    }
    switch (f->code) {
    case AERO_D_MARGIN_NEGATIVE:
        snprintf(b, cap, "%s: the CP lies ahead of the CG and the vehicle is unstable%s", head,
                 changes);
        break;
    case AERO_D_MARGIN_BELOW_MINIMUM:
        snprintf(b, cap, "%s, under the minimum of %s calibres%s%s", head, G(6, f->limit),
                 f->limit == AERO_STAB_MIN_MARGIN ? " (the paper's one calibre, section 4)"
                                                  : " in force",
                 changes);
        break;
    default:
        if (rec->overridden)
            snprintf(b, cap, "%s, under the recommended margin of %s calibres in force%s", head,
                     G(6, f->limit), changes);
        else
            snprintf(b, cap,
                     "%s, under the %s calibres the paper's table (its Ref. 5) suggests for a %s "
                     "flight, stage %d%s%s",
                     head, G(6, f->limit), TABLE_ROWS[rec->governing], rec->stage,
                     rec->slender ? ", with 1.0 added for a very long, slender vehicle" : "",
                     changes);
        break;
    }
}

static void stability_sentence(const aerod_text_ctx *r, const aero_stability_result *s,
                               const aero_diag *f, char *b, size_t cap)
{
    char cgw[160] = "", where[64] = "";
    if (f->has_cg && f->cg < s->n_cg)
        cg_words(r, &s->cg[f->cg], cgw, sizeof cgw);
    where_words(f, where, sizeof where);
    const aero_stab_recommendation *rec = &s->rec;
    const char *u = r->unit->name;
    switch (f->code) {
    case AERO_D_NO_CG:
        snprintf(b, cap,
                 "no CG is given (vehicle.mass.cg, vehicle.mass.cg_burnout or "
                 "flight.cg_positions): the stability cannot be established; the Barrowman CP "
                 "lies at %s %s, so the CG must lie ahead of %s %s for the minimum margin and of "
                 "%s %s for the recommended one",
                 G(6, L1(r, f->value)), u, G(6, L1(r, f->extra)), u, G(6, L1(r, f->limit)), u);
        break;
    case AERO_D_NO_FINS:
        snprintf(b, cap,
                 "the vehicle has no fins: a body alone has its centre of pressure near the nose "
                 "(Barrowman: %s %s from the tip), ahead of where any CG lies, and is not "
                 "statically stable",
                 G(6, L1(r, f->value)), u);
        break;
    case AERO_D_MARGIN_NEGATIVE:
    case AERO_D_MARGIN_BELOW_MINIMUM:
    case AERO_D_MARGIN_BELOW_RECOMMENDED: margin_sentence(r, s, f, where, cgw, b, cap); break;
    case AERO_D_MARGIN_WEATHERCOCK:
        snprintf(b, cap,
                 "the launch static margin is %s calibres (Barrowman) with %s, over %s: "
                 "so stable a vehicle weathercocks, turning into the wind as it leaves the rail",
                 G(3, f->value), cgw, G(6, f->limit));
        break;
    case AERO_D_CG_MOVES_AFT:
        snprintf(b, cap,
                 "the CG moves aft by %s %s over the burn, to %s: the static margin "
                 "falls from %s calibres at launch to %s %s",
                 G(6, L1(r, f->extra)), u, cgw, G(3, f->limit), G(3, f->value), where);
        break;
    case AERO_D_TRANSONIC_MARGIN_LOSS: {
        const aero_cg_stability *c = &s->cg[f->cg];
        snprintf(b, cap,
                 "the static margin falls by %s calibres through the transonic zone, "
                 "from %s at Mach %s to %s at Mach %s (extended method, %s)%s; the CP movement "
                 "in the zone is not modelled and the real loss may be larger",
                 G(3, f->value), G(3, c->subsonic_max), G(6, c->subsonic_max_mach),
                 G(3, c->transonic_min), G(6, c->transonic_min_mach), cgw,
                 f->value >= f->limit ? ": a large part of a calibre vanishes there" : "");
        break;
    }
    case AERO_D_TRANSONIC_NOT_ANALYSED:
        snprintf(b, cap,
                 "the flight goes transonic (%s) but the Mach sweep%s holds no point from "
                 "Mach %s to %s, where stability is reduced: add the zone to conditions.mach",
                 rec->derived[AERO_PROFILE_TRANSONIC] ? "flight.peak_mach" : "flight.profile",
                 s->has_peak_mach ? " inside the peak Mach" : "", G(6, f->limit), G(6, f->extra));
        break;
    case AERO_D_PEAK_MACH_BEYOND_SWEEP:
        snprintf(b, cap,
                 "the peak Mach %s lies beyond the Mach sweep, which ends at Mach %s: the "
                 "margins between them are not checked",
                 G(6, f->value), G(6, f->limit));
        break;
    case AERO_D_SLENDER_VEHICLE:
        snprintf(b, cap,
                 "the vehicle is %s calibres long, over %s: a very long, slender vehicle, "
                 "for which the paper's table adds %s calibre to the suggested margin",
                 G(3, f->value), G(6, f->limit), G(6, f->extra));
        break;
    case AERO_D_ALPHA_MARGIN_BELOW_MINIMUM:
        snprintf(b, cap,
                 "at Mach %s the static margin falls under %s calibres at an angle of "
                 "attack of %s deg with %s",
                 G(6, f->mach), G(6, f->limit), G(3, f->value), cgw);
        break;
    case AERO_D_ALPHA_MARGIN_ZERO:
        snprintf(b, cap,
                 "at Mach %s the static margin reaches zero at an angle of attack of %s "
                 "deg with %s: a gust giving that angle makes the vehicle tumble",
                 G(6, f->mach), G(3, f->value), cgw);
        break;
    case AERO_D_GUST_ANGLE_HIGH:
        snprintf(b, cap,
                 "a gust of %s m/s at the rail-exit speed of %s m/s gives an angle of attack "
                 "of %s deg (equ. 3.2), over %s deg: Barrowman's small-angle assumption fails and "
                 "the launcher is too short; the rail-exit speed must be at least %s m/s",
                 G(6, s->gust.gust_speed), G(6, s->gust.rail_exit_speed), G(3, f->value),
                 G(6, f->limit), G(3, f->extra));
        break;
    case AERO_D_GUST_MARGIN_NEGATIVE:
        snprintf(b, cap,
                 "at the gust angle of %s deg (Mach %s) the static margin is %s "
                 "calibres with %s: the vehicle is unstable in that gust and can tumble at rail "
                 "exit",
                 G(3, f->extra), G(6, f->mach), G(3, f->value), cgw);
        break;
    case AERO_D_GUST_MARGIN_BELOW_MINIMUM:
        snprintf(b, cap,
                 "at the gust angle of %s deg (Mach %s) the static margin is %s "
                 "calibres with %s, under the minimum of %s",
                 G(3, f->extra), G(6, f->mach), G(3, f->value), cgw, G(6, f->limit));
        break;
    case AERO_D_GUST_ANGLE_OUTSIDE_SWEEP:
        snprintf(b, cap,
                 "the gust angle at rail exit is %s deg but the angle-of-attack sweep "
                 "stops at %s deg: the margin at the gust angle is not known (extend "
                 "conditions.alpha_deg)",
                 G(3, f->value), G(6, f->limit));
        break;
    case AERO_D_FIN_ASPECT_RATIO:
        snprintf(b, cap,
                 "fin set %zu has an aspect ratio of %s (two fins as one wing), outside "
                 "%s to %s: its lift and CP at angle of attack, shaped on the Aspire fin's "
                 "(aspect ratio 2.029), are uncertain",
                 f->at.index, G(3, f->value), G(6, f->limit), G(6, f->extra));
        break;
    case AERO_D_FIN_THICKNESS:
        snprintf(b, cap,
                 "fin set %zu is %s %s thick, %s of its mean aerodynamic chord, over "
                 "%s: the ESDU fin data (93034, 90013) are for thin wings",
                 f->at.index, G(6, L1(r, f->extra)), u, G(3, f->value), G(6, f->limit));
        break;
    case AERO_D_DAMPING_SINGLE_PLANE:
        if (s->damping.oscillates)
            snprintf(b, cap,
                     "damping ratio %s, natural frequency %s Hz at %s m/s: this "
                     "single-plane analysis (pitch rotation only) underestimates the damping, "
                     "because the vehicle is also free to move laterally, which raises the "
                     "frequency and the damping (paper section 4, its Ref. 8)",
                     G(3, f->value), G(3, f->extra), G(6, s->damping.speed));
        else
            snprintf(b, cap,
                     "the damping moment is from a single-plane analysis (pitch rotation "
                     "only), which underestimates the damping: the vehicle is also free to move "
                     "laterally (paper section 4, its Ref. 8)");
        break;
    case AERO_D_DAMPING_NEGATIVE:
        snprintf(b, cap,
                 "the damping moment coefficient is %s N m s/rad at Mach %s: the "
                 "pitch oscillation is not damped",
                 G(3, f->value), G(3, f->mach));
        break;
    case AERO_D_NO_PITCH_INERTIA:
        snprintf(b, cap,
                 "no vehicle.mass.pitch_inertia is given: the natural frequency, the "
                 "damping ratio and the wavelength of yaw are not computed");
        break;
    default: note_sentence(f, b, cap); break;
    }
}

/* A part out of proportion to the vehicle, its sizes in the request's unit. */
static void implausible_sentence(const aero_diag *d, const aerod_unit *u, char *b, size_t cap)
{
    double v = aerod_shown(u, AEROD_Q_LENGTH, d->value);
    double lim = aerod_shown(u, AEROD_Q_LENGTH, d->limit);
    double dia = aerod_shown(u, AEROD_Q_LENGTH, d->extra);
    const char *n = u->name;
    switch (d->code) {
    case AERO_D_FIN_SETS_SHARE_STATION:
        snprintf(b, cap,
                 "the root chord of fin set %zu overlaps that of fin set %.0f over %s %s: the "
                 "sets are taken as interleaved around the body (their fins must not coincide), "
                 "and each set's lift is computed alone, without the interference between the "
                 "sets",
                 d->at.index, d->extra, G(6, v), n);
        break;
    case AERO_D_FIN_SPAN_LARGE:
        snprintf(b, cap,
                 "fin set %zu has a semi-span of %s %s, more than the vehicle's length (%s %s): "
                 "no rocket's fin is that large against its body",
                 d->at.index, G(6, v), n, G(6, lim), n);
        break;
    case AERO_D_LAUNCH_GUIDE_LARGE:
        snprintf(b, cap,
                 "%s %s is %s %s, more than the body's largest diameter (%s %s): a launch guide "
                 "is a small fitting sized to the launcher (a lug to a rod of 1/8 to 1/2 inch, a "
                 "button to a 1010 or 1515 rail), and its drag is that of a small protuberance",
                 d->at.part == AERO_PART_LAUNCH_LUG ? "the launch lug's" : "a rail button's",
                 aerod_field_name(d->at.field), G(6, v), n, G(6, dia), n);
        break;
    case AERO_D_ROUGHNESS_LARGE:
        snprintf(b, cap,
                 "a roughness height of %s %s is over 1/30 of the body's largest diameter "
                 "(%s %s, so %s %s): the equivalent sand-grain roughness rests on Nikuradse's "
                 "experiments, k/r 1/507 to 1/15; a coarser roughness is a change of shape, not "
                 "a surface finish, and its skin-friction drag is not known",
                 G(6, v), n, G(6, dia), n, G(6, lim), n);
        break;
    default: snprintf(b, cap, "%s", aero_code_name(d->code)); break;
    }
}

/* UNITS_SUSPECT: the size as written, the plausible sizes, and the size in
 * the unit that fits. */
static void units_sentence(const aero_diag *d, const aerod_unit *u, char *b, size_t cap)
{
    const aerod_unit *likely = d->parameter ? aerod_unit_find(d->parameter) : NULL;
    if (!likely) {
        snprintf(b, cap, "%s", aero_code_name(d->code));
        return;
    }
    double k = likely->metres / u->metres;   /* the figures read in the likely unit, in m */
    snprintf(b, cap,
             "the vehicle is %s %s long with a reference diameter of %s %s: no rocket is that "
             "size (%s to %s m long, %s mm to %s m across); read in %s it is %s m long and %s mm "
             "across: are its lengths in \"%s\", not \"%s\"?",
             G(6, aerod_shown(u, AEROD_Q_LENGTH, d->value)), u->name,
             G(6, aerod_shown(u, AEROD_Q_LENGTH, d->extra)), u->name,
             G(6, AEROD_PLAUSIBLE_LENGTH_MIN), G(6, AEROD_PLAUSIBLE_LENGTH_MAX),
             G(6, 1e3 * AEROD_PLAUSIBLE_DIAMETER_MIN), G(6, AEROD_PLAUSIBLE_DIAMETER_MAX),
             likely->name, G(6, d->value * k), G(6, 1e3 * d->extra * k), likely->name, u->name);
}

void aerod_diag_message(const aero_diag *d, const aerod_text_ctx *ctx, char *buf, size_t cap)
{
    switch (d->code) {
    case AERO_D_UNITS_SUSPECT: units_sentence(d, ctx->unit, buf, cap); return;
    case AERO_D_FIN_SETS_SHARE_STATION:
    case AERO_D_FIN_SPAN_LARGE:
    case AERO_D_LAUNCH_GUIDE_LARGE:
    case AERO_D_ROUGHNESS_LARGE: implausible_sentence(d, ctx->unit, buf, cap); return;
    default: break;
    }
    switch (aero_code_kind_of(d->code)) {
    case AERO_KIND_VALIDATION: aerod_validation_message(d, ctx->unit, buf, cap); break;
    case AERO_KIND_NOTE: note_sentence(d, buf, cap); break;
    case AERO_KIND_STABILITY: stability_sentence(ctx, ctx->stab, d, buf, cap); break;
    }
}

/* Why a fin set gets the model it gets (the reply's extended.fin_models). */
void aerod_fin_model_reason(const aero_ext_fin *f, char *buf, size_t cap)
{
    bool aspire = f->model == AERO_FIN_MODEL_ASPIRE;
    if (f->planform != AERO_PLANFORM_TRAPEZOIDAL) {
        snprintf(buf, cap,
                 "%s outline (aspect ratio %s, taper %s): the Aspire fin's ESDU tables are "
                 "for its trapezoid alone; Diederich below Mach 0.9, linear theory above, a "
                 "Hermite bridge between",
                 f->planform == AERO_PLANFORM_ELLIPTICAL ? "an elliptical" : "a free-form",
                 G(3, f->aspect_ratio), G(3, f->taper));
        return;
    }
    snprintf(buf, cap,
             aspire ? "aspect ratio %s and taper %s are within %.0f %% and %s of the "
                      "Aspire fin's 2.029 and 0.327: its ESDU tables apply"
                    : "aspect ratio %s and taper %s are not the Aspire fin's (2.029 within "
                      "%.0f %%, 0.327 within %s, unswept trailing edge): Diederich below "
                      "Mach 0.9, linear theory above, a Hermite bridge between",
             G(3, f->aspect_ratio), G(3, f->taper), AERO_ASPIRE_AR_TOLERANCE * 100.0,
             G(2, AERO_ASPIRE_TAPER_TOLERANCE));
}

/* The caveat of the damping block (paper section 4, its Ref. 8). */
const char *aerod_damping_note(void)
{
    return "single-plane analysis (pitch rotation about the CG only): it underestimates the "
           "damping, because the vehicle is also free to move laterally, which raises the "
           "natural frequency and the damping (paper section 4, its Ref. 8)";
}

/* "cg", "cg_burnout", "cg_positions[3]". */
void aerod_cg_source(const aero_cg_stability *c, char *buf, size_t cap)
{
    switch (c->kind) {
    case AERO_CG_LAUNCH: snprintf(buf, cap, "cg"); break;
    case AERO_CG_BURNOUT: snprintf(buf, cap, "cg_burnout"); break;
    case AERO_CG_POSITION: snprintf(buf, cap, "cg_positions[%zu]", c->index); break;
    }
}
