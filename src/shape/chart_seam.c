/* A chart's seams (chart.h): its boundary edges that are, on the object,
 * another boundary edge, found once the chart is laid out; and the way a
 * crack that meets one goes on across it. */
#include "shape/chart.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "shape/chart_impl.h"
#include "core/alloc.h"

/* A triangle edge, its vertices in order (lo, hi) for sorting. */
typedef struct {
    int lo, hi, t, k;  /* triangle t's edge k: vertices k, k + 1 */
} TriEdge;

static int by_vertices(const void *a, const void *b)
{
    const TriEdge *x = a, *y = b;
    if (x->lo != y->lo)
        return x->lo < y->lo ? -1 : 1;
    return (x->hi > y->hi) - (x->hi < y->hi);
}

static int same_point(const PeelChart *c, int i, int j, double eps)
{
    double d[3];
    peel_v3_sub(&c->pos[3 * (size_t)i], &c->pos[3 * (size_t)j], d);
    return sqrt(peel_v3_dot(d, d)) <= eps;
}

/* Whether the chart itself joins vertices i and j (the same place on it,
 * or across its closing seam). */
static int chart_joins(const PeelChart *c, int i, int j)
{
    double du = c->uv[2 * (size_t)i] - c->uv[2 * (size_t)j], dv = c->uv[2 * (size_t)i + 1] - c->uv[2 * (size_t)j + 1];
    double tiny = 1e-6 * fmax(c->width, c->height);
    return fabs(dv) <= tiny && (fabs(du) <= tiny || (c->wrap && fabs(fabs(du) - c->width) <= tiny));
}

/* The edges of one triangle only (the chart's boundary) into c->seam (as
 * their triangle runs, then its third vertex), none partnered yet in
 * c->seam_to, and *key: each keyed by its middle's x on the object.
 * Returns how many, or -1 when out of memory. */
static int boundary_edges(PeelChart *c, PeelKeyed **key)
{
    int ne = 3 * c->nt, nb = 0;
    TriEdge *e = malloc(sizeof *e * (size_t)ne);
    int *bound = NULL;
    *key = NULL;
    if (!e)
        return -1;
    for (int t = 0; t < c->nt; t++)
        for (int k = 0; k < 3; k++) {
            int a = c->tri[3 * t + k], b = c->tri[3 * t + (k + 1) % 3];
            e[3 * t + k] = (TriEdge){a < b ? a : b, a < b ? b : a, t, k};
        }
    qsort(e, (size_t)ne, sizeof *e, by_vertices);
    if (!(bound = malloc(sizeof *bound * (size_t)(ne ? ne : 1))))
        goto fail;
    for (int i = 0; i < ne; i++) {
        int shared = (i > 0 && !by_vertices(&e[i - 1], &e[i])) || (i + 1 < ne && !by_vertices(&e[i], &e[i + 1]));
        if (!shared)
            bound[nb++] = i;
    }
    if (!(c->seam = malloc(sizeof *c->seam * 3 * (size_t)(nb ? nb : 1))) ||
        !(c->seam_to = malloc(sizeof *c->seam_to * 2 * (size_t)(nb ? nb : 1))) ||
        !(*key = malloc(sizeof **key * (size_t)(nb ? nb : 1))))
        goto fail;
    for (int i = 0; i < nb; i++) {
        const TriEdge *x = &e[bound[i]];
        const int *v = &c->tri[3 * (size_t)x->t];
        c->seam[3 * i] = v[x->k], c->seam[3 * i + 1] = v[(x->k + 1) % 3], c->seam[3 * i + 2] = v[(x->k + 2) % 3];
        c->seam_to[2 * i] = -1, c->seam_to[2 * i + 1] = 0;
        (*key)[i] = (PeelKeyed){0.5 * (c->pos[3 * (size_t)c->seam[3 * i]] + c->pos[3 * (size_t)c->seam[3 * i + 1]]), i};
    }
    free(e);
    free(bound);
    return nb;
fail:
    free(e);
    free(bound);
    return -1;
}

static int by_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

/* Whether boundary edge o partners s (either way round: *same when it
 * runs the same way on the object), not the same edge again across the
 * closing seam (u wraps there) or at the same place on the chart (two
 * faces' vertices of their own along an edge the chart joins). */
static int partners(const PeelChart *c, int s, int o, double eps, int *same)
{
    int a = c->seam[3 * s], b = c->seam[3 * s + 1], p = c->seam[3 * o], q = c->seam[3 * o + 1];
    int back = same_point(c, a, q, eps) && same_point(c, b, p, eps);
    *same = !back && same_point(c, a, p, eps) && same_point(c, b, q, eps);
    if (!back && !*same)
        return 0;
    return !(chart_joins(c, a, back ? q : p) && chart_joins(c, b, back ? p : q));
}

/* The candidates of the edge of rank i, at place me: the edges after it
 * by the middle's x and within eps of it there, in the 27 cells about its
 * middle's, into *cand (grown), in rank order. Returns how many, or -1
 * when out of memory. */
static int candidates(const PeelPlace *near, int nb, const PeelPlace *me, const PeelKeyed *key, double eps,
                      int **cand, int *cap)
{
    int n = 0;
    for (int d = 0; d < 27; d++) {
        long long q[3] = {me->q[0] + d % 3 - 1, me->q[1] + d / 3 % 3 - 1, me->q[2] + d / 9 - 1};
        for (int j = peel_place_first(near, nb, q); j < nb && !memcmp(near[j].q, q, sizeof q); j++) {
            int o = near[j].i;
            if (o <= me->i || key[o].key - key[me->i].key > eps)
                continue;
            if (peel_array_reserve(cand, cap, n + 1, sizeof **cand))
                return -1;
            (*cand)[n++] = o;
        }
    }
    if (n > 1) /* none yet: *cand may be NULL */
        qsort(*cand, (size_t)n, sizeof **cand, by_int);
    return n;
}

/* Partners the nb boundary edges whose two ends are, on the object, the
 * ends of another's (either way round), but not the twins across a
 * chart's closing seam or at one place on the chart. In the order of the
 * middles' x (key, sorted here), each edge not yet partnered takes the
 * first after it that partners it; those are found among the few whose
 * middles lie within eps of its own (two partners' middles do), through
 * cells of eps on the object, so that many edges of one middle x (a mesh
 * square to the x axis) are not compared each with each. Returns 0, or
 * -1 when out of memory. */
static int pair_edges(PeelChart *c, PeelKeyed *key, int nb, double eps)
{
    qsort(key, (size_t)nb, sizeof *key, peel_keyed_cmp);
    /* each middle's place (indexed by its rank), in cells of side eps:
     * two within eps of each other lie in one cell or neighbouring ones */
    PeelPlace *near = malloc(sizeof *near * (size_t)(nb ? nb : 1)), *me = malloc(sizeof *me * (size_t)(nb ? nb : 1));
    int *cand = NULL, cap = 0, rc = 0;
    if (!near || !me) {
        free(near);
        free(me);
        return -1;
    }
    for (int i = 0; i < nb; i++) {
        int s = key[i].i;
        const double *a = &c->pos[3 * (size_t)c->seam[3 * s]], *b = &c->pos[3 * (size_t)c->seam[3 * s + 1]];
        double mid[3] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
        peel_place_at(&me[i], mid, eps > 0 ? eps : 1, i);
    }
    memcpy(near, me, sizeof *near * (size_t)nb);
    qsort(near, (size_t)nb, sizeof *near, peel_place_cmp);
    for (int i = 0; i < nb && !rc; i++) {
        int s = key[i].i;
        if (c->seam_to[2 * s] >= 0)
            continue;
        int n = candidates(near, nb, &me[i], key, eps, &cand, &cap);
        if (n < 0)
            rc = -1;
        for (int j = 0; j < n && c->seam_to[2 * s] < 0; j++) {
            int o = key[cand[j]].i, same;
            if (!partners(c, s, o, eps, &same))
                continue;
            c->seam_to[2 * s] = o, c->seam_to[2 * s + 1] = same;
            c->seam_to[2 * o] = s, c->seam_to[2 * o + 1] = same;
        }
    }
    free(cand);
    free(me);
    free(near);
    return rc;
}

/* Only the edges with a partner are seams: the others go, the partners'
 * indices follow (renum: room for nb). */
static void keep_partnered(PeelChart *c, int nb, int *renum)
{
    int n = 0;
    for (int i = 0; i < nb; i++)
        renum[i] = c->seam_to[2 * i] >= 0 ? n++ : -1;
    for (int i = 0; i < nb; i++) {
        int r = renum[i];
        if (r < 0)
            continue;
        memmove(&c->seam[3 * r], &c->seam[3 * i], sizeof *c->seam * 3);
        c->seam_to[2 * r] = renum[c->seam_to[2 * i]];
        c->seam_to[2 * r + 1] = c->seam_to[2 * i + 1];
    }
    c->n_seams = n;
}

/* Seam s's bucket columns and rows, [i0, i1] x [j0, j1] (columns taken
 * round a closing chart by the caller: i1 - i0 + 1 may pass sgx). */
static void seam_box(const PeelChart *c, int s, int ij[4])
{
    const double *a = &c->uv[2 * (size_t)c->seam[3 * s]], *b = &c->uv[2 * (size_t)c->seam[3 * s + 1]];
    ij[0] = (int)fmax(-1, fmin(2 * c->sgx, floor(fmin(a[0], b[0]) / c->sgw)));
    ij[1] = (int)fmax(-1, fmin(2 * c->sgx, floor(fmax(a[0], b[0]) / c->sgw)));
    ij[2] = (int)fmax(0, fmin(c->sgy - 1, floor(fmin(a[1], b[1]) / c->sgh)));
    ij[3] = (int)fmax(0, fmin(c->sgy - 1, floor(fmax(a[1], b[1]) / c->sgh)));
}

/* The bucket column of column i: round a closing chart, else clamped. */
static int seam_col(const PeelChart *c, int i)
{
    if (c->wrap)
        return ((i % c->sgx) + c->sgx) % c->sgx;
    return i < 0 ? 0 : i >= c->sgx ? c->sgx - 1 : i;
}

/* Seam s's buckets' columns [*i0, *i1] (round a closing chart: taken
 * modulo sgx by seam_col) and rows ij[2] ... ij[3]; returns how many. */
static size_t seam_span(const PeelChart *c, int s, int *i0, int *i1, int ij[4])
{
    seam_box(c, s, ij);
    int all = c->wrap && ij[1] - ij[0] + 1 >= c->sgx;
    *i0 = all ? 0 : ij[0], *i1 = all ? c->sgx - 1 : ij[1];
    if (!c->wrap)
        *i0 = seam_col(c, *i0), *i1 = seam_col(c, *i1);
    return (size_t)(*i1 - *i0 + 1) * (size_t)(ij[3] - ij[2] + 1);
}

/* Visits seam s's buckets: fill 0 counts them (at the next one's start),
 * 1 fills them. */
static void seam_visit(PeelChart *c, int s, int fill)
{
    int ij[4], i0, i1;
    seam_span(c, s, &i0, &i1, ij);
    for (int j = ij[2]; j <= ij[3]; j++)
        for (int i = i0; i <= i1; i++) {
            size_t k = (size_t)j * (size_t)c->sgx + (size_t)seam_col(c, i);
            if (fill)
                c->seam_bucket_s[c->seam_bucket[k]++] = s;
            else
                c->seam_bucket[k + 1]++;
        }
}

/* The seams' buckets (chart.h): at most about four a seam, none smaller
 * than the seams' mean length on the chart, so that a seam meets a few
 * and a lookup within a cell or two of a point reads a few. Seams whose
 * boxes would cover the buckets more than PEEL_CHART_MAX_COVER times over
 * (long seams across a chart of many short ones) are left unindexed: the
 * lookup then reads every seam, as it did. Returns 0, or -1 when out of
 * memory. */
static int seam_index(PeelChart *c)
{
    double len = 0;
    for (int s = 0; s < c->n_seams; s++) {
        const double *a = &c->uv[2 * (size_t)c->seam[3 * s]], *b = &c->uv[2 * (size_t)c->seam[3 * s + 1]];
        len += hypot(b[0] - a[0], b[1] - a[1]) / c->n_seams;
    }
    double side = fmax(len, sqrt(c->width * c->height / (4.0 * c->n_seams + 16)));
    c->sgx = (int)fmin(4096, fmax(1, ceil(c->width / side)));
    c->sgy = (int)fmin(4096, fmax(1, ceil(c->height / side)));
    c->sgw = c->width / c->sgx, c->sgh = c->height / c->sgy;
    size_t ng = (size_t)c->sgx * (size_t)c->sgy, total = 0, limit = (size_t)PEEL_CHART_MAX_COVER * ((size_t)c->n_seams + ng);
    for (int s = 0; s < c->n_seams && total <= limit; s++) {
        int ij[4], i0, i1;
        total += seam_span(c, s, &i0, &i1, ij);
    }
    if (total > limit || total > (size_t)INT_MAX) {
        c->sgx = c->sgy = 0;
        return 0;
    }
    if (!(c->seam_bucket = calloc(ng + 1, sizeof *c->seam_bucket)))
        return -1;
    for (int s = 0; s < c->n_seams; s++)
        seam_visit(c, s, 0);
    for (size_t b = 0; b < ng; b++)
        c->seam_bucket[b + 1] += c->seam_bucket[b];
    if (!(c->seam_bucket_s = malloc(sizeof *c->seam_bucket_s * (total ? total : 1))))
        return -1;
    for (int s = 0; s < c->n_seams; s++)
        seam_visit(c, s, 1);
    memmove(c->seam_bucket + 1, c->seam_bucket, sizeof *c->seam_bucket * ng);
    c->seam_bucket[0] = 0;
    return 0;
}

int peel_chart_find_seams(PeelChart *c, double eps)
{
    PeelKeyed *key;
    int nb = boundary_edges(c, &key);
    if (nb < 0) {
        free(key);
        return -1;
    }
    if (pair_edges(c, key, nb, eps)) {
        free(key);
        return -1;
    }
    keep_partnered(c, nb, (int *)key); /* the keys' memory, done with */
    free(key);
    return seam_index(c);
}

/* The unit way along seam s (its first vertex to its second) on the
 * chart, and the unit way across it into its triangle. */
static void seam_frame(const PeelChart *c, int s, PeelVec2 *along, PeelVec2 *in)
{
    const double *a = &c->uv[2 * (size_t)c->seam[3 * s]], *b = &c->uv[2 * (size_t)c->seam[3 * s + 1]];
    const double *o = &c->uv[2 * (size_t)c->seam[3 * s + 2]];
    *along = peel_v2_norm(peel_v2(b[0] - a[0], b[1] - a[1]));
    *in = peel_v2_left(*along);
    if (peel_v2_dot(*in, peel_v2(o[0] - a[0], o[1] - a[1])) < 0)
        *in = peel_v2_scale(*in, -1);
}

int peel_chart_cross_seam(const PeelChart *c, PeelVec2 p, PeelVec2 dir, double tol, PeelVec2 *q, PeelVec2 *qdir)
{
    int best = -1;
    double bd = tol, bt = 0;
    /* the seams of the buckets within tol of p (and a hair more: a seam's
     * bucket round a closing chart is found from any image of p), in
     * their order, so that the nearest is the one a scan of all finds */
    if (c->n_seams == 0)
        return 0;
    int cand[256], n = 0, every = !c->seam_bucket;
    double m = tol + 1e-9 * (c->width + c->height), px = p.x;
    if (c->wrap) /* any image of p: its columns are taken round */
        px -= c->width * floor(px / c->width);
    int i0 = (int)fmax(-1, fmin(2 * c->sgx, floor((px - m) / c->sgw)));
    int i1 = (int)fmax(-1, fmin(2 * c->sgx, floor((px + m) / c->sgw)));
    int j0 = (int)fmax(0, floor((p.y - m) / c->sgh)), j1 = (int)fmin(c->sgy - 1, floor((p.y + m) / c->sgh));
    if (c->wrap && i1 - i0 + 1 >= c->sgx)
        i0 = 0, i1 = c->sgx - 1;
    if (!c->wrap && !every)
        i0 = seam_col(c, i0), i1 = seam_col(c, i1);
    for (int j = j0; j <= j1 && !every; j++)
        for (int i = i0; i <= i1 && !every; i++) {
            size_t k = (size_t)j * (size_t)c->sgx + (size_t)seam_col(c, i);
            for (int q = c->seam_bucket[k]; q < c->seam_bucket[k + 1] && !every; q++)
                if (n < (int)(sizeof cand / sizeof *cand))
                    cand[n++] = c->seam_bucket_s[q];
                else
                    every = 1; /* more than a few: all of them, in order */
        }
    if (!every && n > 1)
        qsort(cand, (size_t)n, sizeof *cand, by_int);
    for (int k = 0; k < (every ? c->n_seams : n); k++) {
        int s = every ? k : cand[k];
        if (k > 0 && !every && s == cand[k - 1])
            continue; /* a seam in two of the buckets */
        const double *a = &c->uv[2 * (size_t)c->seam[3 * s]], *b = &c->uv[2 * (size_t)c->seam[3 * s + 1]];
        PeelVec2 pa = peel_v2(a[0], a[1]), pb = peel_v2(b[0], b[1]), pp = p;
        /* round a closing chart, the image of p nearest the edge */
        if (c->wrap)
            pp.x = pa.x + peel_wrap(pp.x - pa.x, c->width);
        double t, d = peel_seg_dist(pp, pa, pb, &t);
        PeelVec2 along, in;
        seam_frame(c, s, &along, &in);
        if (d <= bd && peel_v2_dot(dir, in) < 0) /* heading out across it */
            bd = d, best = s, bt = t;
    }
    if (best < 0)
        return 0;
    PeelVec2 along, in, along2, in2;
    seam_frame(c, best, &along, &in);
    int o = c->seam_to[2 * best], same = c->seam_to[2 * best + 1];
    seam_frame(c, o, &along2, &in2);
    /* the partner's first vertex is this one's second when it runs back */
    const double *a2 = &c->uv[2 * (size_t)c->seam[3 * o]], *b2 = &c->uv[2 * (size_t)c->seam[3 * o + 1]];
    double t2 = same ? bt : 1 - bt;
    PeelVec2 at = peel_v2(a2[0] + t2 * (b2[0] - a2[0]), a2[1] + t2 * (b2[1] - a2[1]));
    /* the way along keeps its sense on the object, the way across turns
     * from out of this side to into that one */
    double al = peel_v2_dot(dir, along), ac = -peel_v2_dot(dir, in);
    PeelVec2 d2 = peel_v2_add(peel_v2_scale(along2, same ? al : -al), peel_v2_scale(in2, ac));
    *qdir = peel_v2_norm(d2);
    /* just inside the other side, off the edge's line */
    double len = sqrt((b2[0] - a2[0]) * (b2[0] - a2[0]) + (b2[1] - a2[1]) * (b2[1] - a2[1]));
    *q = peel_v2_add(at, peel_v2_scale(in2, 1e-4 * len));
    return 1;
}
