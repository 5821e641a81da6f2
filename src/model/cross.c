/* Cross-cracks, the second generation (not the paper's loop, but its
 * hierarchy: docs/model.md, "Cross-cracks"). A crack relaxes the stress
 * across itself only; the stress along it is left, and where it exceeds
 * the crack strength times sim.cross_strength beside a crack, a new crack
 * starts there from the old one's edge (a notch), runs across it and on
 * until it meets the next crack: the ladders and elongated cells of old
 * paint on wood, the closed cells of plaster. */
#include "model/sim_impl.h"

#include <stdlib.h>
#include <string.h>

#include "shape/chart.h"

/* Like a first crack (sim.c's BORDER_HALO), none starts within this share
 * of D_r of the border (at least a cell): the border is a free edge. */
#define CROSS_BORDER 0.2

/* Whether cell (i, j) is within the border's halo on an axis that has a
 * border (a wrapped one has none). */
static int near_border(const PeelGrid *g, int i, int j, double dr)
{
    double halo = fmax(g->h, CROSS_BORDER * dr);
    double x = (i + 0.5) * g->h, y = (j + 0.5) * g->h;
    return (!g->wrap[0] && (x < halo || g->width - x < halo)) ||
           (!g->wrap[1] && (y < halo || g->height - y < halo));
}

/* The one crack among the 8 cells round (i, j), or -1 when there is none,
 * two (a corner between cracks: a cross-crack there would be a sliver), or
 * a cell off the chart (the edge of the object). */
static int lone_neighbour(const PeelGrid *g, int i, int j)
{
    int found = -1;
    for (int dj = -1; dj <= 1; dj++)
        for (int di = -1; di <= 1; di++) {
            int ii = i + di, jj = j + dj;
            if ((!g->wrap[0] && (ii < 0 || ii >= g->nx)) || (!g->wrap[1] && (jj < 0 || jj >= g->ny)))
                continue;
            int c = peel_grid_wrap(jj, g->ny) * g->nx + peel_grid_wrap(ii, g->nx);
            if (peel_grid_off_chart(g, c))
                return -1;
            int id = g->cells[c].crack;
            if (id == PEEL_NO_CRACK)
                continue;
            if (found >= 0 && found != id)
                return -1;
            found = id;
        }
    return found;
}

/* The ratio that starts a cross-crack in a cell beside a crack: its
 * largest sigma_k / (cross_strength S_c,k). Beside a crack the stress
 * across it is released, so this is the stress along it. */
static double cross_ratio(const Sim *s, double strength, int cell)
{
    const PeelGrid *g = s->g;
    PeelVec2 q = peel_grid_cell_centre(g, cell);
    double sig[PEEL_DIRS], sc[PEEL_DIRS], r = 0;
    peel_grid_sample(g, PEEL_SIGMA, q, sig);
    peel_grid_sample(g, PEEL_SC, q, sc);
    for (int k = 0; k < PEEL_DIRS; k++)
        r = fmax(r, sig[k] / fmax(strength * sc[k], 1e-12));
    return r;
}

/* A hairline's start strength, the reciprocal per cell and direction
 * (Sim.fine_inv): sim.fine_strength S_c,k (S_c,k / m)^grain (m / M)^contrast,
 * m the cell's mean over its directions, M the surface's mean of m.
 * With a grain the hairlines favour the paint's weak direction more than
 * the load does (on wood across the grain: beside a crack across the
 * grain, so they run along it and the cells are long and narrow), with a
 * contrast its weak patches (small cells there, large ones in sound
 * paint): docs/model.md, "Hairlines inside the cells". S_c is fixed over
 * the run, so this is made once. NULL: no memory. */
static const double *fine_inverse(Sim *s)
{
    if (s->fine_inv)
        return s->fine_inv;
    const PeelGrid *g = s->g;
    int n = g->nx * g->ny;
    double *inv = malloc(sizeof *inv * PEEL_DIRS * (size_t)n);
    if (!inv)
        return NULL;
    const PeelSimDef *def = s->def;
    double total = 0;
    for (int c = 0; c < n; c++) {
        double sc[PEEL_DIRS];
        peel_grid_sample(g, PEEL_SC, peel_grid_cell_centre(g, c), sc);
        for (int k = 0; k < PEEL_DIRS; k++)
            inv[PEEL_DIRS * c + k] = fmax(sc[k], 1e-12), total += sc[k];
    }
    double mean = fmax(total / (PEEL_DIRS * (double)n), 1e-12);
    for (int c = 0; c < n; c++) {
        double *v = &inv[PEEL_DIRS * c], sc[PEEL_DIRS] = {v[0], v[1], v[2], v[3]};
        double m = (sc[0] + sc[1] + sc[2] + sc[3]) / PEEL_DIRS;
        double patch = def->fine_contrast > 0 ? pow(m / mean, def->fine_contrast) : 1;
        for (int k = 0; k < PEEL_DIRS; k++)
            v[k] = 1 / (def->fine_strength * sc[k] * patch * peel_fine_grain(sc, sc[k], def->fine_grain));
    }
    return s->fine_inv = inv;
}

/* Whether cell (i, j) may start a cross-crack or a hairline, and beside
 * which crack (-1: none). */
static int site_parent(const PeelGrid *g, int i, int j)
{
    const PeelCell *c = &g->cells[j * g->nx + i];
    if (c->crack != PEEL_NO_CRACK || c->detached != PEEL_CELL_ATTACHED || peel_cell_shielded(c) ||
        near_border(g, i, j, c->dr))
        return -1;
    return lone_neighbour(g, i, j);
}

/* A hairline's ratio in cell ci: its largest sigma_k over its start
 * strength (inv, fine_inverse). */
static double fine_ratio(const PeelGrid *g, const double *inv, int ci)
{
    double sig[PEEL_DIRS], r = 0;
    peel_grid_sample(g, PEEL_SIGMA, peel_grid_cell_centre(g, ci), sig);
    for (int k = 0; k < PEEL_DIRS; k++)
        r = fmax(r, sig[k] * inv[PEEL_DIRS * ci + k]);
    return r;
}

/* The best hairline site of each block the grid marked as changed
 * (PeelGrid.fine_dirty; all of them the first time), then the best of
 * all blocks: the same cell as a scan of the whole grid in cell order
 * finds (the highest ratio, the lowest cell index among equal ones),
 * without looking again at the blocks no crack or release came near. */
static double fine_site(Sim *s, int *cell, int *parent)
{
    PeelGrid *g = s->g;
    const double *inv = fine_inverse(s);
    int B = peel_grid_block(), nb = g->bx * g->by;
    if (inv && !g->fine_dirty) {
        s->fine_best = malloc(sizeof *s->fine_best * (size_t)nb);
        s->fine_cell = malloc(sizeof *s->fine_cell * (size_t)nb);
        s->fine_parent = malloc(sizeof *s->fine_parent * (size_t)nb);
        g->fine_dirty = malloc((size_t)nb);
        if (g->fine_dirty)
            memset(g->fine_dirty, 1, (size_t)nb);
    }
    if (!inv || !s->fine_best || !s->fine_cell || !s->fine_parent || !g->fine_dirty) {
        s->oom = 1;
        return -1;
    }
    for (int b = 0; b < nb; b++) {
        if (!g->fine_dirty[b])
            continue;
        g->fine_dirty[b] = 0;
        int bi = b % g->bx, bj = b / g->bx, best_cell = -1, best_parent = -1;
        double best = -1;
        for (int j = bj * B; j < (bj + 1) * B && j < g->ny; j++)
            for (int i = bi * B; i < (bi + 1) * B && i < g->nx; i++) {
                int id = site_parent(g, i, j);
                if (id < 0)
                    continue;
                double r = fine_ratio(g, inv, j * g->nx + i);
                if (r > best)
                    best = r, best_cell = j * g->nx + i, best_parent = id;
            }
        s->fine_best[b] = best, s->fine_cell[b] = best_cell, s->fine_parent[b] = best_parent;
    }
    double best = -1;
    *cell = *parent = -1;
    for (int b = 0; b < nb; b++) {
        if (s->fine_cell[b] < 0)
            continue;
        if (s->fine_best[b] > best || (s->fine_best[b] == best && s->fine_cell[b] < *cell))
            best = s->fine_best[b], *cell = s->fine_cell[b], *parent = s->fine_parent[b];
    }
    return best;
}

double peel_sim_fine_site_scan(Sim *s, int *cell, int *parent)
{
    const PeelGrid *g = s->g;
    const double *inv = fine_inverse(s);
    double best = -1;
    *cell = *parent = -1;
    for (int j = 0; inv && j < g->ny; j++)
        for (int i = 0; i < g->nx; i++) {
            int id = site_parent(g, i, j);
            if (id < 0)
                continue;
            double r = fine_ratio(g, inv, j * g->nx + i);
            if (r > best)
                best = r, *cell = j * g->nx + i, *parent = id;
        }
    return best;
}

double peel_sim_cross_site(Sim *s, int fine, int *cell, int *parent)
{
    if (fine)
        return fine_site(s, cell, parent);
    const PeelGrid *g = s->g;
    double best = -1, strength = s->def->cross_strength;
    *cell = *parent = -1;
    for (int j = 0; j < g->ny; j++)
        for (int i = 0; i < g->nx; i++) {
            int id = site_parent(g, i, j);
            if (id < 0)
                continue;
            int ci = j * g->nx + i;
            double r = cross_ratio(s, strength, ci);
            if (r > best) {
                best = r;
                *cell = ci;
                *parent = id;
            }
        }
    return best;
}

/* Vertices either side of the join point over which its tangent is
 * taken: about a cell and a half of path, smoother than one segment. */
#define TANGENT_REACH 2

PeelVec2 peel_sim_cross_tangent(const Sim *s, int parent, PeelVec2 at)
{
    const PeelCrack *b = &s->net->cracks[parent];
    int v = 0;
    double best = 1e300;
    for (int i = 0; i < b->n; i++) {
        double d = peel_v2_len(peel_grid_delta(s->g, b->pts[i], at));
        if (d < best)
            best = d, v = i;
    }
    int i0 = v - TANGENT_REACH < 0 ? 0 : v - TANGENT_REACH;
    int i1 = v + TANGENT_REACH > b->n - 1 ? b->n - 1 : v + TANGENT_REACH;
    PeelVec2 t = peel_v2_norm(peel_grid_delta(s->g, b->pts[i0], b->pts[i1]));
    return peel_v2_len(t) > 0.5 ? t : peel_v2(0, 1);
}
