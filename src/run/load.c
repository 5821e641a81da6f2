/* A scene loaded: the scene stage reads what it can alone, the model
 * stage checks what needs the grid's knowledge, in the order that refuses
 * a scene before its textures load when it can. */
#include "run/load.h"

#include <stdlib.h>

#include "model/limits.h"
#include "core/alloc.h"

int peel_scene_read(const char *path, const PeelSceneOptions *opt, PeelScene *scene, PeelError *err)
{
    if (peel_scene_parse(path, opt, scene, err))
        return -1;
    int rc = 0;
    for (int i = 0; i < scene->n_surfaces && !rc; i++)
        rc = peel_surface_check_limits(scene, i, opt, err);
    /* the meshes held, then each texture within what they leave */
    double meshes = peel_scene_chart_bytes(scene), held = meshes;
    if (!rc && opt->load_textures)
        rc = peel_scene_load_textures(scene, opt->max_memory_mb, &held, err) ||
             peel_scene_check_memory(scene, meshes, held - meshes, opt, err);
    if (!rc)
        rc = peel_scene_check_strengths(scene, opt->load_textures, err);
    if (rc)
        peel_scene_clear(scene);
    return rc ? -1 : 0;
}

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
