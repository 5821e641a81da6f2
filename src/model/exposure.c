/* Each cell's exposure (exposure.h; docs/model.md, "Exposure"), from the
 * surface's cells placed in 3D through its map: where each lies, which
 * way it faces, and which of its eight steps to a neighbour crosses an
 * edge (a free border, a crease, a seam whose sides meet at an angle). */
#include "model/exposure.h"

#include "model/grid_impl.h" /* peel_axis_step */

#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/rng.h"
#include "shape/chart.h"
#include "shape/map.h"

/* the eight steps to a neighbour, bit k of a cell's edge mask */
static const int STEP[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

/* A cell's nearest edge (d[0], its label l[0]) and the nearest other
 * one (d[1], l[1]: an edge whose label is distinct from the nearest's, a
 * corner's second edge), in cells; a label (edge_label) in 127ths, all 0
 * for none: 16 bytes a cell. */
typedef struct Near {
    float d[2];
    int8_t l[2][3];
} Near;

typedef struct {
    const PeelSurfaceDef *def;
    const PeelChart *chart;
    PeelMap map;
    int nx, ny;
    double h, cos_crease;
    float *pos;      /* 3 a cell: its centre in 3D */
    float *nrm;      /* 3 a cell: out of the paint (a chart's: interpolated) */
    float *face;     /* 3 a cell: its triangle's own normal (creases are the geometry's) */
    float *up;       /* 2 a cell: the way up the paint on the chart, times its steepness */
    uint8_t *out;    /* off the chart */
    uint8_t *edge;   /* bit k: the step STEP[k] crosses an edge */
    struct Near *near; /* a cell's edges, when the edge part is asked for (edge_distance) */
} Cells;

static double v3_dot_f(const float *a, const float *b) { return (double)a[0] * b[0] + (double)a[1] * b[1] + (double)a[2] * b[2]; }

/* The face normal of the chart's triangle t, turned out of the paint as
 * eh is. */
static void face_normal(const PeelChart *c, int t, const double eh[3], double n[3])
{
    const int *tv = &c->tri[3 * (size_t)t];
    const double *a = &c->pos[3 * (size_t)tv[0]], *b = &c->pos[3 * (size_t)tv[1]], *d = &c->pos[3 * (size_t)tv[2]];
    double e1[3], e2[3];
    peel_v3_sub(b, a, e1);
    peel_v3_sub(d, a, e2);
    peel_v3_cross(e1, e2, n);
    peel_v3_norm(n);
    if (peel_v3_dot(n, eh) < 0)
        for (int k = 0; k < 3; k++)
            n[k] = -n[k];
}

/* The normal out of the paint at barycentric b of triangle t (the
 * vertices' normals interpolated, as peel_chart_frame's). */
static void chart_normal(const PeelChart *c, int t, const double b[3], double eh[3])
{
    const int *tv = &c->tri[3 * (size_t)t];
    for (int k = 0; k < 3; k++)
        eh[k] = b[0] * c->nrm[3 * (size_t)tv[0] + k] + b[1] * c->nrm[3 * (size_t)tv[1] + k] +
                b[2] * c->nrm[3 * (size_t)tv[2] + k];
    peel_v3_norm(eh);
}

/* The way on the chart (a step along u and v, unit) whose image on
 * triangle t runs up, times how steep the paint is there (the part of
 * up in its tangent plane, 1 upright, 0 level): least squares through
 * the triangle's derivatives du, dv (exact where the chart keeps angles). */
static void chart_up(const PeelChart *c, int t, const double up[3], const double eh[3], float out[2])
{
    const int *tv = &c->tri[3 * (size_t)t];
    const double *p0 = &c->pos[3 * (size_t)tv[0]], *p1 = &c->pos[3 * (size_t)tv[1]], *p2 = &c->pos[3 * (size_t)tv[2]];
    const double *w0 = &c->uv[2 * (size_t)tv[0]], *w1 = &c->uv[2 * (size_t)tv[1]], *w2 = &c->uv[2 * (size_t)tv[2]];
    double a = w1[0] - w0[0], b = w2[0] - w0[0], cc = w1[1] - w0[1], d = w2[1] - w0[1], det = a * d - b * cc;
    out[0] = out[1] = 0;
    if (fabs(det) < 1e-300)
        return;
    double du[3], dv[3], m00 = 0, m01 = 0, m11 = 0, r0 = 0, r1 = 0, hn = 0;
    for (int k = 0; k < 3; k++) {
        double e1 = p1[k] - p0[k], e2 = p2[k] - p0[k];
        du[k] = (d * e1 - cc * e2) / det;
        dv[k] = (a * e2 - b * e1) / det;
        m00 += du[k] * du[k], m01 += du[k] * dv[k], m11 += dv[k] * dv[k];
        r0 += du[k] * up[k], r1 += dv[k] * up[k], hn += eh[k] * up[k];
    }
    double md = m00 * m11 - m01 * m01, su = (m11 * r0 - m01 * r1) / md, sv = (m00 * r1 - m01 * r0) / md;
    double l = hypot(su, sv), steep = sqrt(fmax(0, 1 - hn * hn));
    if (!(md > 0) || !(l > 0))
        return;
    out[0] = (float)(su / l * steep);
    out[1] = (float)(sv / l * steep);
}

/* Every cell's place, normal, face normal and way up the paint (see
 * chart_up); off the chart: marked. */
static void place_cells(Cells *x)
{
    const double *dn = x->def->exposure.down, up[3] = {-dn[0], -dn[1], -dn[2]};
    for (int j = 0; j < x->ny; j++)
        for (int i = 0; i < x->nx; i++) {
            size_t c = (size_t)j * x->nx + i;
            double u = (i + 0.5) * x->h, v = (j + 0.5) * x->h, uvh[3] = {u, v, 0}, p[3], eu[3], ev[3], eh[3], f[3], b[3];
            if (x->chart) {
                int t = peel_chart_locate(x->chart, u, v, 1, b);
                if (t < 0) {
                    x->out[c] = 1;
                    continue;
                }
                const int *tv = &x->chart->tri[3 * (size_t)t];
                for (int k = 0; k < 3; k++)
                    p[k] = b[0] * x->chart->pos[3 * (size_t)tv[0] + k] + b[1] * x->chart->pos[3 * (size_t)tv[1] + k] +
                           b[2] * x->chart->pos[3 * (size_t)tv[2] + k];
                chart_normal(x->chart, t, b, eh);
                face_normal(x->chart, t, eh, f);
                chart_up(x->chart, t, up, eh, &x->up[2 * c]);
            } else {
                /* a plane's or a cylinder's frame is orthonormal */
                peel_map_point(&x->map, uvh, p);
                peel_map_normal(&x->map, uvh, (const double[3]){1, 0, 0}, eu);
                peel_map_normal(&x->map, uvh, (const double[3]){0, 1, 0}, ev);
                peel_map_normal(&x->map, uvh, (const double[3]){0, 0, 1}, eh);
                x->up[2 * c] = (float)(eu[0] * up[0] + eu[1] * up[1] + eu[2] * up[2]);
                x->up[2 * c + 1] = (float)(ev[0] * up[0] + ev[1] * up[1] + ev[2] * up[2]);
            }
            for (int k = 0; k < 3; k++) {
                x->pos[3 * c + k] = (float)p[k];
                x->nrm[3 * c + k] = (float)eh[k];
                x->face[3 * c + k] = (float)(x->chart ? f[k] : eh[k]);
            }
        }
}

/* The cell a step from (i, j) reaches (round a wrapped axis), or -1 off
 * the grid. */
static int neighbour(const Cells *x, int i, int j, int di, int dj)
{
    int ii = peel_axis_step(i + di, x->nx, x->def->wrap[0]), jj = peel_axis_step(j + dj, x->ny, x->def->wrap[1]);
    return ii < 0 || jj < 0 ? -1 : jj * x->nx + ii;
}

/* An edge's label, so that the two edges at a corner are told apart:
 * the way its line runs on the object (the cross product of the faces'
 * normals either side of it, or of the face's and the way out of the
 * paint at a free border), the same from either side up to its sense.
 * Two labels are of one edge within 45 degrees of each other. */
#define EDGE_SAME 0.70710678

static int labels_distinct(const int8_t *a, const int8_t *b)
{
    double ab = 0, aa = 0, bb = 0;
    for (int k = 0; k < 3; k++)
        ab += a[k] * b[k], aa += a[k] * a[k], bb += b[k] * b[k];
    return ab * ab < EDGE_SAME * EDGE_SAME * aa * bb;
}

/* The label of the edge between the face of normal a and b (or the way
 * out of the paint b), into lab. */
static void edge_label(const float *a, const double b[3], int8_t lab[3])
{
    double n[3] = {a[0], a[1], a[2]}, l[3];
    peel_v3_cross(n, b, l);
    peel_v3_norm(l);
    for (int k = 0; k < 3; k++)
        lab[k] = (int8_t)lrint(127 * l[k]);
}

/* The label of a free border from cell (i, j) towards (di, dj): the way
 * on the object there, the map's point (a chart's nearest triangle's,
 * carried on) less the cell's. */
static void border_label(const Cells *x, int i, int j, int di, int dj, int8_t lab[3])
{
    double uvh[3] = {(i + 0.5 + di) * x->h, (j + 0.5 + dj) * x->h, 0}, p[3], d[3];
    peel_map_point(&x->map, uvh, p);
    size_t c = (size_t)j * x->nx + i;
    for (int k = 0; k < 3; k++)
        d[k] = p[k] - x->pos[3 * c + k];
    edge_label(&x->face[3 * c], d, lab);
}

/* Whether the step from cell (i, j) by (di, dj) crosses an edge: to a
 * neighbour on the paint, where the faces meet at more than the crease
 * angle; off the paint, a free border unless it is a seam, and then
 * where the faces across it meet at more than that. lab: the edge's
 * label when it does; *border: 1 for a free border. */
static int step_crosses(const Cells *x, int i, int j, int di, int dj, int8_t lab[3], int *border)
{
    int c = j * x->nx + i, n = neighbour(x, i, j, di, dj);
    *border = 0;
    if (n >= 0 && !x->out[n]) {
        const float *fn = &x->face[3 * (size_t)n];
        if (!(v3_dot_f(&x->face[3 * (size_t)c], fn) < x->cos_crease))
            return 0;
        edge_label(&x->face[3 * (size_t)c], (const double[3]){fn[0], fn[1], fn[2]}, lab);
        return 1;
    }
    PeelVec2 p = peel_v2((i + 0.5) * x->h, (j + 0.5) * x->h), q, qd;
    double b[3], f[3], eh[3];
    int t = -1;
    if (x->chart && x->chart->n_seams && peel_chart_cross_seam(x->chart, p, peel_v2_norm(peel_v2(di, dj)), 1.5 * x->h, &q, &qd))
        t = peel_chart_locate(x->chart, q.x, q.y, 0, b);
    if (t < 0) {
        border_label(x, i, j, di, dj, lab);
        *border = 1;
        return 1;
    }
    chart_normal(x->chart, t, b, eh);
    face_normal(x->chart, t, eh, f);
    float ff[3] = {(float)f[0], (float)f[1], (float)f[2]};
    if (!(v3_dot_f(&x->face[3 * (size_t)c], ff) < x->cos_crease))
        return 0;
    edge_label(&x->face[3 * (size_t)c], f, lab);
    return 1;
}

/* Keeps label lab among cell n's two (the first, and another distinct
 * from it), both at its own edge's distance. */
static void keep_label(Near *n, int any, const int8_t lab[3])
{
    if (!any) {
        memcpy(n->l[0], lab, sizeof n->l[0]);
        n->d[0] = 0.5f;
    } else if (n->d[1] == FLT_MAX && labels_distinct(n->l[0], lab)) {
        memcpy(n->l[1], lab, sizeof n->l[1]);
        n->d[1] = 0.5f;
    }
}

/* Each cell's edge steps, and (x->near) the labels of the edges they
 * cross: a free border's from the steps along an axis (a diagonal step
 * off the paint leaves it across one border or two, at about 45 degrees
 * to either) unless the cell has no other. */
static void mark_edges(Cells *x)
{
    for (int j = 0; j < x->ny; j++)
        for (int i = 0; i < x->nx; i++) {
            size_t c = (size_t)j * x->nx + i;
            Near none, *n = x->near ? &x->near[c] : &none;
            memset(n, 0, sizeof *n);
            n->d[0] = n->d[1] = FLT_MAX;
            if (x->out[c])
                continue;
            int8_t diag[3];
            int any = 0, has_diag = 0;
            for (int k = 0; k < 8; k++) {
                int8_t lab[3];
                int border;
                if (!step_crosses(x, i, j, STEP[k][0], STEP[k][1], lab, &border))
                    continue;
                x->edge[c] |= (uint8_t)(1u << k);
                if (border && k % 2) {
                    if (!has_diag)
                        memcpy(diag, lab, sizeof diag), has_diag = 1;
                    continue;
                }
                keep_label(n, any, lab);
                any = 1;
            }
            if (!any && has_diag)
                keep_label(n, 0, diag);
        }
}

/* Offers cell n an edge at distance d of label l (the nearest kept as a
 * plain transform keeps it; the other, the nearest of a label distinct
 * from the nearest's). */
static void near_offer(Near *n, float d, const int8_t *l)
{
    if (d < n->d[0]) {
        if (labels_distinct(l, n->l[0])) {
            n->d[1] = n->d[0];
            memcpy(n->l[1], n->l[0], sizeof n->l[1]);
        }
        n->d[0] = d;
        memcpy(n->l[0], l, sizeof n->l[0]);
    } else if (d < n->d[1] && labels_distinct(l, n->l[0])) {
        n->d[1] = d;
        memcpy(n->l[1], l, sizeof n->l[1]);
    }
}

/* Each cell's distance to the nearest edge (d) and to the nearest other
 * edge (d2: at a corner, its second edge), in cells from its centre to
 * the edge's line (half a cell beyond an edge cell's centre): a chamfer
 * transform in two passes over the grid (steps 1 and sqrt 2) that carries
 * each edge's label. */
static void edge_distance(const Cells *x, float *d)
{
    size_t n = (size_t)x->nx * x->ny;
    Near *nr = x->near;
    for (int pass = 0; pass < 2; pass++) {
        int s = pass ? -1 : 1;
        for (int jj = 0; jj < x->ny; jj++) {
            int j = pass ? x->ny - 1 - jj : jj;
            for (int ii = 0; ii < x->nx; ii++) {
                int i = pass ? x->nx - 1 - ii : ii;
                Near *nc = &nr[(size_t)j * x->nx + i];
                /* the four neighbours this pass has been through */
                const int back[4][2] = {{-s, 0}, {-s, -s}, {0, -s}, {s, -s}};
                for (int k = 0; k < 4; k++) {
                    int m = neighbour(x, i, j, back[k][0], back[k][1]);
                    float w = back[k][0] && back[k][1] ? 1.41421356f : 1.0f;
                    if (m < 0)
                        continue;
                    for (int q = 0; q < 2; q++)
                        if (nr[m].d[q] < FLT_MAX)
                            near_offer(nc, nr[m].d[q] + w, nr[m].l[q]);
                }
            }
        }
    }
    for (size_t c = 0; c < n; c++)
        d[c] = nr[c].d[0];
}

/* The way the distance to the nearest edge grows at cell (i, j), as an
 * angle on the surface: its differences to the neighbours on the paint
 * (one-sided where one is not). */
static double edge_way(const Cells *x, const float *dist, int i, int j)
{
    double g[2];
    for (int axis = 0; axis < 2; axis++) {
        int a = neighbour(x, i, j, axis ? 0 : -1, axis ? -1 : 0), b = neighbour(x, i, j, axis ? 0 : 1, axis ? 1 : 0);
        size_t c = (size_t)j * x->nx + i;
        double lo = a >= 0 && !x->out[a] ? dist[a] : dist[c], hi = b >= 0 && !x->out[b] ? dist[b] : dist[c];
        g[axis] = hi - lo;
    }
    return atan2(g[1], g[0]);
}

/* The march of ledge_above reaching the chart's edge from cell (ci, cj)
 * along (au, av) (unit, in cells): across a seam whose faces are one (a
 * sharp seam is an edge, found before), it goes on from the matching
 * point of the other side, its way turned as the seam turns it (as a
 * relaxation march does). Returns 1 with the march moved (*fu, *fv, the
 * cells), or 0 when no seam is there. */
static int ledge_cross(const Cells *x, int *ci, int *cj, int *pi, int *pj, double *fu, double *fv, double *au,
                       double *av)
{
    PeelVec2 q, qd, p = peel_v2((*ci + 0.5) * x->h, (*cj + 0.5) * x->h);
    if (!x->chart || !x->chart->n_seams ||
        !peel_chart_cross_seam(x->chart, p, peel_v2(*au, *av), 1.5 * x->h, &q, &qd))
        return 0;
    int ni = (int)floor(q.x / x->h), nj = (int)floor(q.y / x->h);
    int m = neighbour(x, ni, nj, 0, 0);
    if (m < 0 || x->out[m])
        return 0;
    *fu = q.x / x->h, *fv = q.y / x->h;
    *pi = ni, *pj = nj;
    *ci = m % x->nx, *cj = m / x->nx;
    *au = qd.x, *av = qd.y;
    return 1;
}

/* How far up the surface from cell (i, j) the paint goes before a ledge
 * (a step that crosses an edge), in surface lengths; -1 when no ledge
 * is within reach, or the paint there lies flat (within about 15 degrees
 * of level: no way up it). Up is -down, laid onto the paint there
 * (place_cells). */
static double ledge_above(const Cells *x, int i, int j)
{
    const PeelExposureDef *e = &x->def->exposure;
    size_t c0 = (size_t)j * x->nx + i;
    double au = x->up[2 * c0], av = x->up[2 * c0 + 1];
    double len = hypot(au, av);
    if (len < 0.25)
        return -1;
    au /= len, av /= len;
    /* a march in steps of a cell (so each moves the cell by one at most
     * each way), in cells: unwrapped (pi, pj) and on the grid (ci, cj) */
    static const int BIT[3][3] = {{5, 4, 3}, {6, -1, 2}, {7, 0, 1}}; /* [di + 1][dj + 1]: STEP's */
    double fu = i + 0.5, fv = j + 0.5;
    int pi = i, pj = j, ci = i, cj = j, steps = (int)ceil(e->reach / x->h), seams = 0;
    for (int k = 1; k <= steps; k++) {
        fu += au, fv += av;
        int ni = (int)floor(fu), nj = (int)floor(fv);
        if (ni == pi && nj == pj)
            continue;
        int di = ni - pi, dj = nj - pj;
        pi = ni, pj = nj;
        if (x->edge[(size_t)cj * x->nx + ci] & (1u << BIT[di + 1][dj + 1]))
            return (k - 0.5) * x->h;
        int m = neighbour(x, ci, cj, di, dj);
        if (m < 0 || x->out[m]) {
            /* a seam whose faces are one: the way goes on across it (at
             * most two, a cube's corner) */
            if (seams++ < 2 && ledge_cross(x, &ci, &cj, &pi, &pj, &fu, &fv, &au, &av))
                continue;
            return -1;
        }
        ci = m % x->nx, cj = m / x->nx;
    }
    return -1;
}

/* The parts of every cell on the paint (those of the strengths asked for). */
static void fill_parts(const Cells *x, const float *dist, PeelExposureParts *pt)
{
    const PeelExposureDef *e = &x->def->exposure;
    size_t n = (size_t)x->nx * x->ny;
    double hmin = DBL_MAX, hmax = -DBL_MAX;
    for (size_t c = 0; c < n; c++) {
        if (x->out[c])
            continue;
        double ht = -v3_dot_f(&x->pos[3 * c], (const float[3]){(float)e->down[0], (float)e->down[1], (float)e->down[2]});
        hmin = fmin(hmin, ht), hmax = fmax(hmax, ht);
    }
    for (int j = 0; j < x->ny; j++)
        for (int i = 0; i < x->nx; i++) {
            size_t c = (size_t)j * x->nx + i;
            memset(&pt[c], 0, sizeof pt[c]);
            if (x->out[c])
                continue;
            const float *p = &x->pos[3 * c], *nr = &x->nrm[3 * c];
            double ht = -(p[0] * e->down[0] + p[1] * e->down[1] + p[2] * e->down[2]);
            double low = hmax - hmin > 1e-12 ? (hmax - ht) / (hmax - hmin) : 0;
            pt[c].low = (float)(low * low);
            pt[c].sun = (float)fmax(0, nr[0] * e->sun_dir[0] + nr[1] * e->sun_dir[1] + nr[2] * e->sun_dir[2]);
            if (dist) {
                /* a corner's second edge adds its own (within edge_dist
                 * of two edges, the paint is weaker than by one) */
                double e1 = fmax(0, 1 - dist[c] * x->h / e->edge_dist), e2 = fmax(0, 1 - x->near[c].d[1] * x->h / e->edge_dist);
                pt[c].edge = (float)(e1 + e2);
                pt[c].across = pt[c].edge > 0 ? (float)edge_way(x, dist, i, j) : 0;
            }
            if (e->run_off > 0) {
                double up = ledge_above(x, i, j);
                pt[c].run = up < 0 ? 0 : (float)fmax(0, 1 - up / e->reach);
            }
        }
}

/* The exposures of each cell from its parts and the map (a floor of
 * 10^-3: a black map over a response of -1 must not make a field
 * infinite). */
static void combine(const PeelSurfaceDef *def, int nx, int ny, double h, const uint8_t *out,
                    const PeelExposureParts *pt, double *F)
{
    const PeelExposureDef *e = &def->exposure;
    uint64_t seed = peel_hash64((uint64_t)def->seed);
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            size_t c = (size_t)j * nx + i;
            double *f = &F[c * PEEL_EXPOSURE_STRIDE];
            if (out[c]) {
                for (int k = 0; k < PEEL_EXPOSURE_STRIDE; k++)
                    f[k] = 1;
                continue;
            }
            const PeelExposureParts *q = &pt[c];
            double m = peel_field_eval(&e->map, (i + 0.5) * h, (j + 0.5) * h, def->width, def->height, def->wrap,
                                       seed ^ 0xe5);
            double rest = 1 + e->gravity * q->low + e->run_off * q->run + e->sun * q->sun;
            f[0] = fmax(m * (rest + e->edges * q->edge), 1e-3);
            for (int k = 0; k < PEEL_DIRS; k++) {
                double cs = cos(k * M_PI / PEEL_DIRS - q->across);
                f[1 + k] = fmax(m * (rest + e->edges * q->edge * 2 * cs * cs), 1e-3);
            }
        }
}

static void cells_free(Cells *x)
{
    free(x->pos);
    free(x->nrm);
    free(x->face);
    free(x->up);
    free(x->out);
    free(x->edge);
    free(x->near);
}

int peel_exposure_cells(const PeelSurfaceDef *def, int nx, int ny, double h, double **F,
                        PeelExposureParts **parts, PeelError *err)
{
    *F = NULL;
    if (parts)
        *parts = NULL;
    const PeelExposureDef *e = &def->exposure;
    if (!PEEL_EXPOSURE_ON(e))
        return 0;
    size_t n = (size_t)nx * ny;
    Cells x = {.def = def, .chart = def->chart, .nx = nx, .ny = ny, .h = h, .cos_crease = cos(e->crease * M_PI / 180)};
    x.map = def->chart ? peel_map_mesh(def->chart) : def->shape == PEEL_SHAPE_CYLINDER ? peel_map_cylinder(def->radius)
                                                                                        : peel_map_plane();
    x.pos = calloc(3 * n, sizeof *x.pos);
    x.nrm = calloc(3 * n, sizeof *x.nrm);
    x.face = calloc(3 * n, sizeof *x.face);
    x.up = calloc(2 * n, sizeof *x.up);
    x.out = calloc(n, 1);
    x.edge = calloc(n, 1);
    x.near = e->edges > 0 ? malloc(sizeof *x.near * n) : NULL;
    int near = e->edges > 0 || e->run_off > 0;
    float *dist = e->edges > 0 ? malloc(sizeof *dist * n) : NULL;
    PeelExposureParts *pt = malloc(sizeof *pt * n);
    double *f = malloc(sizeof *f * PEEL_EXPOSURE_STRIDE * n);
    if (!x.pos || !x.nrm || !x.face || !x.up || !x.out || !x.edge || (e->edges > 0 && (!dist || !x.near)) || !pt || !f) {
        cells_free(&x);
        free(dist), free(pt), free(f);
        peel_error_set(err, NULL, 0, "out of memory for the exposure of %d x %d cells", nx, ny);
        return -1;
    }
    place_cells(&x);
    if (near)
        mark_edges(&x);
    if (dist)
        edge_distance(&x, dist);
    fill_parts(&x, dist, pt);
    combine(def, nx, ny, h, x.out, pt, f);
    cells_free(&x);
    free(dist);
    if (parts)
        *parts = pt;
    else
        free(pt);
    *F = f;
    return 0;
}
