/* frames.inc: a #switch over the frames, each case including its frame's
 * NAME_fKKKK.inc and declaring the scene's names (NAME_Surfaces,
 * NAME_Names, ..., NAME_Object, and each surface's NAME_SURFACE_...) as
 * that frame's. */
#include "out/pov_frames.h"

#include <stdio.h>
#include <string.h>

#include "io/output_path.h"
#include "out/pov.h"

void peel_pov_frame_prefix(const char *name, int f, int frames, char *buf, size_t n)
{
    if (f + 1 < frames)
        snprintf(buf, n, "%s_f%04d", name, f + 1);
    else
        snprintf(buf, n, "%s", name);
}

static void frames_head(PeelWriter *w, const char *sn, int frames)
{
    peel_writer_printf(w,
                       "// Written by peel %s from scene '%s': %d frames of its aging. Do not edit.\n"
                       "// Include it instead of %s.inc, with this folder on the library path (+L):\n"
                       "// it includes the frame that clock selects (clock 0: frame 1, clock 1: frame %d;\n"
                       "// or #declare %s_Frame = K first) and declares %s.inc's names for it\n"
                       "// (%s_Surfaces, %s_Names, ..., %s_Object, and each surface's as\n"
                       "// %s_SURFACE_Object), its masks in its folder.\n"
                       "#declare %s_Frames = %d;\n"
                       "#ifndef (%s_Frame) #declare %s_Frame = 1 + int(clock * (%s_Frames - 1) + 0.5); #end\n"
                       "#declare %s_Frame = min(max(%s_Frame, 1), %s_Frames);\n"
                       "#switch (%s_Frame)\n",
                       PEEL_VERSION, sn, frames, sn, frames, sn, sn, sn, sn, sn, sn, sn, frames, sn, sn, sn, sn, sn,
                       sn, sn);
}

/* The scene's names as the frame's (prefix): its arrays, and its object
 * macro (the frame's own where it goes surface by surface: their masks
 * are declared in the frame's folder after). */
static void frame_names(PeelWriter *w, const PeelScene *sc, const char *prefix)
{
    static const char *arrays[] = {"Names", "Widths", "Heights", "Masks", "HasCurls", "Curls", "Surfaces"};
    const char *sn = sc->name;
    for (size_t k = 0; k < sizeof arrays / sizeof arrays[0]; k++)
        peel_writer_printf(w, "  #declare %s_%s = %s_%s;\n", sn, arrays[k], prefix, arrays[k]);
    peel_writer_printf(w, "  #declare %s_Curls_Loaded = %s_Curls_Loaded;\n", sn, prefix);
    if (sc->unit.metres != 1)
        peel_writer_printf(w, "  #declare %s_Unit = %s_Unit;\n", sn, prefix);
    int shaped = 0;
    for (int i = 0; i < sc->n_surfaces; i++)
        shaped |= sc->surfaces[i].shape != PEEL_SHAPE_PLANE;
    if (shaped)
        peel_writer_printf(w, "  #macro %s_Object(I, PaintT, BaseT, UnderT) %s_Object(I, PaintT, BaseT, UnderT) #end\n",
                           sn, prefix);
    else
        peel_pov_object_macro(w, sn, "  ");
}

/* Each surface's names of NAME.inc as the frame's (prefix), after its
 * masks are declared in its folder: SN_SURFACE_Width, _Height, _Thickness, _Mask,
 * _HasCurls, _Curls, _Object(PaintT, BaseT, UnderT), a cylinder's _Radius,
 * a chart's _Body, a layered surface's _Layers, _Masks and
 * _Layered(Textures, UnderT), and the flakes' _Flakes_Chips and
 * _Flakes(PaintT, UnderT, EdgeT) and _Flakes_Rests where the frame has some (as in
 * NAME.inc: #ifdef (SN_SURFACE_Flakes_Chips) tells). */
static void frame_surface_names(PeelWriter *w, const PeelScene *sc, const char *prefix)
{
    static const char *values[] = {"Width", "Height", "Thickness", "Mask", "HasCurls", "Curls"};
    const char *sn = sc->name;
    for (int i = 0; i < sc->n_surfaces; i++) {
        const PeelSurfaceDef *d = &sc->surfaces[i];
        const char *nm = d->name;
        for (size_t k = 0; k < sizeof values / sizeof values[0]; k++)
            peel_writer_printf(w, "  #declare %s_%s_%s = %s_%s_%s;\n", sn, nm, values[k], prefix, nm, values[k]);
        if (d->shape == PEEL_SHAPE_CYLINDER)
            peel_writer_printf(w, "  #declare %s_%s_Radius = %s_%s_Radius;\n", sn, nm, prefix, nm);
        if (d->chart)
            peel_writer_printf(w, "  #declare %s_%s_Body = %s_%s_Body;\n", sn, nm, prefix, nm);
        peel_writer_printf(w, "  #macro %s_%s_Object(PaintT, BaseT, UnderT) %s_%s_Object(PaintT, BaseT, UnderT) #end\n",
                           sn, nm, prefix, nm);
        if (d->layers > 1)
            peel_writer_printf(w,
                               "  #declare %s_%s_Layers = %s_%s_Layers;\n"
                               "  #declare %s_%s_Masks = %s_%s_Masks;\n"
                               "  #macro %s_%s_Layered(Textures, UnderT) %s_%s_Layered(Textures, UnderT) #end\n",
                               sn, nm, prefix, nm, sn, nm, prefix, nm, sn, nm, prefix, nm);
        /* flakes fall from a flat surface only (run.c) */
        if (d->shape == PEEL_SHAPE_PLANE && !d->wrap[0] && !d->wrap[1])
            peel_writer_printf(w,
                               "  #ifdef (%s_%s_Flakes_Chips) #declare %s_%s_Flakes_Chips = %s_%s_Flakes_Chips;\n"
                               "    #macro %s_%s_Flakes(PaintT, UnderT, EdgeT) %s_%s_Flakes(PaintT, UnderT, EdgeT) #end\n"
                               "    #declare %s_%s_Flakes_Rests = %s_%s_Flakes_Rests;\n"
                               "  #end\n",
                               prefix, nm, sn, nm, prefix, nm, sn, nm, prefix, nm, sn, nm, prefix, nm);
    }
}

/* Frame f's masks in its folder (a layered surface's, a layer each);
 * whether a surface is layered. */
static int frame_masks(PeelWriter *w, const PeelScene *sc, const char *prefix, int f)
{
    int layered = 0;
    for (int i = 0; i < sc->n_surfaces; i++) {
        const PeelSurfaceDef *d = &sc->surfaces[i];
        peel_writer_printf(w, "  #declare %s_%s_Mask = \"frames/%04d/%s_%s_mask.png\";\n", prefix, d->name, f + 1,
                           prefix, d->name);
        for (int k = 0; k < d->layers && d->layers > 1; k++) {
            char kind[16], file[512];
            peel_mask_kind(kind, sizeof kind, k + 1);
            peel_output_path(file, sizeof file, NULL, prefix, d->name, kind);
            peel_writer_printf(w, "  #declare %s_%s_Masks[%d] = \"frames/%04d/%s\";\n", prefix, d->name, k, f + 1, file);
        }
        layered |= d->layers > 1;
    }
    return layered;
}

/* The case of frame f. */
static void frame_case(PeelWriter *w, const PeelScene *sc, int f, int frames)
{
    const char *sn = sc->name;
    char prefix[128];
    peel_pov_frame_prefix(sn, f, frames, prefix, sizeof prefix);
    /* PREFIX_Folder first: the frame's .inc finds its curls through it */
    peel_writer_printf(w, "#case (%d)\n  #declare %s_Folder = \"frames/%04d/\";\n  #include \"frames/%04d/%s.inc\"\n",
                       f + 1, prefix, f + 1, f + 1, sn);
    int own = strcmp(prefix, sn) != 0; /* not the last frame: names of its own */
    if (own)
        frame_names(w, sc, prefix);
    int layered = frame_masks(w, sc, prefix, f);
    if (own)
        frame_surface_names(w, sc, prefix);
    if (layered && own)
        peel_writer_printf(w, "  #macro %s_Layered(I, Textures, UnderT) %s_Layered(I, Textures, UnderT) #end\n", sn,
                           prefix);
    if (own)
        peel_writer_printf(w, "  #declare %s_Folder = %s_Folder;\n", sn, prefix);
    peel_writer_puts(w, "#break\n");
}

int peel_pov_write_frames(PeelWriter *w, const void *frames, PeelError *err)
{
    (void)err;
    const PeelPovFrames *pf = frames;
    const char *sn = pf->scene->name;
    frames_head(w, sn, pf->frames);
    for (int f = 0; f < pf->frames; f++)
        frame_case(w, pf->scene, f, pf->frames);
    peel_writer_printf(w,
                       "#end\n"
                       "#for (Peel_I, 0, %s_Surfaces - 1)\n"
                       "  #declare %s_Masks[Peel_I] = concat(%s_Folder, %s_Masks[Peel_I]);\n"
                       "#end\n",
                       sn, sn, sn, sn);
    return 0;
}
