/* The one check of every file peel reads (infile.h). */
#include "io/infile.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The reason st is not a readable file of at most max_bytes, or NULL. */
static const char *refused(const struct stat *st, const char *what, long long max_bytes, char *why, size_t n)
{
    if (S_ISDIR(st->st_mode))
        snprintf(why, n, "is a folder, not %s", what);
    else if (!S_ISREG(st->st_mode))
        snprintf(why, n, "not a regular file (a FIFO, a device or a socket): %s is read from a regular file", what);
    else if (max_bytes > 0 && (long long)st->st_size > max_bytes)
        snprintf(why, n, "larger than %lld MB: not %s", max_bytes >> 20, what);
    else
        return NULL;
    return why;
}

int peel_infile_check(const char *path, const char *what, long long max_bytes, char *why, size_t n)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        snprintf(why, n, "%s", strerror(errno));
        return -1;
    }
    if (!refused(&st, what, max_bytes, why, n))
        return 0;
    errno = 0;
    return -1;
}

FILE *peel_infile_open(const char *path, const char *what, long long max_bytes, char *why, size_t n)
{
    /* O_NONBLOCK: opening a FIFO with no writer returns at once */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        snprintf(why, n, "%s", strerror(errno));
        return NULL;
    }
    struct stat st;
    if (fstat(fd, &st) != 0) {
        snprintf(why, n, "%s", strerror(errno));
        close(fd);
        return NULL;
    }
    if (refused(&st, what, max_bytes, why, n)) {
        close(fd);
        errno = 0;
        return NULL;
    }
    int flags = fcntl(fd, F_GETFL);
    if (flags < 0 || fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) < 0) {
        snprintf(why, n, "%s", strerror(errno));
        close(fd);
        return NULL;
    }
    FILE *f = fdopen(fd, "rb");
    if (!f) {
        snprintf(why, n, "%s", strerror(errno));
        close(fd);
    }
    return f;
}
