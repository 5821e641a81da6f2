/* Opening an output file as a new file: never written through an existing
 * file or a link of its name. */
#ifndef PEEL_NEWFILE_H
#define PEEL_NEWFILE_H

#include <stdio.h>

/* Opens a file for writing as a new file (O_CREAT | O_EXCL | O_NOFOLLOW):
 * an existing file or symbolic link of that name is removed first, never
 * written through, so a link planted at a temporary name cannot redirect
 * the output. NULL with errno set. */
FILE *peel_open_new(const char *path);

#endif
