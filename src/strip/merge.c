/* Segment merging (4.6): each crack's path coarsened level by level where
 * it runs nearly straight, with the detail records that restore the fine
 * path from the coarse one. */
#include "strip/merge.h"

#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"

PeelVec2 peel_coarse_bisector(const PeelCrack *f, const PeelCoarse *co, int j)
{
    const int *idx = co->idx;
    return peel_bisector(j > 0 ? &f->pts[idx[j - 1]] : NULL, f->pts[idx[j]],
                         j < co->n - 1 ? &f->pts[idx[j + 1]] : NULL);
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
        /* one of the crack's own segments that later junctions split:
         * its adhesion widths as the grid measured them on the crack's
         * own path (handed down to the split pieces, smoothed). Measured
         * again here, unsmoothed, they changed when a younger crack ran
         * into it, and with them which vertices merge, the peel
         * directions and the strips: its curls sank between frames */
        int own = 1;
        for (int k = co->idx[j] + 1; k < co->idx[j + 1] && own; k++)
            own = f->split[k];
        if (own) {
            cs->wa[0] = f->segs[co->idx[j]].wa[0];
            cs->wa[1] = f->segs[co->idx[j]].wa[1];
            continue;
        }
        PeelVec2 a = f->pts[co->idx[j]], b = f->pts[co->idx[j + 1]];
        PeelVec2 ba = peel_coarse_bisector(f, co, j);
        PeelVec2 bb = peel_coarse_bisector(f, co, j + 1);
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

double peel_coarse_width(const PeelCrack *f, const PeelCoarse *co, int j, int side, PeelWidth which)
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
                             lerp(peel_coarse_width(f, co, j, s, PEEL_WIDTH_CRACK),
                                  peel_coarse_width(f, co, j + 1, s, PEEL_WIDTH_CRACK), t);
                dt->dwa[s] = peel_crack_vertex_width(f, k, PEEL_WIDTH_ADHESION, s) -
                             lerp(peel_coarse_width(f, co, j, s, PEEL_WIDTH_ADHESION),
                                  peel_coarse_width(f, co, j + 1, s, PEEL_WIDTH_ADHESION), t);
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
