/* The 2D grid over a surface (4.1): per cell paint properties in four
 * directions, crack id, adhesion state. */
#ifndef PEEL_GRID_H
#define PEEL_GRID_H

#include "core/base.h"
#include "model/crack.h"
#include "scene/field.h"
#include "scene/scene.h"

#define PEEL_NO_CRACK (-1)

/* The grid is opaque: its cells hold the simulation's working marks too
 * (model/grid_impl.h). What other stages read goes through the calls below. */
typedef struct PeelGrid PeelGrid;

/* Whether a cell's paint still holds to the base (4.4). Between cracks (so
 * in every snapshot) a cell is in one of these two states. */
typedef enum { PEEL_ATTACHED = 0, PEEL_DETACHED = 1 } PeelAdhesion;

typedef enum { PEEL_SIGMA, PEEL_SB, PEEL_SC, PEEL_DELTA } PeelQuantity;

/* Fills the grid from the surface's size, seed and paint fields. Returns 0
 * or -1 with a message (no memory, or crack strength above break strength
 * somewhere on a textured or noisy surface). */
int peel_grid_create(const PeelSurfaceDef *def, PeelGrid **out, PeelError *err);
void peel_grid_destroy(PeelGrid *g);
/* The bytes a grid for def takes: cells, crack strengths, block tree. The
 * one estimate, used to refuse a scene and to report the state's size. */
double peel_grid_bytes(const PeelSurfaceDef *def);

/* The first cell centre where the crack strength is above the break
 * strength (4.2: S_c < S_b, or cracks would never stop), as the grid would
 * hold it: returns 1 and where, or 0. One point for plain fields. */
int peel_grid_strength_violation(const PeelSurfaceDef *def, double *x, double *y, double *sc,
                                 double *sb);

void peel_grid_dims(const PeelGrid *g, int *nx, int *ny);
double peel_grid_cell_size(const PeelGrid *g);
int peel_grid_crack_of(const PeelGrid *g, int cell);  /* crack id or PEEL_NO_CRACK */
PeelAdhesion peel_grid_adhesion(const PeelGrid *g, int cell);
int peel_grid_detached_cells(const PeelGrid *g);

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
/* The side of the grid's blocks, in cells (8). */
int peel_grid_block(void);
/* A layer under paint (docs/model.md, "Layers"): where exposed[cell] is 0
 * the paint above still covers this one, so it bears no stress and cannot
 * come loose there. Call before the simulation starts. */
void peel_grid_shield(PeelGrid *g, const uint8_t *exposed);
/* 1 where a cell lies off its surface's chart (no paint there: a border
 * inside the surface rectangle), 0 elsewhere and on every other shape. */
int peel_grid_off_chart(const PeelGrid *g, int cell);
/* Distance along dir from p through detached cells to attached paint
 * (4.4): the first of three attached samples in a row, h/2 apart; it stops
 * at the border, at max_dist, at paint another crack detached, or at half
 * the way to a cell of an older crack (the midline: detached paint has one
 * owner); a later crack's cells are passed over. Paint that own's side
 * `side` (0: the left of its path) found loose only part way across a cell
 * is attached beyond that edge. */
double peel_grid_attached_distance(const PeelGrid *g, PeelVec2 p, PeelVec2 dir,
                                   int own, int side, double max_dist);

/* Adhesion width W_a (4.4) of one side of segment a-b with end bisectors
 * ba, bb (pointing to that side: the left of a-b is side 0): the mean over
 * marches h/2 apart of the attached distance, each march reaching at most
 * reach D_r. */
double peel_grid_side_adhesion(const PeelGrid *g, double reach, int own, PeelVec2 a, PeelVec2 b,
                               PeelVec2 ba, PeelVec2 bb);
/* W_a of every segment side of a crack, smoothed along it. */
void peel_grid_adhesion_widths(const PeelGrid *g, double reach, PeelCrack *crack);

#endif
