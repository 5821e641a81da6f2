/* A surface: its grid and its simulation, stepped on request; snapshots
 * measure, merge and lay out the stations of what has grown so far. */
#include "strip/surface.h"

#include <stdlib.h>
#include <string.h>
#include "core/alloc.h"

struct PeelSurface {
    const PeelSurfaceDef *def;
    PeelGrid *grid;
    PeelSim *sim;
    double age; /* reached so far (PeelSnapshot.age) */
    uint8_t *gone; /* the last snapshot's flake raster: gone paint stays gone */
    PeelSurfaceDef below[PEEL_MAX_LAYERS - 1]; /* the layers under the top one, as
                                                * surfaces of their own paint */
    PeelStop stop; /* asked while a snapshot cuts the strips */
};

void peel_surface_set_stop(PeelSurface *s, PeelStop stop) { s->stop = stop; }

int peel_surface_create(const PeelSurfaceDef *def, PeelSurface **out, PeelError *err)
{
    *out = NULL;
    PeelSurface *s = calloc(1, sizeof *s);
    if (!s) {
        peel_error_set(err, NULL, 0, "out of memory for surface '%s'", def->name);
        return -1;
    }
    s->def = def;
    /* each layer below: the surface with that layer's paint and a seed of
     * its own (docs/model.md, "Layers") */
    for (int k = 0; k + 1 < def->layers; k++) {
        s->below[k] = *def;
        s->below[k].paint = def->below[k];
        s->below[k].layers = 1;
        s->below[k].seed = (long long)(((uint64_t)def->seed + 7919u * (uint64_t)(k + 1)) & 0xffffffffu);
    }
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
    for (int k = 0; k < snap->n_below; k++)
        peel_snapshot_free(&snap->below[k]);
    free(snap->below);
    peel_stations_free(snap->stations, snap->net.n);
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
    snap->chart = keep.chart;
    snap->sim = keep.sim;
    snap->grid_cells = keep.grid_cells;
    snap->n_below = 0; /* the layers below went with the paths */
    snap->state_bytes = keep.state_bytes;
}

PeelMap peel_surface_map(const PeelSurfaceDef *def)
{
    return def->chart                            ? peel_map_mesh(def->chart)
           : def->shape == PEEL_SHAPE_CYLINDER ? peel_map_cylinder(def->radius)
                                                : peel_map_plane();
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

/* The stations of every crack (they need no grid), opened L of the way
 * and grown as by out->age (stations.h); stop (or NULL) asked while the
 * strips are cut. */
static int snapshot_stations(const PeelSurfaceDef *def, PeelSnapshot *out, double L, const PeelStop *stop,
                             PeelError *err)
{
    PeelMap map = peel_surface_map(def);
    int rc = peel_stations_build(def, &map, &out->net, &out->merged, &out->flakes, L, out->age, stop,
                                 &out->stations);
    if (rc == -2) {
        peel_snapshot_free(out);
        peel_error_set(err, NULL, 0, "interrupted");
        return -1;
    }
    return rc ? snapshot_oom(def, out, err) : 0;
}

static void snapshot_begin(const PeelSurfaceDef *def, const PeelGrid *grid, PeelSnapshot *out)
{
    memset(out, 0, sizeof *out);
    out->width = def->width;
    out->height = def->height;
    out->cell_size = def->cell_size;
    out->wrap[0] = def->wrap[0];
    out->chart = def->chart;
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
    out->age = 1; /* a network given whole */
    if (peel_network_copy(net, &out->net))
        return snapshot_oom(def, out, err);
    if (peel_flakes_find(def, grid, NULL, &out->flakes, err)) {
        peel_snapshot_free(out);
        return -1;
    }
    return snapshot_merge(def, grid, out, err) || snapshot_stations(def, out, 1, NULL, err) ? -1 : 0;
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

/* The openings grow with the stress (docs/model.md, "Time"): before the end a
 * crack opens L(age) of its final opening (its stations opened likewise,
 * stations.h). At the end L = 1: nothing to do. */
static void snapshot_open(PeelSnapshot *out, double L)
{
    for (int i = 0; L < 1 && i < out->net.n; i++) {
        PeelCrack *c = &out->net.cracks[i];
        for (int j = 0; j + 1 < c->n; j++)
            for (int sd = 0; sd < 2; sd++)
                c->segs[j].wc[sd] *= L;
    }
}

/* Where a layer is open and the one under it shows: its cracks' cells,
 * the paint come loose, the paint that broke off; and (above, when given)
 * where the layers over it are open too. A new array, or NULL (no memory). */
static uint8_t *exposure(const PeelGrid *g, const PeelFlakes *fl, const uint8_t *above)
{
    int nx, ny;
    peel_grid_dims(g, &nx, &ny);
    uint8_t *e = malloc((size_t)nx * ny);
    for (int c = 0; e && c < nx * ny; c++)
        e[c] = (peel_grid_crack_of(g, c) != PEEL_NO_CRACK || peel_grid_adhesion(g, c) == PEEL_DETACHED ||
                (fl->cell && fl->cell[c] == PEEL_FLAKE_GONE)) &&
               (!above || above[c]);
    return e;
}

static int snapshot_sim(PeelSurface *s, int take, PeelSnapshot *out, PeelError *err);

/* The layers under s, each simulated afresh to s's age where the layers
 * over it are open (exposed: the top layer's exposure, which the call
 * frees), into out->below. */
static int snapshot_below(PeelSurface *s, uint8_t *exposed, PeelSnapshot *out, PeelError *err)
{
    const PeelSurfaceDef *def = s->def;
    int n = def->layers - 1, rc = 0;
    if (n <= 0) {
        free(exposed);
        return 0;
    }
    out->below = calloc((size_t)n, sizeof *out->below);
    if (!exposed || !out->below) {
        free(exposed);
        peel_error_set(err, NULL, 0, "out of memory for the layers of surface '%s'", def->name);
        return -1;
    }
    double until = def->age > 0 ? s->age / def->age : 1;
    for (int k = 0; k < n && !rc; k++) {
        PeelSurface *low = NULL;
        PeelSnapshot *snap = &out->below[k];
        double load = 1;
        out->n_below = k + 1;
        rc = peel_surface_create(&s->below[k], &low, err);
        if (!rc) {
            peel_grid_shield(low->grid, exposed);
            /* fresh paint above: nothing has reached this layer yet */
            rc = until > 0 && peel_surface_step(low, (PeelBudget){0, until}, err) < 0;
        }
        if (!rc) {
            load = peel_sim_load(low->sim, low->age);
            rc = snapshot_sim(low, 1, snap, err);
        }
        if (!rc) {
            uint8_t *next = exposure(low->grid, &snap->flakes, exposed);
            free(exposed);
            exposed = next;
            if (!exposed) {
                peel_error_set(err, NULL, 0, "out of memory for the layers of surface '%s'", def->name);
                rc = -1;
            }
        }
        peel_surface_destroy(low);
        if (!rc)
            rc = snapshot_stations(&s->below[k], snap, load, &s->stop, err);
        if (!rc)
            snapshot_open(snap, load);
        /* (its grid is in the top one's state_bytes, peel_grid_bytes) */
    }
    free(exposed);
    if (rc)
        peel_snapshot_free(out);
    return rc;
}

int peel_surface_snapshot(PeelSurface *s, PeelSnapshot *out, PeelError *err)
{
    if (snapshot_sim(s, 0, out, err))
        return -1;
    double L = peel_sim_load(s->sim, s->age);
    if (snapshot_stations(s->def, out, L, &s->stop, err))
        return -1;
    snapshot_open(out, L);
    return snapshot_below(s, s->def->layers > 1 ? exposure(s->grid, &out->flakes, NULL) : NULL, out, err);
}

int peel_surface_finish(PeelSurface *s, PeelSnapshot *out, PeelError *err)
{
    int rc = snapshot_sim(s, 1, out, err);
    uint8_t *exposed = !rc && s->def->layers > 1 ? exposure(s->grid, &out->flakes, NULL) : NULL;
    /* the grid is done with: the stations need only the network, so the
     * peak is the grid or the stations, not both */
    peel_sim_destroy(s->sim);
    peel_grid_destroy(s->grid);
    s->sim = NULL;
    s->grid = NULL;
    if (rc || snapshot_stations(s->def, out, 1, &s->stop, err)) {
        free(exposed);
        return -1;
    }
    return snapshot_below(s, exposed, out, err);
}
