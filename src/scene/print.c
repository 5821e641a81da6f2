/* --print-scene: the scene as read, every default filled in, in the scene
 * file's syntax and the schema's order, so that it reads back the same. */
#include <stdio.h>
#include <string.h>

#include "scene/schema.h"
#include "shape/chart.h"

/* A float in libconfig syntax: always with a point, so lists stay of one type. */
static const char *fnum(char *buf, double v)
{
    snprintf(buf, 32, "%.9g", v);
    if (!strpbrk(buf, ".eEn"))
        strcat(buf, ".0");
    return buf;
}

/* A field; a texture's scale 0 ("the whole surface") as the surface's
 * size, which reads back the same. */
static void print_field(FILE *out, const char *ind, const char *name, const PeelFieldDef *f,
                        const PeelSurfaceDef *s, int length)
{
    char a[32], b[32], c[32], d[32], e[32];
    const PeelUnit *u = &s->unit;
    fprintf(out, "%s%s = { value = %s; dir = [%s, %s, %s, %s];", ind, name,
            fnum(a, length ? peel_unit_from_metres(u, f->value) : f->value),
            fnum(b, f->dir[0]), fnum(c, f->dir[1]), fnum(d, f->dir[2]), fnum(e, f->dir[3]));
    if (f->texture.file) {
        const PeelTextureDef *t = &f->texture;
        fprintf(out, "\n%s  texture = { file = \"", ind);
        for (const char *p = t->file; *p; p++) {
            /* in libconfig's string syntax */
            if (*p == '"' || *p == '\\')
                fputc('\\', out);
            fputc(*p, out);
        }
        fprintf(out, "\"; channel = %d; min = %s; max = %s;", t->channel, fnum(a, t->min), fnum(b, t->max));
        fprintf(out, " scale = [%s, %s]; offset = [%s, %s]; repeat = %s; };",
                fnum(a, peel_unit_from_metres(u, t->scale[0] > 0 ? t->scale[0] : s->width)),
                fnum(b, peel_unit_from_metres(u, t->scale[1] > 0 ? t->scale[1] : s->height)),
                fnum(c, peel_unit_from_metres(u, t->offset[0])), fnum(d, peel_unit_from_metres(u, t->offset[1])),
                t->repeat ? "true" : "false");
    }
    if (f->noise.enabled) {
        const PeelNoiseDef *n = &f->noise;
        fprintf(out, "\n%s  noise = { scale = %s; octaves = %d; amplitude = %s; seed = %llu; };", ind,
                fnum(a, peel_unit_from_metres(u, n->scale)), n->octaves, fnum(b, n->amplitude), (unsigned long long)n->seed);
    }
    /* a paint field's response, where the surface has exposure (which
     * keeps the scenes without it printed as before) */
    if (PEEL_EXPOSURE_ON(&s->exposure) && f != &s->exposure.map && strcmp(name, "brittleness"))
        fprintf(out, " exposure = %s;", fnum(a, f->exposure));
    fprintf(out, " };\n");
}

/* A shape other than a plane (a plane's size is width and height). */
static void print_shape(FILE *out, const PeelSurfaceDef *s)
{
    if (s->shape == PEEL_SHAPE_CYLINDER) {
        char a[32], b[32], a0[32], a1[32];
        fprintf(out, "    shape = { type = \"cylinder\"; radius = %s; height = %s;",
                fnum(a, peel_unit_from_metres(&s->unit, s->radius)),
                fnum(b, peel_unit_from_metres(&s->unit, s->chart ? s->arc_height : s->height)));
        if (s->chart)
            fprintf(out, " angle = [%s, %s];", fnum(a0, s->angle[0]), fnum(a1, s->angle[1]));
        fprintf(out, " };\n");
    } else if (s->shape == PEEL_SHAPE_MESH) {
        char shown[sizeof s->mesh_file * 4];
        peel_printable(s->mesh_file, shown, sizeof shown);
        fprintf(out, "    shape = { type = \"mesh\"; file = \"%s\"; };\n", shown);
    } else if (s->shape == PEEL_SHAPE_BOX) {
        char a[32], b[32], d[32];
        fprintf(out, "    shape = { type = \"box\"; size = [%s, %s, %s]; };\n", fnum(a, peel_unit_from_metres(&s->unit, s->box[0])),
                fnum(b, peel_unit_from_metres(&s->unit, s->box[1])), fnum(d, peel_unit_from_metres(&s->unit, s->box[2])));
    } else if (s->shape == PEEL_SHAPE_SPHERE) {
        char a[32], lo[32], hi[32];
        if (s->latitude[0] > -90 || s->latitude[1] < 90)
            fprintf(out, "    shape = { type = \"sphere\"; radius = %s; latitude = [%s, %s]; };\n",
                    fnum(a, peel_unit_from_metres(&s->unit, s->radius)), fnum(lo, s->latitude[0]), fnum(hi, s->latitude[1]));
        else
            fprintf(out, "    shape = { type = \"sphere\"; radius = %s; };\n", fnum(a, peel_unit_from_metres(&s->unit, s->radius)));
    }
}

/* The schema's keys of s, in its groups. */
static void print_keys(FILE *out, const PeelSurfaceDef *s)
{
    char group[64] = "";
    for (size_t k = 0; k < PEEL_SCHEMA_KEYS; k++) {
        const PeelKey *key = &peel_schema[k];
        if (!strcmp(key->path, "cells"))
            continue;
        /* a cylinder's size is its shape's */
        if (s->shape != PEEL_SHAPE_PLANE && (!strcmp(key->path, "width") || !strcmp(key->path, "height")))
            continue;
        if (key->off == offsetof(PeelSurfaceDef, paint.strength_crack) && !s->paint.has_strength_crack)
            continue;
        if (peel_key_is_exposure(key) && !PEEL_EXPOSURE_ON(&s->exposure))
            continue;
        const char *dot = strchr(key->path, '.');
        size_t gl = dot ? (size_t)(dot - key->path) : 0;
        if (strlen(group) != gl || strncmp(group, key->path, gl)) {
            if (group[0])
                fprintf(out, "    };\n");
            snprintf(group, sizeof group, "%.*s", (int)gl, key->path);
            if (gl)
                fprintf(out, "    %s = {\n", group);
        }
        const char *leaf = dot ? dot + 1 : key->path;
        const char *ind = gl ? "      " : "    ";
        const char *base = (const char *)s + key->off;
        if (key->kind == PEEL_KEY_FIELD)
            print_field(out, ind, leaf, (const PeelFieldDef *)base, s, key->length);
        else if (key->kind == PEEL_KEY_INT && key->off == offsetof(PeelSurfaceDef, seed))
            fprintf(out, "%s%s = %lld;\n", ind, leaf, s->seed);
        else if (key->kind == PEEL_KEY_INT)
            fprintf(out, "%s%s = %d;\n", ind, leaf, *(const int *)base);
        else if (key->kind == PEEL_KEY_BOOL)
            fprintf(out, "%s%s = %s;\n", ind, leaf, *(const int *)base ? "true" : "false");
        else if (key->kind == PEEL_KEY_VEC3) {
            char x[32], y[32], z[32];
            const double *d = (const double *)base;
            fprintf(out, "%s%s = [%s, %s, %s];\n", ind, leaf, fnum(x, d[0]), fnum(y, d[1]), fnum(z, d[2]));
        }
        else {
            char nb[32];
            double v = *(const double *)base;
            fprintf(out, "%s%s = %s;\n", ind, leaf, fnum(nb, key->length ? peel_unit_from_metres(&s->unit, v) : v));
        }
    }
    if (group[0])
        fprintf(out, "    };\n");
}

/* The layers below, each in full (the top one is the paint above). */
static void print_layers(FILE *out, const PeelSurfaceDef *s)
{
    if (s->layers < 2)
        return;
    fprintf(out, "    layers = (\n      { },\n");
    for (int l = 0; l + 1 < s->layers; l++) {
        PeelPaintDef *p = (PeelPaintDef *)&s->below[l];
        fprintf(out, "      {\n");
        for (size_t k = 0; k < PEEL_SCHEMA_KEYS; k++) {
            const PeelKey *key = &peel_schema[k];
            if (!peel_key_is_paint(key) || (key->off == offsetof(PeelSurfaceDef, paint.strength_crack) && !p->has_strength_crack))
                continue;
            if (key->kind == PEEL_KEY_FIELD)
                print_field(out, "        ", key->path + 6, peel_key_paint_member(p, key), s, key->length);
            else {
                char nb[32];
                double v = *(const double *)peel_key_paint_member(p, key);
                fprintf(out, "        %s = %s;\n", key->path + 6,
                        fnum(nb, key->length ? peel_unit_from_metres(&s->unit, v) : v));
            }
        }
        fprintf(out, "      }%s\n", l + 2 < s->layers ? "," : "");
    }
    fprintf(out, "    );\n");
}

void peel_scene_print(const PeelScene *scene, FILE *out)
{
    fprintf(out, "name = \"%s\";\n", scene->name);
    if (scene->unit.metres != 1)
        fprintf(out, "units = \"%s\";\n", scene->unit.name);
    fprintf(out, "surfaces = (\n");
    for (int i = 0; i < scene->n_surfaces; i++) {
        const PeelSurfaceDef *s = &scene->surfaces[i];
        fprintf(out, "  {\n    name = \"%s\";\n", s->name);
        print_shape(out, s);
        print_keys(out, s);
        print_layers(out, s);
        fprintf(out, "  }%s\n", i + 1 < scene->n_surfaces ? "," : "");
    }
    fprintf(out, ");\n");
}
