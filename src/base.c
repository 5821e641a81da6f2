#include "peel/base.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

void peel_assert_fail(const char *cond, const char *file, int line)
{
    fprintf(stderr, "peel: internal error: %s:%d: assertion '%s' failed\n",
            file, line, cond);
    abort();
}

void peel_error_set(PeelError *err, const char *file, int line,
                    const char *fmt, ...)
{
    if (!err)
        return;
    char what[768];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    if (file && line > 0)
        snprintf(err->msg, sizeof err->msg, "%s:%d: %s", file, line, what);
    else if (file)
        snprintf(err->msg, sizeof err->msg, "%s: %s", file, what);
    else
        snprintf(err->msg, sizeof err->msg, "%s", what);
}

double peel_seg_dist(PeelVec2 p, PeelVec2 a, PeelVec2 b, double *t_out)
{
    PeelVec2 ab = peel_v2_sub(b, a);
    double l2 = peel_v2_dot(ab, ab);
    double t = l2 > 0 ? peel_v2_dot(peel_v2_sub(p, a), ab) / l2 : 0;
    if (t < 0)
        t = 0;
    if (t > 1)
        t = 1;
    if (t_out)
        *t_out = t;
    return peel_v2_len(peel_v2_sub(p, peel_v2_lerp(a, b, t)));
}
