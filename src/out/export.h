/* Exports for other renderers and for wear (--export LIST): the curls as
 * a Wavefront OBJ, and pictures of the surface made beside its mask: a
 * 16-bit height map (displacement-ready), a normal map of that height, a
 * 16-bit distance to the nearest crack edge, and a 16-bit state map. The
 * values are documented in the README ("Exports"). */
#ifndef PEEL_EXPORT_H
#define PEEL_EXPORT_H

#include <stdint.h>

#include "out/curl.h"
#include "shape/map.h"
#include "scene/scene.h"
#include "strip/surface.h"
#include "io/writer.h"



/* The curls seen from above: the highest curl point over each mask pixel
 * (metres above the surface, 0 where there is none). A PeelMeshSink fills
 * it chunk by chunk, as the curls are made. */
typedef struct PeelHeightRaster {
    float *z;
    int w, h;               /* the mask's size */
    double width, height;   /* the surface's, metres */
    int wrap[2];            /* periodic in u, v: curls past an edge come in at the other */
} PeelHeightRaster;

int peel_raster_init(PeelHeightRaster *r, int w, int h, double width, double height, PeelError *err);
int peel_raster_add(void *raster, const PeelMesh *chunk, PeelError *err);
void peel_raster_free(PeelHeightRaster *r);

/* The full scale of the height map, metres: 65535 is this high. */
double peel_export_height_max(const PeelCurlDef *curl);
/* Height above the base: the paint's thickness where the mask says paint
 * (in proportion at its anti-aliased edges), the curls where they are
 * higher; 0 .. peel_export_height_max, as 0 .. 65535. NULL: no memory. */
uint16_t *peel_export_height(const PeelHeightRaster *r, const uint16_t *mask, const PeelCurlDef *curl);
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
/* What each pixel is: 0 paint, 21845 an open crack (the base between the
 * crack's lips), 43690 paint come loose and curled away (the base under a
 * curl), 65535 broken off (a flake: flake.h). NULL: no memory. */
uint16_t *peel_export_state(const PeelSnapshot *snap, const PeelMaskDef *m, const uint16_t *mask);

/* The curls as OBJ: v, vn and vt lines for each chunk as it comes, then its
 * f lines (1-based, every corner v/vt/vn), into one scratch writer; the
 * same vertices and triangles as the mesh2, in the scene's units; vt is
 * (u / width, v / height), the mask's unit square. */
typedef struct PeelObjCurls {
    PeelWriter *part;
    long long nv, nf;
    PeelMap map;
    PeelUnit unit;
    double width, height;   /* the surface's, metres */
} PeelObjCurls;

int peel_obj_open(PeelObjCurls *o, const PeelMap *map, const PeelUnit *unit, double width, double height,
                  PeelScratch *store, PeelError *err);
int peel_obj_add(void *obj, const PeelMesh *chunk, PeelError *err);
/* A PeelWriteFn of a const PeelObjCurls *: a header, then the text. */
int peel_obj_write(PeelWriter *w, const void *obj, PeelError *err);
void peel_obj_close(PeelObjCurls *o);

#endif
