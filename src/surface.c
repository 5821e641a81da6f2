/* A surface: its grid and its simulation, stepped on request; snapshots
 * measure, merge and lay out the stations of what has grown so far. */
#include "peel/surface.h"

#include <stdlib.h>
#include <string.h>
#include "alloc.h"

struct PeelSurface {
    const PeelSurfaceDef *def;
    PeelGrid *grid;
    PeelSim *sim;
    double age; /* reached so far (PeelSnapshot.age) */
    uint8_t *gone; /* the last snapshot's flake raster: gone paint stays gone */
};

int peel_surface_create(const PeelSurfaceDef *def, PeelSurface **out, PeelError *err)
{
    *out = NULL;
    PeelSurface *s = calloc(1, sizeof *s);
    if (!s) {
        peel_error_set(err, NULL, 0, "out of memory for surface '%s'", def->name);
        return -1;
    }
    s->def = def;
    if (peel_grid_create(def, &s->grid, err) ||
        peel_sim_create(s->grid, &def->sim, def->seed, &s->sim, err)) {
        peel_surface_destroy(s);
        return -1;
    }
    *out = s;
    return 0;
}

int peel_surface_step(PeelSurface *s, PeelBudget budget, PeelError *err)
{
    double until = budget.until > 0 && budget.until < 1 ? budget.until : 1;
    int rc = peel_sim_step(s->sim, budget.cracks, until * s->def->age, err);
    if (rc < 0)
        peel_error_set(err, NULL, 0, "out of memory during the simulation of surface '%s'", s->def->name);
    /* the age reached: the one asked for, or (the crack budget ran out
     * first) the earliest with these cracks */
    if (rc == 1)
        s->age = until * s->def->age;
    else if (rc == 0)
        s->age = fmax(s->age, peel_sim_age(s->sim));
    return rc;
}

int peel_surface_cracks(const PeelSurface *s) { return peel_sim_network(s->sim)->n; }
int peel_surface_done(const PeelSurface *s) { return peel_sim_done(s->sim); }
double peel_surface_first_ratio(const PeelSurface *s) { return peel_sim_first_ratio(s->sim); }
const PeelGrid *peel_surface_grid(const PeelSurface *s) { return s->grid; }

void peel_surface_destroy(PeelSurface *s)
{
    if (!s)
        return;
    peel_sim_destroy(s->sim);
    peel_grid_destroy(s->grid);
    free(s->gone);
    free(s);
}

void peel_snapshot_free(PeelSnapshot *snap)
{
    for (int i = 0; snap->stations && i < snap->net.n; i++)
        free(snap->stations[i].st);
    free(snap->stations);
    peel_flakes_free(&snap->flakes);
    peel_merged_free(&snap->merged);
    peel_network_free(&snap->net);
    memset(snap, 0, sizeof *snap);
}

void peel_snapshot_free_paths(PeelSnapshot *snap)
{
    PeelSnapshot keep = *snap;
    peel_snapshot_free(snap);
    snap->width = keep.width;
    snap->height = keep.height;
    snap->cell_size = keep.cell_size;
    snap->done = keep.done;
    snap->age = keep.age;
    snap->wrap[0] = keep.wrap[0];
    snap->wrap[1] = keep.wrap[1];
    snap->sim = keep.sim;
    snap->grid_cells = keep.grid_cells;
    snap->state_bytes = keep.state_bytes;
}

static int snapshot_oom(const PeelSurfaceDef *def, PeelSnapshot *out, PeelError *err)
{
    peel_snapshot_free(out);
    peel_error_set(err, NULL, 0, "out of memory taking a snapshot of surface '%s'", def->name);
    return -1;
}

/* out->net (in place, with its widths) merged on the grid. */
static int snapshot_merge(const PeelSurfaceDef *def, const PeelGrid *grid, PeelSnapshot *out, PeelError *err)
{
    if (!peel_merge(&out->net, grid, &def->merge, def->sim.relax_reach, &out->merged, err))
        return 0;
    peel_snapshot_free(out);
    return -1;
}

/* The stations of every crack (they need no grid). */
static int snapshot_stations(const PeelSurfaceDef *def, PeelSnapshot *out, PeelError *err)
{
    out->stations = calloc((size_t)(out->net.n > 0 ? out->net.n : 1), sizeof *out->stations);
    if (!out->stations)
        return snapshot_oom(def, out, err);
    for (int i = 0; i < out->net.n; i++) {
        const PeelCrack *k = &out->net.cracks[i];
        if (k->n < 2)
            continue;
        int ns = peel_stations(k, &out->merged.cracks[i], &def->curl, &out->stations[i].st);
        if (ns < 0)
            return snapshot_oom(def, out, err);
        out->stations[i].n = ns;
        /* where the paint beside the crack broke off, the base shows over
         * the whole strip (and nothing curls there) */
        for (int j = 0; j < ns; j++) {
            PeelStation *st = &out->stations[i].st[j];
            for (int sd = 0; sd < 2; sd++) {
                st->gone[sd] = out->flakes.gone_cells &&
                               peel_flakes_beside(&out->flakes, st->p, sd ? peel_v2_scale(st->n, -1) : st->n,
                                                  st->wc[sd]);
                if (st->gone[sd])
                    st->outer[sd] = fmax(st->outer[sd], st->wa[sd]);
            }
        }
        /* the base shows, and a peel reaches, only as far as the surface's
         * border: the mask and the curls stop there alike */
        for (int j = 0; j < ns && !(def->wrap[0] && def->wrap[1]); j++) {
            PeelStation *st = &out->stations[i].st[j];
            for (int sd = 0; sd < 2; sd++) {
                PeelVec2 n = sd ? peel_v2_scale(st->n, -1) : st->n;
                /* a wrapped axis has no border */
                n = peel_v2(def->wrap[0] ? 0 : n.x, def->wrap[1] ? 0 : n.y);
                double t = peel_border_distance(st->p, n, def->width, def->height);
                st->outer[sd] = fmin(st->outer[sd], fmax(t, st->wc[sd]));
            }
        }
    }
    return 0;
}

static void snapshot_begin(const PeelSurfaceDef *def, const PeelGrid *grid, PeelSnapshot *out)
{
    memset(out, 0, sizeof *out);
    out->width = def->width;
    out->height = def->height;
    out->cell_size = def->cell_size;
    out->wrap[0] = def->wrap[0];
    out->wrap[1] = def->wrap[1];
    int nx, ny;
    peel_grid_dims(grid, &nx, &ny);
    out->grid_cells = (long long)nx * ny;
    out->state_bytes = peel_grid_bytes(def);
}

int peel_snapshot_build(const PeelSurfaceDef *def, const PeelGrid *grid, const PeelNetwork *net,
                        PeelSnapshot *out, PeelError *err)
{
    snapshot_begin(def, grid, out);
    if (peel_network_copy(net, &out->net))
        return snapshot_oom(def, out, err);
    if (peel_flakes_find(def, grid, NULL, &out->flakes, err)) {
        peel_snapshot_free(out);
        return -1;
    }
    return snapshot_merge(def, grid, out, err) || snapshot_stations(def, out, err) ? -1 : 0;
}

/* The state of the simulation into out: stats, the network (copied, or
 * taken when take is set), adhesion widths measured on the grid. */
static int snapshot_sim(PeelSurface *s, int take, PeelSnapshot *out, PeelError *err)
{
    const PeelSurfaceDef *def = s->def;
    snapshot_begin(def, s->grid, out);
    out->done = peel_sim_done(s->sim);
    out->age = s->age;
    out->sim = peel_sim_stats(s->sim);
    if (take)
        peel_sim_take_network(s->sim, &out->net);
    else if (peel_network_copy(peel_sim_network(s->sim), &out->net))
        return snapshot_oom(def, out, err);
    for (int i = 0; i < out->net.n; i++) {
        PeelCrack *k = &out->net.cracks[i];
        out->state_bytes += k->n * (sizeof(PeelVec2) + sizeof(PeelSeg) + 1.0);
        peel_grid_adhesion_widths(s->grid, def->sim.relax_reach, k);
    }
    if (peel_flakes_find(def, s->grid, s->gone, &out->flakes, err)) {
        peel_snapshot_free(out);
        return -1;
    }
    /* kept for the next snapshot; none gone yet costs nothing */
    if (out->flakes.gone_cells) {
        size_t n = (size_t)out->flakes.nx * out->flakes.ny;
        uint8_t *g = s->gone ? s->gone : malloc(n);
        if (!g)
            return snapshot_oom(def, out, err);
        memcpy(g, out->flakes.cell, n);
        s->gone = g;
    }
    /* a raster with nothing gone is of no use to anyone after */
    if (!out->flakes.gone_cells) {
        free(out->flakes.cell);
        out->flakes.cell = NULL;
    }
    out->state_bytes += out->flakes.cell ? (double)out->flakes.nx * out->flakes.ny : 0;
    return snapshot_merge(def, s->grid, out, err);
}

/* The openings grow with the stress (model.md, "Time"): before the end a
 * crack opens L(age) of its final opening, and its peel, the same strip of
 * paint, lies that much nearer the crack. At the end L = 1: nothing to do. */
static void snapshot_open(PeelSnapshot *out, double L)
{
    for (int i = 0; L < 1 && i < out->net.n; i++) {
        PeelCrack *c = &out->net.cracks[i];
        for (int j = 0; j + 1 < c->n; j++)
            for (int sd = 0; sd < 2; sd++)
                c->segs[j].wc[sd] *= L;
        for (int j = 0; j < out->stations[i].n; j++) {
            PeelStation *st = &out->stations[i].st[j];
            for (int sd = 0; sd < 2; sd++) {
                st->outer[sd] -= (1 - L) * st->wc[sd];
                st->wc[sd] *= L;
            }
        }
    }
}

int peel_surface_snapshot(PeelSurface *s, PeelSnapshot *out, PeelError *err)
{
    if (snapshot_sim(s, 0, out, err) || snapshot_stations(s->def, out, err))
        return -1;
    snapshot_open(out, peel_sim_load(s->sim, s->age));
    return 0;
}

int peel_surface_finish(PeelSurface *s, PeelSnapshot *out, PeelError *err)
{
    int rc = snapshot_sim(s, 1, out, err);
    /* the grid is done with: the stations need only the network, so the
     * peak is the grid or the stations, not both */
    peel_sim_destroy(s->sim);
    peel_grid_destroy(s->grid);
    s->sim = NULL;
    s->grid = NULL;
    return rc || snapshot_stations(s->def, out, err) ? -1 : 0;
}
