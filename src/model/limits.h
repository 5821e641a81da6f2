/* A scene read (scene/scene.h) against what the grid will take: the limits
 * that need the grid's knowledge, in the order peel_scene_read
 * (run/load.h) calls them. Each returns 0, or -1 with a message at the
 * place of the scene file the defs keep (PeelSurfaceDef.at). */
#ifndef PEEL_LIMITS_H
#define PEEL_LIMITS_H

#include "scene/scene.h"

/* Surface i, resolved, before any texture is loaded: its memory (the grid
 * and the mask) within opt->max_memory_mb, a grid of 2 x 2 to 4e9 cells,
 * a mask at most 65536 tall, and a tiled surface a whole number of cells
 * each way. */
int peel_surface_check_limits(const PeelScene *scene, int i, const PeelSceneOptions *opt, PeelError *err);
/* The whole run within opt->max_memory_mb: the meshes read (mesh_bytes),
 * the textures loaded (texture_bytes), and the largest surface once for
 * each thread that may simulate one at the same time. */
int peel_scene_check_memory(const PeelScene *scene, double mesh_bytes, double texture_bytes,
                            const PeelSceneOptions *opt, PeelError *err);
/* Crack strength below break strength (4.2) on every layer of every
 * surface, where the grid will hold them; a textured field only once its
 * texture is loaded (loaded: 1). */
int peel_scene_check_strengths(const PeelScene *scene, int loaded, PeelError *err);

#endif
