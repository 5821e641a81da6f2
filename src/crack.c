#include "peel/crack.h"

#include <stdlib.h>
#include <string.h>
#include "alloc.h"

void peel_network_init(PeelNetwork *net) { memset(net, 0, sizeof *net); }

void peel_network_free(PeelNetwork *net)
{
    for (int i = 0; i < net->n; i++) {
        free(net->cracks[i].pts);
        free(net->cracks[i].segs);
        free(net->cracks[i].pinned);
    }
    free(net->cracks);
    memset(net, 0, sizeof *net);
}

int peel_network_add(PeelNetwork *net, PeelCrack *crack)
{
    if (net->n == net->cap) {
        int cap = net->cap ? net->cap * 2 : 64;
        PeelCrack *c = realloc(net->cracks, sizeof *c * (size_t)cap);
        if (!c)
            return -1;
        net->cracks = c;
        net->cap = cap;
    }
    crack->id = net->n;
    net->cracks[net->n++] = *crack;
    return 0;
}

int peel_network_segments(const PeelNetwork *net)
{
    int s = 0;
    for (int i = 0; i < net->n; i++)
        s += net->cracks[i].n - 1;
    return s;
}

int peel_crack_split(PeelCrack *c, int seg, double t)
{
    PEEL_ASSERT(seg >= 0 && seg < c->n - 1);
    PeelVec2 *p = realloc(c->pts, sizeof *p * (size_t)(c->n + 1));
    if (!p)
        return -1;
    c->pts = p;
    PeelSeg *s = realloc(c->segs, sizeof *s * (size_t)c->n);
    if (!s)
        return -1;
    c->segs = s;
    uint8_t *pin = realloc(c->pinned, (size_t)(c->n + 1));
    if (!pin)
        return -1;
    c->pinned = pin;
    PeelVec2 q = peel_v2_lerp(c->pts[seg], c->pts[seg + 1], t);
    memmove(&c->pts[seg + 2], &c->pts[seg + 1], sizeof *p * (size_t)(c->n - seg - 1));
    memmove(&c->pinned[seg + 2], &c->pinned[seg + 1], (size_t)(c->n - seg - 1));
    memmove(&c->segs[seg + 1], &c->segs[seg], sizeof *s * (size_t)(c->n - 1 - seg));
    c->pts[seg + 1] = q;
    c->pinned[seg + 1] = 0;
    c->n++;
    return seg + 1;
}

PeelVec2 peel_crack_bisector(const PeelCrack *c, int i)
{
    PeelVec2 nl = {0, 0}, nr = {0, 0};
    if (i > 0)
        nl = peel_v2_left(peel_v2_norm(peel_v2_sub(c->pts[i], c->pts[i - 1])));
    if (i < c->n - 1)
        nr = peel_v2_left(peel_v2_norm(peel_v2_sub(c->pts[i + 1], c->pts[i])));
    PeelVec2 b = peel_v2_norm(peel_v2_add(nl, nr));
    if (peel_v2_len(b) < 0.5)
        b = i < c->n - 1 ? nr : nl;
    return b;
}

static double vertex_mean(const PeelCrack *c, int i, int side, int wa)
{
    double sum = 0;
    int k = 0;
    if (i > 0) {
        sum += wa ? c->segs[i - 1].wa[side] : c->segs[i - 1].wc[side];
        k++;
    }
    if (i < c->n - 1) {
        sum += wa ? c->segs[i].wa[side] : c->segs[i].wc[side];
        k++;
    }
    return k ? sum / k : 0;
}

double peel_crack_vertex_wc(const PeelCrack *c, int i, int side)
{
    if ((i == 0 && c->ends[0].kind == PEEL_END_FREE) ||
        (i == c->n - 1 && c->ends[1].kind == PEEL_END_FREE))
        return 0;
    return vertex_mean(c, i, side, 0);
}

double peel_crack_vertex_wa(const PeelCrack *c, int i, int side)
{
    return vertex_mean(c, i, side, 1);
}

double peel_crack_length(const PeelCrack *c)
{
    double l = 0;
    for (int i = 0; i + 1 < c->n; i++)
        l += peel_v2_len(peel_v2_sub(c->pts[i + 1], c->pts[i]));
    return l;
}
