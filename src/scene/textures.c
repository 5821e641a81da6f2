/* A scene's textures: each file loaded once and shared by every field that
 * names it, so that fifty surfaces on one texture hold its pixels once. */
#include <stdlib.h>
#include <string.h>

#include "scene/schema.h"
#include "core/alloc.h"

int peel_scene_load_textures(PeelScene *scene, double max_mb, double *bytes, PeelError *err)
{
    int n = scene->n_surfaces, n_owners = 0;
    PeelFieldDef **owners = malloc(sizeof *owners * (size_t)n * PEEL_MAX_FIELDS);
    if (!owners) {
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    int rc = 0;
    for (int i = 0; i < n && !rc; i++) {
        PeelSurfaceDef *s = &scene->surfaces[i];
        PeelFieldDef *fl[PEEL_MAX_FIELDS];
        int nfl = peel_surface_def_fields(s, fl);
        for (int k = 0; k < nfl && !rc; k++) {
            if (!fl[k]->texture.file)
                continue;
            int o = 0;
            while (o < n_owners && strcmp(owners[o]->texture.file, fl[k]->texture.file))
                o++;
            if (o < n_owners) {
                rc = peel_field_share(fl[k], owners[o], scene->dir, err);
            } else if (!(rc = peel_field_load(fl[k], scene->dir, max_mb - *bytes / (1024.0 * 1024.0), err))) {
                owners[n_owners++] = fl[k];
                *bytes += peel_field_texture_bytes(fl[k]);
            }
            if (rc) {
                /* FILE:LINE: 'paint.stress.texture.file' (surface 's'): what the loader said */
                PeelError why = *err;
                peel_error_set(err, fl[k]->texture.line_file ? fl[k]->texture.line_file : scene->path, fl[k]->texture.line, "'%s.texture.file' (surface '%s'): %s",
                               peel_schema_field_path(s, fl[k]), s->name, why.msg);
            }
        }
    }
    free(owners);
    return rc ? -1 : 0;
}
