/* The aero core of aerod: pure C11, no I/O, no globals, no allocation.
 * Plain structs in, results into caller-owned memory; thread-safe. */
#ifndef AERO_AERO_H
#define AERO_AERO_H

#include "aero/status.h"
#include "aero/vehicle.h"
#include "aero/validate.h"
#include "aero/geometry.h"
#include "aero/barrowman.h"

#endif
