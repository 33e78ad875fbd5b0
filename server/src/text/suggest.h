/* "Did you mean": the valid choice a misspelt key or enum value most likely
 * meant, by edit distance, case and prefix. */
#ifndef AEROD_SUGGEST_H
#define AEROD_SUGGEST_H

#include <stddef.h>

/* Strings longer than this are not compared (no suggestion for them). */
#define AEROD_SUGGEST_MAX 64
/* The largest edit distance suggested: 1 for a string of up to 3 bytes
 * (where 2 edits leave little of it), else 2. */
#define AEROD_SUGGEST_DISTANCE 2

/* The optimal-string-alignment distance of a and b: the fewest insertions,
 * deletions, substitutions and swaps of two adjacent bytes, no substring
 * edited twice (Damerau's four errors, which make most typing mistakes).
 * Exact bytes, case included. SIZE_MAX when a string is longer than
 * AEROD_SUGGEST_MAX. */
size_t aerod_edit_distance(const char *a, const char *b);

/* The choice given most likely meant, or NULL: a choice equal to it but for
 * ASCII case; else the one choice nearest to it, ignoring case, within
 * AEROD_SUGGEST_DISTANCE (and nearer than the choice is long); else the one
 * choice it is a prefix of (3 bytes at least). A tie is no suggestion. */
const char *aerod_suggest(const char *given, const char *const *choices, size_t n);

#endif
