/* The surface's maps: height, normal, distance and state (maps.h). */
#include "out/maps.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "strip/surface.h"
#include "core/alloc.h"

double peel_export_height_max(const PeelCurlDef *curl)
{
    return 2 * (curl->radius + curl->thickness + curl->offset);
}

uint16_t *peel_export_height(const PeelHeightRaster *r, const uint16_t *mask, const PeelCurlDef *curl)
{
    size_t n = (size_t)r->w * r->h;
    uint16_t *out = malloc(n * sizeof *out);
    if (!out)
        return NULL;
    double hmax = peel_export_height_max(curl);
    for (size_t i = 0; i < n; i++) {
        double z = fmax(mask[i] / 65535.0 * curl->thickness, r->z[i]);
        out[i] = (uint16_t)lrint(65535.0 * fmin(fmax(z / hmax, 0), 1));
    }
    return out;
}

/* How much of the base a curl's paint at height z hides: all of it where
 * the paint lies flat (a loose sheet, curl.offset above the base) or is
 * lifted less than it is thick (the gap does not show), none once it is
 * lifted a thickness more (the base shows under the curl); 0 where no curl
 * is over the pixel. */
static double sheet_cover(float z, const PeelCurlDef *curl)
{
    if (!(z > 0))
        return 0;
    double t = fmax(curl->thickness, curl->offset);
    if (!(t > 0))
        return 0;
    return fmin(fmax((curl->offset + t - z) / (0.5 * t), 0), 1);
}

uint16_t *peel_export_cover(const PeelHeightRaster *r, const uint16_t *mask, const PeelCurlDef *curl)
{
    int w = r->w, h = r->h;
    uint16_t *out = malloc((size_t)w * h * sizeof *out);
    if (!out)
        return NULL;
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            size_t p = (size_t)j * w + i;
            double s = sheet_cover(r->z[p], curl);
            /* a pixel the sheet's edge crosses (its centre just outside the
             * sheet, part of it paint: the hinge, where the loose paint
             * meets the paint that holds) is covered as its neighbour is */
            if (r->z[p] <= 0 && mask[p] > 0)
                for (int k = 0; k < 4; k++) {
                    int a = i + (k == 0) - (k == 1), b = j + (k == 2) - (k == 3);
                    if (a >= 0 && a < w && b >= 0 && b < h)
                        s = fmax(s, sheet_cover(r->z[(size_t)b * w + a], curl));
                }
            double m = mask[p] / 65535.0;
            out[p] = (uint16_t)lrint(65535.0 * fmax(m, s));
        }
    return out;
}

uint8_t *peel_export_normal(const uint16_t *height, int w, int h, double width, double height_m, double hmax)
{
    uint8_t *out = malloc((size_t)w * h * 3);
    if (!out)
        return NULL;
    double dx = width / w, dy = height_m / h, k = hmax / 65535.0;
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            int il = i > 0 ? i - 1 : i, ir = i + 1 < w ? i + 1 : i;
            int ju = j > 0 ? j - 1 : j, jd = j + 1 < h ? j + 1 : j;
            /* row j - 1 is further up the surface (+v) */
            double gx = (height[(size_t)j * w + ir] - height[(size_t)j * w + il]) * k / ((ir - il) * dx);
            double gy = (height[(size_t)ju * w + i] - height[(size_t)jd * w + i]) * k / ((jd - ju) * dy);
            if (ir == il)
                gx = 0;
            if (jd == ju)
                gy = 0;
            double l = sqrt(gx * gx + gy * gy + 1);
            double nv[3] = {-gx / l, -gy / l, 1 / l};
            for (int c = 0; c < 3; c++)
                out[((size_t)j * w + i) * 3 + c] = (uint8_t)lrint((nv[c] + 1) / 2 * 255);
        }
    return out;
}

/* The squared distance transform of f along one line (Felzenszwalb and
 * Huttenlocher): d[q] = min over p of (q - p)^2 + f[p]. */
static void edt_line(const double *f, double *d, int n, int *v, double *z)
{
    int k = 0;
    v[0] = 0;
    z[0] = -HUGE_VAL;
    z[1] = HUGE_VAL;
    for (int q = 1; q < n; q++) {
        double s = ((f[q] + (double)q * q) - (f[v[k]] + (double)v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
        while (s <= z[k]) { /* z[0] is -inf: k stays >= 0 */
            k--;
            s = ((f[q] + (double)q * q) - (f[v[k]] + (double)v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
        }
        k++;
        v[k] = q;
        z[k] = s;
        z[k + 1] = HUGE_VAL;
    }
    k = 0;
    for (int q = 0; q < n; q++) {
        while (z[k + 1] < q)
            k++;
        double t = q - v[k];
        d[q] = t * t + f[v[k]];
    }
}

/* The squared distance, in pixels, from each pixel to the nearest one of
 * m whose side (below one half: the base; from one half: the paint) is
 * base's, into g (w x h); 0 on that side. Returns 0, or -1 with no memory. */
static int squared_distance(const uint16_t *m, int w, int h, int base, double *g)
{
    int n = w > h ? w : h;
    double *f = calloc((size_t)n, sizeof *f), *d = calloc((size_t)n, sizeof *d);
    double *z = malloc(sizeof *z * (size_t)(n + 1));
    int *v = malloc(sizeof *v * (size_t)n);
    if (!f || !d || !z || !v) {
        free(f), free(d), free(z), free(v);
        return -1;
    }
    /* "infinitely" far: beyond any squared distance in the picture */
    const double far = 4.0 * ((double)w * w + (double)h * h) + 1;
    for (size_t i = 0; i < (size_t)w * h; i++)
        g[i] = (m[i] < 32768) == base ? 0 : far;
    for (int i = 0; i < w; i++) {
        for (int j = 0; j < h; j++)
            f[j] = g[(size_t)j * w + i];
        edt_line(f, d, h, v, z);
        for (int j = 0; j < h; j++)
            g[(size_t)j * w + i] = d[j];
    }
    for (int j = 0; j < h; j++) {
        memcpy(f, &g[(size_t)j * w], sizeof *f * (size_t)w);
        edt_line(f, d, w, v, z);
        memcpy(&g[(size_t)j * w], d, sizeof *d * (size_t)w);
    }
    free(f), free(d), free(z), free(v);
    return 0;
}

uint16_t *peel_export_distance(const uint16_t *mask, int w, int h, double width, double dmax)
{
    double *g = malloc(sizeof *g * (size_t)w * h);
    uint16_t *out = malloc(sizeof *out * (size_t)w * h);
    if (!g || !out || squared_distance(mask, w, h, 1, g)) {
        free(g), free(out);
        return NULL;
    }
    double px = width / w;
    for (size_t i = 0; i < (size_t)w * h; i++)
        out[i] = (uint16_t)lrint(65535.0 * fmin(sqrt(g[i]) * px / dmax, 1));
    free(g);
    return out;
}

uint16_t *peel_export_crevice(const uint16_t *cover, int w, int h, double width)
{
    size_t n = (size_t)w * h;
    double *to_base = malloc(sizeof *to_base * n), *to_paint = malloc(sizeof *to_paint * n);
    uint16_t *out = malloc(sizeof *out * n);
    if (!to_base || !to_paint || !out || squared_distance(cover, w, h, 1, to_base) ||
        squared_distance(cover, w, h, 0, to_paint)) {
        free(to_base), free(to_paint), free(out);
        return NULL;
    }
    double px = width / w;
    for (size_t i = 0; i < n; i++) {
        /* the edge lies half way between a paint pixel's centre and a base
         * pixel's: each side's distance to the other's nearest centre less
         * half a pixel */
        double s = cover[i] < 32768 ? -(sqrt(to_paint[i]) - 0.5) : sqrt(to_base[i]) - 0.5;
        double v = 0.5 + 0.5 * s * px / PEEL_CREVICE_RANGE;
        out[i] = (uint16_t)lrint(65535.0 * fmin(fmax(v, 0), 1));
    }
    free(to_base), free(to_paint);
    return out;
}

/* Whether pixel (i, j) of cover is base and so are its neighbours
 * (those inside the picture): the core of an opening wider than two
 * pixels; an opening of one or two pixels across, straight or diagonal,
 * has none. */
static int opening_core(const uint16_t *cover, int w, int h, int i, int j)
{
    for (int dj = -1; dj <= 1; dj++)
        for (int di = -1; di <= 1; di++) {
            int x = i + di, y = j + dj;
            if (x >= 0 && x < w && y >= 0 && y < h && cover[(size_t)y * w + x] >= 32768)
                return 0;
        }
    return 1;
}

/* l smoothed by (1 2 1) / 4 along its rows, into out (w x h); the
 * picture's edge pixels repeated beyond it */
static void smooth_rows(const uint16_t *l, int w, int h, float *out)
{
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            const uint16_t *r = l + (size_t)j * w;
            out[(size_t)j * w + i] = 0.25f * r[i > 0 ? i - 1 : i] + 0.5f * r[i] + 0.25f * r[i + 1 < w ? i + 1 : i];
        }
}

/* the layer smoothed by (1 2 1) x (1 2 1) / 16: the cover's edge steps
 * from pixel to pixel (the rough edge's chips, a slant's staircase), and a
 * height field of it stepped so, its one-pixel slope's facets catching the
 * sun or shading by turns: black beads along every wide crack; smoothed,
 * the slope is about two pixels wide and follows the crack's curve.
 * Returns 0, or -1 with no memory. */
static int layer_smooth(uint16_t *l, int w, int h)
{
    float *a = malloc(sizeof *a * (size_t)w * h);
    if (!a)
        return -1;
    smooth_rows(l, w, h, a);
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            const float *c = a + i;
            double v = 0.25 * c[(size_t)(j > 0 ? j - 1 : j) * w] + 0.5 * c[(size_t)j * w] +
                       0.25 * c[(size_t)(j + 1 < h ? j + 1 : j) * w];
            l[(size_t)j * w + i] = (uint16_t)lrint(fmin(fmax(v, 0), 65535));
        }
    free(a);
    return 0;
}

uint16_t *peel_export_layer(const uint16_t *cover, int w, int h)
{
    size_t n = (size_t)w * h;
    uint16_t *out = malloc(sizeof *out * n);
    if (!out)
        return NULL;
    for (size_t i = 0; i < n; i++)
        out[i] = 65535;
    /* what lies within two pixels of an opening's core (its edge, and the
     * cover's anti-aliased rim beyond it; the 5 x 5 square without its
     * corners) keeps the cover; the rest is paint */
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            if (cover[(size_t)j * w + i] >= 32768 || !opening_core(cover, w, h, i, j))
                continue;
            for (int dj = -2; dj <= 2; dj++)
                for (int di = -2; di <= 2; di++) {
                    int x = i + di, y = j + dj;
                    if ((abs(di) == 2 && abs(dj) == 2) || x < 0 || x >= w || y < 0 || y >= h)
                        continue;
                    out[(size_t)y * w + x] = cover[(size_t)y * w + x];
                }
        }
    if (layer_smooth(out, w, h)) {
        free(out);
        return NULL;
    }
    return out;
}

/* The mask of snap with each side's base shown only as far as which says
 * (0: the opening; 1: the opening, or the whole strip where the paint broke
 * off), and the gone cells filled when flakes is set; into px. Returns 0, or
 * -1 with no memory. */
static int mask_of(const PeelSnapshot *snap, const PeelMaskDef *m, int gone, uint16_t *px)
{
    PeelStations *sts = calloc((size_t)snap->net.n + 1, sizeof *sts);
    int ok = sts != NULL;
    for (int c = 0; ok && c < snap->net.n; c++) {
        const PeelStations *s = &snap->stations[c];
        sts[c].n = s->n;
        if (!s->n)
            continue;
        sts[c].st = malloc(sizeof *sts[c].st * (size_t)s->n);
        if (!(ok = sts[c].st != NULL))
            break;
        for (int k = 0; k < s->n; k++) {
            sts[c].st[k] = s->st[k];
            for (int side = 0; side < 2; side++)
                if (!(gone && s->st[k].gone[side]))
                    sts[c].st[k].outer[side] = s->st[k].wc[side];
        }
    }
    if (ok) {
        PeelSnapshot only = *snap;
        only.stations = sts;
        if (!gone)
            only.flakes.gone_cells = 0;
        peel_mask_render_rows(&only, m, px, 0, m->height);
    }
    for (int c = 0; sts && c < snap->net.n; c++)
        free(sts[c].st);
    free(sts);
    return ok ? 0 : -1;
}

uint16_t *peel_export_state(const PeelSnapshot *snap, const PeelMaskDef *m, const uint16_t *mask)
{
    size_t n = (size_t)m->width * m->height;
    uint16_t *open = malloc(n * sizeof *open);
    uint16_t *gone = snap->flakes.gone_cells ? malloc(n * sizeof *gone) : NULL;
    int ok = open && (gone || !snap->flakes.gone_cells) && !mask_of(snap, m, 0, open) &&
             (!gone || !mask_of(snap, m, 1, gone));
    /* what the base shows through, in order: the opening, paint that broke
     * off, paint curled away */
    for (size_t i = 0; ok && i < n; i++)
        open[i] = open[i] < 32768 ? 21845
                                  : (gone && gone[i] < 32768 ? 65535 : (mask[i] < 32768 ? 43690 : 0));
    free(gone);
    if (!ok) {
        free(open);
        return NULL;
    }
    return open;
}
