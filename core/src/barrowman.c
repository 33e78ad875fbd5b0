/* The Barrowman method: paper section 3 "The Barrowman analysis" and 4.5. */
#include <math.h>

#include "aero/barrowman.h"
#include "aero/validate.h"

double aero_fin_fin_factor(int n)
{
    /* Fin-fin interference for more than four fins: the empirical factors on
     * (n/2) x the one-fin slope tabulated by S. Niskanen, "OpenRocket
     * technical documentation" (2013), sec. 3.2.2, table 3.3. Up to four fins
     * the fins do not shield each other. */
    switch (n) {
    case 5: return 0.948;
    case 6: return 0.913;
    case 7: return 0.854;
    case 8: return 0.81;
    default: return 1.0;
    }
}

aero_margin aero_margin_of(double cp, double cg, double ref_diameter, double length)
{
    aero_margin m = {true, (cp - cg) / ref_diameter, (cp - cg) / length * 100.0};
    return m;
}

static aero_component_result component(aero_component_kind kind, size_t index,
                                       size_t body_index, double cn_alpha, double cp)
{
    aero_component_result c = {kind, index, body_index, cn_alpha, cp, 1.0, 1.0};
    return c;
}

/* Nose: CN_alpha = 2 (equ. 3.7), scaled by base area over reference area when
 * the reference diameter is not the nose's. CP: 0.466 L_N for the tangent ogive
 * (equ. 3.12); for every other shape Barrowman's volume formula
 * X = L_N - V / A_base, which is 2/3 L_N for the cone. */
aero_component_result aero_barrowman_nose(const aero_nose *n, const aero_geometry *g)
{
    double dr = n->diameter / g->reference_diameter;
    double a_base = 0.25 * 3.14159265358979323846 * n->diameter * n->diameter;
    double cp = n->shape == AERO_NOSE_TANGENT_OGIVE ? 0.466 * n->length
                                                    : n->length - g->nose.volume / a_base;
    return component(AERO_COMP_NOSE, 0, 0, 2.0 * dr * dr, cp);
}

/* Conical transition of fore diameter d1 and aft diameter d2:
 * CN_alpha = 2 ((d2/d)^2 - (d1/d)^2), equ. 3.10 generalised from the boat-tail
 * (d1 = d) to any pair, so a flare (d2 > d1) lifts and a boat-tail pulls.
 * CP = X_P + L/3 (1 + (1 - d1/d2) / (1 - (d1/d2)^2)) (equ. 3.14); the fraction
 * equals 1 / (1 + d1/d2), which has no 0/0 at equal diameters. */
aero_component_result aero_barrowman_transition(const aero_vehicle *v, const aero_geometry *g,
                                                size_t body_index, aero_component_kind kind,
                                                size_t index)
{
    const aero_body *b = &v->body[body_index];
    const aero_body_geometry *bg = &g->body[body_index];
    double d = g->reference_diameter;
    double q1 = b->fore_diameter / d, q2 = b->aft_diameter / d;
    double cn = 2.0 * (q2 * q2 - q1 * q1);
    double cp = bg->x_fore + b->length / 3.0 * (1.0 + 1.0 / (1.0 + b->fore_diameter / b->aft_diameter));
    return component(kind, index, body_index, cn, cp);
}

/* Fins: CN_alpha = 4 n (s/d)^2 / (1 + sqrt(1 + (2 L_F / (C_R + C_T))^2)) (equ. 3.8,
 * denominator as DESIGN.md reads it), times the body interference
 * 1 + r/(s + r) (equ. 3.9). The n in 4n is what makes three fins 3/4 of four
 * (the paper's "Three fins": Barrowman's corrected factor 3/4); for 1 and 2
 * fins it is the average over roll angle. CP: equ. 3.13. */
aero_component_result aero_barrowman_fin_set(const aero_vehicle *v, const aero_geometry *g,
                                             size_t index)
{
    const aero_fin_set *f = &v->fin_sets[index];
    const aero_fin_geometry *fg = &g->fin_sets[index];
    double s = f->span, cr = f->root_chord, ct = f->tip_chord, xr = fg->sweep_length;
    double sd = s / g->reference_diameter;
    double q = 2.0 * fg->mid_chord_length / (cr + ct);
    double cn_fins = 4.0 * f->count * sd * sd / (1.0 + sqrt(1.0 + q * q));
    double r = fg->body_radius;
    double k = 1.0 + r / (s + r);
    double ff = aero_fin_fin_factor(f->count);
    double cp = f->position + xr / 3.0 * (cr + 2.0 * ct) / (cr + ct) +
                (cr + ct - cr * ct / (cr + ct)) / 6.0;
    aero_component_result c = component(AERO_COMP_FIN_SET, index, 0, k * ff * cn_fins, cp);
    c.interference = k;
    c.fin_fin_factor = ff;
    return c;
}

aero_status aero_barrowman(const aero_vehicle *v, const aero_geometry *g,
                           aero_barrowman_result *out)
{
    if (!v || !g || !out)
        return AERO_E_ARG;
    size_t n_issues;
    if (aero_validate(v, NULL, 0, &n_issues) != AERO_OK)
        return AERO_E_INVALID;

    size_t n = 0, n_transitions = 0;
    out->components[n++] = aero_barrowman_nose(&v->nose, g);
    for (size_t i = 0; i < v->n_body; ++i) {
        if (v->body[i].type != AERO_BODY_TRANSITION)
            continue;   /* a cylinder carries no lift at zero angle (Barrowman) */
        bool boattail = g->has_boattail && i == g->boattail_index;
        out->components[n++] = aero_barrowman_transition(
            v, g, i, boattail ? AERO_COMP_BOATTAIL : AERO_COMP_TRANSITION,
            boattail ? 0 : n_transitions);
        if (!boattail)
            n_transitions++;
    }
    for (size_t i = 0; i < v->n_fin_sets; ++i)
        out->components[n++] = aero_barrowman_fin_set(v, g, i);
    out->n_components = n;

    /* Overall CP: the CN_alpha-weighted mean of the component CPs (equ. 4.5). */
    double cn = 0.0, moment = 0.0;
    for (size_t i = 0; i < n; ++i) {
        cn += out->components[i].cn_alpha;
        moment += out->components[i].cn_alpha * out->components[i].cp;
    }
    if (!(cn > 0.0))
        return AERO_E_DEGENERATE;
    out->cn_alpha = cn;
    out->cp = moment / cn;
    out->cp_calibers = out->cp / g->reference_diameter;
    aero_margin none = {false, 0.0, 0.0};
    out->margin = v->mass.has_cg
                      ? aero_margin_of(out->cp, v->mass.cg, g->reference_diameter, g->length)
                      : none;
    out->margin_burnout = v->mass.has_cg_burnout
                              ? aero_margin_of(out->cp, v->mass.cg_burnout,
                                               g->reference_diameter, g->length)
                              : none;
    return AERO_OK;
}
