#include "json/json_ext.h"

#include "text/diag_text.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* A column: one number per point, picked by an accessor. */
typedef double (*column_fn)(const aero_extended_point *p, size_t i, const aerod_analysis *r);

/* Tolerance columns may hold null (no band given); every other value must be
 * finite, or the reply fails. */
static void column_at(jw *w, const char *key, const aero_extended_point *pts, size_t n, size_t comp,
                      column_fn f, const aerod_analysis *r, bool nullable)
{
    jw_key(w, key);
    jw_array(w);
    for (size_t k = 0; k < n; ++k) {
        if (nullable)
            jw_number_or_null(w, f(&pts[k], comp, r));
        else
            jw_number(w, f(&pts[k], comp, r));
    }
    jw_array_end(w);
}

static void column(jw *w, const char *key, const aero_extended_point *pts, size_t n, size_t comp,
                   column_fn f, const aerod_analysis *r)
{
    column_at(w, key, pts, n, comp, f, r, false);
}

static double col_mach(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)i;
    (void)r;
    return p->mach;
}
static double col_re(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)i;
    (void)r;
    return p->reynolds;
}
static double col_cn(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)i;
    (void)r;
    return p->cn_alpha;
}
static double col_cp(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)i;
    return aerod_len(r, p->cp);
}
static double col_cn_tol(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)i;
    (void)r;
    return p->cn_alpha_tolerance;
}
static double col_cp_tol(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)i;
    return aerod_len(r, p->cp_tolerance);
}
static double col_cn_inv(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)i;
    (void)r;
    return p->cn_alpha_inviscid;
}
static double col_cp_inv(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)i;
    return aerod_len(r, p->cp_inviscid);
}
static double col_sm(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)i;
    (void)r;
    return p->margin.calibers;
}
static double col_sm_pct(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)i;
    (void)r;
    return p->margin.percent_length;
}
static double col_sm_bo(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)i;
    (void)r;
    return p->margin_burnout.calibers;
}
static double col_sm_bo_pct(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)i;
    (void)r;
    return p->margin_burnout.percent_length;
}
static double col_sm_inv(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)i;
    (void)r;
    return p->margin_inviscid.calibers;
}
static double col_c_cn(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)r;
    return p->c[i].cn_alpha;
}
static double col_c_cp(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    return aerod_len(r, p->c[i].cp);
}
static double col_c_cn_tol(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    (void)r;
    return p->c[i].cn_alpha_tolerance;
}
static double col_c_cp_tol(const aero_extended_point *p, size_t i, const aerod_analysis *r)
{
    return aerod_len(r, p->c[i].cp_tolerance);
}

void aerod_ext_component_name(aero_ext_kind k, size_t index, char *buf, size_t cap)
{
    const char *name = "", *indexed = NULL;
    switch (k) {
    case AERO_EXT_FOREBODY: name = "forebody"; break;
    case AERO_EXT_CROSSFLOW: name = "crossflow"; break;
    case AERO_EXT_VISCOUS_DISPLACEMENT: name = "viscous_displacement"; break;
    case AERO_EXT_VISCOUS_FRICTION: name = "viscous_friction"; break;
    case AERO_EXT_FIN_SET: indexed = "fin_sets["; break;
    case AERO_EXT_CARRY_OVER: indexed = "carry_over["; break;
    case AERO_EXT_BOATTAIL: name = "boattail"; break;
    case AERO_EXT_TRANSITION: indexed = "transitions["; break;
    }
    if (indexed) {
        jw_indexed(buf, cap, indexed, index, "]");
    } else if (cap > 0) {
        size_t n = strlen(name) < cap ? strlen(name) : cap - 1;
        memcpy(buf, name, n);
        buf[n] = '\0';
    }
}

static void write_fin_models(jw *w, const aero_extended_setup *s)
{
    jw_key(w, "fin_models");
    jw_array(w);
    for (size_t i = 0; i < s->n_fin_sets; ++i) {
        const aero_ext_fin *f = &s->fins[i];
        bool aspire = f->model == AERO_FIN_MODEL_ASPIRE;
        char why[256];
        aerod_fin_model_reason(f, why, sizeof why);
        jw_object(w);
        jw_kint(w, "fin_set", (long long)i);
        jw_kstring(w, "model", aspire ? "aspire_esdu" : "general");
        jw_kstring(w, "reason", why);
        jw_knumber(w, "k_tb", f->k_tb);
        jw_knumber(w, "mach_star", f->mach_star);
        jw_object_end(w);
    }
    jw_array_end(w);
}

/* An array of one double field of n consecutive structs (the field of the
 * first at first, the structs stride bytes apart), each times scale. */
static void strided(jw *w, const char *key, const double *first, size_t stride, size_t n,
                    double scale)
{
    const char *p = (const char *)first;
    jw_key(w, key);
    jw_array(w);
    for (size_t k = 0; k < n; ++k, p += stride) {
        double v;
        memcpy(&v, p, sizeof v);
        jw_number(w, v * scale);
    }
    jw_array_end(w);
}

static void write_alpha(jw *w, const aerod_analysis *r, const aero_extended_setup *s,
                        const aero_extended_alpha_point *a, size_t n)
{
    const size_t st = sizeof a[0];
    const double len = aerod_scale(r->unit, AEROD_Q_LENGTH);
    jw_key(w, "alpha");
    jw_object(w);
    jw_knumber(w, "mach", s->alpha_mach);
    strided(w, "alpha_deg", &a[0].alpha, st, n, aerod_scale(r->unit, AEROD_Q_ANGLE));
    strided(w, "cn", &a[0].cn, st, n, 1.0);
    strided(w, "cp", &a[0].cp, st, n, len);
    if (r->p.c.vehicle.mass.has_cg)
        strided(w, "static_margin_calibers", &a[0].margin.calibers, st, n, 1.0);
    if (r->p.c.vehicle.mass.has_cg_burnout)
        strided(w, "static_margin_burnout_calibers", &a[0].margin_burnout.calibers, st, n, 1.0);
    jw_key(w, "components");
    jw_array(w);
    for (size_t i = 0; i < a[0].n; ++i) {
        char name[32];
        aerod_ext_component_name(a[0].c[i].kind, a[0].c[i].index, name, sizeof name);
        jw_object(w);
        jw_kstring(w, "name", name);
        strided(w, "cn", &a[0].c[i].cn, st, n, 1.0);
        strided(w, "cp", &a[0].c[i].cp, st, n, len);
        jw_object_end(w);
    }
    jw_array_end(w);
    jw_object_end(w);
}

void aerod_write_extended(jw *w, const aerod_analysis *r)
{
    const aero_extended_setup *s = &r->setup;
    const aero_extended_point *p = r->mach;
    const aero_extended_alpha_point *apts = r->alpha;
    size_t n = r->n_mach, n_apts = r->n_alpha;
    jw_key(w, "extended");
    jw_object(w);
    jw_kstring(w, "variant", aero_variant_name(s->variant));
    column(w, "mach", p, n, 0, col_mach, r);
    column(w, "reynolds", p, n, 0, col_re, r);
    column(w, "cn_alpha", p, n, 0, col_cn, r);
    column(w, "cp", p, n, 0, col_cp, r);
    column(w, "cn_alpha_tolerance", p, n, 0, col_cn_tol, r);
    column(w, "cp_tolerance", p, n, 0, col_cp_tol, r);
    if (r->p.c.vehicle.mass.has_cg) {
        column(w, "static_margin_calibers", p, n, 0, col_sm, r);
        column(w, "static_margin_percent", p, n, 0, col_sm_pct, r);
    }
    if (r->p.c.vehicle.mass.has_cg_burnout) {
        column(w, "static_margin_burnout_calibers", p, n, 0, col_sm_bo, r);
        column(w, "static_margin_burnout_percent", p, n, 0, col_sm_bo_pct, r);
    }
    jw_key(w, "inviscid");
    jw_object(w);
    column(w, "cn_alpha", p, n, 0, col_cn_inv, r);
    column(w, "cp", p, n, 0, col_cp_inv, r);
    if (r->p.c.vehicle.mass.has_cg)
        column(w, "static_margin_calibers", p, n, 0, col_sm_inv, r);
    jw_object_end(w);
    jw_key(w, "components");
    jw_array(w);
    for (size_t i = 0; n > 0 && i < p[0].n; ++i) {
        char name[32];
        aerod_ext_component_name(p[0].c[i].kind, p[0].c[i].index, name, sizeof name);
        jw_object(w);
        jw_kstring(w, "name", name);
        column(w, "cn_alpha", p, n, i, col_c_cn, r);
        column(w, "cp", p, n, i, col_c_cp, r);
        column_at(w, "cn_alpha_tolerance", p, n, i, col_c_cn_tol, r, true);
        column_at(w, "cp_tolerance", p, n, i, col_c_cp_tol, r, true);
        jw_object_end(w);
    }
    jw_array_end(w);
    write_fin_models(w, s);
    if (n_apts)
        write_alpha(w, r, s, apts, n_apts);
    jw_object_end(w);
}
