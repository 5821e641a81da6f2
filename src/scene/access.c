/* The public face of a scene (peel.h): its options' defaults, freeing a
 * loaded scene, and what a program reads of a scene and of its surfaces'
 * definitions. Loading is run/load.c's: it takes the model's limits too. */
#include <stdlib.h>
#include <string.h>

#include "scene/scene.h"

PeelSceneOptions peel_scene_options_default(void)
{
    PeelSceneOptions o;
    memset(&o, 0, sizeof o);
    o.max_memory_mb = 8192;
    o.threads = 1;
    o.load_textures = 1;
    return o;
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
