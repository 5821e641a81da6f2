/* The lines map (maps.h): the distance to the nearest thin crack's middle,
 * so that a renderer draws a hairline as an even line. The mask holds a
 * crack finer than a pixel as each pixel's share of it: along the crack
 * that share rises and falls as the crack passes a pixel's centre or runs
 * between two, and interpolated it draws a string of beads. A distance is
 * linear across the crack, and bilinear interpolation keeps a linear field
 * exact everywhere but in the one pixel the crack passes through: a line
 * drawn where the distance is below half its width, at least a pixel, has
 * the same width and darkness wherever the crack runs. The distance is
 * over the line's weight (line_weight): an open crack's line is wider
 * than a hairline's by as much. */
#include "out/maps.h"

#include <math.h>
#include <stdlib.h>

/* The line's weight at a station of opening open (metres): 1 for the
 * finest hairline (PEEL_LINES_HAIR open or less), PEEL_LINES_WEIGHT for a
 * crack open PEEL_LINES_FULL or more, between them by the logarithm of the
 * opening: the old, open cracks of the first two generations draw wider
 * and darker lines than the closed hairlines of the third, and the early
 * long hairlines a little more than the late short ones (docs/model.md,
 * "Hairlines inside the cells"; maps.h). */
static double line_weight(double open)
{
    double t = log(fmax(open, PEEL_LINES_HAIR) / PEEL_LINES_HAIR) / log(PEEL_LINES_FULL / PEEL_LINES_HAIR);
    return 1 + (PEEL_LINES_WEIGHT - 1) * fmin(t, 1);
}

/* A station of a thin crack: its opening (the base shown on both sides)
 * no wider than PEEL_LINES_OPEN pixels, and no paint broken off beside
 * it; the middle of that opening and the line's weight there. */
static int thin_mid(const PeelStation *s, double px, PeelVec2 *mid, double *weight)
{
    if (s->gone[0] || s->gone[1] || s->outer[0] + s->outer[1] > PEEL_LINES_OPEN * px)
        return 0;
    *mid = peel_v2_add(s->p, peel_v2_scale(s->n, 0.5 * (s->outer[0] - s->outer[1])));
    *weight = line_weight(s->outer[0] + s->outer[1]);
    return 1;
}

/* The distance of the segment a -> b (pixels, y down) over its weight
 * (wa at a to wb at b) over the pixels within range of it (weighted),
 * kept in d where smaller: a line drawn below a distance is as many
 * times wider as its weight. */
static void segment(float *d, int w, int h, PeelVec2 a, PeelVec2 b, double wa, double wb, double range)
{
    double reach = range * fmax(wa, wb);
    int i0 = (int)fmax(0, floor(fmin(a.x, b.x) - reach)), i1 = (int)fmin(w - 1, ceil(fmax(a.x, b.x) + reach));
    int j0 = (int)fmax(0, floor(fmin(a.y, b.y) - reach)), j1 = (int)fmin(h - 1, ceil(fmax(a.y, b.y) + reach));
    PeelVec2 ab = peel_v2_sub(b, a);
    double l2 = peel_v2_dot(ab, ab);
    for (int j = j0; j <= j1; j++)
        for (int i = i0; i <= i1; i++) {
            PeelVec2 q = peel_v2(i + 0.5, j + 0.5), aq = peel_v2_sub(q, a);
            double t = l2 > 0 ? fmin(fmax(peel_v2_dot(aq, ab) / l2, 0), 1) : 0;
            double e = peel_v2_len(peel_v2_sub(aq, peel_v2_scale(ab, t))) / (wa + t * (wb - wa));
            float *p = &d[(size_t)j * w + i];
            if (e < *p)
                *p = (float)e;
        }
}

uint16_t *peel_export_lines(const PeelSnapshot *snap, int w, int h)
{
    size_t n = (size_t)w * h;
    float *d = malloc(sizeof *d * n);
    uint16_t *out = malloc(sizeof *out * n);
    if (!d || !out) {
        free(d);
        free(out);
        return NULL;
    }
    double sx = w / snap->width, sy = h / snap->height, px = 1 / sx;
    double range = PEEL_LINES_RANGE * sx; /* pixels */
    for (size_t i = 0; i < n; i++)
        d[i] = (float)(range + 1);
    int rx = snap->wrap[0], ry = snap->wrap[1];
    for (int c = 0; c < snap->net.n; c++) {
        const PeelStations *sts = &snap->stations[c];
        for (int k = 0; k + 1 < sts->n; k++) {
            PeelVec2 ma, mb;
            double wa, wb;
            if (!thin_mid(&sts->st[k], px, &ma, &wa) || !thin_mid(&sts->st[k + 1], px, &mb, &wb))
                continue;
            /* a tiled surface's paths run on past its edges (as the mask's) */
            for (int oy = -ry; oy <= ry; oy++)
                for (int ox = -rx; ox <= rx; ox++) {
                    PeelVec2 o = peel_v2(ox * snap->width, oy * snap->height);
                    PeelVec2 a = peel_v2_add(ma, o), b = peel_v2_add(mb, o);
                    segment(d, w, h, peel_v2(a.x * sx, h - a.y * sy), peel_v2(b.x * sx, h - b.y * sy), wa, wb, range);
                }
        }
    }
    for (size_t i = 0; i < n; i++)
        out[i] = (uint16_t)lrint(65535.0 * fmin(d[i] / range, 1));
    free(d);
    return out;
}
