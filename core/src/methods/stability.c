/* The stability analysis and its verdict rules (paper equ. 3.2, sections 4,
 * 7 and 8; docs/method-notes.md §7). Every rule adds a finding; the verdict
 * is fail with any error, warn with any warning, pass otherwise. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "aero/constants.h"
#include "aero/stability.h"
#include "aero/uncertainty.h"
#include "methods/stability_series.h"

/* Mach numbers and speeds compare to this, so that a sweep point written
 * 0.8 counts as inside the zone that starts at 0.8. */
#define EPS 1e-9

aero_stability_limits aero_stability_default_limits(void)
{
    aero_stability_limits l = {
        .min_margin = AERO_STAB_MIN_MARGIN,
        .weathercock = AERO_STAB_WEATHERCOCK,
        .slender_calibers = AERO_STAB_SLENDER_CALIBERS,
        .gust_limit_deg = AERO_STAB_GUST_LIMIT_DEG,
        .windy_wind_speed = AERO_STAB_WINDY_WIND_SPEED,
        .jetstream_altitude = AERO_STAB_JETSTREAM_ALTITUDE,
    };
    return l;
}

aero_flight aero_flight_default(void)
{
    aero_flight f;
    memset(&f, 0, sizeof f);
    f.stage = 1;
    return f;
}

/* ---- Findings --------------------------------------------------------- */

/* A reason of the verdict. */
static aero_diag finding(aero_code code, aero_severity sev)
{
    aero_path vehicle = {.part = AERO_PART_VEHICLE, .field = AERO_FIELD_NONE};
    aero_diag f = aero_diag_make(code, sev, vehicle);
    f.verdict = true;
    return f;
}

/* Adds a finding to the stream; the verdict is the worst severity. */
static void push(aero_stability_result *r, aero_diags *diags, const aero_diag *f)
{
    aero_verdict v = f->severity == AERO_ERROR     ? AERO_VERDICT_FAIL
                     : f->severity == AERO_WARNING ? AERO_VERDICT_WARN
                                                   : AERO_VERDICT_PASS;
    if (v > r->verdict)
        r->verdict = v;
    aero_diag_add(diags, f);
}

/* The finding is about CG position i of the result. */
static void about_cg(aero_diag *f, const aero_stability_result *r, size_t i)
{
    const aero_cg_stability *c = &r->cg[i];
    static const aero_path LAUNCH = {.part = AERO_PART_MASS, .field = AERO_FIELD_CG};
    static const aero_path BURNOUT = {.part = AERO_PART_MASS, .field = AERO_FIELD_CG_BURNOUT};
    f->has_cg = true;
    f->cg = i;
    switch (c->kind) {
    case AERO_CG_LAUNCH: f->at = LAUNCH; break;
    case AERO_CG_BURNOUT: f->at = BURNOUT; break;
    case AERO_CG_POSITION:
        f->at = (aero_path){
            .part = AERO_PART_FLIGHT, .index = c->index, .field = AERO_FIELD_CG_POSITIONS};
        break;
    }
}

static void about_vehicle(aero_diag *f, aero_part part, size_t index, aero_field field)
{
    f->at = (aero_path){.part = part, .index = index, .field = field};
}

/* ---- The pieces of the analysis --------------------------------------- */

static bool in_envelope(const aero_stability_result *r, double mach)
{
    return !r->has_peak_mach || mach <= r->peak_mach + EPS;
}

static void add_cg(aero_stability_result *r, aero_cg_kind kind, size_t index, double x)
{
    aero_cg_stability *c = &r->cg[r->n_cg++];
    memset(c, 0, sizeof *c);
    c->kind = kind;
    c->index = index;
    c->x = x;
}

aero_stab_recommendation aero_stability_recommend(const aero_prepared *p)
{
    const aero_stability_limits *l = &p->c.limits;
    const aero_flight *fl = &p->c.flight;
    aero_stab_recommendation out, *rec = &out;
    memset(rec, 0, sizeof *rec);
    rec->stage = fl->stage == 2 ? 2 : 1;
    rec->applies[AERO_PROFILE_CALM] = true;   /* every flight is at least this */
    if (fl->has_profile && fl->profile >= 0 && fl->profile < AERO_PROFILE_COUNT)
        rec->declared[fl->profile] = rec->applies[fl->profile] = true;
    double wind = fmax(fl->has_wind_speed ? fl->wind_speed : 0.0,
                       fl->has_gust_speed ? fl->gust_speed : 0.0);
    if ((fl->has_wind_speed || fl->has_gust_speed) && wind >= l->windy_wind_speed - EPS)
        rec->derived[AERO_PROFILE_WINDY] = rec->applies[AERO_PROFILE_WINDY] = true;
    if (fl->has_peak_altitude && fl->peak_altitude >= l->jetstream_altitude - EPS)
        rec->derived[AERO_PROFILE_JETSTREAM] = rec->applies[AERO_PROFILE_JETSTREAM] = true;
    if (fl->has_peak_mach && fl->peak_mach >= AERO_STAB_TRANSONIC_LO - EPS)
        rec->derived[AERO_PROFILE_TRANSONIC] = rec->applies[AERO_PROFILE_TRANSONIC] = true;
    /* The governing row: the largest suggested margin; on a tie the later,
     * more specific row. */
    rec->governing = AERO_PROFILE_CALM;
    rec->table = aero_suggested_margin(AERO_PROFILE_CALM, rec->stage);
    for (int k = 1; k < AERO_PROFILE_COUNT; ++k) {
        if (!rec->applies[k])
            continue;
        aero_margin_range m = aero_suggested_margin((aero_profile)k, rec->stage);
        if (m.lo >= rec->table.lo) {
            rec->governing = (aero_profile)k;
            rec->table = m;
        }
    }
    const aero_geometry *g = &p->geometry;
    rec->length_calibers = g->length / g->reference_diameter;
    rec->slender = rec->length_calibers > l->slender_calibers;
    rec->addition = rec->slender ? AERO_STAB_SLENDER_ADDITION : 0.0;
    rec->overridden = l->has_recommended_margin;
    rec->recommended = rec->overridden ? l->recommended_margin : rec->table.lo + rec->addition;
    rec->recommended_hi = rec->overridden ? l->recommended_margin : rec->table.hi + rec->addition;
    return out;
}

static void gust(const aero_flight *fl, aero_stability_result *r)
{
    aero_stab_gust *gu = &r->gust;
    bool has_u = fl->has_gust_speed || fl->has_wind_speed;
    if (!has_u)
        return;
    gu->gust_speed = fl->has_gust_speed ? fl->gust_speed : fl->wind_speed;
    gu->has_min_rail_exit_speed = true;
    gu->min_rail_exit_speed = aero_min_rail_exit_speed(gu->gust_speed, r->limits.gust_limit_deg);
    if (!fl->has_rail_exit_speed)
        return;
    gu->has_angle = true;
    gu->rail_exit_speed = fl->rail_exit_speed;
    gu->angle_deg = aero_gust_angle_deg(gu->gust_speed, fl->rail_exit_speed);
}

/* The margins at every point of both sweeps, into the caller's room. */
static void margin_series(const aero_stability_input *in, size_t i, aero_cg_stability *c)
{
    const aero_geometry *g = &in->prepared->geometry;
    double d = g->reference_diameter, L = g->length;
    if (in->mach_margins) {
        aero_margin *m = in->mach_margins + i * in->n_mach;
        for (size_t k = 0; k < in->n_mach; ++k)
            m[k] = aero_margin_of(in->mach[k].cp, c->x, d, L);
        c->mach_margins = m;
    }
    if (in->alpha_margins) {
        double *m = in->alpha_margins + i * in->n_alpha;
        for (size_t k = 0; k < in->n_alpha; ++k)
            m[k] = (in->alpha[k].cp - c->x) / d;
        c->alpha_margins = m;
    }
}

static void cg_margins(const aero_stability_input *in, const size_t *order,
                       aero_stability_result *r, aero_cg_stability *c)
{
    const aero_geometry *g = &in->prepared->geometry;
    double d = g->reference_diameter, L = g->length, x = c->x;
    c->barrowman = aero_margin_of(in->barrowman->cp, x, d, L);
    for (size_t k = 0; k < in->n_mach; ++k) {
        const aero_extended_point *p = &in->mach[k];
        if (!in_envelope(r, p->mach))
            continue;
        aero_margin m = aero_margin_of(p->cp, x, d, L);
        if (!c->has_mach || m.calibers < c->ext_min.calibers) {
            c->ext_min = m;
            c->ext_min_mach = p->mach;
        }
        if (!c->has_mach || m.calibers > c->ext_max.calibers) {
            c->ext_max = m;
            c->ext_max_mach = p->mach;
        }
        c->has_mach = true;
    }
    /* Transonic loss over the envelope: max before 0.8, min in 0.8..1.2. */
    bool sub = false, trans = false;
    for (size_t k = 0; k < in->n_mach; ++k) {
        const aero_extended_point *p = &in->mach[k];
        if (!in_envelope(r, p->mach))
            continue;
        double m = (p->cp - x) / d;
        if (p->mach < AERO_STAB_TRANSONIC_LO - EPS) {
            if (!sub || m > c->subsonic_max) {
                c->subsonic_max = m;
                c->subsonic_max_mach = p->mach;
            }
            sub = true;
        } else if (p->mach <= AERO_STAB_TRANSONIC_HI + EPS) {
            if (!trans || m < c->transonic_min) {
                c->transonic_min = m;
                c->transonic_min_mach = p->mach;
            }
            trans = true;
        }
    }
    if (sub && trans) {
        c->has_transonic = true;
        c->transonic_loss = c->subsonic_max - c->transonic_min;
    }
    /* Both methods: the lower margin governs (Barrowman is Mach 0). */
    c->min = c->barrowman;
    c->min_method = AERO_METHOD_BARROWMAN;
    c->min_mach = 0.0;
    if (c->has_mach && c->ext_min.calibers < c->barrowman.calibers) {
        c->min = c->ext_min;
        c->min_method = AERO_METHOD_EXTENDED;
        c->min_mach = c->ext_min_mach;
    }
    /* Angle of attack. */
    if (in->n_alpha == 0)
        return;
    aeroi_series s = {in->n_alpha, NULL, NULL, in->alpha, x, d, order};
    c->has_alpha = true;
    for (size_t k = 0; k < s.n; ++k) {
        double m = aeroi_series_margin(&s, k), a = aeroi_series_angle(&s, k);
        if (k == 0 || m < c->alpha_min_margin ||
            (m == c->alpha_min_margin && a < c->alpha_min_at_deg)) {
            c->alpha_min_margin = m;
            c->alpha_min_at_deg = a;
        }
    }
    c->has_alpha_at_min_margin = aeroi_series_crossing(&s, r->limits.min_margin,
                                                       &c->alpha_at_min_margin_deg);
    c->has_alpha_at_recommended = aeroi_series_crossing(&s, r->rec.recommended,
                                                        &c->alpha_at_recommended_deg);
    c->has_alpha_at_zero = aeroi_series_crossing(&s, 0.0, &c->alpha_at_zero_deg);
    if (r->gust.has_angle)
        c->has_gust_margin = aeroi_series_at(&s, r->gust.angle_deg, &c->gust_margin);
}

static void damping(const aero_stability_input *in, const aero_flight *fl, aero_stability_result *r)
{
    if (r->n_cg == 0)
        return;
    const aero_extended_setup *s = in->setup;
    const aero_vehicle *v = &in->prepared->c.vehicle;
    double a = s->air.speed_of_sound;
    double speed;
    aero_speed_source src;
    if (fl->has_damping_speed) {
        speed = fl->damping_speed;
        src = AERO_SPEED_DAMPING_SPEED;
    } else if (fl->has_rail_exit_speed) {
        speed = fl->rail_exit_speed;
        src = AERO_SPEED_RAIL_EXIT;
    } else {
        speed = s->alpha_mach * a;
        src = AERO_SPEED_ALPHA_MACH;
    }
    double mach = fmin(fmax(speed / a, 0.0), 10.0);
    aero_extended_point p;
    if (aero_extended_at_mach(s, in->prepared, mach, &p, NULL) != AERO_OK)
        return;
    aero_lift_term terms[AERO_MAX_EXT_COMPONENTS];
    for (size_t i = 0; i < p.n; ++i) {
        terms[i].cn_alpha = p.c[i].cn_alpha;
        terms[i].cp = p.c[i].cp;
    }
    const aero_mass *m = &v->mass;
    if (aero_damping_compute(terms, p.n, r->cg[0].x, s->d, s->area, s->air.density, speed,
                             m->has_pitch_inertia, m->pitch_inertia, &r->damping) != AERO_OK)
        return;
    r->damping.mach = mach;
    r->damping.source = src;
    for (size_t i = 0; i < p.n; ++i) {
        r->damping.terms[i].kind = p.c[i].kind;
        r->damping.terms[i].index = p.c[i].index;
    }
}

/* ---- The rules -------------------------------------------------------- */

/* A body alone: its normal force acts near the nose, ahead of any CG a
 * rocket has (Barrowman's nose term at 0.466 L_N to 2/3 L_N against a body
 * of many calibres); the margins say by how much. */
static void fin_rules(const aero_stability_input *in, aero_stability_result *r, aero_diags *diags)
{
    if (in->prepared->c.vehicle.n_fin_sets > 0)
        return;
    aero_diag f = finding(AERO_D_NO_FINS, AERO_ERROR);
    about_vehicle(&f, AERO_PART_VEHICLE, 0, AERO_FIELD_FIN_SETS);
    f.value = in->barrowman->cp;
    push(r, diags, &f);
}

/* The margin the thresholds apply to: the uncertainty's, when given. */
static void margin_used(const aero_uncertainty_summary *u, aero_stability_result *r)
{
    r->margin_used = r->min.calibers;
    if (!u || !u->has_margin || !r->has_margin)
        return;
    const aero_stability_limits *l = &r->limits;
    r->has_uncertainty = true;
    aero_uncertainty_verdict(u, l->min_margin, r->rec.recommended, l->nominal_margin,
                             &r->margin_used);
    r->used_point = l->nominal_margin ? u->nominal_point : u->worst_point;
}

static void margin_rules(const aero_stability_input *in, const aero_unc_point *points,
                         aero_stability_result *r, aero_diags *diags)
{
    const aero_stability_limits *l = &r->limits;
    if (r->n_cg == 0) {
        /* Where the CG would have to be: the Barrowman CP less the margins. */
        double d = in->prepared->geometry.reference_diameter, cp = in->barrowman->cp;
        aero_diag f = finding(AERO_D_NO_CG, AERO_ERROR);
        about_vehicle(&f, AERO_PART_MASS, 0, AERO_FIELD_CG);
        f.value = cp;
        f.limit = cp - r->rec.recommended * d;
        f.extra = cp - l->min_margin * d;
        push(r, diags, &f);
        return;
    }
    aero_code code = AERO_D_COUNT;
    aero_severity sev = AERO_ERROR;
    double limit = 0.0, m = r->margin_used;
    if (m < 0.0) {
        code = AERO_D_MARGIN_NEGATIVE;
    } else if (m < l->min_margin) {
        code = AERO_D_MARGIN_BELOW_MINIMUM;
        limit = l->min_margin;
    } else if (m < r->rec.recommended) {
        code = AERO_D_MARGIN_BELOW_RECOMMENDED;
        sev = AERO_WARNING;
        limit = r->rec.recommended;
    }
    if (code != AERO_D_COUNT) {
        aero_diag f = finding(code, sev);
        if (code == AERO_D_MARGIN_BELOW_RECOMMENDED)
            f.source = "paper section 4, Ref. 5 table";
        about_cg(&f, r, r->min_cg);
        f.value = m;
        f.limit = limit;
        f.extra = r->min.percent_length;
        f.method = r->min_method;
        f.mach = r->min_mach;
        if (r->has_uncertainty) {
            const aero_geometry *g = &in->prepared->geometry;
            const aero_unc_point *u = &points[r->used_point];
            f.extra = 100.0 * m * g->reference_diameter / g->length;
            f.method = u->method;
            f.mach = u->mach;
        }
        f.has_mach = f.method == AERO_METHOD_EXTENDED;
        push(r, diags, &f);
    }
    /* Weathercocking: the launch margin (Barrowman's, the one the paper's
     * rules of thumb quote) at the first CG. */
    if (r->cg[0].barrowman.calibers > l->weathercock) {
        aero_diag f = finding(AERO_D_MARGIN_WEATHERCOCK, AERO_INFO);
        about_cg(&f, r, 0);
        f.value = r->cg[0].barrowman.calibers;
        f.limit = l->weathercock;
        f.method = AERO_METHOD_BARROWMAN;
        push(r, diags, &f);
    }
    /* A CG over the burn with less margin than at launch: the CG moves aft
     * (hybrids, section 3 "Barrowman's analysis"). */
    if (r->cg[0].kind == AERO_CG_LAUNCH) {
        size_t worst = 0;
        for (size_t i = 1; i < r->n_cg; ++i)
            if (r->cg[i].min.calibers < r->cg[worst].min.calibers - EPS)
                worst = i;
        if (worst != 0) {
            aero_diag f = finding(AERO_D_CG_MOVES_AFT, AERO_INFO);
            about_cg(&f, r, worst);
            f.value = r->cg[worst].min.calibers;
            f.limit = r->cg[0].min.calibers;
            f.extra = r->cg[worst].x - r->cg[0].x;
            f.method = r->cg[worst].min_method;
            f.has_mach = f.method == AERO_METHOD_EXTENDED;
            f.mach = r->cg[worst].min_mach;
            push(r, diags, &f);
        }
    }
}

static void mach_rules(const aero_stability_input *in, aero_stability_result *r, aero_diags *diags)
{
    /* The transonic loss: the CG with the largest. */
    size_t worst = SIZE_MAX;
    for (size_t i = 0; i < r->n_cg; ++i)
        if (r->cg[i].has_transonic &&
            (worst == SIZE_MAX || r->cg[i].transonic_loss > r->cg[worst].transonic_loss))
            worst = i;
    if (worst != SIZE_MAX && r->cg[worst].transonic_loss > EPS) {
        const aero_cg_stability *c = &r->cg[worst];
        aero_diag f = finding(AERO_D_TRANSONIC_MARGIN_LOSS,
                              c->transonic_loss >= AERO_STAB_TRANSONIC_LOSS_WARNING ? AERO_WARNING
                                                                                    : AERO_INFO);
        about_cg(&f, r, worst);
        f.axis = AERO_AXIS_MACH;
        f.value = c->transonic_loss;
        f.limit = AERO_STAB_TRANSONIC_LOSS_WARNING;
        f.extra = c->transonic_min;
        f.method = AERO_METHOD_EXTENDED;
        f.has_mach = true;
        f.mach = c->transonic_min_mach;
        push(r, diags, &f);
    }
    /* Goes transonic but the sweep holds no point of the zone. */
    bool zone = false;
    for (size_t k = 0; k < in->n_mach; ++k) {
        double m = in->mach[k].mach;
        zone |= in_envelope(r, m) && m >= AERO_STAB_TRANSONIC_LO - EPS &&
                m <= AERO_STAB_TRANSONIC_HI + EPS;
    }
    if (r->rec.applies[AERO_PROFILE_TRANSONIC] && !zone) {
        aero_diag f = finding(AERO_D_TRANSONIC_NOT_ANALYSED, AERO_WARNING);
        f.axis = AERO_AXIS_MACH;
        f.value = r->max_mach;
        f.limit = AERO_STAB_TRANSONIC_LO;
        f.extra = AERO_STAB_TRANSONIC_HI;
        push(r, diags, &f);
    }
    if (r->has_peak_mach && r->peak_mach > r->max_mach + EPS) {
        aero_diag f = finding(AERO_D_PEAK_MACH_BEYOND_SWEEP, AERO_WARNING);
        f.axis = AERO_AXIS_MACH;
        f.value = r->peak_mach;
        f.limit = r->max_mach;
        f.has_mach = true;
        f.mach = r->peak_mach;
        push(r, diags, &f);
    }
    if (r->rec.slender) {
        aero_diag f = finding(AERO_D_SLENDER_VEHICLE, AERO_INFO);
        f.source = "ESDU 89014";
        about_vehicle(&f, AERO_PART_VEHICLE, 0, AERO_FIELD_BODY);
        f.value = r->rec.length_calibers;
        f.limit = r->limits.slender_calibers;
        f.extra = r->rec.addition;
        push(r, diags, &f);
    }
}

static void angle_rules(const aero_stability_input *in, aero_stability_result *r, aero_diags *diags)
{
    const aero_stability_limits *l = &r->limits;
    const aero_stab_gust *gu = &r->gust;
    double alpha_mach = in->setup->alpha_mach;
    bool gust_negative = false;
    if (gu->has_angle && gu->angle_deg > l->gust_limit_deg) {
        aero_diag f = finding(AERO_D_GUST_ANGLE_HIGH, AERO_WARNING);
        f.source = "equ. 3.2";
        about_vehicle(&f, AERO_PART_LAUNCH, 0, AERO_FIELD_RAIL_EXIT_SPEED);
        f.value = gu->angle_deg;
        f.limit = l->gust_limit_deg;
        f.extra = gu->min_rail_exit_speed;
        f.has_alpha = true;
        f.alpha_deg = gu->angle_deg;
        push(r, diags, &f);
    }
    if (gu->has_angle && in->n_alpha > 0 && r->n_cg > 0) {
        if (!gu->has_margin) {
            double top = 0.0;
            for (size_t k = 0; k < in->n_alpha; ++k)
                top = fmax(top, fabs(in->alpha[k].alpha) * 180.0 / AERO_PI);
            aero_diag f = finding(AERO_D_GUST_ANGLE_OUTSIDE_SWEEP, AERO_WARNING);
            f.axis = AERO_AXIS_ALPHA;
            f.value = gu->angle_deg;
            f.limit = top;
            f.has_alpha = true;
            f.alpha_deg = gu->angle_deg;
            push(r, diags, &f);
        } else if (gu->margin < l->min_margin) {
            gust_negative = gu->margin < 0.0;
            aero_diag f = finding(gust_negative ? AERO_D_GUST_MARGIN_NEGATIVE
                                                : AERO_D_GUST_MARGIN_BELOW_MINIMUM,
                                  gust_negative ? AERO_ERROR : AERO_WARNING);
            about_cg(&f, r, gu->margin_cg);
            f.value = gu->margin;
            f.limit = gust_negative ? 0.0 : l->min_margin;
            f.extra = gu->angle_deg;
            f.method = AERO_METHOD_EXTENDED;
            f.has_mach = true;
            f.mach = alpha_mach;
            f.has_alpha = true;
            f.alpha_deg = gu->angle_deg;
            push(r, diags, &f);
        }
    }
    /* The first angle where a CG's margin reaches zero, and where it falls
     * under the minimum; the smallest over the CG positions. */
    size_t zero = SIZE_MAX, low = SIZE_MAX;
    for (size_t i = 0; i < r->n_cg; ++i) {
        const aero_cg_stability *c = &r->cg[i];
        if (c->has_alpha_at_zero &&
            (zero == SIZE_MAX || c->alpha_at_zero_deg < r->cg[zero].alpha_at_zero_deg))
            zero = i;
        if (c->has_alpha_at_min_margin &&
            (low == SIZE_MAX || c->alpha_at_min_margin_deg < r->cg[low].alpha_at_min_margin_deg))
            low = i;
    }
    if (zero != SIZE_MAX && !gust_negative && r->min.calibers >= 0.0) {
        aero_diag f = finding(AERO_D_ALPHA_MARGIN_ZERO, AERO_WARNING);
        about_cg(&f, r, zero);
        f.value = r->cg[zero].alpha_at_zero_deg;
        f.limit = 0.0;
        f.method = AERO_METHOD_EXTENDED;
        f.has_mach = true;
        f.mach = alpha_mach;
        f.has_alpha = true;
        f.alpha_deg = r->cg[zero].alpha_at_zero_deg;
        push(r, diags, &f);
    }
    if (low != SIZE_MAX && r->min.calibers >= l->min_margin) {
        aero_diag f = finding(AERO_D_ALPHA_MARGIN_BELOW_MINIMUM, AERO_INFO);
        about_cg(&f, r, low);
        f.value = r->cg[low].alpha_at_min_margin_deg;
        f.limit = l->min_margin;
        f.method = AERO_METHOD_EXTENDED;
        f.has_mach = true;
        f.mach = alpha_mach;
        f.has_alpha = true;
        f.alpha_deg = r->cg[low].alpha_at_min_margin_deg;
        push(r, diags, &f);
    }
}

static void geometry_rules(const aero_stability_input *in, aero_stability_result *r,
                           aero_diags *diags)
{
    const aero_geometry *g = &in->prepared->geometry;
    const aero_vehicle *v = &in->prepared->c.vehicle;
    double slope = g->boattail_half_angle * 180.0 / AERO_PI;
    if (g->has_boattail && slope > AERO_STAB_BOATTAIL_SEPARATION_DEG) {
        aero_diag f = finding(AERO_D_BOATTAIL_SEPARATION, AERO_WARNING);
        about_vehicle(&f, AERO_PART_BODY, g->boattail_index, AERO_FIELD_LENGTH);
        f.value = slope;
        f.hi = f.limit = AERO_STAB_BOATTAIL_SEPARATION_DEG;
        /* the extended method's note of the same code and source: merged */
        f.source = "ESDU 87033";
        f.parameter = "half_angle_deg";
        push(r, diags, &f);
    }
    for (size_t i = 0; i < v->n_fin_sets; ++i) {
        const aero_fin_geometry *fg = &g->fin_sets[i];
        if (fg->aspect_ratio < AERO_STAB_FIN_AR_LO || fg->aspect_ratio > AERO_STAB_FIN_AR_HI) {
            aero_diag f = finding(AERO_D_FIN_ASPECT_RATIO, AERO_WARNING);
            f.source = "ESDU 93034";
            about_vehicle(&f, AERO_PART_FIN_SET, i, AERO_FIELD_SPAN);
            f.value = fg->aspect_ratio;
            f.limit = AERO_STAB_FIN_AR_LO;
            f.extra = AERO_STAB_FIN_AR_HI;
            push(r, diags, &f);
        }
        const aero_fin_set *fs = &v->fin_sets[i];
        double ratio = fs->has_thickness ? fs->thickness / fg->mac_length : 0.0;
        if (ratio > AERO_STAB_FIN_THICKNESS_RATIO) {
            aero_diag f = finding(AERO_D_FIN_THICKNESS, AERO_WARNING);
            f.source = "ESDU 93034/90013";
            about_vehicle(&f, AERO_PART_FIN_SET, i, AERO_FIELD_THICKNESS);
            f.value = ratio;
            f.limit = AERO_STAB_FIN_THICKNESS_RATIO;
            f.extra = fs->thickness;
            push(r, diags, &f);
        }
    }
}

static void damping_rules(const aero_stability_input *in, aero_stability_result *r,
                          aero_diags *diags)
{
    const aero_damping *dm = &r->damping;
    if (!dm->valid)
        return;
    if (!(dm->damping_moment > 0.0)) {
        aero_diag f = finding(AERO_D_DAMPING_NEGATIVE, AERO_WARNING);
        about_cg(&f, r, 0);
        f.value = dm->damping_moment;
        f.has_mach = true;
        f.mach = dm->mach;
        push(r, diags, &f);
    }
    if (!dm->has_inertia) {
        aero_diag f = finding(AERO_D_NO_PITCH_INERTIA, AERO_INFO);
        about_vehicle(&f, AERO_PART_MASS, 0, AERO_FIELD_PITCH_INERTIA);
        push(r, diags, &f);
    }
    aero_diag f = finding(AERO_D_DAMPING_SINGLE_PLANE, AERO_INFO);
    about_vehicle(&f, AERO_PART_MASS, 0,
                  dm->has_inertia ? AERO_FIELD_PITCH_INERTIA : AERO_FIELD_NONE);
    f.value = dm->oscillates ? dm->damping_ratio : 0.0;
    f.extra = dm->oscillates ? dm->natural_frequency_hz : 0.0;
    f.has_mach = true;
    f.mach = dm->mach;
    push(r, diags, &f);
    (void)in;
}

/* The stream's findings from first on: errors first, then warnings, then
 * info; stable within a severity. */
static void order(aero_diags *diags, size_t first)
{
    if (!diags)
        return;
    for (size_t i = first + 1; i < diags->n; ++i) {
        aero_diag f = diags->items[i];
        size_t j = i;
        while (j > first && diags->items[j - 1].severity < f.severity) {
            diags->items[j] = diags->items[j - 1];
            --j;
        }
        diags->items[j] = f;
    }
}

static bool limits_ok(const aero_stability_limits *l)
{
    return isfinite(l->min_margin) && isfinite(l->weathercock) && isfinite(l->slender_calibers) &&
           isfinite(l->windy_wind_speed) && isfinite(l->jetstream_altitude) &&
           isfinite(l->gust_limit_deg) && l->gust_limit_deg > 0.0 && l->gust_limit_deg < 90.0 &&
           (!l->has_recommended_margin || isfinite(l->recommended_margin));
}

size_t aero_stability_cg_count(const aero_prepared *p)
{
    const aero_mass *m = &p->c.vehicle.mass;
    return (m->has_cg ? 1u : 0u) + (m->has_cg_burnout ? 1u : 0u) + p->c.flight.n_cg_positions;
}

aero_status aero_stability_analyze(const aero_stability_input *in, aero_stability_result *out,
                                   aero_diags *diags)
{
    return aero_stability_analyze_uncertain(in, NULL, NULL, out, diags);
}

aero_status aero_stability_analyze_uncertain(const aero_stability_input *in,
                                             const aero_uncertainty_summary *u,
                                             const aero_unc_point *points,
                                             aero_stability_result *out, aero_diags *diags)
{
    if ((u && !points) || !in || !out || !in->prepared || !in->barrowman || !in->setup ||
        (in->n_mach && !in->mach) || (in->n_alpha && !in->alpha) ||
        in->n_alpha > AERO_STAB_MAX_ALPHA || !limits_ok(&in->prepared->c.limits) ||
        in->prepared->c.flight.n_cg_positions > AERO_MAX_CG_POSITIONS)
        return AERO_E_ARG;
    const aero_flight *fl = &in->prepared->c.flight;
    const aero_stability_limits *limits = &in->prepared->c.limits;
    memset(out, 0, sizeof *out);
    out->limits = *limits;
    const aero_vehicle *v = &in->prepared->c.vehicle;

    out->has_peak_mach = fl->has_peak_mach;
    out->peak_mach = fl->peak_mach;
    for (size_t k = 0; k < in->n_mach; ++k) {
        out->max_mach = fmax(out->max_mach, in->mach[k].mach);
        if (in_envelope(out, in->mach[k].mach))
            out->n_envelope++;
    }
    if (v->mass.has_cg)
        add_cg(out, AERO_CG_LAUNCH, 0, v->mass.cg);
    if (v->mass.has_cg_burnout)
        add_cg(out, AERO_CG_BURNOUT, 0, v->mass.cg_burnout);
    for (size_t i = 0; i < fl->n_cg_positions; ++i)
        add_cg(out, AERO_CG_POSITION, i, fl->cg_positions[i]);

    out->rec = aero_stability_recommend(in->prepared);
    gust(fl, out);
    /* The angles in increasing order, once for every CG (on the stack: at
     * most AERO_STAB_MAX_ALPHA of them). */
    size_t by_angle[AERO_STAB_MAX_ALPHA];
    aeroi_series angles = {in->n_alpha, NULL, NULL, in->alpha, 0.0, 1.0, NULL};
    aeroi_series_order(&angles, by_angle);
    for (size_t i = 0; i < out->n_cg; ++i) {
        cg_margins(in, by_angle, out, &out->cg[i]);
        margin_series(in, i, &out->cg[i]);
        aero_cg_stability *c = &out->cg[i];
        if (!out->has_margin || c->min.calibers < out->min.calibers) {
            out->has_margin = true;
            out->min = c->min;
            out->min_method = c->min_method;
            out->min_mach = c->min_mach;
            out->min_cg = i;
        }
        if (c->has_gust_margin && (!out->gust.has_margin || c->gust_margin < out->gust.margin)) {
            out->gust.has_margin = true;
            out->gust.margin = c->gust_margin;
            out->gust.margin_cg = i;
        }
    }
    damping(in, fl, out);
    margin_used(u, out);

    size_t first = diags ? diags->n : 0;
    out->verdict = AERO_VERDICT_PASS;
    fin_rules(in, out, diags);
    margin_rules(in, points, out, diags);
    mach_rules(in, out, diags);
    angle_rules(in, out, diags);
    geometry_rules(in, out, diags);
    damping_rules(in, out, diags);
    order(diags, first);
    return AERO_OK;
}
