/* JSON request -> validated aerod_request (SI), or the list of everything
 * wrong with it, each error with the JSON pointer of the field at fault. */
#ifndef AEROD_JSON_IN_H
#define AEROD_JSON_IN_H

#include <stdbool.h>
#include <stddef.h>
#include "api.h"
#include "errors.h"
#include "request.h"

/* text must be NUL-terminated at text[len]. Returns true when req is valid
 * (the core's aero_validate() included); otherwise errs holds the errors. */
bool aerod_parse_request(const char *text, size_t len, const aerod_api_limits *limits,
                         aerod_request *req, aerod_errors *errs);

#endif
