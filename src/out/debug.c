#include "out/debug.h"

#include "model/grid_impl.h"

#include <stdlib.h>
#include "core/alloc.h"

/* A dark-to-light ramp, red above 1 (where cracks may start or peel). */
static void colour(double v, uint8_t *rgb)
{
    double t = v < 0 ? 0 : (v > 1 ? 1 : v);
    if (v > 1) {
        double e = fmin((v - 1) * 2, 1);
        rgb[0] = 255;
        rgb[1] = (uint8_t)(200 * (1 - e));
        rgb[2] = (uint8_t)(120 * (1 - e));
        return;
    }
    rgb[0] = (uint8_t)(20 + 200 * t);
    rgb[1] = (uint8_t)(30 + 200 * t);
    rgb[2] = (uint8_t)(60 + 180 * t);
}

static uint8_t *picture(const PeelGrid *g, const float *values, const PeelDebugKind kind, int scale,
                        int *w, int *h)
{
    *w = g->nx * scale;
    *h = g->ny * scale;
    uint8_t *px = malloc((size_t)*w * *h * 3);
    if (!px)
        return NULL;
    double vmax = 1e-30;
    if (kind == PEEL_DEBUG_DEFORMATION)
        for (size_t i = 0; i < (size_t)g->nx * g->ny; i++)
            vmax = fmax(vmax, values[i]);
    for (int j = 0; j < g->ny; j++)
        for (int i = 0; i < g->nx; i++) {
            int c = j * g->nx + i;
            const PeelCell *cell = &g->cells[c];
            uint8_t rgb[3];
            if (kind == PEEL_DEBUG_DETACHED) {
                uint8_t v = cell->crack != PEEL_NO_CRACK ? 20 : (cell->detached != PEEL_CELL_ATTACHED ? 150 : 235);
                rgb[0] = rgb[1] = rgb[2] = v;
            } else {
                double v = values[c];
                if (kind == PEEL_DEBUG_DEFORMATION)
                    v = v / vmax;
                colour(v, rgb);
            }
            for (int y = 0; y < scale; y++) {
                /* row 0 is the top of the surface */
                uint8_t *row = px + ((size_t)((g->ny - 1 - j) * scale + y) * *w + (size_t)i * scale) * 3;
                for (int x = 0; x < scale; x++) {
                    row[3 * x] = rgb[0];
                    row[3 * x + 1] = rgb[1];
                    row[3 * x + 2] = rgb[2];
                }
            }
        }
    return px;
}

/* One number a cell for a kind: the largest ratio sigma / S_b, the summed
 * deformation, or the largest shear over adhesion. */
static float *cell_values(const PeelGrid *g, PeelDebugKind kind)
{
    size_t n = (size_t)g->nx * g->ny;
    float *v = malloc(sizeof *v * n);
    if (!v)
        return NULL;
    for (size_t i = 0; i < n; i++) {
        const PeelCell *c = &g->cells[i];
        double m = 0;
        for (int k = 0; k < PEEL_DIRS; k++) {
            double q = kind == PEEL_DEBUG_RATIO   ? c->sigma[k] / peel_cell_sb(g, c, k)
                       : kind == PEEL_DEBUG_SHEAR ? c->delta[k] / g->h / fmax(c->sa, 1e-12)
                                                  : c->delta[k];
            m = kind == PEEL_DEBUG_DEFORMATION ? m + q : fmax(m, q);
        }
        v[i] = (float)m;
    }
    return v;
}

/* An RGB picture of the grid, each cell scale x scale pixels, row 0 at the
 * top. Returns a malloc'ed buffer (NULL: no memory); sets *w, *h. */
static uint8_t *debug_picture(const PeelGrid *g, PeelDebugKind kind, int scale, int *w, int *h)
{
    float *v = cell_values(g, kind);
    uint8_t *px = v ? picture(g, v, kind, scale, w, h) : NULL;
    free(v);
    return px;
}

float *peel_debug_ratio_snapshot(const PeelGrid *g) { return cell_values(g, PEEL_DEBUG_RATIO); }

static uint8_t *debug_ratio_picture(const PeelGrid *g, const float *ratio, int scale, int *w, int *h)
{
    return picture(g, ratio, PEEL_DEBUG_RATIO, scale, w, h);
}

const char *const peel_debug_names[4] = {"ratio", "deformation", "shear", "detached"};

uint8_t *peel_debug_render(const PeelGrid *g, PeelDebugKind kind, const float *ratio, int *w, int *h)
{
    int scale = (int)fmax(1, ceil(512.0 / fmax(g->nx, g->ny)));
    return kind == PEEL_DEBUG_RATIO ? debug_ratio_picture(g, ratio, scale, w, h)
                                    : debug_picture(g, kind, scale, w, h);
}
