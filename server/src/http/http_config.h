/* Configuration of `aerod serve`: defaults, then environment variables, then
 * flags (flags win). Every limit of the daemon is set here. */
#ifndef AEROD_HTTP_CONFIG_H
#define AEROD_HTTP_CONFIG_H

#include <netinet/in.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include "api/api.h"

#define AEROD_HTTP_MAX_ORIGINS 32

typedef struct {
    const char *ptr;  /* points into argv or the environment, not NUL-terminated */
    size_t len;
} aerod_http_origin;

typedef struct {
    int family;                 /* AF_INET or AF_INET6 */
    struct in_addr addr4;
    struct in6_addr addr6;
    /* Numeric settings are all size_t so one option table can set them. */
    size_t port;
    size_t threads;             /* size of MHD's internal thread pool */
    size_t max_body;            /* request body limit, bytes */
    size_t max_import_body;     /* POST /v1/import body limit, bytes */
    size_t max_response;        /* reply body limit, bytes */
    aerod_api_limits limits;    /* sweep limits handed to aerod_api_handle */
    size_t connection_timeout;  /* seconds of inactivity before a connection is dropped */
    size_t header_timeout;      /* seconds for a request's headers, however they trickle */
    size_t body_timeout;        /* seconds for a request's body, from its headers */
    size_t connection_limit;    /* concurrent connections, all clients */
    size_t per_ip_limit;        /* concurrent connections per client address, 0 = no limit */
    size_t connection_memory;   /* MHD's per-connection pool: bounds request line + headers */
    aerod_http_origin cors[AEROD_HTTP_MAX_ORIGINS];
    size_t cors_count;          /* 0: no cross-origin access */
    bool quiet;                 /* no per-request log lines */
} aerod_http_config;

typedef enum {
    AEROD_HTTP_CONFIG_OK,
    AEROD_HTTP_CONFIG_HELP,   /* --help was printed: exit 0 */
    AEROD_HTTP_CONFIG_ERROR   /* a message went to err: exit 2 */
} aerod_http_config_result;

/* argv[0] is "serve". Help goes to out, errors to err. */
aerod_http_config_result aerod_http_config_load(aerod_http_config *cfg, int argc, char **argv,
                                                FILE *out, FILE *err);

#endif
