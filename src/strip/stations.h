/* The stations: a point of each crack's restored path, with its peel
 * direction and, per side, the strip of paint a curl may take there. This
 * module alone writes them, in passes called in order by
 * peel_stations_build:
 *   1. lay out: from the merged path (merge.h), the fine points with the
 *      coarse peel directions, the openings and the detached strips;
 *   2. paint: the brittleness of each side's strip and whether its paint
 *      broke off (flake.h); with curl.max_strip, the base shown from the
 *      opening to the flake, and the paint across from it let go along
 *      its edge;
 *   3. border: no strip reaches past the surface's border;
 *   4. owners: each piece of detached paint to one crack (own.h);
 *   5. curl runs: where the strips are too narrow to roll they stay put;
 *      a curl takes no more than curl.max_strip of a strip;
 *   6. opening: before the end, the openings are as wide as the stress
 *      has grown (docs/model.md, "Time").
 * Every writer (curls, mask, exports, reports) then only reads them. */
#ifndef PEEL_STATIONS_H
#define PEEL_STATIONS_H

#include "model/crack.h"
#include "model/flake.h"
#include "scene/scene.h"
#include "shape/map.h"
#include "strip/merge.h"

/* A point of the restored path, with the coarse peel direction. */
typedef struct PeelStation {
    PeelVec2 p;      /* on the fine path */
    PeelVec2 n;      /* unit left peel direction, from the coarse bisectors */
    double wc[2];    /* crack width per side */
    double wa[2];    /* adhesion width per side, from the path */
    double outer[2]; /* how far the base shows per side: the opening, or the
                      * whole detached strip where a curl takes it (pass
                      * 5), or where its paint broke off (gone); never less
                      * than wc */
    double s;        /* arc length from pts[0] */
    int owned[2];    /* the owners cut this side's strip (pass 4): another
                      * crack's paint is near, and its curl starts no nearer
                      * its point than the first row past it (curl.c) */
    int gone[2];     /* the paint beside this side broke off (flake.h): the
                      * base shows over the whole strip, and it does not curl */
    double brittle[2]; /* the paint's brittleness on each side's strip: a curl
                        * breaks where it rolls past (1 - brittle / 2) 180 degrees */
    double rough;    /* how far p moved along n off the simulated path (pass 1,
                      * rough paths; 0 when smooth): a curl's roll starts where
                      * it would on that path (curl.c) */
    double tear[2];  /* how much of its roll tore off each side's free edge (vary.h) */
    double owned_outer[2]; /* outer as the owners left it, before pass 5 narrowed
                            * it: no curl's paint reaches past it (curl.c's
                            * square ends) */
} PeelStation;

/* The restored path of one crack: a station per fine vertex (none for a
 * crack of fewer than 2 points). */
typedef struct PeelStations {
    int n;
    PeelStation *st;
    unsigned char cut[2]; /* end e is a growing tip (pass 1, growth): the
                           * crack has not reached its own end yet */
} PeelStations;

/* The stations of every crack of net (merged into merged, its flakes
 * found) on def's surface, placed on its object by map, through every
 * pass in order, into a new array of net->n; open in (0, 1] is how far
 * the openings have opened (1: as the widths say), age the snapshot's
 * (a crack younger than def->sim.grow shows the part it has grown). stop (or NULL) is
 * asked before the owners cut each crack. 0; -1 when there is no memory,
 * -2 when stop said so (*out is then NULL). */
int peel_stations_build(const PeelSurfaceDef *def, const PeelMap *map, const PeelNetwork *net,
                        const PeelMerged *merged, const PeelFlakes *flakes, double open, double age,
                        const PeelStop *stop, PeelStations **out);
/* Frees all[0..n) and the array. */
void peel_stations_free(PeelStations *all, int n);

/* How fast a strip's width may change along its crack: 1, at 45 degrees
 * (the owners' cut strips widen again no faster, and a curl run narrows
 * to its points at it). */
#define PEEL_STRIP_SLOPE 1.0
/* How fast a curl run's strip narrows to its ends: PEEL_STRIP_SLOPE at
 * curl.square 0 (a point), PEEL_STRIP_SLOPE / (1 - square) above, not at
 * all at 1 (the curls cut the sheet square across its last gap); and the length over which a strip and theta fade towards a
 * crack's free or junction end: curl.taper at square 0, a tenth of it at
 * 1 (docs/model.md, "Cells, not slits"). */
double peel_run_slope(const PeelCurlDef *curl);
double peel_end_taper(const PeelCurlDef *curl);
/* The loose strip beside one side of a station's opening, as a curl may
 * take it: none where the paint broke off (that does not curl). */
double peel_station_strip(const PeelStation *st, int side);
/* The curls' rows between two neighbouring stations a and b: how many
 * pieces (none longer than max_poly; at least 1), and the row at t in
 * [0, 1]: its point on the path, its unit left peel direction, its arc
 * length and its widths per side (linear between the stations). The curls
 * (curl.c) and the owners (pass 4) lay their rows out alike. */
typedef struct {
    PeelVec2 p, n;
    double s;
    double wc[2], outer[2];
    double rough;
    double tear[2];
} PeelStationRow;
int peel_station_pieces(const PeelStation *a, const PeelStation *b, double max_poly);
PeelStationRow peel_station_row(const PeelStation *a, const PeelStation *b, double t);
/* 1 away from the crack's ends, falling linearly to 0 over taper at free
 * and junction ends and growing tips (cut, or NULL; not at the border). */
double peel_end_fade(const PeelCrack *c, const unsigned char *cut, double s, double total, double taper);

#endif
