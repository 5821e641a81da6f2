/* Relaxation (4.3) and adhesion (4.4): the marches along both sides of
 * each new segment release the stress across the crack, record the
 * deformation that makes its opening, and loosen the paint whose shear
 * exceeds its adhesion; the fan beyond a free tip rounds the crack's
 * stress shadow there. */
#include "model/sim_impl.h"

#include <string.h>

#include "core/alloc.h"
#include "shape/chart.h"

/* Left bisector at P(i) of the growing crack. */
static PeelVec2 grow_bisector(const Grow *c, int i)
{
    PeelVec2 prev = i > -n_front(c) ? gpt(c, i - 1) : peel_v2(0, 0);
    PeelVec2 next = i < n_back(c) ? gpt(c, i + 1) : peel_v2(0, 0);
    return peel_bisector(i > -n_front(c) ? &prev : NULL, gpt(c, i), i < n_back(c) ? &next : NULL);
}

/* A cell detached by the growing crack (with no memory for the list, at
 * once by a finished one). */
static void mark_fresh(Sim *s, int cell)
{
    PeelCell *c = &s->g->cells[cell];
    if (c->detached != PEEL_CELL_ATTACHED)
        return;
    if (peel_array_reserve(&s->fresh, &s->cap_fresh, s->n_fresh + 1, sizeof *s->fresh)) {
        s->oom = 1;
        c->detached = PEEL_CELL_DETACHED;
        return;
    }
    c->detached = PEEL_CELL_DETACHING;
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
    if (shear > 0 && c->detached == PEEL_CELL_ATTACHED && shears_off(c, d, shear))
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
 * so those are kept unrelaxed until the end has moved on or stopped
 * (relaxed, they would stop the crack; docs/model.md, "Relaxation"). */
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
 * half of it loose (docs/model.md, "Adhesion"). */
#define LOOSE_NULL 0.5

/* The march side of the fan beyond a free tip (relax_tips): it releases
 * the stress across the crack, in cells neither flank's marches reached,
 * and detaches no paint. */
#define TIP_SIDE 2

/* One march's fixed part: its pass and side, where it starts and the unit
 * way it runs, the direction it releases, D_r along it, and the part of
 * its loose strip the apply pass treats as of null size. */
typedef struct {
    int pass, side;
    PeelVec2 q, r;
    Dir dir;
    double dr;
    double strip;
    int across; /* seams crossed so far (march_cross) */
    double cut; /* where along it the first seam was crossed (HUGE_VAL: none) */
} March;

/* The release direction and D_r of march m, and how far it reaches; 0
 * when it starts off the surface. */
static int march_begin(const Sim *s, March *m, double *reach)
{
    const PeelGrid *g = s->g;
    int start = peel_grid_cell_at(g, m->q);
    if (start < 0)
        return 0;
    double dr = g->cells[start].dr;
    /* on a chart that stretches one way more than another (grid_impl.h):
     * the stress released along the way r runs on the object, and D_r
     * shorter on the chart where a chart length is longer there */
    const float *mt = peel_grid_metric(g, start);
    PeelVec2 ro = mt ? peel_metric_to_object(mt, m->r) : m->r;
    if (m->side == TIP_SIDE) /* the stress across the crack, not along r */
        ro = mt ? peel_metric_to_object(mt, s->tip_normal) : s->tip_normal;
    m->dir = dir_from(ro, atan2(ro.y, ro.x));
    if (mt)
        dr /= peel_metric_stretch(mt, m->r);
    m->dr = dr;
    *reach = s->def->relax_reach * dr;
    return 1;
}

/* The apply pass's release of cell ci, met gd along march m (run: the
 * distance so far through paint not detached before this crack). The
 * release is the cell's mean: the fall-off at the middle of the cell's
 * part on this side of the march's start, less the paint of null size
 * before it; the adhesion test takes the shear at the cell's near edge,
 * where the march met it (a cell detaches when its paint does anywhere,
 * 4.4). A cell near an active end drives its next step: it is released
 * once the end has moved on or stopped. -1: no memory. */
static int march_release(Sim *s, const March *m, int ci, double gd, double run, double shear)
{
    PeelGrid *g = s->g;
    double h = g->h;
    double tc = peel_v2_dot(peel_grid_delta(g, m->q, peel_grid_cell_centre(g, ci)), m->r);
    double half = 0.5 * h * (fabs(m->r.x) + fabs(m->r.y));
    double lo = fmax(0, tc - half), hi = tc + half;
    double falloff = fmax(0, 1 - fmax(0, 0.5 * (lo + hi) - (gd - run) - m->strip) / m->dr);
    if (near_active_end(s, peel_grid_cell_centre(g, ci))) {
        if (peel_array_reserve(&s->pend, &s->cap_pend, s->n_pend + 1, sizeof *s->pend))
            return -1;
        s->pend[s->n_pend++] = (Pending){ci, falloff, shear, m->dir.angle};
    } else
        apply_release(s, ci, &m->dir, falloff, shear);
    return 0;
}

/* March m meets cell ci, gd along it, at effective distance d: once per
 * crack side, the tentative pass loosens the paint the release would
 * shear off, the apply pass releases the cell. -1: no memory. */
static int march_meet(Sim *s, const March *m, int ci, double gd, double d, double run)
{
    PeelGrid *g = s->g;
    PeelCell *c = &g->cells[ci];
    uint32_t *seen = m->pass == PASS_TENTATIVE ? &c->probe : &c->stamp;
    uint32_t mark = m->pass == PASS_TENTATIVE ? s->probe : s->stamp + (uint32_t)m->side;
    /* the fan beyond a tip passes cells either side (or the fan) relaxed:
     * this crack's marks are stamp ... stamp + 2 */
    if (!(m->side == TIP_SIDE ? (uint32_t)(*seen - s->stamp) > TIP_SIDE : *seen != mark))
        return 0;
    if (m->pass == PASS_APPLY && !s->cur.fine && c->detached != PEEL_CELL_DETACHED &&
        (uint32_t)(c->stamp - s->stamp) > TIP_SIDE)
        /* first met by this crack: nothing of it loose yet (an older
         * crack's march may have found it loose but left it on) */
        for (int sd = 0; sd < 2; sd++)
            g->loose[2 * (size_t)ci + sd] = 0, g->nloose[2 * (size_t)ci + sd] = 0;
    *seen = mark;
    /* the paint is one film across a seam: it comes loose there too */
    double shear = 1 - d / m->dr;
    if (m->pass == PASS_TENTATIVE) {
        if (c->detached == PEEL_CELL_ATTACHED && !s->cur.fine && shears_off(c, &m->dir, shear))
            mark_fresh(s, ci);
        return 0;
    }
    if (m->side != TIP_SIDE)
        memcpy(&s->pre[(size_t)ci * PEEL_DIRS], c->sigma, sizeof c->sigma);
    /* the fan beyond a tip detaches no paint */
    return march_release(s, m, ci, gd, run, m->side == TIP_SIDE || s->cur.fine ? 0 : shear);
}

/* The loose strip's edge found by the apply pass of march m, into the
 * cells of the strip: each side of a cell keeps the mean over the march
 * samples that found it loose (the mean: the furthest would grow with the
 * number of marches over a cell, so with the cell size). Only the cells
 * before the first seam it crossed: the adhesion widths are measured from
 * the crack on its own side (peel_grid_attached_distance stops at the
 * seam), and the straight way on past it is no longer the march's. */
static void march_record_edge(PeelGrid *g, const March *m, double loose)
{
    double step = g->h * 0.5, upto = fmin(loose, m->cut);
    for (double gd = 0; gd < upto; gd += step) {
        int ci = peel_grid_cell_at(g, peel_v2_add(m->q, peel_v2_scale(m->r, gd)));
        if (ci < 0)
            break;
        size_t at = 2 * (size_t)ci + (size_t)m->side;
        if (g->nloose[at] < UINT8_MAX) {
            g->nloose[at]++;
            g->loose[at] = (float)(g->loose[at] + (loose - g->loose[at]) / g->nloose[at]);
        }
    }
}

/* The march crosses a seam of the chart (docs/model.md, "Seams"): the
 * paint is one film there, so the stress a crack releases is released,
 * and the paint it shears off loosened, on the other side too. Its sample gd along it lies off the chart (off the
 * rectangle, or in a cell off the chart) and the one before, within 1.5
 * cells of a seam, heads out across it: the march goes on from the
 * matching point of the other edge (taken as met half a step back, where
 * the samples leave the chart), its way and the direction it releases
 * turned as the seam turns them, so that gd still counts its length.
 * from: the cell of the sample before. At most two seams a march (a
 * cube's corner). Returns 1 when it crossed (m->q, m->r moved). */
static int march_cross(const Sim *s, March *m, int from, double gd, double step)
{
    const PeelGrid *g = s->g;
    PeelVec2 q2, r2;
    PeelVec2 last = peel_v2_add(m->q, peel_v2_scale(m->r, gd - step));
    if (m->across >= 2)
        return 0;
    /* most cells have no seam near: asked once a cell (a seam within
     * 1.5 cells of a point of it lies within 2.25 of its centre, and one
     * of the four axis ways heads out across it) */
    unsigned char *near = &s->seam_near[from];
    if (!*near) {
        PeelVec2 c = peel_grid_cell_centre(g, from), ax[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        *near = 1;
        for (int k = 0; k < 4 && *near == 1; k++)
            if (peel_chart_cross_seam(g->chart, c, ax[k], 2.25 * g->h, &q2, &r2))
                *near = 2;
    }
    if (*near == 1 || !peel_chart_cross_seam(g->chart, last, m->r, 1.5 * g->h, &q2, &r2))
        return 0;
    /* the turn of the way on the object, given to the released direction */
    const float *mt = peel_grid_metric_at(g, last), *mt2 = peel_grid_metric_at(g, q2);
    PeelVec2 ro = mt ? peel_metric_to_object(mt, m->r) : m->r, ro2 = mt2 ? peel_metric_to_object(mt2, r2) : r2;
    double turn = atan2(ro.x * ro2.y - ro.y * ro2.x, peel_v2_dot(ro, ro2));
    m->dir = dir_of(m->dir.angle + turn);
    double gx = fmax(0, gd - 0.5 * step);
    m->q = peel_v2_sub(q2, peel_v2_scale(r2, gx));
    m->r = r2;
    if (!m->across++)
        m->cut = gx;
    return 1;
}

/* One march from q along r (unit). The effective distance d grows only
 * through attached cells; each cell is released once per crack side, and
 * the march returns the deformation integrated along it (the stress each
 * cell had before this side released it; the tentative pass and the fan
 * beyond a tip return 0).
 *
 * Adhesion is found finer than a cell. In the tentative pass nothing
 * changes but the cells this release detaches (by this crack: not yet of
 * null size), and *edge is set to where along the march the paint stops
 * coming loose: the distance at which the shear, falling off linearly,
 * drops to what the cell's adhesion holds. The apply pass then treats
 * that loose strip as of null size over LOOSE_NULL of its width (loose
 * paint holds no stress), so the linear fall-off moves further out where
 * adhesion is lost; it finds the strip's edge again so, and gives it to
 * the loose cells (grid_impl.h): the adhesion widths W_a are measured to
 * it (peel_grid_attached_distance). */
static double march(Sim *s, int pass, int side, PeelVec2 q, PeelVec2 r, double *edge)
{
    PeelGrid *g = s->g;
    double h = g->h, step = h * 0.5, sum = 0, reach;
    March m = {.pass = pass, .side = side, .q = q, .r = r, .cut = HUGE_VAL};
    if (!march_begin(s, &m, &reach))
        return 0;
    /* run: the distance through paint not detached before this crack; the
     * apply pass's d leaves out the loose strip the tentative pass found */
    double run = 0, loose = 0;
    m.strip = pass == PASS_APPLY && side != TIP_SIDE ? LOOSE_NULL * *edge : 0;
    int open = side != TIP_SIDE; /* still in the loose strip */
    /* from: the cell of the sample before, when it was on the chart */
    int seams = s->seam_near != NULL, from = -1;
    for (double gd = 0; gd <= reach; gd += step) {
        int ci = peel_grid_cell_at(g, peel_v2_add(m.q, peel_v2_scale(m.r, gd)));
        if (seams) {
            int off = ci < 0 || peel_grid_off_chart(g, ci);
            if (off && from >= 0 && march_cross(s, &m, from, gd, step)) {
                ci = peel_grid_cell_at(g, peel_v2_add(m.q, peel_v2_scale(m.r, gd)));
                off = ci < 0 || peel_grid_off_chart(g, ci);
            }
            from = off ? -1 : ci;
        }
        if (ci < 0)
            break;
        PeelCell *c = &g->cells[ci];
        if (c->crack != PEEL_NO_CRACK && c->crack != s->cur.id)
            break; /* stress does not pass across another crack */
        if (c->crack == s->cur.id && gd > 1.5 * h)
            break; /* nor across a far part of this one */
        double d = fmax(0, run - m.strip);
        if (d >= m.dr)
            break;
        int was_detached = c->detached == PEEL_CELL_DETACHED; /* by an older crack */
        if (march_meet(s, &m, ci, gd, d, run))
            return s->oom = 1, 0;
        if (open) {
            /* the paint here is loose while the shear exceeds what it
             * holds: up to d = D_r (1 - limit), inside this step */
            const float *sg = pass == PASS_APPLY ? &s->pre[(size_t)ci * PEEL_DIRS] : c->sigma;
            double upto = m.dr * (1 - shear_limit(sg, c->sa, &m.dir)) - d;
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
            sum += stress_of(&s->pre[(size_t)ci * PEEL_DIRS], &m.dir) * fmax(0, 1 - x / m.dr) * w;
        }
        if (!was_detached)
            run += step;
    }
    if (side == TIP_SIDE)
        return sum;
    if (pass == PASS_TENTATIVE)
        *edge = loose;
    else {
        /* recorded along the march's first leg, before any seam */
        m.q = q, m.r = r;
        march_record_edge(g, &m, loose);
    }
    return sum;
}

/* Relaxes both sides of segment k of the growing crack. */
void peel_sim_relax_segment(Sim *s, int k)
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
void peel_sim_release_pending(Sim *s, int all)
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

/* A free tip relaxes the paint beyond it too (docs/model.md, "Tips"). The
 * flanks' marches run square to the crack and stop at the tip's normal:
 * alone, they would leave the paint beyond a tip the whole stress across
 * the crack right up to that line, and a younger crack drawn there would
 * meet the tip end on. A fan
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
        /* marches no further apart than h/2 at the end of the whole reach,
         * which they run to through loose paint: no cell between two keeps
         * its stress */
        double reach = s->def->relax_reach * s->g->cells[cell].dr;
        int m = (int)ceil(M_PI * reach / (s->g->h * 0.5));
        for (int k = 0; k < m; k++) {
            double a = M_PI * ((k + 0.5) / m - 0.5);
            PeelVec2 r = peel_v2(t.x * cos(a) - t.y * sin(a), t.x * sin(a) + t.y * cos(a));
            march(s, PASS_APPLY, TIP_SIDE, tip, r, NULL);
        }
    }
}

/* The growing crack has stopped: what is left of its relaxation. */
void peel_sim_relax_done(Sim *s)
{
    peel_sim_release_pending(s, 1);
    relax_tips(s);
    for (int i = 0; i < s->n_fresh; i++) {
        s->g->cells[s->fresh[i]].detached = PEEL_CELL_DETACHED;
        s->g->owner[s->fresh[i]] = s->cur.id; /* its peel is this crack's */
    }
    s->n_fresh = 0;
}
