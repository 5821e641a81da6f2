/* The shading mask (5): 1 where paint lies on the base, 0 where the base
 * shows (inside the openings and under the strips that curled away). */
#ifndef PEEL_MASK_H
#define PEEL_MASK_H

#include "peel/scene.h"
#include "peel/surface.h"

/* Rows [j0, j1) of the mask of a snapshot: def->width x def->height pixels
 * in all, row 0 at the top (v = H), 65535 = paint; anti-aliased edges.
 * The caller schedules the pieces (several threads may fill disjoint rows
 * of one buffer at once); nothing is allocated. */
void peel_mask_render_rows(const PeelSnapshot *snap, const PeelMaskDef *def, uint16_t *pixels,
                           int j0, int j1);

#endif
