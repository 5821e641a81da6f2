/* Where the cracks of the network meet each other's sides (curl.square;
 * docs/model.md, "Square ends, cut at the cells"; not the paper's): the
 * junctions that bound the cells along each side of each crack, so a
 * sheet can end where its cell does (read by pass 5 of
 * peel_stations_build), and how the curls end such a sheet. */
#ifndef PEEL_CELLS_H
#define PEEL_CELLS_H

#include "strip/stations.h"

/* cut[2 (off[i] + j) + sd] is 1 when a crack of the network ends on crack
 * i's side sd nearest its station j. */
typedef struct {
    int *off;           /* n + 1: crack i's stations start at off[i] */
    unsigned char *cut;
} PeelCellCuts;
/* The cuts of the stations all[0..n) of net's cracks, from their junction
 * ends. 0; -1 when there is no memory (free it all the same). */
int peel_cells_cuts(const PeelNetwork *net, const PeelStations *all, int n, PeelCellCuts *out);
void peel_cells_cuts_free(PeelCellCuts *c);

/* With curl.square, a run's sheet ends square across the gap between its
 * last station and the next, which keeps its paint (pass 5): 1 when b is
 * that station (the run ends), -1 when a is (it starts), 0 elsewhere.
 * The curls keep the wide station's width to PEEL_SQUARE_AT of the gap
 * from it, then stop: a cross-section, not a point, and short of the next
 * station, where a crack that bounds the cell may meet (its sheets on
 * both sides stop as far from it). */
#define PEEL_SQUARE_AT 0.7
int peel_square_end(const PeelStation *a, const PeelStation *b, int side, const PeelCurlDef *def);

/* The lift's factor (theta's) at d from its run's end, faded over taper:
 * the paper's sheet rises from 0 (square 0); a square-ended one (square
 * 1) ends on a cell's corner, which lifts most, PEEL_CORNER_LIFT more
 * than its middle, falling smoothly to 1 over the same length. */
#define PEEL_CORNER_LIFT 0.2
double peel_run_lift(double d, double taper, double square);

#endif
