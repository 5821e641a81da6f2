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

/* Merges every crack of net; adhesion widths of coarse segments are
 * measured again on the grid (marches reaching reach D_r). */
int peel_merge(const PeelNetwork *net, const PeelGrid *grid, const PeelMergeDef *def,
               double reach, PeelMerged *out, PeelError *err);
void peel_merged_free(PeelMerged *m);
/* The coarse path's peel direction at its vertex j: the unit bisector of
 * its coarse segments there (the stations' directions, stations.c). */
PeelVec2 peel_coarse_bisector(const PeelCrack *fine, const PeelCoarse *co, int j);
/* Its width of kind which on side at coarse vertex j: the coarse
 * segments' beside it (peel_vertex_width, crack.h). */
double peel_coarse_width(const PeelCrack *fine, const PeelCoarse *co, int j, int side, PeelWidth which);
#endif
