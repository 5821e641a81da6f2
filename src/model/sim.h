/* The crack simulation (4.2-4.5): creation, propagation, relaxation,
 * adhesion and intersection, on one surface's grid. Knows nothing of
 * files or renderers. */
#ifndef PEEL_SIM_H
#define PEEL_SIM_H

#include "model/crack.h"
#include "model/grid.h"
#include "scene/scene.h"

typedef struct PeelSimStats {
    int cracks;
    int segments;
    int junctions;     /* ends that met a crack, the first two generations' (not hairlines) */
    int detached_cells;
    long long relax_updates;  /* cell updates by relaxation */
} PeelSimStats;

/* The simulation of one surface, grown a crack at a time: create it on a
 * grid, step it as far as wanted, read its network at any moment (every
 * crack in it is finished: ends, widths Wc, junctions), go on. */
typedef struct PeelSim PeelSim;

int peel_sim_create(PeelGrid *grid, const PeelSimDef *def, long long seed, PeelSim **out,
                    PeelError *err);
/* Grows up to max_new more cracks (0: no bound) that have appeared by age
 * (0 fresh paint ... 1 the whole run; model.md, "Time"). Returns 1 when
 * nothing more appears by that age (the simulation may be over: no cell's
 * stress above its strength, or the first cracks' cap reached; see
 * peel_sim_done), 0 when max_new ran out first, -1 with a message when
 * memory ran out. */
int peel_sim_step(PeelSim *sim, int max_new, double age, PeelError *err);
/* L(age): the stress at that age as a share of its final value, from
 * L(0) (where the first crack appears) to L(1) = 1. A crack's opening at
 * that age is L times its opening at the end (model.md, "Time"). */
double peel_sim_load(const PeelSim *sim, double age);
/* The earliest age at which every crack so far has appeared. */
double peel_sim_age(const PeelSim *sim);
/* The fresh paint's largest stress / break strength ratio (4.2: a crack
 * needs > 1), once the first step looked; -1 with a cap of 0 first cracks. */
double peel_sim_first_ratio(const PeelSim *sim);
/* The cracks so far. Their adhesion widths are not measured here: that is
 * peel_grid_adhesion_widths, on a copy (the surface's snapshot). */
const PeelNetwork *peel_sim_network(const PeelSim *sim);
/* Hands the cracks over to out (the simulation keeps none: step no more). */
void peel_sim_take_network(PeelSim *sim, PeelNetwork *out);
/* 1 once a step found nothing left to crack. */
int peel_sim_done(const PeelSim *sim);
PeelSimStats peel_sim_stats(const PeelSim *sim);
void peel_sim_destroy(PeelSim *sim);


#endif
