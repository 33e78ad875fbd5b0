#include "http/http_cors.h"

#include <stdio.h>
#include <string.h>

/* The value of Access-Control-Allow-Origin for origin, or NULL. */
static const char *allowed(const aerod_http_config *cfg, const char *origin)
{
    if (origin == NULL)
        return NULL;
    size_t n = strlen(origin);
    for (size_t i = 0; i < cfg->cors_count; i++) {
        const aerod_http_origin *o = &cfg->cors[i];
        if (o->len == 1 && o->ptr[0] == '*')
            return "*";
        if (o->len == n && memcmp(o->ptr, origin, n) == 0)
            return origin;
    }
    return NULL;
}

bool aerod_http_cors_headers(struct MHD_Response *r, const aerod_http_config *cfg,
                             const char *origin, const char *preflight_methods)
{
    if (cfg->cors_count == 0)
        return true;
    /* The reply depends on Origin whenever a list is configured: caches must key on it. */
    if (MHD_add_response_header(r, MHD_HTTP_HEADER_VARY, "Origin") != MHD_YES)
        return false;
    const char *allow = allowed(cfg, origin);
    if (allow == NULL)
        return true;
    if (MHD_add_response_header(r, MHD_HTTP_HEADER_ACCESS_CONTROL_ALLOW_ORIGIN, allow) != MHD_YES)
        return false;
    if (preflight_methods == NULL)
        return true;
    return MHD_add_response_header(r, MHD_HTTP_HEADER_ACCESS_CONTROL_ALLOW_METHODS,
                                   preflight_methods) == MHD_YES &&
           MHD_add_response_header(r, MHD_HTTP_HEADER_ACCESS_CONTROL_ALLOW_HEADERS,
                                   "Content-Type") == MHD_YES &&
           MHD_add_response_header(r, MHD_HTTP_HEADER_ACCESS_CONTROL_MAX_AGE, "600") == MHD_YES;
}

size_t aerod_http_cors_lines(char *buf, size_t cap, const aerod_http_config *cfg,
                             const char *origin)
{
    if (cfg->cors_count == 0 || cap == 0)
        return 0;
    const char *allow = allowed(cfg, origin);
    int n = allow ? snprintf(buf, cap, "Vary: Origin\r\nAccess-Control-Allow-Origin: %s\r\n", allow)
                  : snprintf(buf, cap, "Vary: Origin\r\n");
    if (n < 0 || (size_t)n >= cap) {
        buf[0] = '\0';
        return 0;
    }
    return (size_t)n;
}
