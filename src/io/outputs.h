/* The all-or-nothing outputs of one run: each is written to a temporary
 * name beside its final one and renamed into place only when every output
 * of the run is complete, so nothing half-written is ever left. */
#ifndef PEEL_OUTPUTS_H
#define PEEL_OUTPUTS_H

#include <pthread.h>
#include <stddef.h>

#include "core/base.h"
#include "io/writer.h"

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
/* Registers final_path (a .png) and writes the picture to its temporary
 * name: 16-bit grey (channels 1) or 8-bit RGB (3), rows from the top. */
int peel_outputs_picture(PeelOutputs *o, const char *final_path, int width, int height,
                         int channels, const void *pixels, PeelError *err);
/* Registers final_path and writes it (to its temporary name) with fn. */
int peel_outputs_write(PeelOutputs *o, const char *final_path, PeelWriteFn fn, const void *ctx,
                       PeelError *err);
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
/* Removes every temporary file; also frees the set. */
void peel_outputs_abort(PeelOutputs *o);
void peel_outputs_destroy(PeelOutputs *o); /* the lock; after commit or abort */

#endif
