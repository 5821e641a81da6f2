/* The 2D grid over a surface (4.1): per cell paint properties in four
 * directions, crack id, adhesion state. */
#ifndef PEEL_GRID_H
#define PEEL_GRID_H

#include "peel/base.h"
#include "peel/field.h"
#include "peel/scene.h"

#define PEEL_NO_CRACK (-1)

/* 64 bytes, one cache line: the relaxation marches are memory-bound, and
 * a cell of 72 bytes straddled two lines at every access. */
typedef struct PeelCell {
    /* break strength before the surface's directional factors; the break
     * strength in direction k is peel_cell_sb (the paper's S_b) */
    double sb0;
    float sigma[PEEL_DIRS];  /* tensile stress */
    float delta[PEEL_DIRS];  /* accumulated deformation */
    float sa;                /* adhesion strength */
    float dr;                /* relaxation distance */
    int32_t crack;           /* crack id or PEEL_NO_CRACK */
    uint32_t stamp;          /* "already relaxed by this crack side" */
    uint32_t probe;          /* "already seen by this tentative pass" */
    uint8_t detached;
} PeelCell;

typedef struct PeelGrid {
    int nx, ny;
    double h;             /* cell size */
    double inv_h;         /* 1 / h, for the hot lookups */
    double width, height; /* surface size */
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
} PeelGrid;

typedef enum { PEEL_SIGMA, PEEL_SB, PEEL_SC, PEEL_DELTA } PeelQuantity;

/* The break strength of a cell in direction k. */
static inline float peel_cell_sb(const PeelGrid *g, const PeelCell *c, int k)
{
    return (float)fmax(c->sb0 * g->sb_dir[k], 1e-9);
}

/* Fills the grid from the surface's fields. Returns 0 or -1 with a message. */
int peel_grid_create(const PeelSurfaceDef *def, const char *scene_path,
                     PeelGrid **out, PeelError *err);
void peel_grid_destroy(PeelGrid *g);

/* Cell index at a point, or -1 outside. Inline: the relaxation marches
 * call it at every half cell. */
static inline int peel_grid_cell_at(const PeelGrid *g, PeelVec2 p)
{
    if (!(p.x >= 0 && p.y >= 0 && p.x <= g->width && p.y <= g->height))
        return -1;
    int i = (int)(p.x * g->inv_h), j = (int)(p.y * g->inv_h);
    if (i >= g->nx)
        i = g->nx - 1;
    if (j >= g->ny)
        j = g->ny - 1;
    return j * g->nx + i;
}

static inline PeelVec2 peel_grid_cell_centre(const PeelGrid *g, int cell)
{
    return peel_v2((cell % g->nx + 0.5) * g->h, (cell / g->nx + 0.5) * g->h);
}
/* Bilinear over the four nearest cell centres, all directions. */
void peel_grid_sample(const PeelGrid *g, PeelQuantity q, PeelVec2 p,
                      double out[PEEL_DIRS]);
/* Linear between the two nearest direction samples; angle in radians. */
double peel_dir_value(const double v[PEEL_DIRS], double angle);
/* The two direction samples around an angle and the weight of the second. */
void peel_dir_weights(double angle, int *k0, int *k1, double *t);
/* Gradient of the direction-averaged crack strength. */
PeelVec2 peel_grid_gradient_sc(const PeelGrid *g, PeelVec2 p);
/* Ratio max_k sigma_k / S_b,k of a cell; cells with a crack give -1. */
double peel_grid_ratio(const PeelGrid *g, int cell);
/* The free cell of highest ratio (4.2); returns its ratio, -1 if none. */
double peel_grid_max_ratio(PeelGrid *g, int *cell);
/* A cell changed: its block's best ratio is recomputed on the next query. */
void peel_grid_touch(PeelGrid *g, int cell);
/* Distance along dir from p through detached cells to attached paint
 * (4.4): the first of three attached samples in a row, h/2 apart; it stops
 * at the border, at a cell of another crack than own, or at max_dist. */
double peel_grid_attached_distance(const PeelGrid *g, PeelVec2 p, PeelVec2 dir,
                                   int own, double max_dist);

#endif
