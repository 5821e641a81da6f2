/* A scene file and its @includes checked before libconfig reads them
 * (file_check.c). Each returns 0 or -1 with a message. */
#ifndef PEEL_FILE_CHECK_H
#define PEEL_FILE_CHECK_H

#include <stdio.h>

#include "core/base.h"

/* path is a regular file of at most 64 MB; from and line name the
 * @include that names it (from NULL: the scene itself). */
int peel_scene_check_file(const char *path, const char *from, int line, PeelError *err);
/* f (path's text) has no NUL byte and no plain integer above 32 bits,
 * outside strings and comments; rewinds f. */
int peel_scene_check_integers(const char *path, FILE *f, PeelError *err);
/* Every @include of file, found in dir, passes the two checks above, and
 * so do its own, at most 10 deep from depth. */
int peel_scene_check_includes(const char *file, const char *dir, int depth, PeelError *err);

#endif
