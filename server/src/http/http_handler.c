#define _POSIX_C_SOURCE 200809L
#include "http/http_handler.h"
#include "mem/alloc.h"

#include <arpa/inet.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/socket.h>
#include "api/api.h"
#include "http/http_cors.h"
#include "http/http_gzip.h"
#include "http/http_log.h"
#include "http/http_request.h"
#include "http/http_route.h"
#include "import/import.h"
#include "text/messages.h"
#include "json/outbuf.h"

#define SMALL_BODY_LIMIT 4096 /* error documents and /v1/version */
/* A chunked body's first buffer: the example requests are under 1 kB. A
 * body with a Content-Length gets a buffer of that size at once. */
#define BODY_INITIAL_CAP 1024
/* Out of memory is passing: the client may retry after this many seconds. */
#define RETRY_AFTER_SECONDS "1"

/* The out_of_memory document for when even it could not be written. */
static const char out_of_memory_body[] =
    "{\"error\":{\"code\":\"out_of_memory\",\"message\":\"out of memory\",\"pointer\":\"\"},"
    "\"errors\":[{\"code\":\"out_of_memory\",\"message\":\"out of memory\",\"pointer\":\"\"}]}";

static const char health_body[] = "{\"status\":\"ok\"}";
static const char ready_body[] = "{\"status\":\"ready\"}";

/* State of one request, from its first access-handler call to completion. */
typedef struct {
    aerod_http_route route;
    aerod_http_reject reject;  /* status 0: none */
    char *body;
    size_t len, cap;
    size_t received;           /* every body byte seen, kept or not */
    size_t max_body;           /* this route's body limit */
    bool answered;             /* its 413 went straight to the socket */
    size_t announced;          /* Content-Length, 0 when none (chunked) */
    unsigned status;           /* queued, for the log; 0: none */
    size_t bytes;
    struct timespec start;
    char method[40], path[600], peer[64];  /* logfmt values */
} request;

typedef struct {
    unsigned status;
    const char *content_type;  /* NULL: no body */
    const void *data;
    size_t len;
    char *owned;               /* malloc'd data MHD frees with the response, or NULL */
    const char *allow;         /* Allow header, or NULL */
    bool preflight;
    const char *etag;          /* an embedded file's ETag, or NULL */
    bool close;                /* Connection: close */
    bool gzip;                 /* the body is gzip'ed */
} reply;

/* The page may load scripts, styles, images and API calls from the
 * daemon's own origin only; nothing inline, no framing. On every reply:
 * an API reply or SVG opened directly gets the same lock-down. */
static const char content_security_policy[] =
    "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self'; "
    "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

static void remember_for_log(request *rq, struct MHD_Connection *c, const char *url,
                             const char *method)
{
    aerod_http_log_value(rq->method, sizeof rq->method, method, strlen(method));
    aerod_http_log_value(rq->path, sizeof rq->path, url, strlen(url));
    char addr[INET6_ADDRSTRLEN] = "-";
    const union MHD_ConnectionInfo *ci = MHD_get_connection_info(
        c, MHD_CONNECTION_INFO_CLIENT_ADDRESS);
    if (ci != NULL && ci->client_addr != NULL) {
        const struct sockaddr *sa = ci->client_addr;
        if (sa->sa_family == AF_INET)
            inet_ntop(AF_INET, &((const struct sockaddr_in *)(const void *)sa)->sin_addr, addr,
                      sizeof addr);
        else if (sa->sa_family == AF_INET6)
            inet_ntop(AF_INET6, &((const struct sockaddr_in6 *)(const void *)sa)->sin6_addr, addr,
                      sizeof addr);
    }
    aerod_http_log_value(rq->peer, sizeof rq->peer, addr, strlen(addr));
}

static bool add_headers(const aerod_http_server *srv, struct MHD_Connection *c,
                        struct MHD_Response *r, const reply *rep)
{
    if (rep->content_type != NULL &&
        MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_TYPE, rep->content_type) != MHD_YES)
        return false;
    if (MHD_add_response_header(r, "X-Content-Type-Options", "nosniff") != MHD_YES ||
        MHD_add_response_header(r, "Content-Security-Policy", content_security_policy) != MHD_YES)
        return false;
    /* Embedded files change only with the binary: revalidate each time, by ETag. */
    if (rep->etag != NULL &&
        (MHD_add_response_header(r, MHD_HTTP_HEADER_ETAG, rep->etag) != MHD_YES ||
         MHD_add_response_header(r, MHD_HTTP_HEADER_CACHE_CONTROL, "no-cache") != MHD_YES))
        return false;
    if (rep->allow != NULL &&
        MHD_add_response_header(r, MHD_HTTP_HEADER_ALLOW, rep->allow) != MHD_YES)
        return false;
    if (rep->status == MHD_HTTP_SERVICE_UNAVAILABLE &&
        MHD_add_response_header(r, MHD_HTTP_HEADER_RETRY_AFTER, RETRY_AFTER_SECONDS) != MHD_YES)
        return false;
    if ((rep->close || atomic_load(&srv->stopping)) &&
        MHD_add_response_header(r, MHD_HTTP_HEADER_CONNECTION, "close") != MHD_YES)
        return false;
    const char *origin = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Origin");
    return aerod_http_cors_headers(r, srv->cfg, origin, rep->preflight ? rep->allow : NULL);
}

/* Whether this reply goes out gzip'ed: a body worth it, and a client that
 * takes gzip. Such a reply varies by Accept-Encoding either way. */
static bool gzip_varies(const char *content_type, size_t len)
{
    return content_type != NULL && len >= AEROD_GZIP_MIN_BYTES;
}

static bool gzip_wanted(struct MHD_Connection *c, const char *content_type, size_t len)
{
    return gzip_varies(content_type, len) &&
           aerod_http_accepts_gzip(
               MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_ACCEPT_ENCODING));
}

/* The one Vary header: CORS's Origin when that is there, Accept for
 * /v1/analyze (JSON or CSV), Accept-Encoding for a reply gzip may change. */
static bool add_vary(struct MHD_Response *r, const request *rq, const reply *rep)
{
    bool accept = rq->route.kind == AEROD_HTTP_ANALYZE && !rep->preflight;
    /* A 304 names what its 200 would (RFC 9110 15.4.5). */
    bool encoding = gzip_varies(rep->content_type, rep->len) ||
                    (rq->route.kind == AEROD_HTTP_ASSET && rq->route.asset != NULL &&
                     gzip_varies(rq->route.content_type, rq->route.asset->len));
    if (!accept && !encoding)
        return true;
    const char *vary = MHD_get_response_header(r, MHD_HTTP_HEADER_VARY);
    char all[64];
    snprintf(all, sizeof all, "%s%s%s%s%s", vary ? vary : "", vary ? ", " : "",
             accept ? "Accept" : "", accept && encoding ? ", " : "",
             encoding ? "Accept-Encoding" : "");
    return (vary == NULL || MHD_del_response_header(r, MHD_HTTP_HEADER_VARY, vary) == MHD_YES) &&
           MHD_add_response_header(r, MHD_HTTP_HEADER_VARY, all) == MHD_YES;
}

/* rep's body replaced by its gzip'ed copy, when the client wants that;
 * false: out of memory. */
static bool gzip_reply(struct MHD_Connection *c, reply *rep)
{
    if (!gzip_wanted(c, rep->content_type, rep->len))
        return true;
    size_t len = 0;
    char *z = aerod_http_gzip(rep->data, rep->len, &len);
    if (z == NULL)
        return false;
    aerod_free(rep->owned);
    rep->data = rep->owned = z;
    rep->len = len;
    rep->gzip = true;
    return true;
}

static enum MHD_Result queue_out_of_memory(const aerod_http_server *srv, struct MHD_Connection *c,
                                           request *rq);

static enum MHD_Result queue(const aerod_http_server *srv, struct MHD_Connection *c, request *rq,
                             const reply *asked)
{
    reply rep = *asked;
    if (!gzip_reply(c, &rep)) {
        aerod_free(rep.owned);
        return queue_out_of_memory(srv, c, rq); /* under 1 kB: never gzip'ed */
    }
    struct MHD_IoVec iov = {rep.data, rep.len};
    /* The iovec form takes const data; MHD skips an empty element. */
    struct MHD_Response *r = MHD_create_response_from_iovec(
        &iov, 1, rep.owned != NULL ? aerod_free : NULL, rep.owned);
    if (r == NULL) {
        aerod_free(rep.owned);
        return MHD_NO;
    }
    enum MHD_Result ok = add_headers(srv, c, r, &rep) && add_vary(r, rq, asked) &&
                                 (!rep.gzip ||
                                  MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_ENCODING,
                                                          "gzip") == MHD_YES)
                             ? MHD_queue_response(c, rep.status, r)
                             : MHD_NO;
    MHD_destroy_response(r);
    if (ok == MHD_YES) {
        rq->status = rep.status;
        rq->bytes = rep.len;
    }
    return ok;
}

/* Queues out's contents (taken) as a reply of that media type; close:
 * the connection ends with it. */
static enum MHD_Result queue_taken_closing(const aerod_http_server *srv, struct MHD_Connection *c,
                                           request *rq, unsigned status, aerod_outbuf *out,
                                           const char *content_type, const char *allow, bool close)
{
    bool no_memory = out->failed && out->no_memory;
    size_t len = 0;
    char *data = out->failed ? NULL : aerod_outbuf_take(out, &len);
    aerod_outbuf_free(out);
    if (no_memory)
        return queue_out_of_memory(srv, c, rq);
    if (data == NULL)
        return MHD_NO;
    reply rep = {.status = status,
                 .content_type = content_type,
                 .data = data,
                 .len = len,
                 .owned = data,
                 .allow = allow,
                 .close = close};
    return queue(srv, c, rq, &rep);
}

static enum MHD_Result queue_taken(const aerod_http_server *srv, struct MHD_Connection *c,
                                   request *rq, unsigned status, aerod_outbuf *out,
                                   const char *content_type, const char *allow)
{
    return queue_taken_closing(srv, c, rq, status, out, content_type, allow, false);
}

/* Queues out's contents (taken) as a JSON reply. */
static enum MHD_Result queue_json(const aerod_http_server *srv, struct MHD_Connection *c,
                                  request *rq, unsigned status, aerod_outbuf *out,
                                  const char *allow)
{
    return queue_taken(srv, c, rq, status, out, "application/json", allow);
}

static enum MHD_Result queue_error_closing(const aerod_http_server *srv, struct MHD_Connection *c,
                                           request *rq, unsigned status, const char *code,
                                           const char *message, bool close)
{
    aerod_outbuf out;
    aerod_outbuf_init(&out, SMALL_BODY_LIMIT);
    aerod_api_error(&out, code, message, "");
    const char *allow = status == MHD_HTTP_METHOD_NOT_ALLOWED ? rq->route.allow : NULL;
    return queue_taken_closing(srv, c, rq, status, &out, "application/json", allow, close);
}

static enum MHD_Result queue_error(const aerod_http_server *srv, struct MHD_Connection *c,
                                   request *rq, unsigned status, const char *code,
                                   const char *message)
{
    return queue_error_closing(srv, c, rq, status, code, message, false);
}

/* A fixed JSON document, n bytes of static data. */
static enum MHD_Result queue_fixed_json(const aerod_http_server *srv, struct MHD_Connection *c,
                                        request *rq, unsigned status, const char *doc, size_t n)
{
    reply rep = {.status = status, .content_type = "application/json", .data = doc, .len = n};
    return queue(srv, c, rq, &rep);
}

/* 503 with the out_of_memory document, which needs no allocation of ours. */
static enum MHD_Result queue_out_of_memory(const aerod_http_server *srv, struct MHD_Connection *c,
                                           request *rq)
{
    return queue_fixed_json(srv, c, rq, MHD_HTTP_SERVICE_UNAVAILABLE, out_of_memory_body,
                            sizeof out_of_memory_body - 1);
}

static enum MHD_Result queue_reject(const aerod_http_server *srv, struct MHD_Connection *c,
                                    request *rq)
{
    if (rq->reject.status == MHD_HTTP_SERVICE_UNAVAILABLE)
        return queue_out_of_memory(srv, c, rq);
    return queue_error_closing(srv, c, rq, rq->reject.status, rq->reject.code, rq->reject.message,
                               rq->reject.close);
}

/* The 503 when not even a request's state could be allocated: MHD's own
 * response from the static document, and the connection closed. */
static enum MHD_Result queue_without_state(struct MHD_Connection *c)
{
    struct MHD_Response *r = MHD_create_response_from_buffer(sizeof out_of_memory_body - 1,
                                                             (void *)(uintptr_t)out_of_memory_body,
                                                             MHD_RESPMEM_PERSISTENT);
    if (r == NULL)
        return MHD_NO;
    enum MHD_Result ok =
        MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_TYPE, "application/json") == MHD_YES &&
                MHD_add_response_header(r, MHD_HTTP_HEADER_RETRY_AFTER, RETRY_AFTER_SECONDS) ==
                    MHD_YES &&
                MHD_add_response_header(r, MHD_HTTP_HEADER_CONNECTION, "close") == MHD_YES
            ? MHD_queue_response(c, MHD_HTTP_SERVICE_UNAVAILABLE, r)
            : MHD_NO;
    MHD_destroy_response(r);
    return ok;
}

static enum MHD_Result begin(aerod_http_server *srv, struct MHD_Connection *c, const char *url,
                             const char *method, const char *version, void **con_cls)
{
    request *rq = aerod_calloc(1, sizeof *rq);
    if (rq == NULL)
        return queue_without_state(c);
    aerod_http_guard_phase(srv->guard, c, AEROD_GUARD_BODY);
    clock_gettime(CLOCK_MONOTONIC, &rq->start);
    *con_cls = rq;
    atomic_fetch_add(&srv->in_flight, 1);
    if (!srv->cfg->quiet)
        remember_for_log(rq, c, url, method);
    bool found = aerod_http_route_find(aerod_http_target_path(url), &rq->route);
    bool has_body;
    rq->max_body = found && rq->route.kind == AEROD_HTTP_IMPORT ? srv->cfg->max_import_body
                                                                : srv->cfg->max_body;
    aerod_http_check_request(c, found ? &rq->route : NULL, method, version, rq->max_body,
                             &rq->reject, &has_body);
    const char *cl = MHD_lookup_connection_value(c, MHD_HEADER_KIND,
                                                 MHD_HTTP_HEADER_CONTENT_LENGTH);
    rq->announced = cl != NULL ? strtoull(cl, NULL, 10) : 0; /* over max_body: rejected */
    /* Queued now, the rejection makes MHD skip the body and close the
     * connection: wanted when a body is coming. Without one, reply on the
     * next call so the connection stays open. */
    if (rq->reject.status != 0 && has_body)
        return queue_reject(srv, c, rq);
    return MHD_YES;
}

/* libmicrohttpd 0.9.75 queues a reply only before a body or after all of
 * it (MHD_queue_response refuses while one is arriving), so a chunked body
 * over the limit would be read to its end, however long, before its 413.
 * The 413 is written to the socket at once instead and the write side
 * shut: the client reads one complete reply and an end of stream. With the
 * headers every reply has, CORS's included, so that a page reads the 413;
 * when its document cannot be allocated, the fixed out_of_memory 503.
 * false: the socket took less than all of it (then the connection is
 * closed). */
static bool answer_too_large_now(const aerod_http_server *srv, struct MHD_Connection *c,
                                 request *rq)
{
    const union MHD_ConnectionInfo *ci = MHD_get_connection_info(c,
                                                                 MHD_CONNECTION_INFO_CONNECTION_FD);
    if (ci == NULL)
        return false;
    aerod_outbuf doc;
    aerod_outbuf_init(&doc, SMALL_BODY_LIMIT);
    aerod_api_error(&doc, rq->reject.code, rq->reject.message, "");
    bool oom = doc.failed;
    const char *body = oom ? out_of_memory_body : doc.data;
    size_t len = oom ? sizeof out_of_memory_body - 1 : doc.len;
    char date[40], cors[400], head[1024];
    struct tm tm;
    time_t now = time(NULL);
    strftime(date, sizeof date, "%a, %d %b %Y %H:%M:%S GMT", gmtime_r(&now, &tm));
    aerod_http_cors_lines(cors, sizeof cors, srv->cfg,
                          MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Origin"));
    int n = snprintf(head, sizeof head,
                     "HTTP/1.1 %s\r\nDate: %s\r\n"
                     "Content-Type: application/json\r\nContent-Length: %zu\r\n"
                     "Connection: close\r\n%sX-Content-Type-Options: nosniff\r\n"
                     "Content-Security-Policy: %s\r\n%s\r\n",
                     oom ? "503 Service Unavailable" : "413 Content Too Large", date, len,
                     oom ? "Retry-After: " RETRY_AFTER_SECONDS "\r\n" : "", content_security_policy,
                     cors);
    bool sent = n > 0 && (size_t)n < sizeof head &&
                send(ci->connect_fd, head, (size_t)n, MSG_NOSIGNAL) == n &&
                send(ci->connect_fd, body, len, MSG_NOSIGNAL) == (ssize_t)len;
    if (sent) {
        shutdown(ci->connect_fd, SHUT_WR);
        rq->status = oom ? MHD_HTTP_SERVICE_UNAVAILABLE : MHD_HTTP_CONTENT_TOO_LARGE;
        rq->bytes = len;
    }
    aerod_outbuf_free(&doc);
    return sent;
}

/* false: close the connection (out of memory, a 413 that could not be
 * sent, or a body still coming well after its 413). */
static bool take_body(const aerod_http_server *srv, struct MHD_Connection *c, request *rq,
                      const char *data, size_t n)
{
    size_t max = rq->max_body;
    rq->received = n > SIZE_MAX - rq->received ? SIZE_MAX : rq->received + n;
    if (rq->received > max) {
        if (!rq->answered) {
            aerod_free(rq->body);
            rq->body = NULL;
            rq->len = rq->cap = 0;
            aerod_http_reject_too_large(&rq->reject, max);
            rq->answered = answer_too_large_now(srv, c, rq);
        }
        /* What the client sends before it reads the 413 is read and
         * dropped, so closing does not reset the connection under it. */
        return rq->answered && rq->received - max <= max;
    }
    if (!rq->route.post || rq->reject.status != 0)
        return true;
    if (rq->len + n > rq->cap) {
        size_t cap = rq->cap > 0                    ? rq->cap
                     : rq->announced >= rq->len + n ? rq->announced
                                                    : BODY_INITIAL_CAP;
        while (cap < rq->len + n)
            cap *= 2;
        if (cap > max)
            cap = max;
        char *grown = aerod_realloc(rq->body, cap);
        if (grown == NULL) {
            /* Not the client's fault: 503 once the body is in (the rest is
             * read and dropped, as for a body too large). */
            aerod_free(rq->body);
            rq->body = NULL;
            rq->len = rq->cap = 0;
            rq->reject.status = MHD_HTTP_SERVICE_UNAVAILABLE; /* queue_reject's out_of_memory */
            return true;
        }
        rq->body = grown;
        rq->cap = cap;
    }
    memcpy(rq->body + rq->len, data, n);
    rq->len += n;
    return true;
}

static long long us_since(const struct timespec *t0)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (long long)(now.tv_sec - t0->tv_sec) * 1000000LL + (now.tv_nsec - t0->tv_nsec) / 1000;
}

/* The time of the API call that began at t0, for GET /metrics. */
static void analysed(const aerod_http_server *srv, const request *rq, const struct timespec *t0)
{
    aerod_http_metrics_analysis(srv->metrics, aerod_http_metrics_route(&rq->route), us_since(t0));
}

/* An API call's reply in out with its status, the request's body freed:
 * a 200 as type_200, an error document as JSON, and a 500 when the reply
 * could not be produced. */
static enum MHD_Result queue_api(const aerod_http_server *srv, struct MHD_Connection *c,
                                 request *rq, int status, aerod_outbuf *out, const char *type_200)
{
    aerod_free(rq->body);
    rq->body = NULL;
    if (status == AEROD_STATUS_OUT_OF_MEMORY || (out->failed && out->no_memory)) {
        if (!out->failed && out->data != NULL)
            return queue_json(srv, c, rq, MHD_HTTP_SERVICE_UNAVAILABLE, out, NULL);
        aerod_outbuf_free(out);
        return queue_out_of_memory(srv, c, rq);
    }
    if (out->failed || status < 200 || status > 599) {
        aerod_outbuf_free(out);
        return queue_error(srv, c, rq, MHD_HTTP_INTERNAL_SERVER_ERROR, "internal_error",
                           "the reply could not be produced (memory or --max-response)");
    }
    const char *type = status == 200 ? type_200 : "application/json";
    return queue_taken(srv, c, rq, (unsigned)status, out, type, NULL);
}

/* POST /v1/analyze as CSV (Accept: text/csv; ?table=mach|alpha|drag):
 * the table, or the JSON error document. */
static enum MHD_Result answer_analyze_csv(const aerod_http_server *srv, struct MHD_Connection *c,
                                          request *rq, aerod_csv_table table)
{
    aerod_outbuf out;
    aerod_outbuf_init(&out, srv->cfg->max_response);
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    int status = aerod_api_analyze_csv(&srv->cfg->limits, table, rq->body != NULL ? rq->body : "",
                                       rq->len, &out);
    analysed(srv, rq, &t0);
    return queue_api(srv, c, rq, status, &out, "text/csv; charset=utf-8");
}

/* ?include=a,b and ?min_severity=S of POST /v1/analyze, over the
 * request's own. false: one is bad, msg says which. */
static bool query_view(struct MHD_Connection *c, aerod_view *v, char *msg, size_t cap)
{
    const char *inc = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "include");
    const char *sev = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "min_severity");
    if (inc && !(v->has_blocks = aerod_block_list(inc, &v->blocks))) {
        snprintf(msg, cap, AEROD_MSG_INCLUDE_QUERY, AEROD_BLOCK_NAMES);
        return false;
    }
    if (sev && !(v->has_min_severity = aerod_severity_find(sev, &v->min_severity))) {
        snprintf(msg, cap, "%s", AEROD_MSG_MIN_SEVERITY_QUERY);
        return false;
    }
    return true;
}

static enum MHD_Result answer_api(const aerod_http_server *srv, struct MHD_Connection *c,
                                  request *rq)
{
    if (rq->route.kind == AEROD_HTTP_ANALYZE) {
        aerod_csv_table table = AEROD_CSV_MACH;
        const char *t = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "table");
        if (t && !aerod_csv_table_find(t, &table))
            return queue_error(srv, c, rq, MHD_HTTP_BAD_REQUEST, "out_of_range",
                               AEROD_MSG_TABLE_QUERY);
        const char *accept = MHD_lookup_connection_value(c, MHD_HEADER_KIND,
                                                         MHD_HTTP_HEADER_ACCEPT);
        if (aerod_http_prefers_csv(accept))
            return answer_analyze_csv(srv, c, rq, table);
    }
    aerod_route api = rq->route.kind == AEROD_HTTP_ANALYZE ? AEROD_ROUTE_ANALYZE
                      : rq->route.kind == AEROD_HTTP_CHECK ? AEROD_ROUTE_CHECK
                                                           : AEROD_ROUTE_VALIDATE;
    aerod_view view = {0};
    char msg[160];
    if (api == AEROD_ROUTE_ANALYZE && !query_view(c, &view, msg, sizeof msg))
        return queue_error(srv, c, rq, MHD_HTTP_BAD_REQUEST, "out_of_range", msg);
    const char *body = rq->body != NULL ? rq->body : "";
    aerod_outbuf out;
    aerod_outbuf_init(&out, srv->cfg->max_response);
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    int status = api == AEROD_ROUTE_ANALYZE
                     ? aerod_api_analyze(&srv->cfg->limits, &view, body, rq->len, &out)
                     : aerod_api_handle(api, &srv->cfg->limits, body, rq->len, &out);
    analysed(srv, rq, &t0);
    return queue_api(srv, c, rq, status, &out, "application/json");
}

/* POST /v1/render: the pictures as a JSON object of SVG strings, or with
 * ?image=NAME that one picture as image/svg+xml. */
static enum MHD_Result answer_render(const aerod_http_server *srv, struct MHD_Connection *c,
                                     request *rq)
{
    const char *image = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "image");
    const char *body = rq->body != NULL ? rq->body : "";
    aerod_outbuf out;
    aerod_outbuf_init(&out, srv->cfg->max_response);
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    int status = image
                     ? aerod_api_render_image(&srv->cfg->limits, image, body, rq->len, &out)
                     : aerod_api_handle(AEROD_ROUTE_RENDER, &srv->cfg->limits, body, rq->len, &out);
    analysed(srv, rq, &t0);
    return queue_api(srv, c, rq, status, &out, image ? "image/svg+xml" : "application/json");
}

/* POST /v1/import?config=NAME&stage=N: the design file's request JSON. */
static enum MHD_Result answer_import(const aerod_http_server *srv, struct MHD_Connection *c,
                                     request *rq)
{
    design_options opt = {NULL, -1, 0, NULL};
    opt.config = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "config");
    const char *stage = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "stage");
    if (stage) {
        char *end;
        long s = strtol(stage, &end, 10);
        if (end == stage || *end != '\0' || s < 0 || s > 64)
            return queue_error(srv, c, rq, MHD_HTTP_BAD_REQUEST, "out_of_range",
                               AEROD_MSG_STAGE_QUERY);
        opt.stage = (int)s;
    }
    aerod_outbuf out;
    aerod_outbuf_init(&out, srv->cfg->max_response);
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    int status = aerod_import(rq->body != NULL ? rq->body : "", rq->len, &opt, false, &out);
    analysed(srv, rq, &t0);
    return queue_api(srv, c, rq, status, &out, "application/json");
}

/* GET /readyz: 200 while the daemon accepts connections, 503 once a
 * SIGTERM began the drain (seen on a connection already open: new ones are
 * refused by then). */
static enum MHD_Result answer_ready(const aerod_http_server *srv, struct MHD_Connection *c,
                                    request *rq)
{
    if (atomic_load(&srv->stopping))
        return queue_error(srv, c, rq, MHD_HTTP_SERVICE_UNAVAILABLE, "draining",
                           AEROD_MSG_DRAINING);
    return queue_fixed_json(srv, c, rq, MHD_HTTP_OK, ready_body, sizeof ready_body - 1);
}

/* GET /metrics: the counters, and what is open or in flight now. */
static enum MHD_Result answer_metrics(const aerod_http_server *srv, struct MHD_Connection *c,
                                      request *rq)
{
    aerod_http_guard *g = srv->guard;
    aerod_metrics_gauges now = {.in_flight = atomic_load(&srv->in_flight),
                                .open_connections = aerod_http_guard_open(g),
                                .closed_header_deadline = atomic_load(&g->closed_header),
                                .closed_body_deadline = atomic_load(&g->closed_body),
                                .shed = atomic_load(&g->shed),
                                .ready = !atomic_load(&srv->stopping)};
    aerod_outbuf out;
    aerod_outbuf_init(&out, srv->cfg->max_response);
    aerod_http_metrics_write(srv->metrics, &now, &out);
    return queue_api(srv, c, rq, MHD_HTTP_OK, &out, "text/plain; version=0.0.4; charset=utf-8");
}

/* An embedded file, or 304 Not Modified when the client holds this
 * version. Its gzip'ed form is another representation, so another ETag. */
static enum MHD_Result answer_asset(const aerod_http_server *srv, struct MHD_Connection *c,
                                    request *rq)
{
    const aerod_http_asset *a = rq->route.asset;
    char gz_etag[48];
    const char *etag = a->etag;
    if (gzip_wanted(c, rq->route.content_type, a->len)) {
        snprintf(gz_etag, sizeof gz_etag, "%.*s-gz\"", (int)strlen(a->etag) - 1, a->etag);
        etag = gz_etag;
    }
    const char *held = MHD_lookup_connection_value(c, MHD_HEADER_KIND,
                                                   MHD_HTTP_HEADER_IF_NONE_MATCH);
    if (held != NULL && aerod_http_etag_listed(held, etag)) {
        reply rep = {.status = MHD_HTTP_NOT_MODIFIED, .etag = etag};
        return queue(srv, c, rq, &rep);
    }
    reply rep = {.status = MHD_HTTP_OK,
                 .content_type = rq->route.content_type,
                 .data = a->data,
                 .len = a->len,
                 .etag = etag};
    return queue(srv, c, rq, &rep);
}

static enum MHD_Result answer(const aerod_http_server *srv, struct MHD_Connection *c, request *rq,
                              const char *method)
{
    if (rq->reject.status != 0)
        return queue_reject(srv, c, rq);
    if (strcmp(method, "OPTIONS") == 0) {
        reply rep = {.status = MHD_HTTP_NO_CONTENT, .allow = rq->route.allow, .preflight = true};
        return queue(srv, c, rq, &rep);
    }
    switch (rq->route.kind) {
    case AEROD_HTTP_ANALYZE:
    case AEROD_HTTP_VALIDATE:
    case AEROD_HTTP_CHECK: return answer_api(srv, c, rq);
    case AEROD_HTTP_IMPORT: return answer_import(srv, c, rq);
    case AEROD_HTTP_RENDER: return answer_render(srv, c, rq);
    case AEROD_HTTP_VERSION: {
        aerod_outbuf out;
        aerod_outbuf_init(&out, SMALL_BODY_LIMIT);
        aerod_api_version(&out);
        return queue_json(srv, c, rq, MHD_HTTP_OK, &out, NULL);
    }
    case AEROD_HTTP_HEALTH:
        return queue_fixed_json(srv, c, rq, MHD_HTTP_OK, health_body, sizeof health_body - 1);
    case AEROD_HTTP_READY: return answer_ready(srv, c, rq);
    case AEROD_HTTP_METRICS: return answer_metrics(srv, c, rq);
    case AEROD_HTTP_ASSET: return answer_asset(srv, c, rq);
    }
    return MHD_NO;
}

enum MHD_Result aerod_http_on_request(void *cls, struct MHD_Connection *c, const char *url,
                                      const char *method, const char *version,
                                      const char *upload_data, size_t *upload_data_size,
                                      void **con_cls)
{
    aerod_http_server *srv = cls;
    if (*con_cls == NULL)
        return begin(srv, c, url, method, version, con_cls);
    request *rq = *con_cls;
    if (*upload_data_size > 0) {
        bool ok = take_body(srv, c, rq, upload_data, *upload_data_size);
        *upload_data_size = 0;
        return ok ? MHD_YES : MHD_NO;
    }
    /* The whole request is in: the reply goes out on this later call, which
     * keeps the connection alive; one already sent closes it. */
    if (rq->answered)
        return MHD_NO;
    aerod_http_guard_phase(srv->guard, c, AEROD_GUARD_REPLY);
    return answer(srv, c, rq, method);
}

static const char *termination(enum MHD_RequestTerminationCode toe)
{
    switch (toe) {
    case MHD_REQUEST_TERMINATED_COMPLETED_OK: return "ok";
    case MHD_REQUEST_TERMINATED_WITH_ERROR: return "error";
    case MHD_REQUEST_TERMINATED_TIMEOUT_REACHED: return "timeout";
    case MHD_REQUEST_TERMINATED_DAEMON_SHUTDOWN: return "shutdown";
    case MHD_REQUEST_TERMINATED_READ_ERROR: return "read_error";
    case MHD_REQUEST_TERMINATED_CLIENT_ABORT: return "client_abort";
    }
    return "unknown";
}

void aerod_http_on_completed(void *cls, struct MHD_Connection *c, void **con_cls,
                             enum MHD_RequestTerminationCode toe)
{
    aerod_http_server *srv = cls;
    request *rq = *con_cls;
    if (rq == NULL)
        return;
    /* Kept alive, the connection now waits for its next request's headers. */
    aerod_http_guard_phase(srv->guard, c, AEROD_GUARD_HEADERS);
    long long us = us_since(&rq->start);
    aerod_http_metrics_request(srv->metrics, aerod_http_metrics_route(&rq->route), rq->status,
                               rq->received, rq->bytes, us);
    if (!srv->cfg->quiet) {
        aerod_http_log_request(rq->method, rq->path, rq->peer, rq->status, rq->bytes, us,
                               termination(toe));
    }
    aerod_free(rq->body);
    aerod_free(rq);
    *con_cls = NULL;
    /* Last: the drain on SIGTERM waits for this, log line included. */
    atomic_fetch_sub(&srv->in_flight, 1);
}
