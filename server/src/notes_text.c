/* The core's notes as warnings: code, severity, a sentence with the numbers,
 * the pointer of the input that causes it, and where it applies. */
#include <stdio.h>
#include <string.h>

#include "json_ext.h"
#include "vehicle_errors.h"

static const char *severity_name(aero_severity s)
{
    return s == AERO_INFO ? "info" : s == AERO_WARNING ? "warning" : "error";
}

static void sentence(const aero_note *n, char *b, size_t cap)
{
    const char *src = n->source ? n->source : "";
    const char *par = n->parameter ? n->parameter : "";
    switch (n->code) {
    case AERO_NOTE_TABLE_CLAMPED:
        snprintf(b, cap, "%s = %g lies outside the table %s (%g to %g): the value at its edge is used",
                 par, n->value, src, n->lo, n->hi);
        break;
    case AERO_NOTE_NOSE_FINENESS:
    case AERO_NOTE_BODY_LENGTH:
    case AERO_NOTE_VEHICLE_LENGTH:
    case AERO_NOTE_BOATTAIL_LENGTH:
    case AERO_NOTE_BOATTAIL_RATIO:
    case AERO_NOTE_BOATTAIL_SLOPE:
    case AERO_NOTE_MACH_RANGE:
    case AERO_NOTE_ALPHA_RANGE:
        snprintf(b, cap, "%s = %g is outside the range of %s (%g to %g, paper section 8)", par,
                 n->value, src, n->lo, n->hi);
        break;
    case AERO_NOTE_REYNOLDS_RANGE:
        snprintf(b, cap, "body Reynolds number %.3g is outside the range of %s (%.0e to %.0e)",
                 n->value, src, n->lo, n->hi);
        break;
    case AERO_NOTE_BOATTAIL_SEPARATION:
        snprintf(b, cap, "boat-tail half-angle %.3g deg exceeds %g deg: the flow separates, which "
                 "the lift given (attached flow) does not model, and it greatly increases drag",
                 n->value, n->hi);
        break;
    case AERO_NOTE_NOSE_NOT_TANGENT_OGIVE:
        snprintf(b, cap, "the ESDU forebody tables are for tangent ogives: this nose takes their "
                 "CN_alpha and its own Barrowman CP scaled by the tangent ogive's Mach variation");
        break;
    case AERO_NOTE_FIN_MODEL_ASPIRE:
        snprintf(b, cap, "fin set %zu is the Aspire planform (aspect ratio %.3g, taper %.3g): "
                 "the paper's ESDU tables are used", n->index, n->value, n->hi);
        break;
    case AERO_NOTE_FIN_MODEL_GENERAL:
        snprintf(b, cap, "fin set %zu (aspect ratio %.3g, taper %.3g) is not the Aspire planform "
                 "(2.029, 0.327): the general fin model is used", n->index, n->value, n->hi);
        break;
    case AERO_NOTE_FINS_ROLL_DEPENDENT:
        snprintf(b, cap, "%.0f fin%s: the lift depends on the roll angle (none in the plane of the "
                 "fins); CN_alpha is the average over roll", n->value, n->value > 1 ? "s" : "");
        break;
    case AERO_NOTE_FIN_FIN_INTERFERENCE:
        snprintf(b, cap, "%.0f fins: the fin-fin interference factor %.3g is applied (Niskanen, "
                 "OpenRocket technical documentation, table 3.3)", n->value, n->lo);
        break;
    case AERO_NOTE_TRANSITION_BARROWMAN:
        snprintf(b, cap, "body component %zu is a mid-body transition: the paper has no ESDU data "
                 "for it; Barrowman's 3.10 and 3.14 are used at every Mach", n->index);
        break;
    case AERO_NOTE_CARRY_OVER_ASPIRE_DATA:
        snprintf(b, cap, "above Mach 1 the fin-lift carry-over K_B(T) and its CP come from the "
                 "Aspire fin's %s graphs, used for this fin set too", src);
        break;
    case AERO_NOTE_TRANSONIC_CP:
        snprintf(b, cap, "Mach %g is in the transonic zone (%g to %g), where the ESDU data are "
                 "sketchy: the CP movement there is not modelled and a large part of a calibre "
                 "of margin can vanish", n->value, n->lo, n->hi);
        break;
    case AERO_NOTE_VISCOUS_TURBULENT:
        snprintf(b, cap, "the viscous corrections (equ. 5.2, 5.3) assume a fully turbulent "
                 "boundary layer: reasonable for supersonic flight and HPR vehicles, not for "
                 "small model rockets");
        break;
    case AERO_NOTE_FIN_THICKNESS_MISSING:
        snprintf(b, cap, "fin set %zu has no thickness: its drag has no thickness, leading-edge "
                 "or wave terms (give thickness)", n->index);
        break;
    case AERO_NOTE_NOSE_WAVE_DRAG_CONE:
        snprintf(b, cap, "the nose's supersonic wave drag is that of its equivalent cone "
                 "(half-angle %.3g deg, %s): an upper estimate for ogive and Haack shapes",
                 n->value, src);
        break;
    case AERO_NOTE_DRAG_FLIGHT_AVERAGE:
        snprintf(b, cap, "flown drag has averaged about 0.5 subsonic and 0.6 supersonic, more than "
                 "build-ups predict (%s, 'the missing drag conundrum'): calibrate with flight data "
                 "(conditions.drag_calibration)", src);
        break;
    default:
        snprintf(b, cap, "%s", aero_note_code_name(n->code));
        break;
    }
}

/* The input the note is about: the Mach or angle list for those axes, else
 * the component's field. */
static void pointer(const aero_note *n, char *buf, size_t cap)
{
    const char *p = n->parameter ? n->parameter : "";
    if (strcmp(p, "Mach") == 0 && n->code != AERO_NOTE_FIN_MODEL_ASPIRE)
        snprintf(buf, cap, "/conditions/mach");
    else if (strcmp(p, "alpha_deg") == 0)
        snprintf(buf, cap, "/conditions/alpha_deg");
    else
        aerod_part_pointer(n->part, n->index, n->field, buf, cap);
}

void aerod_write_note(jw *w, const aero_note *n)
{
    char msg[512], ptr[128];
    sentence(n, msg, sizeof msg);
    pointer(n, ptr, sizeof ptr);
    jw_object(w);
    jw_kstring(w, "code", aero_note_code_name(n->code));
    jw_kstring(w, "severity", severity_name(n->severity));
    jw_kstring(w, "message", msg);
    jw_kstring(w, "pointer", ptr);
    if (n->source)
        jw_kstring(w, "source", n->source);
    if (n->has_mach)
        jw_knumber(w, "mach", n->mach);
    if (n->has_alpha)
        jw_knumber(w, "alpha_deg", n->alpha_deg);
    if (n->count > 1)
        jw_kint(w, "occurrences", (long long)n->count);
    jw_object_end(w);
}

void aerod_write_notes(jw *w, const aerod_request *req, const aero_notes *notes)
{
    (void)req;
    jw_key(w, "warnings");
    jw_array(w);
    for (size_t i = 0; i < notes->n; ++i)
        aerod_write_note(w, &notes->notes[i]);
    jw_array_end(w);
}
