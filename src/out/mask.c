/* Every pair of consecutive stations gives a quad from the right edge to
 * the left edge of what the base shows. Its two long edges are
 * anti-aliased from the pixel centre's distance to them; its cross edges
 * lie on the shared peel directions, so neighbouring quads meet without
 * seams. The mask keeps, per pixel, the most base any quad covers, so a
 * pixel depends only on the quads over it: rows rendered in any pieces, in
 * any order, give the same mask. */
#include "strip/surface.h"

#include <stdlib.h>
#include "core/alloc.h"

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

/* Whether the six points' box meets the surface (with a pixel's margin). */
static int touches(const PeelSnapshot *snap, PeelVec2 a, PeelVec2 b, PeelVec2 c, PeelVec2 d, PeelVec2 e,
                   PeelVec2 f)
{
    PeelVec2 p[6] = {a, b, c, d, e, f};
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, m = 0.01 * fmax(snap->width, snap->height);
    for (int i = 0; i < 6; i++) {
        x0 = fmin(x0, p[i].x), x1 = fmax(x1, p[i].x);
        y0 = fmin(y0, p[i].y), y1 = fmax(y1, p[i].y);
    }
    return x1 >= -m && x0 <= snap->width + m && y1 >= -m && y0 <= snap->height + m;
}

void peel_mask_render_rows(const PeelSnapshot *snap, const PeelMaskDef *def, uint16_t *px, int j0,
                           int j1)
{
    int w = def->width, h = def->height;
    for (size_t i = (size_t)j0 * w; i < (size_t)j1 * w; i++)
        px[i] = 65535;
    Xf xf = {w / snap->width, h / snap->height, h};
    for (int c = 0; c < snap->net.n; c++) {
        if (snap->net.cracks[c].n < 2)
            continue;
        const PeelStations *sts = &snap->stations[c];
        for (int i = 0; i + 1 < sts->n; i++) {
            const PeelStation *a = &sts->st[i], *b = &sts->st[i + 1];
            PeelVec2 la = peel_v2_add(a->p, peel_v2_scale(a->n, a->outer[0]));
            PeelVec2 lb = peel_v2_add(b->p, peel_v2_scale(b->n, b->outer[0]));
            PeelVec2 ra = peel_v2_sub(a->p, peel_v2_scale(a->n, a->outer[1]));
            PeelVec2 rb = peel_v2_sub(b->p, peel_v2_scale(b->n, b->outer[1]));
            /* a tiled surface's paths run on past its edges: each piece is
             * drawn in every image of the surface that it reaches */
            int rx = snap->wrap[0], ry = snap->wrap[1];
            for (int oy = -ry; oy <= ry; oy++)
                for (int ox = -rx; ox <= rx; ox++) {
                    PeelVec2 o = peel_v2(ox * snap->width, oy * snap->height);
                    PeelVec2 pa = peel_v2_add(a->p, o), pb = peel_v2_add(b->p, o);
                    PeelVec2 qla = peel_v2_add(la, o), qlb = peel_v2_add(lb, o);
                    PeelVec2 qra = peel_v2_add(ra, o), qrb = peel_v2_add(rb, o);
                    if ((rx || ry) && !touches(snap, pa, pb, qla, qlb, qra, qrb))
                        continue;
                    quad(px, w, j0, j1, to_px(&xf, pa), to_px(&xf, pb), to_px(&xf, qla), to_px(&xf, qlb),
                         to_px(&xf, qra), to_px(&xf, qrb));
                }
        }
    }
    /* paint that broke off (flake.h): the base, over its cells. The strips
     * beside the cracks around it show the base up to the openings, so
     * the cells' edge, half a cell short of the cracks, lies under them;
     * it is anti-aliased over a pixel from the cells' bilinear cover */
    if (!snap->flakes.gone_cells)
        return;
    double sharp = snap->flakes.h * xf.sx; /* pixels a cell */
    for (int j = j0; j < j1; j++)
        for (int i = 0; i < w; i++) {
            PeelVec2 q = peel_v2((i + 0.5) / xf.sx, (h - j - 0.5) / xf.sy);
            double f = peel_flakes_cover(&snap->flakes, q);
            if (f <= 0)
                continue;
            double cov = fmin(fmax(0.5 + (f - 0.5) * sharp, 0), 1);
            uint16_t v = (uint16_t)lrint(65535.0 * (1 - cov));
            uint16_t *p = &px[(size_t)j * w + i];
            if (v < *p)
                *p = v;
        }
}
