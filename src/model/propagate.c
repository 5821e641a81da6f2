/* Propagation (4.2): a new crack where the stress-to-break-strength ratio
 * is highest, its direction drawn from the stress, both ends stepped until
 * each has stopped (free, boundary or junction); then into the network
 * with its final widths. A crack that meets a chart's seam goes on across
 * it as a crack of its own. */
#include "model/sim_impl.h"

#include <stdlib.h>
#include <string.h>

#include "shape/chart.h"
#include "core/alloc.h"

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
            /* whole powers by multiplying: pow() is slow on this path */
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
    s->onward[s->n_onward++] = (Onward){q, qd, s->cur.length, s->cur.dr, s->cur.sc_scale, s->cur.fine};
}

/* The paint breaks "as if the weakened paint layer suddenly broke" (4.5):
 * the energy of a new crack carries it this far (a share of D_r, so that
 * it is the same on any grid) before its ends test the stress against
 * S_c, so no crack is a stub unless it meets the border or another crack
 * first. */
#define MIN_RUN 0.35 /* of the relaxation distance D_r, at least two cells */

/* The length of path over which sim.inertia is the weight of the previous
 * direction, as a share of D_r, so that it holds per length, not per step
 * (docs/model.md, "Propagation"). */
#define INERTIA_LENGTH (1.0 / 6)

/* The direction and length of a free step of end ge from p (4.2): a
 * direction drawn from the ratios sigma / S_c there, mixed with the
 * previous one by the inertia and bent towards weaker paint by the
 * guidance. *best_dir: the direction sample of largest ratio at p. */
static PeelVec2 draw_step(Sim *s, const GrowEnd *ge, PeelVec2 p, const float *mt, double *len, int *best_dir)
{
    PeelGrid *g = s->g;
    const PeelSimDef *def = s->def;
    double h = g->h;
    double sig[PEEL_DIRS], sc[PEEL_DIRS], r[PEEL_DIRS];
    peel_grid_sample(g, PEEL_SIGMA, p, sig);
    peel_grid_sample(g, PEEL_SC, p, sc);
    /* a hairline's S_c has its grain (cross.c, holds_above_sc): it runs
     * across the paint's weak direction more than the load alone says */
    double grain = s->cur.fine ? def->fine_grain : 0;
    for (int k = 0; k < PEEL_DIRS; k++) {
        r[k] = sig[k] / fmax(sc[k] * peel_fine_grain(sc, sc[k], grain), 1e-12);
        /* a cross-crack is driven by the stress along its parent: the
         * samples more than 45 degrees off it do not steer it */
        if (s->cur.cross && fabs(remainder(k * M_PI / 4 - s->cur.drive, M_PI)) >= M_PI / 4)
            r[k] = 0;
        if (r[k] > r[*best_dir])
            *best_dir = k;
    }
    double a = draw_direction(&s->rng, r, def->sharpness) + M_PI / 2;
    PeelVec2 cand = peel_v2(cos(a), sin(a));
    /* on a chart that stretches one way more than another, the stress
     * samples' directions and the mixing are the object's */
    PeelVec2 prev = mt ? peel_metric_to_object(mt, ge->dir) : ge->dir;
    if (peel_v2_dot(cand, prev) < 0)
        cand = peel_v2_scale(cand, -1);
    *len = peel_rng_uniform(&s->rng, 0.5, 1.0) * h;
    /* the inertia holds per INERTIA_LENGTH of path, not per step, so a
     * crack is as straight on a fine grid as on a coarse one */
    double m = pow(def->inertia, *len * (mt ? peel_metric_least(mt) : 1) / (INERTIA_LENGTH * s->cur.dr));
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
    PeelVec2 dir = peel_v2_norm(mix);
    if (peel_v2_len(dir) < 0.5)
        dir = ge->dir;
    return dir;
}

/* The directions a free step tries, into tries: the drawn one, and where
 * it fails the stop test, the one across the largest ratio sigma / S_c
 * (when within 45 degrees of the way the crack runs): a crack stops only
 * where the direction the stress favours would not keep it above S_c
 * either. Returns how many. */
static int step_tries(const GrowEnd *ge, PeelVec2 dir, int best_dir, const float *mt, PeelVec2 tries[2])
{
    int ntries = 0;
    tries[ntries++] = dir;
    double a = best_dir * M_PI / 4 + M_PI / 2;
    PeelVec2 alt = peel_v2(cos(a), sin(a));
    if (mt)
        alt = peel_metric_to_chart(mt, alt);
    if (peel_v2_dot(alt, ge->dir) < 0)
        alt = peel_v2_scale(alt, -1);
    if (peel_v2_dot(alt, ge->dir) >= cos(M_PI / 4))
        tries[ntries++] = alt;
    return ntries;
}

/* Whether the step p->q of end e meets another crack (first) or the
 * crack itself: the end then stops there as a junction, *rc 0 or -1 (no
 * memory). */
static int step_meets(Sim *s, int e, PeelVec2 p, PeelVec2 q, int *rc)
{
    GrowEnd *ge = &s->cur.ends[e];
    double hit_t;
    int hit = peel_sim_first_hit(s, p, q, &hit_t);
    PeelVec2 self_at;
    double st = peel_sim_self_hit(s, e, p, q, &self_at);
    if (hit >= 0 && hit_t <= st) {
        PeelVec2 entry = peel_v2_lerp(p, q, hit_t);
        ge->active = 0; /* before the join's segments relax: no end to spare */
        *rc = peel_sim_join(s, e, s->g->cells[hit].crack, entry);
        return 1;
    }
    if (st <= 1) {
        if (peel_sim_add_segment(s, e, self_at))
            return *rc = -1, 1;
        ge->active = 0;
        ge->end = (PeelEnd){PEEL_END_JUNCTION, s->cur.id, self_at};
        s->st->junctions += !s->cur.fine; /* the first two generations' */
        return *rc = 0, 1;
    }
    return 0;
}

/* Whether the step from p along dir to q runs in under intact paint (a
 * layer below, grid.h's peel_grid_shield): no crack does, so the end
 * stops where it was; but a crack's first step is made (no crack is a
 * single point, which a later crack could not join). */
static int step_shielded(Sim *s, GrowEnd *ge, PeelVec2 p, PeelVec2 q, PeelVec2 dir)
{
    PeelGrid *g = s->g;
    int qc = peel_grid_cell_at(g, q);
    if (!(qc >= 0 && peel_cell_shielded(&g->cells[qc]) && s->cur.length > 0))
        return 0;
    /* off a chart is the edge of the object: a border (or a seam) */
    int off = peel_grid_off_chart(g, qc);
    ge->active = 0;
    ge->end = (PeelEnd){off ? PEEL_END_BOUNDARY : PEEL_END_FREE, -1, p};
    if (off)
        onward(s, p, dir);
    return 1;
}

/* The stop test (4.2): whether the stress across the crack at q, heading
 * along dir, is at least S_c there (times scale). A hairline's S_c has
 * its grain (sim.fine_grain, as where it starts: cross.c): (S_c / the
 * mean over the directions)^grain more, so one that runs across the
 * grain stops soon, inside its cell, and one along it runs on. */
static int holds_above_sc(const PeelGrid *g, PeelVec2 q, PeelVec2 dir, const float *mt, double scale, double grain)
{
    double sig[PEEL_DIRS], sc[PEEL_DIRS];
    peel_grid_sample(g, PEEL_SIGMA, q, sig);
    peel_grid_sample(g, PEEL_SC, q, sc);
    PeelVec2 dob = mt ? peel_metric_to_object(mt, dir) : dir;
    double across = atan2(dob.y, dob.x) + M_PI / 2;
    double v = peel_dir_value(sc, across);
    return peel_dir_value(sig, across) >= scale * v * peel_fine_grain(sc, v, grain);
}

/* A tip that runs out of drive within HOOK_REACH of an older crack turns
 * into it (hook.c), at most HOOK_BEND radians per D_r of path (at most
 * 45 degrees a step), over at most twice the reach: per length, so the
 * same on any grid (docs/model.md, "Hooks"). */
#define HOOK_REACH 0.9 /* of D_r: within the band an older crack relieves */
#define HOOK_BEND 3.0

/* The direction of end ge's next hooking step of length len from p into
 * *dir; 0 when no crack is within reach. */
static int hook_dir(const Sim *s, const GrowEnd *ge, PeelVec2 p, double len, PeelVec2 *dir)
{
    PeelVec2 foot;
    if (peel_sim_hook_target(s, p, ge->dir, HOOK_REACH * s->cur.dr, &foot) < 0)
        return 0;
    PeelVec2 to = peel_v2_norm(peel_v2_sub(foot, p)), d = ge->dir;
    double a = atan2(d.x * to.y - d.y * to.x, peel_v2_dot(d, to));
    double most = fmin(M_PI / 4, HOOK_BEND * len / s->cur.dr);
    a = fmax(-most, fmin(most, a));
    *dir = peel_v2(d.x * cos(a) - d.y * sin(a), d.x * sin(a) + d.y * cos(a));
    return 1;
}

/* One propagation step of end e. With forced_dir the direction is given
 * and the stop test is skipped (the two halves of a new crack). */
static int step_end(Sim *s, int e, const PeelVec2 *forced_dir, double forced_len)
{
    Grow *c = &s->cur;
    GrowEnd *ge = &c->ends[e];
    PeelGrid *g = s->g;
    double h = g->h;
    PeelVec2 p = gpt(c, end_index(c, e));
    const float *mt = peel_grid_metric_at(g, p);
    PeelVec2 tries[2] = {forced_dir ? *forced_dir : p};
    double len = forced_len;
    int ntries = 1;
    PeelVec2 hooked;
    if (!forced_dir && ge->hook) {
        len = peel_rng_uniform(&s->rng, 0.5, 1.0) * h;
        if (ge->hooked > 2 * HOOK_REACH * c->dr || !hook_dir(s, ge, p, len, &hooked)) {
            ge->active = 0;
            ge->end = (PeelEnd){PEEL_END_FREE, -1, p};
            return 0;
        }
        ge->hooked += len;
        forced_dir = &hooked;
        tries[0] = hooked;
    }
    if (!forced_dir) {
        int best_dir = 0;
        PeelVec2 drawn = draw_step(s, ge, p, mt, &len, &best_dir);
        ntries = step_tries(ge, drawn, best_dir, mt, tries);
    }
    PeelVec2 q = p, dir = tries[0];
    int boundary = 0, rc;
    for (int i = 0; i < ntries; i++) {
        dir = tries[i];
        /* a step as long on the object whichever way it goes */
        q = peel_v2_add(p, peel_v2_scale(dir, mt ? len * peel_metric_least(mt) / peel_metric_stretch(mt, dir) : len));
        boundary = clip_to_border(g, p, &q);
        if (step_meets(s, e, p, q, &rc))
            return rc;
        if (step_shielded(s, ge, p, q, dir))
            return 0;
        /* a crack, once broken, runs some way before it can stop */
        if (forced_dir || boundary || c->length < fmax(2 * h, MIN_RUN * c->dr) ||
            holds_above_sc(g, q, dir, mt, c->sc_scale, c->fine ? s->def->fine_grain : 0))
            break;
        if (i + 1 == ntries) {
            /* a hairline does not hook: it opens next to nothing, and
             * where its drive runs out it ends, inside its cell */
            if (!c->fine && hook_dir(s, ge, p, 0, &hooked)) {
                ge->hook = 1; /* the next step turns into the crack */
                return 0;
            }
            ge->active = 0;
            ge->end = (PeelEnd){PEEL_END_FREE, -1, p};
            return 0;
        }
    }
    if (peel_v2_len(peel_v2_sub(q, p)) > 1e-9 * h && peel_sim_add_segment(s, e, q))
        return -1;
    ge->dir = dir;
    if (boundary) {
        ge->active = 0;
        ge->end = (PeelEnd){PEEL_END_BOUNDARY, -1, q};
        onward(s, q, dir);
    } else if (++ge->steps >= s->def->max_steps) {
        ge->active = 0;
        ge->end = (PeelEnd){PEEL_END_FREE, -1, q};
    }
    return 0;
}

static void crack_arrays_free(PeelCrack *k)
{
    free(k->pts);
    free(k->segs);
    free(k->split);
}

/* The grown crack as a network crack, into k: its points from P(-F) to
 * P(B), each segment's opening from its marches, its ends. -1: no
 * memory. */
static int crack_of_grow(Sim *s, PeelCrack *k)
{
    Grow *c = &s->cur;
    int F = n_front(c), B = n_back(c), n = F + B + 1;
    memset(k, 0, sizeof *k);
    k->n = n;
    k->pts = malloc(sizeof *k->pts * (size_t)n);
    k->segs = calloc((size_t)(n > 1 ? n - 1 : 1), sizeof *k->segs);
    k->split = calloc((size_t)n, 1);
    if (!k->pts || !k->segs || !k->split) {
        crack_arrays_free(k);
        return -1;
    }
    for (int i = -F; i <= B; i++)
        k->pts[i + F] = gpt(c, i);
    for (int i = 0; i < F; i++)
        k->origin += peel_v2_len(peel_v2_sub(k->pts[i + 1], k->pts[i]));
    k->born = s->born;
    k->fine = (unsigned char)c->fine;
    for (int i = -F; i < B; i++) {
        const GrowSeg *gs = gseg(c, i);
        for (int side = 0; side < 2; side++)
            k->segs[i + F].wc[side] = grow_opening(s->def, c, gs, side);
    }
    k->ends[0] = c->ends[0].end;
    k->ends[1] = c->ends[1].end;
    return 0;
}

/* The connecting segments of a junction end take the opening of the
 * crack's last own segment there. */
static void connector_widths(const Grow *c, PeelCrack *k)
{
    int n = k->n;
    for (int e = 0; e < 2; e++) {
        int nc = c->ends[e].connectors, own = e == 0 ? nc : n - 2 - nc;
        if (nc <= 0 || own < 0 || own > n - 2)
            continue;
        /* the last own segment lies beside the met crack, whose cells stop
         * its marches on that side: the one before it counts too */
        PeelSeg w = k->segs[own];
        int prev = e == 0 ? own + 1 : own - 1;
        int first_own = c->ends[0].connectors, last_own = n - 2 - c->ends[1].connectors;
        if (prev >= first_own && prev <= last_own)
            for (int sd = 0; sd < 2; sd++)
                w.wc[sd] = fmax(w.wc[sd], k->segs[prev].wc[sd]);
        for (int j = 0; j < nc; j++)
            k->segs[e == 0 ? j : n - 2 - j] = w;
        k->segs[own] = w;
    }
}

/* A self-junction splits the crack where it meets itself (unless it met a
 * vertex), as a junction with another crack does. -1: no memory. */
static int split_self_junctions(PeelCrack *k, int id)
{
    for (int e = 0; e < 2; e++) {
        if (k->ends[e].kind != PEEL_END_JUNCTION || k->ends[e].joins != id)
            continue;
        int best = -1;
        double bt = 0, bd = 1e300;
        for (int i = 0; i + 1 < k->n; i++) {
            if ((e == 0 && i == 0) || (e == 1 && i == k->n - 2))
                continue; /* the segment that ends there */
            double tt, d = peel_seg_dist(k->ends[e].at, k->pts[i], k->pts[i + 1], &tt);
            if (d < bd)
                bd = d, best = i, bt = tt;
        }
        if (best >= 0 && bt > 1e-6 && bt < 1 - 1e-6 && peel_crack_split(k, best, bt) < 0)
            return -1;
    }
    return 0;
}

/* Moves the grown crack into the network with its final widths. */
static int finish_crack(Sim *s)
{
    Grow *c = &s->cur;
    peel_sim_relax_done(s);
    PeelCrack k;
    if (crack_of_grow(s, &k))
        return s->oom = 1, -1;
    connector_widths(c, &k);
    /* two passes for the crack width */
    peel_widths_smooth(k.segs, k.n - 1, PEEL_WIDTH_CRACK, 2);
    if (split_self_junctions(&k, c->id) || peel_network_add(s->net, &k)) {
        crack_arrays_free(&k);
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
    c->sc_scale = 1;
    c->cross = 0;
    c->fine = 0;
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
    peel_sim_release_pending(s, 0);
    /* propagate until extinction of movement (Figure 2) */
    while (c->ends[0].active || c->ends[1].active) {
        for (int e = 1; e >= 0; e--) {
            if (!c->ends[e].active)
                continue;
            if (step_end(s, e, NULL, 0))
                return -1;
            peel_sim_release_pending(s, 0);
        }
    }
    return finish_crack(s);
}

/* A random point inside cell (4.2: "a random point inside that cell"). */
static PeelVec2 point_in(Sim *s, int cell)
{
    const PeelGrid *g = s->g;
    double h = g->h;
    PeelVec2 base = peel_v2((cell % g->nx) * h, (cell / g->nx) * h);
    /* y drawn first: the order every run so far has drawn them in */
    double y = base.y + peel_rng_unit(&s->rng) * h;
    double x = base.x + peel_rng_unit(&s->rng) * h;
    return peel_v2(fmin(x, g->width), fmin(y, g->height));
}

int peel_sim_new_crack(Sim *s, int cell)
{
    PeelGrid *g = s->g;
    PeelVec2 p0 = point_in(s, cell);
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
    s->cur.ends[1] = (GrowEnd){1, 0, 0, d, {PEEL_END_FREE, -1, p0}, 0, 0};
    s->cur.ends[0] = (GrowEnd){1, 0, 0, peel_v2_scale(d, -1), {PEEL_END_FREE, -1, p0}, 0, 0};
    return grow_crack(s);
}

static int cross_or_fine(Sim *s, int cell, int parent, int fine)
{
    PeelVec2 p0 = point_in(s, cell);
    begin_crack(s, cell, p0, s->g->cells[cell].dr, 0);
    Grow *c = &s->cur;
    c->sc_scale = fine ? s->def->fine_strength : s->def->cross_strength;
    c->fine = fine;
    c->ends[0] = (GrowEnd){0, 0, 0, peel_v2(0, 0), {PEEL_END_FREE, -1, p0}, 0, 0};
    if (peel_sim_join(s, 0, parent, p0))
        return -1;
    /* across parent where it joined it (its tangent there, not the line
     * to the join point, which meets parent's vertices at a slant): a T
     * near 90 degrees, on the side the cell lies */
    PeelVec2 t = peel_sim_cross_tangent(s, parent, c->ends[0].end.at);
    PeelVec2 d = peel_v2_left(t);
    if (peel_v2_dot(d, peel_v2_sub(p0, c->ends[0].end.at)) < 0)
        d = peel_v2_scale(d, -1);
    c->ends[1] = (GrowEnd){1, 0, 0, d, {PEEL_END_FREE, -1, p0}, 0, 0};
    c->cross = 1;
    c->drive = atan2(t.y, t.x);
    return grow_crack(s);
}

int peel_sim_cross_crack(Sim *s, int cell, int parent) { return cross_or_fine(s, cell, parent, 0); }
int peel_sim_fine_crack(Sim *s, int cell, int parent) { return cross_or_fine(s, cell, parent, 1); }

/* The rest of a crack across a seam: from o.p along o.dir, one end only
 * (the other is at the seam, a boundary end), grown as a new crack is, the
 * path's length carried on (no fresh run before it may stop), of the same
 * generation's strength, and a hairline's rest a hairline (it loosens no
 * paint). Nothing is grown where the other side has a crack already. */
int peel_sim_onward_crack(Sim *s, Onward o)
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
    s->cur.sc_scale = o.sc_scale;
    s->cur.fine = o.fine;
    s->cur.ends[1] = (GrowEnd){1, 0, 0, o.dir, {PEEL_END_FREE, -1, o.p}, 0, 0};
    s->cur.ends[0] = (GrowEnd){0, 0, 0, peel_v2_scale(o.dir, -1), {PEEL_END_BOUNDARY, -1, o.p}, 0, 0};
    return grow_crack(s);
}
