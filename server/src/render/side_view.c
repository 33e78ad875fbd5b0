/* The side view to scale: the body outline from the geometry (the nose
 * profile, tubes, transitions of any shape), a fin of each set above and
 * below, a scale bar, and the marks: CG at launch and at burnout, the
 * Barrowman CP and the extended method's CP at the sweep's lowest Mach,
 * each CP shaded by the margin's uncertainty in length (when the analysis
 * has it), which a second caption line states.
 *
 * Scale: x_svg = AEROD_SIDE_MARGIN + x * k, with k = (AEROD_SIDE_WIDTH - 2
 * AEROD_SIDE_MARGIN) / length user units per metre, x from the nose tip;
 * y_svg = axis - r * k (the same k: to scale). Each mark is a <line> with an
 * id and data-x-m, its station in metres. */
#include "render/render.h"

#include <math.h>
#include <stdio.h>

#include "aero/constants.h"
#include "render/svg.h"

#define NOSE_SAMPLES 48
#define SHAPED_SAMPLES 24
#define ELLIPSE_SAMPLES 32
#define TOP 70.0      /* room for the marks' labels, a row each */
#define BOTTOM 70.0   /* room for the scale bar and the caption */
#define CAPTION_LINE 18.0  /* each of the band's two lines under the caption */

typedef struct {
    svg *s;
    double k, x0, axis;
} frame;

static double X(const frame *f, double x) { return f->x0 + x * f->k; }
static double Y(const frame *f, double r) { return f->axis - r * f->k; }

double aerod_side_scale(const aerod_analysis *a)
{
    return (AEROD_SIDE_WIDTH - 2 * AEROD_SIDE_MARGIN) / a->p.geometry.length;
}

/* One edge of the outline, nose tip to tail, at sign +1 (top) or -1 (bottom),
 * as path commands; forward or backward. */
static void outline_point(const frame *f, double x, double r, int sign, bool first)
{
    svg_raw(f->s, first ? "M " : " L ");
    svg_coord(f->s, X(f, x));
    svg_raw(f->s, " ");
    svg_coord(f->s, Y(f, sign * r));
}

static size_t body_samples(const aero_body *b)
{
    bool linear = b->type == AERO_BODY_TUBE || b->shape == AERO_NOSE_CONICAL;
    return linear ? 1 : SHAPED_SAMPLES;
}

/* The stations of the profile in order, calling emit for each. */
static void walk_profile(const frame *f, const aerod_analysis *a, int sign, bool backward)
{
    const aero_vehicle *v = &a->p.c.vehicle;
    const aero_geometry *g = &a->p.geometry;
    /* Collect forward, emit in the order asked: the point count is bounded. */
    enum { MAXP = NOSE_SAMPLES + 1 + AERO_MAX_BODY * (SHAPED_SAMPLES + 1) };
    double xs[MAXP], rs[MAXP];
    size_t n = 0;
    for (int i = 0; i <= NOSE_SAMPLES; ++i) {
        double x = v->nose.length * i / NOSE_SAMPLES;
        xs[n] = x;
        rs[n++] = aero_nose_radius(&v->nose, x);
    }
    for (size_t b = 0; b < v->n_body; ++b) {
        const aero_body *body = &v->body[b];
        size_t m = body_samples(body);
        for (size_t i = 0; i <= m; ++i) {
            double x = body->length * (double)i / (double)m;
            xs[n] = g->body[b].x_fore + x;
            rs[n++] = aero_body_component_radius(body, x);
        }
    }
    for (size_t i = 0; i < n; ++i) {
        size_t j = backward ? n - 1 - i : i;
        outline_point(f, xs[j], rs[j], sign, i == 0 && !backward);
    }
}

static void draw_body(const frame *f, const aerod_analysis *a)
{
    const aero_geometry *g = &a->p.geometry;
    svg_raw(f->s, "<path id=\"body-outline\" class=\"body\" fill=\"#dde4ee\" stroke=\"#1f3a5f\" "
                  "stroke-width=\"1.5\"");
    svg_data(f->s, "data-length-m", g->length);
    svg_raw(f->s, " d=\"");
    walk_profile(f, a, +1, false);
    walk_profile(f, a, -1, true);
    svg_raw(f->s, " Z\"/>\n");
    /* The joints between the components. */
    const aero_vehicle *v = &a->p.c.vehicle;
    for (size_t b = 0; b < v->n_body; ++b) {
        double r = aero_body_component_radius(&v->body[b], 0);
        double x = X(f, g->body[b].x_fore);
        svg_line(f->s, x, Y(f, r), x, Y(f, -r), "joint");
    }
}

/* One fin's outline in its own coordinates (x aft from the root LE, y
 * outward from the root), at the root's station and body radius, drawn
 * above (sign +1) or below (-1). */
static void fin_point(const frame *f, double x_le, double r, double x, double y, int sign,
                      bool first)
{
    svg_raw(f->s, first ? "" : " ");
    svg_coord(f->s, X(f, x_le + x));
    svg_raw(f->s, ",");
    svg_coord(f->s, Y(f, sign * (r + y)));
}

static void draw_fin(const frame *f, const aero_fin_set *fs, const aero_fin_geometry *fg,
                     size_t index, int sign)
{
    double x_le = fs->position, r = fg->body_radius;
    char id[48];
    snprintf(id, sizeof id, "fin-set-%zu-%s", index, sign > 0 ? "upper" : "lower");
    svg_raw(f->s, "<polygon class=\"fin\" fill=\"#b9c7d9\" stroke=\"#1f3a5f\"");
    svg_attr(f->s, "id", id);
    svg_attr(f->s, "data-planform",
             fs->planform == AERO_PLANFORM_ELLIPTICAL  ? "elliptical"
             : fs->planform == AERO_PLANFORM_FREE_FORM ? "free_form"
                                                       : "trapezoidal");
    svg_data(f->s, "data-x-root-le-m", x_le);
    svg_data(f->s, "data-span-m", fs->span);
    svg_raw(f->s, " points=\"");
    switch (fs->planform) {
    case AERO_PLANFORM_FREE_FORM:
        for (size_t i = 0; i < fs->n_points; ++i)
            fin_point(f, x_le, r, fs->points[i].x, fs->points[i].y, sign, i == 0);
        break;
    case AERO_PLANFORM_ELLIPTICAL: {
        /* The chord centred on the root's mid-chord: leading edge out, trailing edge back. */
        double h = fs->root_chord / 2;
        for (int i = 0; i <= 2 * ELLIPSE_SAMPLES; ++i) {
            double t = AERO_PI * i / (2 * ELLIPSE_SAMPLES); /* 0 .. pi, LE root round to TE root */
            fin_point(f, x_le, r, h - h * cos(t), fs->span * sin(t), sign, i == 0);
        }
        break;
    }
    case AERO_PLANFORM_TRAPEZOIDAL:
        fin_point(f, x_le, r, 0, 0, sign, true);
        fin_point(f, x_le, r, fg->sweep_length, fs->span, sign, false);
        fin_point(f, x_le, r, fg->sweep_length + fs->tip_chord, fs->span, sign, false);
        fin_point(f, x_le, r, fs->root_chord, 0, sign, false);
        break;
    }
    svg_raw(f->s, "\"/>\n");
}

/* A vertical mark over the body with its label above. */
static void draw_mark(const frame *f, const char *id, const char *cls, const char *label,
                      double x_m, double half_height, int row)
{
    double x = X(f, x_m);
    svg_raw(f->s, "<line");
    svg_attr(f->s, "id", id);
    svg_class(f->s, cls, false);
    svg_data(f->s, "data-x-m", x_m);
    svg_px(f->s, "x1", x);
    svg_px(f->s, "y1", f->axis - half_height);
    svg_px(f->s, "x2", x);
    svg_px(f->s, "y2", f->axis + half_height);
    svg_raw(f->s, "/>\n");
    svg_text(f->s, x, 14 + 14 * row, cls, "middle", label);
}

/* The band around a CP mark: the margin's combined band (method error and
 * tolerances, CG's included) in length, where the CP may sit relative to
 * the nominal CG; full height, behind the marks. */
static void draw_band(const frame *f, const aerod_analysis *a, const char *id, const char *fill,
                      const aero_unc_point *pt, double half_height)
{
    double h = pt->band * a->p.geometry.reference_diameter;
    svg_raw(f->s, "<rect class=\"band\" fill-opacity=\"0.18\"");
    svg_attr(f->s, "id", id);
    svg_attr(f->s, "fill", fill);
    svg_data(f->s, "data-x-m", pt->cp);
    svg_data(f->s, "data-band-m", h);
    svg_px(f->s, "x", X(f, pt->cp - h));
    svg_px(f->s, "y", f->axis - half_height);
    svg_px(f->s, "width", 2 * h * f->k);
    svg_px(f->s, "height", 2 * half_height);
    svg_raw(f->s, "/>\n");
}

/* A round length in the request's unit of about a fifth of the vehicle. */
static double scale_bar_units(double length_shown)
{
    double target = length_shown / 5, p = pow(10, floor(log10(target)));
    double m = target / p;
    return (m >= 5 ? 5 : m >= 2 ? 2 : 1) * p;
}

static void draw_scale_bar(const frame *f, const aerod_analysis *a, double y)
{
    double L = a->p.geometry.length, shown = aerod_len(a, L);
    double units = scale_bar_units(shown), metres = units * L / shown;
    double x0 = f->x0, x1 = X(f, metres);
    svg_raw(f->s, "<g id=\"scale-bar\" stroke=\"#000\"");
    svg_data(f->s, "data-length-m", metres);
    svg_raw(f->s, ">\n");
    svg_line(f->s, x0, y, x1, y, NULL);
    svg_line(f->s, x0, y - 4, x0, y + 4, NULL);
    svg_line(f->s, x1, y - 4, x1, y + 4, NULL);
    svg_raw(f->s, "</g>\n");
    char label[80], num[SVG_NUMBER_MAX];
    svg_number(units, num);
    snprintf(label, sizeof label, "%s %s", num, a->unit->name);
    svg_text(f->s, x1 + 6, y + 4, "scale-label", NULL, label);
}

/* "3.17 cal", or "" without the margin. */
static void margin_text(char *buf, size_t cap, const aero_margin *m)
{
    char num[SVG_NUMBER_MAX];
    svg_number(round(m->calibers * 100) / 100, num);
    if (m->valid)
        snprintf(buf, cap, "%s cal", num);
    else
        buf[0] = '\0';
}

/* "Barrowman 3.17 cal (burnout 3.58 cal)". */
static void method_margins(char *buf, size_t cap, const char *what, const aero_margin *launch,
                           const aero_margin *burnout)
{
    char l[48], b[48];
    margin_text(l, sizeof l, launch);
    margin_text(b, sizeof b, burnout);
    snprintf(buf, cap, "%s %s%s%s%s", what, l, b[0] ? " (burnout " : "", b, b[0] ? ")" : "");
}

static void draw_caption(const frame *f, const aerod_analysis *a, size_t lo, double y)
{
    char buf[420], b[200], e[200], what[80], mach[SVG_NUMBER_MAX];
    svg_number(a->mach[lo].mach, mach);
    snprintf(what, sizeof what, "extended method at Mach %s", mach);
    method_margins(b, sizeof b, "Barrowman", &a->barrowman.margin, &a->barrowman.margin_burnout);
    method_margins(e, sizeof e, what, &a->mach[lo].margin, &a->mach[lo].margin_burnout);
    if (a->barrowman.margin.valid)
        snprintf(buf, sizeof buf, "Static margin: %s; %s", b, e);
    else
        snprintf(buf, sizeof buf, "No static margin: the request gives no CG");
    svg_raw(f->s, "<text id=\"caption\"");
    svg_px(f->s, "x", f->x0);
    svg_px(f->s, "y", y);
    if (a->barrowman.margin.valid)
        svg_data(f->s, "data-margin-calibers", a->barrowman.margin.calibers);
    svg_raw(f->s, ">");
    svg_escaped(f->s, buf);
    svg_raw(f->s, "</text>\n");
}

/* The caption's band lines: the worst case and the verdict's margin, then
 * what the shading is. */
static void draw_band_caption(const frame *f, const aerod_band *b, double y)
{
    char buf[200], at[96];
    aerod_band_worst_text(b, at, sizeof at);
    snprintf(buf, sizeof buf, "Worst case %s; the verdict used the %s margin", at,
             b->nominal ? "nominal" : "worst-case");
    svg_raw(f->s, "<text id=\"caption-band\"");
    svg_px(f->s, "x", f->x0);
    svg_px(f->s, "y", y);
    svg_data(f->s, "data-worst-case-calibers", b->summary->worst_min);
    svg_data(f->s, "data-band-calibers", b->summary->band_at_worst);
    svg_raw(f->s, ">");
    svg_escaped(f->s, buf);
    svg_raw(f->s, "</text>\n");
    svg_text(f->s, f->x0, y + CAPTION_LINE, NULL, NULL,
             "Shaded at each CP: the band in length (method error and the design's tolerances, "
             "root-sum-square)");
}

bool aerod_render_side_view(const aerod_analysis *a, aerod_outbuf *out)
{
    const aero_vehicle *v = &a->p.c.vehicle;
    const aero_geometry *g = &a->p.geometry;
    double k = aerod_side_scale(a);
    double reach = g->max_diameter / 2; /* the farthest the drawing goes from the axis */
    for (size_t i = 0; i < v->n_fin_sets; ++i)
        reach = fmax(reach, g->fin_sets[i].body_radius + v->fin_sets[i].span);
    double half = reach * k + 10;
    aerod_band band;
    bool banded = aerod_render_band(a, &band) && a->n_mach > 0;
    double height = TOP + 2 * half + BOTTOM + (banded ? 2 * CAPTION_LINE : 0);
    svg s;
    svg_init(&s, out);
    frame f = {&s, k, AEROD_SIDE_MARGIN, TOP + half};
    char title[AEROD_MAX_NAME + 32], desc[400], len[SVG_NUMBER_MAX];
    snprintf(title, sizeof title, "Side view%s%s", a->name[0] ? ": " : "", a->name);
    svg_number(aerod_len(a, g->length), len);
    snprintf(desc, sizeof desc,
             "The vehicle to scale, %s %s long, nose tip at the left; a fin of each set above "
             "and below; marks at the CG and the centres of pressure%s.",
             len, a->unit->name,
             banded ? ", each centre of pressure shaded by the static margin's uncertainty in "
                      "length (method error and tolerances, root-sum-square)"
                    : "");
    svg_begin(&s, "side_view", AEROD_SIDE_WIDTH, height, title, desc);
    svg_raw(&s, "<g id=\"vehicle\"");
    svg_data(&s, "data-scale", k);
    svg_px(&s, "data-origin-x", f.x0);
    svg_px(&s, "data-axis-y", f.axis);
    svg_raw(&s, ">\n");
    for (size_t i = 0; i < v->n_fin_sets; ++i) {
        draw_fin(&f, &v->fin_sets[i], &g->fin_sets[i], i, +1);
        draw_fin(&f, &v->fin_sets[i], &g->fin_sets[i], i, -1);
    }
    draw_body(&f, a);
    svg_line(&s, f.x0 - 10, f.axis, X(&f, g->length) + 10, f.axis, "axis");
    svg_raw(&s, "</g>\n");
    size_t lo = aerod_lowest_mach(a);
    svg_raw(&s, "<g id=\"marks\">\n");
    for (size_t i = 0; banded && i < band.n; ++i) {
        const aero_unc_point *pt = &band.points[i];
        if (pt->method == AERO_METHOD_BARROWMAN)
            draw_band(&f, a, "cp-barrowman-band", "#cf222e", pt, half);
        else if (pt->mach == a->mach[lo].mach)
            draw_band(&f, a, "cp-extended-band", "#8250df", pt, half);
    }
    int row = 0;
    if (v->mass.has_cg)
        draw_mark(&f, "cg-launch", "cg", "CG", v->mass.cg, half, row++);
    if (v->mass.has_cg_burnout)
        draw_mark(&f, "cg-burnout", "cg-burnout", "CG burnout", v->mass.cg_burnout, half, row++);
    draw_mark(&f, "cp-barrowman", "cp-barrowman", "CP Barrowman", a->barrowman.cp, half, row++);
    if (a->n_mach > 0) {
        char label[80], mach[SVG_NUMBER_MAX];
        svg_number(a->mach[lo].mach, mach);
        snprintf(label, sizeof label, "CP extended, Mach %s", mach);
        draw_mark(&f, "cp-extended", "cp-extended", label, a->mach[lo].cp, half, row);
    }
    svg_raw(&s, "</g>\n");
    double bottom = height - (banded ? 2 * CAPTION_LINE : 0);
    draw_scale_bar(&f, a, bottom - BOTTOM + 30);
    if (a->n_mach > 0)
        draw_caption(&f, a, lo, bottom - 12);
    if (banded)
        draw_band_caption(&f, &band, bottom - 12 + CAPTION_LINE);
    svg_end(&s);
    return svg_ok(&s);
}
