/* Opening an output file as a new file (newfile.h). */
#include "io/newfile.h"

#include <errno.h>
#include <fcntl.h>
#include <unistd.h>

FILE *peel_open_new(const char *path)
{
    int fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0 && errno == EEXIST && unlink(path) == 0)
        /* an old file, or a link, of that name: the name is taken away,
         * not written through (a link planted again meanwhile fails) */
        fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0)
        return NULL;
    FILE *f = fdopen(fd, "wb");
    if (!f) {
        int e = errno;
        close(fd);
        unlink(path);
        errno = e;
    }
    return f;
}
