#include "json_stability.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "json_ext.h"
#include "outbuf.h"
#include "vehicle_errors.h"

/* Lengths in the request's unit. */
static double L1(const aerod_request *r, double m) { return m / r->unit->metres; }

static const char *severity_name(aero_severity s)
{
    return s == AERO_INFO ? "info" : s == AERO_WARNING ? "warning" : "error";
}

static const char *method_name(aero_stab_method m)
{
    return m == AERO_METHOD_BARROWMAN ? "barrowman" : "extended";
}

/* "cg", "cg_burnout", "cg_positions[3]". */
static void cg_source(const aero_cg_stability *c, char *buf, size_t cap)
{
    switch (c->kind) {
    case AERO_CG_LAUNCH: snprintf(buf, cap, "cg"); break;
    case AERO_CG_BURNOUT: snprintf(buf, cap, "cg_burnout"); break;
    case AERO_CG_POSITION: snprintf(buf, cap, "cg_positions[%zu]", c->index); break;
    }
}

static void cg_pointer(const aero_cg_stability *c, char *buf, size_t cap)
{
    switch (c->kind) {
    case AERO_CG_LAUNCH: snprintf(buf, cap, "/vehicle/mass/cg"); break;
    case AERO_CG_BURNOUT: snprintf(buf, cap, "/vehicle/mass/cg_burnout"); break;
    case AERO_CG_POSITION: snprintf(buf, cap, "/flight/cg_positions/%zu", c->index); break;
    }
}

/* "the CG at 175 mm (vehicle.mass.cg)". */
static void cg_words(const aerod_request *r, const aero_cg_stability *c, char *buf, size_t cap)
{
    const char *u = r->unit->name;
    switch (c->kind) {
    case AERO_CG_LAUNCH:
        snprintf(buf, cap, "the CG at %g %s (vehicle.mass.cg)", L1(r, c->x), u);
        break;
    case AERO_CG_BURNOUT:
        snprintf(buf, cap, "the burnout CG at %g %s (vehicle.mass.cg_burnout)", L1(r, c->x), u);
        break;
    case AERO_CG_POSITION:
        snprintf(buf, cap, "the CG at %g %s (flight.cg_positions[%zu])", L1(r, c->x), u,
                 c->index);
        break;
    }
}

/* "at Mach 1.1 (extended method)" or "by the Barrowman method". */
static void where_words(const aero_stab_finding *f, char *buf, size_t cap)
{
    if (f->method == AERO_METHOD_EXTENDED && f->has_mach)
        snprintf(buf, cap, "at Mach %g (extended method)", f->mach);
    else
        snprintf(buf, cap, "by the Barrowman method");
}

static const char *const TABLE_ROWS[AERO_PROFILE_COUNT] = {
    "dead calm", "windy", "jetstream", "transonic"};

void aerod_stability_sentence(const aerod_request *r, const aero_stability_result *s,
                              const aero_stab_finding *f, char *b, size_t cap)
{
    char cgw[160] = "", where[64] = "";
    if (f->has_cg && f->cg < s->n_cg)
        cg_words(r, &s->cg[f->cg], cgw, sizeof cgw);
    where_words(f, where, sizeof where);
    const aero_stab_recommendation *rec = &s->rec;
    const char *u = r->unit->name;
    switch (f->code) {
    case AERO_STAB_NO_CG:
        snprintf(b, cap, "no CG is given (vehicle.mass.cg, vehicle.mass.cg_burnout or "
                 "flight.cg_positions): the stability cannot be established; the Barrowman CP "
                 "lies at %g %s, so the CG must lie ahead of %g %s for the minimum margin and of "
                 "%g %s for the recommended one", L1(r, f->value), u, L1(r, f->extra), u,
                 L1(r, f->limit), u);
        break;
    case AERO_STAB_MARGIN_NEGATIVE:
        snprintf(b, cap, "the static margin is %.3g calibres (%.3g %% of the length) %s with %s: "
                 "the CP lies ahead of the CG and the vehicle is unstable", f->value, f->extra,
                 where, cgw);
        break;
    case AERO_STAB_MARGIN_BELOW_MINIMUM:
        snprintf(b, cap, "the static margin falls to %.3g calibres (%.3g %% of the length) %s with "
                 "%s, under the minimum of %g calibres%s", f->value, f->extra, where, cgw,
                 f->limit, f->limit == AERO_STAB_MIN_MARGIN
                               ? " (the paper's one calibre, section 4)" : " in force");
        break;
    case AERO_STAB_MARGIN_BELOW_RECOMMENDED:
        if (rec->overridden)
            snprintf(b, cap, "the static margin falls to %.3g calibres (%.3g %% of the length) %s "
                     "with %s, under the recommended margin of %g calibres in force", f->value,
                     f->extra, where, cgw, f->limit);
        else
            snprintf(b, cap, "the static margin falls to %.3g calibres (%.3g %% of the length) %s "
                     "with %s, under the %g calibres the paper's table (its Ref. 5) suggests for "
                     "a %s flight, stage %d%s", f->value, f->extra, where, cgw, f->limit,
                     TABLE_ROWS[rec->governing], rec->stage,
                     rec->slender ? ", with 1.0 added for a very long, slender vehicle" : "");
        break;
    case AERO_STAB_MARGIN_WEATHERCOCK:
        snprintf(b, cap, "the launch static margin is %.3g calibres (Barrowman) with %s, over %g: "
                 "so stable a vehicle weathercocks, turning into the wind as it leaves the rail",
                 f->value, cgw, f->limit);
        break;
    case AERO_STAB_CG_MOVES_AFT:
        snprintf(b, cap, "the CG moves aft by %g %s over the burn, to %s: the static margin "
                 "falls from %.3g calibres at launch to %.3g %s", L1(r, f->extra), u, cgw,
                 f->limit, f->value, where);
        break;
    case AERO_STAB_TRANSONIC_MARGIN_LOSS: {
        const aero_cg_stability *c = &s->cg[f->cg];
        snprintf(b, cap, "the static margin falls by %.3g calibres through the transonic zone, "
                 "from %.3g at Mach %g to %.3g at Mach %g (extended method, %s)%s; the CP movement "
                 "in the zone is not modelled and the real loss may be larger", f->value,
                 c->subsonic_max, c->subsonic_max_mach, c->transonic_min, c->transonic_min_mach,
                 cgw, f->value >= f->limit ? ": a large part of a calibre vanishes there" : "");
        break;
    }
    case AERO_STAB_TRANSONIC_NOT_ANALYSED:
        snprintf(b, cap, "the flight goes transonic (%s) but the Mach sweep%s holds no point from "
                 "Mach %g to %g, where stability is reduced: add the zone to conditions.mach",
                 rec->derived[AERO_PROFILE_TRANSONIC] ? "flight.peak_mach" : "flight.profile",
                 s->has_peak_mach ? " inside the peak Mach" : "", f->limit, f->extra);
        break;
    case AERO_STAB_PEAK_MACH_BEYOND_SWEEP:
        snprintf(b, cap, "the peak Mach %g lies beyond the Mach sweep, which ends at Mach %g: the "
                 "margins between them are not checked", f->value, f->limit);
        break;
    case AERO_STAB_SLENDER_VEHICLE:
        snprintf(b, cap, "the vehicle is %.3g calibres long, over %g: a very long, slender vehicle, "
                 "for which the paper's table adds %g calibre to the suggested margin", f->value,
                 f->limit, f->extra);
        break;
    case AERO_STAB_ALPHA_MARGIN_BELOW_MINIMUM:
        snprintf(b, cap, "at Mach %g the static margin falls under %g calibres at an angle of "
                 "attack of %.3g deg with %s", f->mach, f->limit, f->value, cgw);
        break;
    case AERO_STAB_ALPHA_MARGIN_ZERO:
        snprintf(b, cap, "at Mach %g the static margin reaches zero at an angle of attack of %.3g "
                 "deg with %s: a gust giving that angle makes the vehicle tumble", f->mach,
                 f->value, cgw);
        break;
    case AERO_STAB_GUST_ANGLE_HIGH:
        snprintf(b, cap, "a gust of %g m/s at the rail-exit speed of %g m/s gives an angle of attack "
                 "of %.3g deg (equ. 3.2), over %g deg: Barrowman's small-angle assumption fails and "
                 "the launcher is too short; the rail-exit speed must be at least %.3g m/s",
                 s->gust.gust_speed, s->gust.rail_exit_speed, f->value, f->limit, f->extra);
        break;
    case AERO_STAB_GUST_MARGIN_NEGATIVE:
        snprintf(b, cap, "at the gust angle of %.3g deg (Mach %g) the static margin is %.3g "
                 "calibres with %s: the vehicle is unstable in that gust and can tumble at rail "
                 "exit", f->extra, f->mach, f->value, cgw);
        break;
    case AERO_STAB_GUST_MARGIN_BELOW_MINIMUM:
        snprintf(b, cap, "at the gust angle of %.3g deg (Mach %g) the static margin is %.3g "
                 "calibres with %s, under the minimum of %g", f->extra, f->mach, f->value, cgw,
                 f->limit);
        break;
    case AERO_STAB_GUST_ANGLE_OUTSIDE_SWEEP:
        snprintf(b, cap, "the gust angle at rail exit is %.3g deg but the angle-of-attack sweep "
                 "stops at %g deg: the margin at the gust angle is not known (extend "
                 "conditions.alpha_deg)", f->value, f->limit);
        break;
    case AERO_STAB_BOATTAIL_SEPARATION:
        snprintf(b, cap, "boat-tail half-angle %.3g deg exceeds %g deg: the flow separates, the "
                 "boat-tail then only adds drag, and its lift (attached flow) is not what the "
                 "analysis assumes", f->value, f->limit);
        break;
    case AERO_STAB_FIN_ASPECT_RATIO:
        snprintf(b, cap, "fin set %zu has an aspect ratio of %.3g (two fins as one wing), outside "
                 "%g to %g: its lift and CP at angle of attack, shaped on the Aspire fin's "
                 "(aspect ratio 2.029), are uncertain", f->index, f->value, f->limit, f->extra);
        break;
    case AERO_STAB_FIN_THICKNESS:
        snprintf(b, cap, "fin set %zu is %g %s thick, %.3g of its mean aerodynamic chord, over "
                 "%g: the ESDU fin data (93034, 90013) are for thin wings", f->index,
                 L1(r, f->extra), u, f->value, f->limit);
        break;
    case AERO_STAB_DAMPING_SINGLE_PLANE:
        if (s->damping.oscillates)
            snprintf(b, cap, "damping ratio %.3g, natural frequency %.3g Hz at %g m/s: this "
                     "single-plane analysis (pitch rotation only) underestimates the damping, "
                     "because the vehicle is also free to move laterally, which raises the "
                     "frequency and the damping (paper section 4, its Ref. 8)", f->value,
                     f->extra / (2.0 * 3.14159265358979323846), s->damping.speed);
        else
            snprintf(b, cap, "the damping moment is from a single-plane analysis (pitch rotation "
                     "only), which underestimates the damping: the vehicle is also free to move "
                     "laterally (paper section 4, its Ref. 8)");
        break;
    case AERO_STAB_DAMPING_NEGATIVE:
        snprintf(b, cap, "the damping moment coefficient is %.3g N m s/rad at Mach %.3g: the "
                 "pitch oscillation is not damped", f->value, f->mach);
        break;
    case AERO_STAB_NO_PITCH_INERTIA:
        snprintf(b, cap, "no vehicle.mass.pitch_inertia is given: the natural frequency, the "
                 "damping ratio and the wavelength of yaw are not computed");
        break;
    default:
        snprintf(b, cap, "%s", aero_stab_code_name(f->code));
        break;
    }
}

void aerod_stability_pointer(const aero_stab_finding *f, char *buf, size_t cap)
{
    switch (f->input) {
    case AERO_STAB_IN_VEHICLE: aerod_part_pointer(f->part, f->index, f->field, buf, cap); break;
    case AERO_STAB_IN_CG_POSITION: snprintf(buf, cap, "/flight/cg_positions/%zu", f->index); break;
    case AERO_STAB_IN_PROFILE: snprintf(buf, cap, "/flight/profile"); break;
    case AERO_STAB_IN_PEAK_MACH: snprintf(buf, cap, "/flight/peak_mach"); break;
    case AERO_STAB_IN_PEAK_ALTITUDE: snprintf(buf, cap, "/flight/peak_altitude"); break;
    case AERO_STAB_IN_WIND_SPEED: snprintf(buf, cap, "/launch/wind_speed"); break;
    case AERO_STAB_IN_GUST_SPEED: snprintf(buf, cap, "/launch/gust_speed"); break;
    case AERO_STAB_IN_RAIL_EXIT_SPEED: snprintf(buf, cap, "/launch/rail_exit_speed"); break;
    case AERO_STAB_IN_DAMPING_SPEED: snprintf(buf, cap, "/flight/damping_speed"); break;
    case AERO_STAB_IN_MACH: snprintf(buf, cap, "/conditions/mach"); break;
    case AERO_STAB_IN_ALPHA: snprintf(buf, cap, "/conditions/alpha_deg"); break;
    }
}

static const char *finding_source(aero_stab_code c)
{
    switch (c) {
    case AERO_STAB_MARGIN_BELOW_RECOMMENDED: return "paper section 4, Ref. 5 table";
    case AERO_STAB_BOATTAIL_SEPARATION: return "ESDU 87033";
    case AERO_STAB_FIN_THICKNESS: return "ESDU 93034/90013";
    case AERO_STAB_FIN_ASPECT_RATIO: return "ESDU 93034";
    case AERO_STAB_GUST_ANGLE_HIGH: return "equ. 3.2";
    case AERO_STAB_SLENDER_VEHICLE: return "ESDU 89014";
    default: return NULL;
    }
}

/* One finding in the form of schemas/warning.json. */
static void write_finding(jw *w, const aerod_request *r, const aero_stability_result *s,
                          const aero_stab_finding *f)
{
    char msg[640], ptr[AEROD_POINTER_MAX];
    aerod_stability_sentence(r, s, f, msg, sizeof msg);
    aerod_stability_pointer(f, ptr, sizeof ptr);
    jw_object(w);
    jw_kstring(w, "code", aero_stab_code_name(f->code));
    jw_kstring(w, "severity", severity_name(f->severity));
    jw_kstring(w, "message", msg);
    jw_kstring(w, "pointer", ptr);
    const char *src = finding_source(f->code);
    if (src)
        jw_kstring(w, "source", src);
    if (f->has_mach)
        jw_knumber(w, "mach", f->mach);
    if (f->has_alpha)
        jw_knumber(w, "alpha_deg", f->alpha_deg);
    jw_object_end(w);
}

void aerod_write_all_warnings(jw *w, const aerod_stability_view *v)
{
    const aerod_request *req = v->req;
    const aero_stability_result *s = v->stab;
    const aero_notes *notes = v->notes;
    jw_key(w, "warnings");
    jw_array(w);
    for (size_t i = 0; i < notes->n; ++i)
        aerod_write_note(w, &notes->notes[i]);
    for (size_t i = 0; i < s->n_findings; ++i)
        if (!s->findings[i].duplicates_note)
            write_finding(w, req, s, &s->findings[i]);
    jw_array_end(w);
}

static void write_reasons(jw *w, const aerod_request *r, const aero_stability_result *s)
{
    jw_key(w, "reasons");
    jw_array(w);
    for (size_t i = 0; i < s->n_findings; ++i)
        if (s->findings[i].severity != AERO_INFO)
            write_finding(w, r, s, &s->findings[i]);
    jw_array_end(w);
}

static void write_range(jw *w, const char *key, double lo, double hi)
{
    jw_key(w, key);
    jw_array(w);
    jw_number(w, lo);
    jw_number(w, hi);
    jw_array_end(w);
}

static void write_thresholds(jw *w, const aero_stability_result *s)
{
    const aero_stability_limits *l = &s->limits;
    jw_key(w, "thresholds");
    jw_object(w);
    jw_knumber(w, "min_margin_calibers", l->min_margin);
    jw_knumber(w, "recommended_margin_calibers", s->rec.recommended);
    jw_knumber(w, "weathercock_calibers", l->weathercock);
    jw_knumber(w, "slender_calibers", l->slender_calibers);
    jw_knumber(w, "gust_limit_deg", l->gust_limit_deg);
    jw_knumber(w, "windy_wind_speed", l->windy_wind_speed);
    jw_knumber(w, "jetstream_altitude", l->jetstream_altitude);
    write_range(w, "transonic_mach", AERO_STAB_TRANSONIC_LO, AERO_STAB_TRANSONIC_HI);
    jw_knumber(w, "transonic_loss_warning_calibers", AERO_STAB_TRANSONIC_LOSS_WARNING);
    write_range(w, "fin_aspect_ratio", AERO_STAB_FIN_AR_LO, AERO_STAB_FIN_AR_HI);
    jw_knumber(w, "fin_thickness_ratio", AERO_STAB_FIN_THICKNESS_RATIO);
    jw_knumber(w, "boattail_separation_deg", AERO_STAB_BOATTAIL_SEPARATION_DEG);
    jw_object_end(w);
}

static void write_recommendation(jw *w, const aerod_request *r, const aero_stability_result *s)
{
    const aero_stab_recommendation *rec = &s->rec;
    jw_key(w, "recommendation");
    jw_object(w);
    jw_kint(w, "stage", rec->stage);
    if (r->flight.has_profile)
        jw_kstring(w, "declared_profile", aero_profile_name(r->flight.profile));
    jw_key(w, "profiles");
    jw_array(w);
    for (int p = 0; p < AERO_PROFILE_COUNT; ++p) {
        if (!rec->applies[p])
            continue;
        aero_margin_range m = aero_suggested_margin((aero_profile)p, rec->stage);
        const char *why = rec->declared[p] ? "flight.profile"
                          : p == AERO_PROFILE_WINDY ? "launch.wind_speed"
                          : p == AERO_PROFILE_JETSTREAM ? "flight.peak_altitude"
                          : p == AERO_PROFILE_TRANSONIC ? "flight.peak_mach"
                                                        : "baseline";
        jw_object(w);
        jw_kstring(w, "profile", aero_profile_name((aero_profile)p));
        jw_kstring(w, "from", why);
        write_range(w, "suggested_margin_calibers", m.lo, m.hi);
        jw_object_end(w);
    }
    jw_array_end(w);
    jw_kstring(w, "governing_profile", aero_profile_name(rec->governing));
    write_range(w, "table_margin_calibers", rec->table.lo, rec->table.hi);
    jw_knumber(w, "length_calibers", rec->length_calibers);
    jw_kbool(w, "slender", rec->slender);
    jw_knumber(w, "slender_addition_calibers", rec->addition);
    jw_knumber(w, "recommended_margin_calibers", rec->recommended);
    write_range(w, "suggested_range_calibers", rec->recommended, rec->recommended_hi);
    jw_kbool(w, "overridden", rec->overridden);
    jw_object_end(w);
}

static void write_alpha(jw *w, const aerod_stability_view *v, const aero_cg_stability *c)
{
    double d = v->g->reference_diameter;
    jw_key(w, "alpha");
    jw_object(w);
    jw_knumber(w, "mach", v->setup->alpha_mach);
    jw_key(w, "static_margin_calibers");
    jw_array(w);
    for (size_t k = 0; k < v->n_alpha; ++k)
        jw_number(w, (v->alpha[k].cp - c->x) / d);
    jw_array_end(w);
    jw_knumber(w, "min_calibers", c->alpha_min_margin);
    jw_knumber(w, "min_at_alpha_deg", c->alpha_min_at_deg);
    if (c->has_alpha_at_min_margin)
        jw_knumber(w, "alpha_at_min_margin_deg", c->alpha_at_min_margin_deg);
    if (c->has_alpha_at_recommended)
        jw_knumber(w, "alpha_at_recommended_margin_deg", c->alpha_at_recommended_deg);
    if (c->has_alpha_at_zero)
        jw_knumber(w, "alpha_at_zero_margin_deg", c->alpha_at_zero_deg);
    jw_object_end(w);
}

static void write_cg(jw *w, const aerod_stability_view *v, const aero_cg_stability *c)
{
    const aerod_request *r = v->req;
    char src[32], ptr[64];
    cg_source(c, src, sizeof src);
    cg_pointer(c, ptr, sizeof ptr);
    double d = v->g->reference_diameter, L = v->g->length;
    jw_object(w);
    jw_kstring(w, "source", src);
    jw_kstring(w, "pointer", ptr);
    jw_knumber(w, "cg", L1(r, c->x));
    jw_knumber(w, "barrowman_calibers", c->barrowman.calibers);
    jw_knumber(w, "barrowman_percent", c->barrowman.percent_length);
    if (v->n_mach) {
        jw_key(w, "extended_calibers");
        jw_array(w);
        for (size_t k = 0; k < v->n_mach; ++k)
            jw_number(w, aero_margin_of(v->mach[k].cp, c->x, d, L).calibers);
        jw_array_end(w);
        jw_key(w, "extended_percent");
        jw_array(w);
        for (size_t k = 0; k < v->n_mach; ++k)
            jw_number(w, aero_margin_of(v->mach[k].cp, c->x, d, L).percent_length);
        jw_array_end(w);
    }
    if (c->has_mach) {
        jw_knumber(w, "extended_min_calibers", c->ext_min.calibers);
        jw_knumber(w, "extended_min_at_mach", c->ext_min_mach);
        jw_knumber(w, "extended_max_calibers", c->ext_max.calibers);
        jw_knumber(w, "extended_max_at_mach", c->ext_max_mach);
    }
    jw_knumber(w, "min_calibers", c->min.calibers);
    jw_knumber(w, "min_percent", c->min.percent_length);
    jw_knumber(w, "min_at_mach", c->min_mach);
    jw_kstring(w, "min_method", method_name(c->min_method));
    if (c->has_transonic) {
        jw_key(w, "transonic");
        jw_object(w);
        jw_knumber(w, "subsonic_max_calibers", c->subsonic_max);
        jw_knumber(w, "subsonic_max_at_mach", c->subsonic_max_mach);
        jw_knumber(w, "transonic_min_calibers", c->transonic_min);
        jw_knumber(w, "transonic_min_at_mach", c->transonic_min_mach);
        jw_knumber(w, "loss_calibers", c->transonic_loss);
        jw_object_end(w);
    }
    if (c->has_alpha)
        write_alpha(w, v, c);
    if (c->has_gust_margin)
        jw_knumber(w, "gust_margin_calibers", c->gust_margin);
    jw_object_end(w);
}

static void write_gust(jw *w, const aerod_stability_view *v)
{
    const aero_stab_gust *gu = &v->stab->gust;
    const aerod_request *r = v->req;
    if (!gu->has_min_rail_exit_speed)
        return;
    jw_key(w, "gust");
    jw_object(w);
    if (r->has_wind_speed)
        jw_knumber(w, "wind_speed", r->wind_speed);
    jw_knumber(w, "gust_speed", gu->gust_speed);
    jw_knumber(w, "limit_deg", v->stab->limits.gust_limit_deg);
    jw_knumber(w, "min_rail_exit_speed", gu->min_rail_exit_speed);
    if (gu->has_angle) {
        jw_knumber(w, "rail_exit_speed", gu->rail_exit_speed);
        jw_knumber(w, "angle_deg", gu->angle_deg);
        jw_kbool(w, "over_limit", gu->angle_deg > v->stab->limits.gust_limit_deg);
    }
    if (gu->has_margin) {
        char src[32];
        cg_source(&v->stab->cg[gu->margin_cg], src, sizeof src);
        jw_knumber(w, "margin_calibers", gu->margin);
        jw_kstring(w, "margin_cg", src);
    }
    jw_object_end(w);
}

/* "forebody", "fin_sets[0]", ... as in the extended block. */
static void term_name(const aero_damping_term *t, char *buf, size_t cap)
{
    switch (t->kind) {
    case AERO_EXT_FOREBODY: snprintf(buf, cap, "forebody"); break;
    case AERO_EXT_CROSSFLOW: snprintf(buf, cap, "crossflow"); break;
    case AERO_EXT_VISCOUS_DISPLACEMENT: snprintf(buf, cap, "viscous_displacement"); break;
    case AERO_EXT_VISCOUS_FRICTION: snprintf(buf, cap, "viscous_friction"); break;
    case AERO_EXT_FIN_SET: snprintf(buf, cap, "fin_sets[%zu]", t->index); break;
    case AERO_EXT_CARRY_OVER: snprintf(buf, cap, "carry_over[%zu]", t->index); break;
    case AERO_EXT_BOATTAIL: snprintf(buf, cap, "boattail"); break;
    case AERO_EXT_TRANSITION: snprintf(buf, cap, "transitions[%zu]", t->index); break;
    }
}

static const char *speed_source(aero_speed_source s)
{
    switch (s) {
    case AERO_SPEED_DAMPING_SPEED: return "flight.damping_speed";
    case AERO_SPEED_RAIL_EXIT: return "launch.rail_exit_speed";
    case AERO_SPEED_ALPHA_MACH: return "conditions.alpha_mach";
    }
    return "unknown";
}

static void write_damping(jw *w, const aerod_stability_view *v)
{
    const aero_damping *dm = &v->stab->damping;
    const aerod_request *r = v->req;
    if (!dm->valid)
        return;
    jw_key(w, "damping");
    jw_object(w);
    jw_knumber(w, "speed", dm->speed);
    jw_kstring(w, "speed_source", speed_source(dm->source));
    jw_knumber(w, "guarded_speed", dm->guarded_speed);
    jw_knumber(w, "mach", dm->mach);
    jw_knumber(w, "density", dm->density);
    jw_knumber(w, "cg", L1(r, dm->cg));
    jw_knumber(w, "cn_alpha", dm->cn_alpha);
    jw_knumber(w, "cm_alpha", dm->cm_alpha);
    jw_knumber(w, "dynamic_pressure", dm->dynamic_pressure);
    jw_knumber(w, "corrective_moment_coefficient", dm->corrective_moment);
    jw_knumber(w, "damping_moment_coefficient", dm->damping_moment);
    jw_key(w, "terms");
    jw_array(w);
    for (size_t i = 0; i < dm->n_terms; ++i) {
        const aero_damping_term *t = &dm->terms[i];
        char name[32];
        term_name(t, name, sizeof name);
        jw_object(w);
        jw_kstring(w, "name", name);
        jw_knumber(w, "cn_alpha", t->cn_alpha);
        jw_knumber(w, "cp", L1(r, t->cp));
        jw_knumber(w, "arm", L1(r, t->arm));
        jw_knumber(w, "corrective_moment", t->corrective);
        jw_knumber(w, "damping_moment", t->damping);
        jw_object_end(w);
    }
    jw_array_end(w);
    if (dm->has_inertia)
        jw_knumber(w, "pitch_inertia", dm->inertia);
    if (dm->oscillates) {
        jw_knumber(w, "natural_frequency_rad_s", dm->natural_frequency);
        jw_knumber(w, "natural_frequency_hz", dm->natural_frequency / (2.0 * 3.14159265358979323846));
        jw_knumber(w, "damping_ratio", dm->damping_ratio);
    }
    if (dm->has_wavelength)
        jw_knumber(w, "wavelength_of_yaw", L1(r, dm->wavelength));
    jw_kstring(w, "note", "single-plane analysis (pitch rotation about the CG only): it "
               "underestimates the damping, because the vehicle is also free to move "
               "laterally, which raises the natural frequency and the damping (paper "
               "section 4, its Ref. 8)");
    jw_object_end(w);
}

void aerod_write_stability(jw *w, const aerod_stability_view *v)
{
    const aero_stability_result *s = v->stab;
    const aerod_request *r = v->req;
    jw_key(w, "stability");
    jw_object(w);
    jw_kstring(w, "verdict", aero_verdict_name(s->verdict));
    if (s->has_margin) {
        const aero_cg_stability *c = &s->cg[s->min_cg];
        char src[32];
        cg_source(c, src, sizeof src);
        jw_knumber(w, "min_static_margin_calibers", s->min.calibers);
        jw_knumber(w, "min_static_margin_percent", s->min.percent_length);
        jw_knumber(w, "at_mach", s->min_mach);
        jw_kstring(w, "method", method_name(s->min_method));
        jw_kstring(w, "at_cg", src);
        jw_knumber(w, "cg", L1(r, c->x));
    }
    write_reasons(w, r, s);
    write_thresholds(w, s);
    write_recommendation(w, r, s);
    jw_key(w, "envelope");
    jw_object(w);
    if (s->has_peak_mach)
        jw_knumber(w, "peak_mach", s->peak_mach);
    jw_kint(w, "mach_points", (long long)s->n_envelope);
    jw_knumber(w, "max_mach_analysed", s->max_mach);
    jw_object_end(w);
    jw_key(w, "margins");
    jw_array(w);
    for (size_t i = 0; i < s->n_cg; ++i)
        write_cg(w, v, &s->cg[i]);
    jw_array_end(w);
    write_gust(w, v);
    write_damping(w, v);
    jw_object_end(w);
}

void aerod_write_check(jw *w, const aerod_stability_view *v)
{
    const aerod_request *r = v->req;
    jw_object(w);
    jw_kstring(w, "verdict", aero_verdict_name(v->stab->verdict));
    jw_kstring(w, "units", r->unit->name);
    jw_key(w, "vehicle");
    jw_object(w);
    if (r->name[0])
        jw_kstring(w, "name", r->name);
    jw_knumber(w, "length", L1(r, v->g->length));
    jw_knumber(w, "reference_diameter", L1(r, v->g->reference_diameter));
    jw_knumber(w, "length_calibers", v->g->length / v->g->reference_diameter);
    jw_object_end(w);
    aerod_write_stability(w, v);
    aerod_write_all_warnings(w, v);
    jw_object_end(w);
}
