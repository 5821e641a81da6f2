/* A chart's seams (chart.h): its boundary edges that are, on the object,
 * another boundary edge, found once the chart is laid out; and the way a
 * crack that meets one goes on across it. */
#include "shape/chart.h"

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

/* Partners the nb boundary edges whose two ends are, on the object, the
 * ends of another's (either way round), but not the twins across a
 * chart's closing seam or at one place on the chart; key (sorted here)
 * finds them among a few. */
static void pair_edges(PeelChart *c, PeelKeyed *key, int nb, double eps)
{
    qsort(key, (size_t)nb, sizeof *key, peel_keyed_cmp);
    for (int i = 0; i < nb; i++) {
        int s = key[i].i, a = c->seam[3 * s], b = c->seam[3 * s + 1];
        for (int j = i + 1; j < nb && key[j].key - key[i].key <= eps && c->seam_to[2 * s] < 0; j++) {
            int o = key[j].i, p = c->seam[3 * o], q = c->seam[3 * o + 1];
            int back = same_point(c, a, q, eps) && same_point(c, b, p, eps);
            int same = !back && same_point(c, a, p, eps) && same_point(c, b, q, eps);
            if (!back && !same)
                continue;
            /* the same edge again across the closing seam (u wraps there),
             * or at the same place on the chart (two faces' vertices of
             * their own along an edge the chart joins): no seam */
            if (chart_joins(c, a, back ? q : p) && chart_joins(c, b, back ? p : q))
                continue;
            c->seam_to[2 * s] = o, c->seam_to[2 * s + 1] = same;
            c->seam_to[2 * o] = s, c->seam_to[2 * o + 1] = same;
        }
    }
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

int peel_chart_find_seams(PeelChart *c, double eps)
{
    PeelKeyed *key;
    int nb = boundary_edges(c, &key);
    if (nb < 0) {
        free(key);
        return -1;
    }
    pair_edges(c, key, nb, eps);
    keep_partnered(c, nb, (int *)key); /* the keys' memory, done with */
    free(key);
    return 0;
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
    for (int s = 0; s < c->n_seams; s++) {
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
