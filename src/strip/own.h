/* The owners' index (docs/model.md, Curls, "Owners, cut on the strips"):
 * where a row of one crack's detached strip leaves the paint that crack
 * owns.
 *
 * The marches give each side of each station a detached strip; where two
 * cracks, or two far-apart parts of one crack, reach the same paint, their
 * strips would overlap and their curls pass through each other. The
 * owners' pass (stations.c, pass 4) cuts the strips oldest crack first,
 * asking this index:
 * - a row stops where it reaches an older crack's strip (as cut already):
 *   paint that came loose before a crack was made is not that crack's to
 *   curl (the marches' rule on the grid, grid.h), so no younger crack
 *   narrows an older one's peel and a curl never sinks as the paint ages;
 * - a crack that comes back to itself (round a cylinder, a hairpin) shares
 *   the paint between its two parts at the line between them;
 * - on a chart a row stops where it leaves the chart's triangles.
 * Distances are measured on the object, so the cuts hold across a chart's
 * seams and round a cylinder; each strip stops PEEL_OWN_GAP cells short
 * of the other. The index only reads the stations. */
#ifndef PEEL_OWN_H
#define PEEL_OWN_H

#include "shape/map.h"
#include "strip/stations.h"

#define PEEL_OWN_GAP 0.1

typedef struct PeelOwners PeelOwners;

/* The index of the strips of all[0..n) (n cracks, oldest first): its
 * boxes hold the strips as they are now (a cut only narrows them), its
 * queries read the stations' strips as cut since, so all and map must
 * outlive it. map places the surface on its object; on a flat surface,
 * width x height with its periodic axes wrap[] (distances taken the
 * shortest way round). h is the cell size, max_poly the curls' longest
 * row step. 0, with *out NULL when there is nothing to cut (no segment, or
 * no cell size); -1 when there is no memory. */
int peel_owners_create(const PeelStations *all, int n, const PeelMap *map, double width, double height,
                       const int wrap[2], double h, double max_poly, PeelOwners **out);
void peel_owners_destroy(PeelOwners *o);
/* The first t in [0, tmax] where the row p + dir t of crack own (at arc
 * length s along it) leaves its owner's paint, or the chart (tmax when it
 * never does). */
double peel_owners_row_clip(PeelOwners *o, int own, double s, PeelVec2 p, PeelVec2 dir, double tmax);
/* What the strip of crack own on side sd loses to older paint (0:
 * nothing) at f of the way from row r0 to row r1 as the curls' quads lay
 * it: the two rows blended, clipped to the surface as the curls' vertices
 * are. */
double peel_owners_blend_loss(PeelOwners *o, int own, const PeelStationRow *r0, const PeelStationRow *r1, double f,
                              int sd);

#endif
