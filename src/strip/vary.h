/* Pass 1's variation of the curls along a crack (strip/vary.c; docs/model.md,
 * "Curls like paint chips"; not the paper's). Private to the stations'
 * module, and read by the curls through the stations' fields. */
#ifndef PEEL_VARY_H
#define PEEL_VARY_H

#include "strip/stations.h"

/* Smooth value noise of x (in lattice steps) in [-1, 1]: seeded, no period. */
double peel_vary_noise(uint64_t seed, double x);

/* Crack f's stations (laid on their path, every one at its arc length
 * along the whole crack): each side's loose strip scaled by a slow noise
 * of arc length (curl.vary, over curl.vary_scale metres), and the tear of
 * its free edge (curl.tear) stored for the curls;
 * -1 when there is no memory. */
int peel_vary_apply(const PeelSurfaceDef *def, const PeelCrack *f, PeelStations *s);

#endif
