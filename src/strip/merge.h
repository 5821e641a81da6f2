/* Segment merging and crack detail (4.6): a coarse path per crack for the
 * peel directions, with detail records that restore the fine path. */
#ifndef PEEL_MERGE_H
#define PEEL_MERGE_H

#include "model/crack.h"
#include "model/grid.h"
#include "scene/scene.h"

/* A fine vertex removed from a coarse segment, relative to that segment. */
typedef struct PeelDetail {
    int fine;        /* index in the fine path */
    double t;        /* parameter along the coarse segment */
    double offset;   /* signed distance across it, left positive */
    double dwc[2];   /* fine minus coarse crack width, per side */
    double dwa[2];   /* fine minus coarse adhesion width, per side */
} PeelDetail;

typedef struct PeelCoarse {
    int n;              /* coarse vertices */
    int *idx;           /* their fine indices (a subsequence of the path) */
    PeelSeg *segs;      /* n - 1 coarse segments, adhesion recomputed */
    int *dstart;        /* details of coarse segment i: [dstart[i], dstart[i + 1]) */
    PeelDetail *details;
    int levels;         /* merge levels that changed something */
} PeelCoarse;

typedef struct PeelMerged {
    int n;
    PeelCoarse *cracks;
    int segments;       /* coarse segments in all */
} PeelMerged;

/* A point of the restored path, with the coarse peel direction. */
typedef struct PeelStation {
    PeelVec2 p;      /* on the fine path */
    PeelVec2 n;      /* unit left peel direction, from the coarse bisectors */
    double wc[2];    /* crack width per side */
    double wa[2];    /* adhesion width per side, from the path */
    double outer[2]; /* how far the base shows per side: the opening, or the
                      * whole detached strip where a curl takes it
                      * (peel_stations_curl_runs), or where its paint broke
                      * off (gone) */
    double s;        /* arc length from pts[0] */
    int owned[2];    /* the owners cut this side's strip (own.h): another
                      * crack's paint is near, and its curl starts no nearer
                      * its point than the first row past it (curl.c) */
    int gone[2];     /* the paint beside this side broke off (flake.h): the
                      * base shows over the whole strip, and it does not curl */
    double brittle[2]; /* the paint's brittleness on each side's strip: a curl
                        * breaks where it rolls past (1 - brittle / 2) 180 degrees */
} PeelStation;

/* Merges every crack of net; adhesion widths of coarse segments are
 * measured again on the grid (marches reaching reach D_r). */
int peel_merge(const PeelNetwork *net, const PeelGrid *grid, const PeelMergeDef *def,
               double reach, PeelMerged *out, PeelError *err);
void peel_merged_free(PeelMerged *m);
/* Stations of one crack, fine vertex by fine vertex, the detached strip
 * narrowing over curl->taper towards free and junction ends; returns the
 * count, or -1 (no memory). The caller frees *out. */
int peel_stations(const PeelCrack *fine, const PeelCoarse *co, const PeelCurlDef *curl,
                  PeelStation **out);
/* Where a curl takes the loose strip beside each side of st[0..n): runs
 * of stations whose strip (outer - wc) is at least mw, a run going on
 * through a dip under mw no longer than 2 mw along the crack where the
 * paint is still loose (over 0.02 mw) and wider again after. Elsewhere
 * the strip is too narrow to roll: its paint stays where it lies, outer
 * = wc, so the mask shows the base only where a curl lifts the paint
 * from it (or the paint broke off); towards those stations a run's strip
 * narrows to nothing at PEEL_STRIP_SLOPE. Once, on the strips the owners
 * cut (own.h): a second pass would find the narrowed ends too narrow. */
void peel_stations_curl_runs(PeelStation *st, int n, double mw);
/* How fast a strip's width may change along its crack: 1, at 45 degrees
 * (the owners' cut strips widen again no faster, own.h, and a run narrows
 * to its points at it). */
#define PEEL_STRIP_SLOPE 1.0
/* The loose strip beside one side of a station's opening, as a curl may
 * take it: none where the paint broke off (that does not curl). */
double peel_station_strip(const PeelStation *st, int side);
/* The curls' rows between two neighbouring stations a and b: how many
 * pieces (none longer than max_poly; at least 1), and the row at t in
 * [0, 1]: its point on the path, its unit left peel direction, its arc
 * length and its widths per side (linear between the stations). The curls
 * (curl.c) and the owners (own.c) lay their rows out alike. */
typedef struct {
    PeelVec2 p, n;
    double s;
    double wc[2], outer[2];
} PeelStationRow;
int peel_station_pieces(const PeelStation *a, const PeelStation *b, double max_poly);
PeelStationRow peel_station_row(const PeelStation *a, const PeelStation *b, double t);
/* 1 away from the crack's ends, falling linearly to 0 over taper at free
 * and junction ends (not at the border). */
double peel_end_fade(const PeelCrack *c, double s, double total, double taper);
#endif
