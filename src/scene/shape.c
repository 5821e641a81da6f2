/* A surface's `shape` group: a plane, a cylinder (or a part of one), or an
 * object laid out as a chart (a mesh's OBJ, a box, a sphere), which then
 * fixes the surface's size. */
#include "scene/shape.h"

#include <stdlib.h>
#include <string.h>

#include "shape/chart.h"
#include "core/alloc.h"

/* The chart made for surface s (its builder's rc and message): kept by
 * the scene, and the surface's size is the chart's. */
static int take_chart(PeelReader *c, const config_setting_t *at, const char *key, PeelSurfaceDef *s, int rc, PeelChart *chart,
                      const PeelError *why)
{
    if (rc)
        return peel_reader_fail(c, at, "'%s' (surface '%s'): %s", key, s->name, why->msg);
    /* the surface's size made here: in a plane's range of width and height */
    if (!(chart->width >= 1e-6 && chart->width <= 1e6 && chart->height >= 1e-6 && chart->height <= 1e6)) {
        peel_reader_fail(c, at, "'%s' (surface '%s'): laid out with the object's area, the chart is %g x %g m, "
                         "outside a surface's 1e-06 to 1e+06 m", key, s->name, chart->width, chart->height);
        peel_chart_free(chart);
        return -1;
    }
    if (!(s->chart = malloc(sizeof *s->chart))) {
        peel_chart_free(chart);
        return peel_reader_fail(c, at, "out of memory");
    }
    *s->chart = *chart;
    s->width = chart->width;
    s->height = chart->height;
    return 0;
}

double peel_scene_chart_bytes(const PeelScene *scene)
{
    double bytes = 0;
    for (int i = 0; i < scene->n_surfaces; i++)
        if (scene->surfaces[i].chart && !scene->surfaces[i].chart_borrowed)
            bytes += peel_chart_bytes(scene->surfaces[i].chart);
    return bytes;
}

/* An earlier surface's chart of the same OBJ in the same unit, shared
 * (read once: 300 surfaces on one mesh hold it once); 1 when there is one. */
static int share_mesh(PeelReader *c, PeelSurfaceDef *s)
{
    const PeelScene *sc = c->scene;
    for (int i = 0; sc && i < sc->n_surfaces && &sc->surfaces[i] != s; i++) {
        const PeelSurfaceDef *o = &sc->surfaces[i];
        if (o->shape == PEEL_SHAPE_MESH && o->chart && !strcmp(o->mesh_file, s->mesh_file) &&
            o->unit.metres == s->unit.metres) {
            s->chart = o->chart;
            s->chart_borrowed = 1;
            s->width = o->chart->width;
            s->height = o->chart->height;
            return 1;
        }
    }
    return 0;
}

/* A mesh's OBJ (found from the scene's folder, read in the scene's
 * units, within what --max-memory leaves after the charts before it), a
 * box's or a sphere's cross of faces. */
static int read_chart(PeelReader *c, const config_setting_t *sh, const config_setting_t *g, PeelSurfaceDef *s)
{
    static const char *size_keys[] = {"width", "height"};
    static const char *names[] = {"", "", "mesh", "box", "sphere"};
    for (int k = 0; k < 2; k++)
        if (config_setting_get_member(g, size_keys[k]))
            return peel_reader_fail(c, config_setting_get_member(g, size_keys[k]),
                        "a %s's size is its uv chart's (laid out with the object's area): give no '%s'", names[s->shape],
                        size_keys[k]);
    PeelChart chart;
    PeelError why;
    if (s->shape == PEEL_SHAPE_MESH) {
        const config_setting_t *fs = config_setting_get_member(sh, "file");
        const char *file = fs ? config_setting_get_string(fs) : NULL;
        if (!file || !file[0])
            return peel_reader_fail(c, fs ? fs : sh, "a mesh shape needs 'file', the path of a Wavefront OBJ with uvs");
        if (strlen(file) >= sizeof s->mesh_file)
            return peel_reader_fail(c, fs, "'shape.file': path too long (%zu characters, at most %zu)", strlen(file),
                                    sizeof s->mesh_file - 1);
        snprintf(s->mesh_file, sizeof s->mesh_file, "%s", file);
        if (share_mesh(c, s))
            return 0;
        double left = c->max_mb - (c->scene ? peel_scene_chart_bytes(c->scene) / (1024.0 * 1024.0) : 0);
        char path[8192];
        if (file[0] == '/' || !c->dir)
            snprintf(path, sizeof path, "%s", file);
        else
            snprintf(path, sizeof path, "%s/%s", c->dir, file);
        return take_chart(c, fs, "shape.file", s, peel_chart_read_obj_within(path, s->unit.metres, left, &chart, &why),
                          &chart, &why);
    }
    if (s->shape == PEEL_SHAPE_BOX) {
        const config_setting_t *sz = config_setting_get_member(sh, "size");
        if (!sz)
            return peel_reader_fail(c, sh, "a box needs 'size', [x, y, z]");
        if (peel_setting_get_vec(c, sz, 3, 1e-6, 1e6, 1, s->box))
            return -1;
        return take_chart(c, sz, "shape", s, peel_chart_box(s->box, &chart, &why), &chart, &why);
    }
    const config_setting_t *r = config_setting_get_member(sh, "radius");
    if (!r)
        return peel_reader_fail(c, sh, "a sphere needs 'radius'");
    if (peel_setting_get_length(c, r, 1e-6, 1e6, &s->radius))
        return -1;
    /* a band of latitudes: degrees, lo < hi */
    s->latitude[0] = -90, s->latitude[1] = 90;
    const config_setting_t *lat = config_setting_get_member(sh, "latitude");
    if (lat && peel_setting_get_vec(c, lat, 2, -90, 90, 0, s->latitude))
        return -1;
    if (lat && !(s->latitude[1] - s->latitude[0] >= 1))
        return peel_reader_fail(c, lat, "'shape.latitude' must be [low, high] in degrees with high at least 1 above low");
    return take_chart(c, r, "shape", s,
                      peel_chart_sphere(s->radius, PEEL_SPHERE_QUADS, s->latitude[0], s->latitude[1], &chart, &why), &chart,
                      &why);
}

/* A cylinder: its radius (and height, or the surface's) fix its size, the
 * width being the way round, 2 pi r; a part of the way round is laid out
 * as a chart. */
static int read_cylinder(PeelReader *c, const config_setting_t *sh, const config_setting_t *g, PeelSurfaceDef *s)
{
    const config_setting_t *r = config_setting_get_member(sh, "radius");
    if (!r)
        return peel_reader_fail(c, sh, "a cylinder needs 'radius'");
    if (peel_setting_get_length(c, r, 1e-6, 1e6, &s->radius))
        return -1;
    if (config_setting_get_member(g, "width"))
        return peel_reader_fail(c, config_setting_get_member(g, "width"), "a cylinder's width is its way round, 2 pi radius: give 'radius' instead");
    s->width = 2 * M_PI * s->radius;
    const config_setting_t *hs = config_setting_get_member(sh, "height");
    if (hs && peel_setting_get_length(c, hs, 1e-6, 1e6, &s->height))
        return -1;
    /* a part of the way round: [from, to] degrees, laid out as a chart
     * (an arc of the cylinder, its uvs the unrolled arc's) */
    s->angle[0] = 0, s->angle[1] = 360;
    const config_setting_t *an = config_setting_get_member(sh, "angle");
    if (!an)
        return 0;
    if (peel_setting_get_vec(c, an, 2, -360, 720, 0, s->angle))
        return -1;
    if (!(s->angle[1] - s->angle[0] >= 1 && s->angle[1] - s->angle[0] <= 360))
        return peel_reader_fail(c, an, "'shape.angle' must be [from, to] in degrees, to 1 to 360 above from");
    if (s->angle[1] - s->angle[0] >= 360)
        return 0; /* all the way round: the cylinder itself */
    PeelChart chart;
    PeelError why;
    s->arc_height = s->height;
    return take_chart(c, an, "shape.angle", s, peel_chart_arc(s->radius, s->height, s->angle[0], s->angle[1], &chart, &why),
                      &chart, &why);
}

/* shape = { type = "plane" | "cylinder" | "mesh" | "box" | "sphere"; ... },
 * each type with its own keys. */
int peel_scene_read_shape(PeelReader *c, const config_setting_t *g, const config_setting_t *defaults, PeelSurfaceDef *s)
{
    const config_setting_t *sh = config_setting_get_member(g, "shape");
    if (!sh && defaults)
        sh = config_setting_get_member(defaults, "shape");
    s->shape = PEEL_SHAPE_PLANE;
    if (!sh)
        return 0;
    static const char *shape_keys[] = {"type", "radius", "height", "file", "size", "latitude", "angle"};
    static const struct {
        const char *type, *keys, *says;
    } types[] = {
        {"plane", "", "a plane shape takes no other key (its size is width and height)"},
        {"cylinder", "radius height angle", "a cylinder takes 'radius', 'height' and 'angle'"},
        {"mesh", "file", "a mesh shape takes only 'file' (its size is its uvs')"},
        {"box", "size", "a box takes only 'size', [x, y, z]"},
        {"sphere", "radius latitude", "a sphere takes 'radius' and 'latitude'"},
    };
    if (!config_setting_is_group(sh))
        return peel_reader_fail(c, sh, "'shape' must be a group { type = \"cylinder\"; radius = ...; }");
    if (peel_setting_check_known(c, sh, shape_keys, 7, "a shape"))
        return -1;
    const config_setting_t *t = config_setting_get_member(sh, "type");
    const char *type = t ? config_setting_get_string(t) : NULL;
    if (!type)
        return peel_reader_fail(c, t ? t : sh, "a shape needs 'type', a string: \"plane\", \"cylinder\", \"mesh\", \"box\" or \"sphere\"");
    int k = 0;
    while (k < 5 && strcmp(type, types[k].type))
        k++;
    if (k == 5) {
        char shown[64];
        peel_printable(type, shown, sizeof shown);
        return peel_reader_fail(c, t, "shape type '%s' is not one peel makes: \"plane\", \"cylinder\", \"mesh\", \"box\" or \"sphere\"", shown);
    }
    /* each type's own keys */
    for (int i = 0; i < config_setting_length(sh); i++) {
        const config_setting_t *e = config_setting_get_elem(sh, (unsigned)i);
        const char *name = config_setting_name(e);
        const char *at = strstr(types[k].keys, name);
        size_t n = strlen(name);
        if (strcmp(name, "type") && !(at && (at == types[k].keys || at[-1] == ' ') && (at[n] == ' ' || !at[n])))
            return peel_reader_fail(c, e, "%s", types[k].says);
    }
    static const int shapes[] = {PEEL_SHAPE_PLANE, PEEL_SHAPE_CYLINDER, PEEL_SHAPE_MESH, PEEL_SHAPE_BOX, PEEL_SHAPE_SPHERE};
    s->shape = shapes[k];
    if (s->shape == PEEL_SHAPE_PLANE)
        return 0;
    return s->shape == PEEL_SHAPE_CYLINDER ? read_cylinder(c, sh, g, s) : read_chart(c, sh, g, s);
}
