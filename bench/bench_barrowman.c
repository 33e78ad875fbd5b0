/* Times the Barrowman analysis (geometry + method) of the four-fin boat-tail
 * example vehicle of tests/data/hpr_boattail.json, many iterations. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "aero/aero.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static aero_vehicle example(void)
{
    aero_vehicle v = {0};
    v.nose = (aero_nose){AERO_NOSE_TANGENT_OGIVE, false, 0.0, 0.50, 0.10};
    v.n_body = 2;
    v.body[0] = (aero_body){AERO_BODY_TUBE, 1.40, 0.10, 0.10};
    v.body[1] = (aero_body){AERO_BODY_TRANSITION, 0.10, 0.10, 0.08};
    v.n_fin_sets = 1;
    v.fin_sets[0] = (aero_fin_set){4, 0.25, 0.10, 0.12, AERO_SWEEP_LENGTH, 0.12, true, 0.004,
                                   AERO_FIN_AIRFOIL, 1.62};
    v.mass.has_cg = true;
    v.mass.cg = 1.15;
    return v;
}

int main(int argc, char **argv)
{
    long iterations = argc > 1 ? atol(argv[1]) : 2000000;
    if (iterations < 1)
        iterations = 1;
    aero_vehicle v = example();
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
