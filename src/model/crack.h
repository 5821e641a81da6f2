/* The crack network: piecewise linear paths with per-segment, per-side
 * crack and adhesion widths, and what happens at each end (4.2-4.5). */
#ifndef PEEL_CRACK_H
#define PEEL_CRACK_H

#include "core/base.h"

typedef enum { PEEL_END_FREE, PEEL_END_BOUNDARY, PEEL_END_JUNCTION } PeelEndKind;

typedef struct PeelEnd {
    PeelEndKind kind;
    int joins;    /* crack id for a junction, else -1 */
    PeelVec2 at;  /* where the end lies */
} PeelEnd;

/* Side 0 is the left of the segment's direction (pts[i] -> pts[i+1]),
 * side 1 the right. */
typedef struct PeelSeg {
    double wc[2];  /* crack width W_c */
    double wa[2];  /* adhesion width W_a, measured from the path */
} PeelSeg;

/* Which of a segment side's two widths (Table 1). */
typedef enum { PEEL_WIDTH_CRACK, PEEL_WIDTH_ADHESION } PeelWidth;

static inline double *peel_seg_width(PeelSeg *s, PeelWidth which, int side)
{
    return which == PEEL_WIDTH_CRACK ? &s->wc[side] : &s->wa[side];
}
static inline double peel_seg_width_of(const PeelSeg *s, PeelWidth which, int side)
{
    return which == PEEL_WIDTH_CRACK ? s->wc[side] : s->wa[side];
}
/* A width at vertex i of a path of nseg segments: the mean of the
 * segments beside it; the crack width is 0 at a free end (free0: vertex
 * 0, free1: the last), so openings taper to their tips. */
double peel_vertex_width(const PeelSeg *segs, int nseg, int i, PeelWidth which, int side,
                         int free0, int free1);
/* Smooths one width along a path of nseg segments with a [1 2 1] filter,
 * passes times (0: no memory, left unsmoothed, still valid). */
void peel_widths_smooth(PeelSeg *segs, int nseg, PeelWidth which, int passes);

typedef struct PeelCrack {
    int id;
    int n;            /* points; n - 1 segments */
    PeelVec2 *pts;
    PeelSeg *segs;
    uint8_t *split;   /* 1 at a vertex a junction split in (peel_crack_split) */
    PeelEnd ends[2];  /* [0] at pts[0], [1] at pts[n - 1] */
    double born;      /* the age it appeared at (model/sim.c's clock, 0 ... 1) */
    double origin;    /* where it began: arc length from pts[0] (a junction's
                       * split keeps arc lengths) */
    unsigned char fine; /* a hairline of the third generation (sim.fine_cracks):
                         * no paint came loose along it */
} PeelCrack;

typedef struct PeelNetwork {
    int n, cap;
    PeelCrack *cracks;  /* cracks[i].id == i */
} PeelNetwork;

void peel_network_init(PeelNetwork *net);
void peel_network_free(PeelNetwork *net);
/* Takes ownership of the crack's arrays; returns 0 or -1 (no memory). */
int peel_network_add(PeelNetwork *net, PeelCrack *crack);
int peel_network_segments(const PeelNetwork *net);

/* Splits segment seg at parameter t (0 < t < 1) for a junction there and
 * returns the new vertex index, marked in split[]; both halves keep the
 * segment's widths. The adhesion widths are measured, and the path merged
 * and its stations laid (strip/stations.h), as if a split vertex were not there, so
 * that a later junction changes none of them (model.md, "Time", "Merging
 * and detail"). -1: no memory. */
int peel_crack_split(PeelCrack *c, int seg, double t);
/* Unit left bisector at vertex i (the segment normal at an end). */
PeelVec2 peel_crack_bisector(const PeelCrack *c, int i);
/* A width at vertex i on a side (peel_vertex_width of the crack). */
double peel_crack_vertex_width(const PeelCrack *c, int i, PeelWidth which, int side);
/* A deep copy (for snapshots). Returns 0 or -1 (no memory, out empty). */
int peel_network_copy(const PeelNetwork *from, PeelNetwork *out);
double peel_crack_length(const PeelCrack *c);
/* The area of the paint that came loose along the cracks: both sides'
 * adhesion widths W_a integrated along every path (docs/model.md,
 * "Adhesion"). */
double peel_network_loose_area(const PeelNetwork *net);

#endif
