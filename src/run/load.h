/* Loading a scene: the scene stage's reading, the model's limits and the
 * textures, in order (load.c). */
#ifndef PEEL_LOAD_H
#define PEEL_LOAD_H

#include "scene/scene.h"

/* peel_scene_load (peel.h) into caller storage: reads and validates the
 * scene (peel_scene_parse), checks each surface against the grid's limits
 * (a huge surface is refused before any texture loads), loads the textures
 * (opt->load_textures) and checks the run's memory, then the strengths.
 * Returns 0, or -1 with a message and nothing held; peel_scene_clear
 * frees what it holds. */
int peel_scene_read(const char *path, const PeelSceneOptions *opt, PeelScene *scene, PeelError *err);

#endif
