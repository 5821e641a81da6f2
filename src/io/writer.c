#define _GNU_SOURCE /* copy_file_range */
#include "io/writer.h"

#include "io/image.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>
#include "core/alloc.h"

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

struct PeelScratch {
    pthread_mutex_t lock;
    const char *dir;
    int fd;             /* -1 until the first spill */
    long long size;
    size_t held;        /* bytes in the writers' memory */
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

/* An empty writer, with no file yet; a scratch one has its store. */
static void writer_init(PeelWriter *w, PeelScratch *store)
{
    memset(w, 0, sizeof *w);
    w->store = store;
    w->buf = malloc(PEEL_WRITER_BUF);
    if (!w->buf)
        w->failed = 1, w->err_no = ENOMEM;
}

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

/* Opens path; a message names shown (the output a temporary is for). */
static int writer_open(PeelWriter *w, const char *path, const char *shown, PeelError *err)
{
    writer_init(w, NULL);
    if (w->failed) {
        peel_error_set(err, shown, 0, "out of memory");
        return -1;
    }
    w->f = peel_open_new(path);
    if (!w->f) {
        peel_error_set(err, shown, 0, "cannot write: %s", strerror(errno));
        free(w->buf);
        w->buf = NULL;
        return -1;
    }
    return 0;
}

int peel_writer_open(PeelWriter *w, const char *path, PeelError *err)
{
    return writer_open(w, path, path, err);
}

static void fail(PeelWriter *w, int e)
{
    if (!w->failed)
        w->err_no = e ? e : EIO;
    w->failed = 1;
}

/* len bytes onto the end of the store's file, as one more extent. */
static int scratch_append(PeelWriter *w, const char *s, size_t len)
{
    long long off = scratch_reserve(w->store, len);
    if (off < 0)
        return -1;
    if (w->n_ext > 0 && w->ext[w->n_ext - 1].off + (long long)w->ext[w->n_ext - 1].len == off) {
        w->ext[w->n_ext - 1].len += len;
    } else {
        if (peel_array_reserve(&w->ext, &w->cap_ext, w->n_ext + 1, sizeof *w->ext))
            return errno = ENOMEM, -1;
        w->ext[w->n_ext++] = (PeelExtent){off, len};
    }
    for (size_t done = 0; done < len;) {
        ssize_t k = pwrite(w->store->fd, s + done, len - done, (off_t)(off + (long long)done));
        if (k <= 0)
            return -1;
        done += (size_t)k;
    }
    return 0;
}

/* A scratch writer's memory moves to the store's file. */
static int spill(PeelWriter *w)
{
    if (w->mem_len && scratch_append(w, w->mem, w->mem_len))
        return -1;
    scratch_give(w->store, w->mem_cap);
    free(w->mem);
    w->mem = NULL;
    w->mem_len = w->mem_cap = 0;
    return 0;
}

/* Bytes past the buffer: to the file, or to a scratch writer's memory or
 * store. */
static void raw_write(PeelWriter *w, const char *s, size_t len)
{
    if (w->failed || !len)
        return;
    if (w->store) {
        if (w->n_ext == 0 && w->mem_len + len <= PEEL_SCRATCH_MEMORY) {
            if (w->mem_len + len <= w->mem_cap) {
                memcpy(w->mem + w->mem_len, s, len);
                w->mem_len += len;
                return;
            }
            size_t cap = w->mem_cap ? w->mem_cap : 1 << 12;
            while (cap < w->mem_len + len)
                cap *= 2;
            if (scratch_take(w->store, cap - w->mem_cap)) {
                char *m = realloc(w->mem, cap);
                if (!m) {
                    scratch_give(w->store, cap - w->mem_cap);
                    fail(w, ENOMEM);
                    return;
                }
                w->mem = m;
                w->mem_cap = cap;
                memcpy(w->mem + w->mem_len, s, len);
                w->mem_len += len;
                return;
            }
        }
        /* past this writer's share or the store's budget: to the file */
        if ((w->mem && spill(w)) || scratch_append(w, s, len))
            fail(w, errno);
        return;
    }
    if (!w->f || fwrite(s, 1, len, w->f) != len)
        fail(w, errno);
}

static void flush(PeelWriter *w)
{
    raw_write(w, w->buf, w->n);
    w->n = 0;
}

void peel_writer_puts(PeelWriter *w, const char *s)
{
    size_t len = strlen(s);
    if (w->n + len > PEEL_WRITER_BUF)
        flush(w);
    if (len > PEEL_WRITER_BUF) {
        raw_write(w, s, len);
        return;
    }
    memcpy(w->buf + w->n, s, len);
    w->n += len;
}

void peel_writer_json_string(PeelWriter *w, const char *s)
{
    peel_writer_puts(w, "\"");
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '"' || *p == '\\')
            peel_writer_printf(w, "\\%c", *p);
        else if (*p < 0x20 || *p == 0x7f)
            peel_writer_printf(w, "\\u%04x", *p);
        else {
            char c[2] = {(char)*p, 0};
            peel_writer_puts(w, c);
        }
    }
    peel_writer_puts(w, "\"");
}

void peel_writer_printf(PeelWriter *w, const char *fmt, ...)
{
    if (PEEL_WRITER_BUF - w->n < 4096)
        flush(w);
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(w->buf + w->n, PEEL_WRITER_BUF - w->n, fmt, ap);
    va_end(ap);
    if (k < 0) {
        fail(w, EINVAL);
        return;
    }
    if ((size_t)k >= PEEL_WRITER_BUF - w->n) {
        /* too long for the buffer: format again into memory of its size */
        flush(w);
        char *long_text = malloc((size_t)k + 1);
        if (!long_text) {
            fail(w, ENOMEM);
            return;
        }
        va_start(ap, fmt);
        vsnprintf(long_text, (size_t)k + 1, fmt, ap);
        va_end(ap);
        raw_write(w, long_text, (size_t)k);
        free(long_text);
        return;
    }
    w->n += (size_t)k;
}

void peel_writer_int(PeelWriter *w, long long v)
{
    char buf[24];
    int n = 0;
    unsigned long long u = v < 0 ? 0ULL - (unsigned long long)v : (unsigned long long)v;
    do {
        buf[n++] = (char)('0' + u % 10);
        u /= 10;
    } while (u);
    if (v < 0)
        buf[n++] = '-';
    if (PEEL_WRITER_BUF - w->n < 32)
        flush(w);
    while (n)
        w->buf[w->n++] = buf[--n];
}

static const long long pow10[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000,
                                  100000000, 1000000000};

/* q / 10^decimals in fixed point */
static void fixed(PeelWriter *w, long long q, int decimals);

void peel_writer_num(PeelWriter *w, double v, int decimals)
{
    PEEL_ASSERT(peel_is_valid(v));
    PEEL_ASSERT(decimals >= 0 && decimals <= 9);
    double x = v * (double)pow10[decimals];
    if (fabs(x) > 9e15) { /* beyond exact integers: the slow, general way */
        peel_writer_printf(w, "%.*f", decimals, v);
        return;
    }
    /* fixed point by hand: printf's float formatting was most of the time
     * spent writing a mesh2 */
    fixed(w, llround(x), decimals);
}

void peel_writer_len(PeelWriter *w, double metres, int decimals, const PeelUnit *u)
{
    if (u->exp10 > 0) {
        peel_writer_num(w, metres / u->metres, decimals > 0 ? decimals - 1 : 0);
        return;
    }
    PEEL_ASSERT(peel_is_valid(metres));
    PEEL_ASSERT(decimals + u->exp10 >= 0 && decimals <= 9);
    double x = metres * (double)pow10[decimals];
    if (fabs(x) > 9e15) {
        peel_writer_printf(w, "%.*f", decimals + u->exp10, metres / u->metres);
        return;
    }
    fixed(w, llround(x), decimals + u->exp10);
}

static void fixed(PeelWriter *w, long long q, int decimals)
{
    if (PEEL_WRITER_BUF - w->n < 48)
        flush(w);
    if (q < 0) {
        w->buf[w->n++] = '-'; /* never "-0.000": q == 0 prints no sign */
        q = -q;
    }
    long long ip = q / pow10[decimals], fp = q % pow10[decimals];
    peel_writer_int(w, ip);
    if (decimals) {
        w->buf[w->n++] = '.';
        for (int d = decimals - 1; d >= 0; d--) {
            w->buf[w->n + (size_t)d] = (char)('0' + fp % 10);
            fp /= 10;
        }
        w->n += (size_t)decimals;
    }
}

int peel_writer_close(PeelWriter *w, const char *path, PeelError *err)
{
    flush(w);
    if (ferror(w->f))
        fail(w, errno);
    if (fclose(w->f) != 0)
        fail(w, errno);
    w->f = NULL;
    free(w->buf);
    w->buf = NULL;
    if (w->failed) {
        peel_error_set(err, path, 0, "write failed: %s", strerror(w->err_no));
        return -1;
    }
    return 0;
}

int peel_writer_open_scratch(PeelWriter *w, PeelScratch *store, PeelError *err)
{
    writer_init(w, store);
    if (w->failed) {
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    return 0;
}

void peel_writer_settle(PeelWriter *w)
{
    flush(w);
    free(w->buf);
    w->buf = NULL;
    if (w->mem && w->mem_len < w->mem_cap) {
        char *m = realloc(w->mem, w->mem_len ? w->mem_len : 1);
        if (m) {
            scratch_give(w->store, w->mem_cap - (w->mem_len ? w->mem_len : 1));
            w->mem = m;
            w->mem_cap = w->mem_len ? w->mem_len : 1;
        }
    }
}

int peel_writer_append(PeelWriter *w, PeelWriter *scratch, PeelError *err)
{
    flush(w);
    flush(scratch);
    if (scratch->failed) {
        peel_error_set(err, NULL, 0, "cannot write a scratch file in %s: %s", scratch->store->dir,
                       strerror(scratch->err_no));
        return -1;
    }
    if (scratch->mem_len)
        raw_write(w, scratch->mem, scratch->mem_len);
    int bad = scratch->n_ext > 0 && fflush(w->f) != 0;
    for (int e = 0; !bad && e < scratch->n_ext; e++) {
        /* in the kernel, without a pass through user memory; the rest
         * through w's own buffer */
        off_t off = (off_t)scratch->ext[e].off, end = off + (off_t)scratch->ext[e].len;
        int in = scratch->store->fd, out = fileno(w->f);
        ssize_t k;
        while (off < end && (k = copy_file_range(in, &off, out, NULL, (size_t)(end - off), 0)) > 0)
            ;
        while (!bad && off < end) {
            size_t want = (size_t)(end - off) < PEEL_WRITER_BUF ? (size_t)(end - off) : PEEL_WRITER_BUF;
            ssize_t got = pread(in, w->buf, want, off);
            if (got <= 0) {
                bad = 1;
                break;
            }
            off += got;
            w->n = (size_t)got;
            flush(w);
        }
        bad = bad || fseek(w->f, 0, SEEK_END) != 0;
    }
    if (bad) {
        peel_error_set(err, NULL, 0, "a scratch file could not be read back: %s", strerror(errno ? errno : EIO));
        return -1;
    }
    if (w->failed) {
        peel_error_set(err, NULL, 0, "write failed: %s", strerror(w->err_no));
        return -1;
    }
    return 0;
}

void peel_writer_discard(PeelWriter *w)
{
    if (w->f)
        fclose(w->f);
    w->f = NULL;
    if (w->store)
        scratch_give(w->store, w->mem_cap);
    free(w->mem);
    free(w->buf);
    free(w->ext);
    w->mem = w->buf = NULL;
    w->ext = NULL;
    w->mem_len = w->mem_cap = 0;
    w->n_ext = w->cap_ext = 0;
    w->n = 0;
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

void peel_outputs_abort(PeelOutputs *o)
{
    for (int i = 0; i < o->n; i++)
        unlink(o->tmp[i]);
    outputs_free(o);
}

void peel_output_path(char *buf, size_t n, const char *dir, const char *scene, const char *surface,
                      const char *kind)
{
    char name[512];
    if (surface)
        snprintf(name, sizeof name, "%s_%s_%s%s", scene, surface, kind, strchr(kind, '.') ? "" : ".png");
    else if (scene)
        snprintf(name, sizeof name, "%s%s%s", scene, kind[0] == '_' ? "" : ".", kind);
    else
        snprintf(name, sizeof name, "%s", kind);
    if (dir)
        snprintf(buf, n, "%s/%s", dir, name);
    else
        snprintf(buf, n, "%s", name);
}

void peel_mask_kind(char *buf, size_t n, int layer)
{
    if (layer > 1)
        snprintf(buf, n, "mask_%d", layer);
    else
        snprintf(buf, n, "mask");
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
    int rc = writer_open(w, tmp, final_path, err);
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
