#include "core/base.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/alloc.h"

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
    char raw[sizeof err->msg];
    if (file && line > 0)
        snprintf(raw, sizeof raw, "%s:%d: %s", file, line, what);
    else if (file)
        snprintf(raw, sizeof raw, "%s: %s", file, what);
    else
        snprintf(raw, sizeof raw, "%s", what);
    peel_printable(raw, err->msg, sizeof err->msg);
}

int peel_name_is_valid(const char *s)
{
    if (!s[0] || strlen(s) > 40 || !isalpha((unsigned char)s[0]))
        return 0;
    for (; *s; s++)
        if (!isalnum((unsigned char)*s) && *s != '_')
            return 0;
    return 1;
}

void peel_printable(const char *s, char *out, size_t n)
{
    size_t k = 0;
    for (; *s && k + 5 < n; s++) {
        unsigned char c = (unsigned char)*s;
        if (c >= 0x20 && c != 0x7f)
            out[k++] = (char)c;
        else
            k += (size_t)snprintf(out + k, n - k, c == '\n' ? "\\n" : c == '\t' ? "\\t" : "\\x%02x", c);
    }
    out[k < n ? k : n - 1] = 0;
}

int peel_rays_meet(PeelVec2 a, PeelVec2 da, PeelVec2 b, PeelVec2 db, double *ta, double *tb)
{
    double den = peel_v2_cross(da, db);
    if (fabs(den) < 1e-12)
        return 0;
    PeelVec2 d = peel_v2_sub(b, a);
    *ta = peel_v2_cross(d, db) / den;
    *tb = peel_v2_cross(d, da) / den;
    return *ta > 0 && *tb > 0;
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

PeelVec2 peel_bisector(const PeelVec2 *prev, PeelVec2 p, const PeelVec2 *next)
{
    PeelVec2 nl = {0, 0}, nr = {0, 0};
    if (prev)
        nl = peel_v2_left(peel_v2_norm(peel_v2_sub(p, *prev)));
    if (next)
        nr = peel_v2_left(peel_v2_norm(peel_v2_sub(*next, p)));
    PeelVec2 b = peel_v2_norm(peel_v2_add(nl, nr));
    if (peel_v2_len(b) < 0.5)
        b = next ? nr : nl;
    return b;
}

double peel_border_distance(PeelVec2 p, PeelVec2 n, double w, double h)
{
    double t = 1e300;
    if (n.x > 1e-12)
        t = fmin(t, (w - p.x) / n.x);
    if (n.x < -1e-12)
        t = fmin(t, -p.x / n.x);
    if (n.y > 1e-12)
        t = fmin(t, (h - p.y) / n.y);
    if (n.y < -1e-12)
        t = fmin(t, -p.y / n.y);
    return t;
}

int peel_array_reserve(void *arrp, int *cap, int need, size_t elem)
{
    if (need <= *cap)
        return 0;
    int nc = *cap ? *cap : 64;
    while (nc < need) {
        if (nc > INT_MAX / 2)
            return -1;
        nc *= 2;
    }
    void *old; /* arrp points to a T *: copied, not cast, to keep aliasing rules */
    memcpy(&old, arrp, sizeof old);
    void *a = realloc(old, elem * (size_t)nc);
    if (!a)
        return -1;
    memcpy(arrp, &a, sizeof a);
    *cap = nc;
    return 0;
}

#ifdef PEEL_FAIL_ALLOC
#undef malloc
#undef calloc
#undef realloc
#undef strdup
#undef rename
static long alloc_count, alloc_fail_at = -1;

static void alloc_report(void)
{
    fprintf(stderr, "allocations: %ld\n", alloc_count);
}

static int alloc_fails(void)
{
    if (alloc_fail_at < 0) {
        const char *e = getenv("PEEL_FAIL_ALLOC");
        alloc_fail_at = e ? atol(e) : 0;
        if (alloc_fail_at == 0)
            atexit(alloc_report); /* PEEL_FAIL_ALLOC=0: count them */
    }
    return ++alloc_count == alloc_fail_at;
}

void *peel_test_malloc(size_t n) { return alloc_fails() ? NULL : malloc(n); }
void *peel_test_calloc(size_t n, size_t m) { return alloc_fails() ? NULL : calloc(n, m); }
void *peel_test_realloc(void *p, size_t n) { return alloc_fails() ? NULL : realloc(p, n); }
char *peel_test_strdup(const char *s) { return alloc_fails() ? NULL : strdup(s); }

/* PEEL_FAIL_RENAME=n: the n-th rename fails as the system would refuse it
 * (a file of another user in a sticky folder), for the commit's restore
 * path (tests/failalloc.sh). */
int peel_test_rename(const char *from, const char *to)
{
    static long count, fail_at = -1;
    if (fail_at < 0) {
        const char *e = getenv("PEEL_FAIL_RENAME");
        fail_at = e ? atol(e) : 0;
    }
    if (++count == fail_at) {
        errno = EPERM;
        return -1;
    }
    return rename(from, to);
}
#endif

PeelUnit peel_unit_metres(void) { return (PeelUnit){"m", 1.0, 0}; }

int peel_unit_of(const char *name, PeelUnit *out)
{
    static const PeelUnit units[] = {{"m", 1.0, 0}, {"cm", 0.01, -2}, {"mm", 0.001, -3}, {"in", 0.0254, 1}};
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (!strcmp(name, units[i].name)) {
            *out = units[i];
            return 1;
        }
    return 0;
}

/* v times 10^e, as the decimal it was typed as shifted: "%.14e" gives back
 * any value typed with at most 15 significant digits */
static double shift10(double v, int e)
{
    if (e == 0 || v == 0 || !peel_is_valid(v))
        return v;
    char buf[64], out[80];
    snprintf(buf, sizeof buf, "%.14e", v);
    char *x = strchr(buf, 'e');
    if (!x)
        return v * pow(10, e);
    int ex = atoi(x + 1) + e;
    *x = 0;
    snprintf(out, sizeof out, "%se%d", buf, ex);
    return strtod(out, NULL);
}

double peel_unit_to_metres(const PeelUnit *u, double v)
{
    return u->exp10 <= 0 ? shift10(v, u->exp10) : v * u->metres;
}

double peel_unit_from_metres(const PeelUnit *u, double metres)
{
    return u->exp10 <= 0 ? shift10(metres, -u->exp10) : metres / u->metres;
}

const char *peel_version(void) { return PEEL_VERSION; }
