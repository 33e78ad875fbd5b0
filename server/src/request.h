/* A parsed, validated request: the core's vehicle (SI) plus what the edge
 * keeps for the reply (units, name) and the flight conditions. */
#ifndef AEROD_REQUEST_H
#define AEROD_REQUEST_H

#include <stdbool.h>
#include <stddef.h>
#include "aero/drag.h"
#include "aero/stability.h"
#include "aero/vehicle.h"
#include "api.h"
#include "units.h"

#define AEROD_MAX_POINTS AEROD_API_MAX_POINTS   /* hard cap of a Mach or angle sweep */
#define AEROD_MAX_NAME 128      /* bytes of vehicle.name */

typedef enum { AEROD_POWER_OFF, AEROD_POWER_ON } aerod_power;

typedef struct {
    aero_vehicle vehicle;
    const aerod_unit *unit;
    char name[AEROD_MAX_NAME + 1];
    bool has_roughness;
    double roughness;           /* surface roughness height, metres */
    char finish[24];            /* the named finish, or "" */
    size_t n_mach;
    double mach[AEROD_MAX_POINTS];
    size_t n_alpha;
    double alpha_deg[AEROD_MAX_POINTS];
    double alpha_mach;          /* Mach of the angle-of-attack block, <= 0.5 */
    double altitude;            /* metres */
    aerod_power power;
    aero_drag_input drag;       /* roughness, power, nozzle, excrescences: set from the above */
    bool has_calibration;       /* conditions.drag_calibration */
    double calibration_factor;  /* given, or 0 when a measured CD is given */
    double calibration_mach, calibration_cd;
    bool has_wind_speed;
    double wind_speed;          /* m/s */
    bool has_rail_exit_speed;
    double rail_exit_speed;     /* m/s */
    bool has_gust_speed;
    double gust_speed;          /* m/s, U of equ. 3.2 when it is not the wind speed */
    aero_flight flight;         /* the flight object, with the launch speeds copied in */
    aero_stability_limits limits;   /* the verdict's thresholds: defaults, then the flight object */
} aerod_request;

#endif
