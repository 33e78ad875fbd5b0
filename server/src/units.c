#include "units.h"

#include <string.h>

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

const char *aerod_unit_names(void) { return "m, cm, mm, in, ft"; }
