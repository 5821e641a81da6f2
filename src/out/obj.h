/* The curls as a Wavefront OBJ (--export obj), for other renderers. */
#ifndef PEEL_OBJ_H
#define PEEL_OBJ_H

#include "core/base.h"
#include "io/writer.h"
#include "peel/types.h"
#include "shape/map.h"

/* v, vn and vt lines for each chunk as it comes, then its f lines
 * (1-based, every corner v/vt/vn), into one scratch writer; the same
 * vertices and triangles as the mesh2, in the scene's units; vt is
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
/* A PeelMeshSink: one chunk of curls. */
int peel_obj_add(void *obj, const PeelMesh *chunk, PeelError *err);
/* A PeelWriteFn of a const PeelObjCurls *: a header, then the text. */
int peel_obj_write(PeelWriter *w, const void *obj, PeelError *err);
void peel_obj_close(PeelObjCurls *o);

#endif
