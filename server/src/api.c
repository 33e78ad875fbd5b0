#include "api.h"

#include <stdlib.h>
#include <string.h>

#include "aero/aero.h"
#include "json_in.h"
#include "json_out.h"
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

/* Everything after a valid parse: the core's results, written out. */
static int analyze(aerod_route route, const aerod_request *req, aerod_outbuf *out)
{
    aero_geometry g;
    aero_barrowman_result b;
    if (aero_geometry_compute(&req->vehicle, &g) != AERO_OK)
        return internal_error(out, "geometry failed on a validated vehicle");
    aero_status st = route == AEROD_ROUTE_ANALYZE ? aero_barrowman(&req->vehicle, &g, &b) : AERO_OK;
    if (st == AERO_E_DEGENERATE) {
        aerod_errors errs = {0};
        aerod_errors_add(&errs, "degenerate_vehicle", NULL, "/vehicle",
                         "the vehicle's total normal-force slope is not positive: it has no "
                         "centre of pressure (add or enlarge fins)");
        return reply_errors(out, &errs, 400);
    }
    if (st != AERO_OK)
        return internal_error(out, "the Barrowman method failed on a validated vehicle");

    jw w;
    jw_init(&w, out);
    jw_object(&w);
    if (route == AEROD_ROUTE_VALIDATE)
        jw_kbool(&w, "valid", true);
    aerod_write_vehicle(&w, req, &g);
    if (route == AEROD_ROUTE_ANALYZE)
        aerod_write_barrowman(&w, req, &g, &b);
    aerod_write_warnings(&w, req, &g);
    jw_object_end(&w);
    if (!jw_ok(&w)) {
        aerod_outbuf_reset(out);
        return internal_error(out, out->failed ? "the reply exceeds the output limit"
                                               : "a result was not finite");
    }
    return 200;
}

int aerod_api_handle(aerod_route route, const aerod_api_limits *limits, const char *body,
                     size_t len, aerod_outbuf *out)
{
    /* cJSON needs the NUL inside the length it is given. */
    char *text = malloc(len + 1);
    aerod_request *req = malloc(sizeof *req);
    aerod_errors *errs = malloc(sizeof *errs);
    int status;
    if (!text || !req || !errs) {
        status = internal_error(out, "out of memory");
    } else {
        memcpy(text, body, len);
        text[len] = '\0';
        if (aerod_parse_request(text, len, limits, req, errs))
            status = analyze(route, req, out);
        else
            status = reply_errors(out, errs, 400);
    }
    free(text);
    free(req);
    free(errs);
    return status;
}

void aerod_api_error(aerod_outbuf *out, const char *code, const char *message,
                     const char *pointer)
{
    aerod_errors errs = {0};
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
    jw_kbool(&w, "extended", false);
    jw_kbool(&w, "drag", false);
    jw_kbool(&w, "stability", false);
    jw_object_end(&w);
    jw_object_end(&w);
}
