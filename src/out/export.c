/* Exports: the curls as OBJ and the surface's maps (export.h). */
#include "out/export.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "strip/surface.h"
#include "core/alloc.h"

int peel_export_parse(const char *list, int *out, char *msg, size_t n)
{
    static const char *names[] = {"obj", "height", "normal", "distance", "state"};
    char buf[256];
    snprintf(buf, sizeof buf, "%s", list);
    *out = 0;
    char *save = NULL;
    for (char *it = strtok_r(buf, ",", &save); it; it = strtok_r(NULL, ",", &save)) {
        int k = 0;
        if (!strcmp(it, "all")) {
            *out = PEEL_EXPORT_OBJ | PEEL_EXPORT_HEIGHT | PEEL_EXPORT_NORMAL | PEEL_EXPORT_DISTANCE | PEEL_EXPORT_STATE;
            continue;
        }
        while (k < 5 && strcmp(it, names[k]))
            k++;
        if (k == 5) {
            char shown[64];
            peel_printable(it, shown, sizeof shown);
            snprintf(msg, n, "--export: '%s' is none of obj, height, normal, distance, state, all", shown);
            return 0;
        }
        *out |= 1 << k;
    }
    if (!*out) {
        snprintf(msg, n, "--export wants a list like obj,height,normal");
        return 0;
    }
    return 1;
}

/* ---- the curls from above ---- */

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

/* ---- the maps ---- */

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

uint16_t *peel_export_distance(const uint16_t *mask, int w, int h, double width, double dmax)
{
    int n = w > h ? w : h;
    double *g = malloc(sizeof *g * (size_t)w * h);
    double *f = calloc((size_t)n, sizeof *f), *d = calloc((size_t)n, sizeof *d);
    double *z = malloc(sizeof *z * (size_t)(n + 1));
    int *v = malloc(sizeof *v * (size_t)n);
    uint16_t *out = malloc(sizeof *out * (size_t)w * h);
    if (!g || !f || !d || !z || !v || !out) {
        free(g), free(f), free(d), free(z), free(v), free(out);
        return NULL;
    }
    /* "infinitely" far: beyond any squared distance in the picture */
    const double far = 4.0 * ((double)w * w + (double)h * h) + 1;
    for (size_t i = 0; i < (size_t)w * h; i++)
        g[i] = mask[i] < 32768 ? 0 : far;
    for (int i = 0; i < w; i++) {
        for (int j = 0; j < h; j++)
            f[j] = g[(size_t)j * w + i];
        edt_line(f, d, h, v, z);
        for (int j = 0; j < h; j++)
            g[(size_t)j * w + i] = d[j];
    }
    double px = width / w;
    for (int j = 0; j < h; j++) {
        edt_line(&g[(size_t)j * w], d, w, v, z);
        for (int i = 0; i < w; i++) {
            double m = sqrt(d[i]) * px;
            out[(size_t)j * w + i] = (uint16_t)lrint(65535.0 * fmin(m / dmax, 1));
        }
    }
    free(g), free(f), free(d), free(z), free(v);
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

/* ---- OBJ ---- */

int peel_obj_open(PeelObjCurls *o, const PeelMap *map, const PeelUnit *unit, double width, double height,
                  PeelScratch *store, PeelError *err)
{
    memset(o, 0, sizeof *o);
    o->map = *map;
    o->unit = *unit;
    o->width = width;
    o->height = height;
    o->part = malloc(sizeof *o->part);
    if (!o->part) {
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    if (peel_writer_open_scratch(o->part, store, err)) {
        free(o->part);
        o->part = NULL;
        return -1;
    }
    return 0;
}

int peel_obj_add(void *obj, const PeelMesh *m, PeelError *err)
{
    (void)err;
    PeelObjCurls *o = obj;
    PeelWriter *w = o->part;
    for (int i = 0; i < m->nv; i++) {
        double p[3], n[3];
        peel_map_point(&o->map, &m->v[3 * (size_t)i], p);
        peel_map_normal(&o->map, &m->v[3 * (size_t)i], &m->n[3 * (size_t)i], n);
        peel_writer_puts(w, "v ");
        for (int k = 0; k < 3; k++) {
            peel_writer_len(w, p[k], 8, &o->unit); /* as the mesh2's (pov.c) */
            peel_writer_puts(w, k < 2 ? " " : "\nvn ");
        }
        for (int k = 0; k < 3; k++) {
            peel_writer_num(w, n[k], 5);
            peel_writer_puts(w, k < 2 ? " " : "\nvt ");
        }
        peel_writer_num(w, m->uv[2 * (size_t)i] / o->width, 6);
        peel_writer_puts(w, " ");
        peel_writer_num(w, m->uv[2 * (size_t)i + 1] / o->height, 6);
        peel_writer_puts(w, "\n");
    }
    int mirrored = peel_map_mirrored(&o->map);
    for (int f = 0; f < m->nf; f++) {
        peel_writer_puts(w, "f");
        for (int k = 0; k < 3; k++) {
            long long idx = o->nv + m->f[3 * (size_t)f + (mirrored && k ? 3 - k : k)] + 1;
            peel_writer_puts(w, " ");
            peel_writer_int(w, idx);
            peel_writer_puts(w, "/");
            peel_writer_int(w, idx);
            peel_writer_puts(w, "/");
            peel_writer_int(w, idx);
        }
        peel_writer_puts(w, "\n");
    }
    o->nv += m->nv;
    o->nf += m->nf;
    return 0;
}

int peel_obj_write(PeelWriter *w, const void *obj, PeelError *err)
{
    const PeelObjCurls *o = obj;
    peel_writer_printf(w,
                       "# Written by peel %s: the curls of one surface, %lld vertices, %lld triangles,\n"
                       "# in %s, the surface in the x-y plane with its paint facing -z (as in POV-Ray);\n"
                       "# vt is where the paint lay, in the mask's unit square.\n"
                       "o curls\n",
                       PEEL_VERSION, o->nv, o->nf, o->unit.name);
    return peel_writer_append(w, o->part, err);
}

void peel_obj_close(PeelObjCurls *o)
{
    if (o->part)
        peel_writer_discard(o->part);
    free(o->part);
    o->part = NULL;
}
