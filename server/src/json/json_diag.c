#include "json/json_diag.h"

void aerod_write_diag(jw *w, const aero_diag *d, const aerod_text_ctx *ctx)
{
    char msg[640], ptr[256];
    aerod_diag_message(d, ctx, msg, sizeof msg);
    aerod_diag_pointer(d, ptr, sizeof ptr);
    jw_object(w);
    jw_kstring(w, "code", aero_code_name(d->code));
    jw_kstring(w, "severity", aero_severity_name(d->severity));
    jw_kstring(w, "message", msg);
    jw_kstring(w, "pointer", ptr);
    if (d->source)
        jw_kstring(w, "source", d->source);
    if (d->has_mach)
        jw_knumber(w, "mach", d->mach);
    if (d->has_alpha)
        jw_knumber(w, "alpha_deg", d->alpha_deg);
    if (d->count > 1)
        jw_kint(w, "occurrences", (long long)d->count);
    jw_object_end(w);
}

void aerod_write_diags(jw *w, const aero_diags *diags, const aerod_text_ctx *ctx, aero_severity min)
{
    jw_key(w, "warnings");
    jw_array(w);
    for (size_t i = 0; i < diags->n; ++i)
        if (diags->items[i].severity >= min)
            aerod_write_diag(w, &diags->items[i], ctx);
    jw_array_end(w);
}
