#include "model/crack.h"

#include <stdlib.h>
#include <string.h>
#include "core/alloc.h"

void peel_network_init(PeelNetwork *net) { memset(net, 0, sizeof *net); }

void peel_network_free(PeelNetwork *net)
{
    for (int i = 0; i < net->n; i++) {
        free(net->cracks[i].pts);
        free(net->cracks[i].segs);
        free(net->cracks[i].split);
    }
    free(net->cracks);
    memset(net, 0, sizeof *net);
}

int peel_network_add(PeelNetwork *net, PeelCrack *crack)
{
    if (peel_array_reserve(&net->cracks, &net->cap, net->n + 1, sizeof *net->cracks))
        return -1;
    crack->id = net->n;
    net->cracks[net->n++] = *crack;
    return 0;
}

int peel_network_copy(const PeelNetwork *from, PeelNetwork *out)
{
    peel_network_init(out);
    for (int i = 0; i < from->n; i++) {
        const PeelCrack *f = &from->cracks[i];
        PeelCrack k = *f;
        size_t n = (size_t)f->n;
        k.pts = malloc(sizeof *k.pts * n);
        k.segs = malloc(sizeof *k.segs * (n > 1 ? n - 1 : 1));
        k.split = malloc(n);
        if (!k.pts || !k.segs || !k.split || peel_network_add(out, &k)) {
            free(k.pts);
            free(k.segs);
            free(k.split);
            peel_network_free(out);
            return -1;
        }
        memcpy(k.pts, f->pts, sizeof *k.pts * n);
        if (n > 1)
            memcpy(k.segs, f->segs, sizeof *k.segs * (n - 1));
        memcpy(k.split, f->split, n);
    }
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
    uint8_t *sp = realloc(c->split, (size_t)(c->n + 1));
    if (!sp)
        return -1;
    c->split = sp;
    PeelVec2 q = peel_v2_lerp(c->pts[seg], c->pts[seg + 1], t);
    memmove(&c->pts[seg + 2], &c->pts[seg + 1], sizeof *p * (size_t)(c->n - seg - 1));
    memmove(&c->split[seg + 2], &c->split[seg + 1], (size_t)(c->n - seg - 1));
    memmove(&c->segs[seg + 1], &c->segs[seg], sizeof *s * (size_t)(c->n - 1 - seg));
    c->pts[seg + 1] = q;
    c->split[seg + 1] = 1;
    c->n++;
    return seg + 1;
}

PeelVec2 peel_crack_bisector(const PeelCrack *c, int i)
{
    return peel_bisector(i > 0 ? &c->pts[i - 1] : NULL, c->pts[i], i < c->n - 1 ? &c->pts[i + 1] : NULL);
}

double peel_vertex_width(const PeelSeg *segs, int nseg, int i, PeelWidth which, int side,
                         int free0, int free1)
{
    if (which == PEEL_WIDTH_CRACK && ((i == 0 && free0) || (i == nseg && free1)))
        return 0;
    double sum = 0;
    int k = 0;
    if (i > 0) {
        sum += peel_seg_width_of(&segs[i - 1], which, side);
        k++;
    }
    if (i < nseg) {
        sum += peel_seg_width_of(&segs[i], which, side);
        k++;
    }
    return k ? sum / k : 0;
}

double peel_crack_vertex_width(const PeelCrack *c, int i, PeelWidth which, int side)
{
    return peel_vertex_width(c->segs, c->n - 1, i, which, side, c->ends[0].kind == PEEL_END_FREE,
                             c->ends[1].kind == PEEL_END_FREE);
}

/* Adhesion is found cell by cell, so neighbouring segments differ by
 * whole half cells; unsmoothed, the peels' edges would be saw teeth. */
void peel_widths_smooth(PeelSeg *segs, int n, PeelWidth which, int passes)
{
    if (n < 3)
        return;
    double *tmp = malloc(sizeof *tmp * (size_t)n);
    if (!tmp)
        return; /* unsmoothed is still a valid result */
    for (int side = 0; side < 2; side++)
        for (int it = 0; it < passes; it++) {
            for (int i = 0; i < n; i++)
                tmp[i] = 0.25 * peel_seg_width_of(&segs[i > 0 ? i - 1 : i], which, side) +
                         0.5 * peel_seg_width_of(&segs[i], which, side) +
                         0.25 * peel_seg_width_of(&segs[i < n - 1 ? i + 1 : i], which, side);
            for (int i = 0; i < n; i++)
                *peel_seg_width(&segs[i], which, side) = tmp[i];
        }
    free(tmp);
}

double peel_crack_length(const PeelCrack *c)
{
    double l = 0;
    for (int i = 0; i + 1 < c->n; i++)
        l += peel_v2_len(peel_v2_sub(c->pts[i + 1], c->pts[i]));
    return l;
}

double peel_network_loose_area(const PeelNetwork *net)
{
    double a = 0;
    for (int k = 0; k < net->n; k++) {
        const PeelCrack *c = &net->cracks[k];
        for (int i = 0; i + 1 < c->n; i++)
            a += (c->segs[i].wa[0] + c->segs[i].wa[1]) * peel_v2_len(peel_v2_sub(c->pts[i + 1], c->pts[i]));
    }
    return a;
}
