/* The public face of a snapshot (peel.h): one on the heap, what a program
 * reads of it, and a hash of its crack network (the determinism test's). */
#include <stdlib.h>
#include <string.h>

#include "strip/surface.h"
#include "core/alloc.h"

PeelSnapshot *peel_snapshot_create(void) { return calloc(1, sizeof(PeelSnapshot)); }

void peel_snapshot_destroy(PeelSnapshot *snap)
{
    if (!snap)
        return;
    peel_snapshot_free(snap);
    free(snap);
}

int peel_snapshot_cracks(const PeelSnapshot *snap) { return snap->net.n; }
int peel_snapshot_segments(const PeelSnapshot *snap) { return peel_network_segments(&snap->net); }
double peel_snapshot_age(const PeelSnapshot *snap) { return snap->age; }
int peel_snapshot_done(const PeelSnapshot *snap) { return snap->done; }

const PeelVec2 *peel_snapshot_crack_points(const PeelSnapshot *snap, int i, int *n)
{
    if (i < 0 || i >= snap->net.n) {
        *n = 0;
        return NULL;
    }
    *n = snap->net.cracks[i].n;
    return snap->net.cracks[i].pts;
}

/* FNV-1a over the bytes of doubles and ints: the same on every machine of
 * one byte order (IEEE doubles, as the outputs' bytes already assume). */
static uint64_t mix(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++)
        h = (h ^ b[i]) * 1099511628211ull;
    return h;
}

uint64_t peel_snapshot_hash(const PeelSnapshot *snap)
{
    uint64_t h = 14695981039346656037ull;
    h = mix(h, &snap->net.n, sizeof snap->net.n);
    for (int i = 0; i < snap->net.n; i++) {
        const PeelCrack *c = &snap->net.cracks[i];
        h = mix(h, &c->n, sizeof c->n);
        for (int k = 0; k < c->n; k++)
            h = mix(mix(h, &c->pts[k].x, sizeof(double)), &c->pts[k].y, sizeof(double));
        for (int k = 0; k + 1 < c->n; k++)
            h = mix(mix(h, c->segs[k].wc, 2 * sizeof(double)), c->segs[k].wa, 2 * sizeof(double));
        for (int e = 0; e < 2; e++) {
            int kind = (int)c->ends[e].kind;
            h = mix(mix(h, &kind, sizeof kind), &c->ends[e].joins, sizeof(int));
        }
    }
    return h;
}
