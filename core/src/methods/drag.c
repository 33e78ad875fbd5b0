/* The drag build-up (paper section 6) and its generic curves: every
 * component's friction, form, base and wave terms summed, plus the
 * excrescence allowance. Where the paper gives no formula, each term cites
 * the published method it uses. */
#include <math.h>
#include <string.h>

#include "aero/constants.h"
#include "components/components.h"
#include "components/drag_laws.h"
#include "data/tables.h"

/* The fins' edges against the body's frontal area: past half of it their
 * pressure and base drag dominate any build-up. */
static void fin_edge_note(const aero_vehicle *v, const aero_geometry *g, const aero_drag_setup *s,
                          aero_diags *notes)
{
    double edges = 0.0;
    for (size_t i = 0; i < v->n_fin_sets; ++i)
        edges += s->fins[i].le_area;
    double body = 0.25 * AERO_PI * g->max_diameter * g->max_diameter;
    if (edges > 0.5 * body)
        aeroi_note_put(notes, AERO_D_FINS_FRONTAL_AREA, AERO_WARNING, AERO_PART_VEHICLE, 0,
                       AERO_FIELD_FIN_SETS, NULL, NULL, edges / body, 0.0, 0.5);
}

aero_status aero_drag_prepare(const aero_prepared *p, aero_drag_setup *s, aero_diags *notes)
{
    if (!p || !s)
        return AERO_E_ARG;
    const aero_vehicle *v = &p->c.vehicle;
    const aero_geometry *g = &p->geometry;
    const aero_drag_input *in = &p->drag;
    memset(s, 0, sizeof *s);
    s->in = *in;
    s->length = g->length;
    s->area = g->reference_area;
    s->fineness = g->length / g->reference_diameter;
    s->body_form_factor = 60.0 / pow(s->fineness, 3.0) + 0.0025 * s->fineness;
    s->body_roughness = aeroi_roughness(in->roughness / g->length);
    s->transition_offset = aeroi_transition_offset(in->transition_reynolds);
    s->nose_wetted = g->nose.wetted_area;
    s->body_wetted = aeroi_body_wetted_area(v, g);
    double d_base = aeroi_base_diameter(v, g);
    s->base_area = 0.25 * AERO_PI * d_base * d_base;
    s->nozzle_area = in->has_nozzle
                         ? 0.25 * AERO_PI * in->nozzle_exit_diameter * in->nozzle_exit_diameter
                         : 0.0;
    s->nose_half_angle = atan(0.5 * v->nose.diameter / v->nose.length);
    s->nose_area = 0.25 * AERO_PI * v->nose.diameter * v->nose.diameter;
    s->n_fin_sets = v->n_fin_sets;
    for (size_t i = 0; i < v->n_fin_sets; ++i) {
        aeroi_fin_drag_prepare(&v->fin_sets[i], &g->fin_sets[i], in->roughness, &s->fins[i]);
        if (!v->fin_sets[i].has_thickness)
            aeroi_note_put(notes, AERO_D_FIN_THICKNESS_MISSING, AERO_INFO, AERO_PART_FIN_SET, i,
                           AERO_FIELD_THICKNESS, NULL, NULL, 0.0, 0.0, 0.0);
    }
    fin_edge_note(v, g, s, notes);
    aeroi_nose_drag_notes(v, s, notes);
    aeroi_note_put(notes, AERO_D_DRAG_FLIGHT_AVERAGE, AERO_INFO, AERO_PART_VEHICLE, 0,
                   AERO_FIELD_NONE, "paper section 6", NULL, 0.0, 0.0, 0.0);
    return AERO_OK;
}

/* The paper's excrescence allowances, 10 % subsonic, 20 % transonic, 15 %
 * supersonic, each changed over +-0.05 Mach around 0.8 and 1.2 (linear) so
 * the total has no jump. */
static double excrescence_fraction(double m)
{
    if (m <= 0.75)
        return 0.10;
    if (m < 0.85)
        return 0.10 + 0.10 * (m - 0.75) / 0.10;
    if (m <= 1.15)
        return 0.20;
    if (m < 1.25)
        return 0.20 - 0.05 * (m - 1.15) / 0.10;
    return 0.15;
}

/* A launch lug (its blunt annulus and its friction) and rail buttons
 * (cylinders in crossflow, CD 1.2, Hoerner ch. 3). */
static double fittings_drag(const aero_drag_setup *s, double m, double cf_body)
{
    double exc = 0.0, S = s->area;
    if (s->in.has_launch_lug) {
        double o = s->in.lug_outer_diameter, in = s->in.lug_inner_diameter;
        exc += aeroi_blunt_cd(m) * 0.25 * AERO_PI * (o * o - in * in) / S +
               cf_body * AERO_PI * (o + in) * s->in.lug_length / S;
    }
    return exc;
}

/* The body's Cf at Reynolds number re: transitional where the flow is
 * laminar near the nose (lam 1), turbulent where it is not (lam 0), blended
 * between. A weight of 0 or 1 leaves the other law out, which adds exactly
 * nothing to the blend, so it is not computed. */
static double body_friction(const aero_drag_setup *s, double re, double lam, double m)
{
    const aero_drag_roughness *r = &s->body_roughness;
    double re_tr = s->in.transition_reynolds;
    double laminar = 0.0, turbulent = 0.0;
    if (lam > 0.0)
        laminar = aeroi_cf(aeroi_cf_transitional_with(re, re_tr, s->transition_offset), re, r, m);
    if (lam < 1.0)
        turbulent = aeroi_cf(aeroi_cf_turbulent(re), re, r, m);
    return lam * laminar + (1.0 - lam) * turbulent;
}

aero_status aero_drag_at_mach(const aero_drag_setup *s, const aero_air *air, double mach,
                              aero_drag_point *out)
{
    if (!s || !air || !out || !(mach >= 0.0 && mach <= AERO_LIMIT_MACH))
        return AERO_E_ARG;
    /* Mach 0 has no flow: friction is taken at Mach 0.01. */
    double m = fmax(mach, 0.01);
    double re_m = air->density * air->speed_of_sound * m / air->dynamic_viscosity;
    double L = s->length, S = s->area;
    out->mach = mach;
    out->reynolds = re_m * L;

    /* Laminar flow near the nose only subsonic: shocks trip the boundary
     * layer at the nose from about Mach 0.8 (the paper); faded over 0.7-0.8. */
    double lam = fmin(fmax((0.8 - m) / 0.1, 0.0), 1.0);
    double re_tr = s->in.transition_reynolds;
    double cf_body = body_friction(s, out->reynolds, lam, m);
    double x_tr = re_tr / re_m;
    out->x_transition = lam > 0.0 ? fmin(x_tr, L) : (double)NAN;

    aeroi_drag_terms t = {aeroi_body_friction_drag(s, cf_body), aeroi_body_form_drag(s, cf_body),
                          0.0, aeroi_nose_wave_drag(s, m), 0.0};
    for (size_t i = 0; i < s->n_fin_sets; ++i)
        aeroi_fin_drag(&s->fins[i], re_m, m, S, &t);
    aeroi_clamp c;   /* past Mach 8 the curves are held: the build-up is what matters there */
    aeroi_interp1(&AEROI_T_DRAG_GENERIC_OFF, mach, &out->generic_off, &c);
    aeroi_interp1(&AEROI_T_DRAG_GENERIC_ON, mach, &out->generic_on, &c);
    t.base += aeroi_body_base_drag(s, out, m);

    /* Excrescences: an allowance on the friction, its form factors and the
     * wave drag (what surface imperfections add to), the paper's schedule or
     * the request's fraction, not on the base and the blunt edges' pressure
     * drag, which no rivet or joint adds to; plus the fittings. */
    out->excrescence_fraction = s->in.has_excrescence_allowance ? s->in.excrescence_allowance
                                                                : excrescence_fraction(m);
    double exc = out->excrescence_fraction * (t.friction + t.form + t.wave);
    exc += fittings_drag(s, m, cf_body);
    exc += s->in.rail_buttons * 1.2 * s->in.button_diameter * s->in.button_height / S;

    out->skin_friction = t.friction;
    out->form = t.form + t.pressure;
    out->base = t.base;
    out->wave = t.wave;
    out->excrescence = exc;
    out->total = out->skin_friction + out->form + out->base + out->wave + exc;
    return isfinite(out->total) ? AERO_OK : AERO_E_DEGENERATE;
}

/* The wire name of a point's largest term, and its value. */
static const char *largest_term(const aero_drag_point *p, double *value)
{
    const struct {
        const char *name;
        double cd;
    } terms[] = {{"skin_friction", p->skin_friction},
                 {"form", p->form},
                 {"base", p->base},
                 {"wave", p->wave},
                 {"excrescence", p->excrescence}};
    size_t k = 0;
    for (size_t i = 1; i < sizeof terms / sizeof terms[0]; ++i)
        if (terms[i].cd > terms[k].cd)
            k = i;
    *value = terms[k].cd;
    return terms[k].name;
}

void aero_drag_explain(const aero_drag_setup *s, const aero_drag_point *pts, size_t n,
                       aero_diags *diags)
{
    if (!s || !pts)
        return;
    const aero_drag_point *worst = NULL;
    double worst_ratio = 1.5;
    for (size_t i = 0; i < n; ++i) {
        const aero_drag_point *p = &pts[i];
        double generic = s->in.power == AERO_POWER_ON ? p->generic_on : p->generic_off;
        if (p->mach <= 0.8 && generic > 0.0 && p->total / generic > worst_ratio) {
            worst = p;
            worst_ratio = p->total / generic;
        }
    }
    if (!worst)
        return;
    double cd;
    aero_path vehicle = {.part = AERO_PART_VEHICLE, .field = AERO_FIELD_NONE};
    aero_diag d = aero_diag_make(AERO_D_DRAG_ABOVE_GENERIC, AERO_WARNING, vehicle);
    d.parameter = largest_term(worst, &cd);
    d.source = "paper section 6";
    d.value = worst_ratio;
    d.hi = 1.5;
    d.extra = cd / worst->total;
    d.has_mach = true;
    d.mach = worst->mach;
    aero_diag_add(diags, &d);
}

aero_status aero_drag_calibration(const aero_drag_setup *s, const aero_air *air, double mach,
                                  double cd_measured, double *factor)
{
    if (!factor || !(cd_measured > 0.0))
        return AERO_E_ARG;
    aero_drag_point p;
    aero_status st = aero_drag_at_mach(s, air, mach, &p);
    if (st != AERO_OK)
        return st;
    *factor = cd_measured / p.total;
    return AERO_OK;
}
