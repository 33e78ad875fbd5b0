#include "text/suggest.h"

#include <stdbool.h>
#include <stdint.h>
#include <string.h>

size_t aerod_edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > AEROD_SUGGEST_MAX || lb > AEROD_SUGGEST_MAX)
        return SIZE_MAX;
    /* d[i][j]: the distance of a's first i bytes and b's first j; three
     * rows, for the swap's look two rows back. */
    size_t rows[3][AEROD_SUGGEST_MAX + 1];
    size_t *back2 = rows[0], *back = rows[1], *cur = rows[2];
    for (size_t j = 0; j <= lb; ++j)
        back[j] = j;
    for (size_t i = 1; i <= la; ++i) {
        cur[0] = i;
        for (size_t j = 1; j <= lb; ++j) {
            size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            size_t best = back[j - 1] + cost;   /* substitution or match */
            if (back[j] + 1 < best)
                best = back[j] + 1;             /* deletion */
            if (cur[j - 1] + 1 < best)
                best = cur[j - 1] + 1;          /* insertion */
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
                back2[j - 2] + 1 < best)
                best = back2[j - 2] + 1;        /* adjacent swap */
            cur[j] = best;
        }
        size_t *t = back2;
        back2 = back;
        back = cur;
        cur = t;
    }
    return back[lb];
}

/* s in ASCII lower case into buf (AEROD_SUGGEST_MAX + 1 bytes); false when
 * it does not fit. */
static bool lower(const char *s, char *buf)
{
    size_t n = strlen(s);
    if (n > AEROD_SUGGEST_MAX)
        return false;
    for (size_t i = 0; i <= n; ++i)
        buf[i] = s[i] >= 'A' && s[i] <= 'Z' ? (char)(s[i] - 'A' + 'a') : s[i];
    return true;
}

const char *aerod_suggest(const char *given, const char *const *choices, size_t n)
{
    char g[AEROD_SUGGEST_MAX + 1], c[AEROD_SUGGEST_MAX + 1];
    if (!lower(given, g) || !*g)
        return NULL;
    size_t glen = strlen(g);
    size_t limit = glen <= 3 ? 1 : AEROD_SUGGEST_DISTANCE;
    const char *best = NULL, *prefix = NULL;
    size_t best_d = SIZE_MAX, n_best = 0, n_prefix = 0;
    for (size_t i = 0; i < n; ++i) {
        if (!lower(choices[i], c))
            continue;
        size_t d = aerod_edit_distance(g, c);
        if (d == 0)
            return choices[i];   /* the same but for case */
        if (d <= limit && d < strlen(c)) {
            if (d < best_d) {
                best_d = d;
                best = choices[i];
                n_best = 1;
            } else if (d == best_d) {
                ++n_best;
            }
        }
        if (glen >= 3 && strncmp(c, g, glen) == 0) {
            prefix = choices[i];
            ++n_prefix;
        }
    }
    if (n_best == 1)
        return best;
    if (n_best == 0 && n_prefix == 1)
        return prefix;
    return NULL;
}
