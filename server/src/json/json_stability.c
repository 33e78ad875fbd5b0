#include "json/json_stability.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "json/json_ext.h"
#include "json/outbuf.h"
#include "text/diag_text.h"
#include "json/json_diag.h"
#include "json/json_uncertainty.h"

/* Lengths in the request's unit. */

const char *aerod_method_name(aero_method m)
{
    return m == AERO_METHOD_BARROWMAN ? "barrowman" : "extended";
}

static void cg_pointer(const aero_cg_stability *c, char *buf, size_t cap)
{
    switch (c->kind) {
    case AERO_CG_LAUNCH: snprintf(buf, cap, "/vehicle/mass/cg"); break;
    case AERO_CG_BURNOUT: snprintf(buf, cap, "/vehicle/mass/cg_burnout"); break;
    case AERO_CG_POSITION: snprintf(buf, cap, "/flight/cg_positions/%zu", c->index); break;
    }
}

/* The "warnings" array: the diagnostics of the stream of severity min and above. */
void aerod_write_warnings(jw *w, const aerod_analysis *v, aero_severity min)
{
    aerod_text_ctx ctx = aerod_text_ctx_of(v);
    aerod_write_diags(w, &v->diags, &ctx, min);
}

/* The verdict's reasons: its findings other than info. */
static void write_reasons(jw *w, const aerod_analysis *v)
{
    aerod_text_ctx ctx = aerod_text_ctx_of(v);
    jw_key(w, "reasons");
    jw_array(w);
    for (size_t i = 0; i < v->diags.n; ++i) {
        const aero_diag *d = &v->diags.items[i];
        if (d->verdict && d->severity != AERO_INFO)
            aerod_write_diag(w, d, &ctx);
    }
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

static void write_recommendation(jw *w, const aerod_analysis *r, const aero_stability_result *s)
{
    const aero_stab_recommendation *rec = &s->rec;
    jw_key(w, "recommendation");
    jw_object(w);
    jw_kint(w, "stage", rec->stage);
    if (r->p.c.flight.has_profile)
        jw_kstring(w, "declared_profile", aero_profile_name(r->p.c.flight.profile));
    jw_key(w, "profiles");
    jw_array(w);
    for (int p = 0; p < AERO_PROFILE_COUNT; ++p) {
        if (!rec->applies[p])
            continue;
        aero_margin_range m = aero_suggested_margin((aero_profile)p, rec->stage);
        const char *why = rec->declared[p]              ? "flight.profile"
                          : p == AERO_PROFILE_WINDY     ? "launch.wind_speed"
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

static void write_alpha(jw *w, const aerod_analysis *v, const aero_cg_stability *c)
{
    jw_key(w, "alpha");
    jw_object(w);
    jw_knumber(w, "mach", v->setup.alpha_mach);
    jw_key(w, "static_margin_calibers");
    jw_array(w);
    for (size_t k = 0; k < v->n_alpha; ++k)
        jw_number(w, c->alpha_margins[k]);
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

static void write_cg(jw *w, const aerod_analysis *v, const aero_cg_stability *c)
{
    const aerod_analysis *r = v;
    char src[32], ptr[64];
    aerod_cg_source(c, src, sizeof src);
    cg_pointer(c, ptr, sizeof ptr);
    jw_object(w);
    jw_kstring(w, "source", src);
    jw_kstring(w, "pointer", ptr);
    jw_knumber(w, "cg", aerod_len(r, c->x));
    jw_knumber(w, "barrowman_calibers", c->barrowman.calibers);
    jw_knumber(w, "barrowman_percent", c->barrowman.percent_length);
    if (v->n_mach) {
        jw_key(w, "extended_calibers");
        jw_array(w);
        for (size_t k = 0; k < v->n_mach; ++k)
            jw_number(w, c->mach_margins[k].calibers);
        jw_array_end(w);
        jw_key(w, "extended_percent");
        jw_array(w);
        for (size_t k = 0; k < v->n_mach; ++k)
            jw_number(w, c->mach_margins[k].percent_length);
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
    jw_kstring(w, "min_method", aerod_method_name(c->min_method));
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

static void write_gust(jw *w, const aerod_analysis *v)
{
    const aero_stab_gust *gu = &v->stab.gust;
    const aero_flight *fl = &v->p.c.flight;
    if (!gu->has_min_rail_exit_speed)
        return;
    jw_key(w, "gust");
    jw_object(w);
    if (fl->has_wind_speed)
        jw_knumber(w, "wind_speed", fl->wind_speed);
    jw_knumber(w, "gust_speed", gu->gust_speed);
    jw_knumber(w, "limit_deg", v->stab.limits.gust_limit_deg);
    jw_knumber(w, "min_rail_exit_speed", gu->min_rail_exit_speed);
    if (gu->has_angle) {
        jw_knumber(w, "rail_exit_speed", gu->rail_exit_speed);
        jw_knumber(w, "angle_deg", gu->angle_deg);
        jw_kbool(w, "over_limit", gu->angle_deg > v->stab.limits.gust_limit_deg);
    }
    if (gu->has_margin) {
        char src[32];
        aerod_cg_source(&v->stab.cg[gu->margin_cg], src, sizeof src);
        jw_knumber(w, "margin_calibers", gu->margin);
        jw_kstring(w, "margin_cg", src);
    }
    jw_object_end(w);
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

static void write_damping(jw *w, const aerod_analysis *v)
{
    const aero_damping *dm = &v->stab.damping;
    const aerod_analysis *r = v;
    if (!dm->valid)
        return;
    jw_key(w, "damping");
    jw_object(w);
    jw_knumber(w, "speed", dm->speed);
    jw_kstring(w, "speed_source", speed_source(dm->source));
    jw_knumber(w, "guarded_speed", dm->guarded_speed);
    jw_knumber(w, "mach", dm->mach);
    jw_knumber(w, "density", dm->density);
    jw_knumber(w, "cg", aerod_len(r, dm->cg));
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
        aerod_ext_component_name(t->kind, t->index, name, sizeof name);
        jw_object(w);
        jw_kstring(w, "name", name);
        jw_knumber(w, "cn_alpha", t->cn_alpha);
        jw_knumber(w, "cp", aerod_len(r, t->cp));
        jw_knumber(w, "arm", aerod_len(r, t->arm));
        jw_knumber(w, "corrective_moment", t->corrective);
        jw_knumber(w, "damping_moment", t->damping);
        jw_object_end(w);
    }
    jw_array_end(w);
    if (dm->has_inertia)
        jw_knumber(w, "pitch_inertia", dm->inertia);
    if (dm->oscillates) {
        jw_knumber(w, "natural_frequency_rad_s", dm->natural_frequency);
        jw_knumber(w, "natural_frequency_hz", dm->natural_frequency_hz);
        jw_knumber(w, "damping_ratio", dm->damping_ratio);
    }
    if (dm->has_wavelength)
        jw_knumber(w, "wavelength_of_yaw", aerod_len(r, dm->wavelength));
    jw_kstring(w, "note", aerod_damping_note());
    jw_object_end(w);
}

void aerod_write_stability(jw *w, const aerod_analysis *v)
{
    const aero_stability_result *s = &v->stab;
    const aerod_analysis *r = v;
    jw_key(w, "stability");
    jw_object(w);
    jw_kstring(w, "verdict", aero_verdict_name(s->verdict));
    if (s->has_margin) {
        const aero_cg_stability *c = &s->cg[s->min_cg];
        char src[32];
        aerod_cg_source(c, src, sizeof src);
        jw_knumber(w, "min_static_margin_calibers", s->min.calibers);
        jw_knumber(w, "min_static_margin_percent", s->min.percent_length);
        jw_knumber(w, "at_mach", s->min_mach);
        jw_kstring(w, "method", aerod_method_name(s->min_method));
        jw_kstring(w, "at_cg", src);
        jw_knumber(w, "cg", aerod_len(r, c->x));
        if (v->has_unc)
            aerod_write_worst_case(w, v);
    }
    write_reasons(w, v);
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
    if (v->has_unc)
        aerod_write_uncertainty(w, v);
    write_gust(w, v);
    write_damping(w, v);
    jw_object_end(w);
}

void aerod_write_check(jw *w, const aerod_analysis *v)
{
    const aerod_analysis *r = v;
    jw_object(w);
    jw_kstring(w, "verdict", aero_verdict_name(v->stab.verdict));
    jw_kstring(w, "units", r->unit->name);
    jw_key(w, "vehicle");
    jw_object(w);
    if (r->name[0])
        jw_kstring(w, "name", r->name);
    jw_knumber(w, "length", aerod_len(r, v->p.geometry.length));
    jw_knumber(w, "reference_diameter", aerod_len(r, v->p.geometry.reference_diameter));
    jw_knumber(w, "length_calibers", v->p.geometry.length_calibers);
    jw_object_end(w);
    aerod_write_stability(w, v);
    aerod_write_warnings(w, v, AERO_INFO);
    jw_object_end(w);
}
