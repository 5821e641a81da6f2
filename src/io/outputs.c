/* The all-or-nothing outputs of one run (outputs.h). */
#include "io/outputs.h"

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/alloc.h"
#include "io/image.h"

/* The temporary path for a final path: DIR/.tmp-PID-NAME (same folder, so
 * rename is atomic; same extension, so image writers pick the format). */
static void temp_path(const char *final_path, char *out, size_t size)
{
    const char *slash = strrchr(final_path, '/');
    if (slash)
        snprintf(out, size, "%.*s/.tmp-%ld-%s", (int)(slash - final_path), final_path,
                 (long)getpid(), slash + 1);
    else
        snprintf(out, size, ".tmp-%ld-%s", (long)getpid(), final_path);
}

void peel_outputs_sweep(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d))) {
        long pid;
        char rest;
        if (sscanf(e->d_name, ".tmp-%ld-%c", &pid, &rest) != 2 || pid <= 0)
            continue;
        /* none of this run exists yet: one with its PID is a dead run's */
        if (pid != (long)getpid() && (kill((pid_t)pid, 0) == 0 || errno != ESRCH))
            continue; /* still running (or not ours to ask) */
        char path[4608];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        unlink(path);
    }
    closedir(d);
}

void peel_outputs_init(PeelOutputs *o)
{
    memset(o, 0, sizeof *o);
    pthread_mutex_init(&o->lock, NULL);
}

void peel_outputs_destroy(PeelOutputs *o) { pthread_mutex_destroy(&o->lock); }

static int outputs_add(PeelOutputs *o, const char *final_path, char *tmp, size_t size)
{
    int ct = o->cap, cf = o->cap;
    if (peel_array_reserve(&o->tmp, &ct, o->n + 1, sizeof *o->tmp) ||
        peel_array_reserve(&o->final, &cf, o->n + 1, sizeof *o->final))
        return -1;
    o->cap = ct;
    char buf[4096];
    temp_path(final_path, buf, sizeof buf);
    o->tmp[o->n] = strdup(buf);
    o->final[o->n] = strdup(final_path);
    if (!o->tmp[o->n] || !o->final[o->n]) {
        free(o->tmp[o->n]);
        free(o->final[o->n]);
        return -1;
    }
    snprintf(tmp, size, "%s", buf);
    o->n++;
    return 0;
}

int peel_outputs_add(PeelOutputs *o, const char *final_path, char *tmp, size_t size)
{
    pthread_mutex_lock(&o->lock);
    int rc = outputs_add(o, final_path, tmp, size);
    pthread_mutex_unlock(&o->lock);
    return rc;
}

/* The size of a temporary just written, onto the outputs' bytes. */
static void count_bytes(PeelOutputs *o, const char *tmp)
{
    struct stat st;
    if (stat(tmp, &st) != 0)
        return;
    pthread_mutex_lock(&o->lock);
    o->bytes += (double)st.st_size;
    pthread_mutex_unlock(&o->lock);
}

double peel_outputs_bytes(PeelOutputs *o)
{
    pthread_mutex_lock(&o->lock);
    double b = o->bytes;
    pthread_mutex_unlock(&o->lock);
    return b;
}

/* path onto a list of strings. -1: no memory. */
static int list_add(PeelOutputs *o, char ***list, int *n, int *cap, const char *path)
{
    pthread_mutex_lock(&o->lock);
    int rc = -1;
    char *copy = strdup(path);
    if (copy && !peel_array_reserve(list, cap, *n + 1, sizeof **list)) {
        (*list)[(*n)++] = copy;
        copy = NULL;
        rc = 0;
    }
    free(copy);
    pthread_mutex_unlock(&o->lock);
    return rc;
}

int peel_outputs_remove(PeelOutputs *o, const char *path)
{
    return list_add(o, &o->gone, &o->n_gone, &o->cap_gone, path);
}

int peel_outputs_remove_dir(PeelOutputs *o, const char *path)
{
    return list_add(o, &o->dirs, &o->n_dirs, &o->cap_dirs, path);
}

int peel_outputs_picture(PeelOutputs *o, const char *final_path, int width, int height,
                         int channels, const void *px, PeelError *err)
{
    char tmp[4096], msg[512];
    if (peel_outputs_add(o, final_path, tmp, sizeof tmp)) {
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    int rc = channels == 1 ? peel_image_write_gray16(tmp, width, height, px, msg, sizeof msg)
                           : peel_image_write_rgb8(tmp, width, height, px, msg, sizeof msg);
    if (rc)
        peel_error_set(err, final_path, 0, "%s", msg); /* the output, not its temporary */
    else
        count_bytes(o, tmp);
    return rc;
}

int peel_outputs_write(PeelOutputs *o, const char *final_path, PeelWriteFn fn, const void *ctx,
                       PeelError *err)
{
    char tmp[4096];
    PeelWriter *w = NULL;
    if (peel_outputs_add(o, final_path, tmp, sizeof tmp) || !(w = malloc(sizeof *w))) {
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    int rc = peel_writer_open_as(w, tmp, final_path, err);
    if (!rc) {
        rc = fn(w, ctx, err);
        if (peel_writer_close(w, final_path, err))
            rc = -1;
        if (!rc)
            count_bytes(o, tmp);
    }
    free(w);
    return rc;
}

static void outputs_free(PeelOutputs *o)
{
    for (int i = 0; i < o->n; i++) {
        free(o->tmp[i]);
        free(o->final[i]);
    }
    free(o->tmp);
    free(o->final);
    o->tmp = o->final = NULL;
    o->n = o->cap = 0;
    for (int i = 0; i < o->n_gone; i++)
        free(o->gone[i]);
    for (int i = 0; i < o->n_dirs; i++)
        free(o->dirs[i]);
    free(o->gone);
    free(o->dirs);
    o->gone = o->dirs = NULL;
    o->n_gone = o->cap_gone = o->n_dirs = o->cap_dirs = 0;
}

/* The old output's hard link for the time of the commit (.tmp-PID-old-NAME,
 * so a killed commit's leftovers are swept like other temporaries). */
static void old_path(const char *final_path, char *out, size_t size)
{
    const char *slash = strrchr(final_path, '/');
    if (slash)
        snprintf(out, size, "%.*s/.tmp-%ld-old-%s", (int)(slash - final_path), final_path, (long)getpid(),
                 slash + 1);
    else
        snprintf(out, size, ".tmp-%ld-old-%s", (long)getpid(), final_path);
}

int peel_outputs_commit(PeelOutputs *o, PeelError *err)
{
    /* all the new outputs or all the old ones: nothing is renamed while an
     * output's place holds a folder; the old files are kept (hard links)
     * until every new one is in place, and put back if a rename fails */
    char old[4200];
    int rc = 0, done = 0, moved = 0;
    uint8_t *kept = calloc((size_t)(o->n > 0 ? o->n : 1), 1);
    if (!kept) {
        peel_error_set(err, NULL, 0, "out of memory");
        rc = -1;
    }
    for (int i = 0; i < o->n && !rc; i++) {
        struct stat st;
        if (lstat(o->final[i], &st) != 0)
            continue;
        if (S_ISDIR(st.st_mode)) {
            peel_error_set(err, o->final[i], 0, "cannot replace: a folder is in the way");
            rc = -1;
            break;
        }
        old_path(o->final[i], old, sizeof old);
        unlink(old);
        kept[i] = link(o->final[i], old) == 0;
    }
    /* the files removed go aside first (.tmp-PID-old-NAME beside each, as
     * the old outputs' links), to be put back if a rename fails */
    for (; moved < o->n_gone && !rc; moved++) {
        old_path(o->gone[moved], old, sizeof old);
        unlink(old);
        if (rename(o->gone[moved], old) != 0 && errno != ENOENT) {
            peel_error_set(err, o->gone[moved], 0, "cannot remove: %s", strerror(errno));
            rc = -1;
            break;
        }
    }
    for (; done < o->n && !rc; done++)
        if (rename(o->tmp[done], o->final[done]) != 0) {
            peel_error_set(err, o->final[done], 0, "cannot rename into place: %s", strerror(errno));
            rc = -1;
            break;
        }
    for (int i = 0; i < o->n && kept; i++) {
        old_path(o->final[i], old, sizeof old);
        if (rc && i < done) { /* put the old set back */
            if (kept[i])
                rename(old, o->final[i]);
            else
                unlink(o->final[i]);
        }
        if (kept[i])
            unlink(old);
        if (rc && i >= done)
            unlink(o->tmp[i]);
    }
    for (int i = 0; i < moved; i++) {
        old_path(o->gone[i], old, sizeof old);
        if (rc)
            rename(old, o->gone[i]);
        else
            unlink(old);
    }
    for (int i = 0; i < o->n_dirs && !rc; i++)
        rmdir(o->dirs[i]); /* where empty by now */
    if (!kept)
        for (int i = 0; i < o->n; i++)
            unlink(o->tmp[i]);
    free(kept);
    outputs_free(o);
    return rc;
}

void peel_outputs_abort(PeelOutputs *o)
{
    for (int i = 0; i < o->n; i++)
        unlink(o->tmp[i]);
    outputs_free(o);
}
