/* The output folder's lock (lock.h). */
#include "io/lock.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/file.h>
#include <unistd.h>

int peel_dir_lock(const char *dir, PeelError *err)
{
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        peel_error_set(err, dir, 0, "cannot open folder: %s", strerror(errno));
        return -1;
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
        int e = errno;
        close(fd);
        if (e == EWOULDBLOCK)
            peel_error_set(err, dir, 0, "another run is writing into this folder");
        else
            peel_error_set(err, dir, 0, "cannot lock folder: %s", strerror(e));
        return -1;
    }
    return fd;
}
