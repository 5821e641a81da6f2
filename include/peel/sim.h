/* The crack simulation (4.2-4.5): creation, propagation, relaxation,
 * adhesion and intersection, on one surface's grid. Knows nothing of
 * files or renderers. */
#ifndef PEEL_SIM_H
#define PEEL_SIM_H

#include "peel/crack.h"
#include "peel/grid.h"
#include "peel/scene.h"

typedef struct PeelSimStats {
    int cracks;
    int segments;
    int junctions;
    int detached_cells;
    long long relax_updates;  /* cell updates by relaxation */
} PeelSimStats;

/* Called after each crack; return nonzero to stop early (interrupt). */
typedef int (*PeelProgressFn)(void *user, int cracks, int max_cracks);

/* Runs the whole simulation: fills net, updates the grid. Returns 0, or -1
 * with a message (out of memory, interrupted). */
int peel_sim_run(PeelGrid *grid, const PeelSurfaceDef *def, PeelNetwork *net,
                 PeelSimStats *stats, PeelProgressFn progress, void *user,
                 PeelError *err);

/* Adhesion width of every segment side from the grid's detached cells
 * (4.4); also used after merging. */
void peel_sim_adhesion_widths(const PeelGrid *grid, const PeelSurfaceDef *def,
                              PeelCrack *crack);
/* Adhesion width of one side of segment a-b with end bisectors ba, bb. */
double peel_sim_side_adhesion(const PeelGrid *grid, const PeelSurfaceDef *def,
                              int own, PeelVec2 a, PeelVec2 b, PeelVec2 ba,
                              PeelVec2 bb);

#endif
