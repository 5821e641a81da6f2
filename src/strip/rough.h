/* Pass 1's rough paths (strip/rough.c): the crack paths wander below the
 * cell, the stations cut finer and moved onto them. Private to the
 * stations' module. */
#ifndef PEEL_ROUGH_H
#define PEEL_ROUGH_H

#include "strip/stations.h"

/* The rough paths laid so far, for the clearance (a bucket grid of their
 * segments) and the junctions (the smooth points they moved from). */
typedef struct PeelRough {
    const PeelSurfaceDef *def;
    PeelStations *all;
    PeelVec2 **smooth; /* per crack: its stations' points before they moved */
    int nb[2];         /* buckets across and up */
    double bw[2];      /* a bucket's size */
    int *head, *next, *crack, *seg, ne, cap;
} PeelRough;

/* Whether the surface's paths are rough (rough.amplitude above 0). */
int peel_rough_on(const PeelSurfaceDef *def);
/* R for the n cracks whose stations all will hold; -1: no memory.
 * peel_rough_free frees it. */
int peel_rough_init(PeelRough *R, const PeelSurfaceDef *def, PeelStations *all, int n);
void peel_rough_free(PeelRough *R, int n);

/* The largest spacing of the rough path's points. */
double peel_rough_spacing(const PeelSurfaceDef *def);

/* Crack f's stations st[0..k) cut for its rough path: into pieces no
 * longer than peel_rough_spacing, every field interpolated, and with the jag
 * (rough.jag) at every knot of its finest band too, so that each of its
 * corners lies on a point (docs/model.md, "Jagged fine paths"). The new
 * array (freed: the old one, with no memory too), its count in *k; NULL
 * with no memory. */
PeelStation *peel_rough_cut(const PeelSurfaceDef *def, const PeelCrack *f, PeelStation *st, int *k);

/* The station at arc length at between a and b (every field the first
 * pass sets, linear between them). */
PeelStation peel_station_at(const PeelStation *a, const PeelStation *b, double at);

/* Crack i's stations (the smooth path cut already) moved onto its rough
 * path. -1: no memory. */
int peel_rough_crack(PeelRough *R, const PeelCrack *f, int i);

/* End e of crack i, a junction, goes exactly to the rough point of the
 * crack it meets; the stations within rough.scale of it move with it,
 * fading. */
void peel_rough_join(PeelRough *R, const PeelCrack *f, int i, int e);

#endif
