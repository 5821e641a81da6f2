/* Where a surface point lies on a chart, and the way back from it to the
 * object (chart.h): the buckets of triangles over the chart's box, the
 * triangle at (u, v) (or the nearest), the scale, stretch, point and frame
 * there. */
#include "shape/chart.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "shape/chart_impl.h"
#include "core/alloc.h"

/* The bucket of x along an axis of n buckets of size b: -1 before it, n
 * past it (compared as doubles: x may be anything finite). */
static int bucket_of(double x, double b, int n)
{
    double i = floor(x / b);
    return !(i >= 0) ? -1 : (i >= n ? n : (int)i);
}

/* Triangle t's buckets (the ones its box meets), [i0, i1] x [j0, j1];
 * 0 for a degenerate triangle (nothing of the surface is in it). */
static int tri_buckets(const PeelChart *c, int t, int ij[4])
{
    const int *v = &c->tri[3 * (size_t)t];
    double du[3], dv[3];
    if (peel_chart_jacobian(c, t, du, dv) == 0)
        return 0;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (int q = 0; q < 3; q++) {
        x0 = fmin(x0, c->uv[2 * (size_t)v[q]]), x1 = fmax(x1, c->uv[2 * (size_t)v[q]]);
        y0 = fmin(y0, c->uv[2 * (size_t)v[q] + 1]), y1 = fmax(y1, c->uv[2 * (size_t)v[q] + 1]);
    }
    int i0 = bucket_of(x0, c->gw, c->gx), i1 = bucket_of(x1, c->gw, c->gx);
    int j0 = bucket_of(y0, c->gh, c->gy), j1 = bucket_of(y1, c->gh, c->gy);
    ij[0] = i0 < 0 ? 0 : i0, ij[2] = j0 < 0 ? 0 : j0;
    ij[1] = i1 >= c->gx ? c->gx - 1 : i1, ij[3] = j1 >= c->gy ? c->gy - 1 : j1;
    return 1;
}

/* Each bucket's count of triangles at the next one's start, counted in
 * size_t; stops as soon as the whole passes limit. Returns the whole. */
static size_t count_buckets(PeelChart *c, size_t limit)
{
    size_t total = 0;
    for (int t = 0; t < c->nt && total <= limit; t++) {
        int ij[4];
        if (!tri_buckets(c, t, ij))
            continue;
        total += (size_t)(ij[1] - ij[0] + 1) * (size_t)(ij[3] - ij[2] + 1);
        if (total > limit)
            break;
        for (int j = ij[2]; j <= ij[3]; j++)
            for (int i = ij[0]; i <= ij[1]; i++)
                c->bucket[(size_t)j * (size_t)c->gx + (size_t)i + 1]++;
    }
    return total;
}

int peel_chart_index(PeelChart *c, PeelError *err)
{
    /* about two triangles a bucket, of those with an area on the chart */
    int nt = c->nt, live = 0;
    for (int t = 0; t < nt; t++) {
        double du[3], dv[3];
        live += peel_chart_jacobian(c, t, du, dv) != 0;
    }
    int nb = live / 2 > 1 ? live / 2 : 1;
    c->gx = (int)fmin(4096, fmax(1, floor(sqrt(nb * c->width / c->height) + 0.5)));
    c->gy = (int)fmin(4096, fmax(1, floor(nb / (double)c->gx + 0.5)));
    c->gw = c->width / c->gx, c->gh = c->height / c->gy;
    size_t ng = (size_t)c->gx * (size_t)c->gy;
    if (!(c->bucket = calloc(ng + 1, sizeof *c->bucket)) || !(c->bucket_tri = malloc(sizeof *c->bucket_tri))) {
        peel_error_set(err, NULL, 0, "out of memory for the mesh");
        return -1;
    }
    /* counted (each bucket's count at the next one's start), within a
     * bound linear in the triangles and buckets that int starts hold */
    size_t limit = (size_t)PEEL_CHART_MAX_COVER * ((size_t)nt + ng);
    limit = limit < (size_t)INT_MAX ? limit : (size_t)INT_MAX;
    size_t total = count_buckets(c, limit);
    if (total > limit) {
        peel_error_set(err, NULL, 0,
                       "the mesh's triangles lie over one another in its uvs (their boxes cover the chart more than %d times "
                       "over): give each place of the surface one triangle (uvs of several parts laid over one another, "
                       "or long thin triangles across the chart)",
                       PEEL_CHART_MAX_COVER);
        return -1;
    }
    for (size_t b = 0; b < ng; b++)
        c->bucket[b + 1] += c->bucket[b];
    free(c->bucket_tri);
    if (!(c->bucket_tri = malloc(sizeof *c->bucket_tri * (total ? total : 1)))) {
        peel_error_set(err, NULL, 0, "out of memory for the mesh");
        return -1;
    }
    /* filled, each start moved to the next one's, then back by one */
    for (int t = 0; t < nt; t++) {
        int ij[4];
        if (!tri_buckets(c, t, ij))
            continue;
        for (int j = ij[2]; j <= ij[3]; j++)
            for (int i = ij[0]; i <= ij[1]; i++)
                c->bucket_tri[c->bucket[(size_t)j * (size_t)c->gx + (size_t)i]++] = t;
    }
    memmove(c->bucket + 1, c->bucket, sizeof *c->bucket * ng);
    c->bucket[0] = 0;
    return 0;
}

/* Barycentric weights of (u, v) in triangle t. */
static void bary_of(const PeelChart *c, int t, double u, double v, double b[3])
{
    const int *i = &c->tri[3 * (size_t)t];
    const double *p0 = &c->uv[2 * (size_t)i[0]], *p1 = &c->uv[2 * (size_t)i[1]], *p2 = &c->uv[2 * (size_t)i[2]];
    double det = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (p1[1] - p0[1]);
    b[1] = ((u - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (v - p0[1])) / det;
    b[2] = ((p1[0] - p0[0]) * (v - p0[1]) - (u - p0[0]) * (p1[1] - p0[1])) / det;
    b[0] = 1 - b[1] - b[2];
}

/* How far outside triangle t the weights put a point: 0 inside. */
static double outside_by(const double b[3]) { return fmax(0, -fmin(b[0], fmin(b[1], b[2]))); }

/* The distance on the chart from (u, v) to triangle t: 0 inside. */
static double tri_distance(const PeelChart *c, int t, double u, double v, const double b[3])
{
    if (outside_by(b) <= 1e-12)
        return 0;
    const int *i = &c->tri[3 * (size_t)t];
    double best = 1e300;
    for (int k = 0; k < 3; k++) {
        const double *p = &c->uv[2 * (size_t)i[k]], *q = &c->uv[2 * (size_t)i[(k + 1) % 3]];
        best = fmin(best, peel_seg_dist(peel_v2(u, v), peel_v2(p[0], p[1]), peel_v2(q[0], q[1]), NULL));
    }
    return best;
}

/* Triangle t as a candidate for (u, v): the image of the point nearest it
 * round a closing chart, its weights there, and how far off it is. */
static double candidate(const PeelChart *c, int t, double u, double v, double b[3])
{
    double best = 1e300, bb[3];
    for (int k = c->wrap ? -1 : 0; k <= (c->wrap ? 1 : 0); k++) {
        bary_of(c, t, u + k * c->width, v, bb);
        double d = tri_distance(c, t, u + k * c->width, v, bb);
        if (d < best)
            best = d, memcpy(b, bb, sizeof bb);
    }
    return best;
}

int peel_chart_locate(const PeelChart *c, double u, double v, int inside, double bary[3])
{
    if (c->wrap && (u < 0 || u >= c->width))
        u -= c->width * floor(u / c->width);
    int bi = bucket_of(u, c->gw, c->gx), bj = bucket_of(v, c->gh, c->gy);
    int best = -1;
    double best_d = 1e300, b[3];
    /* the point's bucket, then rings round it (for a point off the chart) */
    for (int ring = 0; ring <= (inside ? 0 : 2) && best_d > 0; ring++) {
        for (int j = bj - ring; j <= bj + ring; j++)
            for (int i = bi - ring; i <= bi + ring; i++) {
                if (ring && i > bi - ring && i < bi + ring && j > bj - ring && j < bj + ring)
                    continue; /* the inner rings were seen */
                int ii = c->wrap ? ((i % c->gx) + c->gx) % c->gx : i;
                if (ii < 0 || ii >= c->gx || j < 0 || j >= c->gy)
                    continue;
                size_t k = (size_t)j * (size_t)c->gx + (size_t)ii;
                for (int q = c->bucket[k]; q < c->bucket[k + 1]; q++) {
                    int t = c->bucket_tri[q];
                    double d = inside ? (bary_of(c, t, u, v, b), outside_by(b) <= 1e-9 ? 0 : 1e300)
                                      : candidate(c, t, u, v, b);
                    if (d < best_d - 1e-15) {
                        best_d = d, best = t;
                        memcpy(bary, b, sizeof b);
                    }
                }
            }
    }
    if (inside)
        return best_d == 0 ? best : -1;
    /* a point far off: the nearest of every triangle (the rings may hold
     * one that is not the nearest, when buckets are small) */
    if (best < 0 || best_d > fmin(c->gw, c->gh))
        for (int t = 0; t < c->nt; t++) {
            double du[3], dv[3];
            if (peel_chart_jacobian(c, t, du, dv) == 0)
                continue;
            double d = candidate(c, t, u, v, b);
            if (d < best_d)
                best_d = d, best = t, memcpy(bary, b, sizeof b);
        }
    return best;
}

double peel_chart_stretch_at(const PeelChart *c, double u, double v, PeelVec2 dir)
{
    double b[3];
    int t = peel_chart_locate(c, u, v, 0, b);
    if (t < 0)
        return 1;
    double m[3] = {0, 0, 0}, sum = 0;
    for (int q = 0; q < 3; q++)
        sum += b[q] = fmax(b[q], 0);
    const int *i = &c->tri[3 * (size_t)t];
    for (int q = 0; q < 3; q++)
        for (int k = 0; k < 3; k++)
            m[k] += (sum > 0 ? b[q] / sum : 1.0 / 3) * c->vmetric[3 * (size_t)i[q] + k];
    /* a mean of metrics of determinant 1 has determinant 1 or more */
    double det = m[0] * m[2] - m[1] * m[1], k = det > 0 ? 1 / sqrt(det) : 1;
    return sqrt(k * (m[0] * dir.x * dir.x + 2 * m[1] * dir.x * dir.y + m[2] * dir.y * dir.y));
}

double peel_chart_scale_at(const PeelChart *c, double u, double v)
{
    double b[3];
    int t = peel_chart_locate(c, u, v, 0, b);
    if (t < 0)
        return 1;
    const int *i = &c->tri[3 * (size_t)t];
    double s = b[0] * c->vscale[i[0]] + b[1] * c->vscale[i[1]] + b[2] * c->vscale[i[2]];
    return fmin(fmax(s, c->scale_min), c->scale_max);
}

void peel_chart_point(const PeelChart *c, const double uvh[3], double xyz[3])
{
    double b[3];
    int t = peel_chart_locate(c, uvh[0], uvh[1], 0, b);
    const int *i = &c->tri[3 * (size_t)(t < 0 ? 0 : t)];
    double n[3] = {0, 0, 0}, s = 0;
    for (int k = 0; k < 3; k++) {
        xyz[k] = 0;
        for (int q = 0; q < 3; q++) {
            xyz[k] += b[q] * c->pos[3 * (size_t)i[q] + k];
            n[k] += b[q] * c->nrm[3 * (size_t)i[q] + k];
        }
    }
    for (int q = 0; q < 3; q++)
        s += b[q] * c->vscale[i[q]];
    s = fmin(fmax(s, c->scale_min), c->scale_max);
    peel_v3_norm(n);
    for (int k = 0; k < 3; k++)
        xyz[k] += n[k] * s * uvh[2];
}

void peel_chart_frame(const PeelChart *c, double u, double v, double eu[3], double ev[3], double eh[3])
{
    double b[3], du[3], dv[3];
    int t = peel_chart_locate(c, u, v, 0, b);
    const int *i = &c->tri[3 * (size_t)(t < 0 ? 0 : t)];
    for (int k = 0; k < 3; k++)
        eh[k] = b[0] * c->nrm[3 * (size_t)i[0] + k] + b[1] * c->nrm[3 * (size_t)i[1] + k] +
                b[2] * c->nrm[3 * (size_t)i[2] + k];
    peel_v3_norm(eh);
    peel_chart_jacobian(c, t < 0 ? 0 : t, du, dv);
    /* e_u: the way u runs, in the tangent plane; e_v square to it, on the
     * side the chart's uvs run (a mirror image has e_u x e_v out of the
     * paint) */
    double along = peel_v3_dot(du, eh);
    for (int k = 0; k < 3; k++)
        eu[k] = du[k] - along * eh[k];
    if (!(peel_v3_norm(eu) > 0)) {
        double any[3] = {fabs(eh[0]) < 0.9 ? 1 : 0, fabs(eh[0]) < 0.9 ? 0 : 1, 0};
        peel_v3_cross(any, eh, eu);
        peel_v3_norm(eu);
    }
    if (c->mirrored)
        peel_v3_cross(eh, eu, ev);
    else
        peel_v3_cross(eu, eh, ev);
}
