/* The extended method's vehicle-dependent quantities (planform coefficients,
 * fin models, interference factors) and its vehicle-level applicability. */
#include <math.h>
#include <string.h>

#include "aero/extended.h"
#include "ext_fins.h"
#include "tables.h"

#define PI 3.14159265358979323846

/* Tangent-ogive nose planform coefficient C_Pf = S_P / (d L_N), equ. 3.19,
 * with F of equ. 3.20 (ESDU 77028 A4.3, table 8.1). */
static double ogive_f(double fineness) { return 0.5 * (4.0 * fineness * fineness - 1.0); }

double aero_tangent_ogive_cpf(double fineness)
{
    double F = ogive_f(fineness), r = sqrt(2.0 * F + 1.0);
    return 0.5 * ((F + 1.0) * (F + 1.0) / r * asin(r / (F + 1.0)) - F);
}

/* Its centroid-of-planform coefficient C_cf = 2 X_p / L_N, equ. 3.30 (ESDU 77028 A5.3). */
double aero_tangent_ogive_ccf(double fineness)
{
    double F = ogive_f(fineness), r = sqrt(2.0 * F + 1.0);
    return ((F + 1.0) * (F + 1.0) / r * asin(r / (F + 1.0)) -
            2.0 / (2.0 * F + 1.0) * (F * F + F + 1.0 / 3.0)) /
           aero_tangent_ogive_cpf(fineness);
}

static void range(aero_notes *notes, aero_note_code code, aero_part part, size_t index,
                  aero_field field, const char *source, const char *param, double value,
                  double lo, double hi)
{
    if (value < lo || value > hi)
        aero_notes_put(notes, code, AERO_WARNING, part, index, field, source, param, value, lo, hi);
}

/* Body: planform coefficients 3.18-3.31 with C_Pa = C_ca = 1 (the ESDU sheets
 * treat the boat-tail as cylinder, then correct for it). */
static void body_terms(const aero_vehicle *v, const aero_geometry *g, aero_extended_setup *s)
{
    const aero_nose *n = &v->nose;
    double L = s->length, LN = n->length;
    double LT = s->has_boattail ? v->body[s->boattail_body].length : 0.0;
    double Lm = L - LN - LT;
    if (s->nose_tangent_ogive) {
        s->c_pf = aero_tangent_ogive_cpf(s->nose_fineness);
        s->c_cf = aero_tangent_ogive_ccf(s->nose_fineness);
    } else {
        /* the definitions: C_P = S_P / (d L), C_C = 2 X_p / L (nomenclature) */
        s->c_pf = g->nose.planform_area / (n->diameter * LN);
        s->c_cf = 2.0 * g->nose.planform_centroid / LN;
    }
    s->c_pl = s->c_pf * LN / L + (Lm + LT) / L;   /* 3.21 */
    double a = LN / L, m = Lm / L, t = LT / L;
    s->c_cl = (s->c_pf * s->c_cf * a * a + m * m + 2.0 * m * a + 2.0 * t - t * t) / s->c_pl; /* 3.31 */
    s->crossflow_cp = 0.5 * L * s->c_cl;   /* 3.28 */
}

static void boattail_terms(const aero_vehicle *v, const aero_geometry *g, aero_extended_setup *s,
                           aero_notes *notes)
{
    s->has_boattail = g->has_boattail;
    s->boattail_body = g->boattail_index;
    if (!s->has_boattail)
        return;
    const aero_body *b = &v->body[g->boattail_index];
    s->boattail_lt_d = b->length / b->fore_diameter;
    s->boattail_ratio = b->aft_diameter / b->fore_diameter;
    s->boattail_cp = aero_barrowman_transition(v, g, g->boattail_index, AERO_COMP_BOATTAIL, 0).cp;
    s->boattail_cdc = -s->boattail_lt_d * (1.0 - s->boattail_ratio);   /* 5.6 */
    const char *src = "ESDU 87033";
    size_t i = g->boattail_index;
    double slope = g->boattail_half_angle * 180.0 / PI;
    range(notes, AERO_NOTE_BOATTAIL_LENGTH, AERO_PART_BODY, i, AERO_FIELD_LENGTH, src,
          "L_T/d", s->boattail_lt_d, 0.5, 1.9);
    range(notes, AERO_NOTE_BOATTAIL_RATIO, AERO_PART_BODY, i, AERO_FIELD_AFT_DIAMETER, src,
          "d_R/d", s->boattail_ratio, 0.6, 0.91);
    range(notes, AERO_NOTE_BOATTAIL_SLOPE, AERO_PART_BODY, i, AERO_FIELD_LENGTH, src,
          "half_angle_deg", slope, 2.5, 10.0);
    if (slope > 10.0)
        aero_notes_put(notes, AERO_NOTE_BOATTAIL_SEPARATION, AERO_WARNING, AERO_PART_BODY, i,
             AERO_FIELD_LENGTH, src, "half_angle_deg", slope, 0.0, 10.0);
}

static void transition_terms(const aero_vehicle *v, const aero_geometry *g,
                             aero_extended_setup *s, aero_notes *notes)
{
    s->n_transitions = 0;
    for (size_t i = 0; i < v->n_body; ++i) {
        if (v->body[i].type != AERO_BODY_TRANSITION || (g->has_boattail && i == g->boattail_index))
            continue;
        size_t k = s->n_transitions++;
        s->transition_body[k] = i;
        s->transition[k] = aero_barrowman_transition(v, g, i, AERO_COMP_TRANSITION, k);
        aero_notes_put(notes, AERO_NOTE_TRANSITION_BARROWMAN, AERO_INFO, AERO_PART_BODY, i,
             AERO_FIELD_NONE, NULL, NULL, 0, 0, 0);
    }
}

/* The Aspire planform, within the stated tolerances, with an unswept
 * trailing edge as the ESDU fin sheets require. */
static bool is_aspire(const aero_fin_set *f, const aero_fin_geometry *fg)
{
    double te = atan2(fg->sweep_length + f->tip_chord - f->root_chord, f->span) * 180.0 / PI;
    return fabs(fg->aspect_ratio - AERO_ASPIRE_ASPECT_RATIO) <=
               AERO_ASPIRE_AR_TOLERANCE * AERO_ASPIRE_ASPECT_RATIO &&
           fabs(fg->taper_ratio - AERO_ASPIRE_TAPER_RATIO) <= AERO_ASPIRE_TAPER_TOLERANCE &&
           fabs(te) <= AERO_ASPIRE_TE_SWEEP_DEG;
}

static void fin_terms(const aero_vehicle *v, const aero_geometry *g, aero_extended_setup *s,
                      aero_notes *notes)
{
    s->n_fin_sets = v->n_fin_sets;
    for (size_t i = 0; i < v->n_fin_sets; ++i) {
        const aero_fin_set *f = &v->fin_sets[i];
        const aero_fin_geometry *fg = &g->fin_sets[i];
        aero_ext_fin *e = &s->fins[i];
        aero_lookup_ctx c = {notes, AERO_PART_FIN_SET, i, AERO_FIELD_SPAN, -1.0, false, 0.0};
        double cr = f->root_chord, ct = f->tip_chord, sp = f->span, xr = fg->sweep_length;
        e->model = is_aspire(f, fg) ? AERO_FIN_MODEL_ASPIRE : AERO_FIN_MODEL_GENERAL;
        e->count = f->count;
        e->area_ratio = 2.0 * fg->planform_area / s->area;                          /* 3.35 */
        e->roll_factor = f->count / 4.0 * aero_fin_fin_factor(f->count);
        e->radius = fg->body_radius;
        e->r_over_sr = e->radius / (sp + e->radius);
        e->k_tb = aero_ext_k_tb(e->r_over_sr, &c);                                  /* 3.40 */
        e->k_sum = (1.0 + e->r_over_sr) * (1.0 + e->r_over_sr);                     /* 3.41 */
        e->tan_le = xr / sp;
        double q = fmax(cr / sp - e->tan_le, 0.0);
        e->mach_star = sqrt(q * q + 1.0);                                           /* 3.43 */
        e->afterbody = fmax(s->length - fg->x_root_te, 0.0);
        e->root_chord = cr;
        e->x_le = f->position;
        e->aspect_ratio = fg->aspect_ratio;
        e->taper = fg->taper_ratio;
        e->cos_mid = sp / fg->mid_chord_length;
        e->cp_sub = (aero_barrowman_fin_set(v, g, i).cp - f->position) / cr;        /* 3.13 */
        e->cp_centroid = (xr * (cr + 2.0 * ct) + cr * cr + cr * ct + ct * ct) / (3.0 * (cr + ct)) / cr;
        e->tip_loss = ct * ct / (4.0 * fg->planform_area);
        aero_notes_put(notes, e->model == AERO_FIN_MODEL_ASPIRE ? AERO_NOTE_FIN_MODEL_ASPIRE
                                                      : AERO_NOTE_FIN_MODEL_GENERAL,
             AERO_INFO, AERO_PART_FIN_SET, i, AERO_FIELD_NONE, NULL, "aspect_ratio",
             fg->aspect_ratio, AERO_ASPIRE_ASPECT_RATIO, fg->taper_ratio);
        if (f->count <= 2)
            aero_notes_put(notes, AERO_NOTE_FINS_ROLL_DEPENDENT, AERO_WARNING, AERO_PART_FIN_SET, i,
                 AERO_FIELD_COUNT, NULL, "count", f->count, 3, 8);
        else if (f->count >= 5)
            aero_notes_put(notes, AERO_NOTE_FIN_FIN_INTERFERENCE, AERO_INFO, AERO_PART_FIN_SET, i,
                 AERO_FIELD_COUNT, NULL, "count", f->count, aero_fin_fin_factor(f->count), 0);
    }
}

aero_status aero_extended_prepare(const aero_vehicle *v, const aero_geometry *g,
                                  double altitude, double alpha_mach,
                                  aero_extended_setup *s, aero_notes *notes)
{
    if (!v || !g || !s || !(alpha_mach >= 0.0 && alpha_mach <= 0.5))
        return AERO_E_ARG;
    size_t n_issues;
    if (aero_validate(v, NULL, 0, &n_issues) != AERO_OK)
        return AERO_E_INVALID;
    memset(s, 0, sizeof *s);
    aero_status st = aero_atmosphere(altitude, &s->air);
    if (st != AERO_OK)
        return st;
    s->alpha_mach = alpha_mach;
    s->length = g->length;
    s->d = g->reference_diameter;
    s->area = g->reference_area;
    const aero_nose *n = &v->nose;
    s->nose_fineness = n->length / n->diameter;
    s->nose_tangent_ogive = n->shape == AERO_NOSE_TANGENT_OGIVE;
    s->nose_barrowman_cp = aero_barrowman_nose(n, g).cp;
    s->nose_area_ratio = (n->diameter / s->d) * (n->diameter / s->d);

    boattail_terms(v, g, s, notes);
    body_terms(v, g, s);
    transition_terms(v, g, s, notes);
    fin_terms(v, g, s, notes);

    /* Section 8's ranges of the body sheets. */
    double cyl = (s->length - n->length) / s->d;
    range(notes, AERO_NOTE_NOSE_FINENESS, AERO_PART_NOSE, 0, AERO_FIELD_LENGTH, "ESDU 89008",
          "L_N/d", s->nose_fineness, 1.5, 7.0);
    range(notes, AERO_NOTE_NOSE_FINENESS, AERO_PART_NOSE, 0, AERO_FIELD_LENGTH, "ESDU 89014",
          "L_N/d", s->nose_fineness, 0.75, 6.28);
    range(notes, AERO_NOTE_BODY_LENGTH, AERO_PART_VEHICLE, 0, AERO_FIELD_BODY, "ESDU 89008",
          "cylinder length / d", cyl, 10.0, 20.0);
    range(notes, AERO_NOTE_VEHICLE_LENGTH, AERO_PART_VEHICLE, 0, AERO_FIELD_BODY, "ESDU 89014",
          "L/d", s->length / s->d, 6.0, 22.3);
    if (!s->nose_tangent_ogive)
        aero_notes_put(notes, AERO_NOTE_NOSE_NOT_TANGENT_OGIVE, AERO_WARNING, AERO_PART_NOSE, 0,
             AERO_FIELD_NONE, "ESDU 89008/89009", NULL, 0, 0, 0);
    aero_notes_put(notes, AERO_NOTE_VISCOUS_TURBULENT, AERO_INFO, AERO_PART_VEHICLE, 0, AERO_FIELD_NONE,
         "ESDU 89008", NULL, 0, 0, 0);
    return AERO_OK;
}
