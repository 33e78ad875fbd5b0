/* Flat-plate skin friction for the drag build-up. */
#include <math.h>

#include "components/components.h"

/* Blasius' laminar flat plate, mean over the length: 1.328 / sqrt(Re). */
double aeroi_cf_laminar(double re) { return 1.328 / sqrt(re); }

/* Schlichting's turbulent flat plate (the Prandtl-Schlichting formula):
 * 0.455 / (log10 Re)^2.58. */
double aeroi_cf_turbulent(double re) { return 0.455 / pow(log10(re), 2.58); }

/* Laminar up to re_tr, turbulent beyond: Prandtl's correction subtracts A/Re
 * with A = re_tr (Cf_turb(re_tr) - Cf_lam(re_tr)), so the two join
 * continuously (A = 1700 for the classic re_tr = 5e5). re_tr <= 0 means
 * turbulent from the leading edge. */
double aeroi_transition_offset(double re_tr)
{
    return re_tr > 0.0 ? re_tr * (aeroi_cf_turbulent(re_tr) - aeroi_cf_laminar(re_tr)) : 0.0;
}

double aeroi_cf_transitional_with(double re, double re_tr, double offset)
{
    if (re_tr <= 0.0)
        return aeroi_cf_turbulent(re);
    if (re <= re_tr)
        return aeroi_cf_laminar(re);
    return aeroi_cf_turbulent(re) - offset / re;
}

double aeroi_cf_transitional(double re, double re_tr)
{
    return aeroi_cf_transitional_with(re, re_tr, aeroi_transition_offset(re_tr));
}

/* Roughness-limited friction, fully rough regime: 0.032 (eps/L)^0.2
 * (Niskanen, OpenRocket technical documentation, eq. 3.83, after Hoerner). */
double aeroi_cf_rough(double relative_roughness)
{
    return relative_roughness > 0.0 ? 0.032 * pow(relative_roughness, 0.2) : 0.0;
}

/* Compressibility (Niskanen eq. 3.84-3.86): smooth subsonic Cf (1 - 0.1 M^2),
 * supersonic Cf / (1 + 0.15 M^2)^0.58, roughness-limited Cf / (1 + 0.18 M^2).
 * The smooth laws differ by 2.4 % at Mach 1: they are blended linearly over
 * Mach 0.9-1.1 so the friction has no jump. */
static double smooth_compressibility(double m)
{
    double sub = 1.0 - 0.1 * m * m, t = fmin(fmax((m - 0.9) / 0.2, 0.0), 1.0);
    if (t == 0.0)
        return sub;   /* the blend's sub + (sup - sub) 0, exactly */
    double sup = 1.0 / pow(1.0 + 0.15 * m * m, 0.58);
    return sub + (sup - sub) * t;
}

/* Below the critical Reynolds number 51 (eps/L)^-1.039 the roughness lies
 * inside the viscous sublayer and the surface is hydraulically smooth
 * (Niskanen eq. 3.82). */
aero_drag_roughness aeroi_roughness(double relative_roughness)
{
    aero_drag_roughness r = {0.0, 0.0, 0.0};
    if (relative_roughness > 0.0) {
        r.relative = relative_roughness;
        r.critical_re = 51.0 * pow(relative_roughness, -1.039);
        r.cf_rough = aeroi_cf_rough(relative_roughness);
    }
    return r;
}

double aeroi_cf(double cf_smooth, double re, const aero_drag_roughness *r, double mach)
{
    double smooth = cf_smooth * smooth_compressibility(mach);
    if (!(r->relative > 0.0) || re <= r->critical_re)
        return smooth;
    double rough = r->cf_rough / (1.0 + 0.18 * mach * mach);
    return fmax(smooth, rough);
}
