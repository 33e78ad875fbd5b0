#include "render/render.h"

#include <string.h>

static const char *const NAMES[AEROD_IMAGE_COUNT] = {
    "side_view", "cn_alpha", "cp", "margin", "cd", "alpha_cn", "alpha_cp",
};

const char *aerod_image_name(aerod_image i) { return i < AEROD_IMAGE_COUNT ? NAMES[i] : ""; }

bool aerod_image_of_name(const char *name, aerod_image *out)
{
    for (int i = 0; i < AEROD_IMAGE_COUNT; ++i)
        if (strcmp(name, NAMES[i]) == 0) {
            *out = (aerod_image)i;
            return true;
        }
    return false;
}

bool aerod_image_available(const aerod_analysis *a, aerod_image i)
{
    switch (i) {
    case AEROD_IMAGE_SIDE_VIEW: return true;
    case AEROD_IMAGE_CN_ALPHA:
    case AEROD_IMAGE_CP: return a->n_mach > 0;
    case AEROD_IMAGE_MARGIN: return a->n_mach > 0 && a->p.c.vehicle.mass.has_cg;
    case AEROD_IMAGE_CD: return a->n_mach > 0 && a->has_drag;
    case AEROD_IMAGE_ALPHA_CN:
    case AEROD_IMAGE_ALPHA_CP: return a->n_alpha > 0;
    case AEROD_IMAGE_COUNT: break;
    }
    return false;
}

bool aerod_render_band(const aerod_analysis *a, aerod_band *out)
{
    *out = (aerod_band){0};
    if (!a->has_unc || a->n_unc == 0)
        return false;
    *out = (aerod_band){a->unc, a->n_unc, &a->unc_summary, a->p.c.limits.nominal_margin};
    return true;
}

bool aerod_render_image(const aerod_analysis *a, aerod_image i, aerod_outbuf *out)
{
    if (!aerod_image_available(a, i))
        return false;
    return i == AEROD_IMAGE_SIDE_VIEW ? aerod_render_side_view(a, out)
                                      : aerod_render_plot(a, i, out);
}

/* One image as a JSON string: drawn into a buffer of its own, then quoted. */
static bool write_image(jw *w, const aerod_analysis *a, aerod_image i)
{
    aerod_outbuf svg;
    aerod_outbuf_init(&svg, w->out->limit);
    bool ok = aerod_render_image(a, i, &svg);
    if (ok) {
        jw_kstring(w, aerod_image_name(i), svg.data);
    } else if (svg.failed) {
        aerod_outbuf_fail(w->out, svg.no_memory); /* over the reply's limit, or out of memory */
    } else {
        w->non_finite = true;
    }
    aerod_outbuf_free(&svg);
    return ok;
}

bool aerod_write_render(jw *w, const aerod_analysis *a)
{
    bool ok = true;
    jw_object(w);
    ok = write_image(w, a, AEROD_IMAGE_SIDE_VIEW) && ok;
    jw_key(w, "plots");
    jw_object(w);
    for (int i = AEROD_IMAGE_CN_ALPHA; i < AEROD_IMAGE_COUNT; ++i)
        if (aerod_image_available(a, (aerod_image)i))
            ok = write_image(w, a, (aerod_image)i) && ok;
    jw_object_end(w);
    jw_object_end(w);
    return ok;
}
