/* Private: the grid's cells, for the modules that work on them (grid.c,
 * flake.c, the simulation's files, out/debug.c) and white-box tests. Other
 * stages use the calls of model/grid.h. */
#ifndef PEEL_GRID_IMPL_H
#define PEEL_GRID_IMPL_H

#include <math.h>

#include "model/grid.h"

/* A cell's PeelCell.detached: whether its paint still holds to the base.
 * Between cracks (so in every snapshot) only the two PeelAdhesion states
 * occur. While a crack grows, the paint it loosens is DETACHING until the
 * crack is finished: paint loose before the crack began is of null size
 * to its relaxation, its own loose paint is not yet (or one crack's
 * release would run on along its own path and peel the whole surface). */
typedef enum {
    PEEL_CELL_ATTACHED = PEEL_ATTACHED,
    PEEL_CELL_DETACHED = PEEL_DETACHED, /* by a finished crack */
    PEEL_CELL_DETACHING = 2             /* by the crack growing now */
} PeelCellAdhesion;

/* 64 bytes, one cache line: the relaxation marches are memory-bound, and
 * a larger cell would straddle two lines at every access. */
typedef struct PeelCell {
    /* break strength before the surface's directional factors; the break
     * strength in direction k is peel_cell_sb (the paper's S_b) */
    double sb0;
    float sigma[PEEL_DIRS];  /* tensile stress */
    float delta[PEEL_DIRS];  /* accumulated deformation */
    float sa;                /* adhesion strength */
    float dr;                /* relaxation distance */
    int32_t crack;           /* crack id or PEEL_NO_CRACK */
    /* the simulation's own marks (relax.c), kept in the cell so that a
     * march touches one cache line: "relaxed by this crack side" and "seen
     * by this tentative pass" */
    uint32_t stamp;
    uint32_t probe;
    uint8_t detached;  /* a PeelCellAdhesion */
    uint8_t no_birth;  /* near a crack or the border: no new crack starts here */
} PeelCell;

struct PeelGrid {
    int nx, ny;
    double h;             /* cell size */
    double inv_h;         /* 1 / h, for the hot lookups */
    double width, height; /* surface size */
    int wrap[2];          /* periodic in u, in v: positions wrap (tile: both, a torus;
                           * a cylinder: u) */
    PeelCell *cells;
    double sb_dir[PEEL_DIRS]; /* strength_break's directional factors */
    /* crack strength: a factor of the break strength, or (when the scene
     * gives it as a field of its own) PEEL_DIRS floats a cell here */
    float *sc;
    double sc_factor;
    /* tournament tree over 8x8 blocks of the best new-crack ratio */
    int bx, by, nleaf;
    float *tree;
    int *tree_cell;
    uint8_t *dirty;
    int *dirty_list;
    int n_dirty;
    /* while the hairlines are made (cross.c), per 8x8 block: whether a
     * cell of it, or one beside it, changed since its best hairline site
     * was found (NULL: not kept); the simulation owns it */
    uint8_t *fine_dirty;
    /* which crack's event detached each cell's paint (PEEL_NO_CRACK:
     * attached, or detached by hand in a test): that crack curls it, and
     * no later crack takes it (model.md, "Time") */
    int32_t *owner;
    /* two floats a cell, one per side of the crack that detached it (0:
     * its left): how far from that crack its paint came loose, along the
     * side's marches (relax.c: the loose strip's edge, found finer than a
     * cell; 0: not on that side); -1: the whole cell (not measured:
     * detached by hand in a test) */
    float *loose;
    uint8_t *nloose; /* how many march samples each of those is the mean of */
    /* a chart's (chart.h): 1 where a cell is off the object; NULL for a
     * plane or a whole cylinder */
    uint8_t *outside;
    const struct PeelChart *chart; /* its chart: the seams cracks go on across */
    /* a chart that stretches more one way than another: 3 floats a cell,
     * its triangle's metric E, F, G of determinant 1 (chart.h), so that a
     * length and a direction on the chart are measured on the object; NULL
     * when every triangle is the same both ways (conformal) */
    float *metric;
};

/* A shielded cell: under intact paint (a layer below, peel_grid_shield)
 * or off the chart. It bears no stress and no crack enters it; its
 * adhesion is one no stress reaches, so its paint never comes loose. */
#define PEEL_SHIELDED_SA 3e38f
static inline int peel_cell_shielded(const PeelCell *c) { return c->sa >= PEEL_SHIELDED_SA; }
static inline void peel_cell_shield(PeelCell *c)
{
    for (int k = 0; k < PEEL_DIRS; k++)
        c->sigma[k] = 0;
    c->sa = PEEL_SHIELDED_SA;
    c->no_birth = 1;
}

/* The break strength of a cell in direction k. */
static inline float peel_cell_sb(const PeelGrid *g, const PeelCell *c, int k)
{
    return (float)fmax(c->sb0 * g->sb_dir[k], 1e-9);
}

/* i in [0, n), round the surface. */
static inline int peel_grid_wrap(int i, int n)
{
    if ((unsigned)i < (unsigned)n)
        return i; /* the usual case, without a division */
    i %= n;
    return i < 0 ? i + n : i;
}

/* floor(x) as an int, without the library call (the marches' hot path) */
static inline int peel_grid_floor(double x)
{
    int i = (int)x;
    return x < i ? i - 1 : i;
}

/* The cell along one axis of a coordinate x of a surface `size` long in
 * n cells, or -1 outside it (a wrapped axis has no outside). */
static inline int peel_grid_axis(double x, double size, int n, double inv_h, int wrap)
{
    if (wrap)
        return fabs(x) < 1e15 ? peel_grid_wrap(peel_grid_floor(x * inv_h), n) : -1;
    if (!(x >= 0 && x <= size))
        return -1;
    int i = (int)(x * inv_h);
    return i < n ? i : n - 1;
}

/* Cell index at a point, or -1 outside. Inline: the relaxation marches
 * call it at every half cell. */
static inline int peel_grid_cell_at(const PeelGrid *g, PeelVec2 p)
{
    int i = peel_grid_axis(p.x, g->width, g->nx, g->inv_h, g->wrap[0]);
    int j = peel_grid_axis(p.y, g->height, g->ny, g->inv_h, g->wrap[1]);
    return i < 0 || j < 0 ? -1 : j * g->nx + i;
}

/* Index i along an axis of n cells: wrapped round, or clamped to it
 * (peel_axis_clamp), or -1 past its ends (peel_axis_step). */
static inline int peel_axis_clamp(int i, int n, int wrap)
{
    return wrap ? peel_grid_wrap(i, n) : (i < 0 ? 0 : (i >= n ? n - 1 : i));
}
static inline int peel_axis_step(int i, int n, int wrap)
{
    return wrap ? peel_grid_wrap(i, n) : (i < 0 || i >= n ? -1 : i);
}

/* Column i (row j) of the grid, wrapped or clamped as the surface is. */
static inline int peel_grid_col(const PeelGrid *g, int i) { return peel_axis_clamp(i, g->nx, g->wrap[0]); }
static inline int peel_grid_row(const PeelGrid *g, int j) { return peel_axis_clamp(j, g->ny, g->wrap[1]); }

static inline PeelVec2 peel_grid_cell_centre(const PeelGrid *g, int cell)
{
    return peel_v2((cell % g->nx + 0.5) * g->h, (cell / g->nx + 0.5) * g->h);
}

/* b - a; along a wrapped axis the shortest way, through the edges. */
static inline PeelVec2 peel_grid_delta(const PeelGrid *g, PeelVec2 a, PeelVec2 b)
{
    /* the usual case, two points less than half the surface apart, costs
     * a comparison (the marches ask at every step) */
    PeelVec2 d = peel_v2_sub(b, a);
    return peel_v2(peel_wrap(d.x, g->wrap[0] ? g->width : 0), peel_wrap(d.y, g->wrap[1] ? g->height : 0));
}

/* The metric of a cell, or of the cell at p, or NULL (the same both ways:
 * asked before any lookup, so a surface without one pays nothing). */
static inline const float *peel_grid_metric(const PeelGrid *g, int cell)
{
    return g->metric && cell >= 0 ? &g->metric[3 * (size_t)cell] : NULL;
}
static inline const float *peel_grid_metric_at(const PeelGrid *g, PeelVec2 p)
{
    return g->metric ? peel_grid_metric(g, peel_grid_cell_at(g, p)) : NULL;
}

/* With a metric M (det 1) at a point: a unit direction on the chart to the
 * unit direction it is on the object (sqrt(M) r, in the frame where the
 * chart's axes are unstretched), and back (sqrt(M^-1) d); sqrt of a 2 x 2
 * of det 1 is (M + I) / sqrt(tr M + 2). */
static inline PeelVec2 peel_metric_to_object(const float *m, PeelVec2 r)
{
    double k = 1 / sqrt(m[0] + m[2] + 2);
    return peel_v2_norm(peel_v2(((m[0] + 1) * r.x + m[1] * r.y) * k, (m[1] * r.x + (m[2] + 1) * r.y) * k));
}
static inline PeelVec2 peel_metric_to_chart(const float *m, PeelVec2 d)
{
    double k = 1 / sqrt(m[0] + m[2] + 2);
    return peel_v2_norm(peel_v2(((m[2] + 1) * d.x - m[1] * d.y) * k, (-m[1] * d.x + (m[0] + 1) * d.y) * k));
}
/* How much longer a unit step along r (unit, on the chart) is on the
 * object than the scale alone makes it: sqrt(r' M r). */
static inline double peel_metric_stretch(const float *m, PeelVec2 r)
{
    return sqrt(m[0] * r.x * r.x + 2 * m[1] * r.x * r.y + m[2] * r.y * r.y);
}
/* The least of peel_metric_stretch over the directions: sqrt of M's
 * smaller eigenvalue. A step of chart length l min / stretch(r) along r
 * is as long on the object whichever way r is, and never longer than l. */
static inline double peel_metric_least(const float *m)
{
    double t = m[0] + m[2];
    return sqrt(fmax(1e-12, 0.5 * (t - sqrt(fmax(0, t * t - 4)))));
}

/* The direction on the chart square on the object to a curve whose
 * Euclidean normal on the chart is r: M^-1 r, unit. */
static inline PeelVec2 peel_metric_normal(const float *m, PeelVec2 r)
{
    return peel_v2_norm(peel_v2(m[2] * r.x - m[1] * r.y, -m[1] * r.x + m[0] * r.y));
}

#endif
