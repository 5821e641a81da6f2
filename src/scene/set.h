/* --set [SURFACE:]KEY=VALUE on the parsed scene (set.c). */
#ifndef PEEL_SCENE_SET_H
#define PEEL_SCENE_SET_H

#include "scene/setting.h"

/* Applies one --set argument to every surface group of cfg (or the one
 * named SURFACE:), making the groups of KEY's path. Returns 0 or -1 with a
 * message naming the argument. */
int peel_scene_apply_set(PeelReader *c, config_t *cfg, const char *arg);

#endif
