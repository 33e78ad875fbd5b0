#include "http/http_metrics.h"

#include <stdarg.h>
#include <stdio.h>

/* The upper bounds of the duration buckets, in microseconds and as their
 * `le` labels: from a health check's fraction of a millisecond to an
 * analysis at the sweep limits. */
static const long long bound_us[AEROD_METRICS_BUCKETS] = {
    500,    1000,   2500,   5000,    10000,   25000,   50000,
    100000, 250000, 500000, 1000000, 2500000, 5000000, 10000000};
static const char *const bound_label[AEROD_METRICS_BUCKETS] = {
    "0.0005", "0.001", "0.0025", "0.005", "0.01", "0.025", "0.05",
    "0.1",    "0.25",  "0.5",    "1",     "2.5",  "5",     "10"};

/* A path for each route; "static" is the page, its files and the contract. */
static const char *const route_label[AEROD_METRICS_ROUTES] = {
    [AEROD_HTTP_ANALYZE] = "/v1/analyze",   [AEROD_HTTP_VALIDATE] = "/v1/validate",
    [AEROD_HTTP_CHECK] = "/v1/check",       [AEROD_HTTP_RENDER] = "/v1/render",
    [AEROD_HTTP_IMPORT] = "/v1/import",     [AEROD_HTTP_HEALTH] = "/healthz",
    [AEROD_HTTP_READY] = "/readyz",         [AEROD_HTTP_METRICS] = "/metrics",
    [AEROD_HTTP_VERSION] = "/v1/version",   [AEROD_HTTP_ASSET] = "static",
    [AEROD_METRICS_UNMATCHED] = "unmatched"};

static void init_histogram(aerod_metrics_histogram *h)
{
    for (size_t i = 0; i <= AEROD_METRICS_BUCKETS; i++)
        atomic_init(&h->count[i], 0);
    atomic_init(&h->sum_us, 0);
}

void aerod_http_metrics_init(aerod_http_metrics *m)
{
    for (size_t r = 0; r < AEROD_METRICS_ROUTES; r++) {
        for (size_t s = 0; s < AEROD_METRICS_STATUSES; s++)
            atomic_init(&m->requests[r][s], 0);
        init_histogram(&m->duration[r]);
        init_histogram(&m->analysis[r]);
    }
    atomic_init(&m->body_bytes_in, 0);
    atomic_init(&m->body_bytes_out, 0);
    atomic_init(&m->unanswered, 0);
    atomic_init(&m->refused, 0);
}

size_t aerod_http_metrics_route(const aerod_http_route *r)
{
    return r->kind == AEROD_HTTP_ASSET && r->asset == NULL ? AEROD_METRICS_UNMATCHED
                                                           : (size_t)r->kind;
}

static void add(atomic_ullong *a, unsigned long long n)
{
    atomic_fetch_add_explicit(a, n, memory_order_relaxed);
}

static void observe(aerod_metrics_histogram *h, long long us)
{
    if (us < 0)
        us = 0;
    size_t i = 0;
    while (i < AEROD_METRICS_BUCKETS && us > bound_us[i])
        i++;
    add(&h->count[i], 1);
    add(&h->sum_us, (unsigned long long)us);
}

void aerod_http_metrics_request(aerod_http_metrics *m, size_t route, unsigned status,
                                size_t bytes_in, size_t bytes_out, long long us)
{
    if (status >= AEROD_METRICS_STATUS_MIN &&
        status < AEROD_METRICS_STATUS_MIN + AEROD_METRICS_STATUSES)
        add(&m->requests[route][status - AEROD_METRICS_STATUS_MIN], 1);
    else
        add(&m->unanswered, 1);
    add(&m->body_bytes_in, bytes_in);
    add(&m->body_bytes_out, bytes_out);
    observe(&m->duration[route], us);
}

void aerod_http_metrics_analysis(aerod_http_metrics *m, size_t route, long long us)
{
    observe(&m->analysis[route], us);
}

void aerod_http_metrics_refused(aerod_http_metrics *m) { add(&m->refused, 1); }

static unsigned long long get(const atomic_ullong *a)
{
    return atomic_load_explicit(a, memory_order_relaxed);
}

static void put(aerod_outbuf *out, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void put(aerod_outbuf *out, const char *fmt, ...)
{
    char line[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= sizeof line)
        aerod_outbuf_fail(out, false);
    else
        aerod_outbuf_append(out, line, (size_t)n);
}

static void family(aerod_outbuf *out, const char *name, const char *type, const char *help)
{
    put(out, "# HELP %s %s\n", name, help);
    put(out, "# TYPE %s %s\n", name, type);
}

static void sample(aerod_outbuf *out, const char *name, unsigned long long v)
{
    put(out, "%s %llu\n", name, v);
}

/* The routes with at least one observation, each with cumulative buckets;
 * _count is the +Inf bucket, read once, so the two always agree. */
static void histogram(aerod_outbuf *out, const char *name, const aerod_metrics_histogram *hs)
{
    for (size_t r = 0; r < AEROD_METRICS_ROUTES; r++) {
        unsigned long long count[AEROD_METRICS_BUCKETS + 1], total = 0;
        for (size_t i = 0; i <= AEROD_METRICS_BUCKETS; i++)
            total += count[i] = get(&hs[r].count[i]);
        if (total == 0)
            continue;
        const char *route = route_label[r];
        unsigned long long below = 0;
        for (size_t i = 0; i < AEROD_METRICS_BUCKETS; i++) {
            below += count[i];
            put(out, "%s_bucket{route=\"%s\",le=\"%s\"} %llu\n", name, route, bound_label[i],
                below);
        }
        unsigned long long sum = get(&hs[r].sum_us);
        put(out, "%s_bucket{route=\"%s\",le=\"+Inf\"} %llu\n", name, route, total);
        put(out, "%s_sum{route=\"%s\"} %llu.%06llu\n", name, route, sum / 1000000, sum % 1000000);
        put(out, "%s_count{route=\"%s\"} %llu\n", name, route, total);
    }
}

static void requests(aerod_outbuf *out, const aerod_http_metrics *m)
{
    family(out, "aerod_http_requests_total", "counter",
           "Requests answered, by route (\"static\": the page, its files and the contract; "
           "\"unmatched\": no route) and status.");
    for (size_t r = 0; r < AEROD_METRICS_ROUTES; r++)
        for (size_t s = 0; s < AEROD_METRICS_STATUSES; s++) {
            unsigned long long n = get(&m->requests[r][s]);
            if (n > 0)
                put(out, "aerod_http_requests_total{route=\"%s\",status=\"%zu\"} %llu\n",
                    route_label[r], s + AEROD_METRICS_STATUS_MIN, n);
        }
    family(out, "aerod_http_requests_unanswered_total", "counter",
           "Requests whose connection closed before a reply was queued.");
    sample(out, "aerod_http_requests_unanswered_total", get(&m->unanswered));
}

static void connections(aerod_outbuf *out, const aerod_metrics_gauges *g,
                        const aerod_http_metrics *m)
{
    family(out, "aerod_connections_open", "gauge", "Connections open now.");
    sample(out, "aerod_connections_open", g->open_connections);
    family(out, "aerod_connections_refused_total", "counter",
           "Connections closed as they were accepted: over --connection-limit or --per-ip-limit.");
    sample(out, "aerod_connections_refused_total", get(&m->refused));
    family(out, "aerod_connections_closed_total", "counter",
           "Connections the daemon closed: a request's headers or body past its deadline, or "
           "shed (still sending headers near the connection limit).");
    put(out, "aerod_connections_closed_total{reason=\"header_deadline\"} %zu\n",
        g->closed_header_deadline);
    put(out, "aerod_connections_closed_total{reason=\"body_deadline\"} %zu\n",
        g->closed_body_deadline);
    put(out, "aerod_connections_closed_total{reason=\"shed\"} %zu\n", g->shed);
}

void aerod_http_metrics_write(const aerod_http_metrics *m, const aerod_metrics_gauges *g,
                              aerod_outbuf *out)
{
    requests(out, m);
    family(out, "aerod_http_request_duration_seconds", "histogram",
           "Time from a request's headers to its reply's completion, by route.");
    histogram(out, "aerod_http_request_duration_seconds", m->duration);
    family(out, "aerod_analysis_duration_seconds", "histogram",
           "Time in the API call of a POST route (reading the request, computing the reply; no "
           "network I/O), by route.");
    histogram(out, "aerod_analysis_duration_seconds", m->analysis);
    family(out, "aerod_http_request_body_bytes_total", "counter",
           "Request body bytes received (also those of bodies refused as too large).");
    sample(out, "aerod_http_request_body_bytes_total", get(&m->body_bytes_in));
    family(out, "aerod_http_response_body_bytes_total", "counter", "Reply body bytes queued.");
    sample(out, "aerod_http_response_body_bytes_total", get(&m->body_bytes_out));
    family(out, "aerod_http_requests_in_flight", "gauge",
           "Requests whose headers are in and whose reply is not complete (this one included).");
    sample(out, "aerod_http_requests_in_flight", g->in_flight);
    connections(out, g, m);
    family(out, "aerod_ready", "gauge", "1 while accepting connections, 0 while draining.");
    sample(out, "aerod_ready", g->ready ? 1 : 0);
}
