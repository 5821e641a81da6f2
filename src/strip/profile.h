/* Pass 1's width profile (strip/profile.c): a crack's opening varies
 * along it as real paint's does, and narrows where it meets an older
 * crack. Private to the stations' module. */
#ifndef PEEL_PROFILE_H
#define PEEL_PROFILE_H

#include "strip/stations.h"

/* The profile's factor at arc length s of crack f (metres along the
 * whole crack, total its length), before the crack's mean is restored:
 * the birth bulge times the slow wander (1 with rough.width_vary 0). */
double peel_profile_factor(const PeelSurfaceDef *def, const PeelCrack *f, double s, double total);

/* Crack f's stations (each at its arc length along the whole crack) with
 * their openings varied along it (rough.width_vary above 0; else as
 * they are). */
void peel_profile_apply(const PeelSurfaceDef *def, const PeelCrack *f, PeelStations *s);

#endif
