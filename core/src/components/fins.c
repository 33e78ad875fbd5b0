/* Fin sets: Barrowman's fin term (3.8, 3.9, 3.13), the extended method's fin
 * lift (the Aspire fin's ESDU tables, or the general fin model for other
 * planforms) with its CP vs Mach and angle, and the fins' drag terms. */
#include <math.h>

#include "aero/case.h"
#include "aero/constants.h"
#include "components/components.h"
#include "components/drag_laws.h"
#include "data/tables.h"

/* The transonic bridge of the general fin model runs from the end of the
 * subsonic formula to the start of linear theory (see aeroi_general_fin_cna). */
#define SUBSONIC_END 0.9
#define BETA_SUPERSONIC_MIN 0.8
#define LE_MACH_MARGIN 1.3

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

/* Fins of any planform. CN_alpha: Diederich's single-fin slope as Barrowman
 * derived it and OpenRocket writes it for every planform (S. Niskanen,
 * "OpenRocket technical documentation", sec. 3.2.2, "Single fin CN_alpha at
 * subsonic speeds"), at beta = 1, on A_ref = pi d^2 / 4, for n fins:
 *
 *   CN_alpha = 4 n (s/d)^2 / (1 + sqrt(1 + (s^2 / (A cos Gamma_c))^2)).
 *
 * For a trapezoid A = s (C_R + C_T) / 2 and cos Gamma_c = s / L_F, so
 * s^2 / (A cos Gamma_c) = s L_F / A = 2 L_F / (C_R + C_T): equ. 3.8 (its
 * denominator as docs/method-notes.md §4.1 reads it). Times the body
 * interference 1 + r/(s + r) (equ. 3.9). The n in 4n is what makes three
 * fins 3/4 of four (the paper's "Three fins": Barrowman's corrected factor
 * 3/4); for 1 and 2 fins it is the average over roll angle.
 *
 * CP: the quarter-chord point of the mean aerodynamic chord, x_MAC + c_MAC/4
 * (Niskanen, sec. 3.2.2). For a trapezoid x_MAC - X_B = X_R y_MAC / s =
 * X_R/3 (C_R + 2 C_T)/(C_R + C_T) and c_MAC/4 = 1/6 (C_R^2 + C_R C_T +
 * C_T^2)/(C_R + C_T) = 1/6 (C_R + C_T - C_R C_T/(C_R + C_T)): equ. 3.13
 * (tests/unit/test_barrowman.c). */
aero_component_result aeroi_fin_set_barrowman(const aero_vehicle *v, const aero_geometry *g,
                                              size_t index)
{
    const aero_fin_set *f = &v->fin_sets[index];
    const aero_fin_geometry *fg = &g->fin_sets[index];
    double s = f->span;
    double sd = s / g->reference_diameter;
    double q = s * fg->mid_chord_length / fg->planform_area; /* s^2 / (A cos Gamma_c) */
    double cn_fins = 4.0 * f->count * sd * sd / (1.0 + sqrt(1.0 + q * q));
    double r = fg->body_radius;
    double k = 1.0 + r / (s + r);
    double ff = aero_fin_fin_factor(f->count);
    double cp = fg->mac_x + 0.25 * fg->mac_length;
    aero_component_result c = {AERO_COMP_FIN_SET,          index, 0, k * ff * cn_fins, cp,
                               cp / g->reference_diameter, k,     ff};
    return c;
}

/* The Aspire planform, within the stated tolerances, with an unswept
 * trailing edge as the ESDU fin sheets require. */
static bool is_aspire(const aero_fin_set *f, const aero_fin_geometry *fg)
{
    double te = atan2(fg->sweep_length + f->tip_chord - f->root_chord, f->span) * 180.0 / AERO_PI;
    return fabs(fg->aspect_ratio - AERO_ASPIRE_ASPECT_RATIO) <=
               AERO_ASPIRE_AR_TOLERANCE * AERO_ASPIRE_ASPECT_RATIO &&
           fabs(fg->taper_ratio - AERO_ASPIRE_TAPER_RATIO) <= AERO_ASPIRE_TAPER_TOLERANCE &&
           fabs(te) <= AERO_ASPIRE_TE_SWEEP_DEG;
}

static void fin_notes(const aero_fin_set *f, const aero_fin_geometry *fg, const aero_ext_fin *e,
                      size_t i, aero_diags *notes)
{
    aeroi_note_put(notes,
                   e->model == AERO_FIN_MODEL_ASPIRE ? AERO_D_FIN_MODEL_ASPIRE
                                                     : AERO_D_FIN_MODEL_GENERAL,
                   AERO_INFO, AERO_PART_FIN_SET, i, AERO_FIELD_NONE, NULL, "aspect_ratio",
                   fg->aspect_ratio, AERO_ASPIRE_ASPECT_RATIO, fg->taper_ratio);
    if (f->count <= 2)
        aeroi_note_put(notes, AERO_D_FINS_ROLL_DEPENDENT, AERO_WARNING, AERO_PART_FIN_SET, i,
                       AERO_FIELD_COUNT, NULL, "count", f->count, 3, 8);
    else if (f->count >= 5)
        aeroi_note_put(notes, AERO_D_FIN_FIN_INTERFERENCE, AERO_INFO, AERO_PART_FIN_SET, i,
                       AERO_FIELD_COUNT, NULL, "count", f->count, aero_fin_fin_factor(f->count), 0);
    if (e->attached_root < 1.0)
        aeroi_note_put(notes, AERO_D_CARRY_OVER_SEPARATED, AERO_WARNING, AERO_PART_FIN_SET, i,
                       AERO_FIELD_POSITION, "ESDU 87033", "attached_root_share", e->attached_root,
                       0.0, AERO_STAB_BOATTAIL_SEPARATION_DEG);
}

/* The share of a fin set's root chord [x_le, x_te] that lies over the nose
 * or a body component whose flow stays attached: not over a boat-tail
 * converging faster than the separation angle (section 8, ESDU 87033).
 * Carry-over is lift the fin's flow field induces on the body beside the
 * root chord (Nielsen, "Missile aerodynamics", ch. 5); over separated flow
 * there is none, and K_B(T) is scaled by the share (to first order: the
 * carry-over's CP is left where the tables put it). */
static double attached_root_share(const aero_vehicle *v, const aero_geometry *g, double x_le,
                                  double x_te)
{
    double over = fmax(fmin(x_te, v->nose.length) - x_le, 0.0);
    for (size_t j = 0; j < v->n_body; ++j) {
        const aero_body_geometry *b = &g->body[j];
        if (b->half_angle * 180.0 / AERO_PI > AERO_STAB_BOATTAIL_SEPARATION_DEG)
            continue;
        over += fmax(fmin(x_te, b->x_aft) - fmax(x_le, b->x_fore), 0.0);
    }
    return fmin(over / (x_te - x_le), 1.0);
}

/* One fin set's Mach-independent quantities, its interference factors
 * (3.40, 3.41) and the Mach of 3.43 included. Every planform's from its
 * geometry: area, aspect ratio, the mid-chord's cos Gamma_c = s / L_F, the
 * leading edge from root to tip leading edge (tan = X_R / s), the tip chord
 * (the supersonic tip loss C_T^2 / (4A); an ellipse's pointed tip loses
 * none), the centroid; the chords and span are the prepared vehicle's (for
 * an ellipse and a free-form outline derived from it by aero_case_prepare).
 * Only a trapezoid can be the Aspire planform: its tables are for that one
 * straight-edged shape. */
static void bridge_prepare(aero_ext_fin *f);

static void fin_prepare(const aero_vehicle *v, const aero_geometry *g, aero_extended_setup *s,
                        size_t i, aero_diags *notes)
{
    const aero_fin_set *f = &v->fin_sets[i];
    const aero_fin_geometry *fg = &g->fin_sets[i];
    aero_ext_fin *e = &s->fins[i];
    aeroi_lookup_ctx c = {notes, AERO_PART_FIN_SET, i, AERO_FIELD_SPAN, -1.0, false, 0.0};
    double cr = f->root_chord, ct = f->tip_chord, sp = f->span, xr = fg->sweep_length;
    bool trapezoid = f->planform == AERO_PLANFORM_TRAPEZOIDAL;
    e->model = trapezoid && is_aspire(f, fg) ? AERO_FIN_MODEL_ASPIRE : AERO_FIN_MODEL_GENERAL;
    e->planform = f->planform;
    e->count = f->count;
    e->area_ratio = 2.0 * fg->planform_area / s->area;                          /* 3.35 */
    e->roll_factor = f->count / 4.0 * aero_fin_fin_factor(f->count);
    e->radius = fg->body_radius;
    e->r_over_sr = e->radius / (sp + e->radius);
    e->k_tb = aeroi_k_tb(e->r_over_sr, &c);                                      /* 3.40 */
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
    e->cp_sub = (aeroi_fin_set_barrowman(v, g, i).cp - f->position) / cr;        /* 3.13 */
    /* The planform's centroid, in root chords aft of the root leading edge:
     * the trapezoid's closed form (docs/method-notes.md 2.2), bit for bit as
     * before, or the outline's (1/A) int x dA. */
    e->cp_centroid = trapezoid ? (xr * (cr + 2.0 * ct) + cr * cr + cr * ct + ct * ct) /
                                     (3.0 * (cr + ct)) / cr
                               : (fg->centroid_x - f->position) / cr;
    e->tip_loss = ct * ct / (4.0 * fg->planform_area);
    e->attached_root = s->variant == AERO_VARIANT_PAPER
                           ? 1.0
                           : attached_root_share(v, g, fg->x_root_le, fg->x_root_te);
    e->wedge_base = f->cross_section == AERO_FIN_WEDGE && f->has_thickness
                        ? f->thickness * sp / fg->planform_area
                        : 0.0;
    /* What the angle block and the carry-over's CP take at one Mach each:
     * computed once, their clamps reported where they are used. */
    aeroi_carry_over_prepare(e);
    bridge_prepare(e);
    e->cna_alpha_mach = aeroi_general_fin_cna(e, s->alpha_mach);
    e->cp_alpha0 = aeroi_lookup2_value(&AEROI_T_FIN_CP_LOW_MACH, s->alpha_mach, 0.0);
    fin_notes(f, fg, e, i, notes);
}

void aeroi_fins_prepare(const aero_vehicle *v, const aero_geometry *g, aero_extended_setup *s,
                        aero_diags *notes)
{
    const aeroi_table2 *all = &AEROI_T_FIN_CP, *low = &AEROI_T_FIN_CP_LOW_MACH;
    s->fin_cp_alpha0 = aeroi_locate(all->y, all->ny, 0.0);
    s->fin_cp_low_mach = aeroi_locate(low->x, low->nx, s->alpha_mach);
    s->fin_cp_low_alpha0 = aeroi_locate(low->y, low->ny, 0.0);
    s->n_fin_sets = v->n_fin_sets;
    for (size_t i = 0; i < v->n_fin_sets; ++i)
        fin_prepare(v, g, s, i, notes);
}

/* Diederich's planform formula (NACA TN 2335), as Barrowman and OpenRocket
 * use it: CN_alpha = 2 pi AR / (2 + sqrt(4 + (beta AR / cos Gamma_c)^2)) on
 * the wing area, beta = sqrt(1 - M^2). At Mach 0 with AR = 2 s^2 / A and
 * cos Gamma_c = s / L_F it is exactly Barrowman's 3.8. */
static double diederich(double mach, double ar, double cos_mid)
{
    double beta = sqrt(fmax(1.0 - mach * mach, 0.0));
    double q = beta * ar / cos_mid;
    return 2.0 * AERO_PI * ar / (2.0 + sqrt(4.0 + q * q));
}

/* Linear (Ackeret) supersonic theory, both surfaces: 4/beta per unit area,
 * less the lift lost in the Mach cones from the two tips, where it halves:
 * a fraction C_T^2 / (4 beta A) of the two fins' area 2A (the rectangular
 * wing's 1 - 1/(2 beta AR) for a trapezoid). tip_loss = C_T^2 / (4A). */
static double linear_theory(double beta, double tip_loss)
{
    /* Where the tip cones overlap (beta AR < 1 for a rectangle) the formula
     * overcounts; the loss cannot exceed half the lift, which the whole wing
     * inside the cones would lose. */
    return 4.0 / beta * (1.0 - fmin(tip_loss / beta, 0.5));
}

/* Busemann's second-order pressure coefficient, Cp = C1 theta + C2 theta^2
 * with C2 = ((gamma + 1) M^4 - 4 beta^2) / (4 beta^4) (Liepmann & Roshko,
 * "Elements of gasdynamics", ch. 4; Barrowman's thesis, 1967, applies it
 * per strip). On a section whose faces have a mean slope (a wedge: t/2c
 * each) the lower face's compression grows faster than the upper face's
 * expansion falls, adding 2 C2 (t/c) to the slope per strip; a constant
 * thickness t over the span gives 2 C2 t s / A on the planform. Closed
 * sections (biconvex, double wedge) have zero mean face slope and gain
 * nothing to this order. */
static double busemann_wedge(double mach, double wedge_base)
{
    double m4 = mach * mach * mach * mach, b2 = mach * mach - 1.0;
    double c2 = ((AERO_GAMMA_AIR + 1.0) * m4 - 4.0 * b2) / (4.0 * b2 * b2);
    return 2.0 * c2 * wedge_base;
}

static double supersonic_slope(const aero_ext_fin *f, double mach)
{
    return linear_theory(sqrt(mach * mach - 1.0), f->tip_loss) +
           busemann_wedge(mach, f->wedge_base);
}

/* Start of linear theory: the leading edge comfortably supersonic
 * (beta cot Lambda >= 1.3) and beta >= 0.8, so 4/beta is not near its pole. */
static double supersonic_start(double tan_le)
{
    double beta = fmax(LE_MACH_MARGIN * fabs(tan_le), BETA_SUPERSONIC_MIN);
    return sqrt(1.0 + beta * beta);
}

/* The bridge's ends, their values and one-sided slopes, once per fin set:
 * every transonic Mach would otherwise evaluate both formulas four times. */
static void bridge_prepare(aero_ext_fin *f)
{
    double m1 = SUBSONIC_END, m2 = supersonic_start(f->tan_le), h = 1e-4;
    f->bridge_end = m2;
    f->bridge_y0 = diederich(m1, f->aspect_ratio, f->cos_mid);
    f->bridge_d0 = (f->bridge_y0 - diederich(m1 - h, f->aspect_ratio, f->cos_mid)) / h;
    f->bridge_y1 = supersonic_slope(f, m2);
    f->bridge_d1 = (supersonic_slope(f, m2 + h) - f->bridge_y1) / h;
}

double aeroi_general_fin_cna(const aero_ext_fin *f, double mach)
{
    if (mach <= SUBSONIC_END)
        return diederich(mach, f->aspect_ratio, f->cos_mid);
    if (mach >= f->bridge_end)
        return supersonic_slope(f, mach);
    /* Cubic Hermite bridge matching values and slopes at both ends: it rises
     * through Mach 1 from the subsonic slope and falls into linear theory. */
    double w = f->bridge_end - SUBSONIC_END, t = (mach - SUBSONIC_END) / w;
    double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * f->bridge_y0 + (t3 - 2 * t2 + t) * w * f->bridge_d0 +
           (-2 * t3 + 3 * t2) * f->bridge_y1 + (t3 - t2) * w * f->bridge_d1;
}

/* The CP moves from the subsonic value (Barrowman 3.13) to the planform
 * centroid, where linear theory puts a flat fin's CP, over Mach 0.8-1.6
 * with a smoothstep (no jump in value or slope); it reproduces the Aspire
 * fin's CP table within its +-0.05 root chords (tests). */
double aeroi_general_fin_cp(double mach, double cp_subsonic, double cp_centroid)
{
    double t = fmin(fmax((mach - 0.8) / 0.8, 0.0), 1.0);
    return cp_subsonic + (cp_centroid - cp_subsonic) * t * t * (3.0 - 2.0 * t);
}

double aeroi_fin_raw_cna(const aero_extended_setup *s, size_t i, double mach,
                         const aeroi_lookup_ctx *c)
{
    if (s->fins[i].model == AERO_FIN_MODEL_ASPIRE)
        return aeroi_lookup1(&AEROI_T_ASPIRE_FIN_CNA, mach, AEROI_P_MACH, c);
    return aeroi_general_fin_cna(&s->fins[i], mach);
}

double aeroi_fin_cp(const aero_extended_setup *s, size_t i, double mach, double alpha_deg,
                    const aeroi_lookup_ctx *c)
{
    const aeroi_table2 *all = &AEROI_T_FIN_CP, *low = &AEROI_T_FIN_CP_LOW_MACH;
    double frac;
    if (alpha_deg > 0.0) {
        /* At angle (low subsonic): the table of the Aspire fin; other fins
         * take its CP shift with angle on top of their own zero-angle CP.
         * The Mach is the angle block's, located in the setup. */
        aero_table_pos pa = aeroi_locate(low->y, low->ny, alpha_deg);
        double at = aeroi_lookup2_at(low, &s->fin_cp_low_mach, AEROI_P_MACH, &pa, AEROI_P_ALPHA, c);
        if (s->fins[i].model == AERO_FIN_MODEL_ASPIRE) {
            frac = at;
        } else {
            aeroi_lookup2_at_notes(low, &s->fin_cp_low_mach, AEROI_P_MACH, &s->fin_cp_low_alpha0,
                                   AEROI_P_ALPHA, c);
            frac = s->fins[i].cp_sub + (at - s->fins[i].cp_alpha0);
        }
    } else if (s->fins[i].model == AERO_FIN_MODEL_ASPIRE) {
        aero_table_pos pm = aeroi_locate(all->x, all->nx, mach);
        frac = aeroi_lookup2_at(all, &pm, AEROI_P_MACH, &s->fin_cp_alpha0, AEROI_P_ALPHA, c);
    } else {
        frac = aeroi_general_fin_cp(mach, s->fins[i].cp_sub, s->fins[i].cp_centroid);
    }
    return s->fins[i].x_le + frac * s->fins[i].root_chord;
}

double aeroi_fin_lift(const aero_ext_fin *f, double raw)
{
    return raw * f->area_ratio * f->roll_factor;
}

/* The Aspire fin's CN at |alpha| (two fins' area), with the sign of alpha
 * (ESDU 93034 fig. 1 as tabulated in the paper); other planforms take its
 * shape, normalised by its CN_alpha0 of 2.50, on their own slope. */
double aeroi_fin_raw_cn(const aero_extended_setup *s, size_t i, const aeroi_angle *a,
                        aeroi_lookup_ctx *c)
{
    double cn = aeroi_lookup1(&AEROI_T_ASPIRE_FIN_CN_ALPHA, fabs(a->deg), AEROI_P_ALPHA, c);
    double raw = a->deg < 0.0 ? -cn : cn;
    if (s->fins[i].model == AERO_FIN_MODEL_GENERAL)
        raw *= s->fins[i].cna_alpha_mach / AEROI_T_ASPIRE_FIN_CNA.y[0];
    return raw;
}

/* Any planform: its area and MAC from the geometry; its leading and
 * trailing edges face the flow over the span (span x thickness), at the
 * leading-edge sweep root to tip leading edge. */
void aeroi_fin_drag_prepare(const aero_fin_set *f, const aero_fin_geometry *fg, double roughness,
                            struct aero_drag_fin *d)
{
    double t = f->has_thickness ? f->thickness : 0.0;
    d->planform = f->count * fg->planform_area;
    d->wetted = 2.0 * d->planform;                     /* both faces (the paper) */
    d->mac = fg->mac_length;
    d->t_c = t / fg->mac_length;
    d->form_factor = 2.0 * d->t_c + 60.0 * pow(d->t_c, 4.0);
    d->roughness = aeroi_roughness(roughness / fg->mac_length);
    d->le_area = f->count * f->span * t;
    /* A rounded trailing edge has half a square one's base drag (Niskanen,
     * OpenRocket technical documentation, sec. 3.4.4, after Hoerner). */
    switch (f->cross_section) {
    case AERO_FIN_AIRFOIL:
    case AERO_FIN_DOUBLE_WEDGE: d->te_area = 0.0; break;
    case AERO_FIN_ROUNDED: d->te_area = 0.5 * d->le_area; break;
    case AERO_FIN_SQUARE:
    case AERO_FIN_WEDGE: d->te_area = d->le_area; break;
    }
    d->cos2_le = cos(fg->le_sweep) * cos(fg->le_sweep);
    d->section = f->cross_section;
}

/* Sharp thin sections by linear (Ackeret) theory, on the planform (J. D.
 * Anderson, "Modern compressible flow", sec. 9.7; Hoerner ch. 17): a
 * biconvex (16/3) (t/c)^2 / beta; a double wedge 4 (t/c)^2 / beta (each face
 * at the slope t/c, Cp = 2 (t/c) / beta); a single wedge (t/c)^2 / beta
 * (both faces at (t/c)/2 up to the blunt base, whose drag is the base term). */
static double biconvex_wave(double m, double t_c)
{
    return 16.0 / 3.0 * t_c * t_c / sqrt(m * m - 1.0);
}

static double double_wedge_wave(double m, double t_c)
{
    return 4.0 * t_c * t_c / sqrt(m * m - 1.0);
}

static double wedge_wave(double m, double t_c) { return t_c * t_c / sqrt(m * m - 1.0); }

/* The wave-drag law of a section with a sharp leading edge, or NULL. */
static aeroi_wave_law wave_law(aero_fin_section section)
{
    switch (section) {
    case AERO_FIN_AIRFOIL: return biconvex_wave;
    case AERO_FIN_DOUBLE_WEDGE: return double_wedge_wave;
    case AERO_FIN_WEDGE: return wedge_wave;
    case AERO_FIN_SQUARE:
    case AERO_FIN_ROUNDED: break;
    }
    return NULL;
}

/* Both faces on the mean aerodynamic chord, turbulent from the leading edge
 * (the paper: the fins trip it); the thickness form factor 2 t/c + 60 (t/c)^4
 * (Hoerner ch. 6, eq. 6); the leading edge's pressure drag by section; the
 * blunt trailing edges' base drag. */
void aeroi_fin_drag(const struct aero_drag_fin *f, double re_per_metre, double m, double area,
                    aeroi_drag_terms *t)
{
    double re = re_per_metre * f->mac;
    double cf = aeroi_cf(aeroi_cf_turbulent(re), re, &f->roughness, m);
    t->friction += cf * f->wetted / area;
    t->form += cf * f->wetted / area * f->form_factor;
    if (f->section == AERO_FIN_SQUARE)
        t->pressure += aeroi_blunt_cd(m) * f->cos2_le * f->le_area / area;
    else if (f->section == AERO_FIN_ROUNDED)
        t->pressure += aeroi_rounded_le_cd(m) * f->cos2_le * f->le_area / area;
    else
        t->wave += aeroi_wave_bridged(wave_law(f->section), f->t_c, m) * f->planform / area;
    t->base += aeroi_base_drag_coefficient(m) * f->te_area / area;
}
