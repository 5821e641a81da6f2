/* A crack's cells and where it meets other cracks (4.5): the cells each
 * new segment marks and the halo where no crack is born, the crossing of
 * its own path, and the junction with another crack, which is split and
 * opened there. */
#include "model/sim_impl.h"

#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"

/* Appends point p at end e of the growing crack, with a new segment of no
 * marches yet; returns the segment's index, -1 with no memory. */
static int grow_push(Sim *s, int e, PeelVec2 p)
{
    Grow *c = &s->cur;
    int cap_pt = c->cap[e], cap_seg = c->cap[e];
    if (peel_array_reserve(&c->pt[e], &cap_pt, c->np[e] + 1, sizeof *c->pt[e]) ||
        peel_array_reserve(&c->seg[e], &cap_seg, c->np[e] + 1, sizeof *c->seg[e]))
        return s->oom = 1, -1;
    c->cap[e] = cap_pt;
    c->pt[e][c->np[e]] = p;
    memset(&c->seg[e][c->np[e] - 1], 0, sizeof(GrowSeg));
    c->np[e]++;
    /* the new segment's index */
    return e == 1 ? n_back(c) - 1 : -n_front(c);
}

/* Visits the cells that segment a-b passes through, in order, with the
 * parameter where the segment enters each. Stops when visit returns 1. */
typedef int (*CellVisit)(void *user, int cell, double t);

static void traverse(const PeelGrid *g, PeelVec2 a, PeelVec2 b, CellVisit visit, void *user)
{
    double x = a.x / g->h, y = a.y / g->h;
    double dx = (b.x - a.x) / g->h, dy = (b.y - a.y) / g->h;
    int i = (int)floor(x), j = (int)floor(y);
    int ie = (int)floor(b.x / g->h), je = (int)floor(b.y / g->h);
    int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
    double tmx = dx != 0 ? ((i + (sx > 0)) - x) / dx : 2;
    double tmy = dy != 0 ? ((j + (sy > 0)) - y) / dy : 2;
    double tdx = dx != 0 ? fabs(1 / dx) : 2, tdy = dy != 0 ? fabs(1 / dy) : 2;
    double t = 0;
    for (int guard = 0; guard < 4 * (g->nx + g->ny); guard++) {
        int ci = peel_grid_col(g, i), cj = peel_grid_row(g, j);
        if (visit(user, cj * g->nx + ci, t))
            return;
        if (i == ie && j == je)
            return;
        if (tmx < tmy) {
            t = tmx;
            tmx += tdx;
            i += sx;
        } else {
            t = tmy;
            tmy += tdy;
            j += sy;
        }
        if (t > 1)
            return;
    }
}

typedef struct {
    Sim *s;
    int hit_cell;
    double hit_t;
} HitCtx;

static int visit_hit(void *user, int cell, double t)
{
    HitCtx *h = user;
    int id = h->s->g->cells[cell].crack;
    if (id != PEEL_NO_CRACK && id != h->s->cur.id) {
        h->hit_cell = cell;
        h->hit_t = t;
        return 1;
    }
    return 0;
}

int peel_sim_first_hit(Sim *s, PeelVec2 p, PeelVec2 q, double *t)
{
    HitCtx hc = {s, -1, 2};
    traverse(s->g, p, q, visit_hit, &hc);
    *t = hc.hit_t;
    return hc.hit_cell;
}

static int visit_mark(void *user, int cell, double t)
{
    (void)t;
    Sim *s = user;
    PeelCell *c = &s->g->cells[cell];
    if (c->crack == PEEL_NO_CRACK) {
        c->crack = s->cur.id;
        peel_grid_touch(s->g, cell);
    }
    return 0;
}

/* No crack is born within this distance of another: the stress along a
 * crack is never released (only the stress across it), so without this
 * the next crack would start right beside the last and stop at once, a
 * stub parallel to it; real paint releases that stress over the few grains
 * beside the crack. Cracks still grow through these cells. */
#define BIRTH_HALO 0.25 /* of the relaxation distance D_r, at least a cell */

/* Marks the cells the segment passes through and those whose centre lies
 * within h/2 of it (cells of other cracks keep their id), and the cells
 * within BIRTH_HALO of it as starting no crack. */
static void mark_segment(Sim *s, PeelVec2 a, PeelVec2 b)
{
    PeelGrid *g = s->g;
    traverse(g, a, b, visit_mark, s);
    double h = g->h, r = fmax(h, BIRTH_HALO * s->cur.dr);
    int i0 = (int)floor((fmin(a.x, b.x) - r) / h), i1 = (int)floor((fmax(a.x, b.x) + r) / h);
    int j0 = (int)floor((fmin(a.y, b.y) - r) / h), j1 = (int)floor((fmax(a.y, b.y) + r) / h);
    /* along a wrapped axis the cells around the segment as it lies (its
     * coordinates run on past the edges), found through the wrap */
    if (!g->wrap[0])
        i0 = i0 < 0 ? 0 : i0, i1 = i1 < g->nx ? i1 : g->nx - 1;
    if (!g->wrap[1])
        j0 = j0 < 0 ? 0 : j0, j1 = j1 < g->ny ? j1 : g->ny - 1;
    for (int j = j0; j <= j1; j++)
        for (int i = i0; i <= i1; i++) {
            int ci = peel_grid_wrap(j, g->ny) * g->nx + peel_grid_wrap(i, g->nx);
            double d = peel_seg_dist(peel_v2((i + 0.5) * h, (j + 0.5) * h), a, b, NULL);
            if (d <= h * 0.5)
                visit_mark(s, ci, 0);
            else if (d <= r && !g->cells[ci].no_birth) {
                g->cells[ci].no_birth = 1;
                peel_grid_touch(g, ci);
            }
        }
}

/* Adds a segment at end e, marks and relaxes it. */
int peel_sim_add_segment(Sim *s, int e, PeelVec2 p)
{
    PeelVec2 from = gpt(&s->cur, end_index(&s->cur, e));
    PeelVec2 d = peel_v2_sub(p, from);
    double l = peel_v2_len(d);
    /* the path's length as the object has it (in the scale's units) */
    const float *mt = peel_grid_metric_at(s->g, from);
    s->cur.length += mt && l > 0 ? l * peel_metric_stretch(mt, peel_v2_scale(d, 1 / l)) : l;
    int k = grow_push(s, e, p);
    if (s->oom)
        return -1;
    mark_segment(s, from, p);
    peel_sim_relax_segment(s, k);
    s->st->segments++;
    return 0;
}

static int seg_intersect(PeelVec2 p, PeelVec2 q, PeelVec2 a, PeelVec2 b, double *t, double *u)
{
    PeelVec2 r = peel_v2_sub(q, p), sv = peel_v2_sub(b, a);
    double den = peel_v2_cross(r, sv);
    if (fabs(den) < 1e-18)
        return 0;
    PeelVec2 ap = peel_v2_sub(a, p);
    *t = peel_v2_cross(ap, sv) / den;
    *u = peel_v2_cross(ap, r) / den;
    return *t >= 0 && *t <= 1 && *u >= 0 && *u <= 1;
}

/* Self-intersection: the step p->q against the crack's own segments that
 * do not touch p. Returns the parameter along p->q, or 2 for none. */
double peel_sim_self_hit(const Sim *s, int e, PeelVec2 p, PeelVec2 q, PeelVec2 *at)
{
    const Grow *c = &s->cur;
    int ip = end_index(c, e);
    double best = 2;
    /* the step's box: a segment wholly beside it cannot cross it */
    double x0 = fmin(p.x, q.x), x1 = fmax(p.x, q.x), y0 = fmin(p.y, q.y), y1 = fmax(p.y, q.y);
    for (int k = -n_front(c); k < n_back(c); k++) {
        if (k == ip || k + 1 == ip)
            continue;
        PeelVec2 a = gpt(c, k), b = gpt(c, k + 1);
        /* along a wrapped axis, the segment's image nearest the step */
        PeelVec2 shift = peel_v2_sub(peel_v2_add(p, peel_grid_delta(s->g, p, a)), a);
        a = peel_v2_add(a, shift), b = peel_v2_add(b, shift);
        if ((a.x < x0 && b.x < x0) || (a.x > x1 && b.x > x1) || (a.y < y0 && b.y < y0) || (a.y > y1 && b.y > y1))
            continue;
        double t, u;
        if (seg_intersect(p, q, a, b, &t, &u) && t < best && t > 1e-9) {
            best = t;
            *at = peel_v2_lerp(p, q, t);
        }
    }
    return best;
}

/* The join point on crack B for an end that entered B's cells at e0: the
 * closest point on a segment of B whose bisector region contains e0; the
 * closest point on any segment if no region does. Only segments within
 * two cells count: a bisector wedge of a far segment may contain e0 too.
 * Along a wrapped axis B's points may lie in another image of the surface
 * than e0: each segment is measured against the image of e0 nearest it,
 * and *shift is what moves e0 into the chosen segment's image (0 else). */
static void join_point(const PeelGrid *g, const PeelCrack *b, PeelVec2 e0, double h, int *seg, double *t,
                       PeelVec2 *shift)
{
    double best = 1e300, best_any = 1e300;
    int bs = -1, ba = 0;
    double bt = 0, bta = 0;
    PeelVec2 sh = {0, 0}, sha = {0, 0};
    for (int m = 0; m + 1 < b->n; m++) {
        PeelVec2 q0 = b->pts[m], q1 = b->pts[m + 1];
        PeelVec2 e = peel_v2_add(q0, peel_grid_delta(g, q0, e0));
        double tt, d = peel_seg_dist(e, q0, q1, &tt);
        if (d < best_any) {
            best_any = d;
            ba = m;
            bta = tt;
            sha = peel_v2_sub(e, e0);
        }
        PeelVec2 b0 = peel_crack_bisector(b, m), b1 = peel_crack_bisector(b, m + 1);
        int in0 = peel_v2_cross(b0, peel_v2_sub(e, q0)) * peel_v2_cross(b0, peel_v2_sub(q1, q0)) >= 0;
        int in1 = peel_v2_cross(b1, peel_v2_sub(e, q1)) * peel_v2_cross(b1, peel_v2_sub(q0, q1)) >= 0;
        if (in0 && in1 && d < best && d <= 2 * h) {
            best = d;
            bs = m;
            bt = tt;
            sh = peel_v2_sub(e, e0);
        }
    }
    if (bs < 0) {
        bs = ba;
        bt = bta;
        sh = sha;
    }
    *seg = bs;
    *t = bt;
    *shift = sh;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median of one side's crack width over a crack's segments. */
static double median_width(const PeelCrack *b, int side)
{
    int n = b->n - 1;
    if (n < 1)
        return 0;
    double *w = malloc(sizeof *w * (size_t)n);
    if (!w)
        return 0; /* no widening is still a valid result */
    for (int i = 0; i < n; i++)
        w[i] = b->segs[i].wc[side];
    qsort(w, (size_t)n, sizeof *w, cmp_double);
    double m = n % 2 ? w[n / 2] : 0.5 * (w[n / 2 - 1] + w[n / 2]);
    free(w);
    return m;
}

/* The end meets crack B (4.5, Figure 5): from its end point before the
 * intersection was found, it is connected to B's closest point among the
 * segments whose bisector region holds that end point; B is split there
 * and opened on the side the new crack comes from. The connecting
 * segments lie in B's marked cells, where no relaxation march can start,
 * so they take the opening of the crack's last segment of its own ("as if
 * the weakened paint suddenly broke"): T-junctions stay open. */
int peel_sim_join(Sim *s, int e, int bid, PeelVec2 entry)
{
    PeelCrack *b = &s->net->cracks[bid];
    Grow *c = &s->cur;
    PeelVec2 p = gpt(c, end_index(c, e));
    double h = s->g->h;
    int m;
    double t;
    PeelVec2 shift;
    /* jp: the point on B, in this crack's coordinates (B's may differ by
     * whole surfaces along a wrapped axis) */
    join_point(s->g, b, p, h, &m, &t, &shift);
    PeelVec2 jp = peel_v2_sub(peel_v2_lerp(b->pts[m], b->pts[m + 1], t), shift);
    /* the connection must not cross a third crack on its way to B: where
     * it would, the end joins B at the closest point to where it entered */
    double third_t;
    int third = peel_sim_first_hit(s, p, jp, &third_t);
    if (third >= 0 && s->g->cells[third].crack != bid) {
        PeelVec2 se;
        join_point(s->g, b, entry, h, &m, &t, &se);
        /* entry and p lie in the same image: the shift moves p too */
        jp = peel_v2_sub(peel_v2_lerp(b->pts[m], b->pts[m + 1], t), se);
    }
    /* segments no longer than a cell, as every step (4.2) */
    double gap = peel_v2_len(peel_v2_sub(jp, p));
    int pieces = gap > 1e-9 * h ? (int)ceil(gap / h) : 0;
    for (int i = 1; i <= pieces; i++) {
        if (peel_sim_add_segment(s, e, peel_v2_lerp(p, jp, (double)i / pieces)))
            return -1;
        c->ends[e].connectors++;
    }
    int v;
    if (t <= 1e-6)
        v = m;
    else if (t >= 1 - 1e-6)
        v = m + 1;
    else if ((v = peel_crack_split(b, m, t)) < 0)
        return s->oom = 1, -1;
    /* which side of B the new crack arrives from */
    PeelVec2 dirb = peel_v2_sub(b->pts[v < b->n - 1 ? v + 1 : v], b->pts[v > 0 ? v - 1 : v]);
    int side = peel_v2_cross(dirb, peel_v2_sub(p, jp)) >= 0 ? 0 : 1;
    /* the opening of the joining crack, from its last own segment's marches */
    int ie = end_index(c, e), own = e == 1 ? ie - 1 - pieces : ie + pieces;
    double open = 0;
    if (own >= -n_front(c) && own < n_back(c)) {
        GrowSeg *last = gseg(c, own);
        for (int sd = 0; sd < 2; sd++)
            open += grow_opening(s->def, c, last, sd);
    }
    /* B opens where it is met: at least its usual opening on each side,
     * and on the side the crack comes from wide enough for the joining
     * crack's sides to meet it */
    for (int sd = 0; sd < 2; sd++) {
        double w = median_width(b, sd);
        if (sd == side)
            w = fmax(0.5 * open, w);
        for (int k = v - 1; k <= v; k++)
            if (k >= 0 && k < b->n - 1 && b->segs[k].wc[sd] < w)
                b->segs[k].wc[sd] = w;
    }
    c->ends[e].end = (PeelEnd){PEEL_END_JUNCTION, bid, jp};
    s->st->junctions += !c->fine; /* the first two generations' (stats.json) */
    return 0;
}
