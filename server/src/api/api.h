/* The API of aerod independent of transport: one JSON request body in, one
 * JSON reply and an HTTP status out. The CLI and the HTTP daemon both call
 * these, so `aerod analyze FILE` prints exactly what POST /v1/analyze returns. */
#ifndef AEROD_API_H
#define AEROD_API_H

#include <stdbool.h>
#include <stddef.h>
#include "aero/stability.h"
#include "api/errors.h"
#include "csv/csv_out.h"
#include "api/view.h"
#include "json/outbuf.h"

typedef enum {
    AEROD_ROUTE_ANALYZE,   /* POST /v1/analyze */
    AEROD_ROUTE_VALIDATE,  /* POST /v1/validate */
    AEROD_ROUTE_CHECK,     /* POST /v1/check: the stability verdict of one vehicle */
    AEROD_ROUTE_RENDER     /* POST /v1/render: the pictures (render/render.h), as SVG strings */
} aerod_route;

/* The hard cap of any sweep; the limits below may not exceed it. It is the
 * stability analysis's: that orders the angles on its stack, at most
 * AERO_STAB_MAX_ALPHA of them; the Mach sweep has the same cap. */
#define AEROD_API_MAX_POINTS AERO_STAB_MAX_ALPHA

typedef struct aerod_analysis aerod_analysis;

typedef struct {
    size_t max_mach_points;   /* longest Mach sweep accepted */
    size_t max_alpha_points;  /* longest angle-of-attack sweep accepted */
} aerod_api_limits;

/* Defaults for the limits above. */
aerod_api_limits aerod_api_default_limits(void);

/* The status of a request during which an allocation failed (mem/alloc.h),
 * whatever the code that met the NULL made of it: never the client's fault. */
#define AEROD_STATUS_OUT_OF_MEMORY 503

/* Handles one request body (need not be NUL-terminated). Writes the reply JSON
 * into out and returns the HTTP status: 200, or 400 for any bad input (syntax,
 * schema, range, or a physically inconsistent vehicle; the body is the error
 * document), 500 (a reply over out->limit, or a result that is not finite), or
 * 503 when an allocation failed (the out_of_memory error document; out is
 * failed, without it, when even that could not be written). */
int aerod_api_handle(aerod_route route, const aerod_api_limits *limits, const char *body,
                     size_t len, aerod_outbuf *out);

/* POST /v1/analyze and `aerod analyze` with the query's or the command
 * line's include and min_severity (view; NULL: the request's own). */
int aerod_api_analyze(const aerod_api_limits *limits, const aerod_view *view, const char *body,
                      size_t len, aerod_outbuf *out);

/* POST /v1/analyze with Accept: text/csv, and `aerod analyze --format csv`:
 * as aerod_api_handle(AEROD_ROUTE_ANALYZE, ...), but with 200 out holds the
 * CSV table (csv/csv_out.h); any other status, the JSON error document. */
int aerod_api_analyze_csv(const aerod_api_limits *limits, aerod_csv_table table, const char *body,
                          size_t len, aerod_outbuf *out);

/* Values `aerod check` takes from its flags; each one set replaces the
 * request's (its flight object, its launch block). */
typedef struct {
    bool has_min_margin;
    double min_margin;              /* calibres */
    bool has_recommended_margin;
    double recommended_margin;      /* calibres */
    bool has_weathercock;
    double weathercock;             /* calibres */
    bool has_slender_calibers;
    double slender_calibers;
    bool has_gust_limit;
    double gust_limit_deg;
    bool has_profile;
    int profile;                    /* aero_profile */
    bool has_stage;
    int stage;                      /* 1 or 2 */
    bool has_peak_mach;
    double peak_mach;
    bool has_peak_altitude;
    double peak_altitude;           /* m */
    bool has_wind_speed;
    double wind_speed;              /* m/s */
    bool has_rail_exit_speed;
    double rail_exit_speed;         /* m/s */
    bool nominal;                   /* the thresholds on the nominal margin (--nominal) */
} aerod_check_overrides;

/* POST /v1/check with the overrides (NULL: none), for `aerod check`: as
 * aerod_api_handle(AEROD_ROUTE_CHECK, ...), and with 200 the analysis the
 * reply was written from (the caller frees it with aerod_analysis_free),
 * otherwise the errors of the error document in errs. */
int aerod_api_check(const aerod_api_limits *limits, const aerod_check_overrides *overrides,
                    const char *body, size_t len, aerod_outbuf *out, aerod_errors *errs,
                    aerod_analysis **analysis);

/* POST /v1/render?image=NAME: 200 with the one SVG document in out
 * (image/svg+xml), or the error document: 400 for a bad request as
 * /v1/analyze gives it, or for a NAME that is no image of this request
 * (invalid_value); 500 as aerod_api_handle. */
int aerod_api_render_image(const aerod_api_limits *limits, const char *image, const char *body,
                           size_t len, aerod_outbuf *out);

/* The analysis of a request (as /v1/analyze runs it) for a caller that
 * draws from it, `aerod render`: 200 with *analysis (freed with
 * aerod_analysis_free) and out untouched, or the error document in out and
 * its status. */
int aerod_api_analysis(const aerod_api_limits *limits, const char *body, size_t len,
                       aerod_outbuf *out, aerod_analysis **analysis);

/* The out_of_memory error document in out; returns AEROD_STATUS_OUT_OF_MEMORY. */
int aerod_api_out_of_memory(aerod_outbuf *out);

/* Writes a JSON error document {"error": {...}, "errors": [...]} with a single
 * error, for errors found by the transport (413, 415, 404, ...). pointer may
 * be "" for the whole document. */
void aerod_api_error(aerod_outbuf *out, const char *code, const char *message, const char *pointer);

/* The body of GET /v1/version. */
void aerod_api_version(aerod_outbuf *out);

#endif
