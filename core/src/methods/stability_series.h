/* Margin vs angle of attack as a series of points: given arrays, or the
 * extended method's angle points about a CG. Private to the stability files. */
#ifndef AERO_STABILITY_SERIES_H
#define AERO_STABILITY_SERIES_H

#include <stdbool.h>
#include <stddef.h>
#include "aero/extended.h"

typedef struct {
    size_t n;
    const double *alpha_deg;                /* arrays (when pts is NULL) */
    const double *margin;
    const aero_extended_alpha_point *pts;   /* or points, margins about cg */
    double cg, d;
    const size_t *order;                    /* aeroi_series_order's */
} aeroi_series;

/* order[0..n) = the points' indices by increasing angle, a tie by index
 * (the first point of an angle first): sorted once for every crossing of
 * every CG, in n log n (heapsort, in place). */
void aeroi_series_order(const aeroi_series *s, size_t *order);

/* |alpha| of point i in degrees, and its margin in calibres. */
double aeroi_series_angle(const aeroi_series *s, size_t i);
double aeroi_series_margin(const aeroi_series *s, size_t i);
/* See aero_margin_crossing() and aero_margin_at_angle(). */
bool aeroi_series_crossing(const aeroi_series *s, double threshold, double *out_deg);
bool aeroi_series_at(const aeroi_series *s, double at_deg, double *out);

#endif
