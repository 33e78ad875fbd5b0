/* The forebody: the nose and the cylinder it sits on, as ESDU 89008/89009
 * see it. Barrowman's nose term (3.7, 3.12), the extended method's forebody
 * CN_alpha and CP vs Mach, and the nose's drag terms. */
#include <math.h>

#include "aero/constants.h"
#include "components/components.h"
#include "components/drag_laws.h"
#include "data/tables.h"

/* Nose: CN_alpha = 2 (equ. 3.7), scaled by base area over reference area when
 * the reference diameter is not the nose's. CP: 0.466 L_N for the tangent ogive
 * (equ. 3.12); for every other shape Barrowman's volume formula
 * X = L_N - V / A_base, which is 2/3 L_N for the cone. */
aero_component_result aeroi_nose_barrowman(const aero_nose *n, const aero_geometry *g)
{
    double dr = n->diameter / g->reference_diameter;
    double a_base = 0.25 * AERO_PI * n->diameter * n->diameter;
    double cp = n->shape == AERO_NOSE_TANGENT_OGIVE ? 0.466 * n->length
                                                    : n->length - g->nose.volume / a_base;
    aero_component_result c = {
        AERO_COMP_NOSE, 0, 0, 2.0 * dr * dr, cp, cp / g->reference_diameter, 1.0, 1.0};
    return c;
}

void aeroi_forebody_prepare(const aero_vehicle *v, const aero_geometry *g, aero_extended_setup *s)
{
    const aero_nose *n = &v->nose;
    s->nose_fineness = n->length / n->diameter;
    s->nose_diameter = n->diameter;
    s->nose_tangent_ogive = n->shape == AERO_NOSE_TANGENT_OGIVE;
    s->nose_barrowman_cp = aeroi_nose_barrowman(n, g).cp;
    s->nose_area_ratio = (n->diameter / s->d) * (n->diameter / s->d);
    s->nose_cp_mach0 = aeroi_lookup2_value(&AEROI_T_FOREBODY_CP, 0.0, s->nose_fineness);
    const aeroi_table2 *na = &AEROI_T_FOREBODY_CNA, *cp = &AEROI_T_FOREBODY_CP;
    s->fineness_cna = aeroi_locate(na->y, na->ny, s->nose_fineness);
    s->fineness_cp = aeroi_locate(cp->y, cp->ny, s->nose_fineness);
    s->cp_mach0 = aeroi_locate(cp->x, cp->nx, 0.0);
}

/* Section 8's fineness ranges of the body sheets. */
void aeroi_forebody_applicability(const aero_extended_setup *s, aero_diags *notes)
{
    aeroi_range_note(notes, AERO_D_NOSE_FINENESS, AERO_PART_NOSE, 0, AERO_FIELD_LENGTH,
                     "ESDU 89008", "L_N/d", s->nose_fineness, 1.5, 7.0);
    aeroi_range_note(notes, AERO_D_NOSE_FINENESS, AERO_PART_NOSE, 0, AERO_FIELD_LENGTH,
                     "ESDU 89014", "L_N/d", s->nose_fineness, 0.75, 6.28);
}

/* Forebody inviscid CN_alpha0 (ESDU 89008 table) and CP (ESDU 89009 table);
 * a nose other than the tangent ogive keeps its Barrowman CP scaled by the
 * table's Mach variation (docs/method-notes.md §4.13). */
aero_ext_component aeroi_forebody_at_mach(const aero_extended_setup *s, double mach,
                                          aeroi_lookup_ctx *c)
{
    const aeroi_table2 *na = &AEROI_T_FOREBODY_CNA, *cpt = &AEROI_T_FOREBODY_CP;
    c->part = AERO_PART_NOSE;
    c->field = AERO_FIELD_LENGTH;
    /* the fineness is located once, in the setup */
    aero_table_pos m_cna = aeroi_locate(na->x, na->nx, mach);
    aero_table_pos m_cp = aeroi_locate(cpt->x, cpt->nx, mach);
    double cna = aeroi_lookup2_at(na, &m_cna, AEROI_P_MACH, &s->fineness_cna, "L_N/d", c) *
                 s->nose_area_ratio;
    double cp_cal = aeroi_lookup2_at(cpt, &m_cp, AEROI_P_MACH, &s->fineness_cp, "L_N/d", c);
    double cp = cp_cal * s->nose_diameter;
    if (!s->nose_tangent_ogive) {
        aeroi_lookup2_at_notes(cpt, &s->cp_mach0, AEROI_P_MACH, &s->fineness_cp, "L_N/d", c);
        cp = s->nose_barrowman_cp * cp_cal / s->nose_cp_mach0;
    }
    return aeroi_ext_term(AERO_EXT_FOREBODY, 0, cna, cp, AEROI_TOL_89008_CNA,
                          AEROI_TOL_89008_CP_L * s->length);
}

/* Nose wave drag of the equivalent cone (half-angle atan(R/L_N)):
 * 2.1 sin^2 e + 0.5 sin e / beta (Niskanen eq. 3.80, after Hoerner). */
static double cone_wave(double m, double e)
{
    double s = sin(e);
    return 2.1 * s * s + 0.5 * s / sqrt(m * m - 1.0);
}

/* The cone's coefficient is on the nose's base area. */
double aeroi_nose_wave_drag(const aero_drag_setup *s, double mach)
{
    return aeroi_wave_bridged(cone_wave, s->nose_half_angle, mach) * s->nose_area / s->area;
}

void aeroi_nose_drag_notes(const aero_vehicle *v, const aero_drag_setup *s, aero_diags *notes)
{
    if (v->nose.shape != AERO_NOSE_CONICAL)
        aeroi_note_put(notes, AERO_D_NOSE_WAVE_DRAG_CONE, AERO_INFO, AERO_PART_NOSE, 0,
                       AERO_FIELD_NONE, "Niskanen eq. 3.80", NULL,
                       s->nose_half_angle * 180.0 / AERO_PI, 0.0, 0.0);
}

/* The ESDU forebody sheets are for tangent ogives. */
void aeroi_forebody_shape_note(const aero_extended_setup *s, aero_diags *notes)
{
    if (!s->nose_tangent_ogive)
        aeroi_note_put(notes, AERO_D_NOSE_NOT_TANGENT_OGIVE, AERO_WARNING, AERO_PART_NOSE, 0,
                       AERO_FIELD_NONE, "ESDU 89008/89009", NULL, 0, 0, 0);
}
