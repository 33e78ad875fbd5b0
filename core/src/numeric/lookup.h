/* Table look-ups that turn every clamp into a diagnostic. Internal. */
#ifndef AERO_LOOKUP_H
#define AERO_LOOKUP_H

#include "aero/diag.h"
#include "numeric/interp.h"

/* The names of the two sweep axes as parameters: a diagnostic about one of
 * them points at the request's sweep (compared by address). */
extern const char AEROI_P_MACH[];
extern const char AEROI_P_ALPHA[];

/* Where a look-up is made: for the diagnostic's path and its Mach or angle
 * (mach < 0: none). */
typedef struct {
    aero_diags *diags;
    aero_part part;
    size_t index;
    aero_field field;
    double mach;
    bool has_alpha;
    double alpha_deg;
} aeroi_lookup_ctx;

/* t at x; a clamp adds a TABLE_CLAMPED diagnostic naming the parameter. */
double aeroi_lookup1(const aeroi_table1 *t, double x, const char *param, const aeroi_lookup_ctx *c);
double aeroi_lookup2(const aeroi_table2 *t, double x, const char *param_x, double y,
                     const char *param_y, const aeroi_lookup_ctx *c);
/* The value of aeroi_lookup2 at (x, y) without a context, for a setup that
 * computes it once; aeroi_lookup2_notes() then adds at each use the notes
 * the look-up itself would add there, so a value moved out of a loop is
 * reported exactly as before. */
double aeroi_lookup2_value(const aeroi_table2 *t, double x, double y);
void aeroi_lookup2_notes(const aeroi_table2 *t, double x, const char *param_x, double y,
                         const char *param_y, const aeroi_lookup_ctx *c);

/* aeroi_lookup2_at_notes() adds the notes of a look-up at positions
 * located once on t's axes (aeroi_locate): a note for each clamped one. */
void aeroi_lookup2_at_notes(const aeroi_table2 *t, const aero_table_pos *x, const char *param_x,
                            const aero_table_pos *y, const char *param_y,
                            const aeroi_lookup_ctx *c);

/* The look-up at such positions, for a look-up repeated with one or both
 * axes fixed: aeroi_lookup2's value and notes. Inline, as the positions'
 * interpolation is, because the extended method makes it some 300 times a
 * vehicle; a position that is not ok is never clamped. */
static inline double aeroi_lookup2_at(const aeroi_table2 *t, const aero_table_pos *x,
                                      const char *param_x, const aero_table_pos *y,
                                      const char *param_y, const aeroi_lookup_ctx *c)
{
    if (x->clamped || y->clamped)
        aeroi_lookup2_at_notes(t, x, param_x, y, param_y, c);
    return aeroi_interp2_at(t, x, y);
}

/* Adds a note about value and its range [lo, hi] at c's place. */
void aeroi_note_at(aero_code code, aero_severity sev, const char *source, const char *param,
                   double value, double lo, double hi, const aeroi_lookup_ctx *c);
/* Adds a range note (code) when value lies outside [lo, hi]. */
void aeroi_check_range(aero_code code, aero_severity sev, const char *source, const char *param,
                       double value, double lo, double hi, const aeroi_lookup_ctx *c);
/* A note without Mach or angle. */
void aeroi_note_put(aero_diags *sink, aero_code code, aero_severity severity, aero_part part,
                    size_t index, aero_field field, const char *source, const char *parameter,
                    double value, double lo, double hi);

#endif
