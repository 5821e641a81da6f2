/* One owner for every piece of detached paint (docs/model.md, "Owners").
 *
 * The marches give each side of each station a detached strip; where two
 * cracks, or two far-apart parts of one crack, reach the same paint, their
 * strips would overlap and their curls pass through each other. This pass
 * cuts the strips, oldest crack first:
 * - a crack's strip stops where it reaches an older crack's strip (as cut
 *   already): paint that came loose before a crack was made is not that
 *   crack's to curl (the marches' rule on the grid, grid.h), so no younger
 *   crack narrows an older one's peel and a curl never sinks as the paint
 *   ages;
 * - a crack that comes back to itself (round a cylinder, a hairpin) shares
 *   the paint between its two parts at the line between them;
 * - on a chart a row stops where it leaves the chart's triangles;
 * - these hold for the rows the curls will have between stations too
 *   (merge.h's row layout), and two neighbouring rows whose directions
 *   meet stop short of where they do;
 * - then every strip widens and narrows along its path no faster than
 *   PEEL_STRIP_SLOPE (merge.h), so no row reaches out past
 *   the ones around it (a spike between two cuts, a fan at a bend).
 * Distances are measured on the object, so the cuts hold across a chart's
 * seams and round a cylinder; each strip stops PEEL_OWN_GAP cells short
 * of the other. */
#ifndef PEEL_OWN_H
#define PEEL_OWN_H

#include "strip/surface.h"

#define PEEL_OWN_GAP 0.1

/* Clips outer[] of every station of all[0..n) (n cracks, oldest first) in
 * place. map places the surface on its object; on a flat surface, width
 * x height with its periodic axes wrap[] (distances taken the shortest
 * way round). h is the cell size. Sides whose paint broke off (gone) keep
 * their strip. stop (or NULL) is asked before every crack. 0; -1 when
 * there is no memory, -2 when stop said so (then some strips may be cut
 * and others not: the caller fails). */
int peel_stations_own(PeelStations *all, int n, const PeelMap *map, double width, double height,
                      const int wrap[2], double h, double max_poly, const PeelStop *stop);

#endif
