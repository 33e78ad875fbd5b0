/* The drag build-up (paper section 6) and its generic curves. Where the paper
 * gives no formula, each term cites the published method it uses. */
#include <math.h>
#include <string.h>

#include "aero/drag.h"
#include "aero/validate.h"
#include "tables.h"

#define PI 3.14159265358979323846
#define DEFAULT_TRANSITION_RE 1e6   /* the paper's drag assumptions: Re_x of about 10^6 */
#define NOSE_SEGMENTS 1000

/* Lateral area of the nose: closed form for the cone and the ogives (an arc
 * of radius rho about its centre: 2 pi rho (L + yc (asin(u1/rho) - asin(u0/rho)))),
 * otherwise a chain of frustums along the profile, second order in the
 * segment length. */
static double nose_wetted(const aero_nose *n)
{
    double L = n->length, R = 0.5 * n->diameter;
    if (n->shape == AERO_NOSE_CONICAL)
        return PI * R * hypot(L, R);
    aero_arc a;
    if (aero_nose_arc(n, &a)) {
        double u0 = -a.xc / a.rho, u1 = (L - a.xc) / a.rho;
        return 2.0 * PI * a.rho * (L + a.yc * (asin(fmin(u1, 1.0)) - asin(fmax(u0, -1.0))));
    }
    double area = 0.0, x0 = 0.0, r0 = aero_nose_radius(n, 0.0);
    for (int i = 1; i <= NOSE_SEGMENTS; ++i) {
        double x1 = n->length * i / NOSE_SEGMENTS, r1 = aero_nose_radius(n, x1);
        area += PI * (r0 + r1) * hypot(x1 - x0, r1 - r0);
        x0 = x1;
        r0 = r1;
    }
    return area;
}

static double frustum_lateral(double len, double r1, double r2)
{
    return PI * (r1 + r2) * hypot(len, r1 - r2);
}

aero_status aero_drag_prepare(const aero_vehicle *v, const aero_geometry *g,
                              const aero_drag_input *in, aero_drag_setup *s, aero_notes *notes)
{
    if (!v || !g || !in || !s)
        return AERO_E_ARG;
    size_t n_issues;
    if (aero_validate(v, NULL, 0, &n_issues) != AERO_OK)
        return AERO_E_INVALID;
    memset(s, 0, sizeof *s);
    s->in = *in;
    if (!(s->in.transition_reynolds > 0.0))
        s->in.transition_reynolds = DEFAULT_TRANSITION_RE;
    s->length = g->length;
    s->area = g->reference_area;
    s->fineness = g->length / g->reference_diameter;
    s->nose_wetted = nose_wetted(&v->nose);
    s->body_wetted = s->nose_wetted;
    for (size_t i = 0; i < v->n_body; ++i)
        s->body_wetted += frustum_lateral(v->body[i].length, 0.5 * v->body[i].fore_diameter,
                                          0.5 * v->body[i].aft_diameter);
    /* Base: the aft end. Over a boat-tail steeper than 10 degrees the flow
     * separates (the paper) and the boat-tail no longer relieves the base:
     * its area grows back to the fore diameter's by 15 degrees. */
    const aero_body *last = &v->body[v->n_body - 1];
    double d_base = last->aft_diameter;
    if (g->has_boattail) {
        double deg = g->boattail_half_angle * 180.0 / PI;
        double t = fmin(fmax((deg - 10.0) / 5.0, 0.0), 1.0);
        d_base += (last->fore_diameter - last->aft_diameter) * t;
    }
    s->base_area = 0.25 * PI * d_base * d_base;
    s->nozzle_area = in->has_nozzle ? 0.25 * PI * in->nozzle_exit_diameter * in->nozzle_exit_diameter : 0.0;
    s->nose_half_angle = atan(0.5 * v->nose.diameter / v->nose.length);
    s->nose_area = 0.25 * PI * v->nose.diameter * v->nose.diameter;
    s->n_fin_sets = v->n_fin_sets;
    for (size_t i = 0; i < v->n_fin_sets; ++i) {
        const aero_fin_set *f = &v->fin_sets[i];
        const aero_fin_geometry *fg = &g->fin_sets[i];
        struct aero_drag_fin *d = &s->fins[i];
        double t = f->has_thickness ? f->thickness : 0.0;
        d->planform = f->count * fg->planform_area;
        d->wetted = 2.0 * d->planform;                     /* both faces (the paper) */
        d->mac = fg->mac_length;
        d->t_c = t / fg->mac_length;
        d->le_area = f->count * f->span * t;
        d->te_area = f->cross_section == AERO_FIN_AIRFOIL ? 0.0 : d->le_area;
        d->cos2_le = cos(fg->le_sweep) * cos(fg->le_sweep);
        d->section = f->cross_section;
        if (!f->has_thickness)
            aero_notes_put(notes, AERO_NOTE_FIN_THICKNESS_MISSING, AERO_INFO, AERO_PART_FIN_SET, i,
                           AERO_FIELD_THICKNESS, NULL, NULL, 0.0, 0.0, 0.0);
    }
    if (v->nose.shape != AERO_NOSE_CONICAL)
        aero_notes_put(notes, AERO_NOTE_NOSE_WAVE_DRAG_CONE, AERO_INFO, AERO_PART_NOSE, 0,
                       AERO_FIELD_NONE, "Niskanen eq. 3.80", NULL,
                       s->nose_half_angle * 180.0 / PI, 0.0, 0.0);
    aero_notes_put(notes, AERO_NOTE_DRAG_FLIGHT_AVERAGE, AERO_INFO, AERO_PART_VEHICLE, 0,
                   AERO_FIELD_NONE, "paper section 6", NULL, 0.0, 0.0, 0.0);
    return AERO_OK;
}

/* Base pressure drag on the base area, power off: the blunt base's
 * near-constant 0.14 subsonic (the paper, ESDU 76033), 0.25/M supersonic
 * (Niskanen eq. 3.94), joined by a smoothstep over Mach 0.6-1.0. */
static double base_cd(double m)
{
    if (m <= 0.6)
        return 0.14;
    if (m >= 1.0)
        return 0.25 / m;
    double t = (m - 0.6) / 0.4;
    return 0.14 + (0.25 - 0.14) * t * t * (3.0 - 2.0 * t);
}

/* Stagnation-pressure drag of a blunt face, 0.85 q_stag / q (Niskanen
 * eq. 3.86-3.88, after Hoerner, "Fluid-dynamic drag" ch. 15). */
static double blunt_cd(double m)
{
    double q = m <= 1.0 ? 1.0 + m * m / 4.0 + m * m * m * m / 40.0
                        : 1.84 - 0.76 / (m * m) + 0.166 / pow(m, 4.0) + 0.035 / pow(m, 6.0);
    return 0.85 * q;
}

/* A rounded leading edge (Niskanen eq. 3.89, after Hoerner), continuous at
 * Mach 0.9 and 1. */
static double rounded_le_cd(double m)
{
    if (m < 0.9)
        return pow(1.0 - m * m, -0.417) - 1.0;
    if (m < 1.0)
        return 1.0 - 1.785 * (m - 0.9);
    return 1.214 - 0.502 / (m * m) + 0.1095 / pow(m, 4.0);
}

/* Supersonic wave drag laws f(M) hold from Mach 1.3; below, a cubic from
 * zero (value and slope) at Mach 0.8 to f's value and slope at 1.3, so the
 * transonic rise has no jump. */
typedef double (*wave_law)(double m, double param);

static double bridged(wave_law f, double param, double m)
{
    const double m0 = 0.8, m1 = 1.3, h = 1e-5;
    if (m <= m0)
        return 0.0;
    if (m >= m1)
        return f(m, param);
    double y1 = f(m1, param), d1 = (f(m1 + h, param) - y1) / h;
    double w = m1 - m0, t = (m - m0) / w;
    return (-2 * t * t * t + 3 * t * t) * y1 + (t * t * t - t * t) * w * d1;
}

/* Nose wave drag of the equivalent cone (half-angle atan(R/L_N)):
 * 2.1 sin^2 e + 0.5 sin e / beta (Niskanen eq. 3.80, after Hoerner). */
static double cone_wave(double m, double e)
{
    double s = sin(e);
    return 2.1 * s * s + 0.5 * s / sqrt(m * m - 1.0);
}

/* A sharp thin biconvex section by linear theory: (16/3) (t/c)^2 / beta on
 * the planform (Ackeret; Hoerner ch. 17). */
static double biconvex_wave(double m, double t_c)
{
    return 16.0 / 3.0 * t_c * t_c / sqrt(m * m - 1.0);
}

/* The paper's excrescence allowances, 10 % subsonic, 20 % transonic, 15 %
 * supersonic, each changed over +-0.05 Mach around 0.8 and 1.2 (linear) so
 * the total has no jump. */
static double excrescence_fraction(double m)
{
    if (m <= 0.75) return 0.10;
    if (m < 0.85) return 0.10 + 0.10 * (m - 0.75) / 0.10;
    if (m <= 1.15) return 0.20;
    if (m < 1.25) return 0.20 - 0.05 * (m - 1.15) / 0.10;
    return 0.15;
}

aero_status aero_drag_at_mach(const aero_drag_setup *s, const aero_air *air, double mach,
                              aero_drag_point *out)
{
    if (!s || !air || !out || !(mach >= 0.0 && mach <= 10.0))
        return AERO_E_ARG;
    /* Mach 0 has no flow: friction is taken at Mach 0.01. */
    double m = fmax(mach, 0.01);
    double re_m = air->density * air->speed_of_sound * m / air->dynamic_viscosity;
    double L = s->length, S = s->area, eps = s->in.roughness;
    out->mach = mach;
    out->reynolds = re_m * L;

    /* Laminar flow near the nose only subsonic: shocks trip the boundary
     * layer at the nose from about Mach 0.8 (the paper); faded over 0.7-0.8. */
    double lam = fmin(fmax((0.8 - m) / 0.1, 0.0), 1.0);
    double re_tr = s->in.transition_reynolds;
    double cf_body = lam * aero_cf(out->reynolds, re_tr, eps / L, m) +
                     (1.0 - lam) * aero_cf(out->reynolds, 0.0, eps / L, m);
    double x_tr = re_tr / re_m;
    out->x_transition = lam > 0.0 ? fmin(x_tr, L) : (double)NAN;

    /* Skin friction: the body on its length with the nose's 3-D factor 1.05
     * (the paper), both faces of every fin on its mean aerodynamic chord,
     * turbulent from the fin's leading edge (the paper: the fins trip it). */
    double friction = cf_body * (s->body_wetted + 0.05 * s->nose_wetted) / S;
    /* the fuselage form factor 60/f^3 + f/400 (Raymer, "Aircraft design: a
     * conceptual approach", eq. 12.31, from Hoerner's data) */
    double form = cf_body * s->body_wetted / S *
                  (60.0 / pow(s->fineness, 3.0) + 0.0025 * s->fineness);
    /* the cone's coefficient is on the nose's base area */
    double base = 0.0, wave = bridged(cone_wave, s->nose_half_angle, m) * s->nose_area / S;
    for (size_t i = 0; i < s->n_fin_sets; ++i) {
        const struct aero_drag_fin *f = &s->fins[i];
        double cf = aero_cf(re_m * f->mac, 0.0, eps / f->mac, m);
        friction += cf * f->wetted / S;
        /* thickness form factor 2 t/c + 60 (t/c)^4 (Hoerner ch. 6, eq. 6) */
        form += cf * f->wetted / S * (2.0 * f->t_c + 60.0 * pow(f->t_c, 4.0));
        if (f->section == AERO_FIN_SQUARE)
            form += blunt_cd(m) * f->cos2_le * f->le_area / S;
        else if (f->section == AERO_FIN_ROUNDED)
            form += rounded_le_cd(m) * f->cos2_le * f->le_area / S;
        else
            wave += bridged(biconvex_wave, f->t_c, m) * f->planform / S;
        base += base_cd(m) * f->te_area / S;   /* blunt trailing edges */
    }
    aero_clamp c;   /* past Mach 8 the curves are held: the build-up is what matters there */
    aero_interp1(&AERO_T_DRAG_GENERIC_OFF, mach, &out->generic_off, &c);
    aero_interp1(&AERO_T_DRAG_GENERIC_ON, mach, &out->generic_on, &c);
    /* Base, power off on the base area; power on the jet fills the nozzle
     * exit and, as the paper advises, the generic curves' power-on saving is
     * taken off the rest. */
    double body_base = base_cd(m) * s->base_area / S;
    if (s->in.power == AERO_POWER_ON)
        body_base = fmax(base_cd(m) * (s->base_area - s->nozzle_area) / S -
                             (out->generic_off - out->generic_on), 0.0);
    base += body_base;

    /* Excrescences: the paper's allowance on the rest, plus a launch lug
     * (its blunt annulus and its friction) and rail buttons (cylinders in
     * crossflow, CD 1.2, Hoerner ch. 3). */
    out->excrescence_fraction = excrescence_fraction(m);
    double exc = out->excrescence_fraction * (friction + form + base + wave);
    if (s->in.has_launch_lug) {
        double o = s->in.lug_outer_diameter, in = s->in.lug_inner_diameter;
        exc += blunt_cd(m) * 0.25 * PI * (o * o - in * in) / S +
               cf_body * PI * (o + in) * s->in.lug_length / S;
    }
    exc += s->in.rail_buttons * 1.2 * s->in.button_diameter * s->in.button_height / S;

    out->skin_friction = friction;
    out->form = form;
    out->base = base;
    out->wave = wave;
    out->excrescence = exc;
    out->total = friction + form + base + wave + exc;
    return isfinite(out->total) ? AERO_OK : AERO_E_DEGENERATE;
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
