/* Private to the chart's files: what chart.c (the layout), chart_query.c
 * (point location and the way back to the object) and chart_seam.c (the
 * seams) share beyond chart.h. */
#ifndef PEEL_CHART_IMPL_H
#define PEEL_CHART_IMPL_H

#include "shape/chart.h"

/* An index sorted by a key (peel_keyed_cmp, for qsort): the vertices at
 * an edge of the chart's box by their v, the boundary edges by their
 * middle's x on the object. */
typedef struct PeelKeyed {
    double key;
    int i;
} PeelKeyed;

int peel_keyed_cmp(const void *a, const void *b);

/* A point of the object in its cell of a grid of side h (q), and an index
 * (i); sorted by cell, then index (peel_place_cmp, for qsort), the points
 * near a place are found among those of the cells about it
 * (chart_weld.c: twin vertices; chart_seam.c: partner edges). */
typedef struct PeelPlace {
    long long q[3];
    int i;
} PeelPlace;

int peel_place_cmp(const void *a, const void *b);
void peel_place_at(PeelPlace *p, const double x[3], double h, int i);
/* The first of the n sorted places in cell q or after it. */
int peel_place_first(const PeelPlace *p, int n, const long long q[3]);

/* Triangle t's derivatives of position along surface u and v. Returns the
 * signed uv area (surface units), 0 for a degenerate one. */
double peel_chart_jacobian(const PeelChart *c, int t, double du[3], double dv[3]);
/* The nt triangles of tri (3 vertices each) that make the surface into
 * keep (room for as many; may be tri's own storage): those that name a
 * vertex twice, or the vertices of an earlier one again, left out, the
 * others in their order (chart_tris.c). Returns how many, or -1 when out
 * of memory. */
int peel_chart_unique_triangles(int nt, const int *tri, int *keep);
/* The buckets of point location over the laid-out chart (chart.h: gx, gy,
 * bucket, bucket_tri), in work and memory linear in the triangles: a
 * chart whose triangles' boxes cover its buckets more than
 * PEEL_CHART_MAX_COVER times over on average (uvs laid over one another,
 * or long thin triangles across the chart) is refused. Returns 0, or -1
 * with a message (the chart left to the caller to free). */
#define PEEL_CHART_MAX_COVER 16
int peel_chart_index(PeelChart *c, PeelError *err);
/* The seams of the laid-out chart (chart.h: n_seams, seam, seam_to), eps
 * the distance on the object within which two points are one. Returns 0,
 * or -1 when out of memory. */
int peel_chart_find_seams(PeelChart *c, double eps);
/* chart_weld.c: rep[i] the first vertex of those at vertex i's place on
 * the object (within eps: twins along the chart's seams and across its
 * closing seam, any coincident vertices). Returns 0, or -1 when out of
 * memory. */
int peel_chart_weld(const PeelChart *c, double eps, int *rep);
/* The computed normals' sums (not yet unit) added up over each place, so
 * that twins get one normal and a seam shades smoothly. */
void peel_chart_weld_normals(PeelChart *c, const int *rep);
/* Each closed part of the mesh (connected through its places, every edge
 * two triangles' running it opposite ways) whose unit normals point into
 * its volume (by the winding's signed volume) turned over: its paint is
 * its outside. Sets c->turned. Returns 0, or -1 when out of memory. */
int peel_chart_outside(PeelChart *c, const int *rep);

#endif
