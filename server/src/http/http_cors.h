/* CORS: which origins may read replies, and the headers that say so. */
#ifndef AEROD_HTTP_CORS_H
#define AEROD_HTTP_CORS_H

#include <stdbool.h>
#include <stddef.h>
#include <microhttpd.h>
#include "http/http_config.h"

/* Adds the CORS headers for a request whose Origin header is origin (NULL if
 * absent). preflight_methods is the route's methods for an OPTIONS
 * preflight, NULL otherwise. Returns false if a header could not be added. */
bool aerod_http_cors_headers(struct MHD_Response *r, const aerod_http_config *cfg,
                             const char *origin, const char *preflight_methods);

/* The same headers as text, "Name: value\r\n" each, for a reply written
 * straight to the socket (no preflight there): the length written into buf,
 * NUL-terminated, or 0 when there are none or they do not fit in cap. */
size_t aerod_http_cors_lines(char *buf, size_t cap, const aerod_http_config *cfg,
                             const char *origin);

#endif
