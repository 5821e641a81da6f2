/* Pictures of the surface made beside its mask (--export height, normal,
 * distance, state, cover, crevice): a 16-bit height map (displacement-ready), a normal
 * map of that height, a 16-bit distance to the nearest crack edge, a
 * 16-bit state map and a 16-bit cover (the mask, loose flat paint as paint) and a 16-bit signed distance to
 * the cover's edge (crevice), and the distance to the nearest thin crack's
 * middle (lines). The values are documented in docs/simulator.md ("Exports"). */
#ifndef PEEL_MAPS_H
#define PEEL_MAPS_H

#include <stdint.h>

#include "out/curl.h"
#include "out/raster.h"
#include "strip/surface.h"

/* The full scale of the height map, metres: 65535 is this high. */
double peel_export_height_max(const PeelCurlDef *curl);
/* Height above the base: the paint's thickness where the mask says paint
 * (in proportion at its anti-aliased edges), the curls where they are
 * higher; 0 .. peel_export_height_max, as 0 .. 65535. NULL: no memory. */
uint16_t *peel_export_height(const PeelHeightRaster *r, const uint16_t *mask, const PeelCurlDef *curl);
/* The mask with the paint that came loose but still lies over the base
 * counted as paint: 65535 where the paint covers the base (holding, or a
 * loose sheet lying flat or lifted less than its thickness: curl.offset +
 * curl.thickness), 0 where the base shows (the opening, under a lifted
 * curl, where paint broke off); in between at the edges, as the mask. A
 * renderer that shades the flat paint from it draws no line where a loose
 * sheet meets the paint round it. NULL: no memory. */
uint16_t *peel_export_cover(const PeelHeightRaster *r, const uint16_t *mask, const PeelCurlDef *curl);
/* A tangent-space normal map of the height map (as 16-bit values of full
 * scale hmax over a width x height surface): per pixel the unit normal of
 * the height's central differences, (x, y, z) to RGB as (n + 1) / 2 x 255,
 * x towards +u, y towards +v (up the picture). NULL: no memory. */
uint8_t *peel_export_normal(const uint16_t *height, int w, int h, double width, double height_m,
                            double hmax);
/* Distance from each pixel to the nearest pixel where the base shows (the
 * mask below one half), in metres, over dmax as 0 .. 65535 (clamped):
 * 0 inside the cracks. NULL: no memory. */
uint16_t *peel_export_distance(const uint16_t *mask, int w, int h, double width, double dmax);
/* The crevice map's range, metres: a point this far from the cover's edge
 * or farther reads 0 (in the base) or 65535 (in the paint). peel.inc's
 * Peel_Crevice_Range is the same. */
#define PEEL_CREVICE_RANGE 0.02
/* The distance from each pixel to the cover's edge, signed, as one picture:
 * 32768 on the edge (half way between a paint pixel and a base pixel, the
 * cover read at one half), rising into the paint to 65535 at
 * PEEL_CREVICE_RANGE from the base, falling into the base to 0 at that far
 * from the paint. A renderer darkens the base and dirties the paint near
 * the edge with one look-up of it (peel.inc, "Crevices"). width is the
 * surface's, metres. NULL: no memory. */
uint16_t *peel_export_crevice(const uint16_t *cover, int w, int h, double width);
/* The paint's layer for a renderer's height field: the cover with every
 * opening no more than two pixels across filled with paint (65535), the
 * rest the cover's own values (with their anti-aliased rims). A hairline is
 * drawn by the mask; a height field of it would dip by as much as each
 * pixel's share of it, a string of beads along the crack; an opening wider
 * than that keeps its step at the cover's edge, the whole smoothed by
 * (1 2 1) x (1 2 1) / 16: the step a slope about two pixels wide that
 * follows the crack's curve, not the pixels' staircase (whose facets drew
 * black beads along the edge). NULL: no memory. */
uint16_t *peel_export_layer(const uint16_t *cover, int w, int h);
/* The lines map's range, metres: a pixel this far from a thin crack's
 * middle, or farther, reads 65535. peel.inc's Peel_Line_Range is the same. */
#define PEEL_LINES_RANGE 0.004
/* A thin crack, for the lines map: its opening no wider than this many
 * mask pixels (the layer map closes those of 2; a line of at least two
 * pixels drawn down a crack of up to 4 is its dark core, and a crack that
 * widens a little along its way is not broken into dashes where it does). */
#define PEEL_LINES_OPEN 4.0
/* A line's weight (lines.c): 1 up to an opening of PEEL_LINES_HAIR
 * (metres: the finest hairlines'), PEEL_LINES_WEIGHT from PEEL_LINES_FULL
 * (a crack open over a millimetre), between them by the opening's
 * logarithm; the distance is over the weight, so the open cracks of the
 * first two generations draw lines up to twice a hairline's width
 * (docs/model.md, "Hairlines inside the cells"). */
#define PEEL_LINES_HAIR 0.00003
#define PEEL_LINES_FULL 0.0012
#define PEEL_LINES_WEIGHT 2.0
/* The distance from each pixel's centre to the middle of the nearest thin
 * crack (an opening of PEEL_LINES_OPEN pixels at most, none of its paint
 * broken off) over its weight (PEEL_LINES_WEIGHT), over PEEL_LINES_RANGE as 0 .. 65535: a renderer draws each
 * such crack as a line of an even width and darkness where the map is
 * below half the width (peel.inc, "Lines"). w x h is the mask's size.
 * NULL: no memory. */
uint16_t *peel_export_lines(const PeelSnapshot *snap, int w, int h);
/* What each pixel is: 0 paint, 21845 an open crack (the base between the
 * crack's lips), 43690 paint come loose and curled away (the base under a
 * curl), 65535 broken off (a flake: model/flake.h). NULL: no memory. */
uint16_t *peel_export_state(const PeelSnapshot *snap, const PeelMaskDef *m, const uint16_t *mask);

#endif
