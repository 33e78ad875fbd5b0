/* The core's validation issues as request errors: JSON pointers and
 * messages in the request's own units. */
#ifndef AEROD_VEHICLE_ERRORS_H
#define AEROD_VEHICLE_ERRORS_H

#include "aero/validate.h"
#include "errors.h"
#include "request.h"

/* The JSON pointer of a component's field ("/vehicle/fin_sets/0/span"). */
void aerod_part_pointer(aero_part part, size_t index, aero_field field, char *buf, size_t cap);

/* Runs aero_validate() on req->vehicle and adds an "invalid_vehicle" error
 * for each issue. */
void aerod_vehicle_errors(const aerod_request *req, aerod_errors *errs);

#endif
