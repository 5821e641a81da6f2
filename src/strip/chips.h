/* Pass 1's chips (strip/chips.c): a crack's opening varies along it, with
 * small bites out of its edges. Private to the stations' module. */
#ifndef PEEL_CHIPS_H
#define PEEL_CHIPS_H

#include "strip/stations.h"

/* Whether the surface's openings are chipped (rough.chips above 0). */
int peel_chips_on(const PeelSurfaceDef *def);

/* How much wider than its smooth opening side sd of crack id is at arc
 * length s (metres along the whole crack): 1, or more where a chip is. */
double peel_chips_factor(const PeelSurfaceDef *def, int id, int sd, double s);

/* Crack f's stations (laid on their path, every one at its arc length
 * along the whole crack) with each side's opening chipped. */
void peel_chips_apply(const PeelSurfaceDef *def, const PeelCrack *f, PeelStations *s);

#endif
