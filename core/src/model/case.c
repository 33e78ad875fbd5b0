/* The analysis case: its defaults, its validation against every limit and
 * physical rule, and its prepared form. */
#include "aero/case.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "aero/constants.h"
#include "aero/validate.h"
#include "model/model.h"
#include "model/planform.h"

/* Equivalent sand-grain roughness heights of the named finishes (S.
 * Niskanen, OpenRocket technical documentation, table 3.2). */
double aero_finish_roughness(aero_finish f)
{
    static const double HEIGHT[AERO_FINISH_COUNT] = {2e-6, 20e-6, 60e-6, 150e-6, 500e-6};
    return f >= 0 && f < AERO_FINISH_COUNT ? HEIGHT[f] : HEIGHT[AERO_FINISH_PAINT];
}

const char *aero_variant_name(aero_variant v)
{
    return v == AERO_VARIANT_PAPER ? "paper" : "corrected";
}

void aero_case_defaults(aero_case *c)
{
    memset(c, 0, sizeof *c);
    c->conditions.alpha_mach = AERO_DEFAULT_ALPHA_MACH;
    c->conditions.power = AERO_POWER_OFF;
    c->flight = aero_flight_default();
    c->limits = aero_stability_default_limits();
}

/* ---- Limits ------------------------------------------------------------- */

typedef aeroi_errors checker;

static aero_path path(aero_part part, size_t index, aero_field field)
{
    aero_path p = {.part = part, .index = index, .field = field};
    return p;
}

/* v in [lo, hi] (NaN fails). */
static bool within(checker *k, aero_path at, double v, double lo, double hi)
{
    if (v >= lo && v <= hi)
        return true;
    aeroi_error(k, AERO_D_LIMIT, at, v, lo, hi);
    return false;
}

/* v in [0, hi] and > 0. */
static void positive(checker *k, aero_path at, double v, double hi)
{
    if (within(k, at, v, 0.0, hi) && !(v > 0.0))
        aeroi_error(k, AERO_D_LIMIT_POSITIVE, at, v, 0.0, hi);
}

static void length_limit(checker *k, aero_path at, double v)
{
    within(k, at, v, -AERO_LIMIT_LENGTH, AERO_LIMIT_LENGTH);
}

static void nose_limits(checker *k, const aero_nose *n)
{
    if (n->has_shape_parameter)
        within(k, path(AERO_PART_NOSE, 0, AERO_FIELD_SHAPE_PARAMETER), n->shape_parameter,
               -AERO_LIMIT_SHAPE_PARAMETER, AERO_LIMIT_SHAPE_PARAMETER);
    length_limit(k, path(AERO_PART_NOSE, 0, AERO_FIELD_LENGTH), n->length);
    length_limit(k, path(AERO_PART_NOSE, 0, AERO_FIELD_DIAMETER), n->diameter);
}

static void body_limits(checker *k, const aero_body *b, size_t i)
{
    length_limit(k, path(AERO_PART_BODY, i, AERO_FIELD_LENGTH), b->length);
    if (b->type == AERO_BODY_TUBE) {
        length_limit(k, path(AERO_PART_BODY, i, AERO_FIELD_DIAMETER), b->fore_diameter);
    } else {
        length_limit(k, path(AERO_PART_BODY, i, AERO_FIELD_FORE_DIAMETER), b->fore_diameter);
        length_limit(k, path(AERO_PART_BODY, i, AERO_FIELD_AFT_DIAMETER), b->aft_diameter);
        if (b->has_shape_parameter)
            within(k, path(AERO_PART_BODY, i, AERO_FIELD_SHAPE_PARAMETER), b->shape_parameter,
                   -AERO_LIMIT_SHAPE_PARAMETER, AERO_LIMIT_SHAPE_PARAMETER);
    }
}

static void fin_limits(checker *k, const aero_fin_set *f, size_t i)
{
    within(k, path(AERO_PART_FIN_SET, i, AERO_FIELD_COUNT), f->count, 1, AERO_MAX_FINS);
    length_limit(k, path(AERO_PART_FIN_SET, i, AERO_FIELD_ROOT_CHORD), f->root_chord);
    length_limit(k, path(AERO_PART_FIN_SET, i, AERO_FIELD_TIP_CHORD), f->tip_chord);
    length_limit(k, path(AERO_PART_FIN_SET, i, AERO_FIELD_SPAN), f->span);
    if (f->sweep_kind == AERO_SWEEP_ANGLE) {
        double lim = AERO_LIMIT_SWEEP_ANGLE_DEG * AERO_PI / 180.0;
        within(k, path(AERO_PART_FIN_SET, i, AERO_FIELD_SWEEP_ANGLE), f->sweep, -lim, lim);
    } else {
        length_limit(k, path(AERO_PART_FIN_SET, i, AERO_FIELD_SWEEP_LENGTH), f->sweep);
    }
    if (f->has_thickness)
        length_limit(k, path(AERO_PART_FIN_SET, i, AERO_FIELD_THICKNESS), f->thickness);
    length_limit(k, path(AERO_PART_FIN_SET, i, AERO_FIELD_POSITION), f->position);
    if (f->planform != AERO_PLANFORM_FREE_FORM)
        return;
    /* the points held; more is a rule of aero_validate's (too_many) */
    for (size_t j = 0; j < f->n_points && j < AERO_MAX_FIN_POINTS; ++j) {
        aero_path at = path(AERO_PART_FIN_SET, i, AERO_FIELD_POINTS);
        at.has_item = true;
        at.item = j;
        if (within(k, at, f->points[j].x, -AERO_LIMIT_LENGTH, AERO_LIMIT_LENGTH))
            length_limit(k, at, f->points[j].y);
    }
}

static void mass_limits(checker *k, const aero_mass *m)
{
    if (m->has_cg)
        length_limit(k, path(AERO_PART_MASS, 0, AERO_FIELD_CG), m->cg);
    if (m->has_cg_burnout)
        length_limit(k, path(AERO_PART_MASS, 0, AERO_FIELD_CG_BURNOUT), m->cg_burnout);
    if (m->has_mass)
        within(k, path(AERO_PART_MASS, 0, AERO_FIELD_MASS), m->mass, -AERO_LIMIT_MASS,
               AERO_LIMIT_MASS);
    if (m->has_pitch_inertia)
        within(k, path(AERO_PART_MASS, 0, AERO_FIELD_PITCH_INERTIA), m->pitch_inertia,
               -AERO_LIMIT_PITCH_INERTIA, AERO_LIMIT_PITCH_INERTIA);
}

static void fitting_limits(checker *k, const aero_fittings *f)
{
    if (f->has_roughness)
        within(k, path(AERO_PART_SURFACE, 0, AERO_FIELD_ROUGHNESS), f->roughness, 0.0,
               AERO_LIMIT_ROUGHNESS);
    if (f->has_nozzle)
        length_limit(k, path(AERO_PART_VEHICLE, 0, AERO_FIELD_NOZZLE_EXIT_DIAMETER),
                     f->nozzle_exit_diameter);
    if (f->has_launch_lug) {
        aero_part P = AERO_PART_LAUNCH_LUG;
        bool ok = within(k, path(P, 0, AERO_FIELD_LENGTH), f->lug_length, 0.0,
                         AERO_LIMIT_LUG_LENGTH);
        ok &= within(k, path(P, 0, AERO_FIELD_OUTER_DIAMETER), f->lug_outer_diameter, 0.0,
                     AERO_LIMIT_LUG_DIAMETER);
        if (within(k, path(P, 0, AERO_FIELD_INNER_DIAMETER), f->lug_inner_diameter, 0.0,
                   AERO_LIMIT_LUG_DIAMETER) &&
            ok && !(f->lug_inner_diameter < f->lug_outer_diameter))
            aeroi_error(k, AERO_D_LUG_BORE, path(P, 0, AERO_FIELD_INNER_DIAMETER),
                        f->lug_inner_diameter, 0.0, f->lug_outer_diameter);
    }
    if (f->has_rail_buttons) {
        aero_part P = AERO_PART_RAIL_BUTTONS;
        within(k, path(P, 0, AERO_FIELD_COUNT), f->rail_buttons, 1, AERO_LIMIT_RAIL_BUTTONS);
        within(k, path(P, 0, AERO_FIELD_DIAMETER), f->button_diameter, 0.0, AERO_LIMIT_BUTTON_SIZE);
        within(k, path(P, 0, AERO_FIELD_HEIGHT), f->button_height, 0.0, AERO_LIMIT_BUTTON_SIZE);
    }
}

static void vehicle_limits(checker *k, const aero_case *c)
{
    const aero_vehicle *v = &c->vehicle;
    if (v->has_reference_diameter)
        length_limit(k, path(AERO_PART_VEHICLE, 0, AERO_FIELD_REFERENCE_DIAMETER),
                     v->reference_diameter);
    nose_limits(k, &v->nose);
    for (size_t i = 0; i < v->n_body && i < AERO_MAX_BODY; ++i)
        body_limits(k, &v->body[i], i);
    for (size_t i = 0; i < v->n_fin_sets && i < AERO_MAX_FIN_SETS; ++i)
        fin_limits(k, &v->fin_sets[i], i);
    mass_limits(k, &v->mass);
    fitting_limits(k, &c->fittings);
}

static void tolerance_limits(checker *k, const aero_tolerances *t)
{
    aero_part P = AERO_PART_TOLERANCES;
    within(k, path(P, 0, AERO_FIELD_CG), t->cg, 0.0, AERO_LIMIT_TOLERANCE);
    within(k, path(P, 0, AERO_FIELD_FIN_POSITION), t->fin_position, 0.0, AERO_LIMIT_TOLERANCE);
    within(k, path(P, 0, AERO_FIELD_FIN_SPAN), t->fin_span, 0.0, AERO_LIMIT_TOLERANCE);
    within(k, path(P, 0, AERO_FIELD_FIN_THICKNESS), t->fin_thickness, 0.0, AERO_LIMIT_TOLERANCE);
}

static void condition_limits(checker *k, const aero_conditions *s)
{
    aero_part P = AERO_PART_CONDITIONS;
    for (size_t i = 0; i < s->n_mach; ++i)
        within(k, path(P, i, AERO_FIELD_MACH), s->mach[i], 0.0, AERO_LIMIT_MACH);
    double amax = AERO_LIMIT_ALPHA_DEG * AERO_PI / 180.0;
    for (size_t i = 0; i < s->n_alpha; ++i)
        within(k, path(P, i, AERO_FIELD_ALPHA), s->alpha[i], -amax, amax);
    within(k, path(P, 0, AERO_FIELD_ALTITUDE), s->altitude, AERO_ATMOSPHERE_MIN_ALTITUDE,
           AERO_ATMOSPHERE_MAX_ALTITUDE);
    within(k, path(P, 0, AERO_FIELD_ALPHA_MACH), s->alpha_mach, 0.0, AERO_LIMIT_ALPHA_MACH);
    aero_part C = AERO_PART_CALIBRATION;
    if (s->calibration == AERO_CALIBRATION_FACTOR) {
        within(k, path(C, 0, AERO_FIELD_FACTOR), s->calibration_factor,
               AERO_LIMIT_CALIBRATION_FACTOR_LO, AERO_LIMIT_CALIBRATION_FACTOR_HI);
    } else if (s->calibration == AERO_CALIBRATION_MEASURED) {
        within(k, path(C, 0, AERO_FIELD_MACH), s->calibration_mach, 0.0, AERO_LIMIT_MACH);
        within(k, path(C, 0, AERO_FIELD_CD), s->calibration_cd, AERO_LIMIT_CALIBRATION_CD_LO,
               AERO_LIMIT_CALIBRATION_CD_HI);
    }
    if (s->has_excrescence_allowance)
        within(k, path(P, 0, AERO_FIELD_EXCRESCENCE), s->excrescence_allowance, 0.0,
               AERO_LIMIT_EXCRESCENCE);
    if (s->has_transition_reynolds)
        within(k, path(P, 0, AERO_FIELD_TRANSITION_REYNOLDS), s->transition_reynolds,
               AERO_LIMIT_TRANSITION_RE_LO, AERO_LIMIT_TRANSITION_RE_HI);
}

static void launch_limits(checker *k, const aero_flight *f)
{
    aero_part P = AERO_PART_LAUNCH;
    if (f->has_wind_speed)
        within(k, path(P, 0, AERO_FIELD_WIND_SPEED), f->wind_speed, 0.0, AERO_LIMIT_WIND_SPEED);
    if (f->has_rail_exit_speed)
        within(k, path(P, 0, AERO_FIELD_RAIL_EXIT_SPEED), f->rail_exit_speed, AERO_LIMIT_SPEED_MIN,
               AERO_LIMIT_RAIL_EXIT_SPEED);
    if (f->has_gust_speed)
        within(k, path(P, 0, AERO_FIELD_GUST_SPEED), f->gust_speed, 0.0, AERO_LIMIT_WIND_SPEED);
}

static void flight_limits(checker *k, const aero_flight *f, const aero_stability_limits *l)
{
    aero_part P = AERO_PART_FLIGHT;
    within(k, path(P, 0, AERO_FIELD_STAGE), f->stage, 1, 2);
    if (f->has_peak_mach)
        within(k, path(P, 0, AERO_FIELD_PEAK_MACH), f->peak_mach, 0.0, AERO_LIMIT_MACH);
    if (f->has_peak_altitude)
        within(k, path(P, 0, AERO_FIELD_PEAK_ALTITUDE), f->peak_altitude,
               AERO_ATMOSPHERE_MIN_ALTITUDE, AERO_LIMIT_PEAK_ALTITUDE);
    for (size_t i = 0; i < f->n_cg_positions && i < AERO_MAX_CG_POSITIONS; ++i)
        length_limit(k, path(P, i, AERO_FIELD_CG_POSITIONS), f->cg_positions[i]);
    within(k, path(P, 0, AERO_FIELD_MIN_MARGIN), l->min_margin, 0.0, AERO_LIMIT_MARGIN);
    if (l->has_recommended_margin)
        within(k, path(P, 0, AERO_FIELD_RECOMMENDED_MARGIN), l->recommended_margin, 0.0,
               AERO_LIMIT_MARGIN);
    within(k, path(P, 0, AERO_FIELD_WEATHERCOCK), l->weathercock, 0.0, AERO_LIMIT_MARGIN);
    positive(k, path(P, 0, AERO_FIELD_SLENDER_CALIBERS), l->slender_calibers,
             AERO_LIMIT_SLENDER_CALIBERS);
    positive(k, path(P, 0, AERO_FIELD_GUST_LIMIT), l->gust_limit_deg, AERO_LIMIT_GUST_LIMIT_DEG);
    if (f->has_damping_speed)
        within(k, path(P, 0, AERO_FIELD_DAMPING_SPEED), f->damping_speed, AERO_LIMIT_SPEED_MIN,
               AERO_LIMIT_DAMPING_SPEED);
}

/* ---- Rules across inputs ------------------------------------------------ */

static double vehicle_length(const aero_vehicle *v)
{
    double length = v->nose.length;
    for (size_t i = 0; i < v->n_body; ++i)
        length += v->body[i].length;
    return length;
}

/* The CG positions over the burn lie on the vehicle, like vehicle.mass.cg. */
static void cg_position_rules(checker *k, const aero_case *c)
{
    double length = vehicle_length(&c->vehicle);
    for (size_t i = 0; i < c->flight.n_cg_positions; ++i) {
        double x = c->flight.cg_positions[i];
        if (!(x >= 0.0 && x <= length))
            aeroi_error(k, AERO_D_OUTSIDE_VEHICLE,
                        path(AERO_PART_FLIGHT, i, AERO_FIELD_CG_POSITIONS), x, 0.0, length);
    }
}

/* The nozzle exit fits in the base. */
static void nozzle_rules(checker *k, const aero_case *c)
{
    const aero_fittings *f = &c->fittings;
    const aero_vehicle *v = &c->vehicle;
    double aft = v->body[v->n_body - 1].aft_diameter;
    aero_path at = path(AERO_PART_VEHICLE, 0, AERO_FIELD_NOZZLE_EXIT_DIAMETER);
    if (!f->has_nozzle)
        return;
    if (!(f->nozzle_exit_diameter > 0.0))
        aeroi_error(k, AERO_D_LIMIT_POSITIVE, at, f->nozzle_exit_diameter, 0.0, aft);
    else if (f->nozzle_exit_diameter > aft)
        aeroi_error(k, AERO_D_NOZZLE_TOO_LARGE, at, f->nozzle_exit_diameter, 0.0, aft);
}

/* The launch lug lies along the body, the nose excluded, and so do the rail
 * buttons in their row along the rail. */
static void fitting_rules(checker *k, const aero_case *c)
{
    const aero_fittings *f = &c->fittings;
    double body = vehicle_length(&c->vehicle) - c->vehicle.nose.length;
    if (f->has_launch_lug && f->lug_length > body)
        aeroi_error(k, AERO_D_LONGER_THAN_BODY, path(AERO_PART_LAUNCH_LUG, 0, AERO_FIELD_LENGTH),
                    f->lug_length, 0.0, body);
    double row = f->rail_buttons * f->button_diameter;
    if (f->has_rail_buttons && row > body)
        aeroi_error(k, AERO_D_LONGER_THAN_BODY,
                    path(AERO_PART_RAIL_BUTTONS, 0, AERO_FIELD_DIAMETER), row, 0.0, body);
}

/* A thickness tolerance perturbs the sets that have a thickness: without
 * one it would be silently ignored. */
static void tolerance_rules(checker *k, const aero_case *c)
{
    const aero_vehicle *v = &c->vehicle;
    bool thick = false;
    for (size_t i = 0; i < v->n_fin_sets; ++i)
        thick |= v->fin_sets[i].has_thickness;
    if (c->tolerances.fin_thickness > 0.0 && !thick)
        aeroi_error(k, AERO_D_NO_FIN_THICKNESS,
                    path(AERO_PART_TOLERANCES, 0, AERO_FIELD_FIN_THICKNESS),
                    c->tolerances.fin_thickness, 0.0, 0.0);
}

size_t aero_case_check_limits(const aero_case *c, aero_diags *diags)
{
    if (!c)
        return 0;
    checker k = {diags, 0};
    vehicle_limits(&k, c);
    tolerance_limits(&k, &c->tolerances);
    condition_limits(&k, &c->conditions);
    launch_limits(&k, &c->flight);
    flight_limits(&k, &c->flight, &c->limits);
    return k.n;
}

static size_t validate(const aero_case *c, aero_diags *diags)
{
    checker k = {diags, aero_case_check_limits(c, diags)};
    if (k.n)
        return k.n;
    size_t n_vehicle = 0;
    aero_validate(&c->vehicle, diags, &n_vehicle);
    k.n += n_vehicle;
    if (k.n == 0)
        cg_position_rules(&k, c);
    if (k.n == 0)
        nozzle_rules(&k, c);
    if (k.n == 0)
        fitting_rules(&k, c);
    if (k.n == 0)
        tolerance_rules(&k, c);
    return k.n;
}

/* ---- Implausible inputs -------------------------------------------------- */

/* A warning about at: value over limit (extra: a second number). */
static void implausible(aero_diags *diags, aero_code code, aero_path at, double value, double limit,
                        double extra)
{
    aero_diag d = aero_diag_make(code, AERO_WARNING, at);
    d.value = value;
    d.limit = limit;
    d.extra = extra;
    aero_diag_add(diags, &d);
}

static double largest_diameter(const aero_vehicle *v)
{
    double d = v->nose.diameter;
    for (size_t i = 0; i < v->n_body; ++i)
        d = fmax(d, fmax(v->body[i].fore_diameter, v->body[i].aft_diameter));
    return d;
}

/* Fin sets whose root chords overlap (the outlines derived): the first set
 * ahead in the list that each overlaps, and by how much; and semi-spans
 * longer than the vehicle. */
static void fin_plausibility(const aero_vehicle *v, double length, aero_diags *diags)
{
    double tol = AEROI_MATCH_TOL * length;
    for (size_t j = 0; j < v->n_fin_sets; ++j) {
        const aero_fin_set *b = &v->fin_sets[j];
        for (size_t i = 0; i < j; ++i) {
            const aero_fin_set *a = &v->fin_sets[i];
            double overlap = fmin(a->position + a->root_chord, b->position + b->root_chord) -
                             fmax(a->position, b->position);
            if (overlap > tol) {
                implausible(diags, AERO_D_FIN_SETS_SHARE_STATION,
                            path(AERO_PART_FIN_SET, j, AERO_FIELD_POSITION), overlap, 0.0,
                            (double)i);
                break;
            }
        }
        double span_limit = AERO_PLAUSIBLE_FIN_SPAN_LENGTHS * length;
        if (b->span > span_limit)
            implausible(diags, AERO_D_FIN_SPAN_LARGE, path(AERO_PART_FIN_SET, j, AERO_FIELD_SPAN),
                        b->span, span_limit, 0.0);
    }
}

/* Launch guides and a roughness out of proportion to the body. */
static void fitting_plausibility(const aero_prepared *p, double diameter, aero_diags *diags)
{
    const aero_fittings *f = &p->c.fittings;
    double guide = AERO_PLAUSIBLE_GUIDE_DIAMETERS * diameter;
    if (f->has_launch_lug && f->lug_outer_diameter > guide)
        implausible(diags, AERO_D_LAUNCH_GUIDE_LARGE,
                    path(AERO_PART_LAUNCH_LUG, 0, AERO_FIELD_OUTER_DIAMETER), f->lug_outer_diameter,
                    guide, diameter);
    aero_path button = path(AERO_PART_RAIL_BUTTONS, 0, AERO_FIELD_DIAMETER);
    if (f->has_rail_buttons && f->button_diameter > guide) {
        implausible(diags, AERO_D_LAUNCH_GUIDE_LARGE, button, f->button_diameter, guide, diameter);
    } else if (f->has_rail_buttons && f->button_height > guide) {
        button.field = AERO_FIELD_HEIGHT;
        implausible(diags, AERO_D_LAUNCH_GUIDE_LARGE, button, f->button_height, guide, diameter);
    }
    double rough = AERO_PLAUSIBLE_ROUGHNESS_DIAMETERS * diameter;
    if (p->drag.roughness > rough)
        implausible(
            diags, AERO_D_ROUGHNESS_LARGE,
            path(AERO_PART_SURFACE, 0, f->has_roughness ? AERO_FIELD_ROUGHNESS : AERO_FIELD_NONE),
            p->drag.roughness, rough, diameter);
}

/* The warnings of a valid case whose parts are out of proportion to the
 * vehicle (aero/case.h, "Rules relating one part to the vehicle"). */
static void plausibility(const aero_prepared *p, aero_diags *diags)
{
    const aero_vehicle *v = &p->c.vehicle;
    fin_plausibility(v, vehicle_length(v), diags);
    fitting_plausibility(p, largest_diameter(v), diags);
}

/* ---- The prepared case -------------------------------------------------- */

/* An elliptical or free-form fin set as the trapezoid's inputs that code
 * reading a fin set by its chords and span needs: root and tip chord and
 * span from the outline, the tip leading edge's x as the sweep length. The
 * outline itself stays; the geometry is its integrals. */
static void derive_outlines(aero_vehicle *v)
{
    for (size_t i = 0; i < v->n_fin_sets; ++i) {
        aero_fin_set *f = &v->fin_sets[i];
        aeroi_planform pl;
        if (f->planform == AERO_PLANFORM_TRAPEZOIDAL || !aeroi_planform_of(f, 0.0, &pl))
            continue;
        f->root_chord = pl.root_chord;
        f->tip_chord = pl.tip_chord;
        f->span = pl.span;
        f->sweep_kind = AERO_SWEEP_LENGTH;
        f->sweep = pl.tip_le_x;
    }
}

static void default_sweeps(aero_prepared *p)
{
    aero_conditions *s = &p->c.conditions;
    if (s->n_mach == 0) {
        for (size_t i = 0; i < AERO_DEFAULT_MACH_POINTS; ++i)
            p->default_mach[i] = 0.1 * (double)(i + 1);
        s->mach = p->default_mach;
        s->n_mach = AERO_DEFAULT_MACH_POINTS;
    }
    if (s->n_alpha == 0) {
        for (size_t i = 0; i < AERO_DEFAULT_ALPHA_POINTS; ++i)
            p->default_alpha[i] = 2.0 * (double)i * AERO_PI / 180.0;
        s->alpha = p->default_alpha;
        s->n_alpha = AERO_DEFAULT_ALPHA_POINTS;
    }
}

static void drag_input(aero_prepared *p)
{
    const aero_fittings *f = &p->c.fittings;
    const aero_conditions *s = &p->c.conditions;
    aero_drag_input *d = &p->drag;
    memset(d, 0, sizeof *d);
    d->roughness = f->has_roughness ? f->roughness
                   : f->has_finish  ? aero_finish_roughness(f->finish)
                                    : aero_finish_roughness(AERO_FINISH_PAINT);
    d->power = s->power;
    d->has_nozzle = f->has_nozzle;
    d->nozzle_exit_diameter = f->nozzle_exit_diameter;
    d->has_launch_lug = f->has_launch_lug;
    d->lug_length = f->lug_length;
    d->lug_outer_diameter = f->lug_outer_diameter;
    d->lug_inner_diameter = f->lug_inner_diameter;
    d->rail_buttons = f->has_rail_buttons ? f->rail_buttons : 0;
    d->button_diameter = f->button_diameter;
    d->button_height = f->button_height;
    d->has_excrescence_allowance = s->has_excrescence_allowance;
    d->excrescence_allowance = s->excrescence_allowance;
    d->transition_reynolds = s->has_transition_reynolds ? s->transition_reynolds
                                                        : AERO_DEFAULT_TRANSITION_RE;
}

aero_status aero_case_validate(const aero_case *c, aero_diags *diags)
{
    if (!c)
        return AERO_E_ARG;
    return validate(c, diags) ? AERO_E_INVALID : AERO_OK;
}

aero_status aero_case_prepare(const aero_case *c, aero_prepared *out, aero_diags *diags)
{
    if (!c || !out)
        return AERO_E_ARG;
    if (validate(c, diags))
        return AERO_E_INVALID;
    /* The case is copied whole; only what is derived from it is cleared
     * (zeroing all of it first cost as much as the copy). */
    out->c = *c;
    memset(&out->geometry, 0, sizeof *out - offsetof(aero_prepared, geometry));
    derive_outlines(&out->c.vehicle);
    default_sweeps(out);
    drag_input(out);
    plausibility(out, diags);
    aero_status st = aeroi_geometry_compute(&out->c.vehicle, c->conditions.variant, &out->geometry);
    if (st == AERO_OK)
        st = aero_atmosphere(c->conditions.altitude, &out->air);
    return st;
}

void aeroi_prepared_copy(aero_prepared *dst, const aero_prepared *src)
{
    *dst = *src;
    aero_conditions *s = &dst->c.conditions;
    if (src->c.conditions.mach == src->default_mach)
        s->mach = dst->default_mach;
    if (src->c.conditions.alpha == src->default_alpha)
        s->alpha = dst->default_alpha;
}

aero_status aeroi_case_reprepare_geometry(aero_prepared *p)
{
    if (validate(&p->c, NULL))
        return AERO_E_INVALID;
    memset(&p->geometry, 0, sizeof p->geometry);
    return aeroi_geometry_compute(&p->c.vehicle, p->c.conditions.variant, &p->geometry);
}

aero_status aeroi_case_reprepare_fins(aero_prepared *p)
{
    if (validate(&p->c, NULL))
        return AERO_E_INVALID;
    derive_outlines(&p->c.vehicle);
    aeroi_geometry_fins(&p->c.vehicle, &p->geometry);
    return AERO_OK;
}
