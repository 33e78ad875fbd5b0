/* A request read from JSON: the core's analysis case (SI) plus what the
 * edge keeps for the reply (the request's unit and the vehicle's name), and
 * the storage of the case's sweeps. */
#ifndef AEROD_REQUEST_H
#define AEROD_REQUEST_H

#include <stdbool.h>
#include <stddef.h>
#include "aero/case.h"
#include "api/api.h"
#include "api/units.h"
#include "api/view.h"

#define AEROD_MAX_POINTS AEROD_API_MAX_POINTS   /* hard cap of a Mach or angle sweep */
#define AEROD_MAX_NAME 128      /* bytes of vehicle.name */

typedef struct {
    aero_case c;
    const aerod_unit *unit;           /* the request's; metres when has_unit is false */
    bool has_unit;                    /* vehicle.units was given and valid */
    char name[AEROD_MAX_NAME + 1];
    aerod_view view;                  /* "include" and "min_severity" */
    double mach[AEROD_MAX_POINTS];    /* c.conditions.mach points here */
    double alpha[AEROD_MAX_POINTS];   /* c.conditions.alpha (radians) */
} aerod_request;

#endif
