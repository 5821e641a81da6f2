/* The names of a run's outputs. */
#ifndef PEEL_OUTPUT_PATH_H
#define PEEL_OUTPUT_PATH_H

#include <stddef.h>

/* The one place output names are made: in dir (NULL: the bare name), a
 * surface's file SCENE_SURFACE_KIND (surface given: a picture, KIND "mask",
 * gets .png; KIND "curls.obj" keeps its own), a file of the scene
 * SCENE.KIND (scene given: KIND "inc"; KIND "_curls.inc", one that starts
 * with _, follows the name: SCENE_curls.inc), or the run's file KIND
 * ("stats.json"). */
void peel_output_path(char *buf, size_t n, const char *dir, const char *scene, const char *surface,
                      const char *kind);
/* The KIND of paint layer `layer`'s mask (1 the top): "mask", "mask_2", ... */
void peel_mask_kind(char *buf, size_t n, int layer);

#endif
