/* The names of a run's outputs (output_path.h). */
#include "io/output_path.h"

#include <stdio.h>
#include <string.h>

void peel_output_path(char *buf, size_t n, const char *dir, const char *scene, const char *surface,
                      const char *kind)
{
    char name[512];
    if (surface)
        snprintf(name, sizeof name, "%s_%s_%s%s", scene, surface, kind, strchr(kind, '.') ? "" : ".png");
    else if (scene)
        snprintf(name, sizeof name, "%s%s%s", scene, kind[0] == '_' ? "" : ".", kind);
    else
        snprintf(name, sizeof name, "%s", kind);
    if (dir)
        snprintf(buf, n, "%s/%s", dir, name);
    else
        snprintf(buf, n, "%s", name);
}

void peel_mask_kind(char *buf, size_t n, int layer)
{
    if (layer > 1)
        snprintf(buf, n, "mask_%d", layer);
    else
        snprintf(buf, n, "mask");
}
