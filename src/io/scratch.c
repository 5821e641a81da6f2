#define _GNU_SOURCE /* copy_file_range */
/* The scratch store and the texts in it (scratch.h). */
#include "io/scratch.h"

#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/base.h"
#include "core/alloc.h"

struct PeelScratch {
    pthread_mutex_t lock;
    const char *dir;
    int fd;             /* -1 until the first spill */
    long long size;
    size_t held;        /* bytes in the texts' memory */
};

PeelScratch *peel_scratch_create(const char *dir)
{
    PeelScratch *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    pthread_mutex_init(&s->lock, NULL);
    s->dir = dir && dir[0] ? dir : ".";
    s->fd = -1;
    return s;
}

void peel_scratch_destroy(PeelScratch *s)
{
    if (!s)
        return;
    if (s->fd >= 0)
        close(s->fd);
    pthread_mutex_destroy(&s->lock);
    free(s);
}

size_t peel_scratch_held(const PeelScratch *s)
{
    PeelScratch *m = (PeelScratch *)s;
    pthread_mutex_lock(&m->lock);
    size_t h = s->held;
    pthread_mutex_unlock(&m->lock);
    return h;
}

double peel_scratch_bytes(const PeelScratch *s)
{
    PeelScratch *m = (PeelScratch *)s;
    pthread_mutex_lock(&m->lock);
    double b = (double)s->size + (double)s->held;
    pthread_mutex_unlock(&m->lock);
    return b;
}

const char *peel_scratch_dir(const PeelScratch *s) { return s->dir; }

/* Takes len more bytes of the budget; 0 when they do not fit. */
static int scratch_take(PeelScratch *s, size_t len)
{
    pthread_mutex_lock(&s->lock);
    int ok = s->held + len <= PEEL_SCRATCH_BUDGET;
    if (ok)
        s->held += len;
    pthread_mutex_unlock(&s->lock);
    return ok;
}

static void scratch_give(PeelScratch *s, size_t len)
{
    pthread_mutex_lock(&s->lock);
    s->held -= len < s->held ? len : s->held;
    pthread_mutex_unlock(&s->lock);
}

/* Room for len bytes at the end of the store's file (made on first use):
 * the offset, or -1 with errno. */
static long long scratch_reserve(PeelScratch *s, size_t len)
{
    pthread_mutex_lock(&s->lock);
    long long off = -1;
    if (s->fd < 0) {
        char path[4200];
        snprintf(path, sizeof path, "%s/.tmp-%ld-scratch-XXXXXX", s->dir, (long)getpid());
        s->fd = mkstemp(path);
        if (s->fd >= 0)
            unlink(path);
    }
    if (s->fd >= 0) {
        off = s->size;
        s->size += (long long)len;
    }
    pthread_mutex_unlock(&s->lock);
    return off;
}

/* len bytes onto the end of the store's file, as one more extent. */
static int extent_append(PeelScratchText *t, const char *s, size_t len)
{
    long long off = scratch_reserve(t->store, len);
    if (off < 0)
        return -1;
    if (t->n_ext > 0 && t->ext[t->n_ext - 1].off + (long long)t->ext[t->n_ext - 1].len == off) {
        t->ext[t->n_ext - 1].len += len;
    } else {
        if (peel_array_reserve(&t->ext, &t->cap_ext, t->n_ext + 1, sizeof *t->ext))
            return errno = ENOMEM, -1;
        t->ext[t->n_ext++] = (PeelExtent){off, len};
    }
    for (size_t done = 0; done < len;) {
        ssize_t k = pwrite(t->store->fd, s + done, len - done, (off_t)(off + (long long)done));
        if (k <= 0)
            return -1;
        done += (size_t)k;
    }
    return 0;
}

/* The text's memory moves to the store's file. */
static int spill(PeelScratchText *t)
{
    if (t->mem_len && extent_append(t, t->mem, t->mem_len))
        return -1;
    scratch_give(t->store, t->mem_cap);
    free(t->mem);
    t->mem = NULL;
    t->mem_len = t->mem_cap = 0;
    return 0;
}

int peel_scratch_text_add(PeelScratchText *t, const char *s, size_t len)
{
    if (t->n_ext == 0 && t->mem_len + len <= PEEL_SCRATCH_MEMORY) {
        if (t->mem_len + len <= t->mem_cap) {
            memcpy(t->mem + t->mem_len, s, len);
            t->mem_len += len;
            return 0;
        }
        size_t cap = t->mem_cap ? t->mem_cap : 1 << 12;
        while (cap < t->mem_len + len)
            cap *= 2;
        if (scratch_take(t->store, cap - t->mem_cap)) {
            char *m = realloc(t->mem, cap);
            if (!m) {
                scratch_give(t->store, cap - t->mem_cap);
                return errno = ENOMEM, -1;
            }
            t->mem = m;
            t->mem_cap = cap;
            memcpy(t->mem + t->mem_len, s, len);
            t->mem_len += len;
            return 0;
        }
    }
    /* past this text's share or the store's budget: to the file */
    if ((t->mem && spill(t)) || extent_append(t, s, len))
        return -1;
    return 0;
}

void peel_scratch_text_trim(PeelScratchText *t)
{
    if (t->mem && t->mem_len < t->mem_cap) {
        char *m = realloc(t->mem, t->mem_len ? t->mem_len : 1);
        if (m) {
            scratch_give(t->store, t->mem_cap - (t->mem_len ? t->mem_len : 1));
            t->mem = m;
            t->mem_cap = t->mem_len ? t->mem_len : 1;
        }
    }
}

void peel_scratch_text_free(PeelScratchText *t)
{
    if (t->store)
        scratch_give(t->store, t->mem_cap);
    free(t->mem);
    free(t->ext);
    t->mem = NULL;
    t->ext = NULL;
    t->mem_len = t->mem_cap = 0;
    t->n_ext = t->cap_ext = 0;
}

void peel_scratch_copy(const PeelScratch *s, long long *off, long long end, int out)
{
    off_t at = (off_t)*off;
    ssize_t k;
    while (at < (off_t)end && (k = copy_file_range(s->fd, &at, out, NULL, (size_t)((off_t)end - at), 0)) > 0)
        ;
    *off = (long long)at;
}

long peel_scratch_read(const PeelScratch *s, void *buf, size_t len, long long off)
{
    return (long)pread(s->fd, buf, len, (off_t)off);
}
