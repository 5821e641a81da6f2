/* The curls seen from above (raster.h). */
#include "out/raster.h"

#include <math.h>
#include <stdlib.h>

#include "core/alloc.h"

int peel_raster_init(PeelHeightRaster *r, int w, int h, double width, double height, PeelError *err)
{
    r->w = w, r->h = h, r->width = width, r->height = height, r->wrap[0] = r->wrap[1] = 0;
    r->z = calloc((size_t)w * h, sizeof *r->z);
    if (!r->z) {
        peel_error_set(err, NULL, 0, "out of memory for a height map of %d x %d", w, h);
        return -1;
    }
    return 0;
}

void peel_raster_free(PeelHeightRaster *r)
{
    free(r->z);
    r->z = NULL;
}

/* One triangle, in pixels (x right, y down) with heights: every pixel
 * centre inside it keeps the highest height seen. */
static void raster_triangle(PeelHeightRaster *r, double p[3][3])
{
    double x0 = fmin(p[0][0], fmin(p[1][0], p[2][0])), x1 = fmax(p[0][0], fmax(p[1][0], p[2][0]));
    double y0 = fmin(p[0][1], fmin(p[1][1], p[2][1])), y1 = fmax(p[0][1], fmax(p[1][1], p[2][1]));
    int i0 = (int)fmax(0, ceil(x0 - 0.5)), i1 = (int)fmin(r->w - 1, floor(x1 - 0.5));
    int j0 = (int)fmax(0, ceil(y0 - 0.5)), j1 = (int)fmin(r->h - 1, floor(y1 - 0.5));
    double d = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
    if (fabs(d) < 1e-12)
        return;
    for (int j = j0; j <= j1; j++)
        for (int i = i0; i <= i1; i++) {
            double x = i + 0.5, y = j + 0.5;
            double b1 = ((x - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (y - p[0][1])) / d;
            double b2 = ((p[1][0] - p[0][0]) * (y - p[0][1]) - (x - p[0][0]) * (p[1][1] - p[0][1])) / d;
            double b0 = 1 - b1 - b2;
            if (b0 < -1e-9 || b1 < -1e-9 || b2 < -1e-9)
                continue;
            float z = (float)(b0 * p[0][2] + b1 * p[1][2] + b2 * p[2][2]);
            float *c = &r->z[(size_t)j * r->w + i];
            if (z > *c)
                *c = z;
        }
}

int peel_raster_add(void *raster, const PeelMesh *m, PeelError *err)
{
    (void)err;
    PeelHeightRaster *r = raster;
    double sx = r->w / r->width, sy = r->h / r->height;
    int rx = r->wrap[0], ry = r->wrap[1];
    for (int f = 0; f < m->nf; f++)
        /* a wrapped surface's curls run on past its edges: every image */
        for (int oy = -ry; oy <= ry; oy++)
            for (int ox = -rx; ox <= rx; ox++) {
                double p[3][3];
                for (int k = 0; k < 3; k++) {
                    const double *v = &m->v[3 * (size_t)m->f[3 * (size_t)f + k]];
                    p[k][0] = (v[0] + ox * r->width) * sx;
                    p[k][1] = (r->height - v[1] - oy * r->height) * sy; /* row 0 at the top */
                    p[k][2] = v[2];
                }
                raster_triangle(r, p);
            }
    return 0;
}
