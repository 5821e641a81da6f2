#include "out/pov.h"

#include "shape/chart.h"

#include <stdlib.h>
#include <string.h>
#include "core/alloc.h"
#include "io/output_path.h"

/* The names' prefix: the scene's name, or a frame's (pov.h). */
static const char *prefix_of(const PeelPovScene *ps)
{
    return ps->prefix ? ps->prefix : ps->scene->name;
}

static void pov_begin(PeelWriter *w, const PeelScene *scene, const char *sn, int draft)
{
    peel_writer_printf(w,
                       "// Written by peel %s from scene '%s'. Do not edit: run peel again.\n"
                       "// Include povray/peel.inc first; put this folder on the library path (+L).\n",
                       PEEL_VERSION, scene->name);
    if (draft)
        peel_writer_printf(w,
                           "// A draft's %s.inc (peel.inc's Peel_Inc with Peel_Draft declared): the same\n"
                           "// names, the curls lighter (rows %d curl.max_poly apart, half the columns).\n",
                           scene->name, PEEL_CURL_DRAFT_ROWS);
    peel_writer_printf(w, "#declare %s_Surfaces = %d;\n", sn, scene->n_surfaces);
    /* a scene not in metres says so, for peel.inc (Peel_Unit) */
    if (scene->unit.metres != 1)
        peel_writer_printf(w,
                           "#declare %s_Unit = %.10g; // its lengths are in %s: metres per unit\n"
                           "#ifdef (Peel_Unit) #if (Peel_Unit != %s_Unit) #warning \"%s is in %s: declare Peel_Unit = %.10g before peel.inc\" #end #end\n",
                           sn, scene->unit.metres, scene->unit.name, sn, sn, scene->unit.name, scene->unit.metres);
    if (draft)
        return;
    peel_writer_printf(w,
                       "// The curls' mesh2 are in %s_curls.inc, parsed here unless Peel_No_Curls\n"
                       "// is declared (then every surface is flat paint and its mask).\n"
                       "#ifdef (Peel_No_Curls) #declare %s_Curls_Loaded = 0; #else #declare %s_Curls_Loaded = 1;\n"
                       "  #ifdef (%s_Folder) #include concat(%s_Folder, \"%s_curls.inc\") #else #include \"%s_curls.inc\" #end\n"
                       "#end\n",
                       sn, sn, sn, sn, sn, sn, sn);
}

static int mesh_valid(const PeelMesh *m)
{
    for (size_t i = 0; i < 3 * (size_t)m->nv; i++)
        if (!peel_is_valid(m->v[i]) || !peel_is_valid(m->n[i]))
            return 0;
    for (size_t i = 0; m->uv && i < 2 * (size_t)m->nv; i++)
        if (!peel_is_valid(m->uv[i]))
            return 0;
    return 1;
}

int peel_pov_curls_open(PeelPovCurls *c, const PeelMap *map, PeelScratch *store, PeelError *err)
{
    memset(c, 0, sizeof *c);
    c->map = *map;
    c->unit = peel_unit_metres();
    for (int k = 0; k < 4; k++) {
        c->part[k] = malloc(sizeof *c->part[k]);
        if (!c->part[k]) {
            peel_error_set(err, NULL, 0, "out of memory");
            peel_pov_curls_close(c);
            return -1;
        }
        if (peel_writer_open_scratch(c->part[k], store, err)) {
            free(c->part[k]);
            c->part[k] = NULL;
            peel_pov_curls_close(c);
            return -1;
        }
    }
    return 0;
}

int peel_pov_curls_open_draft(PeelPovCurls *c, PeelScratch *store, PeelError *err)
{
    if (!(c->draft = malloc(sizeof *c->draft))) {
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    if (peel_pov_curls_open(c->draft, &c->map, store, err)) {
        free(c->draft);
        c->draft = NULL;
        return -1;
    }
    c->draft->unit = c->unit;
    return 0;
}

void peel_pov_curls_settle(PeelPovCurls *c)
{
    if (c->draft)
        peel_pov_curls_settle(c->draft);
    for (int k = 0; k < 4; k++)
        if (c->part[k])
            peel_writer_settle(c->part[k]);
    if (c->flakes)
        peel_writer_settle(c->flakes);
}

void peel_pov_curls_close(PeelPovCurls *c)
{
    if (c->draft) {
        peel_pov_curls_close(c->draft);
        free(c->draft);
        c->draft = NULL;
    }
    for (int k = 0; k < 4; k++) {
        if (c->part[k])
            peel_writer_discard(c->part[k]);
        free(c->part[k]);
        c->part[k] = NULL;
    }
    if (c->flakes)
        peel_writer_discard(c->flakes);
    free(c->flakes);
    c->flakes = NULL;
    free(c->flake_rest);
    c->flake_rest = NULL;
    c->flake_n = c->flake_crumbs = c->flake_nf = 0;
}

/* The separator before item i of a block: a new line every `per` items,
 * counted over the whole block, so chunks join into the same text. */
static void sep(PeelWriter *w, long long i, int per)
{
    peel_writer_puts(w, i % per ? ", <" : ",\n    <");
}

/* k numbers; lengths (u not NULL) in the unit u. In the short form
 * (".25", not "0.25000"): POV-Ray reads a mesh2 character by character,
 * and every band of a render parses the curls again (docs/performance.md). */
static void vec(PeelWriter *w, const double *x, int k, int decimals, const PeelUnit *u)
{
    for (int j = 0; j < k; j++) {
        if (j)
            peel_writer_puts(w, ",");
        if (u)
            peel_writer_len_short(w, x[j], decimals, u);
        else
            peel_writer_short(w, x[j], decimals);
    }
    peel_writer_puts(w, ">");
}

int peel_pov_curls_add(void *curls, const PeelMesh *m, PeelError *err)
{
    PeelPovCurls *c = curls;
    if (!mesh_valid(m)) {
        peel_error_set(err, NULL, 0, "internal error: a curl holds a non-finite number");
        return -1;
    }
    for (int i = 0; i < m->nv; i++) {
        long long g = c->nv + i;
        double p[3], n[3];
        peel_map_point(&c->map, &m->v[3 * (size_t)i], p);
        peel_map_normal(&c->map, &m->v[3 * (size_t)i], &m->n[3 * (size_t)i], n);
        sep(c->part[0], g, 4);
        /* to 0.01 um (in metres): finer than the cells where a curl
         * narrows to its point (a few um), so rounding folds none */
        vec(c->part[0], p, 3, PEEL_POV_CURL_DECIMALS, &c->unit);
        sep(c->part[1], g, 4);
        /* unit normals to 1e-4 (an angle of 1e-4 rad: no shading moves
         * by a level of 255) */
        vec(c->part[1], n, 3, PEEL_POV_NORMAL_DECIMALS, NULL);
        sep(c->part[2], g, 5);
        vec(c->part[2], &m->uv[2 * (size_t)i], 2, 5, &c->unit);
    }
    PeelWriter *f = c->part[3];
    /* a map that turns the frame over turns the faces back (map.h) */
    int mirrored = peel_map_mirrored(&c->map);
    for (int i = 0; i < m->nf; i++) {
        sep(f, c->nf + i, 6);
        for (int k = 0; k < 3; k++) {
            if (k)
                peel_writer_puts(f, ",");
            peel_writer_int(f, c->nv + m->f[3 * (size_t)i + (mirrored && k ? 3 - k : k)]);
        }
        peel_writer_puts(f, ">");
    }
    c->nv += m->nv;
    c->nf += m->nf;
    return 0;
}

/* A whole block of n vectors of k numbers, `per` a line (lengths, with u,
 * in the unit u). */
static void vectors_block(PeelWriter *w, const char *name, const double *x, int n, int k, int per, int decimals,
                          const PeelUnit *u)
{
    peel_writer_printf(w, "  %s { %d", name, n);
    for (int i = 0; i < n; i++) {
        sep(w, i, per);
        vec(w, &x[(size_t)k * i], k, decimals, u);
    }
    peel_writer_puts(w, "\n  }\n");
}

/* A whole face_indices block of nf triangles. */
static void faces_block(PeelWriter *w, const int *f, int nf)
{
    peel_writer_printf(w, "  face_indices { %d", nf);
    for (int i = 0; i < nf; i++) {
        sep(w, i, 6);
        for (int k = 0; k < 3; k++) {
            if (k)
                peel_writer_puts(w, ",");
            peel_writer_int(w, f[3 * (size_t)i + k]);
        }
        peel_writer_puts(w, ">");
    }
    peel_writer_puts(w, "\n  }\n");
}

/* One part of a chip (a face or the rim) as a mesh2 of texture T. */
static void chip_part(PeelWriter *w, const PeelMesh *m, const char *tex, const PeelUnit *u)
{
    peel_writer_puts(w, " mesh2 {\n");
    vectors_block(w, "vertex_vectors", m->v, m->nv, 3, 4, 6, u);
    vectors_block(w, "normal_vectors", m->n, m->nv, 3, 4, PEEL_POV_NORMAL_DECIMALS, NULL);
    faces_block(w, m->f, m->nf);
    peel_writer_printf(w, "  texture { %s } }\n", tex);
}

/* A chip or a crumb (what, k-th) in the surface's frame, where it lay, so
 * that the textures (in that frame) stay on its paint; its matrix lays it
 * on the ground. */
static void chip_write(PeelWriter *w, const PeelPiece *p, const char *what, int k, const PeelUnit *u)
{
    peel_writer_printf(w, "union { // %s %d, %s up\n", what, k, p->paint_up ? "paint" : "underside");
    chip_part(w, &p->paint, "PaintT", u);
    chip_part(w, &p->under, "UnderT", u);
    chip_part(w, &p->edge, "EdgeT", u);
    peel_writer_puts(w, " matrix <");
    for (int q = 0; q < 12; q++) {
        if (q)
            peel_writer_puts(w, ", ");
        if (q < 9)
            peel_writer_num(w, p->m[q], 8);
        else
            peel_writer_len(w, p->m[q], 6, u);
    }
    peel_writer_puts(w, ">\n}\n");
}

/* Where chip p rests on the ground: its outline's centroid's x and z,
 * its lowest point's y, and its radius (the mean distance of its outline
 * from the centroid: a long chip's shade no wider than it is across). */
static void chip_rest(const PeelPiece *p, double rest[4])
{
    const double *m = p->m;
    double low = INFINITY, r = 0, a = 0;
    PeelVec2 c = peel_v2(0, 0);
    const PeelMesh *ms[3] = {&p->paint, &p->under, &p->edge};
    for (int q = 0; q < 3; q++)
        for (int i = 0; i < ms[q]->nv; i++) {
            const double *v = &ms[q]->v[3 * i];
            low = fmin(low, m[1] * v[0] + m[4] * v[1] + m[7] * v[2] + m[10]);
        }
    for (int q = 0; q < p->n; q++) {
        PeelVec2 u = peel_v2_sub(p->outline[q], p->at), w = peel_v2_sub(p->outline[(q + 1) % p->n], p->at);
        double k = peel_v2_cross(u, w);
        a += k, c.x += k * (u.x + w.x), c.y += k * (u.y + w.y);
    }
    c = fabs(a) > 0 ? peel_v2_add(p->at, peel_v2_scale(c, 1 / (3 * a))) : p->at;
    for (int q = 0; q < p->n; q++)
        r += peel_v2_len(peel_v2_sub(p->outline[q], c)) / p->n;
    rest[0] = m[9] + m[0] * c.x + m[3] * c.y;
    rest[1] = low;
    rest[2] = m[11] + m[2] * c.x + m[5] * c.y;
    rest[3] = r;
}

static int pieces_valid(const PeelPiece *p, int n)
{
    for (int k = 0; k < n; k++)
        if (!mesh_valid(&p[k].paint) || !mesh_valid(&p[k].under) || !mesh_valid(&p[k].edge))
            return 0;
    return 1;
}

int peel_pov_flakes_add(PeelPovCurls *c, const PeelPieces *ps, PeelScratch *store, PeelError *err)
{
    if (ps->n == 0)
        return 0;
    if (!pieces_valid(ps->p, ps->n) || !pieces_valid(ps->crumbs, ps->n_crumbs)) {
        peel_error_set(err, NULL, 0, "internal error: a flake holds a non-finite number");
        return -1;
    }
    if (!(c->flakes = malloc(sizeof *c->flakes))) {
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    if (peel_writer_open_scratch(c->flakes, store, err)) {
        free(c->flakes);
        c->flakes = NULL;
        return -1;
    }
    if (!(c->flake_rest = malloc(sizeof *c->flake_rest * 4 * (size_t)ps->n))) {
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    for (int k = 0; k < ps->n; k++) {
        chip_write(c->flakes, &ps->p[k], "chip", k, &c->unit);
        chip_rest(&ps->p[k], &c->flake_rest[4 * k]);
    }
    for (int k = 0; k < ps->n_crumbs; k++)
        chip_write(c->flakes, &ps->crumbs[k], "crumb", k, &c->unit);
    c->flake_n = ps->n;
    c->flake_crumbs = ps->n_crumbs;
    c->flake_nf = ps->nf;
    return 0;
}

/* A surface's pieces that broke off, when it has some: the macro that
 * lays them on the ground. */
static int pov_surface_flakes(PeelWriter *w, const char *sn, const char *nm, PeelPovCurls *c, PeelError *err)
{
    if (!c->flakes)
        return 0;
    peel_writer_printf(w, "// the paint that broke off: %lld chips on the ground and %lld crumbs, in %lld triangles;\n"
                          "// %s_%s_Flakes(PaintT, UnderT, EdgeT): their paint sides, undersides and broken edges\n"
                          "#declare %s_%s_Flakes_Chips = %lld;\n#macro %s_%s_Flakes(PaintT, UnderT, EdgeT)\nunion {\n",
                       c->flake_n, c->flake_crumbs, c->flake_nf, sn, nm, sn, nm, c->flake_n, sn, nm);
    if (peel_writer_append(w, c->flakes, err))
        return -1;
    peel_writer_puts(w, "}\n#end\n");
    /* where each chip rests, for a contact shadow under it */
    peel_writer_printf(w, "// where each chip rests: <x, y, z, r>, its middle over the ground, its lowest point, its mean radius\n"
                          "#declare %s_%s_Flakes_Rests = array[%lld] {", sn, nm, c->flake_n);
    for (long long k = 0; k < c->flake_n; k++) {
        peel_writer_puts(w, k % 4 ? ", <" : (k ? ",\n  <" : "\n  <"));
        for (int q = 0; q < 4; q++) {
            if (q)
                peel_writer_puts(w, ", ");
            peel_writer_len(w, c->flake_rest[4 * k + q], 5, &c->unit);
        }
        peel_writer_puts(w, ">");
    }
    peel_writer_puts(w, "\n}\n");
    return 0;
}

/* A shape laid out as a chart (a mesh, a box, a sphere, an arc of a
 * cylinder: chart.h): its
 * triangles as a mesh2 with
 * the uvs in surface coordinates, as the curls' are, and the macro that
 * paints it (peel.inc, Peel_Mesh). */
static void pov_mesh_body(PeelWriter *w, const char *sn, const PeelSurfaceDef *def)
{
    const PeelChart *ch = def->chart;
    const char *nm = def->name;
    peel_writer_printf(w, "// the object: %d triangles\n#declare %s_%s_Body = mesh2 {\n", ch->nt, sn, nm);
    vectors_block(w, "vertex_vectors", ch->pos, ch->nv, 3, 4, 6, &def->unit);
    vectors_block(w, "normal_vectors", ch->nrm, ch->nv, 3, 4, PEEL_POV_NORMAL_DECIMALS, NULL);
    vectors_block(w, "uv_vectors", ch->uv, ch->nv, 2, 5, 6, &def->unit);
    faces_block(w, ch->tri, ch->nt);
    peel_writer_printf(w,
                       "}\n#macro %s_%s_Object(PaintT, BaseT, UnderT)\n"
                       "  Peel_Mesh(%s_%s_Body, %s_%s_Width, %s_%s_Height, %s_%s_Mask, %s_%s_HasCurls, %s_%s_Curls, PaintT, BaseT, UnderT)\n"
                       "#end\n",
                       sn, nm, sn, nm, sn, nm, sn, nm, sn, nm, sn, nm, sn, nm);
}

/* A surface's object macro, SN_NM_Object(PaintT, BaseT, UnderT), by its
 * shape (peel.inc): a cylinder's, a chart's body, or a plane's board. */
static void pov_surface_object(PeelWriter *w, const char *sn, const PeelSurfaceDef *def)
{
    const char *nm = def->name;
    if (def->shape == PEEL_SHAPE_CYLINDER) {
        /* a cylinder: the surface wrapped round the y axis (peel.inc) */
        peel_writer_printf(w, "#declare %s_%s_Radius = ", sn, nm);
        peel_writer_len(w, def->radius, 6, &def->unit);
        peel_writer_puts(w, ";\n");
        if (!def->chart) /* a part of the way round is a chart's body (below) */
            peel_writer_printf(w,
                               "#macro %s_%s_Object(PaintT, BaseT, UnderT)\n"
                               "  Peel_Cylinder(%s_%s_Radius, %s_%s_Height, %s_%s_Mask, %s_%s_HasCurls, %s_%s_Curls, PaintT, BaseT, UnderT)\n"
                               "#end\n",
                               sn, nm, sn, nm, sn, nm, sn, nm, sn, nm, sn, nm);
    }
    if (def->chart)
        pov_mesh_body(w, sn, def);
    else if (def->shape != PEEL_SHAPE_CYLINDER)
        /* the paint's own thickness for peel.inc's Peel_Paint_Layer, for
         * the call only */
        peel_writer_printf(w,
                           "#macro %s_%s_Object(PaintT, BaseT, UnderT)\n"
                           "  #declare Peel_Surface_Thickness = %s_%s_Thickness;\n"
                           "  Peel_Surface(%s_%s_Width, %s_%s_Height, %s_%s_Mask, %s_%s_HasCurls, %s_%s_Curls, PaintT, BaseT, UnderT)\n"
                           "  #undef Peel_Surface_Thickness\n"
                           "#end\n",
                           sn, nm, sn, nm, sn, nm, sn, nm, sn, nm, sn, nm, sn, nm);
}

/* A stack of paints (scene `layers`): a mask a layer, and the macro that
 * blends their textures top first, the base last (peel.inc). */
static void pov_surface_layers(PeelWriter *w, const char *sn, const PeelSurfaceDef *def)
{
    const char *nm = def->name;
    peel_writer_printf(w, "#declare %s_%s_Layers = %d;\n#declare %s_%s_Masks = array[%d] {", sn, nm, def->layers, sn, nm,
                       def->layers);
    for (int k = 0; k < def->layers; k++) {
        char kind[16], file[512];
        peel_mask_kind(kind, sizeof kind, k + 1);
        peel_output_path(file, sizeof file, NULL, sn, nm, kind);
        peel_writer_printf(w, "%s\"%s\"", k ? ", " : "", file);
    }
    /* a plane's board, a chart's body (Peel_Mesh_Layered) or a cylinder
     * (Peel_Cylinder_Layered) */
    int cyl = def->shape == PEEL_SHAPE_CYLINDER && !def->chart;
    peel_writer_printf(w, "}\n#macro %s_%s_Layered(Textures, UnderT)\n", sn, nm);
    if (!def->chart && !cyl)
        peel_writer_printf(w, "  #declare Peel_Surface_Thickness = %s_%s_Thickness;\n", sn, nm);
    peel_writer_printf(w, "  Peel_%sLayered(", def->chart ? "Mesh_" : (cyl ? "Cylinder_" : ""));
    if (def->chart)
        peel_writer_printf(w, "%s_%s_Body, ", sn, nm);
    peel_writer_printf(w, "%s_%s_%s, %s_%s_Height, %s_%s_Masks, %s_%s_Layers, Textures, %s_%s_HasCurls, %s_%s_Curls, UnderT)\n",
                       sn, nm, cyl ? "Radius" : "Width", sn, nm, sn, nm, sn, nm, sn, nm, sn, nm);
    if (!def->chart && !cyl)
        peel_writer_puts(w, "  #undef Peel_Surface_Thickness\n");
    peel_writer_puts(w, "#end\n");
}

/* Declarations of one surface; mask_file is a plain file name. Its curls
 * are in PREFIX_curls.inc (pov_surface_curls), loaded or not. */
static void pov_surface(PeelWriter *w, const char *sn, const PeelSurfaceDef *def,
                        const char *mask_file, const PeelPovCurls *c)
{
    /* names are identifiers (checked when the scene was read); the mask
     * file name is ours, made of them */
    const char *nm = def->name;
    peel_writer_printf(w, "\n// surface %s: %g x %g, curls in %lld triangles\n", nm,
                       peel_unit_from_metres(&def->unit, def->width), peel_unit_from_metres(&def->unit, def->height), c->nf);
    peel_writer_printf(w, "#declare %s_%s_Width = ", sn, nm);
    peel_writer_len(w, def->width, 6, &def->unit);
    peel_writer_printf(w, ";\n#declare %s_%s_Height = ", sn, nm);
    peel_writer_len(w, def->height, 6, &def->unit);
    /* the paint's thickness (curl.thickness): peel.inc's Peel_Paint_Layer */
    peel_writer_printf(w, ";\n#declare %s_%s_Thickness = ", sn, nm);
    peel_writer_len(w, def->curl.thickness, 7, &def->unit);
    peel_writer_printf(w, ";\n#declare %s_%s_Mask = \"%s\";\n", sn, nm, mask_file);
    if (c->nf > 0)
        peel_writer_printf(w, "#declare %s_%s_HasCurls = %s_Curls_Loaded;\n"
                              "#if (!%s_%s_HasCurls) #declare %s_%s_Curls = 0; #end\n",
                           sn, nm, sn, sn, nm, sn, nm);
    else
        peel_writer_printf(w, "#declare %s_%s_HasCurls = 0;\n#declare %s_%s_Curls = 0;\n", sn, nm, sn, nm);
    pov_surface_object(w, sn, def);
    if (def->layers > 1)
        pov_surface_layers(w, sn, def);
}

/* One surface's curls in PREFIX_curls.inc: its head (the same as in
 * NAME.inc) and its mesh2. */
static int pov_surface_curls(PeelWriter *w, const char *sn, const PeelSurfaceDef *def,
                             PeelPovCurls *c, PeelError *err)
{
    const char *nm = def->name;
    peel_writer_printf(w, "\n// surface %s: %g x %g, curls in %lld triangles\n", nm,
                       peel_unit_from_metres(&def->unit, def->width), peel_unit_from_metres(&def->unit, def->height), c->nf);
    if (c->nf == 0)
        return 0;
    static const char *block[4] = {"vertex_vectors", "normal_vectors", "uv_vectors",
                                   "face_indices"};
    peel_writer_printf(w, "#declare %s_%s_Curls = mesh2 {\n", sn, nm);
    for (int k = 0; k < 4; k++) {
        peel_writer_printf(w, "%s  %s { %lld", k ? "\n  }\n" : "", block[k],
                           k < 3 ? c->nv : c->nf);
        if (peel_writer_append(w, c->part[k], err))
            return -1;
    }
    peel_writer_puts(w, "\n  }\n}\n");
    return 0;
}

/* One array over the surfaces: item(w, i) writes element i. */
static void pov_array(PeelWriter *w, const PeelPovScene *ps, const char *what,
                      void (*item)(PeelWriter *, const PeelPovScene *, int))
{
    int n = ps->scene->n_surfaces;
    peel_writer_printf(w, "#declare %s_%s = array[%d] {", prefix_of(ps), what, n);
    for (int i = 0; i < n; i++) {
        peel_writer_puts(w, i ? (i % 8 ? ", " : ",\n  ") : "\n  ");
        item(w, ps, i);
    }
    peel_writer_puts(w, "\n}\n");
}

static void item_name(PeelWriter *w, const PeelPovScene *ps, int i)
{
    peel_writer_printf(w, "\"%s\"", ps->scene->surfaces[i].name);
}
static void item_width(PeelWriter *w, const PeelPovScene *ps, int i)
{
    peel_writer_len(w, ps->scene->surfaces[i].width, 6, &ps->scene->unit);
}
static void item_height(PeelWriter *w, const PeelPovScene *ps, int i)
{
    peel_writer_len(w, ps->scene->surfaces[i].height, 6, &ps->scene->unit);
}
static void item_mask(PeelWriter *w, const PeelPovScene *ps, int i)
{
    char mask[512];
    peel_output_path(mask, sizeof mask, NULL, prefix_of(ps), ps->scene->surfaces[i].name, "mask");
    peel_writer_printf(w, "\"%s\"", mask);
}
static void item_has_curls(PeelWriter *w, const PeelPovScene *ps, int i)
{
    peel_writer_printf(w, "%s_%s_HasCurls", prefix_of(ps), ps->scene->surfaces[i].name);
}

void peel_pov_object_macro(PeelWriter *w, const char *sn, const char *indent)
{
    peel_writer_printf(w,
                       "%s#macro %s_Object(I, PaintT, BaseT, UnderT)\n"
                       "%s  Peel_Surface_Of(%s_Widths, %s_Heights, %s_Masks, %s_HasCurls, %s_Curls, I, PaintT, BaseT, UnderT)\n"
                       "%s#end\n",
                       indent, sn, indent, sn, sn, sn, sn, sn, indent);
}

/* Arrays over the surfaces, in scene order, so a .pov can #for over them:
 * names, sizes, masks, curls (set only where a surface has some) and a
 * macro that makes surface I's object. */
static void pov_arrays(PeelWriter *w, const PeelPovScene *ps)
{
    const char *sn = prefix_of(ps);
    int n = ps->scene->n_surfaces;
    peel_writer_printf(w, "\n// every surface, for #for (I, 0, %s_Surfaces - 1): by index in scene order\n", sn);
    pov_array(w, ps, "Names", item_name);
    pov_array(w, ps, "Widths", item_width);
    pov_array(w, ps, "Heights", item_height);
    pov_array(w, ps, "Masks", item_mask);
    pov_array(w, ps, "HasCurls", item_has_curls);
    peel_writer_printf(w, "#declare %s_Curls = array[%d];\n", sn, n);
    for (int i = 0; i < n; i++)
        if (ps->curls[i].nf > 0)
            peel_writer_printf(w, "#if (%s_%s_HasCurls) #declare %s_Curls[%d] = %s_%s_Curls; #end\n", sn,
                               ps->scene->surfaces[i].name, sn, i, sn, ps->scene->surfaces[i].name);
    int shaped = 0;
    for (int i = 0; i < n; i++)
        shaped |= ps->scene->surfaces[i].shape != PEEL_SHAPE_PLANE;
    if (shaped) {
        /* surfaces of other shapes: each through its own object macro */
        peel_writer_printf(w, "#macro %s_Object(I, PaintT, BaseT, UnderT)\n  #switch (I)\n", sn);
        for (int i = 0; i < n; i++)
            peel_writer_printf(w, "  #case (%d) %s_%s_Object(PaintT, BaseT, UnderT) #break\n", i, sn,
                               ps->scene->surfaces[i].name);
        peel_writer_puts(w, "  #end\n#end\n");
        return;
    }
    peel_pov_object_macro(w, sn, "");
    int layered = 0;
    for (int i = 0; i < n; i++)
        layered |= ps->scene->surfaces[i].layers > 1;
    if (!layered)
        return;
    /* layered surfaces by index: Textures top first, the base last (a
     * surface of one layer takes the first and the last) */
    peel_writer_printf(w, "#macro %s_Layered(I, Textures, UnderT)\n  #switch (I)\n", sn);
    for (int i = 0; i < n; i++) {
        const char *nm = ps->scene->surfaces[i].name;
        if (ps->scene->surfaces[i].layers > 1)
            peel_writer_printf(w, "  #case (%d) %s_%s_Layered(Textures, UnderT) #break\n", i, sn, nm);
        else
            peel_writer_printf(w, "  #case (%d) %s_%s_Object(Textures[0], Textures[dimension_size(Textures, 1) - 1], UnderT) #break\n",
                               i, sn, nm);
    }
    peel_writer_puts(w, "  #end\n#end\n");
}

/* Surface i's curls in a draft: their draft where it has faces, else
 * themselves (so a surface with curls has them in both files). */
static PeelPovCurls *draft_of(const PeelPovScene *ps, int i)
{
    PeelPovCurls *c = &ps->curls[i];
    return c->draft && c->draft->nf > 0 ? c->draft : c;
}

/* NAME.inc, or (draft) NAME_draft.inc with the draft curls in it. */
static int pov_write(PeelWriter *w, const PeelPovScene *ps, int draft, PeelError *err)
{
    const PeelScene *scene = ps->scene;
    const char *sn = prefix_of(ps);
    pov_begin(w, scene, sn, draft);
    if (draft) {
        peel_writer_printf(w, "#ifdef (Peel_No_Curls) #declare %s_Curls_Loaded = 0; #else #declare %s_Curls_Loaded = 1;\n",
                           sn, sn);
        for (int i = 0; i < scene->n_surfaces; i++)
            if (pov_surface_curls(w, sn, &scene->surfaces[i], draft_of(ps, i), err))
                return -1;
        peel_writer_puts(w, "#end\n");
    }
    for (int i = 0; i < scene->n_surfaces; i++) {
        char mask[512];
        peel_output_path(mask, sizeof mask, NULL, sn, scene->surfaces[i].name, "mask");
        pov_surface(w, sn, &scene->surfaces[i], mask, draft ? draft_of(ps, i) : &ps->curls[i]);
        if (pov_surface_flakes(w, sn, scene->surfaces[i].name, &ps->curls[i], err))
            return -1;
    }
    pov_arrays(w, ps);
    return 0;
}

int peel_pov_write(PeelWriter *w, const void *pov, PeelError *err) { return pov_write(w, pov, 0, err); }

int peel_pov_write_draft(PeelWriter *w, const void *pov, PeelError *err) { return pov_write(w, pov, 1, err); }

int peel_pov_write_curls(PeelWriter *w, const void *pov, PeelError *err)
{
    const PeelPovScene *ps = pov;
    const PeelScene *scene = ps->scene;
    const char *sn = prefix_of(ps);
    peel_writer_printf(w,
                       "// Written by peel %s from scene '%s': the curls of %s.inc, which includes\n"
                       "// this file (declare Peel_No_Curls to leave it out). Do not edit.\n",
                       PEEL_VERSION, scene->name, scene->name);
    for (int i = 0; i < scene->n_surfaces; i++)
        if (pov_surface_curls(w, sn, &scene->surfaces[i], &ps->curls[i], err))
            return -1;
    return 0;
}
