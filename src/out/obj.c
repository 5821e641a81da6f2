/* The curls as a Wavefront OBJ (obj.h). */
#include "out/obj.h"

#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"

int peel_obj_open(PeelObjCurls *o, const PeelMap *map, const PeelUnit *unit, double width, double height,
                  int file_axes, PeelScratch *store, PeelError *err)
{
    memset(o, 0, sizeof *o);
    o->map = *map;
    o->unit = *unit;
    o->width = width;
    o->height = height;
    o->file_axes = file_axes;
    o->part = malloc(sizeof *o->part);
    if (!o->part) {
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    if (peel_writer_open_scratch(o->part, store, err)) {
        free(o->part);
        o->part = NULL;
        return -1;
    }
    return 0;
}

int peel_obj_add(void *obj, const PeelMesh *m, PeelError *err)
{
    (void)err;
    PeelObjCurls *o = obj;
    PeelWriter *w = o->part;
    for (int i = 0; i < m->nv; i++) {
        double p[3], n[3];
        peel_map_point(&o->map, &m->v[3 * (size_t)i], p);
        peel_map_normal(&o->map, &m->v[3 * (size_t)i], &m->n[3 * (size_t)i], n);
        if (!o->file_axes)
            p[2] = -p[2], n[2] = -n[2]; /* POV-Ray's left-handed axes into OBJ's (obj.h) */
        peel_writer_puts(w, "v ");
        for (int k = 0; k < 3; k++) {
            peel_writer_len(w, p[k], 8, &o->unit); /* as the mesh2's (pov.c) */
            peel_writer_puts(w, k < 2 ? " " : "\nvn ");
        }
        for (int k = 0; k < 3; k++) {
            peel_writer_num(w, n[k], 5);
            peel_writer_puts(w, k < 2 ? " " : "\nvt ");
        }
        peel_writer_num(w, m->uv[2 * (size_t)i] / o->width, 6);
        peel_writer_puts(w, " ");
        peel_writer_num(w, m->uv[2 * (size_t)i + 1] / o->height, 6);
        peel_writer_puts(w, "\n");
    }
    /* the mesh2's order (pov.c), counter-clockwise seen from the paint in
     * POV-Ray's axes: z negated keeps it so in OBJ's, the file's own axes
     * (a mirror image of POV-Ray's) turn it round (obj.h) */
    int turn = peel_map_mirrored(&o->map) != o->file_axes;
    for (int f = 0; f < m->nf; f++) {
        peel_writer_puts(w, "f");
        for (int k = 0; k < 3; k++) {
            long long idx = o->nv + m->f[3 * (size_t)f + (turn && k ? 3 - k : k)] + 1;
            peel_writer_puts(w, " ");
            peel_writer_int(w, idx);
            peel_writer_puts(w, "/");
            peel_writer_int(w, idx);
            peel_writer_puts(w, "/");
            peel_writer_int(w, idx);
        }
        peel_writer_puts(w, "\n");
    }
    o->nv += m->nv;
    o->nf += m->nf;
    return 0;
}

int peel_obj_write(PeelWriter *w, const void *obj, PeelError *err)
{
    const PeelObjCurls *o = obj;
    peel_writer_printf(w,
                       "# Written by peel %s: the curls of one surface, %lld vertices, %lld triangles,\n"
                       "# in %s, %s;\n"
                       "# faces counter-clockwise seen from their vn (the paint's side), OBJ's right-handed rule;\n"
                       "# vt is where the paint lay, in the mask's unit square.\n"
                       "o curls\n",
                       PEEL_VERSION, o->nv, o->nf, o->unit.name,
                       o->file_axes ? "in the mesh's own axes (as its OBJ gives them)"
                                    : "POV-Ray's axes with z negated (x, y, -z): a flat surface in the x-y plane, its paint facing +z");
    return peel_writer_append(w, o->part, err);
}

void peel_obj_close(PeelObjCurls *o)
{
    if (o->part)
        peel_writer_discard(o->part);
    free(o->part);
    o->part = NULL;
}
