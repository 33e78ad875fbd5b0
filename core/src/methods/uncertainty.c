/* The uncertainty of the CP and the margin (aero/uncertainty.h,
 * docs/uncertainty.md): the method bands, the design's tolerances
 * propagated linearly or by sampling, the worst-case margin, the
 * sensitivities and the changes that reach a threshold. */
#include "aero/uncertainty.h"

#include <math.h>
#include <string.h>

#include "aero/constants.h"
#include "components/components.h"
#include "data/method_error.h"
#include "methods/extended_cp.h"
#include "model/model.h"

const char *aero_unc_source_name(aero_unc_source s)
{
    switch (s) {
    case AERO_UNC_SOURCE_PAPER: return "paper_section_8";
    case AERO_UNC_SOURCE_VALIDATION: return "validation";
    default: return "none";
    }
}

const char *aero_unc_input_name(aero_unc_input i)
{
    static const char *const NAMES[AERO_UNC_INPUT_COUNT] = {
        [AERO_UNC_CG] = "cg",
        [AERO_UNC_FIN_SPAN] = "fin_span",
        [AERO_UNC_ROOT_CHORD] = "root_chord",
        [AERO_UNC_FIN_POSITION] = "fin_position",
        [AERO_UNC_NOSE_LENGTH] = "nose_length",
        [AERO_UNC_FIN_THICKNESS] = "fin_thickness",
    };
    return (unsigned)i < AERO_UNC_INPUT_COUNT ? NAMES[i] : "unknown";
}

/* ---- Checks and the nominal points -------------------------------------- */

static bool tolerance_ok(double t) { return isfinite(t) && t >= 0.0 && t <= AERO_LIMIT_TOLERANCE; }

static bool input_ok(const aero_uncertainty_input *in)
{
    if (!in || !in->prepared || !isfinite(in->threshold))
        return false;
    const aero_tolerances *t = &in->prepared->c.tolerances;
    if (!tolerance_ok(t->cg) || !tolerance_ok(t->fin_position) || !tolerance_ok(t->fin_span) ||
        !tolerance_ok(t->fin_thickness))
        return false;
    return (in->barrowman || in->n_mach > 0) && (in->n_mach == 0 || in->mach);
}

static size_t n_points(const aero_uncertainty_input *in)
{
    return (in->barrowman ? 1u : 0u) + in->n_mach;
}

/* Point k's method: Barrowman first when given, then the Mach points. */
static bool is_barrowman(const aero_uncertainty_input *in, size_t k)
{
    return in->barrowman && k == 0;
}

static const aero_extended_point *ext_point(const aero_uncertainty_input *in, size_t k)
{
    return &in->mach[k - (in->barrowman ? 1u : 0u)];
}

/* The aft-most CG: the lowest margin at every point (false without one). */
static bool aft_cg(const aero_case *c, double *cg)
{
    const aero_mass *m = &c->vehicle.mass;
    bool has = false;
    double x = -HUGE_VAL;
    if (m->has_cg) {
        x = m->cg;
        has = true;
    }
    if (m->has_cg_burnout) {
        x = fmax(x, m->cg_burnout);
        has = true;
    }
    for (size_t i = 0; i < c->flight.n_cg_positions; ++i) {
        x = fmax(x, c->flight.cg_positions[i]);
        has = true;
    }
    *cg = x;
    return has;
}

static aeroi_err_method err_method(const aero_uncertainty_input *in, size_t k)
{
    if (is_barrowman(in, k))
        return AEROI_ERR_BARROWMAN;
    return in->prepared->c.conditions.variant == AERO_VARIANT_PAPER ? AEROI_ERR_EXTENDED_PAPER
                                                                    : AEROI_ERR_EXTENDED;
}

/* The larger of the paper's band and the measured one, and whose it is. */
static double larger(double paper, double measured, aero_unc_source *src)
{
    if (paper <= 0.0 && measured <= 0.0) {
        *src = AERO_UNC_SOURCE_NONE;
        return 0.0;
    }
    *src = paper >= measured ? AERO_UNC_SOURCE_PAPER : AERO_UNC_SOURCE_VALIDATION;
    return fmax(paper, measured);
}

/* A point's CP and method bands. Barrowman: the paper states no tolerance
 * for it, so only the measured error. */
static void method_bands(const aero_uncertainty_input *in, size_t k, aero_unc_point *u)
{
    double d = in->prepared->geometry.reference_diameter;
    memset(u, 0, sizeof *u);
    if (is_barrowman(in, k)) {
        u->method = AERO_METHOD_BARROWMAN;
        u->cp = in->barrowman->cp;
    } else {
        const aero_extended_point *x = ext_point(in, k);
        u->method = AERO_METHOD_EXTENDED;
        u->mach = x->mach;
        u->cp = x->cp;
        u->paper_cn_alpha_band = x->cn_alpha_tolerance;
        u->paper_cp_band = x->cp_tolerance;
    }
    const aeroi_method_error *e =
        &AEROI_ERR_VALIDATION.e[err_method(in, k)][aeroi_regime_of(u->mach)];
    u->validation_cn_alpha_band = e->cn_alpha;
    u->validation_cp_band = e->cp_calibers * d;
    u->cn_alpha_band = larger(u->paper_cn_alpha_band, u->validation_cn_alpha_band,
                              &u->cn_alpha_source);
    u->method_cp_band = larger(u->paper_cp_band, u->validation_cp_band, &u->method_source);
}

/* ---- Perturbed cases ------------------------------------------------------ */

/* Every fin set's span or root chord changed by h. A trapezoid's inputs
 * change directly; an ellipse's derived tip chord and sweep are cleared to
 * be derived again; a free-form outline is stretched. */
static void fin_size(aero_fin_set *f, bool span, double h)
{
    double *dim = span ? &f->span : &f->root_chord;
    if (f->planform == AERO_PLANFORM_FREE_FORM) {
        double scale = (*dim + h) / *dim;
        for (size_t j = 0; j < f->n_points; ++j) {
            if (span)
                f->points[j].y *= scale;
            else
                f->points[j].x *= scale;
        }
        f->root_chord = f->tip_chord = f->span = f->sweep = 0.0;
        return;
    }
    *dim += h;
    if (f->planform == AERO_PLANFORM_ELLIPTICAL) {
        f->tip_chord = 0.0;
        f->sweep = 0.0;
    }
}

static void move_cgs(aero_case *c, double h)
{
    c->vehicle.mass.cg += h;
    c->vehicle.mass.cg_burnout += h;
    for (size_t i = 0; i < c->flight.n_cg_positions; ++i)
        c->flight.cg_positions[i] += h;
}

/* Input i of c changed by h (the CG is never re-analysed: its effect is exact). */
static void perturb(aero_case *c, aero_unc_input i, double h)
{
    aero_vehicle *v = &c->vehicle;
    if (i == AERO_UNC_NOSE_LENGTH) {
        v->nose.length += h;
        move_cgs(c, h);
    }
    for (size_t j = 0; j < v->n_fin_sets; ++j) {
        aero_fin_set *f = &v->fin_sets[j];
        switch (i) {
        case AERO_UNC_FIN_SPAN: fin_size(f, true, h); break;
        case AERO_UNC_ROOT_CHORD: fin_size(f, false, h); break;
        case AERO_UNC_FIN_POSITION:
        case AERO_UNC_NOSE_LENGTH: f->position += h; break;
        case AERO_UNC_FIN_THICKNESS:
            if (f->has_thickness)
                f->thickness += h;
            break;
        default: break;
        }
    }
}

/* The thinnest given fin thickness, or 0. */
static double thinnest(const aero_vehicle *v)
{
    double t = 0.0;
    for (size_t j = 0; j < v->n_fin_sets; ++j)
        if (v->fin_sets[j].has_thickness && (t == 0.0 || v->fin_sets[j].thickness < t))
            t = v->fin_sets[j].thickness;
    return t;
}

/* Prepares work->c (a sampled case) as work->p for the methods of in:
 * AERO_E_INVALID when it breaks a rule. One preparation serves both
 * methods. */
static aero_status prepare_work(const aero_uncertainty_input *in, aero_uncertainty_work *w)
{
    if (aero_case_prepare(&w->c, &w->p, NULL) != AERO_OK)
        return AERO_E_INVALID;
    aero_status st = in->barrowman ? aero_barrowman(&w->p, &w->barrowman) : AERO_OK;
    if (st == AERO_OK && in->n_mach > 0)
        st = aero_extended_prepare(&w->p, &w->s, NULL);
    return st;
}

/* The CP of the prepared work case at point k. */
static aero_status work_cp(const aero_uncertainty_input *in, aero_uncertainty_work *w, size_t k,
                           double *cp)
{
    if (is_barrowman(in, k)) {
        *cp = w->barrowman.cp;
        return AERO_OK;
    }
    return aeroi_extended_cp(&w->s, ext_point(in, k)->mach, &w->point, cp);
}

/* Whether input i changes only the fin sets: then the body's preparation
 * and terms are the nominal ones. */
static bool fins_only(aero_unc_input i)
{
    return i == AERO_UNC_FIN_SPAN || i == AERO_UNC_ROOT_CHORD || i == AERO_UNC_FIN_POSITION ||
           i == AERO_UNC_FIN_THICKNESS;
}

/* Thickness changes the CP only through a wedge's supersonic term: without
 * a wedge its perturbed cases have the nominal CP, bit for bit. */
static bool moves_cp(const aero_vehicle *v, aero_unc_input i)
{
    if (i != AERO_UNC_FIN_THICKNESS)
        return true;
    for (size_t j = 0; j < v->n_fin_sets; ++j)
        if (v->fin_sets[j].cross_section == AERO_FIN_WEDGE && v->fin_sets[j].has_thickness)
            return true;
    return false;
}

/* The nominal case as the fin perturbations start from: prepared (a copy)
 * with its extended setup. */
static aero_status prepare_fin_base(const aero_uncertainty_input *in, aero_uncertainty_work *w)
{
    aeroi_prepared_copy(&w->fin_p, in->prepared);
    return in->n_mach > 0 ? aero_extended_prepare(&w->fin_p, &w->fin_s, NULL) : AERO_OK;
}

/* The nominal case with its fin sets perturbed by h for input i, prepared
 * again where the fins enter (geometry, Barrowman, the fins' setup):
 * AERO_E_INVALID when it breaks a rule. */
static aero_status prepare_fins(const aero_uncertainty_input *in, aero_uncertainty_work *w,
                                aero_unc_input i, double h, bool cp_moves)
{
    const aero_vehicle *v0 = &in->prepared->c.vehicle;
    aero_vehicle *v = &w->fin_p.c.vehicle;
    for (size_t j = 0; j < v0->n_fin_sets; ++j)
        v->fin_sets[j] = v0->fin_sets[j];
    perturb(&w->fin_p.c, i, h);
    /* A change that cannot move the CP needs only the rules: the next
     * fin case copies the fin sets back and derives their geometry again. */
    if (!cp_moves)
        return aero_case_validate(&w->fin_p.c, NULL) == AERO_OK ? AERO_OK : AERO_E_INVALID;
    if (aeroi_case_reprepare_fins(&w->fin_p) != AERO_OK)
        return AERO_E_INVALID;
    aero_status st = in->barrowman ? aero_barrowman(&w->fin_p, &w->barrowman) : AERO_OK;
    if (st == AERO_OK && in->n_mach > 0)
        aeroi_fins_prepare(v, &w->fin_p.geometry, &w->fin_s, NULL);
    return st;
}

/* The CP at point k of the fin-perturbed case: Barrowman's, or the
 * extended method's with the nominal point's body terms. */
static aero_status fin_cp(const aero_uncertainty_input *in, aero_uncertainty_work *w, size_t k,
                          bool cp_moves, double *cp)
{
    if (!cp_moves) {
        *cp = is_barrowman(in, k) ? in->barrowman->cp : ext_point(in, k)->cp;
        return AERO_OK;
    }
    if (is_barrowman(in, k)) {
        *cp = w->barrowman.cp;
        return AERO_OK;
    }
    return aeroi_extended_cp_fins(&w->fin_s, ext_point(in, k), cp);
}

/* The nominal case with its nose longer by h and all aft of it moved aft,
 * prepared again where the nose enters (the rules, the geometry,
 * Barrowman, the body's setup): AERO_E_INVALID when it breaks a rule. */
static aero_status prepare_nose(const aero_uncertainty_input *in, aero_uncertainty_work *w,
                                double h)
{
    aeroi_prepared_copy(&w->p, in->prepared);
    perturb(&w->p.c, AERO_UNC_NOSE_LENGTH, h);
    if (aeroi_case_reprepare_geometry(&w->p) != AERO_OK)
        return AERO_E_INVALID;
    aero_status st = in->barrowman ? aero_barrowman(&w->p, &w->barrowman) : AERO_OK;
    if (st == AERO_OK && in->n_mach > 0)
        aeroi_extended_prepare_body(&w->p, &w->s, NULL);
    return st;
}

/* The CP at point k of the nose case prepared by h: Barrowman's, or the
 * extended method's with the nominal point's terms aft of the nose. */
static aero_status nose_cp(const aero_uncertainty_input *in, aero_uncertainty_work *w, size_t k,
                           double h, double *cp)
{
    if (is_barrowman(in, k)) {
        *cp = w->barrowman.cp;
        return AERO_OK;
    }
    return aeroi_extended_cp_nose(&w->s, ext_point(in, k), h, cp);
}

/* Prepares the case perturbed by h for input i (a fin input or the nose
 * length): AERO_E_INVALID when it breaks a rule (fins flush with the aft
 * end moved aft, say). */
static aero_status prepare_perturbed(const aero_uncertainty_input *in, aero_uncertainty_work *w,
                                     aero_unc_input i, double h)
{
    if (fins_only(i))
        return prepare_fins(in, w, i, h, moves_cp(&in->prepared->c.vehicle, i));
    return prepare_nose(in, w, h);
}

/* The CP at point k of the case prepare_perturbed prepared for input i
 * and step h. */
static aero_status perturbed_cp(const aero_uncertainty_input *in, aero_uncertainty_work *w,
                                aero_unc_input i, double h, size_t k, double *cp)
{
    if (fins_only(i))
        return fin_cp(in, w, k, moves_cp(&in->prepared->c.vehicle, i), cp);
    return nose_cp(in, w, k, h, cp);
}

/* cp_sensitivity[i] at every point by a central difference of step h, or
 * a one-sided one against the nominal CP where only one side is a valid
 * case; no sensitivity where neither is. Central everywhere: at a kink of
 * the method (a table's knot) the forward slope is one side's alone, and
 * a change may lie on the other. */
static aero_status difference(const aero_uncertainty_input *in, aero_uncertainty_work *w,
                              aero_unc_input i, double h, aero_unc_point *pts, size_t n)
{
    double cp;
    aero_status st = prepare_perturbed(in, w, i, h);
    bool plus = st == AERO_OK;
    for (size_t k = 0; plus && k < n; ++k) {
        if ((st = perturbed_cp(in, w, i, h, k, &cp)) != AERO_OK)
            return st;
        pts[k].cp_sensitivity[i] = cp;
    }
    if (st != AERO_OK && st != AERO_E_INVALID)
        return st;
    st = prepare_perturbed(in, w, i, -h);
    bool minus = st == AERO_OK;
    if (st != AERO_OK && st != AERO_E_INVALID)
        return st;
    for (size_t k = 0; k < n; ++k) {
        aero_unc_point *u = &pts[k];
        if (minus && (st = perturbed_cp(in, w, i, -h, k, &cp)) != AERO_OK)
            return st;
        if (plus && minus)
            u->cp_sensitivity[i] = (u->cp_sensitivity[i] - cp) / (2.0 * h);
        else if (plus)
            u->cp_sensitivity[i] = (u->cp_sensitivity[i] - u->cp) / h;
        else
            u->cp_sensitivity[i] = minus ? (u->cp - cp) / h : 0.0;
        u->has_sensitivity[i] = plus || minus;
    }
    return AERO_OK;
}

/* ---- The linear propagation ------------------------------------------------ */

/* Combines the bands of one point: root-sum-square of the independent
 * sources (the method, each fin tolerance, the CG). */
static void combine(const aero_tolerances *t, double d, double cg, bool has_cg, aero_unc_point *u)
{
    const double *s = u->cp_sensitivity;
    double fp = s[AERO_UNC_FIN_POSITION] * t->fin_position;
    double sp = s[AERO_UNC_FIN_SPAN] * t->fin_span;
    double th = u->has_sensitivity[AERO_UNC_FIN_THICKNESS]
                    ? s[AERO_UNC_FIN_THICKNESS] * t->fin_thickness
                    : 0.0;
    u->input_cp_band = sqrt(fp * fp + sp * sp + th * th);
    u->method_band = u->method_cp_band / d;
    u->input_band = hypot(u->input_cp_band, t->cg) / d;
    u->band = hypot(u->method_band, u->input_band);
    u->has_margin = has_cg;
    u->margin = has_cg ? (u->cp - cg) / d : 0.0;
    u->worst = u->margin - u->band;
    for (int i = 0; i < AERO_UNC_INPUT_COUNT; ++i) {
        /* The CG moves with the nose (the vehicle aft of it moves), not with the fins. */
        double dcg = i == AERO_UNC_CG || i == AERO_UNC_NOSE_LENGTH ? 1.0 : 0.0;
        if (u->has_sensitivity[i])
            u->sensitivity[i] = (u->cp_sensitivity[i] - dcg) / d;
    }
}

/* The smallest change of input i with m_k + s_k x >= threshold at every
 * point, m the worst case (the nominal margin when nominal): the
 * intersection of the half-lines, nearest 0. */
static bool change_for(const aero_unc_point *pts, size_t n, aero_unc_input i, double threshold,
                       bool nominal, double *out)
{
    double lo = -HUGE_VAL, hi = HUGE_VAL;
    for (size_t k = 0; k < n; ++k) {
        double need = threshold - (nominal ? pts[k].margin : pts[k].worst);
        double s = pts[k].sensitivity[i];
        if (!pts[k].has_sensitivity[i])
            return false;
        if (s > 0.0)
            lo = fmax(lo, need / s);
        else if (s < 0.0)
            hi = fmin(hi, need / s);
        else if (need > 0.0)
            return false;
    }
    if (lo > hi)
        return false;
    *out = lo > 0.0 ? lo : hi < 0.0 ? hi : 0.0;
    return true;
}

static void summarise(const aero_uncertainty_input *in, const aero_unc_point *pts, size_t n,
                      double cg, bool has_cg, aero_uncertainty_summary *s)
{
    memset(s, 0, sizeof *s);
    s->n = n;
    s->has_margin = has_cg;
    s->cg = has_cg ? cg : 0.0;
    s->threshold = in->threshold;
    s->nominal = in->nominal;
    if (!has_cg)
        return;
    for (size_t k = 0; k < n; ++k) {
        if (k == 0 || pts[k].margin < s->nominal_min) {
            s->nominal_min = pts[k].margin;
            s->nominal_point = k;
        }
        if (k == 0 || pts[k].worst < s->worst_min) {
            s->worst_min = pts[k].worst;
            s->worst_point = k;
            s->band_at_worst = pts[k].band;
        }
    }
    for (int i = 0; i < AERO_UNC_INPUT_COUNT; ++i)
        s->has_change[i] = change_for(pts, n, (aero_unc_input)i, in->threshold, in->nominal,
                                      &s->change[i]);
}

aero_status aero_uncertainty_linear(const aero_uncertainty_input *in, aero_uncertainty_work *work,
                                    aero_unc_point *pts, aero_uncertainty_summary *summary)
{
    if (!input_ok(in) || !work || !pts || !summary)
        return AERO_E_ARG;
    const aero_prepared *p = in->prepared;
    const aero_tolerances *t = &p->c.tolerances;
    double d = p->geometry.reference_diameter, h = AERO_UNC_STEP_FRACTION * d;
    size_t n = n_points(in);
    for (size_t k = 0; k < n; ++k) {
        method_bands(in, k, &pts[k]);
        pts[k].has_sensitivity[AERO_UNC_CG] = true;   /* dCP/dCG = 0: the CP ignores the CG */
    }
    aero_status base = prepare_fin_base(in, work);
    if (base != AERO_OK)
        return base;
    static const aero_unc_input DIFFERENCED[] = {AERO_UNC_FIN_SPAN, AERO_UNC_ROOT_CHORD,
                                                 AERO_UNC_FIN_POSITION, AERO_UNC_NOSE_LENGTH};
    for (size_t j = 0; j < sizeof DIFFERENCED / sizeof DIFFERENCED[0]; ++j) {
        aero_status st = difference(in, work, DIFFERENCED[j], h, pts, n);
        if (st != AERO_OK)
            return st;
    }
    /* Thickness changes the CP only through a wedge's supersonic term:
     * differenced only when its tolerance is given. */
    double thin = thinnest(&p->c.vehicle);
    if (t->fin_thickness > 0.0 && thin > 0.0) {
        aero_status st = difference(in, work, AERO_UNC_FIN_THICKNESS, AERO_UNC_STEP_FRACTION * thin,
                                    pts, n);
        if (st != AERO_OK)
            return st;
    }
    /* A tolerance whose perturbed cases break a rule cannot be propagated. */
    if ((t->fin_position > 0.0 && !pts[0].has_sensitivity[AERO_UNC_FIN_POSITION]) ||
        (t->fin_span > 0.0 && !pts[0].has_sensitivity[AERO_UNC_FIN_SPAN]))
        return AERO_E_INVALID;
    double cg;
    bool has_cg = aft_cg(&p->c, &cg);
    for (size_t k = 0; k < n; ++k)
        combine(t, d, cg, has_cg, &pts[k]);
    summarise(in, pts, n, cg, has_cg, summary);
    return AERO_OK;
}

aero_status aero_uncertainty_bands(const aero_uncertainty_input *in, aero_unc_point *pts,
                                   aero_uncertainty_summary *summary)
{
    if (!input_ok(in) || !pts || !summary)
        return AERO_E_ARG;
    const aero_prepared *p = in->prepared;
    const aero_tolerances *t = &p->c.tolerances;
    if (t->fin_position > 0.0 || t->fin_span > 0.0 || t->fin_thickness > 0.0)
        return AERO_E_ARG;
    double d = p->geometry.reference_diameter, cg;
    bool has_cg = aft_cg(&p->c, &cg);
    size_t n = n_points(in);
    for (size_t k = 0; k < n; ++k) {
        method_bands(in, k, &pts[k]);
        pts[k].has_sensitivity[AERO_UNC_CG] = true;
        combine(t, d, cg, has_cg, &pts[k]);
    }
    summarise(in, pts, n, cg, has_cg, summary);
    return AERO_OK;
}

aero_verdict aero_uncertainty_verdict(const aero_uncertainty_summary *s, double min_margin,
                                      double recommended, bool nominal, double *margin_used)
{
    double m = nominal ? s->nominal_min : s->worst_min;
    if (margin_used)
        *margin_used = m;
    if (!s->has_margin || m < 0.0 || m < min_margin)
        return AERO_VERDICT_FAIL;
    return m < recommended ? AERO_VERDICT_WARN : AERO_VERDICT_PASS;
}

/* ---- Sampling ----------------------------------------------------------------- */

aero_rng aero_rng_seed(uint64_t seed)
{
    aero_rng r = {seed};
    return r;
}

/* splitmix64 (S. Vigna, public domain; Steele, Lea, Flood, OOPSLA 2014). */
static uint64_t next(aero_rng *r)
{
    uint64_t z = (r->state += 0x9E3779B97F4A7C15u);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
}

double aero_rng_uniform(aero_rng *r)
{
    /* The top 53 bits, offset by half a step: never 0 or 1. */
    return ((double)(next(r) >> 11) + 0.5) * 0x1.0p-53;
}

double aero_rng_normal(aero_rng *r)
{
    double u = aero_rng_uniform(r), v = aero_rng_uniform(r);
    return sqrt(-2.0 * log(u)) * cos(2.0 * AERO_PI * v);
}

/* Welford's running mean and sum of squared deviations. */
static void accumulate(double x, size_t n, double *mean, double *m2)
{
    double delta = x - *mean;
    *mean += delta / (double)n;
    *m2 += delta * (x - *mean);
}

/* One drawn case: every fin tolerance drawn once, for every set. */
static void draw_case(const aero_case *base, aero_rng *rng, aero_case *c)
{
    const aero_tolerances *t = &base->tolerances;
    *c = *base;
    perturb(c, AERO_UNC_FIN_POSITION, t->fin_position * aero_rng_normal(rng));
    perturb(c, AERO_UNC_FIN_SPAN, t->fin_span * aero_rng_normal(rng));
    perturb(c, AERO_UNC_FIN_THICKNESS, t->fin_thickness * aero_rng_normal(rng));
}

aero_status aero_uncertainty_sample(const aero_uncertainty_input *in, const aero_unc_point *pts,
                                    size_t n_samples, aero_rng *rng, aero_uncertainty_work *w,
                                    aero_unc_sample *out)
{
    if (!input_ok(in) || !pts || n_samples < 2 || !rng || !w || !out)
        return AERO_E_ARG;
    const aero_prepared *p = in->prepared;
    /* Without a CG the "margin" is the CP's, in calibres from the nose tip. */
    double d = p->geometry.reference_diameter, cg;
    double x_cg = aft_cg(&p->c, &cg) ? cg : 0.0;
    size_t n = n_points(in);
    memset(out, 0, n * sizeof out[0]);
    for (size_t j = 1; j <= n_samples; ++j) {
        draw_case(&p->c, rng, &w->c);
        aero_status st = prepare_work(in, w);
        double dcg = p->c.tolerances.cg * aero_rng_normal(rng);
        for (size_t k = 0; st == AERO_OK && k < n; ++k) {
            double cp;
            st = work_cp(in, w, k, &cp);
            double margin = (cp + pts[k].method_cp_band * aero_rng_normal(rng) - x_cg - dcg) / d;
            out[k].n = j;
            accumulate(cp, j, &out[k].cp_mean, &out[k].cp_m2);
            accumulate(margin, j, &out[k].margin_mean, &out[k].margin_m2);
        }
        if (st != AERO_OK)
            return st;
    }
    for (size_t k = 0; k < n; ++k) {
        out[k].input_cp_sd = sqrt(out[k].cp_m2 / (double)(n_samples - 1));
        out[k].margin_sd = sqrt(out[k].margin_m2 / (double)(n_samples - 1));
    }
    return AERO_OK;
}
