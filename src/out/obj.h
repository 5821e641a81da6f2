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
 * (u / width, v / height), the mask's unit square.
 *
 * OBJ is right-handed; the mesh2 is in POV-Ray's left-handed axes, where
 * the curls' faces run counter-clockwise seen from the paint. So that
 * every face runs counter-clockwise seen from the side its vn point to
 * (as Blender and other right-handed tools read a face), a shape peel
 * makes (plane, cylinder, box, sphere, arc) is written with z negated
 * (x, y, -z: a surface's paint faces +z), and a mesh read from an OBJ
 * (file_axes) in that file's own axes, its faces' corners reversed. */
typedef struct PeelObjCurls {
    PeelWriter *part;
    long long nv, nf;
    PeelMap map;
    PeelUnit unit;
    double width, height;   /* the surface's, metres */
    int file_axes;          /* 1: the axes of the mesh's own OBJ (z as it is) */
} PeelObjCurls;

int peel_obj_open(PeelObjCurls *o, const PeelMap *map, const PeelUnit *unit, double width, double height,
                  int file_axes, PeelScratch *store, PeelError *err);
/* A PeelMeshSink: one chunk of curls. */
int peel_obj_add(void *obj, const PeelMesh *chunk, PeelError *err);
/* A PeelWriteFn of a const PeelObjCurls *: a header, then the text. */
int peel_obj_write(PeelWriter *w, const void *obj, PeelError *err);
void peel_obj_close(PeelObjCurls *o);

#endif
