/* The owners' index: the segments between stations, with boxes of their
 * strips, in buckets on the object; a row is sampled along and stops where
 * it enters an older crack's strip, or paint nearer to a part of its own
 * crack that comes back (own.h). */
#include "strip/own.h"

#include "shape/chart.h"

#include <stdlib.h>

#include "core/alloc.h"

typedef struct {
    double a[3], b[3]; /* the path between two stations, on the object */
    double left[3];    /* the way side 0 lies from it, on the object */
    const PeelStation *sa, *sb; /* the stations (their arc lengths, their
                                 * strips as cut so far) */
    double lo[3], hi[3]; /* the box of the path and both strips, uncut */
    int crack;
} Seg;

typedef struct {
    const Seg *seg;
    int nseg;
    int *start, *idx; /* buckets: idx[start[k] .. start[k + 1]) */
    const PeelMap *map;
    int nb[3];
    double b[3], lo[3];
    double span[3];   /* the period of a wrapped axis of a flat surface, else 0 */
    double wrap2[2];  /* the period of a wrapped axis on the chart, else 0 */
    double max_poly;  /* the curls' longest row step (stations.h) */
    int *mark, stamp; /* segments seen by the current query */
    int *cand, ncand;
} Index;

/* The bucket of x along an axis that does not wrap, clamped to the grid. */
static int bucket_of(const Index *ix, int k, double x)
{
    double i = floor((x - ix->lo[k]) / ix->b[k]);
    return i < 0 ? 0 : (i >= ix->nb[k] ? ix->nb[k] - 1 : (int)i);
}

/* The buckets [i0, i1] (as unfolded indices) along axis k that x0 .. x1
 * touches; a wrapped axis at most once round. */
static void bucket_range(const Index *ix, int k, double x0, double x1, long *i0, long *i1)
{
    if (ix->span[k] > 0) {
        *i0 = (long)floor((x0 - ix->lo[k]) / ix->b[k]);
        *i1 = (long)floor((x1 - ix->lo[k]) / ix->b[k]);
        if (*i1 - *i0 >= ix->nb[k])
            *i1 = *i0 + ix->nb[k] - 1;
    } else {
        *i0 = bucket_of(ix, k, x0);
        *i1 = bucket_of(ix, k, x1);
    }
}

static int fold(const Index *ix, int k, long i)
{
    if (ix->span[k] <= 0)
        return (int)i;
    long m = i % ix->nb[k];
    return (int)(m < 0 ? m + ix->nb[k] : m);
}

/* BODY for every bucket (its index in `bucket`) that the box lo3 .. hi3 touches. */
#define FOR_BUCKETS(ix, lo3, hi3, BODY)                                                                  \
    do {                                                                                                        \
        long i0_, i1_, j0_, j1_, k0_, k1_;                                                                      \
        bucket_range(ix, 0, (lo3)[0], (hi3)[0], &i0_, &i1_);                                                    \
        bucket_range(ix, 1, (lo3)[1], (hi3)[1], &j0_, &j1_);                                                    \
        bucket_range(ix, 2, (lo3)[2], (hi3)[2], &k0_, &k1_);                                                    \
        for (long k_ = k0_; k_ <= k1_; k_++)                                                                    \
            for (long j_ = j0_; j_ <= j1_; j_++)                                                                \
                for (long i_ = i0_; i_ <= i1_; i_++) {                                                          \
                    size_t bucket = ((size_t)k_ * (ix)->nb[1] + (size_t)fold(ix, 1, j_)) * (ix)->nb[0] +        \
                                    (size_t)fold(ix, 0, i_);                                                    \
                    BODY                                                                                        \
                }                                                                                               \
    } while (0)

/* The distance from q to segment s on the object (round a wrapped axis of
 * a flat surface the shortest way); *u the nearest point's place along it
 * (0 at a, 1 at b) and *side the side of it q is on (0 left, 1 right). */
static double seg_distance_at(const Index *ix, const Seg *s, const double q[3], double *u, int *side)
{
    double qa[3], ab[3];
    peel_v3_sub(q, s->a, qa);
    peel_v3_sub(s->b, s->a, ab);
    for (int k = 0; k < 3; k++)
        qa[k] = peel_wrap(qa[k], ix->span[k]);
    double l2 = peel_v3_dot(ab, ab), t = l2 > 0 ? peel_v3_dot(qa, ab) / l2 : 0;
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    double d[3];
    for (int k = 0; k < 3; k++)
        d[k] = qa[k] - ab[k] * t;
    *u = t;
    *side = peel_v3_dot(d, s->left) < 0;
    return sqrt(peel_v3_dot(d, d));
}

static double seg_distance(const Index *ix, const Seg *s, const double q[3])
{
    double u;
    int side;
    return seg_distance_at(ix, s, q, &u, &side);
}

static void to_object(const Index *ix, PeelVec2 p, double out[3])
{
    peel_map_point(ix->map, (double[3]){p.x, p.y, 0}, out);
}

static int index_build(Index *ix, const Seg *seg, int nseg, double width, double height, const int wrap[2],
                       double h)
{
    ix->seg = seg;
    ix->nseg = nseg;
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int i = 0; i < nseg; i++)
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], seg[i].lo[k]);
            hi[k] = fmax(hi[k], seg[i].hi[k]);
        }
    /* a flat surface's wrapped axes are periodic; a shape's close round
     * on the object */
    int flat = ix->map->kind == PEEL_MAP_PLANE;
    double size[3] = {width, height, 0};
    /* buckets about four cells wide, at most 2^21 of them */
    double b = 4 * h, ext[3];
    for (int k = 0; k < 3; k++) {
        int w = flat && k < 2 && wrap[k];
        ix->span[k] = w ? size[k] : 0;
        ext[k] = w ? size[k] : fmax(hi[k] - lo[k], h);
        ix->lo[k] = w ? 0 : lo[k];
    }
    while (ceil(ext[0] / b + 1) * ceil(ext[1] / b + 1) * ceil(ext[2] / b + 1) > 2097152.0)
        b *= 1.5;
    for (int k = 0; k < 3; k++) {
        if (ix->span[k] > 0) {
            double n = floor(ext[k] / b);
            ix->nb[k] = n < 1 ? 1 : (int)n;
            ix->b[k] = ext[k] / ix->nb[k];
        } else {
            ix->nb[k] = (int)ceil(ext[k] / b) + 1;
            ix->b[k] = b;
        }
    }
    size_t nbk = (size_t)ix->nb[0] * ix->nb[1] * ix->nb[2];
    ix->start = calloc(nbk + 1, sizeof *ix->start);
    ix->mark = calloc((size_t)nseg, sizeof *ix->mark);
    ix->cand = malloc(sizeof *ix->cand * (size_t)nseg);
    ix->idx = NULL;
    ix->stamp = 0;
    if (!ix->start || !ix->mark || !ix->cand)
        return -1;
    /* two passes: count, then fill */
    for (int pass = 0; pass < 2; pass++) {
        for (int i = 0; i < nseg; i++) {
            FOR_BUCKETS(ix, seg[i].lo, seg[i].hi, {
                if (pass == 0)
                    ix->start[bucket + 1]++;
                else
                    ix->idx[ix->start[bucket]++] = i;
            });
        }
        if (pass == 0) {
            for (size_t k = 0; k < nbk; k++)
                ix->start[k + 1] += ix->start[k];
            ix->idx = malloc(sizeof *ix->idx * (size_t)(ix->start[nbk] > 0 ? ix->start[nbk] : 1));
            if (!ix->idx)
                return -1;
        }
    }
    /* the fill moved each start to the next bucket's: back one bucket */
    for (size_t k = nbk; k > 0; k--)
        ix->start[k] = ix->start[k - 1];
    ix->start[0] = 0;
    return 0;
}

static void index_free(Index *ix)
{
    free(ix->start);
    free(ix->idx);
    free(ix->mark);
    free(ix->cand);
}

static int boxes_meet(const Index *ix, const Seg *sg, const double lo[3], const double hi[3], double r)
{
    for (int k = 0; k < 3; k++)
        if (!(ix->span[k] > 0) && (sg->lo[k] > hi[k] + r || sg->hi[k] < lo[k] - r))
            return 0;
    return 1;
}

/* The segments that may bear on the row from P to E, of crack own, into
 * ix->cand: an older crack's whose box (path and strips) comes within
 * near of the row's, and its own crack's within far of it (a part that
 * comes back is nearer than the row is long). A wrapped axis of a flat
 * surface is left to the buckets. */
static void index_query(Index *ix, int own, const double P[3], const double E[3], double near, double far)
{
    ix->ncand = 0;
    ix->stamp++;
    double lo[3], hi[3], blo[3], bhi[3];
    for (int k = 0; k < 3; k++) {
        lo[k] = fmin(P[k], E[k]), hi[k] = fmax(P[k], E[k]);
        blo[k] = lo[k] - fmax(near, far), bhi[k] = hi[k] + fmax(near, far);
    }
    FOR_BUCKETS(ix, blo, bhi, {
        for (int k = ix->start[bucket]; k < ix->start[bucket + 1]; k++) {
            int s = ix->idx[k];
            const Seg *sg = &ix->seg[s];
            if (ix->mark[s] == ix->stamp || sg->crack > own)
                continue;
            ix->mark[s] = ix->stamp;
            if (boxes_meet(ix, sg, lo, hi, sg->crack < own ? near : far))
                ix->cand[ix->ncand++] = s;
        }
    });
}

/* How far the arc length s is from segment sg's, along the path. */
static double along_path(const Seg *sg, double s)
{
    return s < sg->sa->s ? sg->sa->s - s : (s > sg->sb->s ? s - sg->sb->s : 0);
}

/* v - o on the chart, the shortest way round a wrapped axis (a flat
 * tile's, or a cylinder's way round). */
static PeelVec2 chart_delta(const Index *ix, PeelVec2 v, PeelVec2 o)
{
    PeelVec2 d = peel_v2_sub(v, o);
    return peel_v2(peel_wrap(d.x, ix->wrap2[0]), peel_wrap(d.y, ix->wrap2[1]));
}

/* Whether q (on the chart) lies in the strip of sg's crack between its two
 * stations, or within gap of it: the polygon from the path out to the
 * hinges of one side and back, through the hinge of every row the curls
 * will have there (stations.h). */
#define MAX_PIECES 256
static int in_strip(const Index *ix, const Seg *sg, PeelVec2 q, double gap)
{
    const PeelStation *a = sg->sa, *b = sg->sb;
    int pieces = peel_station_pieces(a, b, ix->max_poly);
    if (pieces > MAX_PIECES)
        pieces = MAX_PIECES;
    PeelVec2 c[MAX_PIECES + 3], o = chart_delta(ix, q, a->p);
    /* every point of the strip lies within its widest row of the path (the
     * rows' widths go linearly from a's to b's): nothing to build further
     * off than that */
    double reach = fmax(fmax(a->outer[0], a->outer[1]), fmax(b->outer[0], b->outer[1])) + gap;
    if (peel_seg_dist(o, peel_v2(0, 0), peel_v2_sub(b->p, a->p), NULL) > reach)
        return 0;
    for (int sd = 0; sd < 2; sd++) {
        int m = 0;
        c[m++] = peel_v2(0, 0);
        for (int k = 0; k <= pieces; k++) {
            PeelStationRow r = peel_station_row(a, b, (double)k / pieces);
            c[m++] = peel_v2_sub(peel_v2_add(r.p, peel_v2_scale(r.n, sd ? -r.outer[sd] : r.outer[sd])), a->p);
        }
        c[m++] = peel_v2_sub(b->p, a->p);
        /* crossing number, then the edges for the gap */
        int in = 0;
        for (int k = 0, l = m - 1; k < m; l = k++)
            if ((c[k].y > o.y) != (c[l].y > o.y) &&
                o.x < (c[l].x - c[k].x) * (o.y - c[k].y) / (c[l].y - c[k].y) + c[k].x)
                in = !in;
        if (in)
            return 1;
        for (int k = 0, l = m - 1; k < m; l = k++)
            if (peel_seg_dist(o, c[l], c[k], NULL) <= gap)
                return 1;
    }
    return 0;
}

/* How far the point q (t from the station along its row) is inside the
 * paint of crack `own` at arc length s (q2 on the chart, q on the
 * object): negative once it is in an older crack's strip (the strips as
 * already cut, plus the gap), or past the line between the crack and a
 * part of itself that comes back (less the gap). A part of the own crack
 * further along it than t + 2 h is such a part: on a straight or a convex
 * path no such part is nearer than the station, so only a path that comes
 * back (a bend's far side, a crack round a cylinder) has one. Younger cracks do not count: paint that came
 * loose before them is not theirs (own.h). */
static double margin_at(const Index *ix, int own, double s, PeelVec2 q2, const double q[3], double t, double h)
{
    double d_own = 1e300, d_far = 1e300, gap = PEEL_OWN_GAP * h;
    for (int c = 0; c < ix->ncand; c++) {
        const Seg *sg = &ix->seg[ix->cand[c]];
        if (sg->crack > own)
            continue;
        double u;
        int side;
        double d = seg_distance_at(ix, sg, q, &u, &side);
        if (sg->crack == own) {
            if (along_path(sg, s) <= t + 2 * h)
                d_own = fmin(d_own, d);
            else
                d_far = fmin(d_far, d);
            continue;
        }
        /* an older crack's strip: its outline on the chart where the
         * chart is the object near by; across a seam (near on the object,
         * far on the chart), the distance to its path against its width */
        double d2 = peel_seg_dist(chart_delta(ix, q2, sg->sa->p), peel_v2(0, 0), peel_v2_sub(sg->sb->p, sg->sa->p), NULL);
        if (d2 <= 2 * d + h ? in_strip(ix, sg, q2, gap)
                            : d <= sg->sa->outer[side] + (sg->sb->outer[side] - sg->sa->outer[side]) * u + gap)
            return -1;
    }
    return d_far - d_own - gap;
}

/* Whether chart point q is off a chart's triangles (a chart's gaps: the
 * cube's corners where the cross of faces leaves a wedge, a mesh's uv
 * islands): paint there is mapped onto the nearest triangle, over paint
 * that is already there. A surface that is no chart has no gaps. */
static int off_chart(const Index *ix, PeelVec2 q)
{
    double b[3];
    if (ix->map->kind != PEEL_MAP_MESH)
        return 0;
    /* the nearest triangle's weights, a point on its edge (a row cut at
     * the border ends there) still on it */
    if (peel_chart_locate(ix->map->chart, q.x, q.y, 0, b) < 0)
        return 1;
    return fmin(b[0], fmin(b[1], b[2])) < -1e-6;
}

/* The first t in [0, tmax] where the row p + dir t leaves its owner's
 * paint, or the chart (tmax when it never does). */
static double row_clip(Index *ix, int own, double s, PeelVec2 p, PeelVec2 dir, double tmax, double h)
{
    double P[3], E[3], d[3];
    to_object(ix, p, P);
    to_object(ix, peel_v2_add(p, peel_v2_scale(dir, tmax)), E);
    peel_v3_sub(E, P, d);
    /* the row's length on the object, with room for a surface that bends
     * (or a chart whose scale changes) under it */
    double reach = fmax(sqrt(peel_v3_dot(d, d)), tmax) * 1.5;
    index_query(ix, own, P, E, (1 + PEEL_OWN_GAP) * h, reach + h);
    /* nothing to do unless an older crack is near, or a part of this one
     * that comes back: nearer to the station than 3/4 of the way along
     * the path (a straight or gently bending path is about as near as it
     * is long) */
    int any = off_chart(ix, peel_v2_add(p, peel_v2_scale(dir, tmax)));
    for (int c = 0; c < ix->ncand && !any; c++) {
        const Seg *sg = &ix->seg[ix->cand[c]];
        double along = along_path(sg, s);
        any = sg->crack < own || (sg->crack == own && along > 2 * h && seg_distance(ix, sg, P) < 0.75 * along);
    }
    if (!any)
        return tmax;
    double step = fmin(0.5 * h, tmax / 4), prev = 0, Q[3];
    for (double t = 0;; t = fmin(t + step, tmax)) {
        PeelVec2 q = peel_v2_add(p, peel_v2_scale(dir, t));
        to_object(ix, q, Q);
        if (off_chart(ix, q) || margin_at(ix, own, s, q, Q, t, h) < 0) {
            if (t <= 0)
                return 0;
            /* between the last sample inside and this one */
            double a = prev, b = t;
            for (int it = 0; it < 10; it++) {
                double m = 0.5 * (a + b);
                PeelVec2 qm = peel_v2_add(p, peel_v2_scale(dir, m));
                to_object(ix, qm, Q);
                if (off_chart(ix, qm) || margin_at(ix, own, s, qm, Q, m, h) < 0)
                    b = m;
                else
                    a = m;
            }
            return a;
        }
        prev = t;
        if (t >= tmax)
            return tmax;
    }
}

/* What the strip of crack `own` loses to older paint (0: nothing) at f
 * of the way from row r0 to row r1 as the curls' quads lay it: the two
 * rows blended, clipped to the surface as the curls' vertices are. */
static double blend_loss(Index *ix, int own, const PeelStationRow *r0, const PeelStationRow *r1, double f, int sd,
                         double width, double height, const int wrap[2], double h)
{
    double sg = sd ? -1 : 1;
    PeelVec2 p = peel_v2_lerp(r0->p, r1->p, f);
    PeelVec2 e = peel_v2_lerp(peel_v2_add(r0->p, peel_v2_scale(r0->n, sg * r0->outer[sd])),
                              peel_v2_add(r1->p, peel_v2_scale(r1->n, sg * r1->outer[sd])), f);
    if (!wrap[0])
        e.x = fmin(fmax(e.x, 0), width);
    if (!wrap[1])
        e.y = fmin(fmax(e.y, 0), height);
    double w = peel_v2_len(peel_v2_sub(e, p)), wc = r0->wc[sd] + (r1->wc[sd] - r0->wc[sd]) * f;
    if (!(w > wc) || !(w > 1e-12))
        return 0;
    double t = row_clip(ix, own, r0->s + (r1->s - r0->s) * f, p, peel_v2_scale(peel_v2_sub(e, p), 1 / w), w, h);
    return t < w ? w - t : 0;
}

struct PeelOwners {
    Seg *seg;
    Index ix;
    double width, height, h;
    int wrap[2];
};

/* Segment sg of crack, from station a to b, on the object. */
static void seg_make(const Index *ix, const PeelStation *a, const PeelStation *b, int crack, double h, Seg *sg)
{
    double l[3];
    to_object(ix, a->p, sg->a);
    to_object(ix, b->p, sg->b);
    /* side 0 is along +n: a step that way on the object */
    to_object(ix, peel_v2_add(a->p, peel_v2_scale(a->n, 1e-3 * h)), l);
    peel_v3_sub(l, sg->a, sg->left);
    sg->sa = a, sg->sb = b, sg->crack = crack;
    /* the box: the path and the hinges of both sides at both ends
     * (the strips only narrow from here) */
    for (int c = 0; c < 3; c++)
        sg->lo[c] = fmin(sg->a[c], sg->b[c]), sg->hi[c] = fmax(sg->a[c], sg->b[c]);
    const PeelStation *ends[2] = {a, b};
    for (int e = 0; e < 2; e++)
        for (int sd = 0; sd < 2; sd++) {
            double w = ends[e]->outer[sd] * (sd ? -1 : 1), x[3];
            to_object(ix, peel_v2_add(ends[e]->p, peel_v2_scale(ends[e]->n, w)), x);
            for (int c = 0; c < 3; c++)
                sg->lo[c] = fmin(sg->lo[c], x[c]), sg->hi[c] = fmax(sg->hi[c], x[c]);
        }
}

int peel_owners_create(const PeelStations *all, int n, const PeelMap *map, double width, double height,
                       const int wrap[2], double h, double max_poly, PeelOwners **out)
{
    *out = NULL;
    int nseg = 0;
    for (int i = 0; i < n; i++)
        nseg += all[i].n > 1 ? all[i].n - 1 : 0;
    if (nseg == 0 || !(h > 0))
        return 0;
    PeelOwners *o = calloc(1, sizeof *o);
    if (!o)
        return -1;
    o->seg = malloc(sizeof *o->seg * (size_t)nseg);
    if (!o->seg) {
        free(o);
        return -1;
    }
    o->ix = (Index){.map = map, .wrap2 = {wrap[0] ? width : 0, wrap[1] ? height : 0}, .max_poly = max_poly};
    o->width = width, o->height = height, o->h = h;
    o->wrap[0] = wrap[0], o->wrap[1] = wrap[1];
    int k = 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j + 1 < all[i].n; j++)
            seg_make(&o->ix, &all[i].st[j], &all[i].st[j + 1], i, h, &o->seg[k++]);
    if (index_build(&o->ix, o->seg, nseg, width, height, wrap, h)) {
        peel_owners_destroy(o);
        o = NULL;
    }
    *out = o;
    return o ? 0 : -1;
}

void peel_owners_destroy(PeelOwners *o)
{
    if (!o)
        return;
    index_free(&o->ix);
    free(o->seg);
    free(o);
}

double peel_owners_row_clip(PeelOwners *o, int own, double s, PeelVec2 p, PeelVec2 dir, double tmax)
{
    return row_clip(&o->ix, own, s, p, dir, tmax, o->h);
}

double peel_owners_blend_loss(PeelOwners *o, int own, const PeelStationRow *r0, const PeelStationRow *r1, double f,
                              int sd)
{
    return blend_loss(&o->ix, own, r0, r1, f, sd, o->width, o->height, o->wrap, o->h);
}
