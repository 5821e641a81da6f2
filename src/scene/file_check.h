/* A scene file and its @includes checked before libconfig reads them
 * (file_check.c). Each returns 0 or -1 with a message. */
#ifndef PEEL_FILE_CHECK_H
#define PEEL_FILE_CHECK_H

#include <stdio.h>

#include "core/base.h"

/* The largest scene file (or included one, or scene on standard input). */
#define PEEL_SCENE_MAX_BYTES (64LL << 20)

/* f (path's text) has no NUL byte and no plain integer above 32 bits,
 * outside strings and comments; rewinds f. */
int peel_scene_check_integers(const char *path, FILE *f, PeelError *err);
/* Every @include of f (file's text, read from where it is; rewound after),
 * found in dir, passes the two checks above, and so do its own, at most 10
 * deep from depth. */
int peel_scene_check_includes(FILE *f, const char *file, const char *dir, int depth, PeelError *err);

#endif
