/* Derived geometry: lengths, areas, fin planform parameters, solids. */
#include <math.h>
#include <string.h>

#include "aero/constants.h"
#include "aero/geometry.h"
#include "model/model.h"
#include "numeric/quadrature.h"
#include "model/planform.h"

/* A conical frustum (or cylinder) of length L with end radii r1 (fore), r2. */
static aero_solid frustum(double L, double r1, double r2)
{
    aero_solid s;
    s.volume = AERO_PI * L / 3.0 * (r1 * r1 + r1 * r2 + r2 * r2);
    s.planform_area = L * (r1 + r2);
    /* Trapezoid with parallel sides 2 r1 at 0 and 2 r2 at L. */
    s.planform_centroid = L * (r1 + 2.0 * r2) / (3.0 * (r1 + r2));
    s.wetted_area = AERO_PI * (r1 + r2) * hypot(L, r1 - r2);
    return s;
}

/* A shaped transition's integrands at x: r, r^2 and r x. */
static void shaped_dx(double x, const void *ctx, double *out)
{
    double r = aero_body_component_radius(ctx, x);
    out[0] = r;
    out[1] = r * r;
    out[2] = r * x;
}

/* Its lateral area's integrand 2 pi r ds/dt in t, x = L (1 - cos pi t) / 2.
 * A profile followed from its tip (a Haack, power or elliptical shape from
 * the smaller radius, unclipped) leaves that end at a right angle, like
 * u^(p-1) in the distance u from it; x ~ t^2 at both ends makes that
 * t^(2p-1): bounded, and smooth for the ellipse. */
static void shaped_lateral_dt(double t, const void *ctx, double *out)
{
    const aero_body *b = ctx;
    double dx = 0.5 * AERO_PI * b->length * sin(AERO_PI * t);
    double r, slope;
    aeroi_body_component_profile(b, 0.5 * b->length * (1.0 - cos(AERO_PI * t)), &r, &slope);
    out[0] = 2.0 * AERO_PI * r * hypot(dx, slope * dx);
}

/* A shaped transition's solid by quadrature of its profile; its lateral
 * area within 1e-7 of a 2^20-frustum chain for every shape, clipped or
 * not (tests/unit/test_geometry.c; the 64 frustums before: up to 6e-4). */
static aero_solid shaped_solid(const aero_body *b)
{
    enum { PANELS = 64 };
    double m[3], wetted;
    aeroi_integrate_gauss_n(shaped_dx, b, 0.0, b->length, PANELS, 3, m);
    aeroi_integrate_gauss_n(shaped_lateral_dt, b, 0.0, 1.0, PANELS, 1, &wetted);
    aero_solid s = {.volume = AERO_PI * m[1],
                    .planform_area = 2.0 * m[0],
                    .planform_centroid = m[2] / m[0],
                    .wetted_area = wetted};
    return s;
}

/* Axial distance root LE to tip LE, from a length or a leading-edge angle. */
static double sweep_length(const aero_fin_set *f)
{
    return f->sweep_kind == AERO_SWEEP_ANGLE ? f->span * tan(f->sweep) : f->sweep;
}

/* A trapezoid's planform by the closed forms of docs/method-notes.md 2.1-2.3:
 * what the outline's integrals give to rounding (tests/unit/test_geometry.c),
 * kept so that a trapezoid's numbers stay bit for bit, where a rounding can
 * decide a rule (a delta fin's aspect ratio 4 s / C_R = 4.0 against
 * AERO_STAB_FIN_AR_HI). */
static void trapezoid(const aero_fin_set *f, double xr, aero_fin_geometry *g)
{
    double cr = f->root_chord, ct = f->tip_chord, s = f->span;
    double lam = ct / cr;
    /* Axial offset of the tip mid-chord from the root mid-chord. */
    double mid_offset = xr + 0.5 * ct - 0.5 * cr;
    g->planform_area = 0.5 * (cr + ct) * s;
    g->mid_chord_length = sqrt(s * s + mid_offset * mid_offset);
    g->mid_chord_sweep = atan2(mid_offset, s);
    g->taper_ratio = lam;
    /* Mean aerodynamic chord of a trapezoid and its spanwise station. */
    g->mac_length = 2.0 / 3.0 * cr * (1.0 + lam + lam * lam) / (1.0 + lam);
    g->mac_y = s / 3.0 * (1.0 + 2.0 * lam) / (1.0 + lam);
    g->mac_x = f->position + xr * g->mac_y / s;
}

/* Any outline from its integrals (model/planform.h). The mean aerodynamic
 * chord: its length (1/A) int c^2 dy, its station (1/A) int y c dy, its
 * leading edge (1/A) int x_LE c dy (Niskanen, OpenRocket technical
 * documentation, sec. 3.2.2). The mid-chord sweep: the span average of the
 * local one, OpenRocket's mid-chord angle of a free-form fin, which is the
 * trapezoid's and the ellipse's own; L_F = s / cos Gamma_c, the length of
 * the straight mid-chord line of that sweep. */
static void outline(const aero_fin_set *f, const aeroi_planform *pl, aero_fin_geometry *g)
{
    double a = pl->area;
    g->planform_area = a;
    g->mid_chord_sweep = pl->mid_chord_sweep;
    g->mid_chord_length = pl->span / cos(pl->mid_chord_sweep);
    g->taper_ratio = pl->tip_chord / pl->root_chord;
    g->mac_length = pl->chord2 / a;
    g->mac_y = pl->y_moment / a;
    g->mac_x = f->position + pl->le_chord / a;
}

/* The fin set's planform parameters. A trapezoid's chords, span and sweep
 * are its inputs; an ellipse's and a free-form outline's come from the
 * outline (the tip leading edge's x is the sweep length). */
static void fin_geometry(const aero_vehicle *v, const aero_fin_set *f, aero_fin_geometry *g)
{
    double xr = sweep_length(f);
    aeroi_planform pl;
    (void)aeroi_planform_of(f, xr, &pl); /* validated: it has an area */
    double cr = f->root_chord, s = f->span;
    if (f->planform == AERO_PLANFORM_TRAPEZOIDAL) {
        trapezoid(f, xr, g);
    } else {
        cr = pl.root_chord;
        s = pl.span;
        xr = pl.tip_le_x;
        outline(f, &pl, g);
    }
    g->sweep_length = xr;
    g->le_sweep = atan2(xr, s);
    g->aspect_ratio = 2.0 * s * s / g->planform_area;
    g->centroid_x = f->position + pl.x_moment / pl.area;
    g->x_root_le = f->position;
    g->x_root_te = f->position + cr;
    g->body_radius = aero_body_radius_at(v, f->position + 0.5 * cr);
}

/* The nose of the shape whose profile a transition follows: length and
 * base radius as given. */
static aero_nose shape_nose(const aero_body *b, double length, double radius)
{
    aero_nose n = {b->shape, b->has_shape_parameter, b->shape_parameter, length, 2.0 * radius};
    return n;
}

/* Clipped: how much longer than the transition the nose of the larger
 * radius R is, so that its radius at that length is the smaller radius r
 * (OpenRocket's clip length, by bisection as there: a bounded loop). */
static double clip_length(const aero_body *b, double L, double R, double r)
{
    double lo = 0.0, hi = 1000.0 * L;
    for (int i = 0; i < 200 && hi - lo > 1e-12 * L; ++i) {
        double c = 0.5 * (lo + hi);
        aero_nose n = shape_nose(b, c + L, R);
        if (aero_nose_radius(&n, c) > r)
            hi = c;
        else
            lo = c;
    }
    return 0.5 * (lo + hi);
}

void aeroi_body_component_profile(const aero_body *b, double x, double *r, double *slope)
{
    double L = b->length, r1 = 0.5 * b->fore_diameter, r2 = 0.5 * b->aft_diameter;
    double t = fmin(fmax(x, 0.0), L);
    if (b->type == AERO_BODY_TUBE || b->shape == AERO_NOSE_CONICAL || r1 == r2) {
        *slope = (r2 - r1) / L;
        *r = r1 + *slope * t;
        return;
    }
    /* from the smaller end: u along the shape, towards the larger radius */
    double small = fmin(r1, r2), big = fmax(r1, r2), u = r2 > r1 ? t : L - t;
    double sign = r2 > r1 ? 1.0 : -1.0;
    if (!b->clipped) {
        aero_nose n = shape_nose(b, L, big - small);
        *r = small + aero_nose_radius(&n, u);
        *slope = sign * aeroi_nose_slope(&n, u);
        return;
    }
    double c = clip_length(b, L, big, small);
    aero_nose n = shape_nose(b, c + L, big);
    *r = aero_nose_radius(&n, c + u);
    *slope = sign * aeroi_nose_slope(&n, c + u);
}

double aero_body_component_radius(const aero_body *b, double x)
{
    double r, slope;
    aeroi_body_component_profile(b, x, &r, &slope);
    return r;
}

double aero_body_radius_at(const aero_vehicle *v, double x)
{
    if (!v || !(x >= 0.0))
        return 0.0;
    if (x <= v->nose.length)
        return aero_nose_radius(&v->nose, x);
    double start = v->nose.length;
    for (size_t i = 0; i < v->n_body && i < AERO_MAX_BODY; ++i) {
        const aero_body *b = &v->body[i];
        double end = start + b->length;
        if (x <= end)
            return aero_body_component_radius(b, x - start);
        start = end;
    }
    return 0.0;
}

/* The largest radius of the nose profile: the base, or the bulge of a
 * secant ogive whose radius is below the tangent one. */
static double nose_max_diameter(const aero_nose *n)
{
    double d = n->diameter;
    if (n->shape == AERO_NOSE_SECANT_OGIVE) {
        enum { SAMPLES = 256 };
        for (int i = 1; i < SAMPLES; ++i)
            d = fmax(d, 2.0 * aero_nose_radius(n, n->length * i / SAMPLES));
    }
    return d;
}

static bool converges(const aero_body *b)
{
    return b->type == AERO_BODY_TRANSITION && b->aft_diameter < b->fore_diameter;
}

/* Aft components shorter than this many calibres together (a lip or a
 * flare at the base) do not stop a converging cone ahead of them being the
 * boat-tail: ESDU 87033's boat-tails are 0.5 to 1.9 calibres long (paper
 * section 8), so a piece under half a calibre is no afterbody of its own. */
#define BOATTAIL_LIP_CALIBERS 0.5

/* The boat-tail: the paper's reading, the last body component when it
 * converges; corrected, a converging cone followed at most by a lip or a
 * flare. */
static bool find_boattail(const aero_vehicle *v, double d, aero_variant variant, size_t *at)
{
    size_t last = v->n_body - 1;
    *at = last;
    if (converges(&v->body[last]) || variant == AERO_VARIANT_PAPER)
        return converges(&v->body[last]);
    double aft = v->body[last].length;
    for (size_t i = last; i-- > 0 && aft < BOATTAIL_LIP_CALIBERS * d;) {
        if (converges(&v->body[i])) {
            *at = i;
            return true;
        }
        aft += v->body[i].length;
    }
    return false;
}

aero_status aeroi_geometry_compute(const aero_vehicle *v, aero_variant variant, aero_geometry *out)
{
    if (!v || !out)
        return AERO_E_ARG;

    aero_status st = aero_nose_solid(&v->nose, &out->nose);
    if (st != AERO_OK)
        return st;
    double x = v->nose.length, dmax = nose_max_diameter(&v->nose);
    for (size_t i = 0; i < v->n_body; ++i) {
        const aero_body *b = &v->body[i];
        aero_body_geometry *bg = &out->body[i];
        bg->x_fore = x;
        x += b->length;
        bg->x_aft = x;
        bg->solid = b->type == AERO_BODY_TRANSITION && b->shape != AERO_NOSE_CONICAL
                        ? shaped_solid(b)
                        : frustum(b->length, 0.5 * b->fore_diameter, 0.5 * b->aft_diameter);
        bg->half_angle = atan((b->fore_diameter - b->aft_diameter) / (2.0 * b->length));
        dmax = fmax(dmax, fmax(b->fore_diameter, b->aft_diameter));
    }
    out->length = x;
    out->max_diameter = dmax;
    out->reference_diameter = v->has_reference_diameter ? v->reference_diameter : dmax;
    out->reference_area = 0.25 * AERO_PI * out->reference_diameter * out->reference_diameter;
    out->length_calibers = out->length / out->reference_diameter;
    out->nose_fineness = v->nose.length / v->nose.diameter;

    out->has_boattail = find_boattail(v, out->reference_diameter, variant, &out->boattail_index);
    out->boattail_half_angle = out->has_boattail ? out->body[out->boattail_index].half_angle : 0.0;

    aeroi_geometry_fins(v, out);
    return AERO_OK;
}

void aeroi_geometry_fins(const aero_vehicle *v, aero_geometry *g)
{
    for (size_t i = 0; i < v->n_fin_sets; ++i) {
        memset(&g->fin_sets[i], 0, sizeof g->fin_sets[i]);
        fin_geometry(v, &v->fin_sets[i], &g->fin_sets[i]);
    }
}
