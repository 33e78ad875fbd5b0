/* Units at the edge: the request's length unit and the one place where
 * numbers are converted between what a client writes or reads and the
 * core's SI (metres, radians). */
#ifndef AEROD_UNITS_H
#define AEROD_UNITS_H

#include <stddef.h>

typedef struct {
    const char *name;   /* "m", "cm", "mm", "in", "ft" */
    double metres;      /* one unit in metres */
} aerod_unit;

/* The unit of that name, or NULL. */
const aerod_unit *aerod_unit_find(const char *name);
/* The unit of names[0..n) a misspelt units value most likely meant: the
 * unit a word names ("millimetres", "Inches"), else aerod_suggest's. */
const char *aerod_unit_suggest(const char *given, const char *const *names, size_t n);
/* Metres: the reader's unit until the request names its own (vehicle.units
 * is required, so no analysis runs on it unasked). */
const aerod_unit *aerod_unit_default(void);

/* The sizes of real rockets, in metres, against which a vehicle's size
 * suggests a unit mix-up (UNITS_SUSPECT, docs/warnings.md). Lower: the
 * smallest flown models, such as a half-scale Estes Mosquito 54 mm long and
 * 7 mm across ("The Gnat", amateurgeek.blogspot.com, 2009), with margin.
 * Upper: the largest amateur vehicles, such as Copenhagen Suborbitals'
 * Spica: 955 mm across and about 13 m tall in its 2015 preliminary design
 * (aerospaceblog.wordpress.com, 2015-01-04), 15 to 18 m long and about 1 m
 * across in 2019 (rapidus.se, 2019-02-06); 20 m and 1.5 m leave margin. */
#define AEROD_PLAUSIBLE_LENGTH_MIN 0.05
#define AEROD_PLAUSIBLE_LENGTH_MAX 20.0
#define AEROD_PLAUSIBLE_DIAMETER_MIN 0.005
#define AEROD_PLAUSIBLE_DIAMETER_MAX 1.5

/* The unit a vehicle of that length and reference diameter (in metres, as
 * read in the declared unit) was most likely written in, or NULL: NULL when
 * both lie in the plausible ranges, or when no other unit brings both into
 * them; of several that do, the one whose sizes lie nearest the ranges'
 * geometric middles (the sum of the two distances in log scale). */
const aerod_unit *aerod_unit_suspect(const aerod_unit *declared, double length, double diameter);

/* What a number is: lengths, areas and volumes are in the request's unit,
 * angles in degrees on the wire; everything else is as the core has it. */
typedef enum {
    AEROD_Q_PLAIN,
    AEROD_Q_LENGTH,
    AEROD_Q_AREA,
    AEROD_Q_VOLUME,
    AEROD_Q_ANGLE
} aerod_quantity;

/* A number as the client wrote it, in SI. */
double aerod_si(const aerod_unit *u, aerod_quantity q, double client);
/* An SI number as the client reads it. */
double aerod_shown(const aerod_unit *u, aerod_quantity q, double si);
/* The factor that turns a column of SI numbers into the client's. */
double aerod_scale(const aerod_unit *u, aerod_quantity q);

#endif
