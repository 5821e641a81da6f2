/* Regions between the cracks, and which of them broke off (flake.h).
 *
 * A region is found by a breadth-first walk over the cells no crack marks,
 * side by side. While walking, each cell also gets coordinates "unrolled"
 * from the region's first cell (a step across a wrapped edge adds or takes
 * a whole width), so the outline of a region across a seam is one polygon;
 * a region that meets itself unrolled differently runs all the way round
 * and has none. The outline follows the cell edges round the region (the
 * region on the left) and is then moved out half a cell, onto the middle
 * of the crack cells around it. */
#include "model/flake.h"


#include <stdlib.h>
#include <string.h>
#include "core/alloc.h"
#include "model/grid_impl.h"
#include "core/rng.h"

void peel_flakes_free(PeelFlakes *f)
{
    for (int i = 0; i < f->n; i++) {
        free(f->f[i].outline);
        free(f->f[i].cracks);
        free(f->f[i].cells);
    }
    free(f->f);
    free(f->cell);
    memset(f, 0, sizeof *f);
}

int peel_flakes_at(const PeelFlakes *f, PeelVec2 p)
{
    if (!f->cell)
        return PEEL_FLAKE_NONE;
    double inv = 1 / f->h;
    int i = peel_grid_axis(p.x, f->width, f->nx, inv, f->wrap[0]);
    int j = peel_grid_axis(p.y, f->height, f->ny, inv, f->wrap[1]);
    return i < 0 || j < 0 ? PEEL_FLAKE_NONE : f->cell[(size_t)j * f->nx + i];
}

int peel_flakes_beside(const PeelFlakes *f, PeelVec2 p, PeelVec2 dir, double wc)
{
    if (!f->cell)
        return 0;
    /* past the opening, half a cell at a time, over at most two cells of
     * the crack's own */
    for (int k = 1; k <= 4; k++) {
        int c = peel_flakes_at(f, peel_v2_add(p, peel_v2_scale(dir, wc + 0.5 * k * f->h)));
        if (c != PEEL_FLAKE_CRACK && c != PEEL_FLAKE_CRACK_GONE)
            return c == PEEL_FLAKE_GONE;
        /* a crack's cell with no paint round it: the crack runs beside
         * another inside a flake (or between two), whose paint is gone */
        if (c == PEEL_FLAKE_CRACK_GONE)
            return 1;
    }
    return 0;
}

double peel_flakes_reach(const PeelFlakes *f, PeelVec2 p, PeelVec2 dir, double wc)
{
    if (!f->cell)
        return 0;
    for (int k = 1; k <= 4; k++) {
        double d = wc + 0.5 * k * f->h;
        int c = peel_flakes_at(f, peel_v2_add(p, peel_v2_scale(dir, d)));
        if (c != PEEL_FLAKE_CRACK)
            return c == PEEL_FLAKE_GONE || c == PEEL_FLAKE_CRACK_GONE ? d + 0.5 * f->h : 0;
    }
    return 0;
}

/* 1 for a gone cell (i, j), clamped or wrapped at the edges */
static double gone(const PeelFlakes *f, int i, int j)
{
    int c = f->cell[(size_t)peel_axis_clamp(j, f->ny, f->wrap[1]) * f->nx + peel_axis_clamp(i, f->nx, f->wrap[0])];
    return c == PEEL_FLAKE_GONE || c == PEEL_FLAKE_CRACK_GONE;
}

/* A crack's cells with no paint round them (the 8 cells about, on the
 * surface) and some gone: the base shows there as in the flake. In place:
 * a cell marked so is neither paint nor gone to the cells after it, as it
 * was not before. */
static void crack_cells_gone(PeelFlakes *f)
{
    int nx = f->nx, ny = f->ny;
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            size_t c = (size_t)j * nx + i;
            if (f->cell[c] != PEEL_FLAKE_CRACK)
                continue;
            int paint = 0, gone_next = 0;
            for (int dj = -1; dj <= 1; dj++)
                for (int di = -1; di <= 1; di++) {
                    int a = peel_axis_step(i + di, nx, f->wrap[0]), b = peel_axis_step(j + dj, ny, f->wrap[1]);
                    if (a < 0 || b < 0)
                        continue;
                    int v = f->cell[(size_t)b * nx + a];
                    paint |= v == PEEL_FLAKE_NONE;
                    gone_next |= v == PEEL_FLAKE_GONE;
                }
            if (!paint && gone_next)
                f->cell[c] = PEEL_FLAKE_CRACK_GONE;
        }
}

double peel_flakes_cover(const PeelFlakes *f, PeelVec2 p)
{
    if (!f->cell || f->gone_cells == 0)
        return 0;
    double x = p.x / f->h - 0.5, y = p.y / f->h - 0.5;
    int i = peel_grid_floor(x), j = peel_grid_floor(y);
    double tx = x - i, ty = y - j;
    return (1 - ty) * ((1 - tx) * gone(f, i, j) + tx * gone(f, i + 1, j)) +
           ty * ((1 - tx) * gone(f, i, j + 1) + tx * gone(f, i + 1, j + 1));
}

typedef struct {
    const PeelGrid *g;
    int nx, ny;
    int *queue;   /* the walk, a region's cells in a row */
    int *ux, *uy; /* unrolled coordinates, by position in the queue */
    int *pos;     /* position in the queue of each cell walked, -1 not yet */
} Walk;

/* The neighbour of cell (i, j) in direction d (0 +x, 1 +y, 2 -x, 3 -y):
 * its index, or -1 past a border; *si, *sj the unrolled step. */
static int neighbour(const Walk *w, int i, int j, int d, int *si, int *sj)
{
    static const int dx[4] = {1, 0, -1, 0}, dy[4] = {0, 1, 0, -1};
    int a = peel_axis_step(i + dx[d], w->nx, w->g->wrap[0]), b = peel_axis_step(j + dy[d], w->ny, w->g->wrap[1]);
    *si = dx[d], *sj = dy[d];
    return a < 0 || b < 0 ? -1 : b * w->nx + a;
}

/* One directed cell edge of the outline, from corner (x0, y0) to (x1, y1)
 * in unrolled cell units. */
typedef struct {
    int x0, y0, x1, y1;
    int used;
} Edge;

static int edge_cmp(const void *a, const void *b)
{
    const Edge *p = a, *q = b;
    if (p->x0 != q->x0)
        return p->x0 < q->x0 ? -1 : 1;
    if (p->y0 != q->y0)
        return p->y0 < q->y0 ? -1 : 1;
    return 0;
}

static int find_from(const Edge *e, int n, int x, int y)
{
    int lo = 0, hi = n;
    while (lo < hi) {
        int m = (lo + hi) / 2;
        if (e[m].x0 < x || (e[m].x0 == x && e[m].y0 < y))
            lo = m + 1;
        else
            hi = m;
    }
    return lo;
}

/* Every side of a cell of the region in queue[q0, q1) (unrolled) with no
 * region cell beyond it, counter-clockwise round the cell (the region lies
 * on the edge's left), sorted by their first corner, into *out. Returns
 * how many, -1 with no memory. */
static int region_edges(const Walk *w, int q0, int q1, Edge **out)
{
    int x0 = w->ux[q0], x1 = x0, y0 = w->uy[q0], y1 = y0;
    for (int q = q0; q < q1; q++) {
        x0 = w->ux[q] < x0 ? w->ux[q] : x0, x1 = w->ux[q] > x1 ? w->ux[q] : x1;
        y0 = w->uy[q] < y0 ? w->uy[q] : y0, y1 = w->uy[q] > y1 ? w->uy[q] : y1;
    }
    /* a bitmap of the unrolled region with a margin of one */
    int bw = x1 - x0 + 3, bh = y1 - y0 + 3;
    uint8_t *in = calloc((size_t)bw * bh, 1);
    Edge *e = malloc(sizeof *e * (size_t)4 * (q1 - q0));
    int ne = 0;
    if (!in || !e) {
        free(in);
        free(e);
        return -1;
    }
    for (int q = q0; q < q1; q++)
        in[(size_t)(w->uy[q] - y0 + 1) * bw + (w->ux[q] - x0 + 1)] = 1;
    for (int y = 1; y < bh - 1; y++)
        for (int x = 1; x < bw - 1; x++) {
            if (!in[(size_t)y * bw + x])
                continue;
            int cx = x + x0 - 1, cy = y + y0 - 1;
            if (!in[(size_t)(y - 1) * bw + x])
                e[ne++] = (Edge){cx, cy, cx + 1, cy, 0};
            if (!in[(size_t)y * bw + x + 1])
                e[ne++] = (Edge){cx + 1, cy, cx + 1, cy + 1, 0};
            if (!in[(size_t)(y + 1) * bw + x])
                e[ne++] = (Edge){cx + 1, cy + 1, cx, cy + 1, 0};
            if (!in[(size_t)y * bw + x - 1])
                e[ne++] = (Edge){cx, cy + 1, cx, cy, 0};
        }
    free(in);
    qsort(e, (size_t)ne, sizeof *e, edge_cmp);
    *out = e;
    return ne;
}

/* The outer boundary through the sorted edges, one point a corner where
 * it turns, into *pts (which it may allocate even when it fails to
 * close). It starts at the lowest-leftmost corner, which only it reaches
 * (sorted first). Returns the point count (0: not closed), -1 with no
 * memory. */
static int trace_edges(Edge *e, int ne, PeelVec2 **pts)
{
    int np = 0, cap = 0, k = 0, guard = 0;
    int px = 0, py = 0; /* direction of the edge before */
    for (;;) {
        Edge *c = &e[k];
        c->used = 1;
        int dx = c->x1 - c->x0, dy = c->y1 - c->y0;
        if (np == 0 || dx != px || dy != py) {
            if (peel_array_reserve(pts, &cap, np + 1, sizeof **pts))
                return -1;
            (*pts)[np++] = peel_v2(c->x0, c->y0);
        }
        px = dx, py = dy;
        /* next: of the edges leaving this corner, the one turning most to
         * the left (where two cells meet at a corner only, this keeps the
         * region's cells apart, as the walk, side by side, does) */
        int f = find_from(e, ne, c->x1, c->y1), best = -1, best_turn = 9;
        for (int m = f; m < ne && e[m].x0 == c->x1 && e[m].y0 == c->y1; m++) {
            int ex = e[m].x1 - e[m].x0, ey = e[m].y1 - e[m].y0;
            int cross = dx * ey - dy * ex, dot = dx * ex + dy * ey;
            int turn = cross > 0 ? 0 : (dot > 0 ? 1 : (cross < 0 ? 2 : 3));
            if (turn < best_turn)
                best_turn = turn, best = m;
        }
        if (best < 0 || ++guard > ne)
            return 0; /* not closed: no outline */
        if (best == 0)
            return np;
        k = best;
    }
}

/* The traced corners (cell units) out by half a cell, each along the
 * outward normals of its two edges (the region is on the left, so outward
 * is to the right), in scene units, clipped to the surface on axes that
 * do not wrap. */
static void outline_place(PeelVec2 *pts, int np, const PeelGrid *g, double h, double width, double height)
{
    for (int i = 0; i < np; i++) {
        PeelVec2 a = pts[(i + np - 1) % np], b = pts[i], c = pts[(i + 1) % np];
        PeelVec2 d0 = peel_v2_norm(peel_v2_sub(b, a)), d1 = peel_v2_norm(peel_v2_sub(c, b));
        PeelVec2 n0 = peel_v2(d0.y, -d0.x), n1 = peel_v2(d1.y, -d1.x);
        /* every point is a corner (the walk starts at one, and straight
         * runs are one edge) */
        PeelVec2 o = peel_v2_add(n0, n1);
        pts[i].x = (b.x + 0.5 * o.x) * h;
        pts[i].y = (b.y + 0.5 * o.y) * h;
    }
    for (int i = 0; i < np; i++) {
        if (!g->wrap[0])
            pts[i].x = fmin(fmax(pts[i].x, 0), width);
        if (!g->wrap[1])
            pts[i].y = fmin(fmax(pts[i].y, 0), height);
    }
}

/* The outer outline of the region in queue[q0, q1) (unrolled), moved out
 * half a cell and clipped to the surface on axes that do not wrap. Returns
 * the point count (0 when it cannot be traced), -1 with no memory. */
static int outline(const Walk *w, int q0, int q1, double h, double width, double height,
                   PeelVec2 **out)
{
    *out = NULL;
    Edge *e;
    int ne = region_edges(w, q0, q1, &e);
    if (ne < 0)
        return -1;
    PeelVec2 *pts = NULL;
    int np = trace_edges(e, ne, &pts);
    free(e);
    if (np < 0) {
        free(pts);
        return -1;
    }
    outline_place(pts, np, w->g, h, width, height);
    *out = pts;
    return np;
}

static int int_cmp(const void *a, const void *b)
{
    int p = *(const int *)a, q = *(const int *)b;
    return p < q ? -1 : p > q;
}

/* Region queue[q0, q1) as a flake: its outline (when traced: a region all
 * the way round a wrapped surface has none), area, the cracks around it. */
static int make_flake(const Walk *w, int q0, int q1, int traced, PeelFlake *fl)
{
    const PeelGrid *g = w->g;
    memset(fl, 0, sizeof *fl);
    int cap = 0, halves = 0;
    for (int q = q0; q < q1; q++) {
        int c = w->queue[q], i = c % w->nx, j = c / w->nx;
        for (int d = 0; d < 4; d++) {
            int si, sj, b = neighbour(w, i, j, d, &si, &sj);
            if (b < 0 || g->cells[b].crack == PEEL_NO_CRACK)
                continue;
            halves++;
            if (peel_array_reserve(&fl->cracks, &cap, fl->n_cracks + 1, sizeof *fl->cracks))
                return -1;
            fl->cracks[fl->n_cracks++] = g->cells[b].crack;
        }
    }
    qsort(fl->cracks, (size_t)fl->n_cracks, sizeof *fl->cracks, int_cmp);
    int m = 0;
    for (int k = 0; k < fl->n_cracks; k++)
        if (m == 0 || fl->cracks[m - 1] != fl->cracks[k])
            fl->cracks[m++] = fl->cracks[k];
    fl->n_cracks = m;
    fl->area = g->h * g->h * ((q1 - q0) + 0.5 * halves);
    fl->cells = malloc(sizeof *fl->cells * 2 * (size_t)(q1 - q0));
    if (!fl->cells)
        return -1;
    fl->n_cells = q1 - q0;
    for (int q = q0; q < q1; q++)
        fl->cells[2 * (q - q0)] = w->ux[q], fl->cells[2 * (q - q0) + 1] = w->uy[q];
    int np = traced ? outline(w, q0, q1, g->h, g->width, g->height, &fl->outline) : 0;
    if (np < 0)
        return -1;
    fl->n = np;
    return 0;
}

/* Walks the region of start, side by side, onto the queue from *qn (each
 * cell's unrolled coordinates with it), counting its loose cells and
 * whether any was gone in `was`. Returns 1 when it meets itself unrolled
 * differently: it runs all the way round a wrapped surface. */
static int walk_region(Walk *w, int start, int *qn, const uint8_t *was, long long *loose, int *kept)
{
    const PeelGrid *g = w->g;
    int nx = w->nx, q0 = *qn, round = 0;
    w->queue[*qn] = start, w->ux[*qn] = start % nx, w->uy[*qn] = start / nx;
    w->pos[start] = (*qn)++;
    for (int q = q0; q < *qn; q++) {
        int c = w->queue[q], i = c % nx, j = c / nx;
        *loose += g->cells[c].detached == PEEL_CELL_DETACHED;
        *kept |= was && was[c] == PEEL_FLAKE_GONE;
        for (int d = 0; d < 4; d++) {
            int si, sj, b = neighbour(w, i, j, d, &si, &sj);
            if (b < 0 || g->cells[b].crack != PEEL_NO_CRACK)
                continue;
            int bx = w->ux[q] + si, by = w->uy[q] + sj;
            if (w->pos[b] >= 0) {
                /* met again, unrolled elsewhere: all the way round */
                if (w->ux[w->pos[b]] != bx || w->uy[w->pos[b]] != by)
                    round = 1;
                continue;
            }
            w->queue[*qn] = b, w->ux[*qn] = bx, w->uy[*qn] = by;
            w->pos[b] = (*qn)++;
        }
    }
    return round;
}

/* Whether the region queue[q0, q1) with `loose` loose cells breaks off:
 * loose all over, any brittle paint goes; partly loose, the more brittle
 * paint the less loose it needs to be. */
static int region_breaks_off(const PeelSurfaceDef *def, const Walk *w, int q0, int q1, long long loose,
                             uint64_t seed)
{
    if (!(loose > 0))
        return 0;
    int nx = w->nx, size = q1 - q0;
    double h = w->g->h, b = 0;
    for (int q = q0; q < q1; q++) {
        int c = w->queue[q];
        b += peel_field_eval(&def->paint.brittleness, (c % nx + 0.5) * h, (c / nx + 0.5) * h, def->width,
                             def->height, def->wrap, seed);
    }
    b = fmin(fmax(b / size, 0), 1);
    return b > 0 && (double)loose / size >= 1 - 0.5 * b - 1e-12;
}

/* Region queue[q0, q1) breaks off: its cells gone, a flake listed for
 * it (traced: it has an outline). 0, or -1 with no memory. */
static int gone_region(const Walk *w, int q0, int q1, int traced, PeelFlakes *out, int *cap)
{
    for (int q = q0; q < q1; q++)
        out->cell[w->queue[q]] = PEEL_FLAKE_GONE;
    out->gone_cells += q1 - q0;
    if (peel_array_reserve(&out->f, cap, out->n + 1, sizeof *out->f))
        return -1;
    return make_flake(w, q0, q1, traced, &out->f[out->n++]);
}

/* Whether a gone cell lies within two cells (either way, on the surface)
 * of a cell of region queue[q0, q1). */
static int near_gone(const Walk *w, int q0, int q1, const PeelFlakes *out)
{
    for (int q = q0; q < q1; q++) {
        int c = w->queue[q], i = c % w->nx, j = c / w->nx;
        for (int dj = -2; dj <= 2; dj++)
            for (int di = -2; di <= 2; di++) {
                int a = peel_axis_step(i + di, w->nx, w->g->wrap[0]), b = peel_axis_step(j + dj, w->ny, w->g->wrap[1]);
                if (a >= 0 && b >= 0 && out->cell[(size_t)b * w->nx + a] == PEEL_FLAKE_GONE)
                    return 1;
            }
    }
    return 0;
}

int peel_flakes_find(const PeelSurfaceDef *def, const PeelGrid *g, const uint8_t *was,
                     PeelFlakes *out, PeelError *err)
{
    memset(out, 0, sizeof *out);
    int nx = g->nx, ny = g->ny;
    size_t n = (size_t)nx * ny;
    out->nx = nx, out->ny = ny, out->h = g->h;
    out->width = g->width, out->height = g->height;
    out->wrap[0] = g->wrap[0], out->wrap[1] = g->wrap[1];
    /* paint of no brittleness (the default) never breaks off */
    if (!(def->paint.brittleness.value > 0))
        return 0;
    Walk w = {g, nx, ny, malloc(n * sizeof(int)), malloc(n * sizeof(int)), malloc(n * sizeof(int)),
              malloc(n * sizeof(int))};
    out->cell = calloc(n, 1);
    int cap = 0, rc = -1, nsmall = 0, small_cap = 0, *small = NULL; /* small regions kept: q0, q1, round */
    if (!w.queue || !w.ux || !w.uy || !w.pos || !out->cell)
        goto done;
    for (size_t c = 0; c < n; c++) {
        w.pos[c] = -1;
        if (g->cells[c].crack != PEEL_NO_CRACK)
            out->cell[c] = PEEL_FLAKE_CRACK;
    }
    uint64_t seed = peel_hash64((uint64_t)def->seed) ^ 0xb7;
    int qn = 0;
    for (size_t start = 0; start < n; start++) {
        if (w.pos[start] >= 0 || g->cells[start].crack != PEEL_NO_CRACK)
            continue;
        int q0 = qn, kept = 0;
        long long loose = 0;
        int round = walk_region(&w, (int)start, &qn, was, &loose, &kept);
        if (!kept && !region_breaks_off(def, &w, q0, qn, loose, seed)) {
            if (qn - q0 < def->flake.min_cells) {
                if (peel_array_reserve(&small, &small_cap, 3 * (nsmall + 1), sizeof *small))
                    goto done;
                small[3 * nsmall] = q0, small[3 * nsmall + 1] = qn, small[3 * nsmall + 2] = round;
                nsmall++;
            }
            continue;
        }
        if (gone_region(&w, q0, qn, !round, out, &cap))
            goto done;
    }
    /* a sliver of paint, a region of fewer than flake.min_cells cells,
     * with a flake within two cells of it (across a crack's cells), went
     * with that flake: nothing held it but its neighbours (a raster of
     * such bits drew squares of paint inside the bare patches) */
    /* (the flakes that broke off on their own decide: no sliver takes
     * another with it) */
    int going = 0;
    for (int k = 0; k < nsmall; k++)
        if (near_gone(&w, small[3 * k], small[3 * k + 1], out))
            small[3 * going] = small[3 * k], small[3 * going + 1] = small[3 * k + 1],
                     small[3 * going + 2] = small[3 * k + 2], going++;
    for (int k = 0; k < going; k++)
        if (gone_region(&w, small[3 * k], small[3 * k + 1], !small[3 * k + 2], out, &cap))
            goto done;
    free(small);
    small = NULL;
    if (out->gone_cells)
        crack_cells_gone(out);
    rc = 0;
done:
    free(small);
    free(w.queue), free(w.ux), free(w.uy), free(w.pos);
    if (rc) {
        peel_flakes_free(out);
        peel_error_set(err, NULL, 0, "out of memory finding the flakes of surface '%s'", def->name);
    }
    return rc;
}
