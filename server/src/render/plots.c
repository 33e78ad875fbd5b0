/* The plots: against Mach, CN_alpha (the extended method with its tolerance
 * band, Barrowman), CP, the static margin (with the uncertainty's band when
 * the analysis has one) and the total CD; against the
 * angle of attack, CN and CP. One <circle> per point of a method that
 * varies, carrying its abscissa (data-mach or data-alpha-deg) and its value
 * (data-value, in the axis's unit); Mach-independent Barrowman values are a
 * dashed line without points. */
#include "render/render.h"
#include "mem/alloc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/svg.h"

#define W 760.0
#define H 400.0
#define LEFT 72.0
#define RIGHT 560.0   /* the plot area's right edge; the legend beyond it */
#define TOP 44.0
#define BOTTOM 344.0  /* the plot area's bottom edge */
#define MAX_SERIES 3
#define TICKS 5

typedef struct {
    const char *id;       /* "extended" */
    const char *label;    /* in the legend */
    const char *color;
    const double *y;
    const double *lo, *hi;   /* a band, or NULL */
    const double *band_x;    /* its abscissae, band_n of them; NULL: the plot's */
    size_t band_n;
    bool points;             /* circles; else a dashed line */
} series;

typedef struct {
    const char *id, *title, *desc, *xlabel, *ylabel;
    const char *xkey;        /* "data-mach" */
    const char *unit;        /* of the values, for data-unit; NULL: none */
    size_t n;
    const double *x;
    size_t ns;
    series s[MAX_SERIES];
    const char *const *band_legend;   /* the lines saying what the bands are, or NULL */
} plot;

typedef struct {
    double lo, hi, step;
} axis;

static void extend(double v, double *lo, double *hi)
{
    if (isfinite(v)) {
        *lo = fmin(*lo, v);
        *hi = fmax(*hi, v);
    }
}

/* Round bounds and a 1-2-5 step of about TICKS intervals. */
static axis nice_axis(double lo, double hi)
{
    axis a;
    if (!(lo <= hi)) {
        lo = 0;
        hi = 1;
    }
    if (hi - lo < 1e-12 * fmax(1, fabs(hi))) {
        double pad = fabs(hi) > 0 ? fabs(hi) * 0.1 : 1;
        lo -= pad;
        hi += pad;
    }
    double raw = (hi - lo) / TICKS, p = pow(10, floor(log10(raw))), m = raw / p;
    a.step = (m > 5 ? 10 : m > 2 ? 5 : m > 1 ? 2 : 1) * p;
    a.lo = floor(lo / a.step + 1e-9) * a.step;
    a.hi = ceil(hi / a.step - 1e-9) * a.step;
    return a;
}

static double px(const axis *a, double v, double p0, double p1)
{
    return p0 + (v - a->lo) / (a->hi - a->lo) * (p1 - p0);
}

static void tick_label(char *buf, double v, double step)
{
    /* On the step's grid: no rounding noise in the label. */
    double t = round(v / step) * step;
    svg_number(fabs(t) < step * 1e-9 ? 0 : t, buf);
}

static void draw_axes(svg *s, const plot *p, const axis *ax, const axis *ay)
{
    char buf[SVG_NUMBER_MAX];
    svg_raw(s, "<g id=\"axes\" stroke=\"#000\">\n");
    svg_line(s, LEFT, BOTTOM, RIGHT, BOTTOM, "x-axis");
    svg_line(s, LEFT, TOP, LEFT, BOTTOM, "y-axis");
    svg_raw(s, "</g>\n<g id=\"ticks\">\n");
    for (int i = 0; ax->lo + i * ax->step <= ax->hi + ax->step * 1e-6; ++i) {
        double v = ax->lo + i * ax->step, x = px(ax, v, LEFT, RIGHT);
        svg_line(s, x, BOTTOM, x, BOTTOM + 5, "tick");
        svg_line(s, x, TOP, x, BOTTOM, "grid");
        tick_label(buf, v, ax->step);
        svg_text(s, x, BOTTOM + 18, "x-tick", "middle", buf);
    }
    for (int i = 0; ay->lo + i * ay->step <= ay->hi + ay->step * 1e-6; ++i) {
        double v = ay->lo + i * ay->step, y = px(ay, v, BOTTOM, TOP);
        svg_line(s, LEFT - 5, y, LEFT, y, "tick");
        svg_line(s, LEFT, y, RIGHT, y, "grid");
        tick_label(buf, v, ay->step);
        svg_text(s, LEFT - 8, y + 4, "y-tick", "end", buf);
    }
    svg_raw(s, "</g>\n");
    svg_text(s, (LEFT + RIGHT) / 2, BOTTOM + 40, "x-label", "middle", p->xlabel);
    svg_raw(s, "<text class=\"y-label\" text-anchor=\"middle\" transform=\"rotate(-90 ");
    svg_coord(s, 18);
    svg_raw(s, " ");
    svg_coord(s, (TOP + BOTTOM) / 2);
    svg_raw(s, ")\"");
    svg_px(s, "x", 18);
    svg_px(s, "y", (TOP + BOTTOM) / 2);
    svg_raw(s, ">");
    svg_escaped(s, p->ylabel);
    svg_raw(s, "</text>\n");
    svg_text(s, LEFT, 24, "plot-title", NULL, p->title);
}

static const double *band_x(const plot *p, const series *se, size_t *n)
{
    *n = se->band_x ? se->band_n : p->n;
    return se->band_x ? se->band_x : p->x;
}

static void draw_series(svg *s, const plot *p, const series *se, const axis *ax, const axis *ay)
{
    char id[64];
    if (se->lo && se->hi) {
        size_t n;
        const double *x = band_x(p, se, &n);
        snprintf(id, sizeof id, "band-%s", se->id);
        svg_raw(s, "<polygon class=\"band\" fill-opacity=\"0.18\" stroke=\"none\"");
        svg_attr(s, "id", id);
        svg_attr(s, "fill", se->color);
        svg_raw(s, " points=\"");
        for (size_t i = 0; i < 2 * n; ++i) {
            size_t j = i < n ? i : 2 * n - 1 - i;
            double v = i < n ? se->lo[j] : se->hi[j];
            svg_raw(s, i ? " " : "");
            svg_coord(s, px(ax, x[j], LEFT, RIGHT));
            svg_raw(s, ",");
            svg_coord(s, px(ay, v, BOTTOM, TOP));
        }
        svg_raw(s, "\"/>\n");
    }
    snprintf(id, sizeof id, "series-%s", se->id);
    svg_raw(s, "<g class=\"series\"");
    svg_attr(s, "id", id);
    svg_attr(s, "data-label", se->label);
    if (!se->points)
        svg_data(s, "data-value", se->y[0]);
    svg_raw(s, ">\n<polyline fill=\"none\" stroke-width=\"2\"");
    svg_attr(s, "stroke", se->color);
    if (!se->points)
        svg_raw(s, " stroke-dasharray=\"6 4\"");
    svg_raw(s, " points=\"");
    for (size_t i = 0; i < p->n; ++i) {
        svg_raw(s, i ? " " : "");
        svg_coord(s, px(ax, p->x[i], LEFT, RIGHT));
        svg_raw(s, ",");
        svg_coord(s, px(ay, se->y[i], BOTTOM, TOP));
    }
    svg_raw(s, "\"/>\n");
    for (size_t i = 0; se->points && i < p->n; ++i) {
        svg_raw(s, "<circle class=\"point\" r=\"3\"");
        svg_attr(s, "fill", se->color);
        svg_px(s, "cx", px(ax, p->x[i], LEFT, RIGHT));
        svg_px(s, "cy", px(ay, se->y[i], BOTTOM, TOP));
        svg_data(s, p->xkey, p->x[i]);
        svg_data(s, "data-value", se->y[i]);
        svg_raw(s, "/>\n");
    }
    svg_raw(s, "</g>\n");
}

static void draw_legend(svg *s, const plot *p)
{
    svg_raw(s, "<g id=\"legend\">\n");
    for (size_t k = 0; k < p->ns; ++k) {
        const series *se = &p->s[k];
        double y = TOP + 10 + 22.0 * (double)k;
        svg_raw(s, "<line stroke-width=\"2\"");
        svg_attr(s, "stroke", se->color);
        if (!se->points)
            svg_raw(s, " stroke-dasharray=\"6 4\"");
        svg_px(s, "x1", RIGHT + 16);
        svg_px(s, "y1", y);
        svg_px(s, "x2", RIGHT + 40);
        svg_px(s, "y2", y);
        svg_raw(s, "/>\n");
        svg_text(s, RIGHT + 46, y + 4, "legend-label", NULL, se->label);
    }
    for (size_t k = 0; p->band_legend && p->band_legend[k]; ++k) {
        double y = TOP + 10 + 22.0 * (double)p->ns + 16.0 * (double)k;
        if (k == 0) {
            svg_raw(s, "<rect id=\"legend-band\" fill=\"#57606a\" fill-opacity=\"0.18\"");
            svg_px(s, "x", RIGHT + 16);
            svg_px(s, "y", y - 6);
            svg_px(s, "width", 24);
            svg_px(s, "height", 12);
            svg_raw(s, "/>\n");
        }
        svg_text(s, RIGHT + 46, y + 4, "legend-label", NULL, p->band_legend[k]);
    }
    svg_raw(s, "</g>\n");
}

static bool draw(const plot *p, aerod_outbuf *out)
{
    svg s;
    svg_init(&s, out);
    double xlo = HUGE_VAL, xhi = -HUGE_VAL, ylo = HUGE_VAL, yhi = -HUGE_VAL;
    for (size_t i = 0; i < p->n; ++i) {
        extend(p->x[i], &xlo, &xhi);
        for (size_t k = 0; k < p->ns; ++k)
            extend(p->s[k].y[i], &ylo, &yhi);
    }
    for (size_t k = 0; k < p->ns; ++k) {
        size_t n;
        band_x(p, &p->s[k], &n);
        for (size_t i = 0; p->s[k].lo && i < n; ++i) {
            extend(p->s[k].lo[i], &ylo, &yhi);
            extend(p->s[k].hi[i], &ylo, &yhi);
        }
    }
    axis ax = nice_axis(xlo, xhi), ay = nice_axis(ylo, yhi);
    svg_begin(&s, p->id, W, H, p->title, p->desc);
    svg_raw(&s, "<g id=\"plot\"");
    svg_data(&s, "data-points", (double)p->n);
    if (p->unit)
        svg_attr(&s, "data-unit", p->unit);
    svg_raw(&s, ">\n");
    draw_axes(&s, p, &ax, &ay);
    for (size_t k = 0; k < p->ns; ++k)
        draw_series(&s, p, &p->s[k], &ax, &ay);
    draw_legend(&s, p);
    svg_raw(&s, "</g>\n");
    svg_end(&s);
    return svg_ok(&s);
}

static bool all_finite(const double *v, size_t n)
{
    for (size_t i = 0; i < n; ++i)
        if (!isfinite(v[i]))
            return false;
    return true;
}

static const char EXT_COLOR[] = "#8250df", BAR_COLOR[] = "#cf222e", BURN_COLOR[] = "#1a7f37";

/* The columns of a plot, room values each. */
enum {
    COL_X,
    COL_A,
    COL_A_LO,
    COL_A_HI,
    COL_B,
    COL_B_LO,
    COL_B_HI,
    COL_C,
    COL_BAND_X,
    COL_BAR_X,
    N_COLS
};

static void add(plot *p, const char *id, const char *label, const char *color, const double *y,
                bool points)
{
    series *se = &p->s[p->ns++];
    memset(se, 0, sizeof *se);
    se->id = id;
    se->label = label;
    se->color = color;
    se->y = y;
    se->points = points;
}

void aerod_band_worst_text(const aerod_band *b, char *buf, size_t cap)
{
    const aero_unc_point *w = &b->points[b->summary->worst_point];
    char wm[SVG_NUMBER_MAX], wb[SVG_NUMBER_MAX], at[SVG_NUMBER_MAX + 24];
    svg_number(round(b->summary->worst_min * 100) / 100, wm);
    svg_number(round(b->summary->band_at_worst * 100) / 100, wb);
    if (w->method == AERO_METHOD_BARROWMAN) {
        snprintf(at, sizeof at, "Barrowman");
    } else {
        char mach[SVG_NUMBER_MAX];
        snprintf(at, sizeof at, "extended, Mach %s", svg_number(w->mach, mach));
    }
    snprintf(buf, cap, "%s cal (%s; band %s cal)", wm, at, wb);
}

/* The series of that id, or NULL. */
static series *series_of(plot *p, const char *id)
{
    for (size_t k = 0; k < p->ns; ++k)
        if (strcmp(p->s[k].id, id) == 0)
            return &p->s[k];
    return NULL;
}

/* The margin plot's bands from the uncertainty: margin +- band at each of
 * its Mach points (the envelope's) around the extended curve at the
 * aft-most CG, and Barrowman's (Mach 0) as a strip along its line; the
 * legend and the description say what they are and which margin the
 * verdict used. col: the extended band's x, lo, hi, then Barrowman's. */
static void margin_bands(const aerod_analysis *a, plot *p, double *const col[6], char *desc,
                         size_t cap)
{
    static const char *const worst[] = {"Band: method error", "+ tolerances, RSS",
                                        "Verdict: worst case", NULL};
    static const char *const nominal[] = {"Band: method error", "+ tolerances, RSS",
                                          "Verdict: nominal", NULL};
    aerod_band b;
    if (!aerod_render_band(a, &b))
        return;
    const aero_mass *mass = &a->p.c.vehicle.mass;
    bool burnout = mass->has_cg_burnout && mass->cg_burnout > mass->cg;
    series *ext = series_of(p, burnout ? "extended-burnout" : "extended");
    size_t k = 0;
    for (size_t i = 0; i < b.n; ++i) {
        const aero_unc_point *pt = &b.points[i];
        if (pt->method != AERO_METHOD_EXTENDED)
            continue;
        col[0][k] = pt->mach;
        col[1][k] = pt->margin - pt->band;
        col[2][k++] = pt->margin + pt->band;
    }
    if (ext && k > 0) {
        ext->lo = col[1];
        ext->hi = col[2];
        ext->band_x = col[0];
        ext->band_n = k;
    }
    series *bar = series_of(p, "barrowman");
    const aero_unc_point *b0 = &b.points[0];
    if (bar && b0->method == AERO_METHOD_BARROWMAN) {
        double xlo = p->x[0], xhi = p->x[0];
        for (size_t i = 1; i < p->n; ++i) {
            xlo = fmin(xlo, p->x[i]);
            xhi = fmax(xhi, p->x[i]);
        }
        for (size_t j = 0; j < 2; ++j) {
            col[3][j] = j ? xhi : xlo;
            col[4][j] = b0->margin - b0->band;
            col[5][j] = b0->margin + b0->band;
        }
        bar->lo = col[4];
        bar->hi = col[5];
        bar->band_x = col[3];
        bar->band_n = 2;
    }
    char at[96];
    aerod_band_worst_text(&b, at, sizeof at);
    snprintf(desc, cap,
             "%s The shaded bands are the margin's uncertainty at the aft-most CG: the method's "
             "error and the design's tolerances, root-sum-square. The worst case, the lowest "
             "of their lower edges, is %s; the verdict used the %s margin.",
             p->desc, at, b.nominal ? "nominal" : "worst-case");
    p->desc = desc;
    p->band_legend = b.nominal ? nominal : worst;
}

/* The extended method's points with its tolerance band (when every bound
 * is known), and Barrowman's line for comparison. */
static void both_methods(plot *p, const double *ya, const double *yb, const double *lo,
                         const double *hi, size_t n)
{
    add(p, "extended", "Extended method", EXT_COLOR, ya, true);
    if (all_finite(lo, n) && all_finite(hi, n)) {
        p->s[0].lo = lo;
        p->s[0].hi = hi;
    }
    add(p, "barrowman", "Barrowman", BAR_COLOR, yb, false);
}

bool aerod_render_plot(const aerod_analysis *a, aerod_image img, aerod_outbuf *out)
{
    bool alpha = img == AEROD_IMAGE_ALPHA_CN || img == AEROD_IMAGE_ALPHA_CP;
    size_t n = alpha ? a->n_alpha : a->n_mach;
    size_t room = n > 2 ? n : 2; /* a column's: Barrowman's strip has two ends */
    double *col = aerod_malloc(sizeof *col * N_COLS * room);
    if (!col) {
        aerod_outbuf_fail(out, true);
        return false;
    }
    double *x = col + COL_X * room, *ya = col + COL_A * room, *lo = col + COL_A_LO * room,
           *hi = col + COL_A_HI * room, *yb = col + COL_B * room, *yc = col + COL_C * room;
    double *const bands[] = {
        col + COL_BAND_X * room, lo, hi, col + COL_BAR_X * room, col + COL_B_LO * room,
        col + COL_B_HI * room};
    char ylabel[96], title[AEROD_MAX_NAME + 128], desc[512];
    const char *len_unit = a->unit->name;
    plot p = {0};
    p.n = n;
    p.x = x;
    p.xkey = alpha ? "data-alpha-deg" : "data-mach";
    p.xlabel = alpha ? "Angle of attack (deg)" : "Mach number";
    p.id = aerod_image_name(img);
    p.title = title;
    p.ylabel = ylabel;
    const aero_vehicle *v = &a->p.c.vehicle;
    for (size_t i = 0; i < n; ++i) {
        x[i] = alpha ? aerod_shown(a->unit, AEROD_Q_ANGLE, a->alpha[i].alpha) : a->mach[i].mach;
        const aero_extended_point *m = alpha ? NULL : &a->mach[i];
        switch (img) {
        case AEROD_IMAGE_CN_ALPHA:
            ya[i] = m->cn_alpha;
            lo[i] = m->cn_alpha * (1 - m->cn_alpha_tolerance);
            hi[i] = m->cn_alpha * (1 + m->cn_alpha_tolerance);
            yb[i] = a->barrowman.cn_alpha;
            break;
        case AEROD_IMAGE_CP:
            ya[i] = aerod_len(a, m->cp);
            lo[i] = aerod_len(a, m->cp - m->cp_tolerance);
            hi[i] = aerod_len(a, m->cp + m->cp_tolerance);
            yb[i] = aerod_len(a, a->barrowman.cp);
            break;
        case AEROD_IMAGE_MARGIN:
            ya[i] = m->margin.valid ? m->margin.calibers : (double)NAN;
            yc[i] = m->margin_burnout.valid ? m->margin_burnout.calibers : (double)NAN;
            yb[i] = a->barrowman.margin.calibers;
            break;
        case AEROD_IMAGE_CD: ya[i] = a->drag[i].total * a->drag_factor; break;
        case AEROD_IMAGE_ALPHA_CN: ya[i] = a->alpha[i].cn; break;
        case AEROD_IMAGE_ALPHA_CP: ya[i] = aerod_len(a, a->alpha[i].cp); break;
        case AEROD_IMAGE_SIDE_VIEW:
        case AEROD_IMAGE_COUNT: break;
        }
    }
    const char *name = a->name[0] ? a->name : "the vehicle";
    switch (img) {
    case AEROD_IMAGE_CN_ALPHA:
        snprintf(title, sizeof title, "Normal-force slope vs Mach: %s", name);
        snprintf(ylabel, sizeof ylabel, "CN_alpha (per rad)");
        p.desc = "CN_alpha of the extended method at each Mach number of the sweep, with its "
                 "tolerance band, and Barrowman's, which does not vary with Mach.";
        both_methods(&p, ya, yb, lo, hi, n);
        break;
    case AEROD_IMAGE_CP:
        snprintf(title, sizeof title, "Centre of pressure vs Mach: %s", name);
        snprintf(ylabel, sizeof ylabel, "CP from the nose tip (%s)", len_unit);
        p.unit = len_unit;
        p.desc = "The centre of pressure of the extended method at each Mach number, with its "
                 "tolerance band, and Barrowman's.";
        both_methods(&p, ya, yb, lo, hi, n);
        break;
    case AEROD_IMAGE_MARGIN:
        snprintf(title, sizeof title, "Static margin vs Mach: %s", name);
        snprintf(ylabel, sizeof ylabel, "Static margin (calibres)");
        p.unit = "calibres";
        p.desc = "The static margin of the extended method at launch and at burnout at each "
                 "Mach number, and Barrowman's at launch.";
        if (all_finite(ya, n))
            add(&p, "extended", "Extended, launch", EXT_COLOR, ya, true);
        if (v->mass.has_cg_burnout && all_finite(yc, n))
            add(&p, "extended-burnout", "Extended, burnout", BURN_COLOR, yc, true);
        if (a->barrowman.margin.valid)
            add(&p, "barrowman", "Barrowman, launch", BAR_COLOR, yb, false);
        margin_bands(a, &p, bands, desc, sizeof desc);
        break;
    case AEROD_IMAGE_CD:
        snprintf(title, sizeof title, "Drag coefficient vs Mach: %s", name);
        snprintf(ylabel, sizeof ylabel, "CD (total, power %s)",
                 a->p.c.conditions.power == AERO_POWER_ON ? "on" : "off");
        p.desc = "The total drag coefficient of the build-up at each Mach number.";
        add(&p, "drag", "Total CD", EXT_COLOR, ya, true);
        break;
    case AEROD_IMAGE_ALPHA_CN:
    case AEROD_IMAGE_ALPHA_CP: {
        char mach[SVG_NUMBER_MAX];
        svg_number(a->setup.alpha_mach, mach);
        bool cn = img == AEROD_IMAGE_ALPHA_CN;
        snprintf(title, sizeof title, "%s vs angle of attack at Mach %s: %s",
                 cn ? "Normal force" : "Centre of pressure", mach, name);
        if (cn) {
            snprintf(ylabel, sizeof ylabel, "CN");
        } else {
            snprintf(ylabel, sizeof ylabel, "CP from the nose tip (%s)", len_unit);
            p.unit = len_unit;
        }
        p.desc = cn ? "The normal-force coefficient of the extended method at each angle of "
                      "attack of the sweep."
                    : "The centre of pressure of the extended method at each angle of attack "
                      "of the sweep.";
        add(&p, "extended", "Extended method", EXT_COLOR, ya, true);
        break;
    }
    case AEROD_IMAGE_SIDE_VIEW:
    case AEROD_IMAGE_COUNT: break;
    }
    bool ok = p.ns > 0 && draw(&p, out);
    aerod_free(col);
    return ok;
}
