#include "api/units.h"

#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "aero/constants.h"
#include "text/suggest.h"

static const aerod_unit UNITS[] = {
    {"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}, {"ft", 0.3048},
};

const aerod_unit *aerod_unit_find(const char *name)
{
    for (size_t i = 0; i < sizeof UNITS / sizeof UNITS[0]; ++i)
        if (strcmp(UNITS[i].name, name) == 0)
            return &UNITS[i];
    return NULL;
}

const aerod_unit *aerod_unit_default(void) { return &UNITS[0]; }

double aerod_si(const aerod_unit *u, aerod_quantity q, double v)
{
    switch (q) {
    case AEROD_Q_LENGTH: return v * u->metres;
    case AEROD_Q_AREA: return v * u->metres * u->metres;
    case AEROD_Q_VOLUME: return v * u->metres * u->metres * u->metres;
    case AEROD_Q_ANGLE: return v * AERO_PI / 180.0;
    case AEROD_Q_PLAIN: break;
    }
    return v;
}

double aerod_shown(const aerod_unit *u, aerod_quantity q, double v)
{
    double m = u->metres;
    switch (q) {
    case AEROD_Q_LENGTH: return v / m;
    case AEROD_Q_AREA: return v / (m * m);
    case AEROD_Q_VOLUME: return v / (m * m * m);
    case AEROD_Q_ANGLE: return v * 180.0 / AERO_PI;
    case AEROD_Q_PLAIN: break;
    }
    return v;
}

double aerod_scale(const aerod_unit *u, aerod_quantity q) { return aerod_shown(u, q, 1.0); }

/* The units' names spelt out, British and American, for suggestions. */
static const struct {
    const char *word;
    const char *unit;
} WORDS[] = {
    {"metre", "m"},       {"metres", "m"},       {"meter", "m"},       {"meters", "m"},
    {"centimetre", "cm"}, {"centimetres", "cm"}, {"centimeter", "cm"}, {"centimeters", "cm"},
    {"millimetre", "mm"}, {"millimetres", "mm"}, {"millimeter", "mm"}, {"millimeters", "mm"},
    {"inch", "in"},       {"inches", "in"},      {"foot", "ft"},       {"feet", "ft"},
};

const char *aerod_unit_suggest(const char *given, const char *const *names, size_t n)
{
    for (size_t i = 0; i < sizeof WORDS / sizeof WORDS[0]; ++i) {
        if (strlen(given) != strlen(WORDS[i].word))
            continue;
        size_t k = 0;
        while (given[k] && (given[k] | 0x20) == WORDS[i].word[k])
            ++k;
        if (!given[k])
            for (size_t j = 0; j < n; ++j)
                if (strcmp(names[j], WORDS[i].unit) == 0)
                    return names[j];
    }
    return aerod_suggest(given, names, n);
}

static bool plausible(double length, double diameter)
{
    return length >= AEROD_PLAUSIBLE_LENGTH_MIN && length <= AEROD_PLAUSIBLE_LENGTH_MAX &&
           diameter >= AEROD_PLAUSIBLE_DIAMETER_MIN && diameter <= AEROD_PLAUSIBLE_DIAMETER_MAX;
}

const aerod_unit *aerod_unit_suspect(const aerod_unit *declared, double length, double diameter)
{
    if (!(length > 0.0) || !(diameter > 0.0) || plausible(length, diameter))
        return NULL;
    double mid_l = sqrt(AEROD_PLAUSIBLE_LENGTH_MIN * AEROD_PLAUSIBLE_LENGTH_MAX);
    double mid_d = sqrt(AEROD_PLAUSIBLE_DIAMETER_MIN * AEROD_PLAUSIBLE_DIAMETER_MAX);
    const aerod_unit *best = NULL;
    double best_score = HUGE_VAL;
    for (size_t i = 0; i < sizeof UNITS / sizeof UNITS[0]; ++i) {
        const aerod_unit *u = &UNITS[i];
        if (u == declared)
            continue;
        double k = u->metres / declared->metres;   /* the same figures in u */
        double l = length * k, d = diameter * k;
        if (!plausible(l, d))
            continue;
        double score = fabs(log(l / mid_l)) + fabs(log(d / mid_d));
        if (score < best_score) {
            best_score = score;
            best = u;
        }
    }
    return best;
}
