#include "model/grid_impl.h"

#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "model/exposure.h"
#include "shape/chart.h"
#include "core/rng.h"
#include "core/alloc.h"

#define BLOCK 8

static void tree_update(PeelGrid *g, int leaf);

static int grid_nx(const PeelSurfaceDef *def) { return (int)ceil(def->width / def->cell_size - 1e-9); }
static int grid_ny(const PeelSurfaceDef *def) { return (int)ceil(def->height / def->cell_size - 1e-9); }
static int tree_leaves(int nb)
{
    int nleaf = 1;
    while (nleaf < nb)
        nleaf *= 2;
    return nleaf;
}

double peel_grid_bytes(const PeelSurfaceDef *def)
{
    double nx = ceil(def->width / def->cell_size - 1e-9), ny = ceil(def->height / def->cell_size - 1e-9);
    double cells = nx * ny, nb = ceil(nx / BLOCK) * ceil(ny / BLOCK);
    /* the tree's leaves are the next power of two: at most twice the blocks */
    double nleaf = nb < 1e9 ? tree_leaves((int)nb) : 2 * nb;
    double grid = cells * (sizeof(PeelCell) + sizeof(int32_t) + 2 * (sizeof(float) + 1)) +
                  (def->paint.has_strength_crack ? cells * PEEL_DIRS * sizeof(float) : 0) +
                  2 * nleaf * (sizeof(float) + sizeof(int)) + nb * (1 + sizeof(int)) + sizeof(PeelGrid) +
                  cells * PEEL_DIRS * sizeof(float); /* the simulation's stress before a side released it */
    /* a layer below is simulated while the one above may still be there
     * (a snapshot mid-way), with a byte a cell of where it is exposed; a
     * brittle paint's flakes are found with 4 ints and a byte a cell */
    int brittle = def->paint.brittleness.value > 0;
    for (int k = 0; k + 1 < def->layers; k++)
        brittle |= def->below[k].brittleness.value > 0;
    if (def->layers > 1)
        grid = 2 * grid + cells;
    if (brittle)
        grid += cells * (4 * sizeof(int) + 1);
    /* a chart: a byte a cell of where the chart is not, and its
     * metric where it stretches one way more than another */
    if (def->chart)
        grid += cells * (1 + (def->chart->stretch_max > PEEL_CONFORMAL ? 3 * sizeof(float) : 0));
    /* while it is made: the exposure's cells (exposure.c: place, normals,
     * marks, distance, parts, F) */
    if (PEEL_EXPOSURE_ON(&def->exposure))
        grid += cells * (9 * sizeof(float) + 2 + sizeof(float) + sizeof(PeelExposureParts) +
                         PEEL_EXPOSURE_STRIDE * sizeof(double));
    return grid;
}

/* The paint's two strengths of one cell centre in direction k, as the grid
 * holds them (before the 1e-9 floor). */
typedef struct {
    double sig, sb, sc;
} CellPaint;

static CellPaint cell_paint(const PeelSurfaceDef *def, uint64_t seed, double x, double y)
{
    CellPaint p;
    p.sig = peel_field_eval(&def->paint.stress, x, y, def->width, def->height, def->wrap, seed ^ 0x51);
    p.sb = peel_field_eval(&def->paint.strength_break, x, y, def->width, def->height, def->wrap, seed ^ 0x5b);
    p.sc = def->paint.has_strength_crack
               ? peel_field_eval(&def->paint.strength_crack, x, y, def->width, def->height, def->wrap, seed ^ 0x5c)
               : 0;
    return p;
}

static double crack_strength(const PeelSurfaceDef *def, const CellPaint *p, int k)
{
    double b = p->sb * def->paint.strength_break.dir[k];
    return def->paint.has_strength_crack ? p->sc * def->paint.strength_crack.dir[k]
                                         : b * def->paint.strength_crack_factor;
}

int peel_grid_strength_violation(const PeelSurfaceDef *def, double *x, double *y, double *sc,
                                 double *sb)
{
    if (!def->paint.has_strength_crack)
        return 0;
    const PeelFieldDef *f[2] = {&def->paint.strength_crack, &def->paint.strength_break};
    int plain = 1;
    for (int i = 0; i < 2; i++)
        plain &= !f[i]->texture.file && !f[i]->noise.enabled;
    uint64_t seed = peel_hash64((uint64_t)def->seed);
    int nx = grid_nx(def), ny = grid_ny(def);
    for (int j = 0; j < (plain ? 1 : ny); j++)
        for (int i = 0; i < (plain ? 1 : nx); i++) {
            double cx = (i + 0.5) * def->cell_size, cy = (j + 0.5) * def->cell_size;
            CellPaint p = cell_paint(def, seed, cx, cy);
            for (int k = 0; k < PEEL_DIRS; k++) {
                double b = p.sb * def->paint.strength_break.dir[k], c = crack_strength(def, &p, k);
                if (c > b * (1 + 1e-9)) {
                    *x = cx;
                    *y = cy;
                    *sc = c;
                    *sb = b;
                    return 1;
                }
            }
        }
    return 0;
}

void peel_grid_dims(const PeelGrid *g, int *nx, int *ny)
{
    *nx = g->nx;
    *ny = g->ny;
}

double peel_grid_cell_size(const PeelGrid *g) { return g->h; }
int peel_grid_crack_of(const PeelGrid *g, int cell) { return g->cells[cell].crack; }

PeelAdhesion peel_grid_adhesion(const PeelGrid *g, int cell)
{
    return g->cells[cell].detached != PEEL_CELL_ATTACHED ? PEEL_DETACHED : PEEL_ATTACHED;
}

int peel_grid_detached_cells(const PeelGrid *g)
{
    int n = 0;
    for (size_t i = 0; i < (size_t)g->nx * g->ny; i++)
        n += peel_grid_adhesion(g, (int)i) == PEEL_DETACHED;
    return n;
}

/* A chart on the grid (docs/model.md, "Meshes"): where a cell centre lies
 * on no triangle the cell is off the object, a border that bears no stress
 * and that no crack enters; on the object the relaxation distance is the
 * paint's over the triangle's scale, so that it is the same length on the
 * object everywhere, and where the chart stretches one way more than
 * another the cell keeps its triangle's metric. A cell beside the chart's
 * edge, as one beside the border, starts no crack. */
static int apply_chart(PeelGrid *g, const PeelChart *chart)
{
    size_t n = (size_t)g->nx * g->ny;
    if (!(g->outside = calloc(n, 1)))
        return -1;
    if (chart->stretch_max > PEEL_CONFORMAL && !(g->metric = malloc(sizeof *g->metric * 3 * n)))
        return -1;
    for (size_t c = 0; c < n; c++) {
        PeelVec2 q = peel_grid_cell_centre(g, (int)c);
        double b[3];
        PeelCell *cell = &g->cells[c];
        int t = peel_chart_locate(chart, q.x, q.y, 1, b);
        if (t < 0) {
            g->outside[c] = 1;
            if (g->metric)
                g->metric[3 * c] = 1, g->metric[3 * c + 1] = 0, g->metric[3 * c + 2] = 1;
            peel_cell_shield(cell);
            continue;
        }
        const int *v = &chart->tri[3 * (size_t)t];
        if (g->metric)
            for (int k = 0; k < 3; k++)
                g->metric[3 * c + k] = (float)chart->tmetric[3 * (size_t)t + k];
        double scale = b[0] * chart->vscale[v[0]] + b[1] * chart->vscale[v[1]] + b[2] * chart->vscale[v[2]];
        scale = fmin(fmax(scale, chart->scale_min), chart->scale_max);
        cell->dr = (float)fmax(cell->dr / scale, g->h * 0.5);
    }
    for (int j = 0; j < g->ny; j++)
        for (int i = 0; i < g->nx; i++) {
            if (!g->outside[(size_t)j * g->nx + i])
                continue;
            for (int dj = -1; dj <= 1; dj++)
                for (int di = -1; di <= 1; di++) {
                    int ii = peel_axis_step(i + di, g->nx, g->wrap[0]), jj = peel_axis_step(j + dj, g->ny, g->wrap[1]);
                    if (ii >= 0 && jj >= 0)
                        g->cells[(size_t)jj * g->nx + ii].no_birth = 1;
                }
        }
    return 0;
}

int peel_grid_off_chart(const PeelGrid *g, int cell) { return g->outside && cell >= 0 && g->outside[cell]; }

void peel_grid_destroy(PeelGrid *g)
{
    if (!g)
        return;
    free(g->owner);
    free(g->loose);
    free(g->nloose);
    free(g->outside);
    free(g->metric);
    free(g->cells);
    free(g->sc);
    free(g->tree);
    free(g->tree_cell);
    free(g->dirty);
    free(g->dirty_list);
    free(g);
}

/* The grid's arrays for def's size, owners and loose edges at their "none"
 * values, every block dirty and the tree empty. -1: no memory (the grid
 * is then for peel_grid_destroy). */
static int grid_alloc(PeelGrid *g, const PeelSurfaceDef *def)
{
    size_t n = (size_t)g->nx * g->ny;
    g->cells = calloc(n, sizeof *g->cells);
    g->owner = malloc(sizeof *g->owner * n);
    for (size_t i = 0; g->owner && i < n; i++)
        g->owner[i] = PEEL_NO_CRACK;
    g->loose = malloc(sizeof *g->loose * 2 * n);
    for (size_t i = 0; g->loose && i < 2 * n; i++)
        g->loose[i] = -1;
    g->nloose = calloc(2 * n, 1);
    if (def->paint.has_strength_crack && !(g->sc = malloc(sizeof *g->sc * PEEL_DIRS * n)))
        g->cells = (free(g->cells), NULL);
    g->bx = (g->nx + BLOCK - 1) / BLOCK;
    g->by = (g->ny + BLOCK - 1) / BLOCK;
    int nb = g->bx * g->by;
    g->nleaf = tree_leaves(nb);
    g->tree = malloc(sizeof(float) * 2 * (size_t)g->nleaf);
    g->tree_cell = malloc(sizeof(int) * 2 * (size_t)g->nleaf);
    g->dirty = calloc((size_t)nb, 1);
    g->dirty_list = malloc(sizeof(int) * (size_t)nb);
    if (!g->cells || !g->owner || !g->loose || !g->nloose || !g->tree || !g->tree_cell || !g->dirty || !g->dirty_list)
        return -1;
    for (int b = 0; b < nb; b++) {
        g->dirty[b] = 1;
        g->dirty_list[g->n_dirty++] = b;
    }
    for (int i = 0; i < 2 * g->nleaf; i++) {
        g->tree[i] = -1;
        g->tree_cell[i] = -1;
    }
    return 0;
}

/* A cell's strengths times its exposure F (exposure.h): each to its own
 * response; a crack strength of its own stays at most the break strength
 * (4.2), however the two respond. */
static void expose(const PeelPaintDef *paint, double F, CellPaint *p)
{
    p->sb *= peel_field_exposed(&paint->strength_break, F);
    p->sc = fmin(p->sc * peel_field_exposed(&paint->strength_crack, F), p->sb);
}

/* Every cell's paint: the fields sampled at its centre, each times the
 * cell's exposure to its response (F NULL: none). */
static void fill_cells(PeelGrid *g, const PeelSurfaceDef *def, const double *F)
{
    uint64_t seed = peel_hash64((uint64_t)def->seed);
    for (int j = 0; j < g->ny; j++) {
        for (int i = 0; i < g->nx; i++) {
            PeelCell *c = &g->cells[(size_t)j * g->nx + i];
            const double *fc = F ? &F[((size_t)j * g->nx + i) * PEEL_EXPOSURE_STRIDE] : NULL;
            double x = (i + 0.5) * g->h, y = (j + 0.5) * g->h, f = fc ? fc[0] : 1;
            CellPaint p = cell_paint(def, seed, x, y);
            if (fc)
                expose(&def->paint, f, &p);
            c->sb0 = p.sb;
            for (int k = 0; k < PEEL_DIRS; k++) {
                double b = p.sb * def->paint.strength_break.dir[k], sc = crack_strength(def, &p, k);
                /* the stress's exposure is its own in each direction */
                double fs = fc ? peel_field_exposed(&def->paint.stress, fc[1 + k]) : 1;
                c->sigma[k] = (float)(p.sig * def->paint.stress.dir[k] * fs);
                PEEL_ASSERT(peel_cell_sb(g, c, k) == (float)fmax(b, 1e-9));
                if (g->sc)
                    g->sc[((size_t)j * g->nx + i) * PEEL_DIRS + k] = (float)fmax(sc, 1e-9);
            }
            c->sa = (float)(peel_field_eval(&def->paint.adhesion, x, y, def->width, def->height, def->wrap, seed ^ 0x5a) *
                            peel_field_exposed(&def->paint.adhesion, f));
            c->dr = (float)fmax(peel_field_eval(&def->paint.relax_dist, x, y, def->width, def->height, def->wrap, seed ^ 0xd7) *
                                    peel_field_exposed(&def->paint.relax_dist, f),
                                g->h * 0.5);
            c->crack = PEEL_NO_CRACK;
        }
    }
}

int peel_grid_create(const PeelSurfaceDef *def, PeelGrid **out, PeelError *err)
{
    *out = NULL;
    /* the sizes checked where the grid's dimensions are made, whatever
     * made the def: finite, and cells that ints count (as the scene's
     * limits, model/limits.h) */
    double nx = ceil(def->width / def->cell_size - 1e-9), ny = ceil(def->height / def->cell_size - 1e-9);
    if (!(def->cell_size > 0) || !isfinite(def->cell_size) || !(nx >= 1 && ny >= 1 && nx * ny <= 4e9)) {
        peel_error_set(err, NULL, 0, "a grid of %g x %g cells (%g x %g, cells of %g) cannot be made", nx, ny, def->width,
                       def->height, def->cell_size);
        return -1;
    }
    PeelGrid *g = calloc(1, sizeof *g);
    if (!g) {
        peel_error_set(err, NULL, 0, "out of memory for the grid");
        return -1;
    }
    g->h = def->cell_size;
    g->inv_h = 1.0 / g->h;
    g->width = def->width;
    g->height = def->height;
    g->wrap[0] = def->wrap[0];
    g->wrap[1] = def->wrap[1];
    g->nx = grid_nx(def);
    g->ny = grid_ny(def);
    g->sc_factor = def->paint.strength_crack_factor;
    for (int k = 0; k < PEEL_DIRS; k++)
        g->sb_dir[k] = def->paint.strength_break.dir[k];
    g->chart = def->chart;
    int rc = grid_alloc(g, def);
    double *F = NULL;
    if (!rc && peel_exposure_cells(def, g->nx, g->ny, g->h, &F, NULL, err)) {
        peel_grid_destroy(g);
        return -1;
    }
    if (!rc) {
        fill_cells(g, def, F);
        rc = def->chart ? apply_chart(g, def->chart) : 0;
    }
    free(F);
    if (rc) {
        peel_error_set(err, NULL, 0, "out of memory for a grid of %d x %d cells", g->nx, g->ny);
        peel_grid_destroy(g);
        return -1;
    }
    *out = g;
    return 0;
}

/* A cell's four values of q; the break strength is computed into buf. */
static const float *quantity(const PeelGrid *g, size_t cell, PeelQuantity q, float buf[PEEL_DIRS])
{
    const PeelCell *c = &g->cells[cell];
    if (q == PEEL_SIGMA)
        return c->sigma;
    if (q == PEEL_DELTA)
        return c->delta;
    if (q == PEEL_SC && g->sc)
        return g->sc + cell * PEEL_DIRS;
    for (int k = 0; k < PEEL_DIRS; k++)
        buf[k] = peel_cell_sb(g, c, k);
    return buf;
}

void peel_grid_sample(const PeelGrid *g, PeelQuantity q, PeelVec2 p,
                      double out[PEEL_DIRS])
{
    double fx = p.x / g->h - 0.5, fy = p.y / g->h - 0.5;
    double x0 = floor(fx), y0 = floor(fy);
    double ax = fx - x0, ay = fy - y0;
    int i0 = (int)x0, j0 = (int)y0, i1 = i0 + 1, j1 = j0 + 1;
    i0 = peel_grid_col(g, i0), i1 = peel_grid_col(g, i1);
    j0 = peel_grid_row(g, j0), j1 = peel_grid_row(g, j1);
    float buf[4][PEEL_DIRS];
    const float *a = quantity(g, (size_t)j0 * g->nx + i0, q, buf[0]);
    const float *b = quantity(g, (size_t)j0 * g->nx + i1, q, buf[1]);
    const float *c = quantity(g, (size_t)j1 * g->nx + i0, q, buf[2]);
    const float *d = quantity(g, (size_t)j1 * g->nx + i1, q, buf[3]);
    double f = (q == PEEL_SC && !g->sc) ? g->sc_factor : 1.0;
    for (int k = 0; k < PEEL_DIRS; k++)
        out[k] = f * ((a[k] * (1 - ax) + b[k] * ax) * (1 - ay) + (c[k] * (1 - ax) + d[k] * ax) * ay);
}

void peel_dir_weights(double angle, int *k0, int *k1, double *t)
{
    double f = fmod(angle / (M_PI / 4), 4.0);
    if (f < 0)
        f += 4.0;
    int k = (int)floor(f);
    *t = f - k;
    *k0 = k % 4;
    *k1 = (k + 1) % 4;
}

double peel_dir_value(const double v[PEEL_DIRS], double angle)
{
    int k0, k1;
    double t;
    peel_dir_weights(angle, &k0, &k1, &t);
    return v[k0] * (1 - t) + v[k1] * t;
}


static double mean_sc(const PeelGrid *g, PeelVec2 p)
{
    double v[PEEL_DIRS];
    peel_grid_sample(g, PEEL_SC, p, v);
    return (v[0] + v[1] + v[2] + v[3]) * 0.25;
}

PeelVec2 peel_grid_gradient_sc(const PeelGrid *g, PeelVec2 p)
{
    double e = g->h;
    double gx = (mean_sc(g, peel_v2(p.x + e, p.y)) - mean_sc(g, peel_v2(p.x - e, p.y))) / (2 * e);
    double gy = (mean_sc(g, peel_v2(p.x, p.y + e)) - mean_sc(g, peel_v2(p.x, p.y - e))) / (2 * e);
    return peel_v2(gx, gy);
}

double peel_grid_ratio(const PeelGrid *g, int cell)
{
    const PeelCell *c = &g->cells[cell];
    if (c->crack != PEEL_NO_CRACK || c->no_birth)
        return -1;
    double r = 0;
    for (int k = 0; k < PEEL_DIRS; k++) {
        double v = c->sigma[k] / peel_cell_sb(g, c, k);
        if (v > r)
            r = v;
    }
    return r;
}

void peel_grid_touch(PeelGrid *g, int cell)
{
    int i = cell % g->nx, j = cell / g->nx;
    int b = (j / BLOCK) * g->bx + i / BLOCK;
    if (!g->dirty[b]) {
        g->dirty[b] = 1;
        g->dirty_list[g->n_dirty++] = b;
    }
    if (g->fine_dirty) {
        /* a hairline's site reads the cells round it (its one crack
         * beside it, the stress sampled at its centre): the blocks of
         * the cells beside this one too */
        for (int dj = -1; dj <= 1; dj++)
            for (int di = -1; di <= 1; di++) {
                int ii = i + di, jj = j + dj;
                if ((!g->wrap[0] && (ii < 0 || ii >= g->nx)) || (!g->wrap[1] && (jj < 0 || jj >= g->ny)))
                    continue;
                ii = peel_grid_wrap(ii, g->nx), jj = peel_grid_wrap(jj, g->ny);
                g->fine_dirty[(jj / BLOCK) * g->bx + ii / BLOCK] = 1;
            }
    }
}

int peel_grid_block(void) { return BLOCK; }

static void tree_update(PeelGrid *g, int leaf)
{
    int n = g->nleaf + leaf;
    for (n /= 2; n >= 1; n /= 2) {
        int a = 2 * n, b = 2 * n + 1;
        /* ties go to the lower cell index, so the choice never depends
         * on the order of updates */
        int pick = g->tree[a] > g->tree[b] ||
                   (g->tree[a] == g->tree[b] && (unsigned)g->tree_cell[a] <= (unsigned)g->tree_cell[b])
                       ? a : b;
        g->tree[n] = g->tree[pick];
        g->tree_cell[n] = g->tree_cell[pick];
    }
}

void peel_grid_shield(PeelGrid *g, const uint8_t *exposed)
{
    for (int c = 0; c < g->nx * g->ny; c++) {
        if (exposed[c])
            continue;
        peel_cell_shield(&g->cells[c]);
        peel_grid_touch(g, c);
    }
}

double peel_grid_max_ratio(PeelGrid *g, int *cell)
{
    for (int d = 0; d < g->n_dirty; d++) {
        int b = g->dirty_list[d];
        g->dirty[b] = 0;
        int bi = b % g->bx, bj = b / g->bx;
        float best = -1;
        int best_cell = -1;
        for (int j = bj * BLOCK; j < (bj + 1) * BLOCK && j < g->ny; j++)
            for (int i = bi * BLOCK; i < (bi + 1) * BLOCK && i < g->nx; i++) {
                int c = j * g->nx + i;
                float r = (float)peel_grid_ratio(g, c);
                if (r > best) {
                    best = r;
                    best_cell = c;
                }
            }
        g->tree[g->nleaf + b] = best;
        g->tree_cell[g->nleaf + b] = best_cell;
        tree_update(g, b);
    }
    g->n_dirty = 0;
    *cell = g->tree_cell[1];
    return g->tree[1];
}

double peel_grid_attached_distance(const PeelGrid *g, PeelVec2 p, PeelVec2 dir,
                                   int own, int side, double max_dist)
{
    /* attached paint must hold over a whole cell (three samples h/2
     * apart): one attached cell in a detached band does not hold a peel */
    double step = g->h * 0.5, first = -1;
    /* where the paint of the last loose sample's cell stops being loose
     * (its loose strip's edge, finer than a cell; HUGE_VAL: the whole
     * cell), so that the attached paint begins there */
    double edge = 0;
    int run = 0;
    for (double d = 0; d < max_dist; d += step) {
        int c = peel_grid_cell_at(g, peel_v2_add(p, peel_v2_scale(dir, d)));
        if (c < 0)
            return first >= 0 ? first : d;
        const PeelCell *cell = &g->cells[c];
        /* detached paint that reaches an older crack is shared with it at
         * the midline: each crack curls its own half, so no two strips
         * claim the same paint. A later crack does not cut paint that had
         * come loose before it (loose paint holds no stress): its cells
         * count as the paint they lie in. */
        if (cell->crack != PEEL_NO_CRACK && cell->crack < own)
            return first >= 0 ? first : 0.5 * d;
        /* and so is paint between two parts of this crack that comes round
         * a surface that closes (a cylinder, a chart's seam, a tile): its
         * own cells past the first few are the midline's other side */
        if (cell->crack == own && d > 2 * g->h && (g->wrap[0] || g->wrap[1]))
            return first >= 0 ? first : 0.5 * d;
        /* paint an older crack detached is that crack's to curl; paint a
         * later crack detached is, for this one, the attached paint it was
         * when this crack was made (so no later crack narrows its peel) */
        int owner = g->owner[c];
        int detached = cell->detached != PEEL_CELL_ATTACHED;
        if (detached && owner != PEEL_NO_CRACK && owner < own)
            return first >= 0 ? first : d;
        int loose = detached && !(owner != PEEL_NO_CRACK && owner > own);
        /* a cell loose only up to its strip's edge is attached beyond it */
        float at = owner == own ? g->loose[2 * (size_t)c + side] : -1;
        if (loose && at >= 0 && d >= at)
            loose = 0;
        if (!loose) {
            if (run++ == 0)
                first = fmin(d, edge);
            if (run >= 3)
                return first;
        } else {
            run = 0;
            first = -1;
            edge = at >= 0 ? at : HUGE_VAL;
        }
    }
    return first >= 0 ? first : max_dist;
}

double peel_grid_side_adhesion(const PeelGrid *g, double reach, int own, PeelVec2 a, PeelVec2 b,
                               PeelVec2 ba, PeelVec2 bb)
{
    double len = peel_v2_len(peel_v2_sub(b, a));
    int m = (int)ceil(len / (g->h * 0.5));
    if (m < 1)
        m = 1;
    PeelVec2 normal = peel_v2_left(peel_v2_norm(peel_v2_sub(b, a)));
    int side = peel_v2_dot(normal, peel_v2_add(ba, bb)) < 0;
    if (side)
        normal = peel_v2_scale(normal, -1);
    /* the mean over the side's marches: a minimum would let one attached
     * cell at a segment's end cancel the whole segment's peel */
    double sum = 0;
    for (int j = 0; j < m; j++) {
        double t = (j + 0.5) / m;
        PeelVec2 q = peel_v2_lerp(a, b, t);
        PeelVec2 r = peel_v2_norm(peel_v2_lerp(ba, bb, t));
        if (peel_v2_len(r) < 0.5)
            r = normal;
        int ci = peel_grid_cell_at(g, q);
        double dr = ci >= 0 ? g->cells[ci].dr : 0;
        sum += peel_grid_attached_distance(g, q, r, own, side, reach * dr);
    }
    return sum / m;
}

/* W_a of the nv - 1 segments of the polyline through k's vertices v[0..nv-1]
 * (v NULL: all of them), into out. */
static void base_widths(const PeelGrid *g, double reach, const PeelCrack *k, const int *v, int nv,
                        PeelSeg *out)
{
    const PeelVec2 *p = k->pts;
#define V(i) (v ? v[i] : (i))
    for (int i = 0; i + 1 < nv; i++) {
        PeelVec2 b0 = peel_bisector(i > 0 ? &p[V(i - 1)] : NULL, p[V(i)], &p[V(i + 1)]);
        PeelVec2 b1 = peel_bisector(&p[V(i)], p[V(i + 1)], i + 2 < nv ? &p[V(i + 2)] : NULL);
        out[i].wa[0] = peel_grid_side_adhesion(g, reach, k->id, p[V(i)], p[V(i + 1)], b0, b1);
        out[i].wa[1] = peel_grid_side_adhesion(g, reach, k->id, p[V(i)], p[V(i + 1)], peel_v2_scale(b0, -1),
                                               peel_v2_scale(b1, -1));
    }
#undef V
    /* four passes: adhesion is found cell by cell */
    peel_widths_smooth(out, nv - 1, PEEL_WIDTH_ADHESION, 4);
}

void peel_grid_adhesion_widths(const PeelGrid *g, double reach, PeelCrack *k)
{
    if (k->n < 2)
        return;
    if (k->fine) {
        /* a hairline took no paint with it: the paint holds at its edge */
        for (int i = 0; i + 1 < k->n; i++)
            k->segs[i].wa[0] = k->segs[i].wa[1] = 0;
        return;
    }
    /* measured on the crack's own path, without the vertices that splits
     * for junctions put in, and handed down to the split segments */
    int *v = malloc(sizeof *v * (size_t)k->n);
    PeelSeg *base = malloc(sizeof *base * (size_t)k->n);
    if (!v || !base) {
        /* no memory: measured on the path as it is */
        free(v);
        free(base);
        base_widths(g, reach, k, NULL, k->n, k->segs);
        return;
    }
    int nv = 0;
    for (int i = 0; i < k->n; i++)
        if (i == 0 || i == k->n - 1 || !k->split[i])
            v[nv++] = i;
    for (int i = 0; i + 1 < nv; i++)
        base[i] = k->segs[v[i]];
    base_widths(g, reach, k, v, nv, base);
    for (int i = 0; i + 1 < nv; i++)
        for (int j = v[i]; j < v[i + 1]; j++)
            for (int sd = 0; sd < 2; sd++)
                k->segs[j].wa[sd] = base[i].wa[sd];
    free(v);
    free(base);
}

