/* Nose profiles and their solid properties. */
#include <math.h>

#include "aero/constants.h"
#include "aero/geometry.h"
#include "aero/vehicle.h"
#include "model/haack_rule.h"
#include "model/model.h"
#include "numeric/quadrature.h"

static const char *const SHAPE_NAMES[AERO_NOSE_SHAPE_COUNT] = {
    [AERO_NOSE_CONICAL] = "conical",
    [AERO_NOSE_TANGENT_OGIVE] = "tangent_ogive",
    [AERO_NOSE_SECANT_OGIVE] = "secant_ogive",
    [AERO_NOSE_ELLIPTICAL] = "elliptical",
    [AERO_NOSE_PARABOLIC] = "parabolic",
    [AERO_NOSE_POWER_SERIES] = "power_series",
    [AERO_NOSE_HAACK] = "haack",
    [AERO_NOSE_VON_KARMAN] = "von_karman",
    [AERO_NOSE_LV_HAACK] = "lv_haack",
};

const char *aero_nose_shape_name(aero_nose_shape s)
{
    return (s >= 0 && s < AERO_NOSE_SHAPE_COUNT) ? SHAPE_NAMES[s] : "";
}

bool aero_nose_has_parameter(aero_nose_shape s)
{
    return s == AERO_NOSE_SECANT_OGIVE || s == AERO_NOSE_PARABOLIC || s == AERO_NOSE_POWER_SERIES ||
           s == AERO_NOSE_HAACK;
}

double aero_nose_effective_parameter(const aero_nose *nose)
{
    switch (nose->shape) {
    case AERO_NOSE_SECANT_OGIVE: return nose->has_shape_parameter ? nose->shape_parameter : 1.0;
    case AERO_NOSE_PARABOLIC: return nose->has_shape_parameter ? nose->shape_parameter : 1.0;
    case AERO_NOSE_POWER_SERIES: return nose->has_shape_parameter ? nose->shape_parameter : 0.5;
    case AERO_NOSE_HAACK: return nose->has_shape_parameter ? nose->shape_parameter : 0.0;
    case AERO_NOSE_LV_HAACK: return 1.0 / 3.0;
    default: return 0.0;
    }
}

/* A circular-arc (ogive) profile: the circle of radius rho through the tip
 * (0, 0) and the base (L, R), centred below the chord. rho = (L^2 + R^2)/(2R)
 * is the tangent ogive; the secant ogive scales it by shape_parameter. */
typedef aero_arc arc;

static arc ogive_arc(const aero_nose *nose)
{
    double L = nose->length, R = 0.5 * nose->diameter;
    double c2 = L * L + R * R, c = sqrt(c2);
    double rho = c2 / (2.0 * R);
    if (nose->shape == AERO_NOSE_SECANT_OGIVE)
        rho *= aero_nose_effective_parameter(nose);
    double h = sqrt(fmax(rho * rho - 0.25 * c2, 0.0));
    arc a = {0.5 * L + h * R / c, 0.5 * R - h * L / c, rho};
    return a;
}

static double arc_radius(const arc *a, double x)
{
    double u = x - a->xc;
    return a->yc + sqrt(fmax(a->rho * a->rho - u * u, 0.0));
}

/* Haack profile in th (s = sin th, c = cos th), x = L (1 - cos th) / 2. */
static double haack_radius_theta(double R, double th, double s, double c, double C)
{
    double v = th - s * c + C * s * s * s;   /* sin 2th / 2 = sin th cos th */
    return R / sqrt(AERO_PI) * sqrt(fmax(v, 0.0));
}

static double haack_radius(double R, double xi, double C)
{
    double th = acos(1.0 - 2.0 * xi);
    return haack_radius_theta(R, th, sin(th), cos(th), C);
}

bool aero_nose_arc(const aero_nose *nose, aero_arc *out)
{
    if (nose->shape != AERO_NOSE_TANGENT_OGIVE && nose->shape != AERO_NOSE_SECANT_OGIVE)
        return false;
    *out = ogive_arc(nose);
    return true;
}

double aero_nose_radius(const aero_nose *nose, double x)
{
    double L = nose->length, R = 0.5 * nose->diameter;
    double xi = fmin(fmax(x / L, 0.0), 1.0);
    double p = aero_nose_effective_parameter(nose);
    switch (nose->shape) {
    case AERO_NOSE_CONICAL: return R * xi;
    case AERO_NOSE_TANGENT_OGIVE:
    case AERO_NOSE_SECANT_OGIVE: {
        arc a = ogive_arc(nose);
        return fmax(arc_radius(&a, xi * L), 0.0);
    }
    case AERO_NOSE_ELLIPTICAL: return R * sqrt(fmax(1.0 - (1.0 - xi) * (1.0 - xi), 0.0));
    case AERO_NOSE_PARABOLIC: return R * (2.0 * xi - p * xi * xi) / (2.0 - p);
    case AERO_NOSE_POWER_SERIES: return R * pow(xi, p);
    case AERO_NOSE_HAACK:
    case AERO_NOSE_VON_KARMAN:
    case AERO_NOSE_LV_HAACK: return haack_radius(R, xi, p);
    default: return 0.0;
    }
}

/* d/dx of the profiles above: the arc's -u / sqrt(rho^2 - u^2); the
 * Haack's from dr/dth over dx/dth = L sin th / 2, with dv/dth = 2 sin^2 th
 * + 3 C sin^2 th cos th. */
double aeroi_nose_slope(const aero_nose *nose, double x)
{
    double L = nose->length, R = 0.5 * nose->diameter;
    double xi = fmin(fmax(x / L, 0.0), 1.0);
    double p = aero_nose_effective_parameter(nose);
    switch (nose->shape) {
    case AERO_NOSE_CONICAL: return R / L;
    case AERO_NOSE_TANGENT_OGIVE:
    case AERO_NOSE_SECANT_OGIVE: {
        arc a = ogive_arc(nose);
        double u = xi * L - a.xc;
        return -u / sqrt(fmax(a.rho * a.rho - u * u, 0.0));
    }
    case AERO_NOSE_ELLIPTICAL: {
        double q = 1.0 - xi, s = sqrt(fmax(1.0 - q * q, 0.0));
        return s > 0.0 ? R * q / (L * s) : (double)INFINITY;
    }
    case AERO_NOSE_PARABOLIC: return R * (2.0 - 2.0 * p * xi) / ((2.0 - p) * L);
    case AERO_NOSE_POWER_SERIES:
        return xi > 0.0 || p >= 1.0 ? R * p * pow(xi, p - 1.0) / L : (double)INFINITY;
    case AERO_NOSE_HAACK:
    case AERO_NOSE_VON_KARMAN:
    case AERO_NOSE_LV_HAACK: {
        double th = acos(1.0 - 2.0 * xi), s = sin(th), c = cos(th);
        double v = th - s * c + p * s * s * s;
        if (!(v > 0.0))
            return (double)INFINITY;
        return R / (sqrt(AERO_PI) * L) * s * (2.0 + 3.0 * p * c) / sqrt(v);
    }
    default: return 0.0;
    }
}

/* Integrands of the numerical path. */
static double r_of_x(double x, const void *ctx) { return aero_nose_radius(ctx, x); }
static double r2_of_x(double x, const void *ctx)
{
    double r = aero_nose_radius(ctx, x);
    return r * r;
}
static double rx_of_x(double x, const void *ctx) { return aero_nose_radius(ctx, x) * x; }

/* Haack integrands in u, th = u^2, x = L (1 - cos th) / 2: dx = L/2 sin th
 * 2u du. The profile grows like th^1.5 = u^3 from the tip, and its slope
 * dr/dx like th^-0.5: infinite at the tip in x, but in u every integrand is
 * smooth. out: r dx/du, r x dx/du, and the lateral area's
 * 2 pi r ds/du = 2 pi sqrt((r dx/dth)^2 + (r dr/dth)^2) 2u, where
 * r dr/dth = R^2 v'(th) / (2 pi), v' = sin^2 th (2 + 3 C cos th), has no
 * division by the vanishing radius. */
static void haack_du(const aero_nose *n, const aeroi_haack_node *at, double *out)
{
    double u = at->u, th = u * u, s = at->sin_th, c = at->cos_th;
    double R = 0.5 * n->diameter, C = aero_nose_effective_parameter(n);
    double r = haack_radius_theta(R, th, s, c, C);
    double r_du = r * n->length * s * u;
    double x = 0.5 * n->length * (1.0 - c);
    double r_drdth = R * R * s * s * (2.0 + 3.0 * C * c) / (2.0 * AERO_PI);
    out[0] = r_du;
    out[1] = r_du * x;
    /* sqrt, not hypot: both legs are products of lengths the validation
     * bounds, far from overflow, and hypot's scaling is a third of the cost */
    double a = 0.5 * r * n->length * s;
    out[2] = 2.0 * AERO_PI * sqrt(a * a + r_drdth * r_drdth) * 2.0 * u;
}

/* The three integrals of haack_du over u in [0, sqrt(pi)], by the tabulated
 * rule: aeroi_integrate_gauss_n's sums, without a sine or cosine. */
static void haack_moments(const aero_nose *n, double m[3])
{
    double lo[3], hi[3];
    m[0] = m[1] = m[2] = 0.0;
    for (int i = 0; i < AEROI_HAACK_PAIRS; ++i) {
        const aeroi_haack_pair *p = &AEROI_HAACK_RULE[i];
        haack_du(n, &p->node[0], lo);
        haack_du(n, &p->node[1], hi);
        for (int k = 0; k < 3; ++k)
            m[k] += p->w * (lo[k] + hi[k]);
    }
}

/* The power series' lateral area, r = R xi^n (0 < n < 1), in two parts
 * split where the slope dr/dx = (n R / L) xi^(n-1) is 1, each in a variable
 * in which its integrand is smooth. Ahead of the split (steep, a disc as
 * n -> 0) in rho = r / R: x = L rho^(1/n), 2 pi r ds = 2 pi R rho
 * hypot(R, dx/drho) drho, dx/drho = (L/n) rho^(1/n - 1) <= R there. Aft of
 * it in w = ln xi: dx = x dw and 2 pi r ds = 2 pi r hypot(x, n r) dw. The
 * split is kept at or above 1e-6 L, where the part ahead is below 1e-12 of
 * the whole in either variable. */
typedef struct {
    double L, R, n;
} series;

static void series_steep(double rho, const void *ctx, double *out)
{
    const series *p = ctx;
    double dx = p->L / p->n * pow(rho, 1.0 / p->n - 1.0);
    out[0] = 2.0 * AERO_PI * p->R * rho * hypot(p->R, dx);
}

static void series_shallow(double w, const void *ctx, double *out)
{
    const series *p = ctx;
    double xi = exp(w), r = p->R * pow(xi, p->n);
    out[0] = 2.0 * AERO_PI * r * hypot(p->L * xi, p->n * r);
}

/* Panels of 16-point Gauss-Legendre. The Haack integrands in u are analytic:
 * against 16 panels, over fineness 0.5 to 30 and C = 0, 1/3 and 0.6, the 3
 * panels of the tabulated rule (haack_rule.h) give every moment and the lateral area within 6e-16; 2 leave
 * 3e-13 on the stubbiest nose with C = 0.6; the 4 used before cost a third
 * more, in every preparation. The power series' are analytic in
 * their variables, but as n -> 0 the profile turns into a disc and a
 * cylinder joined by a corner of radius ~ n R: 8 panels hold it to 1e-11
 * at n = 0.01 and 2e-6 at n = 0.001, the validation's smallest (the 1000
 * frustums before: 1e-4 and 6e-4). */
enum { SERIES_PANELS = 8 };

static double series_lateral(double L, double R, double n)
{
    series p = {L, R, n};
    double split = fmin(fmax(pow(n * R / L, 1.0 / (1.0 - n)), 1e-6), 1.0);
    double steep, shallow;
    aeroi_integrate_gauss_n(series_steep, &p, 0.0, pow(split, n), SERIES_PANELS, 1, &steep);
    aeroi_integrate_gauss_n(series_shallow, &p, log(split), 0.0, SERIES_PANELS, 1, &shallow);
    return steep + shallow;
}

/* The parabolic series' lateral area in x: a polynomial profile with a
 * finite slope, so the integrand 2 pi r hypot(1, r') is analytic. */
static void parabolic_dx(double x, const void *ctx, double *out)
{
    const aero_nose *n = ctx;
    out[0] = 2.0 * AERO_PI * aero_nose_radius(n, x) * hypot(1.0, aeroi_nose_slope(n, x));
}

/* Half a spheroid of semi-axes R (radial) and L (axial): pi R^2 plus, for
 * L > R (prolate, e^2 = 1 - R^2/L^2), pi R L asin(e)/e; for L < R (oblate,
 * e^2 = 1 - L^2/R^2), pi L^2 atanh(e)/e; the hemisphere's 2 pi R^2 between. */
static double spheroid_lateral(double L, double R)
{
    double a = fmax(L, R), b = fmin(L, R), e = sqrt(1.0 - (b / a) * (b / a));
    double f = L > R ? asin(e) : atanh(e);
    return AERO_PI * R * R + AERO_PI * (L > R ? R * L : L * L) * (e > 0.0 ? f / e : 1.0);
}

/* An arc of radius rho about its centre (xc, yc), from x = 0 to L:
 * 2 pi rho (L + yc (asin(u1/rho) - asin(u0/rho))), u = (x - xc) / rho. */
static double arc_lateral(const arc *a, double L)
{
    double u0 = -a->xc / a->rho, u1 = (L - a->xc) / a->rho;
    return 2.0 * AERO_PI * a->rho * (L + a->yc * (asin(fmin(u1, 1.0)) - asin(fmax(u0, -1.0))));
}

static aero_status solid_from_moments(double volume, double int_r, double int_rx, double wetted,
                                      aero_solid *out)
{
    out->volume = volume;
    out->planform_area = 2.0 * int_r;
    out->planform_centroid = int_rx / int_r;
    out->wetted_area = wetted;
    return AERO_OK;
}

/* The lateral area of the profile as a chain of frusta: a polyline through
 * the profile converges (second order) for any shape, infinite tip slopes
 * included. */
static double polyline_lateral(const aero_nose *n)
{
    enum { SEGMENTS = 1 << 14 };
    double area = 0.0, x0 = 0.0, r0 = aero_nose_radius(n, 0.0);
    for (int i = 1; i <= SEGMENTS; ++i) {
        double x1 = n->length * i / SEGMENTS, r1 = aero_nose_radius(n, x1);
        area += AERO_PI * (r0 + r1) * hypot(x1 - x0, r1 - r0);
        x0 = x1;
        r0 = r1;
    }
    return area;
}

aero_status aero_nose_solid_numeric(const aero_nose *nose, aero_solid *out)
{
    if (!nose || !out || !(nose->length > 0.0) || !(nose->diameter > 0.0))
        return AERO_E_ARG;
    double L = nose->length, R = 0.5 * nose->diameter;
    double tol = 1e-13;
    double v = AERO_PI * aeroi_integrate(r2_of_x, nose, 0.0, L, tol * R * R * L);
    double ir = aeroi_integrate(r_of_x, nose, 0.0, L, tol * R * L);
    double irx = aeroi_integrate(rx_of_x, nose, 0.0, L, tol * R * L * L);
    return solid_from_moments(v, ir, irx, polyline_lateral(nose), out);
}

/* Antiderivatives for the arc in u = x - xc. */
static double f_sqrt(double u, double rho)   /* integral of sqrt(rho^2 - u^2) */
{
    double s = sqrt(fmax(rho * rho - u * u, 0.0));
    double q = fmin(fmax(u / rho, -1.0), 1.0);
    return 0.5 * (u * s + rho * rho * asin(q));
}
static double f_usqrt(double u, double rho)  /* integral of u sqrt(rho^2 - u^2) */
{
    double s2 = fmax(rho * rho - u * u, 0.0);
    return -s2 * sqrt(s2) / 3.0;
}

static aero_status ogive_solid(const aero_nose *nose, aero_solid *out)
{
    arc a = ogive_arc(nose);
    double L = nose->length, u0 = -a.xc, u1 = L - a.xc;
    double is = f_sqrt(u1, a.rho) - f_sqrt(u0, a.rho);
    double ir = a.yc * L + is;
    double ir2 = (a.yc * a.yc + a.rho * a.rho) * L - (u1 * u1 * u1 - u0 * u0 * u0) / 3.0 +
                 2.0 * a.yc * is;
    double irx = a.yc * 0.5 * L * L + a.xc * is + (f_usqrt(u1, a.rho) - f_usqrt(u0, a.rho));
    return solid_from_moments(AERO_PI * ir2, ir, irx, arc_lateral(&a, L), out);
}

aero_status aero_nose_solid(const aero_nose *nose, aero_solid *out)
{
    if (!nose || !out || !(nose->length > 0.0) || !(nose->diameter > 0.0))
        return AERO_E_ARG;
    double L = nose->length, R = 0.5 * nose->diameter;
    double p = aero_nose_effective_parameter(nose);
    switch (nose->shape) {
    case AERO_NOSE_CONICAL:
        return solid_from_moments(AERO_PI * R * R * L / 3.0, 0.5 * R * L, R * L * L / 3.0,
                                  AERO_PI * R * hypot(L, R), out);
    case AERO_NOSE_TANGENT_OGIVE:
    case AERO_NOSE_SECANT_OGIVE: return ogive_solid(nose, out);
    case AERO_NOSE_ELLIPTICAL:
        /* Half prolate spheroid: V = 2/3 pi R^2 L; the quarter-ellipse area
         * pi R L / 4 has its moment R L^2 (pi/4 - 1/3) about the tip. */
        return solid_from_moments(2.0 / 3.0 * AERO_PI * R * R * L, 0.25 * AERO_PI * R * L,
                                  R * L * L * (0.25 * AERO_PI - 1.0 / 3.0), spheroid_lateral(L, R),
                                  out);
    case AERO_NOSE_PARABOLIC: {
        /* r = R (2 xi - K xi^2) / (2 - K): polynomial moments. */
        double k = 2.0 - p;
        double ir = R * L * (1.0 - p / 3.0) / k;
        double irx = R * L * L * (2.0 / 3.0 - p / 4.0) / k;
        double ir2 = R * R * L * (4.0 / 3.0 - p + p * p / 5.0) / (k * k);
        double wetted;
        aeroi_integrate_gauss_n(parabolic_dx, nose, 0.0, L, 1, 1, &wetted);
        return solid_from_moments(AERO_PI * ir2, ir, irx, wetted, out);
    }
    case AERO_NOSE_POWER_SERIES:
        /* r = R xi^n. */
        return solid_from_moments(
            AERO_PI * R * R * L / (2.0 * p + 1.0), R * L / (p + 1.0), R * L * L / (p + 2.0),
            p < 1.0 ? series_lateral(L, R, p) : AERO_PI * R * hypot(L, R), out);
    case AERO_NOSE_HAACK:
    case AERO_NOSE_VON_KARMAN:
    case AERO_NOSE_LV_HAACK: {
        /* Volume in closed form: with x = L (1 - cos th)/2 the integral of
         * th - sin 2th / 2 + C sin^3 th against sin th over [0, pi] is
         * pi + 3 pi C / 8, so V = pi R^2 L (1 + 3C/8) / 2. The planform has no
         * closed form, nor has the lateral area: integrate in u = sqrt(th),
         * where the profile is smooth (haack_du). */
        double m[3];
        haack_moments(nose, m);
        return solid_from_moments(0.5 * AERO_PI * R * R * L * (1.0 + 3.0 * p / 8.0), m[0], m[1],
                                  m[2], out);
    }
    default: return AERO_E_ARG;
    }
}
