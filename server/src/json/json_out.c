#include "json/json_out.h"

#include <stdio.h>

/* Areas, volumes and angles as the client reads them (lengths: aerod_len). */
static double L2(const aerod_analysis *a, double m2)
{
    return aerod_shown(a->unit, AEROD_Q_AREA, m2);
}
static double L3(const aerod_analysis *a, double m3)
{
    return aerod_shown(a->unit, AEROD_Q_VOLUME, m3);
}
static double DEG(const aerod_analysis *a, double rad)
{
    return aerod_shown(a->unit, AEROD_Q_ANGLE, rad);
}

static void write_solid(jw *w, const aerod_analysis *r, const aero_solid *s)
{
    jw_knumber(w, "volume", L3(r, s->volume));
    jw_knumber(w, "planform_area", L2(r, s->planform_area));
    jw_knumber(w, "planform_centroid", aerod_len(r, s->planform_centroid));
}

static void write_nose(jw *w, const aerod_analysis *r, const aero_geometry *g)
{
    const aero_nose *n = &r->p.c.vehicle.nose;
    jw_key(w, "nose");
    jw_object(w);
    jw_kstring(w, "shape", aero_nose_shape_name(n->shape));
    if (aero_nose_has_parameter(n->shape) || n->shape == AERO_NOSE_LV_HAACK)
        jw_knumber(w, "shape_parameter", aero_nose_effective_parameter(n));
    jw_knumber(w, "length", aerod_len(r, n->length));
    jw_knumber(w, "diameter", aerod_len(r, n->diameter));
    jw_knumber(w, "fineness", g->nose_fineness);
    write_solid(w, r, &g->nose);
    jw_object_end(w);
}

static void write_body(jw *w, const aerod_analysis *r, const aero_geometry *g)
{
    jw_key(w, "body");
    jw_array(w);
    for (size_t i = 0; i < r->p.c.vehicle.n_body; ++i) {
        const aero_body *b = &r->p.c.vehicle.body[i];
        const aero_body_geometry *bg = &g->body[i];
        jw_object(w);
        jw_kstring(w, "type", b->type == AERO_BODY_TUBE ? "tube" : "transition");
        jw_knumber(w, "x_fore", aerod_len(r, bg->x_fore));
        jw_knumber(w, "x_aft", aerod_len(r, bg->x_aft));
        jw_knumber(w, "fore_diameter", aerod_len(r, b->fore_diameter));
        jw_knumber(w, "aft_diameter", aerod_len(r, b->aft_diameter));
        write_solid(w, r, &bg->solid);
        if (b->type == AERO_BODY_TRANSITION)
            jw_knumber(w, "half_angle_deg", DEG(r, bg->half_angle));
        jw_object_end(w);
    }
    jw_array_end(w);
}

static void write_fin_sets(jw *w, const aerod_analysis *r, const aero_geometry *g)
{
    jw_key(w, "fin_sets");
    jw_array(w);
    for (size_t i = 0; i < r->p.c.vehicle.n_fin_sets; ++i) {
        const aero_fin_geometry *f = &g->fin_sets[i];
        jw_object(w);
        jw_knumber(w, "planform_area", L2(r, f->planform_area));
        jw_knumber(w, "mid_chord_length", aerod_len(r, f->mid_chord_length));
        jw_knumber(w, "sweep_length", aerod_len(r, f->sweep_length));
        jw_knumber(w, "le_sweep_deg", DEG(r, f->le_sweep));
        jw_knumber(w, "mid_chord_sweep_deg", DEG(r, f->mid_chord_sweep));
        jw_knumber(w, "aspect_ratio", f->aspect_ratio);
        jw_knumber(w, "taper_ratio", f->taper_ratio);
        jw_knumber(w, "mac_length", aerod_len(r, f->mac_length));
        jw_knumber(w, "mac_x", aerod_len(r, f->mac_x));
        jw_knumber(w, "mac_y", aerod_len(r, f->mac_y));
        jw_knumber(w, "body_radius", aerod_len(r, f->body_radius));
        jw_object_end(w);
    }
    jw_array_end(w);
}

void aerod_write_vehicle(jw *w, const aerod_analysis *r)
{
    const aero_geometry *g = &r->p.geometry;
    jw_key(w, "vehicle");
    jw_object(w);
    if (r->name[0])
        jw_kstring(w, "name", r->name);
    jw_knumber(w, "length", aerod_len(r, g->length));
    jw_knumber(w, "reference_diameter", aerod_len(r, g->reference_diameter));
    jw_knumber(w, "reference_area", L2(r, g->reference_area));
    jw_knumber(w, "max_diameter", aerod_len(r, g->max_diameter));
    jw_knumber(w, "length_calibers", g->length_calibers);
    write_nose(w, r, g);
    write_body(w, r, g);
    write_fin_sets(w, r, g);
    if (g->has_boattail) {
        jw_key(w, "boattail");
        jw_object(w);
        jw_kint(w, "body_index", (long long)g->boattail_index);
        jw_knumber(w, "half_angle_deg", DEG(r, g->boattail_half_angle));
        jw_object_end(w);
    }
    jw_object_end(w);
}

/* "nose", "transitions[0]", "boattail", "fin_sets[1]". */
static void component_name(const aero_component_result *c, char *buf, size_t cap)
{
    switch (c->kind) {
    case AERO_COMP_NOSE: snprintf(buf, cap, "nose"); break;
    case AERO_COMP_TRANSITION: snprintf(buf, cap, "transitions[%zu]", c->index); break;
    case AERO_COMP_BOATTAIL: snprintf(buf, cap, "boattail"); break;
    case AERO_COMP_FIN_SET: snprintf(buf, cap, "fin_sets[%zu]", c->index); break;
    }
}

static void write_margin(jw *w, const char *calibers_key, const char *percent_key,
                         const aero_margin *m)
{
    if (!m->valid)
        return;
    jw_knumber(w, calibers_key, m->calibers);
    jw_knumber(w, percent_key, m->percent_length);
}

void aerod_write_barrowman(jw *w, const aerod_analysis *r)
{
    const aero_barrowman_result *b = &r->barrowman;
    jw_key(w, "barrowman");
    jw_object(w);
    jw_knumber(w, "cn_alpha", b->cn_alpha);
    jw_knumber(w, "cp", aerod_len(r, b->cp));
    jw_knumber(w, "cp_calibers", b->cp_calibers);
    write_margin(w, "static_margin_calibers", "static_margin_percent", &b->margin);
    write_margin(w, "static_margin_burnout_calibers", "static_margin_burnout_percent",
                 &b->margin_burnout);
    jw_key(w, "components");
    jw_array(w);
    for (size_t i = 0; i < b->n_components; ++i) {
        const aero_component_result *c = &b->components[i];
        char name[32];
        component_name(c, name, sizeof name);
        jw_object(w);
        jw_kstring(w, "name", name);
        jw_knumber(w, "cn_alpha", c->cn_alpha);
        jw_knumber(w, "cp", aerod_len(r, c->cp));
        jw_knumber(w, "cp_calibers", c->cp_calibers);
        if (c->kind == AERO_COMP_TRANSITION || c->kind == AERO_COMP_BOATTAIL)
            jw_kint(w, "body_index", (long long)c->body_index);
        if (c->kind == AERO_COMP_FIN_SET) {
            jw_knumber(w, "interference_factor", c->interference);
            jw_knumber(w, "fin_fin_factor", c->fin_fin_factor);
        }
        jw_object_end(w);
    }
    jw_array_end(w);
    jw_object_end(w);
}

static void write_error(jw *w, const aerod_error *e)
{
    jw_object(w);
    jw_kstring(w, "code", e->code);
    jw_kstring(w, "message", e->message);
    jw_kstring(w, "pointer", e->pointer);
    if (e->rule)
        jw_kstring(w, "rule", e->rule);
    if (e->has_offset) {
        jw_kint(w, "line", (long long)e->line);
        jw_kint(w, "column", (long long)e->column);
    }
    jw_object_end(w);
}

void aerod_write_errors(jw *w, const aerod_errors *errs)
{
    jw_object(w);
    jw_key(w, "error");
    write_error(w, &errs->e[0]);
    jw_key(w, "errors");
    jw_array(w);
    for (size_t i = 0; i < errs->n; ++i)
        write_error(w, &errs->e[i]);
    jw_array_end(w);
    if (errs->total > errs->n)
        jw_kint(w, "errors_not_shown", (long long)(errs->total - errs->n));
    jw_object_end(w);
}
