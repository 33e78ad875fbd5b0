/* The quadrature of the Haack noses' integrals (nose.c), tabulated with the
 * sine and cosine of every node's angle. Internal. */
#ifndef AERO_HAACK_RULE_H
#define AERO_HAACK_RULE_H

/* A node u of [0, sqrt(pi)] and th = u^2's sin and cos. */
typedef struct {
    double u, sin_th, cos_th;
} aeroi_haack_node;

/* Two nodes symmetric about their panel's middle, and their common weight
 * (the Gauss weight times the half-panel): a pair adds w (f(lo) + f(hi)),
 * in aeroi_integrate_gauss_n's order. */
typedef struct {
    double w;
    aeroi_haack_node node[2];
} aeroi_haack_pair;

/* 3 panels of 16-point Gauss-Legendre; nose.c says why 3. */
enum { AEROI_HAACK_PAIRS = 3 * 8 };

extern const aeroi_haack_pair AEROI_HAACK_RULE[AEROI_HAACK_PAIRS];

#endif
