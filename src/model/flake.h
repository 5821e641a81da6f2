/* Flakes: paint that no longer holds to anything breaks off (the paper's
 * future work; docs/model.md, "Flakes"). The paint between the cracks is
 * cut into regions, the cells that no crack marks, joined side by side
 * (round a wrapped axis too); a region of brittle paint breaks off as one
 * flake when the share of it that has lost its adhesion is at least
 * 1 - brittleness / 2 (brittleness b the mean of the paint's field over the
 * region, b > 0): any brittleness takes paint loose all over, 1 paint half
 * loose. Paint of brittleness 0 (the default) never breaks off, so a scene
 * that does not ask for flakes has none. A region that broke off once stays off
 * in later snapshots of an aging surface, and so do the regions it is
 * later cut into.
 *
 * The result is a cell raster that later stages read without the grid
 * (stations, mask, curls, the state map) and a list for cracks.json. */
#ifndef PEEL_FLAKE_H
#define PEEL_FLAKE_H

#include <stdint.h>

#include "model/grid.h"
#include "scene/scene.h"

/* a cell of the raster: paint, paint gone, a crack's cell, and a crack's
 * cell with no paint left round it (a crack inside a flake, or between
 * two: the base shows there too) */
enum { PEEL_FLAKE_NONE = 0, PEEL_FLAKE_GONE = 1, PEEL_FLAKE_CRACK = 2, PEEL_FLAKE_CRACK_GONE = 3 };

typedef struct PeelFlake {
    int n;               /* outline points (0: the region runs all the way
                          * round a wrapped surface and has no outline) */
    PeelVec2 *outline;   /* counter-clockwise, through the middle of the
                          * bounding cracks' cells; on a wrapped axis it may
                          * run past the edge, as crack paths do */
    double area;         /* the region's cells and half the crack cells
                          * beside them, in scene units squared */
    int n_cracks;
    int *cracks;         /* ids of the cracks around it, ascending */
    int n_cells;
    int *cells;          /* its cells, (i, j) pairs unrolled as the outline */
} PeelFlake;

typedef struct PeelFlakes {
    int nx, ny;          /* the grid's cells */
    double h, width, height;
    int wrap[2];
    uint8_t *cell;       /* nx * ny, PEEL_FLAKE_*; NULL: no raster (nothing
                          * broke off, or not computed) */
    int n;
    PeelFlake *f;
    long long gone_cells;
} PeelFlakes;

/* The flakes of the grid now. `was` (nx * ny, or NULL) holds the cells gone
 * in an earlier snapshot: their regions stay gone. Returns 0, or -1 with a
 * message (no memory). */
int peel_flakes_find(const PeelSurfaceDef *def, const PeelGrid *grid, const uint8_t *was,
                     PeelFlakes *out, PeelError *err);
/* PEEL_FLAKE_* of the cell at p (PEEL_FLAKE_NONE outside the surface or
 * without a raster). */
int peel_flakes_at(const PeelFlakes *f, PeelVec2 p);
/* Whether the paint beside a crack at p, in unit direction dir past an
 * opening of width wc, broke off: the first cell out there that is not a
 * crack's decides. */
int peel_flakes_beside(const PeelFlakes *f, PeelVec2 p, PeelVec2 dir, double wc);
/* Where it broke off (peel_flakes_beside), how far from p out along dir
 * the base shows at least: past the crack's cells half a cell into the
 * first gone cell (beyond its edge, where the raster's bilinear cover is
 * a half, towards its middle, where it is whole), so the bare patch
 * reaches the crack's opening (0 where the paint did not break off). */
double peel_flakes_reach(const PeelFlakes *f, PeelVec2 p, PeelVec2 dir, double wc);
/* How much of a flake raster's cells lie under point p, bilinear over the
 * cell centres (1 deep inside a flake, 0 outside). */
double peel_flakes_cover(const PeelFlakes *f, PeelVec2 p);
void peel_flakes_free(PeelFlakes *f);

/* A chip of a flake lying on the ground (docs/model.md, "Flakes"). Its
 * meshes are in the surface's frame where the chip lay (x = u, y = v, the
 * paint side facing -z at z = -thickness, the underside at z = 0, both
 * cupped the same way), so that a texture in the surface's frame stays on
 * the paint; m carries them onto the ground. */
typedef struct PeelPiece {
    double m[12];      /* the surface frame to the ground's (x = u, y up from
                        * the surface's bottom edge, z < 0 in front): the
                        * images of x, y and z, then of the origin (POV-Ray's
                        * matrix order) */
    int paint_up;      /* 1: lying paint side up; 0: underside up */
    PeelVec2 at;       /* where its middle lay on the surface */
    int n;
    PeelVec2 *outline; /* its torn outline where it lay, counter-clockwise */
    double area;       /* inside the outline */
    PeelMesh paint, under, edge; /* faces, the rim between them; uv unused */
} PeelPiece;

typedef struct PeelPieces {
    int n;
    PeelPiece *p;
    int n_crumbs;      /* the crumbs the chips shed, lying among them */
    PeelPiece *crumbs;
    long long nf;      /* triangles in all, the crumbs' too */
} PeelPieces;

/* The flakes broken into chips of about def->size across (seeded on a
 * lattice in metres, so the same on any cell size), their outlines torn,
 * def->fallen of them lying on the ground at height def->ground of a plane
 * surface's frame, scattered in front of where they were (wider the
 * higher they fell, heaped at the foot and thinning out, a few far),
 * either side up, turned, a little cupped and twisted (one in four
 * curled), 0.6 to 1.4 of the thickness (and uneven across each), their
 * edges ragged between the torn rays, tilted, lying clear or heaped on the chips they meet,
 * the heap in clumps along the foot; and crumbs (1 to 5 mm, a few rays),
 * a few a chip, strewn round where it lies.
 * Deterministic for a seed. Returns 0, or -1 with no memory
 * (out is then empty). */
int peel_flakes_pieces(const PeelFlakes *f, const PeelFlakeDef *def, double thickness, uint64_t seed,
                       PeelPieces *out);
void peel_pieces_free(PeelPieces *p);

#endif
