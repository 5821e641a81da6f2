/* One surface as a steppable object, and the snapshot every writer reads.
 *
 *     PeelSurface *s;
 *     peel_surface_create(def, &s, err);
 *     while (peel_surface_step(s, (PeelBudget){.cracks = 10}, err) == 0)
 *         ...look, report progress, stop...
 *     peel_surface_snapshot(s, &snap, err);   // at any moment, complete
 *     peel_surface_finish(s, &last, err);     // or the last one, cheaper
 *     peel_surface_destroy(s);                // a snapshot stands alone
 *
 * The snapshot is in surface coordinates: points (u, v) in scene units on
 * the surface, curls later as (u, v, height above it); the mapping to 3D
 * is the mesh sink's (map.h). */
#ifndef PEEL_SURFACE_H
#define PEEL_SURFACE_H

#include "model/crack.h"
#include "model/flake.h"
#include "model/grid.h"
#include "shape/map.h"
#include "strip/merge.h"
#include "strip/stations.h"
#include "scene/scene.h"
#include "model/sim.h"

typedef struct PeelSurface PeelSurface;


typedef struct PeelSnapshot {
    double width, height;  /* the surface, in scene units */
    double cell_size;
    int done;              /* the simulation had nothing left to crack */
    double age;            /* reached: 0 fresh ... the surface's age (docs/model.md, "Time") */
    int wrap[2];           /* periodic in u, in v: paths run on past those edges */
    const struct PeelChart *chart; /* the surface's chart (its scale and metric for the curls), or NULL */
    PeelNetwork net;       /* fine paths, Wc and Wa per segment side, ends */
    PeelMerged merged;     /* coarse paths and detail records (4.6) */
    PeelStations *stations; /* per crack (net.n): written by stations.c alone, read by every writer */
    PeelFlakes flakes;     /* the paint that broke off (flake.h) */
    int n_below;           /* the layers under this one (scene `layers`): */
    struct PeelSnapshot *below; /* their snapshots, layer 2 first (no curls:
                            * docs/model.md, "Layers"); NULL when none */
    PeelSimStats sim;
    long long grid_cells;
    double state_bytes;    /* the simulation's own state: grid and network */
} PeelSnapshot;

/* Builds the grid from def (which must outlive the surface). Returns 0, or
 * -1 with a message. */
int peel_surface_create(const PeelSurfaceDef *def, PeelSurface **out, PeelError *err);
/* A snapshot asks stop between the cracks whose strips it cuts, and fails
 * with "interrupted" when it says so (a heavy surface takes a second or
 * more there). */
void peel_surface_set_stop(PeelSurface *s, PeelStop stop);
/* Advances by budget. Returns 1 when nothing more appears by the budget's
 * age (at the surface's whole age: the simulation is over), 0 when the
 * crack budget ran out first, -1 with a message (out of memory). */
int peel_surface_step(PeelSurface *s, PeelBudget budget, PeelError *err);
int peel_surface_cracks(const PeelSurface *s);
/* The fresh paint's largest stress / break strength ratio (sim.h). */
double peel_surface_first_ratio(const PeelSurface *s);
/* The grid, for pictures of the fields (debug.h). */
const PeelGrid *peel_surface_grid(const PeelSurface *s);
/* The result at this moment: the network copied, adhesion widths measured
 * on the grid, merged, stations computed. Valid mid-way as at the end.
 * Returns 0, or -1 with a message (out is then empty). */
int peel_surface_snapshot(PeelSurface *s, PeelSnapshot *out, PeelError *err);
/* The last snapshot: the same result, but the network is handed over, not
 * copied, and the grid is freed before the stations are laid out (a lower
 * peak). Afterwards the surface can only be destroyed. */
int peel_surface_finish(PeelSurface *s, PeelSnapshot *out, PeelError *err);
/* A snapshot of a network made some other way (by hand, in tests): its
 * widths as they are, merged on grid and laid out as stations. */
int peel_snapshot_build(const PeelSurfaceDef *def, const PeelGrid *grid, const PeelNetwork *net,
                        PeelSnapshot *out, PeelError *err);
void peel_surface_destroy(PeelSurface *s);
void peel_snapshot_free(PeelSnapshot *snap);
/* How the surface's coordinates lie on its object (map.h): its chart, its
 * cylinder, or the plane. */
PeelMap peel_surface_map(const PeelSurfaceDef *def);
/* Frees the paths, merged paths and stations, and keeps the rest (the
 * sizes, age and statistics). */
void peel_snapshot_free_paths(PeelSnapshot *snap);

#endif
