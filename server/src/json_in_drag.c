/* The drag inputs of the request: excrescences on the vehicle and the
 * calibration in the conditions. */
#include "json_in_drag.h"

#include <math.h>

#define N(a) (sizeof(a) / sizeof((a)[0]))

static bool length_of(walk *w, const cJSON *item, const char *key, bool required,
                      const aerod_unit *u, double max_m, double *out)
{
    double v;
    if (!walk_number(w, item, key, required, 0.0, max_m / u->metres, &v))
        return false;
    *out = v * u->metres;
    return true;
}

void aerod_read_launch_lug(walk *w, const cJSON *obj, const aerod_unit *u, aero_drag_input *in)
{
    static const char *const K[] = {"length", "outer_diameter", "inner_diameter"};
    const cJSON *f[N(K)];
    if (!walk_object(w, obj, K, N(K), f))
        return;
    bool ok = length_of(w, f[0], "length", true, u, 10.0, &in->lug_length);
    ok &= length_of(w, f[1], "outer_diameter", true, u, 1.0, &in->lug_outer_diameter);
    in->lug_inner_diameter = 0.0;
    if (f[2] && length_of(w, f[2], "inner_diameter", true, u, 1.0, &in->lug_inner_diameter) && ok &&
        !(in->lug_inner_diameter < in->lug_outer_diameter)) {
        size_t saved = walk_push_key(w, "inner_diameter");
        walk_error(w, "out_of_range", "must be less than outer_diameter");
        walk_pop(w, saved);
        ok = false;
    }
    in->has_launch_lug = ok;
}

void aerod_read_rail_buttons(walk *w, const cJSON *obj, const aerod_unit *u, aero_drag_input *in)
{
    static const char *const K[] = {"count", "diameter", "height"};
    const cJSON *f[N(K)];
    if (!walk_object(w, obj, K, N(K), f))
        return;
    long count = 0;
    bool ok = walk_int(w, f[0], "count", true, 1, 16, &count);
    ok &= length_of(w, f[1], "diameter", true, u, 0.2, &in->button_diameter);
    ok &= length_of(w, f[2], "height", true, u, 0.2, &in->button_height);
    in->rail_buttons = ok ? (int)count : 0;
}

void aerod_read_drag_calibration(walk *w, const cJSON *obj, aerod_request *r)
{
    static const char *const K[] = {"factor", "mach", "cd"};
    const cJSON *f[N(K)];
    if (!walk_object(w, obj, K, N(K), f))
        return;
    if (f[0] && (f[1] || f[2])) {
        size_t saved = walk_push_key(w, "factor");
        walk_error(w, "conflicting_fields", "give factor, or mach and cd, not both");
        walk_pop(w, saved);
        return;
    }
    if (f[0]) {
        r->has_calibration = walk_number(w, f[0], "factor", true, 0.1, 10.0, &r->calibration_factor);
        return;
    }
    bool ok = walk_number(w, f[1], "mach", true, 0.0, 10.0, &r->calibration_mach);
    ok &= walk_number(w, f[2], "cd", true, 0.01, 10.0, &r->calibration_cd);
    r->has_calibration = ok;
}
