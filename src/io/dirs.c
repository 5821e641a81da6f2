/* Making output folders (dirs.h). */
#include "io/dirs.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int peel_make_dirs(const char *path, char *made, size_t made_size, PeelError *err)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", path);
    if (made && made_size)
        made[0] = 0;
    for (char *p = buf + 1;; p++) {
        if (*p == '/' || *p == 0) {
            char c = *p;
            *p = 0;
            if (mkdir(buf, 0777) == 0) {
                if (made && !made[0])
                    snprintf(made, made_size, "%s", buf);
            } else if (errno != EEXIST) {
                peel_error_set(err, buf, 0, "cannot create folder: %s", strerror(errno));
                if (made && made[0])
                    peel_remove_made_dirs(buf, made);
                return -1;
            }
            *p = c;
            if (!c)
                break;
        }
    }
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
        peel_error_set(err, path, 0, "not a folder");
        return -1;
    }
    return 0;
}

void peel_remove_made_dirs(const char *path, const char *made)
{
    if (!made || !made[0])
        return;
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", path);
    size_t stop = strlen(made);
    while (strlen(buf) >= stop) {
        if (rmdir(buf) != 0 && errno != ENOENT)
            return; /* not empty, or not ours to remove */
        char *slash = strrchr(buf, '/');
        if (!slash || strlen(buf) == stop)
            return;
        *slash = 0;
    }
}
