/* Length units accepted at the edge; the core works in metres. */
#ifndef AEROD_UNITS_H
#define AEROD_UNITS_H

typedef struct {
    const char *name;   /* "m", "cm", "mm", "in", "ft" */
    double metres;      /* one unit in metres */
} aerod_unit;

/* The unit of that name, or NULL. */
const aerod_unit *aerod_unit_find(const char *name);
/* Metres, the default. */
const aerod_unit *aerod_unit_default(void);
/* "m, cm, mm, in, ft", for error messages. */
const char *aerod_unit_names(void);

#endif
