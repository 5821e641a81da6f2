/* The crack simulation. One crack grows at a time: both of its ends step
 * until each has stopped (free, boundary or junction), relaxing stress
 * beside every new segment; then the next crack is created where the
 * stress-to-break-strength ratio is highest (paper 4.2, Figure 2).
 *
 * While it grows, a crack's points are P(i), i in [-F, B], kept in two
 * arrays that grow away from P(0): back[i] = P(i), front[i] = P(-i). The
 * segment k joins P(k) to P(k + 1), so left and right mean the same thing
 * along the whole crack and segment indices never move. */
#include "model/sim.h"

#include "model/grid_impl.h"

#include <stdlib.h>
#include <string.h>

#include "shape/chart.h"
#include "core/rng.h"
#include "core/alloc.h"

/* Cell adhesion states during a crack: ATTACHED 0; DETACHED 1, before
 * this crack began (of null size for the relaxation); DETACHED_NEW, by
 * this crack (not yet null, or one crack's release would run along its own
 * path and peel the whole surface: what of its own loose paint a release
 * treats as null is the strip's share, LOOSE_NULL). */
#define DETACHED_NEW 2

typedef struct {
    double wsum[2];  /* summed deformation over the marches, per side */
    int nmarch[2];
} GrowSeg;

typedef struct {
    int cell;
    double falloff;  /* 1 - d / D_r at the middle of the cell's part on the march's side */
    double shear;    /* 1 - d / D_r where the march met the cell (the adhesion test) */
    double angle;    /* relaxation direction */
} Pending;

typedef struct {
    int active;
    int steps;
    int connectors;  /* segments added to join another crack (4.5) */
    PeelVec2 dir;    /* unit, pointing away from the crack */
    PeelEnd end;
} GrowEnd;

typedef struct {
    int id;
    PeelVec2 *pt[2];   /* [0] front, [1] back; pt[x][0] = P(0) */
    GrowSeg *seg[2];
    int np[2];         /* points in each array, P(0) counted in both */
    int cap[2];
    GrowEnd ends[2];   /* [0] front end P(-F), [1] back end P(B) */
    double length;     /* of the path so far */
    double dr;         /* D_r where it was born: its lengths' unit */
} Grow;

/* A crack that met a seam of a chart (chart.h) goes on across it: the
 * rest is a crack of its own, grown from the other side as soon as this
 * one is done (docs/model.md, "Seams"). */
typedef struct {
    PeelVec2 p, dir;  /* where it goes on, and which way */
    double length;    /* the path so far: the rest does not start afresh */
    double dr;        /* the crack's D_r, its lengths' unit */
} Onward;

typedef struct {
    PeelGrid *g;
    const PeelSimDef *def;
    Onward *onward;    /* cracks to go on across seams */
    int n_onward, cap_onward;
    PeelNetwork *net;
    PeelRng rng;
    Grow cur;
    Pending *pend;
    int n_pend, cap_pend;
    float *pre;        /* per cell, its stress before the crack side being
                        * relaxed released it (PEEL_DIRS a cell) */
    double *edge;      /* per march of a segment side, where the tentative
                        * pass found the loose strip ends */
    int cap_edge;
    int *fresh;        /* cells detached by the current crack */
    int n_fresh, cap_fresh;
    uint32_t stamp;    /* per crack side and its tips: a cell is relaxed
                        * once by each (stamp, stamp + 1, stamp + TIP_SIDE) */
    uint32_t probe;    /* per tentative pass */
    PeelVec2 tip_normal; /* the normal of the tip being relaxed (chart) */
    PeelSimStats *st;
    int oom;
    PeelNetwork own_net; /* the cracks so far */
    PeelSimStats own_st;
    int done;
    double load0;      /* L(0): 1 / the largest ratio on the fresh paint */
    double born;       /* the earliest age that has every crack so far */
    double ratio0;     /* the fresh paint's largest ratio (0: not looked yet) */
} Sim;

struct PeelSim {
    Sim s;
};

/* ---- the growing crack ------------------------------------------------ */

static int n_front(const Grow *c) { return c->np[0] - 1; }
static int n_back(const Grow *c) { return c->np[1] - 1; }

static PeelVec2 gpt(const Grow *c, int i)
{
    return i >= 0 ? c->pt[1][i] : c->pt[0][-i];
}

static GrowSeg *gseg(Grow *c, int k)
{
    return k >= 0 ? &c->seg[1][k] : &c->seg[0][-k - 1];
}

/* The end point of end e and its index. */
static int end_index(const Grow *c, int e) { return e == 0 ? -n_front(c) : n_back(c); }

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

/* Left bisector at P(i) of the growing crack. */
static PeelVec2 grow_bisector(const Grow *c, int i)
{
    PeelVec2 prev = i > -n_front(c) ? gpt(c, i - 1) : peel_v2(0, 0);
    PeelVec2 next = i < n_back(c) ? gpt(c, i + 1) : peel_v2(0, 0);
    return peel_bisector(i > -n_front(c) ? &prev : NULL, gpt(c, i), i < n_back(c) ? &next : NULL);
}

/* The opening of a crack side is width_scale times this share of the
 * deformation its marches released, each march's integrated along it
 * (docs/model.md, "Relaxation"). Summed cell by cell as each march met
 * cells no other march of the side had met, the deformation came out
 * about 0.3 of this on the shipped scenes' grids (cells of 5 to 10 mm; less
 * on finer grids, so the opening changed with the cell size); the share
 * keeps width_scale's calibration there. */
#define WIDTH_SHARE 0.3

/* The opening of one side of a grown segment. */
static double side_opening(const PeelSimDef *def, const GrowSeg *gs, int side)
{
    return gs->nmarch[side] ? def->width_scale * WIDTH_SHARE * gs->wsum[side] / gs->nmarch[side] : 0;
}

/* ---- relaxation (4.3) and adhesion (4.4) ------------------------------ */

/* A cell detached by the current crack. */
static void mark_fresh(Sim *s, int cell)
{
    PeelCell *c = &s->g->cells[cell];
    if (c->detached)
        return;
    if (peel_array_reserve(&s->fresh, &s->cap_fresh, s->n_fresh + 1, sizeof *s->fresh)) {
        s->oom = 1;
        c->detached = 1;
        return;
    }
    c->detached = DETACHED_NEW;
    s->fresh[s->n_fresh++] = cell;
}

/* A relaxation direction, prepared once per march: the cos^2 share of
 * each direction sample, and where it falls between the samples. */
typedef struct {
    double angle;
    double w2[PEEL_DIRS];
    int k0, k1;
    double t;
} Dir;

/* cos^2(d_k - n) for d_k = 0, 45, 90, 135 degrees is (1 + cos 2(d_k - n)) / 2,
 * that is (1 + c) / 2, (1 + s) / 2, (1 - c) / 2, (1 - s) / 2 with
 * c = cos 2n = x^2 - y^2 and s = sin 2n = 2xy for the unit vector (x, y):
 * no trigonometry per march. */
static Dir dir_from(PeelVec2 r, double angle)
{
    Dir d;
    d.angle = angle;
    double c = r.x * r.x - r.y * r.y, sn = 2 * r.x * r.y;
    d.w2[0] = 0.5 * (1 + c);
    d.w2[1] = 0.5 * (1 + sn);
    d.w2[2] = 0.5 * (1 - c);
    d.w2[3] = 0.5 * (1 - sn);
    peel_dir_weights(angle, &d.k0, &d.k1, &d.t);
    return d;
}

static Dir dir_of(double angle) { return dir_from(peel_v2(cos(angle), sin(angle)), angle); }

/* The stress of direction samples sigma in the direction. */
static double stress_of(const float sigma[PEEL_DIRS], const Dir *d)
{
    return sigma[d->k0] * (1 - d->t) + sigma[d->k1] * d->t;
}

/* The fall-off above which a release shears the paint of stress sigma
 * and adhesion sa off (HUGE_VAL: none does): a direction gives up at most
 * the stress it still holds, so the shear (released stress) never exceeds
 * the stress there was; above the adhesion in any direction the paint
 * comes loose (4.4). */
static double shear_limit(const float sigma[PEEL_DIRS], float sa, const Dir *d)
{
    /* the least sa / (across w2_k) over the directions that hold more
     * than sa: the one of the largest share */
    double w = 0, across = stress_of(sigma, d);
    for (int k = 0; k < PEEL_DIRS; k++)
        if (sigma[k] > sa && d->w2[k] > w)
            w = d->w2[k];
    return across * w > 0 ? sa / (across * w) : HUGE_VAL;
}

/* Whether a release at fall-off f shears the cell's paint off. */
static int shears_off(const PeelCell *c, const Dir *d, double f) { return f > shear_limit(c->sigma, c->sa, d); }

/* Releases the cell's stress at fall-off falloff; the adhesion test takes
 * the fall-off shear (0: the paint does not come loose). */
static void apply_release(Sim *s, int cell, const Dir *d, double falloff, double shear)
{
    PeelCell *c = &s->g->cells[cell];
    double h = s->g->h, across = stress_of(c->sigma, d) * falloff;
    if (shear > 0 && !c->detached && shears_off(c, d, shear))
        mark_fresh(s, cell);
    for (int k = 0; k < PEEL_DIRS; k++) {
        double release = fmin(across * d->w2[k], c->sigma[k]);
        c->sigma[k] = (float)(c->sigma[k] - release);
        c->delta[k] += (float)(release * h);
    }
    peel_grid_touch(s->g, cell);
    s->st->relax_updates++;
}

/* The cells that the next step will sample: bilinear sampling at up to
 * one cell ahead reaches cell centres within 1 + sqrt(2) cells of the end,
 * so those are kept unrelaxed (model.md says one cell; with one cell, the
 * relaxed cells behind an end leak into the next sample and stop cracks
 * after a step or two). */
#define END_EXCLUSION 2.5

static int near_active_end(const Sim *s, PeelVec2 q)
{
    double h = s->g->h * END_EXCLUSION;
    for (int e = 0; e < 2; e++) {
        if (!s->cur.ends[e].active)
            continue;
        PeelVec2 p = gpt(&s->cur, end_index(&s->cur, e));
        if (peel_v2_len(peel_grid_delta(s->g, q, p)) < h)
            return 1;
    }
    return 0;
}

enum { PASS_TENTATIVE, PASS_APPLY };

/* The share of the loose strip a release found that its own relaxation
 * treats as of null size. The strip comes loose during the release, from
 * the crack outwards: over the release, the paint beyond has on average
 * half of it loose. Taken whole, the loosening ran on over a second
 * strip as wide, and over adhesion 1.0 ... 0.8 on the flat panel one 0.1
 * step loosened up to 27 % of the surface (docs/model.md, "Adhesion"). */
#define LOOSE_NULL 0.5

/* The march side of the fan beyond a free tip (relax_tips): it releases
 * the stress across the crack, in cells neither flank's marches reached,
 * and detaches no paint. */
#define TIP_SIDE 2

/* One march from q along r (unit). The effective distance d grows only
 * through attached cells; each cell is released once per crack side, and
 * the march returns the deformation integrated along it (the stress each
 * cell had before this side released it; the tentative pass and the fan
 * beyond a tip return 0).
 *
 * Adhesion is found finer than a cell. In the tentative pass nothing
 * changes but the cells this release detaches (by this crack: not yet of
 * null size), and *edge is set to where along the march the paint stops
 * coming loose: the
 * distance at which the shear, falling off linearly, drops to what the
 * cell's adhesion holds. The apply pass then treats that loose strip as of
 * null size over LOOSE_NULL of its width (loose paint holds no stress), so
 * the linear fall-off moves further out where adhesion is lost; it finds
 * the strip's edge again so, and gives it to the loose cells (grid_impl.h):
 * the adhesion widths W_a are measured to it
 * (peel_grid_attached_distance). */
static double march(Sim *s, int pass, int side, PeelVec2 q, PeelVec2 r, double *edge)
{
    PeelGrid *g = s->g;
    double h = g->h, step = h * 0.5, sum = 0;
    int start = peel_grid_cell_at(g, q);
    if (start < 0)
        return 0;
    double dr = g->cells[start].dr;
    /* on a chart that stretches one way more than another (grid_impl.h):
     * the stress released along the way r runs on the object, and D_r
     * shorter on the chart where a chart length is longer there */
    const float *mt = peel_grid_metric(g, start);
    PeelVec2 ro = mt ? peel_metric_to_object(mt, r) : r;
    if (side == TIP_SIDE) /* the stress across the crack, not along r */
        ro = mt ? peel_metric_to_object(mt, s->tip_normal) : s->tip_normal;
    Dir dir = dir_from(ro, atan2(ro.y, ro.x));
    if (mt)
        dr /= peel_metric_stretch(mt, r);
    double reach = s->def->relax_reach * dr;
    /* run: the distance through paint not detached before this crack; the
     * apply pass's d leaves out the loose strip the tentative pass found */
    double run = 0, strip = pass == PASS_APPLY && side != TIP_SIDE ? LOOSE_NULL * *edge : 0, loose = 0;
    int open = side != TIP_SIDE; /* still in the loose strip */
    for (double gd = 0; gd <= reach; gd += step) {
        int ci = peel_grid_cell_at(g, peel_v2_add(q, peel_v2_scale(r, gd)));
        if (ci < 0)
            break;
        PeelCell *c = &g->cells[ci];
        if (c->crack != PEEL_NO_CRACK && c->crack != s->cur.id)
            break; /* stress does not pass across another crack */
        if (c->crack == s->cur.id && gd > 1.5 * h)
            break; /* nor across a far part of this one */
        double d = fmax(0, run - strip);
        if (d >= dr)
            break;
        int was_detached = c->detached == 1; /* by an older crack */
        uint32_t *seen = pass == PASS_TENTATIVE ? &c->probe : &c->stamp;
        uint32_t mark = pass == PASS_TENTATIVE ? s->probe : s->stamp + (uint32_t)side;
        /* once per side; the fan beyond a tip passes cells either side
         * (or the fan) relaxed: this crack's marks are stamp ... stamp + 2 */
        if (side == TIP_SIDE ? (uint32_t)(*seen - s->stamp) > TIP_SIDE : *seen != mark) {
            if (pass == PASS_APPLY && c->detached != 1 && (uint32_t)(c->stamp - s->stamp) > TIP_SIDE)
                /* first met by this crack: nothing of it loose yet (an
                 * older crack's march may have found it loose but left it
                 * on) */
                for (int sd = 0; sd < 2; sd++)
                    g->loose[2 * (size_t)ci + sd] = 0, g->nloose[2 * (size_t)ci + sd] = 0;
            *seen = mark;
            double shear = 1 - d / dr;
            if (pass == PASS_TENTATIVE) {
                if (!c->detached && shears_off(c, &dir, shear))
                    mark_fresh(s, ci);
            } else {
                if (side != TIP_SIDE)
                    memcpy(&s->pre[(size_t)ci * PEEL_DIRS], c->sigma, sizeof c->sigma);
                /* the release is the cell's mean: the fall-off at the
                 * middle of the cell's part on this side of the march's
                 * start, less the paint of null size before it (read where
                 * the march met the cell, the crack's own cells and the
                 * first cells out were released over a whole cell's width
                 * as if they lay on the crack, and a coarse grid relaxed
                 * more than a fine one); the adhesion test takes the shear
                 * at the cell's near edge, where the march met it (a cell
                 * detaches when its paint does anywhere, 4.4) */
                double tc = peel_v2_dot(peel_grid_delta(g, q, peel_grid_cell_centre(g, ci)), r);
                double half = 0.5 * h * (fabs(r.x) + fabs(r.y));
                double lo = fmax(0, tc - half), hi = tc + half;
                double falloff = fmax(0, 1 - fmax(0, 0.5 * (lo + hi) - (gd - run) - strip) / dr);
                if (side == TIP_SIDE)
                    shear = 0; /* the fan beyond a tip detaches no paint */
                if (near_active_end(s, peel_grid_cell_centre(g, ci))) {
                    /* this cell drives the next step: relax it when the end
                     * has moved on or stopped */
                    if (peel_array_reserve(&s->pend, &s->cap_pend, s->n_pend + 1, sizeof *s->pend))
                        return s->oom = 1, 0;
                    s->pend[s->n_pend++] = (Pending){ci, falloff, shear, dir.angle};
                } else
                    apply_release(s, ci, &dir, falloff, shear);
            }
        }
        if (open) {
            /* the paint here is loose while the shear exceeds what it
             * holds: up to d = D_r (1 - limit), inside this step */
            const float *sg = pass == PASS_APPLY ? &s->pre[(size_t)ci * PEEL_DIRS] : c->sigma;
            double upto = dr * (1 - shear_limit(sg, c->sa, &dir)) - d;
            if (was_detached || upto <= 0)
                open = 0;
            else
                loose = gd + fmin(step, upto);
        }
        if (pass == PASS_APPLY && side != TIP_SIDE) {
            /* the deformation: the released stress integrated along this
             * march (the stress the cell had before this side released
             * it, at each step's middle) */
            double x = gd > 0 ? d : 0.25 * step, w = gd > 0 ? step : 0.5 * step;
            sum += stress_of(&s->pre[(size_t)ci * PEEL_DIRS], &dir) * fmax(0, 1 - x / dr) * w;
        }
        if (!was_detached)
            run += step;
    }
    if (side == TIP_SIDE)
        return sum;
    if (pass == PASS_TENTATIVE) {
        *edge = loose;
        return sum;
    }
    /* the strip's edge, into the cells of the strip: each side of a cell
     * keeps the mean over the march samples that found it loose (the
     * furthest grew with the number of marches a cell lies under, so with
     * the cell size: W_a came out 15 % wider at h than at h / 4 on the flat
     * panel) */
    for (double gd = 0; gd < loose; gd += step) {
        int ci = peel_grid_cell_at(g, peel_v2_add(q, peel_v2_scale(r, gd)));
        if (ci < 0)
            break;
        size_t at = 2 * (size_t)ci + (size_t)side;
        if (g->nloose[at] < UINT8_MAX) {
            g->nloose[at]++;
            g->loose[at] = (float)(g->loose[at] + (loose - g->loose[at]) / g->nloose[at]);
        }
    }
    return sum;
}

/* Relaxes both sides of segment k of the growing crack. */
static void relax_segment(Sim *s, int k)
{
    Grow *c = &s->cur;
    PeelVec2 a = gpt(c, k), b = gpt(c, k + 1);
    PeelVec2 ba = grow_bisector(c, k), bb = grow_bisector(c, k + 1);
    double len = peel_v2_len(peel_v2_sub(b, a));
    /* marches no further apart than h/2 where they end: on the convex side
     * the bisectors fan out, and a cell between two marches would keep its
     * stress and start a spurious crack */
    int start = peel_grid_cell_at(s->g, a);
    double reach = s->def->relax_reach * (start >= 0 ? s->g->cells[start].dr : s->g->h);
    double fan = acos(fmax(-1, fmin(1, peel_v2_dot(ba, bb))));
    int m = (int)ceil((len + fan * fmin(reach, 2 * s->g->cells[start >= 0 ? start : 0].dr)) / (s->g->h * 0.5));
    if (m < 1)
        m = 1;
    PeelVec2 normal = peel_v2_left(peel_v2_norm(peel_v2_sub(b, a)));
    const float *mt = peel_grid_metric(s->g, start);
    if (peel_array_reserve(&s->edge, &s->cap_edge, m, sizeof *s->edge)) {
        s->oom = 1;
        return;
    }
    for (int side = 0; side < 2; side++) {
        double sgn = side == 0 ? 1 : -1;
        for (int pass = PASS_TENTATIVE; pass <= PASS_APPLY; pass++) {
            s->probe++;
            double sum = 0;
            for (int j = 0; j < m; j++) {
                double t = (j + 0.5) / m;
                PeelVec2 r = peel_v2_norm(peel_v2_lerp(ba, bb, t));
                if (peel_v2_len(r) < 0.5)
                    r = normal;
                if (mt) /* square to the crack on the object */
                    r = peel_metric_normal(mt, r);
                sum += march(s, pass, side, peel_v2_lerp(a, b, t), peel_v2_scale(r, sgn), &s->edge[j]);
            }
            if (pass == PASS_TENTATIVE)
                continue;
            GrowSeg *gs = gseg(c, k);
            gs->wsum[side] += sum;
            gs->nmarch[side] += m;
        }
    }
}

/* Applies the postponed releases whose cells no longer lie near an
 * active end (all of them when all = 1). */
static void release_pending(Sim *s, int all)
{
    int kept = 0;
    for (int i = 0; i < s->n_pend; i++) {
        Pending p = s->pend[i];
        if (!all && near_active_end(s, peel_grid_cell_centre(s->g, p.cell))) {
            s->pend[kept++] = p;
            continue;
        }
        Dir d = dir_of(p.angle);
        apply_release(s, p.cell, &d, p.falloff, p.shear);
    }
    s->n_pend = kept;
}

/* ---- cells of a crack (4.5) ------------------------------------------- */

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

/* Marks the cells the segment passes through and those whose centre lies
 * within h/2 of it; cells of other cracks keep their id. */
/* No crack is born within this distance of another: the stress along a
 * crack is never released (only the stress across it), so without this
 * the next crack would start right beside the last and stop at once, a
 * stub parallel to it; real paint releases that stress over the few grains
 * beside the crack. Cracks still grow through these cells. */
#define BIRTH_HALO 0.25 /* of the relaxation distance D_r, at least a cell */
/* and of the border (peel_sim_create): a little less than beside a crack,
 * whose two sides both relax (at 0.25 the flat panel kept too few cracks
 * by its border to close its cells: 0.66 of its crack length closing one,
 * 0.72 at 0.2) */
#define BORDER_HALO 0.2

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
static int add_segment(Sim *s, int e, PeelVec2 p)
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
    relax_segment(s, k);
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
static double self_hit(const Sim *s, int e, PeelVec2 p, PeelVec2 q, PeelVec2 *at)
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
static int join(Sim *s, int e, int bid, PeelVec2 entry)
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
    HitCtx third = {s, -1, 2};
    traverse(s->g, p, jp, visit_hit, &third);
    if (third.hit_cell >= 0 && s->g->cells[third.hit_cell].crack != bid) {
        PeelVec2 se;
        join_point(s->g, b, entry, h, &m, &t, &se);
        /* entry and p lie in the same image: the shift moves p too */
        jp = peel_v2_sub(peel_v2_lerp(b->pts[m], b->pts[m + 1], t), se);
    }
    /* segments no longer than a cell, as every step (4.2) */
    double gap = peel_v2_len(peel_v2_sub(jp, p));
    int pieces = gap > 1e-9 * h ? (int)ceil(gap / h) : 0;
    for (int i = 1; i <= pieces; i++) {
        if (add_segment(s, e, peel_v2_lerp(p, jp, (double)i / pieces)))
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
            open += side_opening(s->def, last, sd);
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
    s->st->junctions++;
    return 0;
}

/* Draws the direction of maximal ratio from the directional samples:
 * sample k with probability r_k^p, then uniform in its +-22.5 degrees. */
static double draw_direction(PeelRng *rng, const double r[PEEL_DIRS], double p)
{
    double w[PEEL_DIRS], tot = 0;
    int ip = (int)p;
    for (int k = 0; k < PEEL_DIRS; k++) {
        if (r[k] <= 0)
            w[k] = 0;
        else if (ip == p && ip >= 0 && ip <= 8) {
            /* whole powers by multiplying: pow() was a tenth of the run */
            w[k] = 1;
            for (int i = 0; i < ip; i++)
                w[k] *= r[k];
        } else
            w[k] = pow(r[k], p);
        tot += w[k];
    }
    double u = peel_rng_unit(rng) * tot;
    int k = 0;
    if (tot > 0)
        while (k < PEEL_DIRS - 1 && u >= w[k])
            u -= w[k++];
    else
        k = (int)(peel_rng_unit(rng) * PEEL_DIRS) % PEEL_DIRS;
    return k * M_PI / 4 + peel_rng_uniform(rng, -M_PI / 8, M_PI / 8);
}

/* How close to the border (in cells) a step's end is put on it. */
#define BORDER_REACH 0.05

/* Clips p + t (q - p) to the surface, and puts q on the border when it
 * ends less than BORDER_REACH cells short of it: an end that stopped a
 * hair short would make a sliver of a segment there next, and the curls'
 * rows at its two ends would lie on one another (folded, coplanar
 * triangles). Returns 1 when q is on the border. */
static int clip_to_border(const PeelGrid *g, PeelVec2 p, PeelVec2 *q)
{
    /* a wrapped axis has no border: the surface goes on round */
    double t = 1, r = BORDER_REACH * g->h;
    PeelVec2 d = peel_v2_sub(*q, p);
    if (!g->wrap[0] && q->x < 0)
        t = fmin(t, (0 - p.x) / d.x);
    if (!g->wrap[0] && q->x > g->width)
        t = fmin(t, (g->width - p.x) / d.x);
    if (!g->wrap[1] && q->y < 0)
        t = fmin(t, (0 - p.y) / d.y);
    if (!g->wrap[1] && q->y > g->height)
        t = fmin(t, (g->height - p.y) / d.y);
    if (t < 1) {
        *q = peel_v2_add(p, peel_v2_scale(d, t < 0 ? 0 : t));
        if (!g->wrap[0])
            q->x = fmin(fmax(q->x, 0), g->width);
        if (!g->wrap[1])
            q->y = fmin(fmax(q->y, 0), g->height);
        return 1;
    }
    int near = 0;
    if (!g->wrap[0] && q->x < r)
        q->x = 0, near = 1;
    if (!g->wrap[0] && q->x > g->width - r)
        q->x = g->width, near = 1;
    if (!g->wrap[1] && q->y < r)
        q->y = 0, near = 1;
    if (!g->wrap[1] && q->y > g->height - r)
        q->y = g->height, near = 1;
    return near;
}

/* An end at p heading along dir stops at a border: where that border is
 * a seam of the surface's chart, the crack goes on across it (queued). */
static void onward(Sim *s, PeelVec2 p, PeelVec2 dir)
{
    PeelVec2 q, qd;
    if (!s->g->chart || !peel_chart_cross_seam(s->g->chart, p, dir, 1.5 * s->g->h, &q, &qd))
        return;
    if (peel_array_reserve(&s->onward, &s->cap_onward, s->n_onward + 1, sizeof *s->onward)) {
        s->oom = 1;
        return;
    }
    s->onward[s->n_onward++] = (Onward){q, qd, s->cur.length, s->cur.dr};
}

/* The paint breaks "as if the weakened paint layer suddenly broke" (4.5):
 * the energy of a new crack carries it this far (a share of D_r, so that
 * it is the same on any grid) before its ends test the stress against
 * S_c, so no crack is a stub unless it meets the border or another crack
 * first. */
#define MIN_RUN 0.35 /* of the relaxation distance D_r, at least two cells */

/* The length of path over which sim.inertia is the weight of the previous
 * direction, as a share of D_r (a sixth: about a cell of the shipped
 * scenes, where the paper's per-step reading and this one agree). */
#define INERTIA_LENGTH (1.0 / 6)

/* One propagation step of end e. With forced_dir the direction is given
 * and the stop test is skipped (the two halves of a new crack). */
static int step_end(Sim *s, int e, const PeelVec2 *forced_dir, double forced_len)
{
    Grow *c = &s->cur;
    GrowEnd *ge = &c->ends[e];
    PeelGrid *g = s->g;
    const PeelSimDef *def = s->def;
    double h = g->h;
    PeelVec2 p = gpt(c, end_index(c, e));
    PeelVec2 dir;
    double len;
    int best_dir = 0; /* the direction sample of largest sigma / S_c at p */
    const float *mt = peel_grid_metric_at(g, p);
    if (forced_dir) {
        dir = *forced_dir;
        len = forced_len;
    } else {
        double sig[PEEL_DIRS], sc[PEEL_DIRS], r[PEEL_DIRS];
        peel_grid_sample(g, PEEL_SIGMA, p, sig);
        peel_grid_sample(g, PEEL_SC, p, sc);
        for (int k = 0; k < PEEL_DIRS; k++) {
            r[k] = sig[k] / fmax(sc[k], 1e-12);
            if (r[k] > r[best_dir])
                best_dir = k;
        }
        double a = draw_direction(&s->rng, r, def->sharpness) + M_PI / 2;
        PeelVec2 cand = peel_v2(cos(a), sin(a));
        /* on a chart that stretches one way more than another, the stress
         * samples' directions and the mixing are the object's */
        PeelVec2 prev = mt ? peel_metric_to_object(mt, ge->dir) : ge->dir;
        if (peel_v2_dot(cand, prev) < 0)
            cand = peel_v2_scale(cand, -1);
        len = peel_rng_uniform(&s->rng, 0.5, 1.0) * h;
        /* the inertia holds per INERTIA_LENGTH of path, not per step, so a
         * crack is as straight on a fine grid as on a coarse one */
        double m = pow(def->inertia, len * (mt ? peel_metric_least(mt) : 1) / (INERTIA_LENGTH * c->dr));
        PeelVec2 mix = peel_v2_add(peel_v2_scale(prev, m), peel_v2_scale(cand, 1 - m));
        if (mt)
            mix = peel_metric_to_chart(mt, peel_v2_norm(mix));
        if (def->guidance > 0) {
            /* towards weaker paint, across the current direction; scaled
             * by h / S_c so the weight has no units */
            PeelVec2 gr = peel_v2_scale(peel_grid_gradient_sc(g, p),
                                        -h / fmax((sc[0] + sc[1] + sc[2] + sc[3]) / 4, 1e-12));
            PeelVec2 across = peel_v2_sub(gr, peel_v2_scale(ge->dir, peel_v2_dot(gr, ge->dir)));
            mix = peel_v2_add(mix, peel_v2_scale(across, def->guidance));
        }
        dir = peel_v2_norm(mix);
        if (peel_v2_len(dir) < 0.5)
            dir = ge->dir;
    }
    /* the direction mixed with the previous one, and where it fails the
     * stop test, the one across the largest ratio sigma / S_c (within 45
     * degrees of the way the crack runs): a crack stops only where the
     * direction the stress favours would not keep it above S_c either */
    PeelVec2 tries[2] = {dir, dir};
    int ntries = 1;
    if (!forced_dir) {
        double a = best_dir * M_PI / 4 + M_PI / 2;
        PeelVec2 alt[1] = {peel_v2(cos(a), sin(a))};
        if (mt)
            alt[0] = peel_metric_to_chart(mt, alt[0]);
        for (int i = 0; i < 1; i++) {
            if (peel_v2_dot(alt[i], ge->dir) < 0)
                alt[i] = peel_v2_scale(alt[i], -1);
            if (peel_v2_dot(alt[i], ge->dir) >= cos(M_PI / 4))
                tries[ntries++] = alt[i];
        }
    }
    PeelVec2 q = p;
    int boundary = 0;
    for (int i = 0; i < ntries; i++) {
        dir = tries[i];
        /* a step as long on the object whichever way it goes */
        q = peel_v2_add(p, peel_v2_scale(dir, mt ? len * peel_metric_least(mt) / peel_metric_stretch(mt, dir) : len));
        boundary = clip_to_border(g, p, &q);

        /* intersection with another crack: the first foreign cell met */
        HitCtx hc = {s, -1, 2};
        traverse(g, p, q, visit_hit, &hc);
        PeelVec2 self_at;
        double st = self_hit(s, e, p, q, &self_at);
        if (hc.hit_cell >= 0 && hc.hit_t <= st) {
            PeelVec2 entry = peel_v2_lerp(p, q, hc.hit_t);
            ge->active = 0;
            return join(s, e, g->cells[hc.hit_cell].crack, entry);
        }
        if (st <= 1) {
            if (add_segment(s, e, self_at))
                return -1;
            ge->active = 0;
            ge->end = (PeelEnd){PEEL_END_JUNCTION, c->id, self_at};
            s->st->junctions++;
            return 0;
        }
        /* a layer under intact paint: no crack runs in under it (grid.h,
         * peel_grid_shield), the end stops where it was; but a crack's
         * first step is made (no crack is a single point, which a later
         * crack could not join) */
        int qc = peel_grid_cell_at(g, q);
        if (qc >= 0 && peel_cell_shielded(&g->cells[qc]) && c->length > 0) {
            /* off a chart is the edge of the object: a border (or a seam) */
            int off = peel_grid_off_chart(g, qc);
            ge->active = 0;
            ge->end = (PeelEnd){off ? PEEL_END_BOUNDARY : PEEL_END_FREE, -1, p};
            if (off)
                onward(s, p, dir);
            return 0;
        }
        /* a crack, once broken, runs some way before it can stop */
        if (forced_dir || boundary || c->length < fmax(2 * h, MIN_RUN * c->dr))
            break;
        /* the stress across the crack at the new point against S_c */
        double sig[PEEL_DIRS], sc[PEEL_DIRS];
        peel_grid_sample(g, PEEL_SIGMA, q, sig);
        peel_grid_sample(g, PEEL_SC, q, sc);
        PeelVec2 dob = mt ? peel_metric_to_object(mt, dir) : dir;
        double across = atan2(dob.y, dob.x) + M_PI / 2;
        if (peel_dir_value(sig, across) >= peel_dir_value(sc, across))
            break;
        if (i + 1 == ntries) {
            ge->active = 0;
            ge->end = (PeelEnd){PEEL_END_FREE, -1, p};
            return 0;
        }
    }
    if (peel_v2_len(peel_v2_sub(q, p)) > 1e-9 * h && add_segment(s, e, q))
        return -1;
    ge->dir = dir;
    if (boundary) {
        ge->active = 0;
        ge->end = (PeelEnd){PEEL_END_BOUNDARY, -1, q};
        onward(s, q, dir);
    } else if (++ge->steps >= def->max_steps) {
        ge->active = 0;
        ge->end = (PeelEnd){PEEL_END_FREE, -1, q};
    }
    return 0;
}

/* A free tip relaxes the paint beyond it too (docs/model.md, "Tips"). The
 * flanks' marches run square to the crack and stop at the tip's normal, so
 * the paint beyond a tip kept the whole stress across the crack right up
 * to that line, and a younger crack drawn there met the tip end on. A fan
 * of marches over the half disc beyond the tip, as long and with the same
 * fall-off as the flanks', releases the stress across the crack (along
 * the last segment's normal) in the cells neither flank reached: the
 * crack's stress shadow rounded at its tips. No paint comes loose there. */
static void relax_tips(Sim *s)
{
    Grow *c = &s->cur;
    int F = n_front(c), B = n_back(c);
    if (F + B < 1)
        return;
    for (int e = 0; e < 2; e++) {
        if (c->ends[e].end.kind != PEEL_END_FREE)
            continue;
        int i = e == 0 ? -F : B, j = e == 0 ? -F + 1 : B - 1;
        PeelVec2 tip = gpt(c, i), t = peel_grid_delta(s->g, gpt(c, j), tip);
        int cell = peel_grid_cell_at(s->g, tip);
        if (cell < 0 || peel_v2_len(t) <= 0)
            continue;
        t = peel_v2_norm(t);
        const float *mt = peel_grid_metric(s->g, cell);
        s->tip_normal = mt ? peel_metric_normal(mt, peel_v2_left(t)) : peel_v2_left(t);
        /* marches no further apart than h/2 at the end of the whole reach
         * (which they run to through loose paint); spaced for two D_r, as
         * the flanks' fan is, they left gaps that cost the flat panel
         * closed cells (0.66 of its crack length closing one, not 0.70) */
        double reach = s->def->relax_reach * s->g->cells[cell].dr;
        int m = (int)ceil(M_PI * reach / (s->g->h * 0.5));
        for (int k = 0; k < m; k++) {
            double a = M_PI * ((k + 0.5) / m - 0.5);
            PeelVec2 r = peel_v2(t.x * cos(a) - t.y * sin(a), t.x * sin(a) + t.y * cos(a));
            march(s, PASS_APPLY, TIP_SIDE, tip, r, NULL);
        }
    }
}

/* Moves the grown crack into the network with its final widths. */
static int finish_crack(Sim *s)
{
    Grow *c = &s->cur;
    release_pending(s, 1);
    relax_tips(s);
    for (int i = 0; i < s->n_fresh; i++) {
        s->g->cells[s->fresh[i]].detached = 1;
        s->g->owner[s->fresh[i]] = c->id; /* its peel is this crack's */
    }
    s->n_fresh = 0;
    int F = n_front(c), B = n_back(c), n = F + B + 1;
    PeelCrack k;
    memset(&k, 0, sizeof k);
    k.n = n;
    k.pts = malloc(sizeof *k.pts * (size_t)n);
    k.segs = calloc((size_t)(n > 1 ? n - 1 : 1), sizeof *k.segs);
    k.split = calloc((size_t)n, 1);
    if (!k.pts || !k.segs || !k.split) {
        free(k.pts);
        free(k.segs);
        free(k.split);
        return s->oom = 1, -1;
    }
    for (int i = -F; i <= B; i++)
        k.pts[i + F] = gpt(c, i);
    for (int i = -F; i < B; i++) {
        GrowSeg *gs = gseg(c, i);
        for (int side = 0; side < 2; side++)
            k.segs[i + F].wc[side] = side_opening(s->def, gs, side);
    }
    k.ends[0] = c->ends[0].end;
    k.ends[1] = c->ends[1].end;
    /* the connecting segments of a junction end take the opening of the
     * crack's last own segment there */
    for (int e = 0; e < 2; e++) {
        int nc = c->ends[e].connectors, own = e == 0 ? nc : n - 2 - nc;
        if (nc <= 0 || own < 0 || own > n - 2)
            continue;
        /* the last own segment lies beside the met crack, whose cells stop
         * its marches on that side: the one before it counts too */
        PeelSeg w = k.segs[own];
        int prev = e == 0 ? own + 1 : own - 1;
        int first_own = c->ends[0].connectors, last_own = n - 2 - c->ends[1].connectors;
        if (prev >= first_own && prev <= last_own)
            for (int sd = 0; sd < 2; sd++)
                w.wc[sd] = fmax(w.wc[sd], k.segs[prev].wc[sd]);
        for (int j = 0; j < nc; j++)
            k.segs[e == 0 ? j : n - 2 - j] = w;
        k.segs[own] = w;
    }
    /* two passes for the crack width */
    peel_widths_smooth(k.segs, k.n - 1, PEEL_WIDTH_CRACK, 2);
    /* a self-junction splits the crack where it meets itself (unless it
     * met a vertex), as a junction with another crack does */
    for (int e = 0; e < 2; e++) {
        if (k.ends[e].kind != PEEL_END_JUNCTION || k.ends[e].joins != c->id)
            continue;
        int best = -1;
        double bt = 0, bd = 1e300;
        for (int i = 0; i + 1 < k.n; i++) {
            if ((e == 0 && i == 0) || (e == 1 && i == k.n - 2))
                continue; /* the segment that ends there */
            double tt, d = peel_seg_dist(k.ends[e].at, k.pts[i], k.pts[i + 1], &tt);
            if (d < bd)
                bd = d, best = i, bt = tt;
        }
        if (best < 0)
            continue;
        if (bt > 1e-6 && bt < 1 - 1e-6 && peel_crack_split(&k, best, bt) < 0) {
            free(k.pts);
            free(k.segs);
            free(k.split);
            return s->oom = 1, -1;
        }
    }
    if (peel_network_add(s->net, &k)) {
        free(k.pts);
        free(k.segs);
        free(k.split);
        return s->oom = 1, -1;
    }
    s->st->cracks++;
    return 0;
}

/* A crack begun at p0 in cell: its id, fresh marks for both its sides,
 * its one point, its path so far (length) and its D_r. */
static void begin_crack(Sim *s, int cell, PeelVec2 p0, double dr, double length)
{
    Grow *c = &s->cur;
    c->id = s->net->n;
    s->stamp += 3;
    c->np[0] = c->np[1] = 1;
    c->length = length;
    c->dr = dr;
    memset(c->ends, 0, sizeof c->ends);
    c->pt[0][0] = c->pt[1][0] = p0;
    s->g->cells[cell].crack = c->id;
    peel_grid_touch(s->g, cell);
}

/* Grows the begun crack: each active end's first step along its direction
 * (half a step each way for a new crack), then every active end until it
 * stops (Figure 2); then into the network. */
static int grow_crack(Sim *s)
{
    Grow *c = &s->cur;
    double len = peel_rng_uniform(&s->rng, 0.5, 1.0) * s->g->h;
    for (int e = 1; e >= 0; e--) {
        if (!c->ends[e].active)
            continue;
        PeelVec2 de = c->ends[e].dir;
        if (step_end(s, e, &de, len * 0.5))
            return -1;
    }
    release_pending(s, 0);
    /* propagate until extinction of movement (Figure 2) */
    while (c->ends[0].active || c->ends[1].active) {
        for (int e = 1; e >= 0; e--) {
            if (!c->ends[e].active)
                continue;
            if (step_end(s, e, NULL, 0))
                return -1;
            release_pending(s, 0);
        }
    }
    return finish_crack(s);
}

static int new_crack(Sim *s, int cell)
{
    PeelGrid *g = s->g;
    double h = g->h;
    PeelVec2 base = peel_v2((cell % g->nx) * h, (cell / g->nx) * h);
    PeelVec2 p0 = peel_v2(fmin(base.x + peel_rng_unit(&s->rng) * h, g->width),
                          fmin(base.y + peel_rng_unit(&s->rng) * h, g->height));
    begin_crack(s, cell, p0, g->cells[cell].dr, 0);
    double r[PEEL_DIRS];
    for (int k = 0; k < PEEL_DIRS; k++)
        r[k] = g->cells[cell].sigma[k] / peel_cell_sb(g, &g->cells[cell], k);
    /* the crack runs perpendicular to the direction of maximal ratio */
    double a = draw_direction(&s->rng, r, s->def->sharpness) + M_PI / 2;
    PeelVec2 d = peel_v2(cos(a), sin(a));
    const float *mt = peel_grid_metric(g, cell);
    if (mt) /* the stress samples' directions are the object's */
        d = peel_metric_to_chart(mt, d);
    s->cur.ends[1] = (GrowEnd){1, 0, 0, d, {PEEL_END_FREE, -1, p0}};
    s->cur.ends[0] = (GrowEnd){1, 0, 0, peel_v2_scale(d, -1), {PEEL_END_FREE, -1, p0}};
    return grow_crack(s);
}

/* The rest of a crack across a seam: from o.p along o.dir, one end only
 * (the other is at the seam, a boundary end), grown as a new crack is, the
 * path's length carried on (no fresh run before it may stop). Nothing is
 * grown where the other side has a crack already. */
static int onward_crack(Sim *s, Onward o)
{
    PeelGrid *g = s->g;
    /* the seam's own cells may lie off the chart (their centres outside
     * it): in along the way the crack goes to the first cell on it */
    int cell = peel_grid_cell_at(g, o.p);
    for (int k = 0; k < 4 && cell >= 0 && peel_grid_off_chart(g, cell); k++)
        cell = peel_grid_cell_at(g, o.p = peel_v2_add(o.p, peel_v2_scale(o.dir, 0.5 * g->h)));
    if (cell < 0 || g->cells[cell].crack != PEEL_NO_CRACK || peel_cell_shielded(&g->cells[cell]))
        return 0;
    begin_crack(s, cell, o.p, o.dr, o.length);
    s->cur.ends[1] = (GrowEnd){1, 0, 0, o.dir, {PEEL_END_FREE, -1, o.p}};
    s->cur.ends[0] = (GrowEnd){0, 0, 0, peel_v2_scale(o.dir, -1), {PEEL_END_BOUNDARY, -1, o.p}};
    return grow_crack(s);
}

static void sim_free(Sim *s)
{
    for (int e = 0; e < 2; e++) {
        free(s->cur.pt[e]);
        free(s->cur.seg[e]);
    }
    free(s->pend);
    free(s->fresh);
    free(s->pre);
    free(s->edge);
    free(s->onward);
    peel_network_free(&s->own_net);
}

int peel_sim_create(PeelGrid *grid, const PeelSimDef *def, long long seed, PeelSim **out,
                    PeelError *err)
{
    PeelSim *ps = calloc(1, sizeof *ps);
    *out = NULL;
    if (!ps) {
        peel_error_set(err, NULL, 0, "out of memory for the simulation");
        return -1;
    }
    Sim *s = &ps->s;
    s->g = grid;
    s->def = def;
    /* the border is a free edge, as a crack is: no birth within
     * BORDER_HALO of it. Within one cell only, the finer the grid the
     * nearer the border cracks were born: on the flat panel 6 within 10 mm
     * of it at h against 39 at h/4, most of them short cracks running into
     * the border */
    for (int ci = 0; ci < grid->nx * grid->ny; ci++) {
        PeelVec2 q = peel_grid_cell_centre(grid, ci);
        double halo = fmax(grid->h, BORDER_HALO * grid->cells[ci].dr);
        for (int axis = 0; axis < 2; axis++)
            for (int hi = 0; hi < 2; hi++) {
                double x = axis ? q.y : q.x, size = axis ? grid->height : grid->width;
                double d = hi ? size - x : x;
                if (d >= halo)
                    continue;
                /* where the surface goes on round (a wrapped axis, a
                 * chart's seam), one cell, as before: the paint there is
                 * no edge */
                PeelVec2 e = axis ? peel_v2(q.x, hi ? size : 0) : peel_v2(hi ? size : 0, q.y), qq, qd;
                PeelVec2 out = axis ? peel_v2(0, hi ? 1 : -1) : peel_v2(hi ? 1 : -1, 0);
                int round = grid->wrap[axis] ||
                            (grid->chart && peel_chart_cross_seam(grid->chart, e, out, 1.5 * grid->h, &qq, &qd));
                if (d < (round ? grid->h : halo))
                    grid->cells[ci].no_birth = 1;
            }
    }
    s->net = &s->own_net;
    s->st = &s->own_st;
    s->pre = malloc(sizeof *s->pre * PEEL_DIRS * (size_t)grid->nx * (size_t)grid->ny);
    if (!s->pre) {
        free(ps);
        peel_error_set(err, NULL, 0, "out of memory for the simulation");
        return -1;
    }
    peel_rng_seed(&s->rng, (uint64_t)seed);
    for (int e = 0; e < 2; e++) {
        s->cur.cap[e] = 64;
        s->cur.pt[e] = malloc(sizeof(PeelVec2) * 64);
        s->cur.seg[e] = malloc(sizeof(GrowSeg) * 64);
        if (!s->cur.pt[e] || !s->cur.seg[e]) {
            sim_free(s);
            free(ps);
            peel_error_set(err, NULL, 0, "out of memory for the simulation");
            return -1;
        }
    }
    *out = ps;
    return 0;
}

/* Time (model.md, "Time"): at age a the stress has risen to L(a) of its
 * final value, L running from L(0), where the first crack appears, to 1;
 * a cell cracks once its ratio at full stress r has r L(a) > 1. The paper's
 * loop makes cracks in falling order of r, so the cracks of age a are a
 * prefix of those of any later age. The crack budget is spread over the
 * age: at most a max_cracks cracks by age a, so a capped run grows until
 * its end instead of spending the budget early and standing still. */
static double load(const Sim *s, double age)
{
    return age >= 1 || s->load0 <= 0 ? 1 : s->load0 + fmax(age, 0) * (1 - s->load0);
}

static int may_crack(const Sim *s, double r, double age)
{
    if (age >= 1)
        return r > 1;
    if (s->net->n >= (int)floor(age * s->def->max_cracks + 1e-9))
        return 0;
    return r * load(s, age) > 1;
}

double peel_sim_load(const PeelSim *ps, double age) { return load(&ps->s, age); }
double peel_sim_age(const PeelSim *ps) { return ps->s.born; }
double peel_sim_first_ratio(const PeelSim *ps) { return ps->s.ratio0; }

int peel_sim_step(PeelSim *ps, int max_new, double age, PeelError *err)
{
    Sim *s = &ps->s;
    for (int made = 0; !s->done && !s->oom && (max_new <= 0 || made < max_new); made++) {
        int cell;
        double r = s->net->n < s->def->max_cracks ? peel_grid_max_ratio(s->g, &cell) : -1;
        if (s->net->n == 0 && s->ratio0 == 0)
            s->ratio0 = r;
        if (r <= 1 || cell < 0) {
            s->done = 1; /* nothing is left to crack (4.2), or the cap is reached */
            break;
        }
        if (s->net->n == 0 && s->load0 == 0)
            s->load0 = 1 / r;
        if (!may_crack(s, r, age))
            return 1; /* this age is reached */
        /* the earliest age this crack may appear at, by both clocks */
        double by_load = s->load0 < 1 ? (1 / r - s->load0) / (1 - s->load0) : 0;
        double by_count = s->def->max_cracks > 0 ? (double)(s->net->n + 1) / s->def->max_cracks : 0;
        s->born = fmin(1, fmax(s->born, fmax(by_load, by_count)));
        new_crack(s, cell);
        /* and its rest across any seam it met, first in first out (a
         * rest may meet another seam); at most a crack's worth of them */
        for (int k = 0; k < s->n_onward && k < 64 && !s->oom && s->net->n < s->def->max_cracks; k++)
            onward_crack(s, s->onward[k]);
        s->n_onward = 0;
    }
    if (s->oom) {
        peel_error_set(err, NULL, 0, "out of memory during the simulation");
        return -1;
    }
    return s->done;
}

const PeelNetwork *peel_sim_network(const PeelSim *ps) { return &ps->s.own_net; }
int peel_sim_done(const PeelSim *ps) { return ps->s.done; }

void peel_sim_take_network(PeelSim *ps, PeelNetwork *out)
{
    *out = ps->s.own_net;
    peel_network_init(&ps->s.own_net);
}

PeelSimStats peel_sim_stats(const PeelSim *ps)
{
    PeelSimStats st = ps->s.own_st;
    st.detached_cells = peel_grid_detached_cells(ps->s.g);
    st.segments = peel_network_segments(&ps->s.own_net);
    return st;
}

void peel_sim_destroy(PeelSim *ps)
{
    if (!ps)
        return;
    sim_free(&ps->s);
    free(ps);
}

