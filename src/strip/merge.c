#include "strip/merge.h"

#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"

static PeelVec2 coarse_bisector(const PeelCrack *f, const int *idx, int n, int j)
{
    return peel_bisector(j > 0 ? &f->pts[idx[j - 1]] : NULL, f->pts[idx[j]],
                         j < n - 1 ? &f->pts[idx[j + 1]] : NULL);
}

/* Coarse widths: crack width the length-weighted mean of the fine
 * segments; adhesion width measured again along the coarse bisectors. */
static void coarse_widths(const PeelCrack *f, const PeelGrid *g, double reach, PeelCoarse *co)
{
    for (int j = 0; j + 1 < co->n; j++) {
        double wsum[2] = {0, 0}, lsum = 0;
        for (int k = co->idx[j]; k < co->idx[j + 1]; k++) {
            double l = peel_v2_len(peel_v2_sub(f->pts[k + 1], f->pts[k]));
            for (int s = 0; s < 2; s++)
                wsum[s] += l * f->segs[k].wc[s];
            lsum += l;
        }
        PeelSeg *cs = &co->segs[j];
        if (co->idx[j + 1] == co->idx[j] + 1) {
            *cs = f->segs[co->idx[j]];
            continue;
        }
        for (int s = 0; s < 2; s++)
            cs->wc[s] = lsum > 0 ? wsum[s] / lsum : 0;
        PeelVec2 a = f->pts[co->idx[j]], b = f->pts[co->idx[j + 1]];
        PeelVec2 ba = coarse_bisector(f, co->idx, co->n, j);
        PeelVec2 bb = coarse_bisector(f, co->idx, co->n, j + 1);
        cs->wa[0] = peel_grid_side_adhesion(g, reach, f->id, a, b, ba, bb);
        cs->wa[1] = peel_grid_side_adhesion(g, reach, f->id, a, b, peel_v2_scale(ba, -1),
                                            peel_v2_scale(bb, -1));
    }
}

static double turn_angle(PeelVec2 a, PeelVec2 v, PeelVec2 b)
{
    PeelVec2 d0 = peel_v2_norm(peel_v2_sub(v, a)), d1 = peel_v2_norm(peel_v2_sub(b, v));
    double c = peel_v2_dot(d0, d1);
    c = c > 1 ? 1 : (c < -1 ? -1 : c);
    return acos(c) * 180 / M_PI;
}

static int can_merge(const PeelCrack *f, const PeelCoarse *co, int j, const PeelMergeDef *def, double h)
{
    int a = co->idx[j - 1], v = co->idx[j], b = co->idx[j + 1];
    PeelVec2 pa = f->pts[a], pb = f->pts[b];
    if (turn_angle(pa, f->pts[v], pb) > def->max_turn)
        return 0;
    double len = peel_v2_len(peel_v2_sub(pb, pa));
    double wa = 0;
    for (int s = 0; s < 2; s++)
        wa = fmax(wa, fmax(co->segs[j - 1].wa[s], co->segs[j].wa[s]));
    if (wa <= 0 || wa < def->adhesion_ratio * len)
        return 0;
    double tol = def->max_deviation * h;
    for (int k = a + 1; k < b; k++)
        if (peel_seg_dist(f->pts[k], pa, pb, NULL) > tol)
            return 0;
    return 1;
}

static double lerp(double a, double b, double t) { return a + (b - a) * t; }

/* Coarse vertex widths for interpolation along a coarse segment. */
static double coarse_vertex(const PeelCrack *f, const PeelCoarse *co, int j, int side, PeelWidth which)
{
    return peel_vertex_width(co->segs, co->n - 1, j, which, side, f->ends[0].kind == PEEL_END_FREE,
                             f->ends[1].kind == PEEL_END_FREE);
}

static int build_details(const PeelCrack *f, PeelCoarse *co)
{
    int nd = f->n - co->n;
    co->details = malloc(sizeof *co->details * (size_t)(nd > 0 ? nd : 1));
    co->dstart = malloc(sizeof *co->dstart * (size_t)co->n);
    if (!co->details || !co->dstart)
        return -1;
    int d = 0;
    for (int j = 0; j < co->n; j++) {
        co->dstart[j] = d;
        if (j == co->n - 1)
            break;
        PeelVec2 a = f->pts[co->idx[j]], b = f->pts[co->idx[j + 1]];
        PeelVec2 ab = peel_v2_sub(b, a);
        double l2 = peel_v2_dot(ab, ab);
        PeelVec2 left = peel_v2_left(peel_v2_norm(ab));
        for (int k = co->idx[j] + 1; k < co->idx[j + 1]; k++) {
            PeelDetail *dt = &co->details[d++];
            PeelVec2 ap = peel_v2_sub(f->pts[k], a);
            dt->fine = k;
            dt->t = l2 > 0 ? peel_v2_dot(ap, ab) / l2 : 0;
            dt->offset = peel_v2_dot(ap, left);
            for (int s = 0; s < 2; s++) {
                double t = dt->t < 0 ? 0 : (dt->t > 1 ? 1 : dt->t);
                dt->dwc[s] = peel_crack_vertex_width(f, k, PEEL_WIDTH_CRACK, s) -
                             lerp(coarse_vertex(f, co, j, s, PEEL_WIDTH_CRACK),
                                  coarse_vertex(f, co, j + 1, s, PEEL_WIDTH_CRACK), t);
                dt->dwa[s] = peel_crack_vertex_width(f, k, PEEL_WIDTH_ADHESION, s) -
                             lerp(coarse_vertex(f, co, j, s, PEEL_WIDTH_ADHESION),
                                  coarse_vertex(f, co, j + 1, s, PEEL_WIDTH_ADHESION), t);
            }
        }
    }
    return 0;
}

static int merge_crack(const PeelCrack *f, const PeelGrid *g, const PeelMergeDef *def, double reach,
                       PeelCoarse *co)
{
    memset(co, 0, sizeof *co);
    co->idx = malloc(sizeof *co->idx * (size_t)f->n);
    co->segs = malloc(sizeof *co->segs * (size_t)(f->n > 1 ? f->n - 1 : 1));
    if (!co->idx || !co->segs)
        return -1;
    /* the path as its own crack made it: without the vertices later
     * junctions split into it (they come back as details), so that a
     * younger crack changes none of its stations' directions */
    co->n = 0;
    for (int i = 0; i < f->n; i++)
        if (i == 0 || i == f->n - 1 || !f->split[i])
            co->idx[co->n++] = i;
    coarse_widths(f, g, reach, co);
    for (int level = 0; level < def->levels; level++) {
        /* at most every other vertex per level, so each level halves at
         * most: a coarser level of detail, not one long chord */
        int n = 0, changed = 0;
        for (int j = 0; j < co->n; j++) {
            if (j > 0 && j < co->n - 1 && can_merge(f, co, j, def, peel_grid_cell_size(g)) &&
                !(n > 0 && co->idx[j - 1] != co->idx[n - 1])) {
                changed = 1;
                continue;
            }
            co->idx[n++] = co->idx[j];
        }
        if (!changed)
            break;
        co->n = n;
        co->levels++;
        coarse_widths(f, g, reach, co);
    }
    return build_details(f, co);
}

int peel_merge(const PeelNetwork *net, const PeelGrid *grid, const PeelMergeDef *def,
               double reach, PeelMerged *out, PeelError *err)
{
    memset(out, 0, sizeof *out);
    out->cracks = calloc((size_t)(net->n > 0 ? net->n : 1), sizeof *out->cracks);
    if (!out->cracks) {
        peel_error_set(err, NULL, 0, "out of memory while merging");
        return -1;
    }
    out->n = net->n;
    for (int i = 0; i < net->n; i++) {
        if (merge_crack(&net->cracks[i], grid, def, reach, &out->cracks[i])) {
            peel_merged_free(out);
            peel_error_set(err, NULL, 0, "out of memory while merging");
            return -1;
        }
        out->segments += out->cracks[i].n - 1;
    }
    return 0;
}

void peel_merged_free(PeelMerged *m)
{
    for (int i = 0; i < m->n; i++) {
        free(m->cracks[i].idx);
        free(m->cracks[i].segs);
        free(m->cracks[i].dstart);
        free(m->cracks[i].details);
    }
    free(m->cracks);
    memset(m, 0, sizeof *m);
}

int peel_stations(const PeelCrack *f, const PeelCoarse *co, const PeelCurlDef *curl, PeelStation **out)
{
    PeelStation *st = calloc((size_t)f->n, sizeof *st);
    *out = st;
    if (!st)
        return -1;
    int k = 0;
    double s = 0;
    for (int j = 0; j < co->n; j++) {
        PeelVec2 bj = coarse_bisector(f, co->idx, co->n, j);
        PeelStation *v = &st[k++];
        v->p = f->pts[co->idx[j]];
        v->n = bj;
        for (int sd = 0; sd < 2; sd++) {
            v->wc[sd] = coarse_vertex(f, co, j, sd, PEEL_WIDTH_CRACK);
            v->wa[sd] = coarse_vertex(f, co, j, sd, PEEL_WIDTH_ADHESION);
        }
        if (j == co->n - 1)
            break;
        PeelVec2 a = f->pts[co->idx[j]], b = f->pts[co->idx[j + 1]];
        PeelVec2 ab = peel_v2_sub(b, a), left = peel_v2_left(peel_v2_norm(ab));
        PeelVec2 bn = coarse_bisector(f, co->idx, co->n, j + 1);
        for (int d = co->dstart[j]; d < co->dstart[j + 1]; d++) {
            const PeelDetail *dt = &co->details[d];
            if (f->split[dt->fine])
                continue; /* on the path already: a later junction's */
            double t = dt->t < 0 ? 0 : (dt->t > 1 ? 1 : dt->t);
            PeelStation *w = &st[k++];
            /* the detail restores the fine position and widths */
            w->p = peel_v2_add(peel_v2_add(a, peel_v2_scale(ab, dt->t)), peel_v2_scale(left, dt->offset));
            w->n = peel_v2_norm(peel_v2_lerp(bj, bn, t));
            if (peel_v2_len(w->n) < 0.5)
                w->n = left;
            for (int sd = 0; sd < 2; sd++) {
                w->wc[sd] = fmax(0, lerp(coarse_vertex(f, co, j, sd, PEEL_WIDTH_CRACK),
                                         coarse_vertex(f, co, j + 1, sd, PEEL_WIDTH_CRACK), t) + dt->dwc[sd]);
                w->wa[sd] = fmax(0, lerp(coarse_vertex(f, co, j, sd, PEEL_WIDTH_ADHESION),
                                         coarse_vertex(f, co, j + 1, sd, PEEL_WIDTH_ADHESION), t) + dt->dwa[sd]);
            }
        }
    }
    for (int i = 0; i < k; i++) {
        if (i > 0)
            s += peel_v2_len(peel_v2_sub(st[i].p, st[i - 1].p));
        st[i].s = s;
    }
    /* the detached strip narrows to the opening towards the crack's end
     * points, as theta fades (5); a border end is not an end of the peel */
    for (int i = 0; i < k; i++) {
        double fd = peel_end_fade(f, st[i].s, s, curl->taper);
        for (int sd = 0; sd < 2; sd++) {
            st[i].wa[sd] = st[i].wc[sd] + fmax(0, st[i].wa[sd] - st[i].wc[sd]) * fd;
            /* the strip a curl may take, for the owners to share: whole
             * where it is wide enough to curl, below that fading into the
             * opening (strip^3 / min_width^2); where no curl takes it in
             * the end, it stays (peel_stations_curl_runs) */
            double strip = st[i].wa[sd] - st[i].wc[sd], mw = fmax(curl->min_width, 1e-12);
            st[i].outer[sd] = strip >= mw ? st[i].wa[sd] : st[i].wc[sd] + fmax(0, strip) * (strip / mw) * (strip / mw);
        }
    }
    /* on the concave side of a bend neighbouring peel directions meet:
     * where the directions of two stations meet at t from the path, the
     * strips stop at 0.9 t, so the hinge line advances along the crack
     * and never folds back (the curls and the mask alike) */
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
    return k;
}

double peel_station_strip(const PeelStation *st, int side) { return st->gone[side] ? 0 : st->outer[side] - st->wc[side]; }

void peel_stations_curl_runs(PeelStation *st, int n, double mw)
{
    for (int sd = 0; sd < 2; sd++) {
        int i = 0, done = 0; /* stations before done are settled */
        while (i < n) {
            while (i < n && peel_station_strip(&st[i], sd) < mw)
                i++;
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
            /* [done, i) curls nowhere: its loose paint stays where it lies */
            for (; done < i; done++)
                if (!st[done].gone[sd])
                    st[done].outer[sd] = st[done].wc[sd];
            /* and [i, j) narrows to it at PEEL_STRIP_SLOPE towards a station
             * that does not curl, so the sheet ends in a point, as the mask
             * does, not cut straight across (a barb of bare base beside it)
             * nor fanning out from the crack */
            double s0 = i > 0 ? st[i - 1].s : -1e300, s1 = j < n ? st[j].s : 1e300;
            for (int k = i; k < j; k++)
                if (!st[k].gone[sd])
                    st[k].outer[sd] = fmin(st[k].outer[sd],
                                           st[k].wc[sd] + PEEL_STRIP_SLOPE * fmin(st[k].s - s0, s1 - st[k].s));
            done = i = j;
        }
    }
}

int peel_station_pieces(const PeelStation *a, const PeelStation *b, double max_poly)
{
    int pieces = (int)ceil(peel_v2_len(peel_v2_sub(b->p, a->p)) / max_poly);
    return pieces < 1 ? 1 : pieces;
}

PeelStationRow peel_station_row(const PeelStation *a, const PeelStation *b, double t)
{
    PeelStationRow r = {peel_v2_lerp(a->p, b->p, t), peel_v2_norm(peel_v2_lerp(a->n, b->n, t)), a->s + (b->s - a->s) * t,
                        {0, 0}, {0, 0}};
    for (int sd = 0; sd < 2; sd++) {
        r.wc[sd] = a->wc[sd] + (b->wc[sd] - a->wc[sd]) * t;
        r.outer[sd] = a->outer[sd] + (b->outer[sd] - a->outer[sd]) * t;
    }
    return r;
}

double peel_end_fade(const PeelCrack *c, double s, double total, double taper)
{
    double d = 1e300;
    if (c->ends[0].kind != PEEL_END_BOUNDARY)
        d = fmin(d, s);
    if (c->ends[1].kind != PEEL_END_BOUNDARY)
        d = fmin(d, total - s);
    return d >= taper ? 1 : (d <= 0 ? 0 : d / taper);
}
