/* A chart's vertices that are one point on the object (chart_impl.h): a
 * mesh's twins along its uv seams and its closing seam, found by place;
 * the normals computed across them, and each closed part's paint turned
 * to its outside. */
#include "shape/chart.h"

#include <stdlib.h>
#include <string.h>

#include "shape/chart_impl.h"
#include "core/alloc.h"

int peel_place_cmp(const void *a, const void *b)
{
    const PeelPlace *x = a, *y = b;
    for (int k = 0; k < 3; k++)
        if (x->q[k] != y->q[k])
            return x->q[k] < y->q[k] ? -1 : 1;
    return (x->i > y->i) - (x->i < y->i);
}

void peel_place_at(PeelPlace *p, const double x[3], double h, int i)
{
    p->i = i;
    for (int k = 0; k < 3; k++)
        p->q[k] = (long long)fmax(-1e18, fmin(1e18, floor(x[k] / h)));
}

/* The root of i's class (path halving). */
static int uf_find(int *parent, int i)
{
    while (parent[i] != i)
        i = parent[i] = parent[parent[i]];
    return i;
}

/* One class of i's and j's; its root the smaller index. */
static void uf_join(int *parent, int i, int j)
{
    i = uf_find(parent, i), j = uf_find(parent, j);
    if (i != j)
        parent[i > j ? i : j] = i < j ? i : j;
}

int peel_place_first(const PeelPlace *p, int n, const long long q[3])
{
    int lo = 0, hi = n;
    PeelPlace key = {{q[0], q[1], q[2]}, -1};
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2;
        if (peel_place_cmp(&p[mid], &key) < 0)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

/* Joins in rep the vertices within eps of vertex cell[k].i in the cell q. */
static void join_in_cell(const PeelChart *c, const PeelPlace *cell, int n, int k, const long long q[3], double eps, int *rep)
{
    int i = cell[k].i;
    for (int m = peel_place_first(cell, n, q); m < n && !memcmp(cell[m].q, q, sizeof cell[m].q); m++) {
        double d[3];
        peel_v3_sub(&c->pos[3 * (size_t)i], &c->pos[3 * (size_t)cell[m].i], d);
        if (cell[m].i != i && sqrt(peel_v3_dot(d, d)) <= eps)
            uf_join(rep, i, cell[m].i);
    }
}

int peel_chart_weld(const PeelChart *c, double eps, int *rep)
{
    /* cells of side 4 eps: two points within eps of each other are in one
     * cell or in two neighbouring ones */
    PeelPlace *cell = malloc(sizeof *cell * (size_t)c->nv);
    if (!cell)
        return -1;
    double h = 4 * eps > 0 ? 4 * eps : 1;
    for (int i = 0; i < c->nv; i++) {
        rep[i] = i;
        peel_place_at(&cell[i], &c->pos[3 * (size_t)i], h, i);
    }
    qsort(cell, (size_t)c->nv, sizeof *cell, peel_place_cmp);
    for (int k = 0; k < c->nv; k++) {
        /* a neighbouring cell only along an axis where the point is within
         * eps of the cell's side (mostly none: its own cell alone) */
        int lo[3], hi[3];
        for (int a = 0; a < 3; a++) {
            double x = c->pos[3 * (size_t)cell[k].i + a] / h - (double)cell[k].q[a];
            lo[a] = x * h <= eps ? -1 : 0;
            hi[a] = (1 - x) * h <= eps ? 1 : 0;
        }
        for (int dx = lo[0]; dx <= hi[0]; dx++)
            for (int dy = lo[1]; dy <= hi[1]; dy++)
                for (int dz = lo[2]; dz <= hi[2]; dz++) {
                    long long q[3] = {cell[k].q[0] + dx, cell[k].q[1] + dy, cell[k].q[2] + dz};
                    join_in_cell(c, cell, c->nv, k, q, eps, rep);
                }
    }
    for (int i = 0; i < c->nv; i++)
        rep[i] = uf_find(rep, i);
    free(cell);
    return 0;
}

void peel_chart_weld_normals(PeelChart *c, const int *rep)
{
    for (int i = 0; i < c->nv; i++)
        if (rep[i] != i)
            for (int k = 0; k < 3; k++)
                c->nrm[3 * (size_t)rep[i] + k] += c->nrm[3 * (size_t)i + k];
    for (int i = 0; i < c->nv; i++)
        if (rep[i] != i)
            memcpy(&c->nrm[3 * (size_t)i], &c->nrm[3 * (size_t)rep[i]], sizeof *c->nrm * 3);
}

/* An edge between two places of the object (welded vertices lo < hi, as
 * the one number lo nv + hi), and whether its triangle runs it from lo to
 * hi. */
typedef struct {
    long long key;
    int up;
} Edge;

static int edge_cmp(const void *a, const void *b)
{
    long long x = ((const Edge *)a)->key, y = ((const Edge *)b)->key;
    return (x > y) - (x < y);
}

/* Triangle t's corners as places (welded); 0 when two are one place. */
static int tri_places(const PeelChart *c, const int *rep, int t, int p[3])
{
    for (int q = 0; q < 3; q++)
        p[q] = rep[c->tri[3 * (size_t)t + q]];
    return p[0] != p[1] && p[1] != p[2] && p[2] != p[0];
}

/* part[v] (v a place): the root of its connected part; open[root] 1 when
 * some edge of the part is not two triangles' running it both ways (an
 * open or an inconsistently wound part). Returns 0, or -1 when out of
 * memory. */
static int parts_closed(const PeelChart *c, const int *rep, int *part, char *open)
{
    Edge *e = malloc(sizeof *e * 3 * (size_t)c->nt);
    if (!e)
        return -1;
    int ne = 0;
    for (int i = 0; i < c->nv; i++)
        part[i] = i, open[i] = 0;
    for (int t = 0; t < c->nt; t++) {
        int p[3];
        if (!tri_places(c, rep, t, p))
            continue;
        for (int q = 0; q < 3; q++) {
            int a = p[q], b = p[(q + 1) % 3];
            e[ne++] = (Edge){(long long)(a < b ? a : b) * c->nv + (a < b ? b : a), a < b};
            uf_join(part, a, b);
        }
    }
    qsort(e, (size_t)ne, sizeof *e, edge_cmp);
    for (int k = 0; k < ne;) {
        int m = k;
        while (m < ne && e[m].key == e[k].key)
            m++;
        if (m - k != 2 || e[k].up == e[k + 1].up)
            open[uf_find(part, (int)(e[k].key / c->nv))] = 1;
        k = m;
    }
    for (int i = 0; i < c->nv; i++)
        part[i] = uf_find(part, i);
    free(e);
    return 0;
}

int peel_chart_outside(PeelChart *c, const int *rep)
{
    int *part = malloc(sizeof *part * (size_t)c->nv);
    char *open = malloc((size_t)c->nv);
    double *vol = calloc((size_t)c->nv * 2, sizeof *vol); /* per part: the winding's volume, the normals' agreement */
    if (!part || !open || !vol || parts_closed(c, rep, part, open)) {
        free(part), free(open), free(vol);
        return -1;
    }
    const double *o = &c->pos[0]; /* any origin: a closed part's volume does not depend on it */
    for (int t = 0; t < c->nt; t++) {
        int p[3];
        if (!tri_places(c, rep, t, p))
            continue;
        const int *v = &c->tri[3 * (size_t)t];
        double a[3], b[3], d[3], ab[3], n[3] = {0, 0, 0};
        peel_v3_sub(&c->pos[3 * (size_t)v[0]], o, a);
        peel_v3_sub(&c->pos[3 * (size_t)v[1]], o, b);
        peel_v3_sub(&c->pos[3 * (size_t)v[2]], o, d);
        peel_v3_cross(b, d, ab);
        vol[2 * (size_t)part[p[0]]] += peel_v3_dot(a, ab) / 6;
        /* the winding's normal against the paint's (vn, or as computed) */
        double e1[3], e2[3], fn[3];
        peel_v3_sub(b, a, e1);
        peel_v3_sub(d, a, e2);
        peel_v3_cross(e1, e2, fn);
        for (int q = 0; q < 3; q++)
            for (int k = 0; k < 3; k++)
                n[k] += c->nrm[3 * (size_t)v[q] + k];
        vol[2 * (size_t)part[p[0]] + 1] += peel_v3_dot(fn, n);
    }
    int turned = 0;
    for (int i = 0; i < c->nv; i++) {
        int r = part[rep[i]];
        const double *pv = &vol[2 * (size_t)r];
        /* inwards: the winding's volume and its agreement with the paint's
         * normals of opposite signs */
        if (open[r] || !(pv[0] * pv[1] < 0))
            continue;
        for (int k = 0; k < 3; k++)
            c->nrm[3 * (size_t)i + k] = -c->nrm[3 * (size_t)i + k];
        turned = 1;
    }
    c->turned = turned;
    free(part), free(open), free(vol);
    return 0;
}
