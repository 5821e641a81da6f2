/* One run at a time writes into an output folder. */
#ifndef PEEL_LOCK_H
#define PEEL_LOCK_H

#include "core/base.h"

/* Locks the output folder for this run (flock on the folder itself, so no
 * file is left): returns the descriptor to close at the end, or -1 with a
 * message when another run holds it. */
int peel_dir_lock(const char *dir, PeelError *err);

#endif
