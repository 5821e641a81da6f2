/* A chart's layout (chart.h): the uvs scaled as one to the object's area
 * and put at the origin, each triangle's scale and metric, whether the
 * chart closes round in u; then its buckets (chart_query.c) and seams
 * (chart_seam.c). */
#include "shape/chart.h"

#include <stdlib.h>
#include <string.h>

#include "shape/chart_impl.h"
#include "core/alloc.h"

int peel_keyed_cmp(const void *a, const void *b)
{
    double x = ((const PeelKeyed *)a)->key, y = ((const PeelKeyed *)b)->key;
    return (x > y) - (x < y);
}

double peel_chart_jacobian(const PeelChart *c, int t, double du[3], double dv[3])
{
    const int *v = &c->tri[3 * (size_t)t];
    const double *a = &c->uv[2 * (size_t)v[0]], *b = &c->uv[2 * (size_t)v[1]], *d = &c->uv[2 * (size_t)v[2]];
    double u1 = b[0] - a[0], v1 = b[1] - a[1], u2 = d[0] - a[0], v2 = d[1] - a[1];
    double det = u1 * v2 - u2 * v1;
    double e1[3], e2[3];
    peel_v3_sub(&c->pos[3 * (size_t)v[1]], &c->pos[3 * (size_t)v[0]], e1);
    peel_v3_sub(&c->pos[3 * (size_t)v[2]], &c->pos[3 * (size_t)v[0]], e2);
    if (fabs(det) < 1e-300) {
        du[0] = du[1] = du[2] = dv[0] = dv[1] = dv[2] = 0;
        return 0;
    }
    for (int k = 0; k < 3; k++) {
        du[k] = (v2 * e1[k] - v1 * e2[k]) / det;
        dv[k] = (u1 * e2[k] - u2 * e1[k]) / det;
    }
    return 0.5 * det;
}

static int chart_oom(PeelChart *c, PeelError *err)
{
    peel_chart_free(c);
    peel_error_set(err, NULL, 0, "out of memory for the mesh");
    return -1;
}

/* Triangle t's normal on the object (twice its area long). */
static void face_normal(const PeelChart *c, int t, double fn[3])
{
    const int *v = &c->tri[3 * t];
    double e1[3], e2[3];
    peel_v3_sub(&c->pos[3 * v[1]], &c->pos[3 * v[0]], e1);
    peel_v3_sub(&c->pos[3 * v[2]], &c->pos[3 * v[0]], e2);
    peel_v3_cross(e1, e2, fn);
}

/* The uvs (the file's, uv) scaled by the one factor that gives the chart
 * the object's area, their box's corner at the origin; without given
 * normals, the faces' (counter-clockwise outwards, area-weighted) summed
 * at each vertex, not yet unit (chart_normals).
 * Returns 0, or -1 with a message (the chart freed) when it has no area. */
static int chart_layout(PeelChart *c, const double *uv, const double *nrm, PeelError *err)
{
    int nv = c->nv;
    double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
    for (int i = 0; i < nv; i++) {
        umin = fmin(umin, uv[2 * i]), umax = fmax(umax, uv[2 * i]);
        vmin = fmin(vmin, uv[2 * i + 1]), vmax = fmax(vmax, uv[2 * i + 1]);
    }
    double a3 = 0, auv = 0;
    for (int t = 0; t < c->nt; t++) {
        const int *v = &c->tri[3 * t];
        double fn[3];
        face_normal(c, t, fn);
        a3 += 0.5 * sqrt(peel_v3_dot(fn, fn));
        auv += 0.5 * fabs((uv[2 * v[1]] - uv[2 * v[0]]) * (uv[2 * v[2] + 1] - uv[2 * v[0] + 1]) -
                          (uv[2 * v[2]] - uv[2 * v[0]]) * (uv[2 * v[1] + 1] - uv[2 * v[0] + 1]));
        if (!nrm)
            for (int q = 0; q < 3; q++)
                for (int k = 0; k < 3; k++)
                    c->nrm[3 * (size_t)v[q] + k] += fn[k];
    }
    if (!(a3 > 0) || !(auv > 0) || !(umax > umin) || !(vmax > vmin)) {
        peel_chart_free(c);
        peel_error_set(err, NULL, 0, "the mesh has no area %s", a3 > 0 ? "in its uvs (every uv the same, or on a line)" : "");
        return -1;
    }
    /* every size made from the file's numbers finite and not 0: a finite
     * 1e200 squares to infinity, and its area over a finite one is 0 */
    double factor = sqrt(a3 / auv), w = factor * (umax - umin), h = factor * (vmax - vmin);
    if (!isfinite(a3) || !isfinite(auv) || !(factor > 0 && isfinite(factor)) || !(w > 0 && isfinite(w)) ||
        !(h > 0 && isfinite(h))) {
        peel_chart_free(c);
        peel_error_set(err, NULL, 0, "the mesh's size does not fit a number: area %g on the object, %g in its uvs, "
                       "laid out %g x %g (coordinates or uvs too large or too small)", a3, auv, w, h);
        return -1;
    }
    c->area = a3;
    c->uv_factor = factor;
    c->umin = umin, c->vmin = vmin;
    c->width = c->uv_factor * (umax - umin);
    c->height = c->uv_factor * (vmax - vmin);
    for (int i = 0; i < nv; i++) {
        c->uv[2 * i] = c->uv_factor * (uv[2 * i] - umin);
        c->uv[2 * i + 1] = c->uv_factor * (uv[2 * i + 1] - vmin);
    }
    return 0;
}

/* The normals given (nrm), or the faces' summed at each place on the
 * object (rep: twins across a seam get one), unit; then each closed
 * part's turned to its outside (chart_weld.c). Returns 0, or -1 when out
 * of memory. */
static int chart_normals(PeelChart *c, const double *nrm, int *rep)
{
    if (peel_chart_weld(c, 1e-6 * sqrt(c->area), rep))
        return -1;
    if (!nrm)
        peel_chart_weld_normals(c, rep);
    for (int i = 0; i < c->nv; i++) {
        if (nrm)
            memcpy(&c->nrm[3 * (size_t)i], &nrm[3 * i], sizeof *nrm * 3);
        if (!(peel_v3_norm(&c->nrm[3 * (size_t)i]) > 0))
            c->nrm[3 * (size_t)i + 2] = -1; /* an isolated or degenerate vertex: the plane's */
    }
    return peel_chart_outside(c, rep);
}

/* Triangle t's metric (chart.h: tmetric) from its derivatives du, dv; its
 * area is added to *aniso when it stretches one way over PEEL_STRETCHED
 * times the other. */
static void tri_metric(PeelChart *c, int t, const double du[3], const double dv[3], double area, double *aniso)
{
    /* the singular values of [du dv]: their ratio */
    double E = peel_v3_dot(du, du), F = peel_v3_dot(du, dv), G = peel_v3_dot(dv, dv);
    double disc = sqrt(fmax(0, (E - G) * (E - G) + 4 * F * F));
    double s1 = 0.5 * (E + G + disc), s2 = 0.5 * (E + G - disc);
    if (s2 <= 0 || s1 > PEEL_STRETCHED * PEEL_STRETCHED * s2)
        *aniso += area;
    double det = E * G - F * F, *m = &c->tmetric[3 * (size_t)t];
    if (det > 0 && s2 > 0) {
        double k = 1 / sqrt(det);
        m[0] = E * k, m[1] = F * k, m[2] = G * k;
        c->stretch_max = fmax(c->stretch_max, sqrt(s1 / s2));
    } else
        m[0] = 1, m[1] = 0, m[2] = 1;
}

/* A vertex, by its place on the object (its weld rep) and on the chart. */
typedef struct {
    int rep, i;
    double u, v;
} Place;

static int place_cmp(const void *a, const void *b)
{
    const Place *x = a, *y = b;
    if (x->rep != y->rep)
        return (x->rep > y->rep) - (x->rep < y->rep);
    if (x->u != y->u)
        return (x->u > y->u) - (x->u < y->u);
    return (x->v > y->v) - (x->v < y->v);
}

/* The vertices at one place on the object and on the chart (the twins
 * where two parts of a layout meet edge to edge, a sphere's cube faces)
 * get one metric, their triangles' summed with the weights vw: the
 * metric is then continuous over the chart wherever the chart is
 * (chart.h, vmetric). Twins across a seam (another place on the chart)
 * keep their own: their metrics are in frames turned against each other.
 * Returns 0, or -1 when out of memory. */
static int weld_metric(PeelChart *c, double *vw, const int *rep)
{
    Place *pl = malloc(sizeof *pl * (size_t)c->nv);
    if (!pl)
        return -1;
    double eps = 1e-9 * fmax(c->width, c->height);
    for (int i = 0; i < c->nv; i++)
        pl[i] = (Place){rep[i], i, c->uv[2 * (size_t)i], c->uv[2 * (size_t)i + 1]};
    qsort(pl, (size_t)c->nv, sizeof *pl, place_cmp);
    for (int a = 0, b; a < c->nv; a = b) {
        double m[3] = {0, 0, 0}, w = 0;
        for (b = a; b < c->nv && pl[b].rep == pl[a].rep && fabs(pl[b].u - pl[a].u) <= eps &&
                    fabs(pl[b].v - pl[a].v) <= eps;
             b++) {
            for (int k = 0; k < 3; k++)
                m[k] += c->vmetric[3 * (size_t)pl[b].i + k];
            w += vw[pl[b].i];
        }
        for (int q = a; q < b; q++) {
            double *o = &c->vmetric[3 * (size_t)pl[q].i];
            if (w > 0)
                o[0] = m[0] / w, o[1] = m[1] / w, o[2] = m[2] / w;
            else
                o[0] = 1, o[1] = 0, o[2] = 1;
        }
    }
    free(pl);
    return 0;
}

/* Per triangle: the scale, which way round its uvs run, its metric; per
 * vertex the mean scale of its triangles and their metric (vw: room for
 * a weight each; rep: the vertices' places on the object). Returns 0, or
 * -1 when out of memory. */
static int chart_triangles(PeelChart *c, double *vw, const int *rep)
{
    double mirrored = 0, straight = 0, aniso = 0;
    c->stretch_max = 1;
    c->scale_min = 1e300, c->scale_max = 0;
    for (int t = 0; t < c->nt; t++) {
        double du[3], dv[3], fn[3];
        double a = peel_chart_jacobian(c, t, du, dv);
        const int *v = &c->tri[3 * t];
        face_normal(c, t, fn);
        double area = 0.5 * sqrt(peel_v3_dot(fn, fn));
        c->tscale[t] = fabs(a) > 0 ? sqrt(area / fabs(a)) : 1;
        if (fabs(a) > 0) {
            c->scale_min = fmin(c->scale_min, c->tscale[t]);
            c->scale_max = fmax(c->scale_max, c->tscale[t]);
        }
        for (int q = 0; q < 3; q++) {
            c->vscale[v[q]] += c->tscale[t] * area;
            vw[v[q]] += area;
        }
        /* the plane's frame has e_u x e_v into the paint; the other way
         * round is a mirror image */
        double n[3] = {0, 0, 0}, uxv[3];
        for (int q = 0; q < 3; q++)
            for (int k = 0; k < 3; k++)
                n[k] += c->nrm[3 * (size_t)v[q] + k];
        peel_v3_cross(du, dv, uxv);
        if (peel_v3_dot(uxv, n) > 0)
            mirrored += area;
        else
            straight += area;
        tri_metric(c, t, du, dv, area, &aniso);
        for (int q = 0; q < 3; q++)
            for (int k = 0; k < 3; k++)
                c->vmetric[3 * (size_t)v[q] + k] += c->tmetric[3 * (size_t)t + k] * area;
    }
    c->mirrored = mirrored > straight;
    c->anisotropic = aniso / c->area;
    if (!(c->scale_max > 0))
        c->scale_min = c->scale_max = 1;
    for (int i = 0; i < c->nv; i++)
        c->vscale[i] = vw[i] > 0 ? c->vscale[i] / vw[i] : 1;
    return weld_metric(c, vw, rep);
}

/* Whether the chart closes round in u: every vertex at the left edge of
 * the box has a twin at the right edge (at the same place on the object,
 * the same v) or nothing of the chart across the edge from it, and the
 * other way round; and some have twins (a lathe's seam; a crate's four
 * sides in a row, its top and bottom beside one of them). eps_pos: the
 * distance on the object within which two points are one. Returns 0, or
 * -1 when out of memory. */
static int chart_closes(PeelChart *c, double eps_pos)
{
    /* the edges' vertices sorted by v, so that a twin is looked for among
     * a few */
    PeelKeyed *edge = malloc(sizeof *edge * (size_t)c->nv);
    if (!edge)
        return -1;
    double eps = 1e-6 * fmax(c->width, c->height), b[3];
    int ne = 0, twins = 0, lone = 0;
    for (int i = 0; i < c->nv; i++)
        if (c->uv[2 * i] <= eps || c->uv[2 * i] >= c->width - eps)
            edge[ne++] = (PeelKeyed){c->uv[2 * i + 1], i};
    qsort(edge, (size_t)ne, sizeof *edge, peel_keyed_cmp);
    for (int k = 0; k < ne && !lone; k++) {
        int i = edge[k].i, left = c->uv[2 * i] <= eps, twin = 0;
        double other = left ? c->width : 0, vi = edge[k].key;
        /* the run of edge vertices within eps of v, either side of k */
        for (int dir = -1; dir <= 1 && !twin; dir += 2)
            for (int q = k + dir; q >= 0 && q < ne && fabs(edge[q].key - vi) <= eps && !twin; q += dir) {
                int j = edge[q].i;
                double d[3];
                peel_v3_sub(&c->pos[3 * (size_t)i], &c->pos[3 * (size_t)j], d);
                twin = fabs(c->uv[2 * j] - other) <= eps && sqrt(peel_v3_dot(d, d)) <= eps_pos;
            }
        if (twin)
            twins++;
        else if (peel_chart_locate(c, left ? c->width - 2 * eps : 2 * eps, vi, 1, b) >= 0)
            lone++;
    }
    free(edge);
    c->wrap = twins >= 4 && !lone;
    return 0;
}

int peel_chart_build(int nv, const double *pos, const double *uv, const double *nrm, int nt, const int *tri,
                     PeelChart *out, PeelError *err)
{
    PeelChart *c = out;
    memset(c, 0, sizeof *c);
    if (nv < 3 || nt < 1) {
        peel_error_set(err, NULL, 0, "the mesh has no triangles");
        return -1;
    }
    c->nv = nv, c->nt = nt;
    c->pos = malloc(sizeof *c->pos * 3 * (size_t)nv);
    c->nrm = calloc((size_t)nv * 3, sizeof *c->nrm);
    c->uv = malloc(sizeof *c->uv * 2 * (size_t)nv);
    c->vscale = calloc((size_t)nv, sizeof *c->vscale);
    c->tri = malloc(sizeof *c->tri * 3 * (size_t)nt);
    c->tscale = malloc(sizeof *c->tscale * (size_t)nt);
    c->tmetric = malloc(sizeof *c->tmetric * 3 * (size_t)nt);
    c->vmetric = calloc((size_t)nv * 3, sizeof *c->vmetric);
    double *vw = calloc((size_t)nv, sizeof *vw);
    int *rep = malloc(sizeof *rep * (size_t)nv);
    if (!c->pos || !c->nrm || !c->uv || !c->vscale || !c->tri || !c->tscale || !c->tmetric || !c->vmetric || !vw || !rep) {
        free(vw), free(rep);
        return chart_oom(c, err);
    }
    memcpy(c->pos, pos, sizeof *c->pos * 3 * (size_t)nv);
    if ((c->nt = peel_chart_unique_triangles(nt, tri, c->tri)) < 0) {
        free(vw), free(rep);
        return chart_oom(c, err);
    }
    if (c->nt == 0) {
        free(vw), free(rep);
        peel_chart_free(c);
        peel_error_set(err, NULL, 0, "the mesh has no triangles (each of its faces names one vertex twice)");
        return -1;
    }
    if (chart_layout(c, uv, nrm, err)) {
        free(vw), free(rep);
        return -1;
    }
    int rc = chart_normals(c, nrm, rep) || chart_triangles(c, vw, rep);
    free(rep);
    free(vw);
    if (rc)
        return chart_oom(c, err);
    double eps_pos = 1e-6 * sqrt(c->area);
    if (peel_chart_index(c, err)) {
        peel_chart_free(c);
        return -1;
    }
    if (chart_closes(c, eps_pos) || peel_chart_find_seams(c, eps_pos))
        return chart_oom(c, err);
    return 0;
}

double peel_chart_bytes(const PeelChart *c)
{
    double per_vertex = (3 + 3 + 2 + 1 + 3) * sizeof(double), per_tri = 3 * sizeof(int) + 4 * sizeof(double);
    double buckets = ((double)c->gx * c->gy + 1) * sizeof(int) + (c->bucket ? (double)c->bucket[(size_t)c->gx * c->gy] : 0) * sizeof(int);
    double seams = (double)c->n_seams * 5 * sizeof(int) + ((double)c->sgx * c->sgy + 1) * sizeof(int) +
                   (c->seam_bucket ? (double)c->seam_bucket[(size_t)c->sgx * c->sgy] : 0) * sizeof(int);
    return sizeof *c + per_vertex * c->nv + per_tri * c->nt + buckets + seams;
}

void peel_chart_free(PeelChart *c)
{
    free(c->pos);
    free(c->nrm);
    free(c->uv);
    free(c->vscale);
    free(c->tri);
    free(c->tscale);
    free(c->tmetric);
    free(c->vmetric);
    free(c->bucket);
    free(c->bucket_tri);
    free(c->seam);
    free(c->seam_to);
    free(c->seam_bucket);
    free(c->seam_bucket_s);
    memset(c, 0, sizeof *c);
}
