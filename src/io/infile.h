/* Every file peel reads (a scene, an @include, a mesh's OBJ, a texture,
 * the OpenImageIO plugin) goes through this one check first: a regular
 * file, of sane size. A FIFO (or a link to one) would block the reader
 * for ever, a device such as /dev/zero would be read until memory runs
 * out, a folder cannot be read as text. */
#ifndef PEEL_INFILE_H
#define PEEL_INFILE_H

#include <stddef.h>
#include <stdio.h>

/* Opens path for reading (binary; text reads the same on POSIX) when it
 * is a regular file of at most max_bytes (0: any size): opened without
 * blocking and checked on the descriptor itself, so a FIFO named in its
 * place cannot hang it. what names the kind of file in the message ("a
 * scene file", "a mesh", "an image"). NULL with the reason (no path) in
 * why, and errno: the failed call's, or 0 when the file was refused. */
FILE *peel_infile_open(const char *path, const char *what, long long max_bytes, char *why, size_t n);
/* The same check by name only, for a file another library opens (the
 * plugin, dlopen's; an image OpenImageIO reads): 0, or -1 with why and errno as
 * above. */
int peel_infile_check(const char *path, const char *what, long long max_bytes, char *why, size_t n);

#endif
