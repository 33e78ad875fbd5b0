#include "api/api.h"
#include "mem/alloc.h"

#include "text/messages.h"

#include <stdlib.h>
#include <string.h>

#include "api/analysis.h"
#include "csv/csv_out.h"
#include "json/json_diag.h"
#include "json/json_in.h"
#include "json/json_drag.h"
#include "json/json_ext.h"
#include "json/json_out.h"
#include "json/json_stability.h"
#include "json/json_summary.h"
#include "render/render.h"
#include "version.h"

aerod_api_limits aerod_api_default_limits(void)
{
    aerod_api_limits l = {201, 91};
    return l;
}

static int reply_errors(aerod_outbuf *out, const aerod_errors *errs, int status)
{
    jw w;
    aerod_outbuf_reset(out);
    jw_init(&w, out);
    aerod_write_errors(&w, errs);
    return jw_ok(&w) ? status : 500;
}

static int internal_error(aerod_outbuf *out, const char *message)
{
    aerod_api_error(out, "internal_error", message, "");
    return 500;
}

int aerod_api_out_of_memory(aerod_outbuf *out)
{
    aerod_api_error(out, "out_of_memory", AEROD_MSG_OUT_OF_MEMORY, "");
    return AEROD_STATUS_OUT_OF_MEMORY;
}

/* This thread's failed allocations so far: a request compares the count at
 * its end with the one at its start. */
static unsigned long failures(void) { return aerod_alloc_now().failures; }

static aerod_run run_of(aerod_route route)
{
    switch (route) {
    case AEROD_ROUTE_VALIDATE: return AEROD_RUN_VALIDATE;
    case AEROD_ROUTE_CHECK: return AEROD_RUN_CHECK;
    case AEROD_ROUTE_ANALYZE:
    case AEROD_ROUTE_RENDER: break;
    }
    return AEROD_RUN_ANALYZE;
}

/* The analyze reply: the blocks the view chose, the summary first. */
static void write_analyze(jw *w, const aerod_analysis *a, unsigned blocks, aero_severity min)
{
    if (blocks & AEROD_BLOCK_SUMMARY)
        aerod_write_summary(w, a, min);
    jw_kstring(w, "units", a->unit->name);
    if (blocks & AEROD_BLOCK_VEHICLE)
        aerod_write_vehicle(w, a);
    if (blocks & AEROD_BLOCK_BARROWMAN)
        aerod_write_barrowman(w, a);
    if (blocks & AEROD_BLOCK_EXTENDED)
        aerod_write_extended(w, a);
    if (blocks & AEROD_BLOCK_AT_MACH)
        aerod_write_at_mach(w, a);
    if (blocks & AEROD_BLOCK_DRAG)
        aerod_write_drag(w, a);
    /* Like the margins, the block needs a CG; without one the NO_CG
     * finding is among the warnings. */
    if ((blocks & (AEROD_BLOCK_STABILITY | AEROD_BLOCK_UNCERTAINTY)) && a->stab.has_margin)
        aerod_write_stability(w, a);
    if (blocks & AEROD_BLOCK_WARNINGS)
        aerod_write_warnings(w, a, min);
}

/* The reply of a route from the analysis. */
static void write_reply(jw *w, aerod_route route, const aerod_analysis *a, const aerod_view *req,
                        const aerod_view *over)
{
    if (route == AEROD_ROUTE_CHECK) {
        aerod_write_check(w, a);
        return;
    }
    if (route == AEROD_ROUTE_RENDER) {
        aerod_write_render(w, a);
        return;
    }
    jw_object(w);
    if (route == AEROD_ROUTE_ANALYZE) {
        write_analyze(w, a, aerod_view_blocks(req, over), aerod_view_min_severity(req, over));
    } else {
        jw_kbool(w, "valid", true);
        jw_kstring(w, "units", a->unit->name);
        aerod_write_vehicle(w, a);
        aerod_write_warnings(w, a, AERO_INFO);
    }
    jw_object_end(w);
}

/* Everything after a valid parse: the core's results, written out; the
 * analysis handed to the caller when it asks for it. */
static int analyze(aerod_route route, const aerod_request *req, const aerod_csv_table *csv,
                   const aerod_view *view, aerod_outbuf *out, aerod_errors *errs,
                   aerod_analysis **keep)
{
    aerod_analysis *a = NULL;
    bool sensitivities = route == AEROD_ROUTE_ANALYZE && !csv &&
                         (aerod_view_blocks(&req->view, view) & AEROD_BLOCK_UNCERTAINTY);
    int status = aerod_analysis_run(run_of(route), req, sensitivities, &a, errs);
    if (status == 0) {
        /* The reply's size, about (a few kB of vehicle and warnings, some
         * hundred bytes a Mach number and an angle): one allocation. */
        aerod_outbuf_reserve(out, 8192 + 640 * a->n_mach + 160 * a->n_alpha);
        jw w;
        jw_init(&w, out);
        bool ok;
        if (csv) {
            ok = aerod_write_csv(out, a, *csv);
        } else {
            write_reply(&w, route, a, &req->view, view);
            ok = jw_ok(&w);
        }
        status = 200;
        if (!ok) {
            bool over = out->failed && !out->no_memory;
            aerod_outbuf_reset(out);
            errs->n = errs->total = 0;
            aerod_errors_add(errs, "internal_error", NULL, "", "%s",
                             over ? AEROD_MSG_THE_REPLY_EXCEEDS_THE_OUTPUT
                                  : AEROD_MSG_A_RESULT_WAS_NOT_FINITE);
            status = reply_errors(out, errs, 500);
        }
    } else {
        status = reply_errors(out, errs, status);
    }
    if (keep && status == 200)
        *keep = a;
    else
        aerod_analysis_free(a);
    return status;
}

/* The flags of `aerod check` over the request's own values. */
static void apply_overrides(const aerod_check_overrides *o, aerod_request *r)
{
    if (!o)
        return;
    aero_stability_limits *l = &r->c.limits;
    aero_flight *f = &r->c.flight;
    if (o->has_min_margin)
        l->min_margin = o->min_margin;
    if (o->has_recommended_margin) {
        l->has_recommended_margin = true;
        l->recommended_margin = o->recommended_margin;
    }
    if (o->has_weathercock)
        l->weathercock = o->weathercock;
    if (o->nominal)
        l->nominal_margin = true;
    if (o->has_slender_calibers)
        l->slender_calibers = o->slender_calibers;
    if (o->has_gust_limit)
        l->gust_limit_deg = o->gust_limit_deg;
    if (o->has_profile) {
        f->has_profile = true;
        f->profile = (aero_profile)o->profile;
    }
    if (o->has_stage)
        f->stage = o->stage;
    if (o->has_peak_mach) {
        f->has_peak_mach = true;
        f->peak_mach = o->peak_mach;
    }
    if (o->has_peak_altitude) {
        f->has_peak_altitude = true;
        f->peak_altitude = o->peak_altitude;
    }
    if (o->has_wind_speed) {
        f->has_wind_speed = true;
        f->wind_speed = o->wind_speed;
    }
    if (o->has_rail_exit_speed) {
        f->has_rail_exit_speed = true;
        f->rail_exit_speed = o->rail_exit_speed;
    }
}

static int handle(aerod_route route, const aerod_api_limits *limits,
                  const aerod_check_overrides *overrides, const aerod_csv_table *csv,
                  const aerod_view *view, const char *body, size_t len, aerod_outbuf *out,
                  aerod_errors *errs, aerod_analysis **keep)
{
    /* cJSON needs the NUL inside the length it is given. */
    unsigned long failed = failures();
    char *text = aerod_malloc(len + 1);
    aerod_request *req = aerod_malloc(sizeof *req);
    int status = AEROD_STATUS_OUT_OF_MEMORY;
    if (text && req) {
        memcpy(text, body, len);
        text[len] = '\0';
        if (aerod_parse_request(text, len, limits, req, errs)) {
            apply_overrides(overrides, req);
            status = analyze(route, req, csv, view, out, errs, keep);
        } else {
            status = reply_errors(out, errs, 400);
        }
    }
    aerod_free(text);
    aerod_free(req);
    if (failures() == failed)
        return status;
    if (keep) {
        aerod_analysis_free(*keep);
        *keep = NULL;
    }
    return aerod_api_out_of_memory(out);
}

int aerod_api_handle(aerod_route route, const aerod_api_limits *limits, const char *body,
                     size_t len, aerod_outbuf *out)
{
    aerod_errors *errs = aerod_malloc(sizeof *errs);
    if (!errs)
        return aerod_api_out_of_memory(out);
    int status = handle(route, limits, NULL, NULL, NULL, body, len, out, errs, NULL);
    aerod_free(errs);
    return status;
}

int aerod_api_analyze(const aerod_api_limits *limits, const aerod_view *view, const char *body,
                      size_t len, aerod_outbuf *out)
{
    aerod_errors *errs = aerod_malloc(sizeof *errs);
    if (!errs)
        return aerod_api_out_of_memory(out);
    int status = handle(AEROD_ROUTE_ANALYZE, limits, NULL, NULL, view, body, len, out, errs, NULL);
    aerod_free(errs);
    return status;
}

int aerod_api_analyze_csv(const aerod_api_limits *limits, aerod_csv_table table, const char *body,
                          size_t len, aerod_outbuf *out)
{
    aerod_errors *errs = aerod_malloc(sizeof *errs);
    if (!errs)
        return aerod_api_out_of_memory(out);
    int status = handle(AEROD_ROUTE_ANALYZE, limits, NULL, &table, NULL, body, len, out, errs,
                        NULL);
    aerod_free(errs);
    return status;
}

int aerod_api_check(const aerod_api_limits *limits, const aerod_check_overrides *overrides,
                    const char *body, size_t len, aerod_outbuf *out, aerod_errors *errs,
                    aerod_analysis **analysis)
{
    errs->n = errs->total = 0;
    *analysis = NULL;
    return handle(AEROD_ROUTE_CHECK, limits, overrides, NULL, NULL, body, len, out, errs, analysis);
}

int aerod_api_analysis(const aerod_api_limits *limits, const char *body, size_t len,
                       aerod_outbuf *out, aerod_analysis **analysis)
{
    *analysis = NULL;
    unsigned long failed = failures();
    aerod_errors *errs = aerod_malloc(sizeof *errs);
    char *text = aerod_malloc(len + 1);
    aerod_request *req = aerod_malloc(sizeof *req);
    int status = AEROD_STATUS_OUT_OF_MEMORY;
    if (errs && text && req) {
        memcpy(text, body, len);
        text[len] = '\0';
        if (!aerod_parse_request(text, len, limits, req, errs))
            status = reply_errors(out, errs, 400);
        else if ((status = aerod_analysis_run(AEROD_RUN_ANALYZE, req, false, analysis, errs)) != 0)
            status = reply_errors(out, errs, status);
        else
            status = 200;
    }
    aerod_free(text);
    aerod_free(req);
    aerod_free(errs);
    if (failures() != failed)
        status = aerod_api_out_of_memory(out);
    if (status != 200) {
        aerod_analysis_free(*analysis);
        *analysis = NULL;
    }
    return status;
}

int aerod_api_render_image(const aerod_api_limits *limits, const char *image, const char *body,
                           size_t len, aerod_outbuf *out)
{
    aerod_image img;
    if (!aerod_image_of_name(image, &img)) {
        aerod_api_error(out, "invalid_value", AEROD_MSG_IMAGE_NAME, "");
        return 400;
    }
    aerod_analysis *a;
    int status = aerod_api_analysis(limits, body, len, out, &a);
    if (status != 200)
        return status;
    if (!aerod_image_available(a, img)) {
        aerod_analysis_free(a);
        aerod_api_error(out, "invalid_value", AEROD_MSG_IMAGE_NOT_AVAILABLE, "");
        return 400;
    }
    unsigned long failed = failures();
    bool ok = aerod_render_image(a, img, out);
    aerod_analysis_free(a);
    if (failures() != failed)
        return aerod_api_out_of_memory(out);
    if (ok)
        return 200;
    bool over = out->failed;
    return internal_error(out, over ? AEROD_MSG_THE_REPLY_EXCEEDS_THE_OUTPUT
                                    : AEROD_MSG_A_RESULT_WAS_NOT_FINITE);
}

void aerod_api_error(aerod_outbuf *out, const char *code, const char *message, const char *pointer)
{
    aerod_errors errs; /* 21 kB: not zeroed, each error is written whole as it is added */
    errs.n = errs.total = 0;
    aerod_errors_add(&errs, code, NULL, pointer, "%s", message);
    jw w;
    aerod_outbuf_reset(out);
    jw_init(&w, out);
    aerod_write_errors(&w, &errs);
}

void aerod_api_version(aerod_outbuf *out)
{
    jw w;
    jw_init(&w, out);
    jw_object(&w);
    jw_kstring(&w, "name", "aerod");
    jw_kstring(&w, "version", AEROD_VERSION);
    jw_kstring(&w, "build", AEROD_BUILD);
    jw_key(&w, "methods");
    jw_object(&w);
    jw_kbool(&w, "barrowman", true);
    jw_kbool(&w, "extended", true);
    jw_kbool(&w, "drag", true);
    jw_kbool(&w, "stability", true);
    jw_object_end(&w);
    jw_object_end(&w);
}
