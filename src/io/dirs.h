/* Making an output folder and its parents, and taking back what was made
 * when a run fails. */
#ifndef PEEL_DIRS_H
#define PEEL_DIRS_H

#include <stddef.h>

#include "core/base.h"

/* Creates the folder and its parents (mkdir -p). Returns 0, or -1 with a
 * message naming the folder. made (may be NULL) gets the shallowest folder
 * this call created ("" if none), for peel_remove_made_dirs. */
int peel_make_dirs(const char *path, char *made, size_t made_size, PeelError *err);
/* Removes path and its parents up to made (what peel_make_dirs made),
 * each only if it is empty. */
void peel_remove_made_dirs(const char *path, const char *made);

#endif
