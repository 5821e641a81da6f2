/* The buffered writer: every text output goes through one, to a file
 * or, as a scratch writer, to a scratch store's text (scratch.h), which is
 * later copied into a file writer. Numbers have fixed formats, so the same
 * run gives the same bytes. */
#ifndef PEEL_WRITER_H
#define PEEL_WRITER_H

#include <stdio.h>

#include "core/base.h"
#include "io/scratch.h"

#define PEEL_WRITER_BUF ((size_t)1 << 16)

typedef struct PeelWriter {
    FILE *f;
    int failed;
    int err_no;          /* errno of the first failure, for the message */
    size_t n;
    char *buf;           /* PEEL_WRITER_BUF bytes (NULL once settled) */
    PeelScratchText text; /* a scratch writer's (text.store set), else empty */
} PeelWriter;

/* Fills a writer: returns 0, or -1 with err filled. */
typedef int (*PeelWriteFn)(PeelWriter *w, const void *ctx, PeelError *err);

/* Opens path as a new file (peel_open_new). Returns 0, or -1 with err
 * naming path. */
int peel_writer_open(PeelWriter *w, const char *path, PeelError *err);
/* The same, but a message names shown (the output a temporary name is
 * for) instead of path. */
int peel_writer_open_as(PeelWriter *w, const char *path, const char *shown, PeelError *err);
void peel_writer_puts(PeelWriter *w, const char *s);
/* s as a JSON string, quotes and escapes included. */
void peel_writer_json_string(PeelWriter *w, const char *s);
void peel_writer_printf(PeelWriter *w, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
/* A number in a fixed format (as "%.*f", rounded half away from zero,
 * never "-0"), so runs give the same bytes. At most 9 decimals. */
void peel_writer_num(PeelWriter *w, double v, int decimals);
/* A length given in metres, written in unit u: with `decimals` decimals of
 * a metre, so that in mm or cm the digits are the metres' ones with the
 * point moved (0.123456 m is 123.456 mm); in inches one decimal less. */
void peel_writer_len(PeelWriter *w, double metres, int decimals, const PeelUnit *u);
/* The same numbers in as few characters as read back to them (POV-Ray's
 * mesh2, whose parse reads every character: docs/performance.md): the
 * decimals' trailing zeros, a point with none left and the zero before
 * the point dropped (0.25000 is ".25", -0.50000 "-.5", 2.00000 "2",
 * 0.00000 "0"). Read back, a number is within half a unit of its last
 * decimal of v, as peel_writer_num's is. */
void peel_writer_short(PeelWriter *w, double v, int decimals);
void peel_writer_len_short(PeelWriter *w, double metres, int decimals, const PeelUnit *u);
void peel_writer_int(PeelWriter *w, long long v);
int peel_writer_close(PeelWriter *w, const char *path, PeelError *err);

/* A scratch writer: its text in the store (scratch.h). Filled like any
 * writer, settled when complete (peel_writer_settle), then copied into
 * another with peel_writer_append and closed with peel_writer_discard. */
int peel_writer_open_scratch(PeelWriter *w, PeelScratch *store, PeelError *err);
/* No more will be written: the buffer is freed and the memory held trimmed
 * to the text. */
void peel_writer_settle(PeelWriter *w);
/* Copies everything written to scratch so far onto the end of w (a file
 * writer). Returns 0, or -1 when reading or writing fails. */
int peel_writer_append(PeelWriter *w, PeelWriter *scratch, PeelError *err);
void peel_writer_discard(PeelWriter *w);

#endif
