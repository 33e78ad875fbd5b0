/* Times the Barrowman analysis (geometry + method) of the four-fin boat-tail
 * example vehicle of tests/data/hpr_boattail.json, many iterations. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "aero/aero.h"
#include "vehicles.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

int main(int argc, char **argv)
{
    long iterations = argc > 1 ? atol(argv[1]) : 2000000;
    if (iterations < 1)
        iterations = 1;
    aero_vehicle v = hpr_boattail();
    aero_geometry g;
    aero_barrowman_result r;
    double sink = 0.0;
    double t0 = now();
    for (long i = 0; i < iterations; ++i) {
        v.mass.cg = 1.15 + 1e-9 * (double)(i & 1);   /* defeat hoisting */
        if (aero_geometry_compute(&v, &g) != AERO_OK || aero_barrowman(&v, &g, &r) != AERO_OK) {
            fprintf(stderr, "bench: analysis failed\n");
            return 1;
        }
        sink += r.margin.calibers;
    }
    double dt = now() - t0;
    printf("barrowman analysis (validate + geometry + method): %.0f ns per analysis, "
           "%ld iterations (margin %.3f cal)\n",
           dt / (double)iterations * 1e9, iterations, sink / (double)iterations);
    return 0;
}
