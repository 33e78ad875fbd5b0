/* Times a whole POST /v1/analyze in process, through the server's API
 * (api/api.h): parse, analysis, reply, as the daemon runs it without HTTP;
 * each request writes into a new buffer, as the daemon's do. Default request
 * tests/data/alpha3.json. */
#define _POSIX_C_SOURCE 199309L   /* clock_gettime, in bench_io.h */
#include "bench_io.h"

#include "api/api.h"
#include "mem/alloc.h"

int main(int argc, char **argv)
{
    long iterations = argc > 1 ? atol(argv[1]) : 20000;
    const char *path = argc > 2 ? argv[2] : AEROD_DATA_DIR "/alpha3.json";
    if (iterations < 1)
        iterations = 1;
    aerod_alloc_init();   /* cJSON through the server's allocator, as in the daemon */
    size_t len;
    char *body = bench_read(path, &len);
    aerod_api_limits limits = aerod_api_default_limits();
    size_t bytes = 0;
    double t0 = bench_now();
    for (long i = 0; i < iterations; ++i) {
        aerod_outbuf out;
        aerod_outbuf_init(&out, 1u << 24);
        if (aerod_api_handle(AEROD_ROUTE_ANALYZE, &limits, body, len, &out) != 200) {
            fprintf(stderr, "bench: %s is not a valid request\n", path);
            return 1;
        }
        bytes = out.len;
        aerod_outbuf_free(&out);
    }
    double dt = bench_now() - t0;
    printf("POST /v1/analyze of %s in process (%zu-byte reply): %.2f us per request, "
           "%ld iterations\n",
           path, bytes, dt / (double)iterations * 1e6, iterations);
    free(body);
    return 0;
}
