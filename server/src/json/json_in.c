/* The request format (openapi.yaml, schemas/request.json), read strictly
 * into the core's analysis case: names and units only. Shape and types are
 * checked here; every limit and physical rule is the core's
 * (aero_case_prepare), which json_in's caller runs. */
#include "json/json_in.h"

#include "text/messages.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stddef.h>
#include <string.h>

#include "json/jw.h"
#include "mem/alloc.h"
#include "text/diag_text.h"
#include "json/json_in_drag.h"
#include "json/json_lex.h"
#include "json/json_walk.h"

#define N(a) (sizeof(a) / sizeof((a)[0]))

static const char *const NOSE_SHAPES[] = {
    "conical",      "tangent_ogive", "secant_ogive", "elliptical", "parabolic",
    "power_series", "haack",         "von_karman",   "lv_haack",
};
static const aero_nose_shape NOSE_SHAPE_VALUES[] = {
    AERO_NOSE_CONICAL,    AERO_NOSE_TANGENT_OGIVE, AERO_NOSE_SECANT_OGIVE,
    AERO_NOSE_ELLIPTICAL, AERO_NOSE_PARABOLIC,     AERO_NOSE_POWER_SERIES,
    AERO_NOSE_HAACK,      AERO_NOSE_VON_KARMAN,    AERO_NOSE_LV_HAACK,
};

static const char *const FINISHES[AERO_FINISH_COUNT] = {
    [AERO_FINISH_POLISHED] = "polished", [AERO_FINISH_SMOOTH_PAINT] = "smooth_paint",
    [AERO_FINISH_PAINT] = "paint",       [AERO_FINISH_UNFINISHED] = "unfinished",
    [AERO_FINISH_ROUGH] = "rough",
};

bool aerod_read_length(walk *w, const cJSON *item, const char *key, bool required,
                       const aerod_unit *u, double *out)
{
    double v;
    if (!walk_real(w, item, key, required, &v))
        return false;
    *out = aerod_si(u, AEROD_Q_LENGTH, v);
    return true;
}

static void read_nose(walk *w, const cJSON *obj, const aerod_unit *u, aero_nose *n)
{
    static const char *const K[] = {"shape", "shape_parameter", "length", "diameter"};
    const cJSON *f[N(K)];
    if (!walk_object(w, obj, K, N(K), f))
        return;
    size_t shape;
    if (walk_enum(w, f[0], "shape", true, NOSE_SHAPES, N(NOSE_SHAPES), &shape))
        n->shape = NOSE_SHAPE_VALUES[shape];
    n->has_shape_parameter = walk_real(w, f[1], "shape_parameter", false, &n->shape_parameter);
    aerod_read_length(w, f[2], "length", true, u, &n->length);
    aerod_read_length(w, f[3], "diameter", true, u, &n->diameter);
}

static void read_body(walk *w, const cJSON *obj, const aerod_unit *u, aero_body *b)
{
    static const char *const K[] = {"type",         "length", "diameter",        "fore_diameter",
                                    "aft_diameter", "shape",  "shape_parameter", "clipped"};
    static const char *const TYPES[] = {"tube", "transition"};
    const cJSON *f[N(K)];
    if (!walk_object(w, obj, K, N(K), f))
        return;
    size_t type;
    if (!walk_enum(w, f[0], "type", true, TYPES, N(TYPES), &type))
        return;
    aerod_read_length(w, f[1], "length", true, u, &b->length);
    bool tube = type == 0;
    b->type = tube ? AERO_BODY_TUBE : AERO_BODY_TRANSITION;
    /* A tube has one diameter, a transition two and a profile: the other
     * keys are errors. */
    const char *extra[6] = {NULL, NULL, NULL, NULL, NULL, NULL};
    if (tube) {
        aerod_read_length(w, f[2], "diameter", true, u, &b->fore_diameter);
        b->aft_diameter = b->fore_diameter;
        extra[0] = f[3] ? "fore_diameter" : NULL;
        extra[1] = f[4] ? "aft_diameter" : NULL;
        extra[2] = f[5] ? "shape" : NULL;
        extra[3] = f[6] ? "shape_parameter" : NULL;
        extra[4] = f[7] ? "clipped" : NULL;
    } else {
        aerod_read_length(w, f[3], "fore_diameter", true, u, &b->fore_diameter);
        aerod_read_length(w, f[4], "aft_diameter", true, u, &b->aft_diameter);
        extra[0] = f[2] ? "diameter" : NULL;
        size_t shape;
        if (walk_enum(w, f[5], "shape", false, NOSE_SHAPES, N(NOSE_SHAPES), &shape))
            b->shape = NOSE_SHAPE_VALUES[shape];
        b->has_shape_parameter = walk_real(w, f[6], "shape_parameter", false, &b->shape_parameter);
        walk_bool(w, f[7], "clipped", false, &b->clipped);
    }
    for (size_t i = 0; i < 6; ++i) {
        if (!extra[i])
            continue;
        size_t saved = walk_push_key(w, extra[i]);
        walk_error(w, "unknown_field", AEROD_MSG_NOT_A_FIELD_OF_TYPE, TYPES[type]);
        walk_pop(w, saved);
    }
}

/* A free-form outline: 3 to AERO_MAX_FIN_POINTS points [x, y], lengths. */
static void read_points(walk *w, const cJSON *arr, const aerod_unit *u, aero_fin_set *fs)
{
    size_t saved = walk_push_key(w, "points");
    if (!cJSON_IsArray(arr)) {
        walk_error(w, "wrong_type", AEROD_MSG_POINTS_TYPE, walk_type_name(arr));
    } else {
        int size = cJSON_GetArraySize(arr);
        if (size < AERO_LIMIT_FIN_POINTS_MIN || size > AERO_MAX_FIN_POINTS) {
            walk_error(w, "out_of_range", AEROD_MSG_MUST_HOLD_TO_ENTRIES_GOT,
                       (size_t)AERO_LIMIT_FIN_POINTS_MIN, (size_t)AERO_MAX_FIN_POINTS, size);
        } else {
            size_t n = 0;
            for (const cJSON *it = arr->child; it; it = it->next, ++n) {
                size_t s2 = walk_push_index(w, n);
                if (!cJSON_IsArray(it) || cJSON_GetArraySize(it) != 2) {
                    walk_error(w, "wrong_type", AEROD_MSG_POINT_TYPE,
                               cJSON_IsArray(it) ? "an array of another length"
                                                 : walk_type_name(it));
                } else {
                    aerod_read_length(w, it->child, "0", true, u, &fs->points[n].x);
                    aerod_read_length(w, it->child->next, "1", true, u, &fs->points[n].y);
                }
                walk_pop(w, s2);
            }
            fs->n_points = n;
        }
    }
    walk_pop(w, saved);
}

/* A member the fin set's planform does not take. */
static void not_for_planform(walk *w, const cJSON *item, const char *key, const char *planform)
{
    if (!item)
        return;
    size_t saved = walk_push_key(w, key);
    walk_error(w, "unknown_field", AEROD_MSG_NOT_A_FIELD_OF_PLANFORM, planform);
    walk_pop(w, saved);
}

const char *const AEROD_FIN_SECTION_NAMES[AEROD_FIN_SECTION_COUNT] = {
    [AERO_FIN_SQUARE] = "square",
    [AERO_FIN_ROUNDED] = "rounded",
    [AERO_FIN_AIRFOIL] = "airfoil",
    [AERO_FIN_WEDGE] = "wedge",
    [AERO_FIN_DOUBLE_WEDGE] = "double_wedge"};
const char *const AEROD_PLANFORM_NAMES[AEROD_PLANFORM_COUNT] = {
    [AERO_PLANFORM_TRAPEZOIDAL] = "trapezoidal",
    [AERO_PLANFORM_ELLIPTICAL] = "elliptical",
    [AERO_PLANFORM_FREE_FORM] = "free_form"};

static void read_fin_set(walk *w, const cJSON *obj, const aerod_unit *u, aero_fin_set *fs)
{
    static const char *const K[] = {"count",         "root_chord",      "tip_chord", "span",
                                    "sweep_length",  "sweep_angle_deg", "thickness", "position",
                                    "cross_section", "planform",        "points"};
    enum { COUNT, ROOT, TIP, SPAN, SWEEP, ANGLE, THICKNESS, POSITION, SECTION, PLANFORM, POINTS };
    const char *const *SECTIONS = AEROD_FIN_SECTION_NAMES;
    const char *const *PLANFORMS = AEROD_PLANFORM_NAMES;
    const cJSON *f[N(K)];
    if (!walk_object(w, obj, K, N(K), f))
        return;
    long count;
    /* A count that could not be read stays a valid one, so the limits that
     * are still checked (limit_errors) do not report it a second time. */
    fs->count = walk_int(w, f[COUNT], "count", true, &count) ? (int)count : 1;
    size_t kind = 0; /* trapezoidal unless given */
    if (f[PLANFORM] &&
        !walk_enum(w, f[PLANFORM], "planform", true, PLANFORMS, AEROD_PLANFORM_COUNT, &kind))
        kind = AEROD_PLANFORM_COUNT; /* unreadable: its own fields are not judged */
    if (kind < AEROD_PLANFORM_COUNT)
        fs->planform = (aero_planform_kind)kind;
    switch (kind) {
    case 0: /* trapezoidal */
        aerod_read_length(w, f[ROOT], "root_chord", true, u, &fs->root_chord);
        aerod_read_length(w, f[TIP], "tip_chord", true, u, &fs->tip_chord);
        aerod_read_length(w, f[SPAN], "span", true, u, &fs->span);
        if (f[SWEEP] && f[ANGLE]) {
            size_t saved = walk_push_key(w, "sweep_angle_deg");
            walk_error(w, "conflicting_fields", AEROD_MSG_GIVE_SWEEP_LENGTH_OR_SWEEP);
            walk_pop(w, saved);
        } else if (f[ANGLE]) {
            double deg;
            fs->sweep_kind = AERO_SWEEP_ANGLE;
            if (walk_real(w, f[ANGLE], "sweep_angle_deg", true, &deg))
                fs->sweep = aerod_si(u, AEROD_Q_ANGLE, deg);
        } else {
            fs->sweep_kind = AERO_SWEEP_LENGTH;
            fs->sweep = 0.0; /* no sweep given: the tip LE is above the root LE */
            aerod_read_length(w, f[SWEEP], "sweep_length", false, u, &fs->sweep);
        }
        not_for_planform(w, f[POINTS], "points", PLANFORMS[kind]);
        break;
    case 1: /* elliptical: its tip is a point above the root's mid-chord */
        aerod_read_length(w, f[ROOT], "root_chord", true, u, &fs->root_chord);
        aerod_read_length(w, f[SPAN], "span", true, u, &fs->span);
        not_for_planform(w, f[TIP], "tip_chord", PLANFORMS[kind]);
        not_for_planform(w, f[SWEEP], "sweep_length", PLANFORMS[kind]);
        not_for_planform(w, f[ANGLE], "sweep_angle_deg", PLANFORMS[kind]);
        not_for_planform(w, f[POINTS], "points", PLANFORMS[kind]);
        break;
    case 2: /* free_form: the outline gives the chords, span and sweep */
        if (f[POINTS])
            read_points(w, f[POINTS], u, fs);
        else
            walk_missing(w, "points");
        not_for_planform(w, f[ROOT], "root_chord", PLANFORMS[kind]);
        not_for_planform(w, f[TIP], "tip_chord", PLANFORMS[kind]);
        not_for_planform(w, f[SPAN], "span", PLANFORMS[kind]);
        not_for_planform(w, f[SWEEP], "sweep_length", PLANFORMS[kind]);
        not_for_planform(w, f[ANGLE], "sweep_angle_deg", PLANFORMS[kind]);
        break;
    default: break;
    }
    fs->has_thickness = aerod_read_length(w, f[THICKNESS], "thickness", false, u, &fs->thickness);
    aerod_read_length(w, f[POSITION], "position", true, u, &fs->position);
    size_t sec = 0;
    fs->cross_section = AERO_FIN_SQUARE;
    if (walk_enum(w, f[SECTION], "cross_section", false, SECTIONS, AEROD_FIN_SECTION_COUNT, &sec))
        fs->cross_section = (aero_fin_section)sec;
}

static void read_mass(walk *w, const cJSON *obj, const aerod_unit *u, aero_mass *m)
{
    static const char *const K[] = {"cg", "cg_burnout", "mass", "pitch_inertia"};
    const cJSON *f[N(K)];
    if (!walk_object(w, obj, K, N(K), f))
        return;
    m->has_cg = aerod_read_length(w, f[0], "cg", false, u, &m->cg);
    m->has_cg_burnout = aerod_read_length(w, f[1], "cg_burnout", false, u, &m->cg_burnout);
    m->has_mass = walk_real(w, f[2], "mass", false, &m->mass);
    m->has_pitch_inertia = walk_real(w, f[3], "pitch_inertia", false, &m->pitch_inertia);
}

static void read_surface(walk *w, const cJSON *obj, const aerod_unit *u, aero_fittings *s)
{
    static const char *const K[] = {"finish", "roughness"};
    const cJSON *f[N(K)];
    if (!walk_object(w, obj, K, N(K), f))
        return;
    size_t fin;
    if (f[0] && f[1]) {
        size_t saved = walk_push_key(w, "roughness");
        walk_error(w, "conflicting_fields", AEROD_MSG_GIVE_FINISH_OR_ROUGHNESS_NOT);
        walk_pop(w, saved);
    } else if (walk_enum(w, f[0], "finish", false, FINISHES, N(FINISHES), &fin)) {
        s->has_finish = true;
        s->finish = (aero_finish)fin;
    } else if (f[1]) {
        s->has_roughness = aerod_read_length(w, f[1], "roughness", false, u, &s->roughness);
    }
}

/* The design's tolerances, lengths in the vehicle's unit (their limits
 * are the core's). */
static void read_tolerances(walk *w, const cJSON *obj, const aerod_unit *u, aero_tolerances *t)
{
    static const char *const K[] = {"cg", "fin_position", "fin_span", "fin_thickness"};
    const cJSON *f[N(K)];
    if (!walk_object(w, obj, K, N(K), f))
        return;
    aerod_read_length(w, f[0], "cg", false, u, &t->cg);
    aerod_read_length(w, f[1], "fin_position", false, u, &t->fin_position);
    aerod_read_length(w, f[2], "fin_span", false, u, &t->fin_span);
    aerod_read_length(w, f[3], "fin_thickness", false, u, &t->fin_thickness);
}

/* An array of components, each read by one function. */
typedef void (*item_reader)(walk *, const cJSON *, const aerod_unit *, void *item);

static size_t read_list(walk *w, const cJSON *arr, const char *key, size_t min, size_t max,
                        const aerod_unit *u, item_reader rd, void *items, size_t item_size)
{
    size_t saved = walk_push_key(w, key);
    size_t n = 0;
    if (!cJSON_IsArray(arr)) {
        walk_error(w, "wrong_type", AEROD_MSG_MUST_BE_AN_ARRAY_GOT, walk_type_name(arr));
    } else {
        int size = cJSON_GetArraySize(arr);
        if ((size_t)size < min || (size_t)size > max) {
            walk_error(w, "out_of_range", AEROD_MSG_MUST_HOLD_TO_ENTRIES_GOT, min, max, size);
        } else {
            for (const cJSON *it = arr->child; it; it = it->next, ++n) {
                size_t s2 = walk_push_index(w, n);
                rd(w, it, u, (char *)items + n * item_size);
                walk_pop(w, s2);
            }
        }
    }
    walk_pop(w, saved);
    return n;
}

static void rd_body(walk *w, const cJSON *o, const aerod_unit *u, void *it)
{
    read_body(w, o, u, it);
}
static void rd_fins(walk *w, const cJSON *o, const aerod_unit *u, void *it)
{
    read_fin_set(w, o, u, it);
}

/* An object member read by one function, under its key. */
#define MEMBER(w, item, key, call)                  \
    do {                                            \
        if (item) {                                 \
            size_t saved_ = walk_push_key(w, key);  \
            call;                                   \
            walk_pop(w, saved_);                    \
        }                                           \
    } while (0)

/* The vehicle's fields, in the order read_vehicle reads them. */
static const char *const VEHICLE_KEYS[] = {
    "name", "units",   "reference_diameter",   "nose",       "body",         "fin_sets",
    "mass", "surface", "nozzle_exit_diameter", "launch_lug", "rail_buttons", "tolerances"};

static void read_vehicle(walk *w, const cJSON *obj, aerod_request *r)
{
    const char *const *K = VEHICLE_KEYS;
    static const char *const UNITS[] = {"m", "cm", "mm", "in", "ft"};
    const cJSON *f[N(VEHICLE_KEYS)];
    if (!walk_object(w, obj, K, N(VEHICLE_KEYS), f))
        return;
    aero_vehicle *v = &r->c.vehicle;
    aero_fittings *fit = &r->c.fittings;
    const char *name;
    if (walk_string(w, f[0], "name", false, AEROD_MAX_NAME, &name))
        snprintf(r->name, sizeof r->name, "%s", name);
    /* Every length is in units, which must be given: a length without its
     * unit is a guess. Absent or invalid, the lengths are still read (in
     * metres) for their shape and type, but not judged against the limits
     * of a unit (has_unit). */
    size_t unit;
    r->unit = aerod_unit_default();
    if (!f[1]) {
        walk_missing_because(w, "units", AEROD_MSG_UNITS_REQUIRED);
    } else if (walk_enum_hint(w, f[1], "units", true, UNITS, N(UNITS), &unit, aerod_unit_suggest)) {
        r->unit = aerod_unit_find(UNITS[unit]);
        r->has_unit = true;
    }
    const aerod_unit *u = r->unit;
    v->has_reference_diameter = aerod_read_length(w, f[2], "reference_diameter", false, u,
                                                  &v->reference_diameter);
    if (f[3]) {
        size_t saved = walk_push_key(w, "nose");
        read_nose(w, f[3], u, &v->nose);
        walk_pop(w, saved);
    } else {
        walk_missing(w, "nose");
    }
    if (f[4])
        v->n_body = read_list(w, f[4], "body", 1, AERO_MAX_BODY, u, rd_body, v->body,
                              sizeof v->body[0]);
    else
        walk_missing(w, "body");
    /* Without fin_sets (or with none) the vehicle is a body alone. */
    if (f[5])
        v->n_fin_sets = read_list(w, f[5], "fin_sets", 0, AERO_MAX_FIN_SETS, u, rd_fins,
                                  v->fin_sets, sizeof v->fin_sets[0]);
    MEMBER(w, f[6], "mass", read_mass(w, f[6], u, &v->mass));
    MEMBER(w, f[7], "surface", read_surface(w, f[7], u, fit));
    fit->has_nozzle = aerod_read_length(w, f[8], "nozzle_exit_diameter", false, u,
                                        &fit->nozzle_exit_diameter);
    MEMBER(w, f[9], "launch_lug", aerod_read_launch_lug(w, f[9], u, fit));
    MEMBER(w, f[10], "rail_buttons", aerod_read_rail_buttons(w, f[10], u, fit));
    MEMBER(w, f[11], "tolerances", read_tolerances(w, f[11], u, &r->c.tolerances));
}

/* A sweep: a list of numbers, or a range {from, to, step} within [lo, hi]
 * (the core's limits: the reader needs them to expand a range). */
static size_t read_sweep(walk *w, const cJSON *item, const char *key, double lo, double hi,
                         size_t limit, double *out)
{
    if (limit > AEROD_MAX_POINTS)   /* out holds AEROD_MAX_POINTS */
        limit = AEROD_MAX_POINTS;
    size_t saved = walk_push_key(w, key);
    size_t n = 0;
    if (cJSON_IsArray(item)) {
        int size = cJSON_GetArraySize(item);
        if (size < 1 || (size_t)size > limit) {
            walk_error(w, size < 1 ? "out_of_range" : "too_many_points",
                       AEROD_MSG_MUST_HOLD_TO_VALUES_GOT, limit, size);
        } else {
            for (const cJSON *it = item->child; it; it = it->next, ++n) {
                char idx[24];
                jw_indexed(idx, sizeof idx, "", n, "");
                walk_real(w, it, idx, true, &out[n]);
            }
        }
    } else if (cJSON_IsObject(item)) {
        static const char *const K[] = {"from", "to", "step"};
        const cJSON *f[N(K)];
        double from = 0, to = 0, step = 0;
        walk_object(w, item, K, N(K), f);
        bool ok = walk_number(w, f[0], "from", true, lo, hi, &from);
        ok &= walk_number(w, f[1], "to", true, lo, hi, &to);
        ok &= walk_number(w, f[2], "step", true, 0.0, hi - lo, &step);
        if (ok && !(step > 0.0)) {
            size_t s2 = walk_push_key(w, "step");
            walk_error(w, "out_of_range", AEROD_MSG_MUST_BE_GREATER_THAN_ZERO);
            walk_pop(w, s2);
        } else if (ok && to < from) {
            size_t s2 = walk_push_key(w, "to");
            walk_error(w, "out_of_range", AEROD_MSG_MUST_NOT_BE_LESS_THAN, from);
            walk_pop(w, s2);
        } else if (ok) {
            /* The end point counts when it is a whole number of steps away,
             * to rounding: 0.1 .. 2.0 by 0.1 is 20 points. */
            double count = floor((to - from) / step + 1e-9) + 1.0;
            if (count > (double)limit) {
                walk_error(w, "too_many_points", AEROD_MSG_THE_RANGE_GIVES_POINTS_AT, count, limit);
            } else {
                n = (size_t)count;
                for (size_t i = 0; i < n; ++i)
                    out[i] = fmin(from + step * (double)i, to);
            }
        }
    } else {
        walk_error(w, "wrong_type", AEROD_MSG_SWEEP_TYPE, walk_type_name(item));
    }
    walk_pop(w, saved);
    return n;
}

static void read_conditions(walk *w, const cJSON *obj, const aerod_api_limits *lim,
                            aerod_request *r)
{
    static const char *const K[] = {"mach",
                                    "alpha_deg",
                                    "altitude",
                                    "power",
                                    "alpha_mach",
                                    "drag_calibration",
                                    "transition_reynolds",
                                    "extended_variant",
                                    "excrescence_allowance"};
    static const char *const POWER[] = {"off", "on"};
    static const char *const VARIANTS[] = {"corrected", "paper"};
    const cJSON *f[N(K)];
    if (!walk_object(w, obj, K, N(K), f))
        return;
    aero_conditions *c = &r->c.conditions;
    if (f[0]) {
        c->n_mach = read_sweep(w, f[0], "mach", 0.0, AERO_LIMIT_MACH, lim->max_mach_points,
                               r->mach);
        c->mach = r->mach;
    }
    if (f[1]) {
        c->n_alpha = read_sweep(w, f[1], "alpha_deg", -AERO_LIMIT_ALPHA_DEG, AERO_LIMIT_ALPHA_DEG,
                                lim->max_alpha_points, r->alpha);
        for (size_t i = 0; i < c->n_alpha; ++i)
            r->alpha[i] = aerod_si(r->unit, AEROD_Q_ANGLE, r->alpha[i]);
        c->alpha = r->alpha;
    }
    walk_real(w, f[2], "altitude", false, &c->altitude);
    size_t p;
    if (walk_enum(w, f[3], "power", false, POWER, N(POWER), &p))
        c->power = p ? AERO_POWER_ON : AERO_POWER_OFF;
    walk_real(w, f[4], "alpha_mach", false, &c->alpha_mach);
    MEMBER(w, f[5], "drag_calibration", aerod_read_drag_calibration(w, f[5], c));
    c->has_transition_reynolds = walk_real(w, f[6], "transition_reynolds", false,
                                           &c->transition_reynolds);
    c->has_excrescence_allowance = walk_real(w, f[8], "excrescence_allowance", false,
                                             &c->excrescence_allowance);
    size_t variant;
    if (walk_enum(w, f[7], "extended_variant", false, VARIANTS, N(VARIANTS), &variant))
        c->variant = variant ? AERO_VARIANT_PAPER : AERO_VARIANT_CORRECTED;
}

static void read_launch(walk *w, const cJSON *obj, aero_flight *fl)
{
    static const char *const K[] = {"wind_speed", "rail_exit_speed", "gust_speed"};
    const cJSON *f[N(K)];
    if (!walk_object(w, obj, K, N(K), f))
        return;
    fl->has_wind_speed = walk_real(w, f[0], "wind_speed", false, &fl->wind_speed);
    fl->has_rail_exit_speed = walk_real(w, f[1], "rail_exit_speed", false, &fl->rail_exit_speed);
    /* U of equ. 3.2 when a gust is stronger than the mean wind. */
    fl->has_gust_speed = walk_real(w, f[2], "gust_speed", false, &fl->gust_speed);
}

static void read_cg_positions(walk *w, const cJSON *arr, const aerod_unit *u, aero_flight *fl)
{
    size_t saved = walk_push_key(w, "cg_positions");
    if (!cJSON_IsArray(arr)) {
        walk_error(w, "wrong_type", AEROD_MSG_CG_POSITIONS_TYPE, walk_type_name(arr));
    } else {
        int size = cJSON_GetArraySize(arr);
        if (size < 1 || size > AERO_MAX_CG_POSITIONS) {
            walk_error(w, "out_of_range", AEROD_MSG_MUST_HOLD_TO_POSITIONS_GOT,
                       AERO_MAX_CG_POSITIONS, size);
        } else {
            size_t n = 0;
            for (const cJSON *it = arr->child; it; it = it->next, ++n) {
                char idx[24];
                jw_indexed(idx, sizeof idx, "", n, "");
                aerod_read_length(w, it, idx, true, u, &fl->cg_positions[n]);
            }
            fl->n_cg_positions = n;
        }
    }
    walk_pop(w, saved);
}

/* The flight the stability verdict is for, and its thresholds. */
static void read_flight(walk *w, const cJSON *obj, aerod_request *r)
{
    static const char *const K[] = {"profile",
                                    "stage",
                                    "peak_mach",
                                    "peak_altitude",
                                    "cg_positions",
                                    "min_margin_calibers",
                                    "recommended_margin_calibers",
                                    "weathercock_calibers",
                                    "slender_calibers",
                                    "gust_limit_deg",
                                    "damping_speed",
                                    "verdict_margin"};
    static const char *const PROFILES[] = {"calm", "windy", "jetstream", "transonic"};
    static const char *const MARGINS[] = {"worst_case", "nominal"};
    const cJSON *f[N(K)];
    if (!walk_object(w, obj, K, N(K), f))
        return;
    aero_flight *fl = &r->c.flight;
    aero_stability_limits *l = &r->c.limits;
    size_t p;
    if (walk_enum(w, f[0], "profile", false, PROFILES, N(PROFILES), &p)) {
        fl->has_profile = true;
        fl->profile = (aero_profile)p;
    }
    long stage;
    if (walk_int(w, f[1], "stage", false, &stage))
        fl->stage = (int)stage;
    fl->has_peak_mach = walk_real(w, f[2], "peak_mach", false, &fl->peak_mach);
    fl->has_peak_altitude = walk_real(w, f[3], "peak_altitude", false, &fl->peak_altitude);
    if (f[4])
        read_cg_positions(w, f[4], r->unit, fl);
    walk_real(w, f[5], "min_margin_calibers", false, &l->min_margin);
    l->has_recommended_margin = walk_real(w, f[6], "recommended_margin_calibers", false,
                                          &l->recommended_margin);
    walk_real(w, f[7], "weathercock_calibers", false, &l->weathercock);
    walk_real(w, f[8], "slender_calibers", false, &l->slender_calibers);
    walk_real(w, f[9], "gust_limit_deg", false, &l->gust_limit_deg);
    fl->has_damping_speed = walk_real(w, f[10], "damping_speed", false, &fl->damping_speed);
    size_t margin;
    if (walk_enum(w, f[11], "verdict_margin", false, MARGINS, N(MARGINS), &margin))
        l->nominal_margin = margin == 1;
}

/* With shape or type errors the core cannot take the case, but the limits of
 * what was read are still worth reporting in the same reply. Without a valid
 * unit a length's limit cannot be judged (a millimetre figure read as metres
 * breaks the metre limits): those are left out, the unit's own error says
 * what to fix. */
static void limit_errors(const aerod_request *req, aerod_errors *errs)
{
    aero_diag store[AEROD_MAX_ERRORS];
    aero_diags sink = aero_diags_over(store, AEROD_MAX_ERRORS);
    aero_case_check_limits(&req->c, &sink);
    for (size_t i = 0; i < sink.n; ++i)
        if (req->has_unit || !aerod_diag_unit_dependent(&store[i]))
            aerod_diag_error(&store[i], req->unit, errs);
    errs->total += sink.dropped;
}

/* "include": the reply's blocks, a list of their names; "min_severity":
 * the least severity of the warnings returned. */
static void read_view(walk *w, const cJSON *include, const cJSON *min_severity, aerod_view *v)
{
    static const char *const SEVERITIES[] = {"info", "warning", "error"};
    static const aero_severity SEVERITY[] = {AERO_INFO, AERO_WARNING, AERO_ERROR};
    size_t s;
    if (walk_enum(w, min_severity, "min_severity", false, SEVERITIES, N(SEVERITIES), &s)) {
        v->has_min_severity = true;
        v->min_severity = SEVERITY[s];
    }
    if (!include)
        return;
    size_t saved = walk_push_key(w, "include");
    if (!cJSON_IsArray(include)) {
        walk_error(w, "wrong_type", AEROD_MSG_MUST_BE_AN_ARRAY_GOT, walk_type_name(include));
    } else if (cJSON_GetArraySize(include) == 0) {
        walk_error(w, "out_of_range", AEROD_MSG_INCLUDE_EMPTY);
    } else {
        v->has_blocks = true;
        size_t i = 0;
        for (const cJSON *e = include->child; e; e = e->next, i++) {
            size_t at = walk_push_index(w, i);
            unsigned b = cJSON_IsString(e)
                             ? aerod_block_find(e->valuestring, strlen(e->valuestring))
                             : 0;
            if (!cJSON_IsString(e))
                walk_error(w, "wrong_type", AEROD_MSG_MUST_BE_A_STRING_GOT, walk_type_name(e));
            else if (b == 0)
                walk_error(w, "invalid_value", AEROD_MSG_MUST_BE_ONE_OF, AEROD_BLOCK_NAMES);
            else if (v->blocks & b)
                walk_error(w, "invalid_value", AEROD_MSG_INCLUDE_TWICE);
            v->blocks |= b;
            walk_pop(w, at);
        }
    }
    walk_pop(w, saved);
}

/* A request that is a vehicle itself: an object without "vehicle" but with
 * a field of the vehicle at its top level. */
static bool is_bare_vehicle(const cJSON *root)
{
    if (!cJSON_IsObject(root) || cJSON_GetObjectItemCaseSensitive(root, "vehicle"))
        return false;
    for (const cJSON *m = root->child; m; m = m->next)
        for (size_t i = 0; i < N(VEHICLE_KEYS); ++i)
            if (strcmp(m->string, VEHICLE_KEYS[i]) == 0)
                return true;
    return false;
}

bool aerod_parse_request(const char *text, size_t len, const aerod_api_limits *limits,
                         aerod_request *req, aerod_errors *errs)
{
    /* The case is set whole by aero_case_defaults, and the sweeps are
     * written before they are read (read_sweep fills what n_mach and n_alpha
     * count): of 28 kB, only what lies between them is zeroed. */
    memset((char *)req + offsetof(aerod_request, unit), 0,
           offsetof(aerod_request, mach) - offsetof(aerod_request, unit));
    errs->n = errs->total = 0;
    req->unit = aerod_unit_default();
    aero_case_defaults(&req->c);

    size_t at = 0;
    const char *lex = aerod_json_lex_check(text, len, &at);
    if (lex) {
        aerod_errors_add_json(errs, text, len, at, lex);
        return false;
    }
    const char *end = NULL;
    unsigned long failed = aerod_alloc_now().failures;
    aerod_json_arena_begin(len);
    cJSON *root = cJSON_ParseWithLengthOpts(text, len + 1, &end, 1);
    /* cJSON answers NULL for a node it could not allocate too: that is no
     * fault of the request's. */
    if (!root && aerod_alloc_now().failures != failed) {
        aerod_json_arena_end();
        aerod_errors_add(errs, "out_of_memory", NULL, "", AEROD_MSG_OUT_OF_MEMORY);
        return false;
    }
    if (!root) {
        aerod_json_arena_end();
        size_t off = end && end >= text ? (size_t)(end - text) : 0;
        aerod_errors_add_json(errs, text, len, off, "malformed JSON");
        return false;
    }
    walk w;
    walk_init(&w, errs);
    static const char *const K[] = {"vehicle", "conditions", "launch",      "flight",
                                    "import",  "include",    "min_severity"};
    const cJSON *f[N(K)];
    if (is_bare_vehicle(root)) {
        /* One error that says what is wrong, not one per vehicle field. */
        walk_missing_because(&w, "vehicle", AEROD_MSG_VEHICLE_NOT_WRAPPED);
    } else if (walk_object(&w, root, K, N(K), f)) {
        /* What `aerod import` wrote about the design: carried, not read. */
        if (f[4] && !cJSON_IsObject(f[4])) {
            size_t saved = walk_push_key(&w, "import");
            walk_error(&w, "wrong_type", AEROD_MSG_MUST_BE_AN_OBJECT_GOT, walk_type_name(f[4]));
            walk_pop(&w, saved);
        }
        if (f[0]) {
            size_t saved = walk_push_key(&w, "vehicle");
            read_vehicle(&w, f[0], req);
            walk_pop(&w, saved);
        } else {
            walk_missing(&w, "vehicle");
        }
        MEMBER(&w, f[1], "conditions", read_conditions(&w, f[1], limits, req));
        MEMBER(&w, f[2], "launch", read_launch(&w, f[2], &req->c.flight));
        /* after the vehicle: cg_positions are in its unit */
        MEMBER(&w, f[3], "flight", read_flight(&w, f[3], req));
        read_view(&w, f[5], f[6], &req->view);
    }
    cJSON_Delete(root);
    aerod_json_arena_end();
    if (errs->total)
        limit_errors(req, errs);
    return errs->total == 0;
}
