/* The buffered writer (writer.h). */
#include "io/writer.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/newfile.h"
#include "core/alloc.h"

/* An empty writer, with no file yet; a scratch one has its store. */
static void writer_init(PeelWriter *w, PeelScratch *store)
{
    memset(w, 0, sizeof *w);
    w->text.store = store;
    w->buf = malloc(PEEL_WRITER_BUF);
    if (!w->buf)
        w->failed = 1, w->err_no = ENOMEM;
}

int peel_writer_open_as(PeelWriter *w, const char *path, const char *shown, PeelError *err)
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
    return peel_writer_open_as(w, path, path, err);
}

static void fail(PeelWriter *w, int e)
{
    if (!w->failed)
        w->err_no = e ? e : EIO;
    w->failed = 1;
}

/* Bytes past the buffer: to the file, or to a scratch writer's text. */
static void raw_write(PeelWriter *w, const char *s, size_t len)
{
    if (w->failed || !len)
        return;
    if (w->text.store) {
        if (peel_scratch_text_add(&w->text, s, len))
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

/* q / 10^decimals in fixed point; short: as few characters as read back
 * the same number (peel_writer_short) */
static void fixed(PeelWriter *w, long long q, int decimals, int short_form);

static void number(PeelWriter *w, double v, int decimals, int short_form)
{
    PEEL_ASSERT(peel_is_valid(v));
    PEEL_ASSERT(decimals >= 0 && decimals <= 9);
    double x = v * (double)pow10[decimals];
    if (fabs(x) > 9e15) { /* beyond exact integers: the slow, general way */
        peel_writer_printf(w, short_form ? "%.*g" : "%.*f", short_form ? 17 : decimals, v);
        return;
    }
    /* fixed point by hand: much faster than printf's float formatting, on
     * which a mesh2's numbers would spend most of their time
     * (docs/performance.md) */
    fixed(w, llround(x), decimals, short_form);
}

static void length(PeelWriter *w, double metres, int decimals, const PeelUnit *u, int short_form)
{
    if (u->exp10 > 0) {
        number(w, metres / u->metres, decimals > 0 ? decimals - 1 : 0, short_form);
        return;
    }
    PEEL_ASSERT(peel_is_valid(metres));
    PEEL_ASSERT(decimals + u->exp10 >= 0 && decimals <= 9);
    double x = metres * (double)pow10[decimals];
    if (fabs(x) > 9e15) {
        peel_writer_printf(w, short_form ? "%.*g" : "%.*f", short_form ? 17 : decimals + u->exp10,
                           metres / u->metres);
        return;
    }
    fixed(w, llround(x), decimals + u->exp10, short_form);
}

void peel_writer_num(PeelWriter *w, double v, int decimals)
{
    number(w, v, decimals, 0);
}

void peel_writer_len(PeelWriter *w, double metres, int decimals, const PeelUnit *u)
{
    length(w, metres, decimals, u, 0);
}

void peel_writer_short(PeelWriter *w, double v, int decimals)
{
    number(w, v, decimals, 1);
}

void peel_writer_len_short(PeelWriter *w, double metres, int decimals, const PeelUnit *u)
{
    length(w, metres, decimals, u, 1);
}

static void fixed(PeelWriter *w, long long q, int decimals, int short_form)
{
    if (PEEL_WRITER_BUF - w->n < 48)
        flush(w);
    if (q < 0) {
        w->buf[w->n++] = '-'; /* never "-0.000": q == 0 prints no sign */
        q = -q;
    }
    long long ip = q / pow10[decimals], fp = q % pow10[decimals];
    if (short_form) {
        /* the decimals' trailing zeros, the point with none left and the
         * zero before it left out: ".5", "-.25", "3", "0" */
        while (decimals && fp % 10 == 0)
            fp /= 10, decimals--;
        if (ip || !decimals)
            peel_writer_int(w, ip);
    } else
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
    peel_scratch_text_trim(&w->text);
}

int peel_writer_append(PeelWriter *w, PeelWriter *scratch, PeelError *err)
{
    flush(w);
    flush(scratch);
    const PeelScratchText *t = &scratch->text;
    if (scratch->failed) {
        peel_error_set(err, NULL, 0, "cannot write a scratch file in %s: %s", peel_scratch_dir(t->store),
                       strerror(scratch->err_no));
        return -1;
    }
    if (t->mem_len)
        raw_write(w, t->mem, t->mem_len);
    int bad = t->n_ext > 0 && fflush(w->f) != 0;
    for (int e = 0; !bad && e < t->n_ext; e++) {
        /* in the kernel, without a pass through user memory; the rest
         * through w's own buffer */
        long long off = t->ext[e].off, end = off + (long long)t->ext[e].len;
        peel_scratch_copy(t->store, &off, end, fileno(w->f));
        while (!bad && off < end) {
            size_t want = (size_t)(end - off) < PEEL_WRITER_BUF ? (size_t)(end - off) : PEEL_WRITER_BUF;
            long got = peel_scratch_read(t->store, w->buf, want, off);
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
    peel_scratch_text_free(&w->text);
    free(w->buf);
    w->buf = NULL;
    w->n = 0;
}
