/* A scene against what the grid will take: memory, sizes and strengths,
 * measured as the grid measures them (model/grid.h). */
#include "model/limits.h"

#include "model/grid.h"

/* A surface's state: the grid's own estimate, plus the mask's 16-bit
 * pixels. */
static double surface_bytes(const PeelSurfaceDef *s)
{
    return peel_grid_bytes(s) + (double)s->mask.width * s->mask.height * 2.0;
}

/* The file a message points into: the one the line is in, or the scene. */
static const char *in_file(const PeelScene *scene, const char *file) { return file ? file : scene->path; }

int peel_surface_check_limits(const PeelScene *scene, int i, const PeelSceneOptions *opt, PeelError *err)
{
    const PeelSurfaceDef *s = &scene->surfaces[i];
    /* rounded as the grid rounds (peel_grid_create) */
    double nx = ceil(s->width / s->cell_size - 1e-9), ny = ceil(s->height / s->cell_size - 1e-9);
    double mb = surface_bytes(s) / (1024.0 * 1024.0);
    if (mb > opt->max_memory_mb)
        return peel_scene_fail(err, in_file(scene, s->at_file.width), s->at.width,
                               "surface '%s' would need %.0f MB (grid %.0f x %.0f cells, mask %d x %d), above the limit of %.0f MB (--max-memory)",
                               s->name, mb, nx, ny, s->mask.width, s->mask.height, opt->max_memory_mb);
    /* compared so that a NaN fails (a size that does not fit a double) */
    if (!(nx * ny <= 4e9 && nx >= 2 && ny >= 2))
        return peel_scene_fail(err, in_file(scene, s->at_file.width), s->at.width,
                               "surface '%s': a grid of %.0f x %.0f cells cannot be simulated (at least 2 x 2, at most 4e9 cells)",
                               s->name, nx, ny);
    if (s->mask.height > 65536)
        return peel_scene_fail(err, in_file(scene, s->at_file.group), s->at.group, "surface '%s': mask of %d x %d pixels is too tall (at most 65536)",
                               s->name, s->mask.width, s->mask.height);
    /* a torus of square cells: whole numbers of them both ways */
    double fx = s->width / s->cell_size, fy = s->height / s->cell_size;
    if (s->tile && (fabs(fx - floor(fx + 0.5)) > 1e-6 * fx || fabs(fy - floor(fy + 0.5)) > 1e-6 * fy))
        return peel_scene_fail(err, in_file(scene, s->at_file.tile), s->at.tile,
                               "surface '%s': a tiled surface is a whole number of cells each way, but %g x %g "
                               "with cell_size %g is %.4g x %.4g cells (give cell_size a common divisor of width and height)",
                               s->name, peel_unit_from_metres(&s->unit, s->width), peel_unit_from_metres(&s->unit, s->height),
                               peel_unit_from_metres(&s->unit, s->cell_size), fx, fy);
    return 0;
}

int peel_scene_check_memory(const PeelScene *scene, double mesh_bytes, double texture_bytes,
                            const PeelSceneOptions *opt, PeelError *err)
{
    int n = scene->n_surfaces;
    double largest = 0;
    for (int i = 0; i < n; i++)
        largest = fmax(largest, surface_bytes(&scene->surfaces[i]));
    int threads = opt->threads > 1 ? (opt->threads < n ? opt->threads : n) : 1;
    double mb = (mesh_bytes + texture_bytes + threads * largest) / (1024.0 * 1024.0);
    char meshes[64] = "";
    if (mesh_bytes > 0)
        snprintf(meshes, sizeof meshes, ", meshes %.0f MB", mesh_bytes / (1024.0 * 1024.0));
    if (mb > opt->max_memory_mb)
        return peel_scene_fail(err, in_file(scene, scene->surfaces_file), scene->surfaces_at,
                               "the run would need %.0f MB (textures %.0f MB%s, %d surface(s) at a time of up to %.0f MB), above the limit of %.0f MB (--max-memory)",
                               mb, texture_bytes / (1024.0 * 1024.0), meshes, threads, largest / (1024.0 * 1024.0), opt->max_memory_mb);
    return 0;
}

/* Layer k's (0: the top) */
static int check_layer_strengths(const PeelScene *scene, const PeelSurfaceDef *top, int loaded, int layer,
                                 PeelError *err)
{
    PeelSurfaceDef one;
    const PeelSurfaceDef *s = top;
    if (layer > 0) {
        one = *top;
        one.paint = top->below[layer - 1];
        s = &one;
    }
    const PeelFieldDef *f[2] = {&s->paint.strength_crack, &s->paint.strength_break};
    for (int i = 0; i < 2 && !loaded; i++)
        if (f[i]->texture.file)
            return 0;
    double x, y, sc, sb;
    if (!peel_grid_strength_violation(s, &x, &y, &sc, &sb))
        return 0;
    peel_error_set(err, in_file(scene, s->paint.strength_crack_file), s->paint.strength_crack_line,
                   "surface '%s'%s: strength_crack (%g) is above strength_break (%g) at (%g, %g); cracks would never stop",
                   s->name, layer ? (layer == 1 ? ", layer 2" : (layer == 2 ? ", layer 3" : ", layer 4")) : "", sc, sb,
                   x, y);
    return -1;
}

int peel_scene_check_strengths(const PeelScene *scene, int loaded, PeelError *err)
{
    for (int i = 0; i < scene->n_surfaces; i++)
        for (int k = 0; k < scene->surfaces[i].layers; k++)
            if (check_layer_strengths(scene, &scene->surfaces[i], loaded, k, err))
                return -1;
    return 0;
}
