/* Pictures of the fields, like the paper's Figures 3 and 4, so that a
 * person can watch the model work (peel --debug). */
#ifndef PEEL_DEBUG_H
#define PEEL_DEBUG_H

#include "model/grid.h"

typedef enum {
    PEEL_DEBUG_RATIO,       /* stress / break strength (before the run: Fig. 3a) */
    PEEL_DEBUG_DEFORMATION, /* accumulated deformation delta (Fig. 4a) */
    PEEL_DEBUG_SHEAR,       /* shearing stress / adhesion strength (Fig. 4b) */
    PEEL_DEBUG_DETACHED     /* detached cells grey, crack cells dark */
} PeelDebugKind;

/* The largest ratio per cell, kept before the simulation changes it. */
float *peel_debug_ratio_snapshot(const PeelGrid *g);
/* Picture kind (ratio from the kept snapshot), each cell as many pixels as
 * make the longer side about 512; NULL: no memory. */
uint8_t *peel_debug_render(const PeelGrid *g, PeelDebugKind kind, const float *ratio, int *w, int *h);
/* The kinds' names in file names: "ratio", "deformation", ... */
extern const char *const peel_debug_names[4];

#endif
