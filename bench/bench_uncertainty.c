/* The cost of the uncertainty analysis (aero/uncertainty.h) against the
 * plain analysis it adds to, on the benchmark vehicle (bench_case.h) with
 * every tolerance given and the default sweeps (Mach 0.1 to 2.0 by 0.1, 0
 * to 10 degrees by 2), as the server runs a request: validation and
 * preparation, Barrowman, the extended method over both sweeps, the drag
 * build-up at every Mach (analyze only; `aerod check` skips it) and the
 * stability rules. The uncertainty adds the linear propagation of
 * Barrowman and of the extended method over the envelope's Mach numbers. */
#define _POSIX_C_SOURCE 199309L   /* clock_gettime */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench_case.h"

enum { MAX_MACH = AERO_DEFAULT_MACH_POINTS, MAX_ALPHA = AERO_DEFAULT_ALPHA_POINTS };

typedef struct {
    aero_prepared p;
    aero_barrowman_result b;
    aero_extended_setup s;
    aero_extended_point mach[MAX_MACH];
    aero_extended_alpha_point alpha[MAX_ALPHA];
    aero_margin mach_margins[MAX_MACH * AERO_STAB_MAX_CG];
    double alpha_margins[MAX_ALPHA * AERO_STAB_MAX_CG];
    aero_drag_setup ds;
    aero_drag_point drag[MAX_MACH];
    aero_stability_result r;
    aero_diag store[192];
    aero_uncertainty_work w;
    aero_unc_point pts[1 + MAX_MACH];
    aero_uncertainty_summary sum;
} state;

static bool lift(state *st, aero_diags *diags)
{
    const aero_conditions *c = &st->p.c.conditions;
    if (aero_barrowman(&st->p, &st->b) != AERO_OK ||
        aero_extended_prepare(&st->p, &st->s, diags) != AERO_OK)
        return false;
    for (size_t i = 0; i < c->n_mach; ++i)
        if (aero_extended_at_mach(&st->s, &st->p, c->mach[i], &st->mach[i], diags) != AERO_OK)
            return false;
    aero_extended_point base;
    if (aero_extended_at_mach(&st->s, &st->p, st->s.alpha_mach, &base, diags) != AERO_OK)
        return false;
    for (size_t i = 0; i < c->n_alpha; ++i)
        if (aero_extended_at_alpha(&st->s, &st->p, &base, c->alpha[i], &st->alpha[i], diags) !=
            AERO_OK)
            return false;
    return true;
}

static bool drag(state *st, aero_diags *diags)
{
    const aero_conditions *c = &st->p.c.conditions;
    if (aero_drag_prepare(&st->p, &st->ds, diags) != AERO_OK)
        return false;
    for (size_t i = 0; i < c->n_mach; ++i)
        if (aero_drag_at_mach(&st->ds, &st->p.air, c->mach[i], &st->drag[i]) != AERO_OK)
            return false;
    return true;
}

/* One analysis as the server runs it; false when a method fails. */
static bool analyse(const aero_case *c, state *st, bool with_drag, bool with_uncertainty)
{
    aero_diags diags = aero_diags_over(st->store, 192);
    if (aero_case_prepare(c, &st->p, &diags) != AERO_OK || !lift(st, &diags) ||
        (with_drag && !drag(st, &diags)))
        return false;
    const aero_conditions *k = &st->p.c.conditions;
    aero_stability_input si = {&st->p,    &st->b,     &st->s,           st->mach,         k->n_mach,
                               st->alpha, k->n_alpha, st->mach_margins, st->alpha_margins};
    if (aero_stability_analyze(&si, &st->r, &diags) != AERO_OK)
        return false;
    if (!with_uncertainty)
        return true;
    /* the envelope: the sweep up to the peak Mach, as the server cuts it */
    size_t n_env = 0;
    while (n_env < k->n_mach &&
           (!st->p.c.flight.has_peak_mach || st->mach[n_env].mach <= st->p.c.flight.peak_mach))
        ++n_env;
    aero_uncertainty_input in = {.prepared = &st->p,
                                 .barrowman = &st->b,
                                 .mach = st->mach,
                                 .n_mach = n_env,
                                 .threshold = st->r.rec.recommended};
    return aero_uncertainty_linear(&in, &st->w, st->pts, &st->sum) == AERO_OK;
}

/* The process's CPU time: on a shared machine the wall clock counts the
 * other processes' turns, unevenly between a short run and a long one. */
static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static double per_run(const aero_case *c, state *st, bool with_drag, bool with_unc, long n,
                      double *sink)
{
    double t0 = cpu_now();
    for (long it = 0; it < n; ++it) {
        if (!analyse(c, st, with_drag, with_unc))
            exit(1);
        *sink += st->r.min.calibers + (with_unc ? st->sum.worst_min : 0.0);
    }
    return (cpu_now() - t0) / (double)n * 1e6;
}

/* Each figure is the least CPU time over interleaved rounds. */
enum { ROUNDS = 7 };

int main(int argc, char **argv)
{
    long n = argc > 1 ? atol(argv[1]) : 300;
    if (n < 1)
        n = 1;
    aero_case c = bench_case();
    c.tolerances = (aero_tolerances){
        .cg = 0.01, .fin_position = 0.003, .fin_span = 0.002, .fin_thickness = 0.0005};
    state *st = calloc(1, sizeof *st);
    if (!st)
        return 1;
    double sink = 0.0;
    /* The whole sweep as the envelope (no peak Mach: the costliest case),
     * then a peak Mach of 0.8, a club rocket's, with 8 of the 20 points. */
    for (int peak = 0; peak < 2; ++peak) {
        c.flight.has_peak_mach = peak;
        c.flight.peak_mach = 0.8;
        for (int drag_too = 1; drag_too >= 0; --drag_too) {
            double plain = HUGE_VAL, with = HUGE_VAL;
            for (int r = 0; r < ROUNDS; ++r) {
                plain = fmin(plain, per_run(&c, st, drag_too, false, n, &sink));
                with = fmin(with, per_run(&c, st, drag_too, true, n, &sink));
            }
            printf("%s, envelope %s: plain %.1f us, with uncertainty %.1f us, ratio %.2f "
                   "(least of %d rounds of %ld)\n",
                   drag_too ? "analyze (with drag)" : "check (no drag)",
                   peak ? "to peak Mach 0.8" : "the whole sweep", plain, with, with / plain, ROUNDS,
                   n);
        }
    }
    printf("(check %.4f)\n", sink / (double)n);
    free(st);
    return 0;
}
