#include "api/view.h"

#include <string.h>

static const char *const BLOCKS[AEROD_BLOCK_COUNT] = {"summary",  "vehicle", "barrowman",
                                                      "extended", "drag",    "stability",
                                                      "warnings", "at_mach", "uncertainty"};

unsigned aerod_block_find(const char *name, size_t len)
{
    for (unsigned i = 0; i < AEROD_BLOCK_COUNT; i++)
        if (strlen(BLOCKS[i]) == len && memcmp(BLOCKS[i], name, len) == 0)
            return 1u << i;
    return 0;
}

bool aerod_block_list(const char *list, unsigned *blocks)
{
    unsigned out = 0;
    for (const char *p = list;; p++) {
        size_t n = strcspn(p, ",");
        unsigned b = aerod_block_find(p, n);
        if (b == 0)
            return false;
        out |= b;
        p += n;
        if (*p == '\0')
            break;
    }
    *blocks = out;
    return true;
}

bool aerod_severity_find(const char *name, aero_severity *out)
{
    static const aero_severity all[] = {AERO_INFO, AERO_WARNING, AERO_ERROR};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        if (strcmp(aero_severity_name(all[i]), name) == 0) {
            *out = all[i];
            return true;
        }
    return false;
}

unsigned aerod_view_blocks(const aerod_view *req, const aerod_view *over)
{
    if (over && over->has_blocks)
        return over->blocks;
    return req && req->has_blocks ? req->blocks : AEROD_BLOCKS_DEFAULT;
}

aero_severity aerod_view_min_severity(const aerod_view *req, const aerod_view *over)
{
    if (over && over->has_min_severity)
        return over->min_severity;
    return req && req->has_min_severity ? req->min_severity : AERO_WARNING;
}
