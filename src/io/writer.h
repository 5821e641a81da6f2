/* Buffered output to a temporary name, renamed into place only when every
 * output of a run is complete (nothing half-written is ever left). */
#ifndef PEEL_WRITER_H
#define PEEL_WRITER_H

#include <pthread.h>
#include <stdio.h>

#include "core/base.h"

/* A run's one scratch file, shared by all its scratch writers (made in
 * the output folder on the first spill and unlinked at once, so it is gone
 * however the run ends), and the memory budget they share. Thread-safe. */
typedef struct PeelScratch PeelScratch;

typedef struct PeelExtent {
    long long off;
    size_t len;
} PeelExtent;

#define PEEL_WRITER_BUF ((size_t)1 << 16)

typedef struct PeelWriter {
    FILE *f;
    int failed;
    int err_no;          /* errno of the first failure, for the message */
    size_t n;
    char *buf;           /* PEEL_WRITER_BUF bytes (NULL once settled) */
    /* a scratch writer (store set) keeps its text in memory up to
     * PEEL_SCRATCH_MEMORY, while its store's budget allows, and then
     * appends it to the store's file as extents */
    PeelScratch *store;
    char *mem;
    size_t mem_len, mem_cap;
    PeelExtent *ext;
    int n_ext, cap_ext;
} PeelWriter;

/* Bytes a scratch writer holds in memory before it spills to the store's
 * file, and bytes all the writers of a store hold at most: a scene of many
 * small surfaces keeps them in memory up to that, and one file beyond. */
#define PEEL_SCRATCH_MEMORY ((size_t)1 << 20)
#define PEEL_SCRATCH_BUDGET ((size_t)64 << 20)

/* A store whose file (if one is needed) goes into dir, which must outlive
 * it. NULL: no memory. */
PeelScratch *peel_scratch_create(const char *dir);
void peel_scratch_destroy(PeelScratch *s);
/* Bytes its writers hold in memory now. */
size_t peel_scratch_held(const PeelScratch *s);
/* Bytes written to it so far: in memory and in its file. */
double peel_scratch_bytes(const PeelScratch *s);


/* Opens a file for writing as a new file (O_CREAT | O_EXCL | O_NOFOLLOW):
 * an existing file or symbolic link of that name is removed first, never
 * written through, so a link planted at a temporary name cannot redirect
 * the output. NULL with errno set. */
FILE *peel_open_new(const char *path);

int peel_writer_open(PeelWriter *w, const char *path, PeelError *err);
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
void peel_writer_int(PeelWriter *w, long long v);
int peel_writer_close(PeelWriter *w, const char *path, PeelError *err);

/* A scratch writer: text held in memory, then (past PEEL_SCRATCH_MEMORY or
 * the store's budget) in the store's file. Filled like any writer, settled
 * when complete (peel_writer_settle), then copied into another with
 * peel_writer_append and closed with peel_writer_discard. */
int peel_writer_open_scratch(PeelWriter *w, PeelScratch *store, PeelError *err);
/* No more will be written: the buffer is freed and the memory held trimmed
 * to the text. */
void peel_writer_settle(PeelWriter *w);
/* Copies everything written to scratch so far onto the end of w. Returns
 * 0, or -1 when reading or writing fails. */
int peel_writer_append(PeelWriter *w, PeelWriter *scratch, PeelError *err);
void peel_writer_discard(PeelWriter *w);

/* The set of outputs of one run. Several threads may add to it at once. */
typedef struct PeelOutputs {
    int n, cap;
    char **tmp;
    char **final;
    double bytes;        /* in the temporaries written so far */
    /* files the commit removes (another run's, now stale), all or none
     * with the rest, and folders it then removes where they are empty */
    int n_gone, cap_gone, n_dirs, cap_dirs;
    char **gone;
    char **dirs;
    pthread_mutex_t lock;
} PeelOutputs;

void peel_outputs_init(PeelOutputs *o);

/* Removes the temporary files that runs killed without a chance to clean
 * up left in dir (.tmp-PID-* of a PID no longer running). */
void peel_outputs_sweep(const char *dir);
/* Registers final_path; fills tmp with where to write it. -1: no memory. */
int peel_outputs_add(PeelOutputs *o, const char *final_path, char *tmp, size_t size);
/* Bytes of the outputs written so far (their temporaries), all together. */
double peel_outputs_bytes(PeelOutputs *o);
/* Registers a file the commit removes (path must not be an output), as
 * part of the commit: it is moved aside with the old outputs and put back
 * if the commit fails. -1: no memory. */
int peel_outputs_remove(PeelOutputs *o, const char *path);
/* Registers a folder the commit removes once it is done, if it is empty
 * by then (in the order registered: the deepest first). -1: no memory. */
int peel_outputs_remove_dir(PeelOutputs *o, const char *path);
/* Renames every output into place and removes the files registered with
 * peel_outputs_remove, all or none: when one cannot be (a folder in its
 * place, a rename refused), the old outputs and the removed files are put
 * back and the new ones removed. Returns 0, or -1 with a message. */
int peel_outputs_commit(PeelOutputs *o, PeelError *err);
/* Locks the output folder for this run (flock on the folder itself, so no
 * file is left): returns the descriptor to close at the end, or -1 with a
 * message when another run holds it. */
int peel_dir_lock(const char *dir, PeelError *err);
/* Fills a writer: returns 0, or -1 with err filled. */
typedef int (*PeelWriteFn)(PeelWriter *w, const void *ctx, PeelError *err);
/* Registers final_path (a .png) and writes the picture to its temporary
 * name: 16-bit grey (channels 1) or 8-bit RGB (3), rows from the top. */
int peel_outputs_picture(PeelOutputs *o, const char *final_path, int width, int height,
                         int channels, const void *pixels, PeelError *err);
/* Registers final_path and writes it (to its temporary name) with fn. */
int peel_outputs_write(PeelOutputs *o, const char *final_path, PeelWriteFn fn, const void *ctx,
                       PeelError *err);

/* Creates the folder and its parents (mkdir -p). Returns 0, or -1 with a
 * message naming the folder. made (may be NULL) gets the shallowest folder
 * this call created ("" if none), for peel_remove_made_dirs. */
int peel_make_dirs(const char *path, char *made, size_t made_size, PeelError *err);
/* Removes path and its parents up to made (what peel_make_dirs made),
 * each only if it is empty. */
void peel_remove_made_dirs(const char *path, const char *made);

/* The one place output names are made: in dir (NULL: the bare name), a
 * surface's file SCENE_SURFACE_KIND (surface given: a picture, KIND "mask",
 * gets .png; KIND "curls.obj" keeps its own), a file of the scene
 * SCENE.KIND (scene given: KIND "inc"; KIND "_curls.inc", one that starts
 * with _, follows the name: SCENE_curls.inc), or the run's file KIND
 * ("stats.json"). */
void peel_output_path(char *buf, size_t n, const char *dir, const char *scene, const char *surface,
                      const char *kind);
/* The KIND of paint layer `layer`'s mask (1 the top): "mask", "mask_2", ... */
void peel_mask_kind(char *buf, size_t n, int layer);
/* Removes every temporary file; also frees the set. */
void peel_outputs_abort(PeelOutputs *o);
void peel_outputs_destroy(PeelOutputs *o); /* the lock; after commit or abort */

#endif
