/* Pictures of an analysis: the side view to scale and the plots, as SVG,
 * the same drawings for POST /v1/render, `aerod render` and the web page.
 * They draw only what aerod_analysis holds (docs/render.md gives the scale
 * and the ids of the marks). */
#ifndef AEROD_RENDER_H
#define AEROD_RENDER_H

#include <stdbool.h>
#include "api/analysis.h"
#include "json/jw.h"
#include "json/outbuf.h"

typedef enum {
    AEROD_IMAGE_SIDE_VIEW,
    AEROD_IMAGE_CN_ALPHA,   /* CN_alpha vs Mach: extended (tolerance band), Barrowman */
    AEROD_IMAGE_CP,         /* CP vs Mach */
    AEROD_IMAGE_MARGIN,     /* static margin vs Mach: with a CG */
    AEROD_IMAGE_CD,         /* total CD vs Mach: with the drag */
    AEROD_IMAGE_ALPHA_CN,   /* CN vs angle of attack: with an angle sweep */
    AEROD_IMAGE_ALPHA_CP,   /* CP vs angle of attack: with an angle sweep */
    AEROD_IMAGE_COUNT
} aerod_image;

/* The side view: SIDE_WIDTH user units wide, the vehicle's length mapped
 * onto SIDE_WIDTH - 2 SIDE_MARGIN, its nose tip at x = SIDE_MARGIN. */
#define AEROD_SIDE_WIDTH 960.0
#define AEROD_SIDE_MARGIN 40.0

/* "side_view", "cn_alpha", "cp", "margin", "cd", "alpha_cn", "alpha_cp". */
const char *aerod_image_name(aerod_image i);
/* The image of a name; false for none. */
bool aerod_image_of_name(const char *name, aerod_image *out);
/* Whether the analysis has what the image shows (a CG, the drag, an angle sweep). */
bool aerod_image_available(const aerod_analysis *a, aerod_image i);
/* The user units per metre of the side view. */
double aerod_side_scale(const aerod_analysis *a);

/* Appends the SVG document of the image to out; false when out failed or a
 * number was not finite (out is incomplete then). */
bool aerod_render_image(const aerod_analysis *a, aerod_image i, aerod_outbuf *out);

/* The reply of POST /v1/render: {"side_view": "<svg...", "plots": {...}}.
 * false when an image could not be drawn. */
bool aerod_write_render(jw *w, const aerod_analysis *a);

/* The margins' uncertainty the drawings band (docs/uncertainty.md): its
 * points, Barrowman's first, then one per Mach of the envelope (the sweep
 * up to the peak Mach), in the sweep's order; which margin the verdict
 * used. */
typedef struct {
    const aero_unc_point *points;
    size_t n;
    const aero_uncertainty_summary *summary;
    bool nominal;
} aerod_band;

/* Internal to render/: the band of the analysis (false: none, as without a
 * CG), and one function per drawing. */
bool aerod_render_band(const aerod_analysis *a, aerod_band *out);
/* "0.72 cal (extended, Mach 0.9; band 0.68 cal)": the worst case, rounded
 * as the captions round margins. */
void aerod_band_worst_text(const aerod_band *b, char *buf, size_t cap);
bool aerod_render_side_view(const aerod_analysis *a, aerod_outbuf *out);
bool aerod_render_plot(const aerod_analysis *a, aerod_image i, aerod_outbuf *out);

#endif
