#include "quadrature.h"

#include <math.h>

enum { MAX_DEPTH = 48, MAX_EVALUATIONS = 1 << 18 };

typedef struct {
    aero_integrand f;
    const void *ctx;
    long budget;   /* evaluations left: bounds the cost whatever the integrand */
} integrand;

static double simpson(double a, double fa, double fm, double b, double fb)
{
    return (b - a) / 6.0 * (fa + 4.0 * fm + fb);
}

/* Richardson-corrected adaptive Simpson (Lyness' criterion |S2 - S| <= 15 tol). */
static double refine(integrand *g, double a, double fa, double m, double fm,
                     double b, double fb, double whole, double tol, int depth)
{
    double lm = 0.5 * (a + m), rm = 0.5 * (m + b);
    double flm = g->f(lm, g->ctx), frm = g->f(rm, g->ctx);
    g->budget -= 2;
    double left = simpson(a, fa, flm, m, fm);
    double right = simpson(m, fm, frm, b, fb);
    double delta = left + right - whole;
    if (depth <= 0 || g->budget <= 0 || fabs(delta) <= 15.0 * tol)
        return left + right + delta / 15.0;
    return refine(g, a, fa, lm, flm, m, fm, left, 0.5 * tol, depth - 1) +
           refine(g, m, fm, rm, frm, b, fb, right, 0.5 * tol, depth - 1);
}

double aero_integrate(aero_integrand f, const void *ctx, double a, double b, double tol)
{
    integrand g = {f, ctx, MAX_EVALUATIONS};
    /* Start from 8 panels so that a smooth-looking first estimate of an
     * oscillating or kinked integrand cannot stop the refinement early. */
    enum { PANELS = 8 };
    double h = (b - a) / PANELS, sum = 0.0;
    for (int i = 0; i < PANELS; ++i) {
        double pa = a + h * i, pb = (i == PANELS - 1) ? b : a + h * (i + 1);
        double pm = 0.5 * (pa + pb);
        double fa = f(pa, ctx), fm = f(pm, ctx), fb = f(pb, ctx);
        sum += refine(&g, pa, fa, pm, fm, pb, fb, simpson(pa, fa, fm, pb, fb),
                      tol / PANELS, MAX_DEPTH);
    }
    return sum;
}
