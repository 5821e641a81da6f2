/* build/peel's scheduler: the run's pieces, phase after phase, on at most
 * N threads (the library starts none), and the progress line. */
#include <pthread.h>
#include <stdio.h>
#include <time.h>

#include "peel/peel.h"
#include "pool.h"

/* The progress line, at most ten times a second. */
void pool_progress(void *user, const char *surface, int cracks, int max_cracks, int done, int n,
                     int frame, int frames)
{
    Pool *p = user;
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    pthread_mutex_lock(&p->lock);
    if ((t.tv_sec - p->last.tv_sec) + (t.tv_nsec - p->last.tv_nsec) * 1e-9 >= 0.1) {
        p->last = t;
        if (frames > 0)
            fprintf(stderr, "\rpeel: frame %d/%d, %d/%d surfaces done; %s: %d cracks (at most %d)   ", frame,
                    frames, done, n, surface, cracks, max_cracks);
        else
            fprintf(stderr, "\rpeel: %d/%d surfaces done; %s: %d cracks (at most %d)   ", done, n, surface,
                    cracks, max_cracks);
    }
    pthread_mutex_unlock(&p->lock);
}

static void *worker(void *arg)
{
    Pool *p = arg;
    int n = peel_run_pieces(p->run, p->phase);
    for (;;) {
        pthread_mutex_lock(&p->lock);
        int k = p->stop ? n : p->next++;
        pthread_mutex_unlock(&p->lock);
        if (k >= n)
            return NULL;
        if (peel_run_piece(p->run, p->phase, k)) {
            pthread_mutex_lock(&p->lock);
            p->stop = 1;
            pthread_mutex_unlock(&p->lock);
        }
    }
}

/* Every phase's pieces on `threads` threads, this one among them. */
void pool_schedule(Pool *p, int threads)
{
    for (p->phase = 0; p->phase < peel_run_phases(p->run) && !p->stop; p->phase++) {
        pthread_t tid[64];
        int started = 0, n = peel_run_pieces(p->run, p->phase);
        p->next = 0;
        for (int t = 1; t < threads && t < n && t < 64; t++)
            started += pthread_create(&tid[started], NULL, worker, p) == 0;
        worker(p);
        for (int t = 0; t < started; t++)
            pthread_join(tid[t], NULL);
    }
}

