/* Every pair of consecutive stations gives a quad from the right edge to
 * the left edge of what the base shows. Its two long edges are
 * anti-aliased from the pixel centre's distance to them; its cross edges
 * lie on the shared peel directions, so neighbouring quads meet without
 * seams. The mask keeps, per pixel, the most base any quad covers. */
#include "peel/mask.h"

#include <pthread.h>
#include <stdlib.h>
#include <unistd.h>
#include "alloc.h"

typedef struct {
    double sx, sy, h; /* scene to pixel */
} Xf;

static PeelVec2 to_px(const Xf *x, PeelVec2 p) { return peel_v2(p.x * x->sx, x->h - p.y * x->sy); }

/* Signed distance of q from the line a->b, positive on the side of in. */
static double side_dist(PeelVec2 a, PeelVec2 b, PeelVec2 in, PeelVec2 q)
{
    PeelVec2 d = peel_v2_sub(b, a);
    double l = peel_v2_len(d);
    if (l < 1e-12)
        return 1e9; /* a point: no edge to blur */
    double s = peel_v2_cross(d, peel_v2_sub(q, a)) / l;
    return peel_v2_cross(d, peel_v2_sub(in, a)) >= 0 ? s : -s;
}

static int same_side(PeelVec2 a, PeelVec2 b, PeelVec2 p, PeelVec2 q)
{
    PeelVec2 d = peel_v2_sub(b, a);
    double c1 = peel_v2_cross(d, peel_v2_sub(p, a)), c2 = peel_v2_cross(d, peel_v2_sub(q, a));
    return c1 * c2 >= 0;
}

static void quad(uint16_t *px, int w, int rows0, int rows1, PeelVec2 pa, PeelVec2 pb, PeelVec2 la,
                 PeelVec2 lb, PeelVec2 ra, PeelVec2 rb)
{
    double x0 = fmin(fmin(la.x, lb.x), fmin(ra.x, rb.x)) - 1;
    double x1 = fmax(fmax(la.x, lb.x), fmax(ra.x, rb.x)) + 1;
    double y0 = fmin(fmin(la.y, lb.y), fmin(ra.y, rb.y)) - 1;
    double y1 = fmax(fmax(la.y, lb.y), fmax(ra.y, rb.y)) + 1;
    int i0 = (int)fmax(0, floor(x0)), i1 = (int)fmin(w - 1, ceil(x1));
    int j0 = (int)fmax(rows0, floor(y0)), j1 = (int)fmin(rows1 - 1, ceil(y1));
    PeelVec2 mid = peel_v2_scale(peel_v2_add(pa, pb), 0.5);
    /* a point just inside, to orient the edges */
    PeelVec2 inside_l = peel_v2_lerp(mid, peel_v2_scale(peel_v2_add(ra, rb), 0.5), 1e-3);
    PeelVec2 inside_r = peel_v2_lerp(mid, peel_v2_scale(peel_v2_add(la, lb), 0.5), 1e-3);
    int thin_l = peel_v2_len(peel_v2_sub(la, pa)) < 1e-9 && peel_v2_len(peel_v2_sub(lb, pb)) < 1e-9;
    int thin_r = peel_v2_len(peel_v2_sub(ra, pa)) < 1e-9 && peel_v2_len(peel_v2_sub(rb, pb)) < 1e-9;
    if (thin_l && thin_r)
        return;
    for (int j = j0; j <= j1; j++) {
        for (int i = i0; i <= i1; i++) {
            PeelVec2 q = peel_v2(i + 0.5, j + 0.5);
            /* between the cross edges (on the peel directions) */
            if (!same_side(ra, la, q, pb) || !same_side(rb, lb, q, pa))
                continue;
            double dl = side_dist(la, lb, inside_l, q);
            double dr = side_dist(ra, rb, inside_r, q);
            if (dl < -0.5 || dr < -0.5)
                continue;
            double cov = fmin(fmin(0.5 + dl, 0.5 + dr), dl + dr);
            if (cov <= 0)
                continue;
            if (cov > 1)
                cov = 1;
            uint16_t v = (uint16_t)lrint(65535.0 * (1 - cov));
            uint16_t *p = &px[(size_t)j * w + i];
            if (v < *p)
                *p = v;
        }
    }
}

typedef struct {
    const PeelNetwork *net;
    const PeelMerged *merged;
    const PeelSurfaceDef *def;
    uint16_t *px;
    int j0, j1;   /* the rows this job fills */
    int rc;
} Job;

static void *render_rows(void *arg)
{
    Job *job = arg;
    const PeelSurfaceDef *def = job->def;
    int w = def->mask_width, h = def->mask_height;
    for (size_t i = (size_t)job->j0 * w; i < (size_t)job->j1 * w; i++)
        job->px[i] = 65535;
    Xf xf = {w / def->width, h / def->height, h};
    for (int c = 0; c < job->net->n; c++) {
        const PeelCrack *k = &job->net->cracks[c];
        if (k->n < 2)
            continue;
        PeelStation *st;
        int ns = peel_stations(k, &job->merged->cracks[c], def->curl_taper, &st);
        if (ns < 0) {
            job->rc = -1;
            return NULL;
        }
        for (int i = 0; i + 1 < ns; i++) {
            const PeelStation *a = &st[i], *b = &st[i + 1];
            PeelVec2 la = peel_v2_add(a->p, peel_v2_scale(a->n, peel_station_outer(a, 0, def)));
            PeelVec2 lb = peel_v2_add(b->p, peel_v2_scale(b->n, peel_station_outer(b, 0, def)));
            PeelVec2 ra = peel_v2_sub(a->p, peel_v2_scale(a->n, peel_station_outer(a, 1, def)));
            PeelVec2 rb = peel_v2_sub(b->p, peel_v2_scale(b->n, peel_station_outer(b, 1, def)));
            quad(job->px, w, job->j0, job->j1, to_px(&xf, a->p), to_px(&xf, b->p), to_px(&xf, la),
                 to_px(&xf, lb), to_px(&xf, ra), to_px(&xf, rb));
        }
        free(st);
    }
    return NULL;
}

/* Rows are split between the processors; a pixel depends only on the
 * quads over it, so the mask is the same with any number of threads. */
int peel_mask_render(const PeelNetwork *net, const PeelMerged *merged,
                     const PeelSurfaceDef *def, uint16_t *pixels, PeelError *err)
{
    int h = def->mask_height;
    long nt = sysconf(_SC_NPROCESSORS_ONLN);
    if (nt < 1)
        nt = 1;
    if (nt > 8)
        nt = 8;
    if ((long)def->mask_width * h < 512 * 512)
        nt = 1; /* not worth a thread */
    Job jobs[8];
    pthread_t tid[8];
    int started[8] = {0};
    for (int t = 0; t < nt; t++) {
        jobs[t] = (Job){net, merged, def, pixels, (int)(h * t / nt), (int)(h * (t + 1) / nt), 0};
        if (t > 0)
            started[t] = pthread_create(&tid[t], NULL, render_rows, &jobs[t]) == 0;
    }
    render_rows(&jobs[0]);
    int rc = jobs[0].rc;
    for (int t = 1; t < nt; t++) {
        if (started[t])
            pthread_join(tid[t], NULL);
        else
            render_rows(&jobs[t]);
        rc |= jobs[t].rc;
    }
    if (rc)
        peel_error_set(err, NULL, 0, "out of memory rendering the mask of surface '%s'", def->name);
    return rc ? -1 : 0;
}
