/* A surface's `shape` group, read into its def (shape.c). */
#ifndef PEEL_SCENE_SHAPE_H
#define PEEL_SCENE_SHAPE_H

#include "scene/setting.h"

/* The shape of surface group g (or of the defaults group): s->shape, its
 * sizes, and the chart of a shape laid out as one (owned by s, freed by
 * peel_scene_clear). Returns 0 or -1 with a message. */
int peel_scene_read_shape(PeelReader *c, const config_setting_t *g, const config_setting_t *defaults,
                          PeelSurfaceDef *s);

#endif
