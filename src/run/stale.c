/* Stale frames: what an earlier run left in DIR/frames that this run's
 * commit removes with its outputs (run/stale.h). */
#include "run/stale.h"

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/alloc.h"

/* Whether a regular file begins as every .inc peel writes does. */
static int written_by_peel(const char *path)
{
    static const char mark[] = "// Written by peel ";
    char head[sizeof mark - 1];
    struct stat st;
    if (lstat(path, &st) != 0 || !S_ISREG(st.st_mode))
        return 0;
    int fd = open(path, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return 0;
    ssize_t got = read(fd, head, sizeof head);
    close(fd);
    return got == (ssize_t)sizeof head && !memcmp(head, mark, sizeof head);
}

/* Whether file `name` in a frame folder is of peel's naming: a frame's
 * reports, a mask (PREFIX_SURFACE_mask.png, PREFIX_SURFACE_mask_K.png) or
 * an .inc that says peel wrote it. */
static int frame_file(const char *path, const char *name)
{
    if (!strcmp(name, "cracks.json") || !strcmp(name, "cracks.svg") || !strcmp(name, "stats.json"))
        return 1;
    size_t n = strlen(name);
    if (n > 4 && !strcmp(name + n - 4, ".inc"))
        return written_by_peel(path);
    if (n > 9 && !strcmp(name + n - 9, "_mask.png"))
        return 1;
    const char *m = strstr(name, "_mask_");
    for (const char *next; m && (next = strstr(m + 1, "_mask_"));)
        m = next;
    if (!m || m == name)
        return 0;
    const char *p = m + 6;
    if (*p < '1' || *p > '9')
        return 0;
    while (*p >= '0' && *p <= '9')
        p++;
    return !strcmp(p, ".png");
}

/* A frame folder's number: NNNN of 0001 ... 9999 (peel's naming), or 0. */
static int frame_number(const char *name)
{
    for (int k = 0; k < 4; k++)
        if (name[k] < '0' || name[k] > '9')
            return 0;
    return name[4] ? 0 : atoi(name);
}

static int compare_paths(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

int peel_stale_frames_remove(PeelOutputs *outs, const char *dir, int frames, PeelError *err)
{
    char path[4096], file[4608];
    int rc = 0;
    snprintf(path, sizeof path, "%s/frames.inc", dir);
    if (frames == 0 && written_by_peel(path) && peel_outputs_remove(outs, path))
        goto oom;
    snprintf(path, sizeof path, "%s/frames", dir);
    DIR *d = opendir(path);
    if (!d)
        return 0;
    /* the outputs, sorted, to tell the run's own files */
    char **own = malloc(sizeof *own * (size_t)(outs->n > 0 ? outs->n : 1));
    if (!own) {
        closedir(d);
        goto oom;
    }
    memcpy(own, outs->final, sizeof *own * (size_t)outs->n);
    qsort(own, (size_t)outs->n, sizeof *own, compare_paths);
    struct dirent *e;
    while (!rc && (e = readdir(d))) {
        int f = frame_number(e->d_name);
        struct stat st;
        snprintf(path, sizeof path, "%s/frames/%s", dir, e->d_name);
        if (!f || lstat(path, &st) != 0 || !S_ISDIR(st.st_mode))
            continue;
        int stale = f > frames;
        if (stale)
            peel_outputs_sweep(path); /* what killed runs left there */
        DIR *fd = opendir(path);
        struct dirent *g;
        while (fd && !rc && (g = readdir(fd))) {
            snprintf(file, sizeof file, "%s/%s", path, g->d_name);
            const char *key = file;
            if (g->d_name[0] == '.' || lstat(file, &st) != 0 || !S_ISREG(st.st_mode) || !frame_file(file, g->d_name) ||
                (!stale && bsearch(&key, own, (size_t)outs->n, sizeof *own, compare_paths)))
                continue;
            rc = peel_outputs_remove(outs, file);
        }
        if (fd)
            closedir(fd);
        if (!rc && stale)
            rc = peel_outputs_remove_dir(outs, path);
    }
    closedir(d);
    free(own);
    snprintf(path, sizeof path, "%s/frames", dir);
    if (!rc && frames == 0)
        rc = peel_outputs_remove_dir(outs, path);
    if (!rc)
        return 0;
oom:
    peel_error_set(err, NULL, 0, "out of memory");
    return -1;
}
