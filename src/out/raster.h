/* The curls seen from above, for the height and normal maps (maps.h): the
 * highest curl point over each mask pixel. */
#ifndef PEEL_RASTER_H
#define PEEL_RASTER_H

#include "core/base.h"
#include "peel/types.h"

/* Metres above the surface, 0 where there is no curl. A PeelMeshSink
 * (peel_raster_add) fills it chunk by chunk, as the curls are made. */
typedef struct PeelHeightRaster {
    float *z;
    int w, h;               /* the mask's size */
    double width, height;   /* the surface's, metres */
    int wrap[2];            /* periodic in u, v: curls past an edge come in at the other */
} PeelHeightRaster;

int peel_raster_init(PeelHeightRaster *r, int w, int h, double width, double height, PeelError *err);
int peel_raster_add(void *raster, const PeelMesh *chunk, PeelError *err);
void peel_raster_free(PeelHeightRaster *r);

#endif
