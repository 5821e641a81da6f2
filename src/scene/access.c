/* The public face of a scene (peel.h): loading onto the heap, and what a
 * program reads of a scene and of its surfaces' definitions. */
#include <stdlib.h>

#include "scene/scene.h"
#include "core/alloc.h"

int peel_scene_load(const char *path, const PeelSceneOptions *opt, PeelScene **out, PeelError *err)
{
    *out = NULL;
    PeelScene *scene = calloc(1, sizeof *scene);
    if (!scene) {
        peel_error_set(err, path, 0, "out of memory");
        return -1;
    }
    if (peel_scene_read(path, opt, scene, err)) {
        free(scene);
        return -1;
    }
    *out = scene;
    return 0;
}

void peel_scene_destroy(PeelScene *scene)
{
    if (!scene)
        return;
    peel_scene_clear(scene);
    free(scene);
}

const char *peel_scene_name(const PeelScene *scene) { return scene->name; }
int peel_scene_surfaces(const PeelScene *scene) { return scene->n_surfaces; }
const PeelSurfaceDef *peel_scene_surface(const PeelScene *scene, int i)
{
    return i >= 0 && i < scene->n_surfaces ? &scene->surfaces[i] : NULL;
}
int peel_scene_warnings(const PeelScene *scene) { return scene->n_warnings; }
const char *peel_scene_warning(const PeelScene *scene, int i)
{
    return i >= 0 && i < scene->n_warnings ? scene->warnings[i] : NULL;
}

const char *peel_surface_def_name(const PeelSurfaceDef *def) { return def->name; }
const PeelCurlDef *peel_surface_def_curl(const PeelSurfaceDef *def) { return &def->curl; }
const PeelMaskDef *peel_surface_def_mask(const PeelSurfaceDef *def) { return &def->mask; }
void peel_surface_def_mask_size(const PeelSurfaceDef *def, int *w, int *h)
{
    *w = def->mask.width;
    *h = def->mask.height;
}
