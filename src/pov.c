#include "peel/pov.h"

#include <string.h>
#include "alloc.h"

void peel_pov_begin(PeelWriter *w, const PeelScene *scene)
{
    peel_writer_printf(w,
                       "// Written by peel %s from scene '%s'. Do not edit: run peel again.\n"
                       "// Include povray/peel.inc first; put this folder on the library path (+L).\n"
                       "#declare %s_Surfaces = %d;\n",
                       PEEL_VERSION, scene->name, scene->name, scene->n_surfaces);
}

static int mesh_valid(const PeelMesh *m)
{
    for (size_t i = 0; i < 3 * (size_t)m->nv; i++)
        if (!peel_is_valid(m->v[i]) || !peel_is_valid(m->n[i]))
            return 0;
    for (size_t i = 0; i < 2 * (size_t)m->nv; i++)
        if (!peel_is_valid(m->uv[i]))
            return 0;
    return 1;
}

int peel_pov_surface(PeelWriter *w, const PeelScene *scene, const PeelSurfaceDef *def,
                     const char *mask_file, const PeelMesh *m, PeelError *err)
{
    if (!mesh_valid(m)) {
        peel_error_set(err, NULL, 0, "internal error: the curls of surface '%s' hold a non-finite number", def->name);
        return -1;
    }
    /* names are identifiers (checked when the scene was read); the mask
     * file name is ours, made of them */
    const char *sn = scene->name, *nm = def->name;
    peel_writer_printf(w, "\n// surface %s: %g x %g, curls in %d triangles\n", nm,
                       def->width, def->height, m->nf);
    peel_writer_printf(w, "#declare %s_%s_Width = ", sn, nm);
    peel_writer_num(w, def->width, 6);
    peel_writer_printf(w, ";\n#declare %s_%s_Height = ", sn, nm);
    peel_writer_num(w, def->height, 6);
    peel_writer_printf(w, ";\n#declare %s_%s_Mask = \"%s\";\n", sn, nm, mask_file);
    peel_writer_printf(w, "#declare %s_%s_HasCurls = %d;\n", sn, nm, m->nf > 0);
    if (m->nf > 0) {
        peel_writer_printf(w, "#declare %s_%s_Curls = mesh2 {\n  vertex_vectors { %d", sn, nm, m->nv);
        for (int i = 0; i < m->nv; i++) {
            peel_writer_puts(w, i % 4 ? ", <" : ",\n    <");
            for (int k = 0; k < 3; k++) {
                if (k)
                    peel_writer_puts(w, ",");
                peel_writer_num(w, m->v[3 * (size_t)i + k], 6);
            }
            peel_writer_puts(w, ">");
        }
        peel_writer_printf(w, "\n  }\n  normal_vectors { %d", m->nv);
        for (int i = 0; i < m->nv; i++) {
            peel_writer_puts(w, i % 4 ? ", <" : ",\n    <");
            for (int k = 0; k < 3; k++) {
                if (k)
                    peel_writer_puts(w, ",");
                peel_writer_num(w, m->n[3 * (size_t)i + k], 5);
            }
            peel_writer_puts(w, ">");
        }
        peel_writer_printf(w, "\n  }\n  uv_vectors { %d", m->nv);
        for (int i = 0; i < m->nv; i++) {
            peel_writer_puts(w, i % 5 ? ", <" : ",\n    <");
            peel_writer_num(w, m->uv[2 * (size_t)i], 5);
            peel_writer_puts(w, ",");
            peel_writer_num(w, m->uv[2 * (size_t)i + 1], 5);
            peel_writer_puts(w, ">");
        }
        peel_writer_printf(w, "\n  }\n  face_indices { %d", m->nf);
        for (int i = 0; i < m->nf; i++) {
            peel_writer_puts(w, i % 6 ? ", <" : ",\n    <");
            for (int k = 0; k < 3; k++) {
                if (k)
                    peel_writer_puts(w, ",");
                peel_writer_int(w, m->f[3 * (size_t)i + k]);
            }
            peel_writer_puts(w, ">");
        }
        peel_writer_puts(w, "\n  }\n}\n");
    } else {
        peel_writer_printf(w, "#declare %s_%s_Curls = 0;\n", sn, nm);
    }
    peel_writer_printf(w,
                       "#macro %s_%s_Object(PaintT, BaseT, UnderT)\n"
                       "  Peel_Surface(%s_%s_Width, %s_%s_Height, %s_%s_Mask, %s_%s_HasCurls, %s_%s_Curls, PaintT, BaseT, UnderT)\n"
                       "#end\n",
                       sn, nm, sn, nm, sn, nm, sn, nm, sn, nm, sn, nm);
    return 0;
}
