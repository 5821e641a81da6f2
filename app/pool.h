/* build/peel's scheduler (pool.c). */
#ifndef PEEL_APP_POOL_H
#define PEEL_APP_POOL_H

#include <pthread.h>
#include <time.h>

#include "peel/peel.h"

typedef struct {
    PeelRun *run;
    int phase, next, stop, tty;
    struct timespec last;
    pthread_mutex_t lock; /* the workers share the queue and the progress line */
} Pool;

/* A PeelRunDef progress callback of a Pool *: the progress line, at most
 * ten times a second. */
void pool_progress(void *user, const char *surface, int cracks, int max_cracks, int done, int n, int frame,
                   int frames);
/* Every phase's pieces on `threads` threads, this one among them; stops
 * handing out pieces after the first failure. */
void pool_schedule(Pool *p, int threads);

#endif
