/* Shared basics: vectors, errors, assertions. */
#ifndef PEEL_BASE_H
#define PEEL_BASE_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "peel/peel.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Programmer mistakes; user input goes through PeelError instead. */
#define PEEL_ASSERT(c) \
    ((c) ? (void)0 : peel_assert_fail(#c, __FILE__, __LINE__))
void peel_assert_fail(const char *cond, const char *file, int line);



/* The message, made printable (peel_printable). */
void peel_error_set(PeelError *err, const char *file, int line,
                    const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* A scene's unit of length (its `units`): the simulation runs in metres,
 * and lengths are read and written in this unit. */
typedef struct PeelUnit {
    char name[4];   /* "m", "cm", "mm", "in" */
    double metres;  /* one unit in metres */
    int exp10;      /* metres = 10^exp10 exactly (0, -2, -3), or 1 for inches */
} PeelUnit;
PeelUnit peel_unit_metres(void);
/* The unit of a name, or 0 when the name is none of them. */
int peel_unit_of(const char *name, PeelUnit *out);
/* v units in metres and back: a decimal shift for powers of ten (a value
 * typed with up to 15 digits gives the double of the same value typed in
 * metres), a product for inches. */
double peel_unit_to_metres(const PeelUnit *u, double v);
double peel_unit_from_metres(const PeelUnit *u, double metres);

static inline PeelVec2 peel_v2(double x, double y) { return (PeelVec2){x, y}; }
static inline PeelVec2 peel_v2_add(PeelVec2 a, PeelVec2 b) { return peel_v2(a.x + b.x, a.y + b.y); }
static inline PeelVec2 peel_v2_sub(PeelVec2 a, PeelVec2 b) { return peel_v2(a.x - b.x, a.y - b.y); }
static inline PeelVec2 peel_v2_scale(PeelVec2 a, double s) { return peel_v2(a.x * s, a.y * s); }
static inline double peel_v2_dot(PeelVec2 a, PeelVec2 b) { return a.x * b.x + a.y * b.y; }
static inline double peel_v2_cross(PeelVec2 a, PeelVec2 b) { return a.x * b.y - a.y * b.x; }
static inline double peel_v2_len(PeelVec2 a) { return sqrt(a.x * a.x + a.y * a.y); }
/* Left normal: the direction rotated by +90 degrees. */
static inline PeelVec2 peel_v2_left(PeelVec2 a) { return peel_v2(-a.y, a.x); }
static inline PeelVec2 peel_v2_lerp(PeelVec2 a, PeelVec2 b, double t) {
    return peel_v2(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t);
}
static inline PeelVec2 peel_v2_norm(PeelVec2 a) {
    double l = peel_v2_len(a);
    return l > 0 ? peel_v2_scale(a, 1.0 / l) : peel_v2(0, 0);
}
static inline int peel_is_valid(double v) { return isfinite(v); }
/* t limited to 0 .. 1 */
static inline double peel_clamp01(double t) { return t < 0 ? 0 : (t > 1 ? 1 : t); }
/* 0 below 0, 1 above 1, the smooth cubic 3 t^2 - 2 t^3 between */
static inline double peel_smoothstep(double t)
{
    t = peel_clamp01(t);
    return t * t * (3 - 2 * t);
}

/* 3D vectors as double[3] (mesh positions, normals): o = a - b, o = a x b,
 * a . b, and a made unit in place (its length returned; 0 stays 0). */
static inline void peel_v3_sub(const double *a, const double *b, double *o)
{
    o[0] = a[0] - b[0], o[1] = a[1] - b[1], o[2] = a[2] - b[2];
}
static inline void peel_v3_cross(const double *a, const double *b, double *o)
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}
static inline double peel_v3_dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static inline double peel_v3_norm(double *a)
{
    double l = sqrt(peel_v3_dot(a, a));
    if (l > 0)
        a[0] /= l, a[1] /= l, a[2] /= l;
    return l;
}

/* d taken the shortest way round a period (a wrapped axis' size; 0 or
 * less: no period, d as it is). Two points less than half a period apart
 * cost a comparison. */
static inline double peel_wrap(double d, double period)
{
    return period > 0 && fabs(d) > 0.5 * period ? d - period * floor(d / period + 0.5) : d;
}

/* Distance from p to segment ab, and the parameter of the closest point. */
double peel_seg_dist(PeelVec2 p, PeelVec2 a, PeelVec2 b, double *t_out);
/* Whether the rays from a along da and from b along db meet ahead of both
 * (the inside of a bend, two rows converging), at a + da ta = b + db tb;
 * 0 for parallel or diverging rays. */
int peel_rays_meet(PeelVec2 a, PeelVec2 da, PeelVec2 b, PeelVec2 db, double *ta, double *tb);

/* How far from p along dir the rectangle [0,w] x [0,h] extends (1e300
 * when dir is 0). */
double peel_border_distance(PeelVec2 p, PeelVec2 dir, double w, double h);

/* The unit left bisector at p of a path prev -> p -> next (either may be
 * NULL at an end, where it is the one segment's left normal); where the
 * path doubles back, the normal of the segment after p. Every path of the
 * model (growing cracks, finished ones, coarse ones) uses this one. */
PeelVec2 peel_bisector(const PeelVec2 *prev, PeelVec2 p, const PeelVec2 *next);

/* The one growable-array helper: makes room for need elements of elem
 * bytes in *arrp (arrp is a T **, *cap its capacity, doubling from 64).
 * Returns 0, or -1 with the array and *cap unchanged when memory runs out.
 * Arrays that share a count grow each with a copy of the capacity. */
int peel_array_reserve(void *arrp, int *cap, int need, size_t elem);

#endif
