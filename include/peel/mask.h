/* The shading mask (5): 1 where paint lies on the base, 0 where the base
 * shows (inside the openings and under the strips that curled away). */
#ifndef PEEL_MASK_H
#define PEEL_MASK_H

#include "peel/crack.h"
#include "peel/merge.h"
#include "peel/scene.h"

/* pixels: def->mask_width x def->mask_height, row 0 at the top (y = H),
 * 65535 = paint. Anti-aliased edges. Returns 0 or -1 (no memory). */
int peel_mask_render(const PeelNetwork *net, const PeelMerged *merged,
                     const PeelSurfaceDef *def, uint16_t *pixels, PeelError *err);

#endif
