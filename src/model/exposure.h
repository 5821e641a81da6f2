/* Weather on a surface (not the paper's: docs/model.md, "Exposure"): each
 * cell's exposure F from the surface's shape in 3D (its low parts, the
 * paint below its ledges, the faces towards the sun, its edges, creases
 * and free borders) and the user's exposure map. The grid multiplies each
 * paint field by F to that field's response (scene/field.h). */
#ifndef PEEL_EXPOSURE_H
#define PEEL_EXPOSURE_H

#include "core/base.h"
#include "scene/scene.h"

/* The parts of a cell's exposure before their strengths: each in [0, 1],
 * but the edge part, in [0, 2] (a corner's two edges). */
typedef struct PeelExposureParts {
    float low;    /* g: how low the cell lies on the surface, squared (1: the lowest) */
    float run;    /* r: 1 - its drop below the ledge above it / reach (0: none within reach) */
    float sun;    /* s: cos of the angle between its normal and the sun (0: facing away) */
    float edge;   /* e: 1 - its distance to the nearest edge / edge_dist (0: farther), plus the
                   * same of the nearest other edge (a corner's second: its label distinct) */
    float across; /* radians: the way to (or from) the nearest edge, on the surface */
} PeelExposureParts;

/* A cell's exposures: F, then the stress's F in each of the PEEL_DIRS
 * directions, whose edge part is 2 e cos^2 of the angle to `across` (the
 * same mean, but the stress across an edge rises most: cracks there run
 * along it). */
#define PEEL_EXPOSURE_STRIDE (1 + PEEL_DIRS)

/* Each cell's exposures (> 0) on a grid of nx x ny cells of size h over
 * def, cell (i, j) at [(j * nx + i) * PEEL_EXPOSURE_STRIDE]: *F NULL when
 * def's exposure is off (every F 1), else those doubles to free; parts,
 * when not NULL, gets
 * the same of PeelExposureParts (to free; NULL when off). Returns 0, or
 * -1 with a message (no memory). */
int peel_exposure_cells(const PeelSurfaceDef *def, int nx, int ny, double h, double **F,
                        PeelExposureParts **parts, PeelError *err);

#endif
