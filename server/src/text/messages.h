/* The English of the request's errors: every message the JSON reader, the
 * API and the HTTP layer give a client, in one place (the diagnostics'
 * sentences are text/diag_text.c). printf formats where they take numbers. */
#ifndef AEROD_MESSAGES_H
#define AEROD_MESSAGES_H

#define AEROD_MSG_APPEARS_MORE_THAN_ONCE "appears more than once"
#define AEROD_MSG_A_METHOD_FAILED_ON_A "a method failed on a validated vehicle"
#define AEROD_MSG_A_RESULT_WAS_NOT_FINITE "a result was not finite"
#define AEROD_MSG_CG_POSITIONS_TYPE "must be an array of CG positions (got %s)"
#define AEROD_MSG_GIVE_FACTOR_OR_MACH_AND "give factor, or mach and cd, not both"
#define AEROD_MSG_GIVE_FINISH_OR_ROUGHNESS_NOT "give finish or roughness, not both"
#define AEROD_MSG_GIVE_SWEEP_LENGTH_OR_SWEEP "give sweep_length or sweep_angle_deg, not both"
#define AEROD_MSG_DID_YOU_MEAN " (did you mean \"%s\"?)"   /* appended to another message */
#define AEROD_MSG_IS_REQUIRED "is required"
#define AEROD_MSG_JSON_AT "%s at line %zu, column %zu (byte %zu)"
#define AEROD_MSG_METHOD_NOT_ALLOWED_ON_THIS "method not allowed on this resource (see the Allow header)"
#define AEROD_MSG_MUST_BE_AN_ARRAY_GOT "must be an array (got %s)"
#define AEROD_MSG_MUST_BE_AN_INTEGER_GOT "must be an integer (got %g)"
#define AEROD_MSG_MUST_BE_AN_OBJECT_GOT "must be an object (got %s)"
#define AEROD_MSG_MUST_BE_AT_MOST_BYTES "must be at most %zu bytes long"
#define AEROD_MSG_MUST_BE_A_FINITE_NUMBER "must be a finite number (got a value out of double range)"
#define AEROD_MSG_MUST_BE_A_NUMBER_GOT "must be a number (got %s)"
#define AEROD_MSG_MUST_BE_A_STRING_GOT "must be a string (got %s)"
#define AEROD_MSG_MUST_BE_A_BOOLEAN_GOT "must be true or false (got %s)"
#define AEROD_MSG_MUST_BE_GREATER_THAN_ZERO "must be greater than zero"
#define AEROD_MSG_MUST_BE_ONE_OF "must be one of: %s"
#define AEROD_MSG_MUST_HOLD_TO_ENTRIES_GOT "must hold %zu to %zu entries (got %d)"
#define AEROD_MSG_MUST_HOLD_TO_POSITIONS_GOT "must hold 1 to %d positions (got %d)"
#define AEROD_MSG_MUST_HOLD_TO_VALUES_GOT "must hold 1 to %zu values (got %d)"
#define AEROD_MSG_MUST_LIE_IN_GOT "must lie in [%g, %g] (got %g)"
#define AEROD_MSG_MUST_NOT_BE_LESS_THAN "must not be less than from (%g)"
#define AEROD_MSG_NOT_A_FIELD_OF_TYPE "is not a field of a %s"
#define AEROD_MSG_NOT_A_FIELD_OF_PLANFORM "is not a field of a fin set of planform %s"
#define AEROD_MSG_NO_SUCH_RESOURCE "no such resource"
#define AEROD_MSG_OUT_OF_MEMORY "out of memory"
#define AEROD_MSG_POINTS_TYPE "must be an array of points [x, y] (got %s)"
#define AEROD_MSG_POINT_TYPE "must be a point [x, y], an array of two numbers (got %s)"
#define AEROD_MSG_SWEEP_TYPE "must be an array of numbers or a {from, to, step} range (got %s)"
#define AEROD_MSG_THE_CASE_COULD_NOT_BE "the case could not be prepared"
#define AEROD_MSG_THE_DRAG_BUILD_UP_COULD "the drag build-up could not be prepared"
#define AEROD_MSG_THE_DRAG_BUILD_UP_FAILED "the drag build-up failed on a validated vehicle"
#define AEROD_MSG_THE_EXTENDED_METHOD_COULD_NOT "the extended method could not be prepared"
#define AEROD_MSG_THE_RANGE_GIVES_POINTS_AT "the range gives %.0f points; at most %zu allowed"
#define AEROD_MSG_THE_REPLY_EXCEEDS_THE_OUTPUT "the reply exceeds the output limit"
#define AEROD_MSG_THE_REQUEST_BODY_MUST_BE "the request body must be application/json"
#define AEROD_MSG_A_DESIGN_FILE_MUST_BE \
    "a design file must be sent as application/zip, application/gzip or application/xml"
#define AEROD_MSG_IMAGE_NAME \
    "image must be one of side_view, cn_alpha, cp, margin, cd, alpha_cn, alpha_cp"
#define AEROD_MSG_IMAGE_NOT_AVAILABLE \
    "the request has no such image (margin needs vehicle.mass.cg; alpha_cn and alpha_cp an " \
    "angle-of-attack sweep)"
#define AEROD_MSG_STAGE_QUERY "stage must be a stage number, 0 for the top stage"
#define AEROD_MSG_TABLE_QUERY "table must be mach, alpha or drag"
#define AEROD_MSG_DRAINING \
    "the daemon is draining after SIGTERM: it finishes what is in flight and takes nothing new"
#define AEROD_MSG_INCLUDE_EMPTY "must name at least one block"
#define AEROD_MSG_INCLUDE_TWICE "names a block already named"
#define AEROD_MSG_INCLUDE_QUERY "include must be a comma-separated list of: %s"
#define AEROD_MSG_MIN_SEVERITY_QUERY "min_severity must be info, warning or error"
#define AEROD_MSG_THE_STABILITY_ANALYSIS_FAILED_ON "the stability analysis failed on a validated vehicle"
#define AEROD_MSG_THE_UNCERTAINTY_FAILED "the margins' uncertainty failed on a validated vehicle"
#define AEROD_MSG_TOLERANCE_NOT_PROPAGATED                                                       \
    "cannot be propagated: the vehicle with a fin tolerance applied on both sides breaks a rule "  \
    "or has no centre of pressure"
#define AEROD_MSG_FRAMING_FIELD_NAME \
    "a header field name is not a token (a space before its colon, or a folded line)"
#define AEROD_MSG_FRAMING_CONTENT_LENGTH_TWICE "Content-Length appears more than once"
#define AEROD_MSG_FRAMING_LENGTH_AND_CHUNKED "Content-Length and Transfer-Encoding together"
#define AEROD_MSG_FRAMING_HOST_TWICE "Host appears more than once"
#define AEROD_MSG_FRAMING_HOST_MISSING "an HTTP/1.1 request must have a Host header"
#define AEROD_MSG_TRANSFER_ENCODING_MUST_BE_EXACTLY "Transfer-Encoding must be exactly 'chunked'"
#define AEROD_MSG_UNKNOWN_FIELD "is not a field of this object"
#define AEROD_MSG_VEHICLE_NOT_WRAPPED                                                        \
    "is required: the vehicle must be wrapped in {\"vehicle\": ...}; the request's top level "  \
    "holds vehicle fields (nose, body, fin_sets, ...) instead"
#define AEROD_MSG_UNITS_REQUIRED \
    "is required: the unit of every length, one of m, cm, mm, in, ft"

#endif
