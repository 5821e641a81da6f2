/* The stations of every crack, pass by pass (stations.h): the only writer
 * of PeelStation. */
#include "strip/stations.h"

#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/rng.h"
#include "strip/cells.h"
#include "strip/chips.h"
#include "strip/profile.h"
#include "strip/own.h"
#include "strip/rough.h"
#include "strip/vary.h"

static double lerp(double a, double b, double t) { return a + (b - a) * t; }


/* Pass 1, lay out. */

/* Station w from detail dt of coarse segment j (from a along ab, left its
 * left normal; bj, bn the bisectors at its ends): the detail restores the
 * fine position and widths, the direction turns from bj to bn. */
static void lay_detail(const PeelCrack *f, const PeelCoarse *co, int j, const PeelDetail *dt, PeelVec2 a,
                       PeelVec2 ab, PeelVec2 left, PeelVec2 bj, PeelVec2 bn, PeelStation *w)
{
    double t = peel_clamp01(dt->t);
    w->p = peel_v2_add(peel_v2_add(a, peel_v2_scale(ab, dt->t)), peel_v2_scale(left, dt->offset));
    w->n = peel_v2_norm(peel_v2_lerp(bj, bn, t));
    if (peel_v2_len(w->n) < 0.5)
        w->n = left;
    for (int sd = 0; sd < 2; sd++) {
        w->wc[sd] = fmax(0, lerp(peel_coarse_width(f, co, j, sd, PEEL_WIDTH_CRACK),
                                 peel_coarse_width(f, co, j + 1, sd, PEEL_WIDTH_CRACK), t) + dt->dwc[sd]);
        w->wa[sd] = fmax(0, lerp(peel_coarse_width(f, co, j, sd, PEEL_WIDTH_ADHESION),
                                 peel_coarse_width(f, co, j + 1, sd, PEEL_WIDTH_ADHESION), t) + dt->dwa[sd]);
    }
}

/* The points, directions and widths of crack f's stations into st (f->n
 * of room): a coarse vertex as it is, a fine one between from its detail;
 * the count. */
static int lay_points(const PeelCrack *f, const PeelCoarse *co, PeelStation *st)
{
    int k = 0;
    for (int j = 0; j < co->n; j++) {
        PeelVec2 bj = peel_coarse_bisector(f, co, j);
        PeelStation *v = &st[k++];
        v->p = f->pts[co->idx[j]];
        v->n = bj;
        for (int sd = 0; sd < 2; sd++) {
            v->wc[sd] = peel_coarse_width(f, co, j, sd, PEEL_WIDTH_CRACK);
            v->wa[sd] = peel_coarse_width(f, co, j, sd, PEEL_WIDTH_ADHESION);
        }
        if (j == co->n - 1)
            break;
        PeelVec2 a = f->pts[co->idx[j]], b = f->pts[co->idx[j + 1]];
        PeelVec2 ab = peel_v2_sub(b, a), left = peel_v2_left(peel_v2_norm(ab));
        PeelVec2 bn = peel_coarse_bisector(f, co, j + 1);
        for (int d = co->dstart[j]; d < co->dstart[j + 1]; d++) {
            if (f->split[co->details[d].fine])
                continue; /* on the path already: a later junction's */
            lay_detail(f, co, j, &co->details[d], a, ab, left, bj, bn, &st[k++]);
        }
    }
    return k;
}

/* The detached strips: they narrow to the opening towards the crack's end
 * points, as theta fades (5); a border end is not an end of the peel. s is
 * the path's length. */
static void lay_strips(const PeelCrack *f, const unsigned char *cut, PeelStation *st, int k, double s,
                       const PeelCurlDef *curl)
{
    for (int i = 0; i < k; i++) {
        double fd = peel_end_fade(f, cut, st[i].s, s, peel_end_taper(curl));
        for (int sd = 0; sd < 2; sd++) {
            st[i].wa[sd] = st[i].wc[sd] + fmax(0, st[i].wa[sd] - st[i].wc[sd]) * fd;
            /* the strip a curl may take, for the owners to share: whole
             * where it is wide enough to curl, below that fading into the
             * opening (strip^3 / min_width^2); where no curl takes it in
             * the end, it stays (pass 5) */
            double strip = st[i].wa[sd] - st[i].wc[sd], mw = fmax(curl->min_width, 1e-12);
            st[i].outer[sd] = strip >= mw ? st[i].wa[sd] : st[i].wc[sd] + fmax(0, strip) * (strip / mw) * (strip / mw);
        }
    }
}

/* On the concave side of a bend neighbouring peel directions meet: where
 * the directions of two stations meet at t from the path, the strips stop
 * at 0.9 t, so the hinge line advances along the crack and never folds
 * back (the curls and the mask alike). */
static void lay_meet(PeelStation *st, int k)
{
    for (int pass = 0; pass < 2; pass++)
        for (int i = 0; i + 1 < k; i++)
            for (int sd = 0; sd < 2; sd++) {
                PeelVec2 na = peel_v2_scale(st[i].n, sd ? -1 : 1), nb = peel_v2_scale(st[i + 1].n, sd ? -1 : 1);
                double ta, tb;
                if (!peel_rays_meet(st[i].p, na, st[i + 1].p, nb, &ta, &tb))
                    continue; /* diverging: the convex side */
                st[i].outer[sd] = fmin(st[i].outer[sd], fmax(st[i].wc[sd], 0.9 * ta));
                st[i + 1].outer[sd] = fmin(st[i + 1].outer[sd], fmax(st[i + 1].wc[sd], 0.9 * tb));
            }
}

/* Each station's arc length from the first along the path as it lies. */
static void lay_arc(PeelStation *st, int k)
{
    double s = 0;
    for (int i = 0; i < k; i++) {
        if (i > 0)
            s += peel_v2_len(peel_v2_sub(st[i].p, st[i - 1].p));
        st[i].s = s;
    }
}

/* Crack i's (f's) stations, fine vertex by fine vertex, and with R (or
 * NULL: smooth) cut and moved onto its rough path: the count, or -1 (no
 * memory). */
static int lay_out(PeelRough *R, const PeelCrack *f, int i, const PeelCoarse *co, PeelStations *out)
{
    PeelStation *st = calloc((size_t)f->n, sizeof *st);
    out->st = st;
    if (!st)
        return -1;
    int k = lay_points(f, co, st);
    out->n = k;
    lay_arc(st, k);
    if (!R || k < 2)
        return k;
    out->st = st = peel_rough_cut(R->def, f, st, &k);
    if (!st)
        return out->n = 0, -1;
    out->n = k;
    return peel_rough_crack(R, f, i) ? -1 : k;
}

/* The detached strips along crack f's stations, and where neighbouring
 * peel directions meet, as the stations now lie. */
static void lay_strips_all(const PeelCrack *f, const PeelCurlDef *curl, PeelStations *out)
{
    lay_arc(out->st, out->n);
    if (out->n < 1)
        return;
    lay_strips(f, out->cut, out->st, out->n, out->st[out->n - 1].s, curl);
    lay_meet(out->st, out->n);
}

/* Pass 2, paint: each side's brittleness in the middle of its strip, and
 * where the paint beside the crack broke off, the base shows over the
 * whole strip (and nothing curls there). */
static void paint(const PeelSurfaceDef *def, const PeelFlakes *flakes, PeelStations *all)
{
    uint64_t bseed = peel_hash64((uint64_t)def->seed) ^ 0xb7;
    int edge = def->curl.max_strip > 0 && flakes->gone_cells;
    for (int j = 0; j < all->n; j++) {
        PeelStation *st = &all->st[j];
        for (int sd = 0; sd < 2; sd++) {
            PeelVec2 mid = peel_v2_add(st->p, peel_v2_scale(st->n, (sd ? -0.5 : 0.5) * (st->wc[sd] + st->wa[sd])));
            st->brittle[sd] = def->paint.brittleness.value > 0
                                  ? fmin(fmax(peel_field_eval(&def->paint.brittleness, mid.x, mid.y, def->width,
                                                              def->height, def->wrap, bseed), 0), 1)
                                  : 0;
            PeelVec2 dir = sd ? peel_v2_scale(st->n, -1) : st->n;
            st->gone[sd] = flakes->gone_cells && peel_flakes_beside(flakes, st->p, dir, st->wc[sd]);
            /* with curl.max_strip, the base shows from the opening on,
             * over the crack's own cells to the flake's (docs/model.md,
             * "Cells let go whole"): the bare patch's edge is the crack */
            if (st->gone[sd])
                st->outer[sd] = fmax(st->outer[sd], fmax(st->wa[sd], edge ? peel_flakes_reach(flakes, st->p, dir,
                                                                                               st->wc[sd])
                                                                          : 0));
        }
        /* and the paint across the crack from a flake lost what held its
         * edge down: it lets go along that edge, a little over min_width of
         * it (so it curls, through a dip or two where another crack is near; its
         * curl takes no more than max_strip) */
        for (int sd = 0; sd < 2 && edge; sd++)
            if (st->gone[1 - sd] && !st->gone[sd] && st->wa[sd] - st->wc[sd] < def->curl.min_width) {
                st->wa[sd] = st->wc[sd] + 1.25 * def->curl.min_width;
                st->outer[sd] = fmax(st->outer[sd], st->wa[sd]);
            }
    }
}

/* Pass 3, border: the base shows, and a peel reaches, only as far as the
 * surface's border (a wrapped axis has none): the mask and the curls stop
 * there alike. */
static void border(const PeelSurfaceDef *def, PeelStations *all)
{
    for (int j = 0; j < all->n && !(def->wrap[0] && def->wrap[1]); j++) {
        PeelStation *st = &all->st[j];
        for (int sd = 0; sd < 2; sd++) {
            PeelVec2 n = sd ? peel_v2_scale(st->n, -1) : st->n;
            n = peel_v2(def->wrap[0] ? 0 : n.x, def->wrap[1] ? 0 : n.y);
            double t = peel_border_distance(st->p, n, def->width, def->height);
            st->outer[sd] = fmin(st->outer[sd], fmax(t, st->wc[sd]));
        }
    }
}

/* Pass 4, owners: each crack's strips cut against the older cracks' as
 * cut already and against its own parts that come back (own.h), at its
 * stations, then at the rows the curls will have between them; then where
 * two neighbouring rows' directions meet; then no strip widens or narrows
 * along its path faster than PEEL_STRIP_SLOPE. Sides whose paint broke
 * off keep their strip. */

/* Crack i's rows at its stations, h the cell size; cut[2 j + sd] set where
 * station j's row on side sd was cut. */
static void own_stations(PeelOwners *o, int i, PeelStations *all, double h, unsigned char *cut)
{
    PeelStation *st = all->st;
    for (int j = 0; j < all->n; j++)
        for (int sd = 0; sd < 2; sd++) {
            if (st[j].gone[sd])
                continue;
            PeelVec2 dir = sd ? peel_v2_scale(st[j].n, -1) : st[j].n;
            if (!(st[j].outer[sd] > st[j].wc[sd])) {
                /* no strip here, but one beside: the curl's rows towards
                 * its point start here (curl.c), so where the opening (a
                 * cell, if narrower) already reaches an older crack's strip
                 * the station counts as cut and the point rows stay out */
                int beside = (j > 0 && st[j - 1].outer[sd] > st[j - 1].wc[sd]) ||
                             (j + 1 < all->n && st[j + 1].outer[sd] > st[j + 1].wc[sd]);
                double w = fmax(st[j].wc[sd], h);
                if (beside && peel_owners_row_clip(o, i, st[j].s, st[j].p, dir, w) < w)
                    st[j].owned[sd] = 1;
                continue;
            }
            double t = peel_owners_row_clip(o, i, st[j].s, st[j].p, dir, st[j].outer[sd]);
            cut[2 * j + sd] = t < st[j].outer[sd];
            st[j].owned[sd] |= cut[2 * j + sd];
            st[j].outer[sd] = fmax(st[j].wc[sd], fmin(st[j].outer[sd], t));
        }
}

/* Both stations a and b narrow by loss, owned. */
static void own_narrow(PeelStation *a, PeelStation *b, int sd, double loss)
{
    a->owned[sd] = b->owned[sd] = 1;
    a->outer[sd] = fmax(a->wc[sd], a->outer[sd] - loss);
    b->outer[sd] = fmax(b->wc[sd], b->outer[sd] - loss);
}

/* The rows the curls will have between stations a and b of crack i on
 * side sd (their directions turn from one station's to the next), and
 * beside a row that was cut the strip as the curls' quads lay it between
 * that row and the next (a row cut short beside a whole one leaves a quad
 * that reaches past the cut): where one loses paint, both stations'
 * strips narrow by what it lost. was, next_cut: whether a's, b's row was
 * cut. */
static void own_gap(PeelOwners *o, int i, PeelStation *a, PeelStation *b, int sd, int pieces, int was, int next_cut)
{
    for (int k = 0; k < pieces && !a->gone[sd] && !b->gone[sd]; k++) {
        int next = next_cut;
        PeelStationRow r0 = peel_station_row(a, b, (double)k / pieces);
        PeelStationRow r1 = peel_station_row(a, b, (double)(k + 1) / pieces);
        for (int q = k + 1 < pieces ? 4 : 3; q >= 1; q--) {
            /* q 4: the row k + 1; 3 ... 1: between k and k + 1 */
            if (q < 4 && !was && !next)
                break;
            double loss = peel_owners_blend_loss(o, i, &r0, &r1, q / 4.0, sd);
            if (q == 4)
                next = loss > 0;
            if (loss > 0) {
                own_narrow(a, b, sd, loss);
                r0 = peel_station_row(a, b, (double)k / pieces);
                r1 = peel_station_row(a, b, (double)(k + 1) / pieces);
            }
        }
        was = next;
    }
}

/* Where two neighbouring rows' directions meet (the inside of a bend,
 * where they turn fast between two stations), both stop at 0.9 of the
 * way there, as pass 1 does at the stations: the hinge row moves on and
 * the curls beside each other do not cross. */
static void own_meet(PeelStations *all, double max_poly)
{
    PeelStation *st = all->st;
    for (int j = 0; j + 1 < all->n; j++) {
        int pieces = peel_station_pieces(&st[j], &st[j + 1], max_poly);
        for (int sd = 0; sd < 2; sd++)
            for (int k = 0; k < pieces; k++) {
                if (st[j].gone[sd] || st[j + 1].gone[sd])
                    break;
                PeelStationRow r[2] = {peel_station_row(&st[j], &st[j + 1], (double)k / pieces),
                                       peel_station_row(&st[j], &st[j + 1], (double)(k + 1) / pieces)};
                double sg = sd ? -1 : 1, t[2], cut = 0;
                if (!peel_rays_meet(r[0].p, peel_v2_scale(r[0].n, sg), r[1].p, peel_v2_scale(r[1].n, sg), &t[0], &t[1]))
                    continue; /* diverging: the outside of the bend */
                for (int e = 0; e < 2; e++)
                    cut = fmax(cut, r[e].outer[sd] - fmax(r[e].wc[sd], 0.9 * t[e]));
                if (cut > 0) {
                    st[j].outer[sd] = fmax(st[j].wc[sd], st[j].outer[sd] - cut);
                    st[j + 1].outer[sd] = fmax(st[j + 1].wc[sd], st[j + 1].outer[sd] - cut);
                }
            }
    }
}

/* Its width changes along its path no faster than PEEL_STRIP_SLOPE, both
 * ways: no row reaches out far past its neighbours (a spike between two
 * cuts, a fan). */
static void own_slope(PeelStations *all)
{
    PeelStation *st = all->st;
    for (int sd = 0; sd < 2; sd++)
        for (int pass = 0; pass < 2; pass++)
            for (int q = 1; q < all->n; q++) {
                int j = pass ? all->n - 1 - q : q, o = pass ? j + 1 : j - 1;
                if (st[j].gone[sd] || st[o].gone[sd])
                    continue;
                double lim = st[o].outer[sd] + PEEL_STRIP_SLOPE * fabs(st[j].s - st[o].s);
                st[j].outer[sd] = fmax(st[j].wc[sd], fmin(st[j].outer[sd], lim));
            }
}

/* Crack i cut; -1 when there is no memory. */
static int own_crack(PeelOwners *o, int i, PeelStations *all, double h, double max_poly)
{
    PeelStation *st = all->st;
    /* whether each station's row (per side) was cut */
    unsigned char *cut = calloc((size_t)(all->n > 0 ? all->n : 1), 2);
    if (!cut)
        return -1;
    own_stations(o, i, all, h, cut);
    for (int j = 0; j + 1 < all->n; j++) {
        int pieces = peel_station_pieces(&st[j], &st[j + 1], max_poly);
        for (int sd = 0; sd < 2; sd++)
            own_gap(o, i, &st[j], &st[j + 1], sd, pieces, cut[2 * j + sd], cut[2 * (j + 1) + sd]);
    }
    free(cut);
    own_meet(all, max_poly);
    own_slope(all);
    return 0;
}

/* The oldest crack first: each cut strip is final before a younger crack
 * is cut against it. 0, -1 (no memory), -2 (stop said so). */
static int own(const PeelSurfaceDef *def, const PeelMap *map, PeelStations *all, int n, const PeelStop *stop)
{
    PeelOwners *o;
    if (peel_owners_create(all, n, map, def->width, def->height, def->wrap, def->cell_size, def->curl.max_poly, &o))
        return -1;
    int rc = 0;
    for (int i = 0; o && i < n && !rc; i++) {
        rc = stop && stop->fn && stop->fn(stop->user) ? -2 : 0;
        if (!rc)
            rc = own_crack(o, i, &all[i], def->cell_size, def->curl.max_poly);
    }
    peel_owners_destroy(o);
    return rc;
}

/* Pass 5, curl runs: where a curl takes the loose strip beside each side
 * (no more than curl.max_strip of it beside paint that stays),
 * runs of stations whose strip (outer - wc) is at least mw, a run going
 * on through a dip under mw no longer than 2 mw along the crack where the
 * paint is still loose (over 0.02 mw) and wider again after. Elsewhere
 * the strip is too narrow to roll: its paint stays where it lies, outer =
 * wc, so the mask shows the base only where a curl lifts the paint from
 * it (or the paint broke off); towards those stations a run's strip
 * narrows to nothing at PEEL_STRIP_SLOPE. Once, on the strips the owners
 * cut: a second pass would find the narrowed ends too narrow. */

/* The end of the run of side sd that starts at i (its first station
 * wide enough). */
static int run_end(const PeelStation *st, int n, int sd, double mw, int i)
{
    int j = i;
    while (i < n) {
        while (j < n && peel_station_strip(&st[j], sd) >= mw)
            j++;
        int k = j;
        while (k < n && peel_station_strip(&st[k], sd) > 0.02 * mw && peel_station_strip(&st[k], sd) < mw &&
               st[k].s - st[j].s <= 2 * mw)
            k++;
        if (k == j || k >= n || peel_station_strip(&st[k], sd) < mw)
            break;
        j = k;
    }
    return j;
}

static void curl_runs(PeelStation *st, int n, const PeelCurlDef *curl)
{
    double mw = curl->min_width, slope = peel_run_slope(curl);
    /* with curl.max_strip, a cell that did not break off lets go only
     * along its edge: the curl takes that much of the loose strip (decided
     * on the whole strip, so the same runs curl), the rest lies where it
     * is (docs/model.md, "Cells let go whole") */
    double cap = curl->max_strip > 0 ? curl->max_strip : 1e300;
    for (int sd = 0; sd < 2; sd++) {
        int i = 0, done = 0; /* stations before done are settled */
        while (i < n) {
            while (i < n && peel_station_strip(&st[i], sd) < mw)
                i++;
            int j = run_end(st, n, sd, mw, i);
            /* [done, i) curls nowhere: its loose paint stays where it lies */
            for (; done < i; done++)
                if (!st[done].gone[sd])
                    st[done].outer[sd] = st[done].wc[sd];
            /* and [i, j) narrows to it at the run's slope towards a station
             * that does not curl, so the sheet ends in a point (or square,
             * curl.square), as the mask does, not cut straight across (a
             * barb of bare base beside it) nor fanning out from the crack */
            double s0 = i > 0 ? st[i - 1].s : -1e300, s1 = j < n ? st[j].s : 1e300;
            for (int k = i; k < j; k++)
                if (!st[k].gone[sd])
                    st[k].outer[sd] = fmin(st[k].outer[sd],
                                           st[k].wc[sd] + fmin(cap, slope * fmin(st[k].s - s0, s1 - st[k].s)));
            done = i = j;
        }
    }
}

/* Pass 5, with curl.square (docs/model.md, "Square ends, cut at the
 * cells"): a crack of the network that ends on a side bounds the cell
 * beside it, so no sheet of that side runs on across it: the station
 * nearest where it meets keeps its paint, and the runs on either side
 * end there, each cell's edge its own sheet (hairlines too: they bound
 * cells as well). 0; -1 when there is no memory. */
static int junction_cuts(const PeelNetwork *net, PeelStations *all, int n)
{
    PeelCellCuts cuts;
    if (peel_cells_cuts(net, all, n, &cuts)) {
        peel_cells_cuts_free(&cuts);
        return -1;
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < all[i].n; j++)
            for (int sd = 0; sd < 2; sd++)
                if (cuts.cut[2 * (cuts.off[i] + j) + sd] && !all[i].st[j].gone[sd])
                    all[i].st[j].outer[sd] = all[i].st[j].wc[sd];
    peel_cells_cuts_free(&cuts);
    return 0;
}

/* Pass 1, ends (docs/model.md, "Hairline ends"; not the paper's): towards
 * a free end a crack's opening narrows, from rough.scale + HAIR_RUN
 * rough.scale away, to a hairline, HAIR_WIDTH of the side's mean opening,
 * and stays one to its last point, instead of narrowing in a straight
 * wedge to a needle's point; nowhere wider than the simulation made it,
 * nowhere under the hairline but within the last points' spacing. */
#define HAIR_WIDTH 0.1
#define HAIR_RUN 1.0
static void hairline_ends(const PeelSurfaceDef *def, const PeelCrack *f, PeelStations *s)
{
    if (s->n < 3)
        return;
    PeelStation *st = s->st;
    double total = st[s->n - 1].s, run = HAIR_RUN * def->rough.scale, fade = def->rough.scale;
    double sp = fmax(peel_rough_spacing(def), 1e-12), mean[2] = {0, 0};
    for (int j = 0; j < s->n; j++)
        for (int sd = 0; sd < 2; sd++)
            mean[sd] += st[j].wc[sd] / s->n;
    for (int e = 0; e < 2; e++) {
        if (f->ends[e].kind != PEEL_END_FREE)
            continue;
        for (int j = 0; j < s->n; j++) {
            double d = e ? total - st[j].s : st[j].s;
            if (d >= run + fade)
                continue;
            for (int sd = 0; sd < 2; sd++) {
                double hair = HAIR_WIDTH * mean[sd], x = peel_clamp01((d - run) / fade);
                double to = hair + (mean[sd] - hair) * x * x * (3 - 2 * x);
                double w = fmax(fmin(st[j].wc[sd], to), hair * fmin(1, d / sp));
                st[j].wa[sd] = fmax(st[j].wa[sd] - st[j].wc[sd] + w, w);
                st[j].wc[sd] = w;
            }
        }
    }
}

/* Pass 1, growth (docs/model.md, "Time"): before the end, a crack born
 * at age b has grown (age - b) / sim.grow of its length each way from
 * where it began; 1 at the end, or with grow 0. */
static double grown(const PeelSurfaceDef *def, const PeelCrack *f, double age)
{
    if (age >= 1 || def->sim.grow <= 0)
        return 1;
    return fmin(fmax((age - f->born) / def->sim.grow, 0), 1);
}

/* Crack f's stations cut to the part grown by g, from its origin towards
 * both ends (two cells at least); the opening and the loose strip narrow
 * to nothing over two cells at a growing tip, as at a free end. */
static void grow_cut(const PeelSurfaceDef *def, const PeelCrack *f, double g, PeelStations *s)
{
    if (g >= 1 || s->n < 2)
        return;
    PeelStation *st = s->st;
    double total = st[s->n - 1].s, o = fmin(fmax(f->origin, 0), total);
    /* a crack just born is a hairline of two cells */
    double h = def->cell_size;
    double lo = fmax(0, fmin(o * (1 - g), o - h)), hi = fmin(total, fmax(o + (total - o) * g, o + h));
    if (lo <= 0 && hi >= total)
        return;
    int a = 0, b = s->n - 1;
    while (a + 1 < s->n && st[a + 1].s <= lo)
        a++;
    while (b > 0 && st[b - 1].s >= hi)
        b--;
    PeelStation first = peel_station_at(&st[a], &st[a + 1 < s->n ? a + 1 : a], lo);
    PeelStation last = peel_station_at(&st[b > 0 ? b - 1 : b], &st[b], hi);
    int k = 0;
    st[k++] = first;
    for (int j = a + 1; j < b; j++)
        if (st[j].s > lo && st[j].s < hi)
            st[k++] = st[j];
    st[k++] = last;
    s->n = k;
    s->cut[0] = lo > 0;
    s->cut[1] = hi < total;
    double taper = 2 * def->cell_size;
    for (int j = 0; j < k; j++) {
        double d = fmin(s->cut[0] ? st[j].s - lo : 1e300, s->cut[1] ? hi - st[j].s : 1e300);
        double fd = d >= taper ? 1 : fmax(d, 0) / taper;
        for (int sd = 0; sd < 2; sd++) {
            double strip = st[j].wa[sd] - st[j].wc[sd];
            st[j].wc[sd] *= fd;
            st[j].wa[sd] = st[j].wc[sd] + strip * fd;
        }
    }
}

/* Pass 6, opening: before the end a crack opens L of its final opening,
 * and its peel, the same strip of paint, lies that much nearer the crack
 * (L = 1: as they are). */
static void opening(PeelStations *all, double L)
{
    for (int j = 0; j < all->n; j++) {
        PeelStation *st = &all->st[j];
        for (int sd = 0; sd < 2; sd++) {
            st->outer[sd] -= (1 - L) * st->wc[sd];
            st->owned_outer[sd] -= (1 - L) * st->wc[sd];
            st->wc[sd] *= L;
        }
    }
}

int peel_stations_build(const PeelSurfaceDef *def, const PeelMap *map, const PeelNetwork *net,
                        const PeelMerged *merged, const PeelFlakes *flakes, double open, double age,
                        const PeelStop *stop, PeelStations **out)
{
    int n = net->n, rc = 0;
    PeelStations *all = *out = calloc((size_t)(n > 0 ? n : 1), sizeof *all);
    if (!all)
        return -1;
    PeelRough R;
    memset(&R, 0, sizeof R);
    int rough = peel_rough_on(def);
    if (rough && peel_rough_init(&R, def, all, n))
        rc = -1;
    for (int i = 0; i < n && !rc; i++)
        if (net->cracks[i].n >= 2)
            rc = lay_out(rough ? &R : NULL, &net->cracks[i], i, &merged->cracks[i], &all[i]) < 0 ? -1 : 0;
    /* the ends that meet a younger crack, now that it lies too */
    for (int i = 0; i < n && !rc && rough; i++)
        for (int e = 0; e < 2; e++)
            if (net->cracks[i].n >= 2 && net->cracks[i].ends[e].kind == PEEL_END_JUNCTION &&
                net->cracks[i].ends[e].joins > i)
                peel_rough_join(&R, &net->cracks[i], i, e);
    /* the paint holds where it did: each side's adhesion width from the
     * smooth path, as the simulation measured it (the hinges do not
     * wander with the crack, only its edges do) */
    for (int i = 0; i < n && !rc && rough; i++)
        for (int j = 0; R.smooth[i] && j < all[i].n; j++) {
            PeelStation *w = &all[i].st[j];
            double v = w->rough = peel_v2_dot(peel_v2_sub(w->p, R.smooth[i][j]), w->n);
            w->wa[0] = fmax(w->wc[0], w->wa[0] - v);
            w->wa[1] = fmax(w->wc[1], w->wa[1] + v);
        }
    if (rough)
        peel_rough_free(&R, n);
    for (int i = 0; i < n && !rc; i++)
        peel_profile_apply(def, &net->cracks[i], &all[i]);
    for (int i = 0; i < n && !rc && peel_chips_on(def); i++)
        peel_chips_apply(def, &net->cracks[i], &all[i]);
    for (int i = 0; i < n && !rc; i++)
        rc = peel_vary_apply(def, &net->cracks[i], &all[i]);
    for (int i = 0; i < n && !rc && rough; i++)
        hairline_ends(def, &net->cracks[i], &all[i]);
    for (int i = 0; i < n && !rc; i++)
        grow_cut(def, &net->cracks[i], grown(def, &net->cracks[i], age), &all[i]);
    for (int i = 0; i < n && !rc; i++) {
        if (net->cracks[i].n < 2)
            continue;
        lay_strips_all(&net->cracks[i], &def->curl, &all[i]);
        paint(def, flakes, &all[i]);
        border(def, &all[i]);
    }
    if (!rc)
        rc = own(def, map, all, n, stop);
    for (int i = 0; i < n && !rc; i++)
        for (int j = 0; j < all[i].n; j++)
            for (int sd = 0; sd < 2; sd++)
                all[i].st[j].owned_outer[sd] = all[i].st[j].outer[sd];
    if (!rc && def->curl.square > 0)
        rc = junction_cuts(net, all, n);
    for (int i = 0; i < n && !rc; i++)
        curl_runs(all[i].st, all[i].n, &def->curl);
    for (int i = 0; i < n && !rc && open < 1; i++)
        opening(&all[i], open);
    if (rc) {
        peel_stations_free(all, n);
        *out = NULL;
    }
    return rc;
}

void peel_stations_free(PeelStations *all, int n)
{
    for (int i = 0; all && i < n; i++)
        free(all[i].st);
    free(all);
}

double peel_station_strip(const PeelStation *st, int side) { return st->gone[side] ? 0 : st->outer[side] - st->wc[side]; }

int peel_station_pieces(const PeelStation *a, const PeelStation *b, double max_poly)
{
    int pieces = (int)ceil(peel_v2_len(peel_v2_sub(b->p, a->p)) / max_poly);
    return pieces < 1 ? 1 : pieces;
}

PeelStationRow peel_station_row(const PeelStation *a, const PeelStation *b, double t)
{
    PeelStationRow r = {peel_v2_lerp(a->p, b->p, t), peel_v2_norm(peel_v2_lerp(a->n, b->n, t)), a->s + (b->s - a->s) * t,
                        {0, 0}, {0, 0}, a->rough + (b->rough - a->rough) * t, {0, 0}};
    for (int sd = 0; sd < 2; sd++) {
        r.wc[sd] = a->wc[sd] + (b->wc[sd] - a->wc[sd]) * t;
        r.outer[sd] = a->outer[sd] + (b->outer[sd] - a->outer[sd]) * t;
        r.tear[sd] = a->tear[sd] + (b->tear[sd] - a->tear[sd]) * t;
    }
    return r;
}

double peel_end_fade(const PeelCrack *c, const unsigned char *cut, double s, double total, double taper)
{
    double d = 1e300;
    if (c->ends[0].kind != PEEL_END_BOUNDARY || (cut && cut[0]))
        d = fmin(d, s);
    if (c->ends[1].kind != PEEL_END_BOUNDARY || (cut && cut[1]))
        d = fmin(d, total - s);
    return d >= taper ? 1 : (d <= 0 ? 0 : d / taper);
}

double peel_run_slope(const PeelCurlDef *curl)
{
    return curl->square < 1 ? PEEL_STRIP_SLOPE / (1 - curl->square) : 1e300;
}

double peel_end_taper(const PeelCurlDef *curl) { return curl->taper * (1 - 0.9 * curl->square); }
