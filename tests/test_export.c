/* The exports: the maps agree with each other and with the curls. */
#include <math.h>

#include "out/maps.h"
#include "out/raster.h"
#include "shape/map.h"
#include "strip/surface.h"
#include "support.h"

/* Decodes pixel p of a normal map. */
static void normal_at(const uint8_t *n, size_t p, double out[3])
{
    for (int c = 0; c < 3; c++)
        out[c] = n[3 * p + c] / 255.0 * 2 - 1;
}

Test(export, a_tilted_height_gives_the_normal_of_its_slope)
{
    /* a surface 0.2 x 0.1 in 200 x 100 pixels rising along +u, 0 to 1/4 of
     * the full scale: slope (hmax / 4) / 0.2 */
    int w = 200, h = 100;
    double hmax = 0.01;
    uint16_t *z = malloc(sizeof *z * (size_t)w * h);
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++)
            z[(size_t)j * w + i] = (uint16_t)lrint(65535.0 / 4 * i / (w - 1));
    uint8_t *n = peel_export_normal(z, w, h, 0.2, 0.1, hmax);
    cr_assert(n);
    double slope = hmax / 4 / (0.2 * (w - 1) / w), l = sqrt(slope * slope + 1), got[3];
    normal_at(n, (size_t)50 * w + 100, got);
    cr_expect(fabs(got[0] + slope / l) < 0.01, "x %g, not %g", got[0], -slope / l);
    cr_expect(fabs(got[1]) < 0.01, "y %g", got[1]);
    cr_expect(fabs(got[2] - 1 / l) < 0.01, "z %g", got[2]);
    /* rising up the picture (row 0 is the top, +v): the normal leans to -v */
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++)
            z[(size_t)j * w + i] = (uint16_t)lrint(65535.0 / 4 * (h - 1 - j) / (h - 1));
    free(n);
    n = peel_export_normal(z, w, h, 0.2, 0.1, hmax);
    normal_at(n, (size_t)50 * w + 100, got);
    double sy = hmax / 4 / (0.1 * (h - 1) / h);
    cr_expect(fabs(got[1] + sy / sqrt(sy * sy + 1)) < 0.01 && fabs(got[0]) < 0.01, "y %g, x %g", got[1], got[0]);
    free(n);
    free(z);
}

Test(export, the_distance_map_is_the_distance_to_the_nearest_crack)
{
    int w = 100, h = 40;
    uint16_t *m = malloc(sizeof *m * (size_t)w * h);
    for (size_t p = 0; p < (size_t)w * h; p++)
        m[p] = p % (size_t)w == 30 ? 0 : 65535; /* a crack down column 30 */
    /* pixels 1 mm wide, full scale 20 mm */
    uint16_t *d = peel_export_distance(m, w, h, 0.1, 0.02);
    cr_assert(d);
    for (int i = 0; i < w; i++) {
        double want = fmin(fabs(i - 30.0) * 0.001 / 0.02, 1) * 65535;
        cr_expect(fabs(d[(size_t)20 * w + i] - want) <= 1, "column %d: %d, not %g", i, d[(size_t)20 * w + i], want);
    }
    /* and a point: the distance is Euclidean, not along the axes */
    for (size_t p = 0; p < (size_t)w * h; p++)
        m[p] = p == (size_t)20 * w + 50 ? 0 : 65535;
    free(d);
    d = peel_export_distance(m, w, h, 0.1, 0.02);
    double want = sqrt(3.0 * 3 + 4 * 4) * 0.001 / 0.02 * 65535;
    cr_expect(fabs(d[(size_t)23 * w + 54] - want) <= 1, "%d, not %g", d[(size_t)23 * w + 54], want);
    free(d);
    free(m);
}

/* The peeling surface of the maps' checks, through the real pipeline: its
 * run, its curls rastered (how many faces) and its mask. */
static uint16_t *peeling_surface(Run *r, PeelHeightRaster *ras, long long *faces)
{
    run_text("surfaces = ({ width = 0.4; height = 0.3; cell_size = 0.005; seed = 4; "
             "paint = { adhesion = 0.8; }; sim = { max_cracks = 25; }; mask = { width = 320; }; });",
             r);
    const PeelSurfaceDef *d = &r->def;
    PeelError err = {{0}};
    cr_assert_eq(peel_raster_init(ras, d->mask.width, d->mask.height, d->width, d->height, &err), 0);
    cr_assert_eq(peel_curl_stream(&r->snap, &d->curl, peel_raster_add, ras, faces, &err), 0, "%s", err.msg);
    uint16_t *mask = malloc(sizeof *mask * d->mask.width * d->mask.height);
    cr_assert(mask);
    peel_mask_render_rows(&r->snap, &d->mask, mask, 0, d->mask.height);
    return mask;
}

/* A peeling surface through the real pipeline: its curls rastered, its
 * mask, then the maps. */
Test(export, maps_of_a_peeling_surface_agree_with_its_mask_and_curls)
{
    Run r;
    PeelHeightRaster ras;
    long long faces;
    uint16_t *mask = peeling_surface(&r, &ras, &faces);
    const PeelSurfaceDef *d = &r.def;
    int w = d->mask.width, h = d->mask.height;
    cr_assert_gt(faces, 100);
    uint16_t *height = peel_export_height(&ras, mask, &d->curl);
    double hmax = peel_export_height_max(&d->curl);
    uint8_t *normal = peel_export_normal(height, w, h, d->width, d->height, hmax);
    uint16_t *state = peel_export_state(&r.snap, &d->mask, mask);
    cr_assert(height && normal && state);
    long long curled = 0, open = 0, lifted = 0, bad = 0;
    double worst = 0;
    for (int j = 1; j + 1 < h; j++)
        for (int i = 1; i + 1 < w; i++) {
            size_t p = (size_t)j * w + i;
            /* the paint's own level where the mask is paint and no curl is higher */
            if (mask[p] == 65535 && ras.z[p] <= d->curl.thickness)
                bad += abs((int)height[p] - (int)lrint(65535 * d->curl.thickness / hmax)) > 1;
            lifted += ras.z[p] > d->curl.thickness;
            /* the normal is the height's gradient (central differences) */
            double gx = (height[p + 1] - height[p - 1]) * hmax / 65535 / (2 * d->width / w);
            double gy = (height[p - w] - height[p + w]) * hmax / 65535 / (2 * d->height / h);
            double l = sqrt(gx * gx + gy * gy + 1), want[3] = {-gx / l, -gy / l, 1 / l}, got[3];
            normal_at(normal, p, got);
            for (int c = 0; c < 3; c++)
                worst = fmax(worst, fabs(got[c] - want[c]));
            /* the states partition the pixels as the mask does */
            cr_assert(state[p] == 0 || state[p] == 21845 || state[p] == 43690 || state[p] == 65535, "state %d",
                      state[p]);
            if (state[p] == 0)
                bad += mask[p] < 32768;
            else
                bad += mask[p] >= 32768;
            open += state[p] == 21845;
            curled += state[p] == 43690;
        }
    cr_expect_eq(bad, 0);
    cr_expect(worst <= 0.01, "a normal is %g from the height's gradient", worst);
    cr_expect_gt(open, 100, "open crack pixels");
    cr_expect_gt(curled, 100, "pixels under curls");
    cr_expect_gt(lifted, 100, "pixels where a curl rises above the paint");
    free(mask), free(height), free(normal), free(state);
    peel_raster_free(&ras);
    run_free(&r);
}

/* The cover map: a loose sheet lying flat counts as paint, with the pixel
 * its edge crosses; a lifted curl and an opening show the base; an
 * opening's own anti-aliased edge keeps its value. */
Test(export, the_cover_map_counts_a_flat_loose_sheet_as_paint)
{
    int w = 10, h = 1;
    PeelCurlDef curl = {0};
    curl.thickness = 0.0003;
    curl.offset = 0.0002;
    float z[10] = {0, 0, 0.0002f, 0.0002f, 0.00025f, 0.0004f, 0.0009f, 0, 0, 0};
    /* paint, the hinge's pixel (a third paint, its centre off the sheet),
     * the sheet, lifted less than its thickness, half, a thickness and
     * more, the opening, an opening's edge, paint */
    uint16_t mask[10] = {65535, 21845, 0, 0, 0, 0, 0, 0, 32768, 65535};
    PeelHeightRaster r = {z, w, h, 0.01, 0.001, {0, 0}};
    uint16_t *c = peel_export_cover(&r, mask, &curl);
    cr_assert(c);
    cr_expect_eq(c[0], 65535);
    cr_expect_eq(c[1], 65535, "the hinge's pixel %d", c[1]);
    cr_expect_eq(c[2], 65535);
    cr_expect_eq(c[3], 65535);
    cr_expect_eq(c[4], 65535, "lifted a sixth of its thickness: %d", c[4]);
    cr_expect(c[5] > 16384 && c[5] < 49152, "lifted two thirds of its thickness: %d", c[5]);
    cr_expect_eq(c[6], 0, "lifted more than its thickness: %d", c[6]);
    cr_expect_eq(c[7], 0);
    cr_expect_eq(c[8], 32768, "an opening's edge: %d", c[8]);
    cr_expect_eq(c[9], 65535);
    free(c);
}

/* On a peeling surface the cover is the mask with its loose sheets filled:
 * never less paint than the mask, paint where the mask shows the base
 * under flat paint, and the base where it shows (no curl over it, or one
 * lifted more than the paint is thick). */
Test(export, the_cover_of_a_peeling_surface_is_its_mask_without_the_flat_sheets)
{
    Run r;
    PeelHeightRaster ras;
    long long faces;
    uint16_t *mask = peeling_surface(&r, &ras, &faces);
    const PeelSurfaceDef *d = &r.def;
    int w = d->mask.width, h = d->mask.height;
    size_t n = (size_t)w * h;
    uint16_t *cover = peel_export_cover(&ras, mask, &d->curl);
    cr_assert(cover);
    long long less = 0, sheet = 0, open = 0, hidden = 0;
    for (size_t p = 0; p < n; p++) {
        less += cover[p] < mask[p];
        if (mask[p] == 0 && cover[p] == 65535)
            sheet++;
        if (cover[p] == 0) {
            open++;
            hidden += ras.z[p] > 0 && ras.z[p] <= d->curl.offset + d->curl.thickness;
        }
    }
    cr_expect_eq(less, 0, "pixels with less paint than the mask");
    cr_expect_gt(sheet, 100, "base under flat loose paint, counted as paint");
    cr_expect_gt(open, 100, "base that shows");
    cr_expect_eq(hidden, 0, "base under paint lifted less than its thickness, counted as showing");
    free(mask), free(cover);
    peel_raster_free(&ras);
    run_free(&r);
}

/* The crevice map: the signed distance to the cover's edge, one half on
 * the edge, rising into the paint and falling into the base by
 * PEEL_CREVICE_RANGE a half, as far in a narrow crack as its width allows
 * (its middle darker than a wide opening's: nearer the paint). */
Test(export, the_crevice_map_is_the_signed_distance_to_the_covers_edge)
{
    /* 100 pixels of 1 mm: paint 0-49, an opening 50-89, paint, a crack of
     * one pixel at 95, paint */
    int w = 100, h = 1;
    uint16_t cover[100];
    for (int i = 0; i < w; i++)
        cover[i] = (i >= 50 && i < 90) || i == 95 ? 0 : 65535;
    cover[49] = 40000; /* an anti-aliased edge: the side its half says */
    uint16_t *c = peel_export_crevice(cover, w, h, 0.1);
    cr_assert(c);
    double step = 0.5 * 0.001 / PEEL_CREVICE_RANGE * 65535;
    cr_expect(fabs(c[49] - (32767.5 + 0.5 * step)) < 2, "the paint's last pixel %d", c[49]);
    cr_expect(fabs(c[50] - (32767.5 - 0.5 * step)) < 2, "the opening's first pixel %d", c[50]);
    cr_expect(fabs(c[60] - (32767.5 - 10.5 * step)) < 2, "10.5 mm into the opening %d", c[60]);
    cr_expect_eq(c[0], 65535, "49.5 mm from the base: beyond the range");
    cr_expect(fabs(c[30] - (32767.5 + 19.5 * step)) < 2, "19.5 mm into the paint %d", c[30]);
    for (int i = 1; i < 50; i++)
        cr_expect(c[i] <= c[i - 1], "the paint falls towards the edge: %d %d at %d", c[i - 1], c[i], i);
    for (int i = 51; i < 70; i++)
        cr_expect(c[i] < c[i - 1], "the opening falls away from it: %d %d at %d", c[i - 1], c[i], i);
    cr_expect(c[95] < 32768 && c[95] > c[70], "the crack %d, nearer the paint than the opening's middle %d", c[95],
              c[70]);
    cr_expect(c[94] > 32768 && c[96] > 32768, "paint either side of the crack: %d %d", c[94], c[96]);
    free(c);
}

/* The layer map: the cover with every opening no wider than
 * PEEL_LAYER_CLOSE pixels filled (a hairline: the paint layer's height
 * field would dip by each pixel's share of it, beads along the crack),
 * wider openings the cover's own values smoothed by (1 2 1) x (1 2 1) / 16:
 * their middles base, their edges a slope of a pixel or two (it kept the
 * cover's values exactly before the smoothing). */
Test(export, the_layer_map_closes_hairlines_and_keeps_wider_openings)
{
    int w = 64, h = 48;
    uint16_t *cover = malloc(sizeof *cover * (size_t)w * h);
    cr_assert(cover);
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            uint16_t v = 65535;
            if (i == 10 || (i == 11 && j % 3))
                v = j % 2 ? 0 : 20000; /* a hairline 1-2 pixels across, anti-aliased */
            if (abs(i - j - 20) <= 0)
                v = 0; /* a diagonal hairline one pixel across */
            if (i >= 40 && i < 48)
                v = 0; /* an opening 8 pixels across */
            if (i == 39 || i == 48)
                v = 45000; /* its anti-aliased rims */
            cover[(size_t)j * w + i] = v;
        }
    uint16_t *l = peel_export_layer(cover, w, h);
    cr_assert(l);
    for (int j = 0; j < h; j++) {
        cr_expect_eq(l[(size_t)j * w + 10], 65535, "the hairline filled at row %d", j);
        cr_expect_eq(l[(size_t)j * w + 11], 65535, "its second pixel filled at row %d", j);
        /* (the pixel beside the opening's rim takes a share of its slope) */
        if (j + 20 < 38)
            cr_expect_eq(l[(size_t)j * w + j + 20], 65535, "the diagonal hairline filled at row %d", j);
        for (int i = 41; i <= 46; i++)
            cr_expect_eq(l[(size_t)j * w + i], 0, "the opening kept at (%d, %d)", i, j);
        for (int i = 39; i <= 48; i += 9)
            for (int e = 0; e < 2; e++) {
                uint16_t v = l[(size_t)j * w + i + (i == 39 ? e : -e)];
                cr_expect(v > 0 && v < 65535, "its edge a slope at (%d, %d): %d", i, j, v);
            }
        cr_expect_eq(l[(size_t)j * w + 30], 65535, "paint stays paint");
    }
    /* an opening of 3 pixels is wider than a hairline: kept */
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++)
            cover[(size_t)j * w + i] = i >= 20 && i < 23 ? 0 : 65535;
    free(l);
    cr_assert((l = peel_export_layer(cover, w, h)));
    for (int j = 0; j < h; j++) {
        cr_expect_eq(l[(size_t)j * w + 21], 0, "3 pixels across kept at row %d", j);
        cr_expect(l[(size_t)j * w + 20] < 32768 && l[(size_t)j * w + 22] < 32768, "its sides base at row %d", j);
    }
    free(l), free(cover);
}

/* Where the layer map crosses one half along row j (its values linear
 * between the pixels' centres), in pixels from the row's start. */
static double half_crossing(const uint16_t *m, int w, int j)
{
    const uint16_t *r = m + (size_t)j * w;
    for (int i = 1; i < w; i++)
        if (r[i - 1] < 32768 && r[i] >= 32768)
            return i - 1 + (32768.0 - r[i - 1]) / (r[i] - r[i - 1]) + 0.5;
    return -1;
}

/* An opening's straight edge slanting across the pixels, each pixel
 * wholly paint or base (a staircase, as the rough edges' chips step from
 * pixel to pixel): the layer map's edge (where it crosses one half) keeps
 * closer to the straight line than the cover's staircase does, so the
 * paint layer's slope follows the crack, not the pixels (its facets drew
 * black beads along every wide crack up close). */
Test(export, the_layer_maps_edge_follows_a_slanted_crack_not_the_pixels_staircase)
{
    int w = 64, h = 64;
    uint16_t *cover = malloc(sizeof *cover * (size_t)w * h);
    cr_assert(cover);
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++)
            cover[(size_t)j * w + i] = i + 0.5 > 20 + 0.3 * (j - 32) ? 65535 : 0;
    uint16_t *l = peel_export_layer(cover, w, h);
    cr_assert(l);
    double spread[2];
    for (int k = 0; k < 2; k++) {
        double lo = INFINITY, hi = -INFINITY;
        for (int j = 8; j < 56; j++) {
            double d = half_crossing(k ? l : cover, w, j) - (20 + 0.3 * (j - 32));
            lo = fmin(lo, d), hi = fmax(hi, d);
        }
        spread[k] = hi - lo;
    }
    cr_expect_lt(spread[1], 0.65 * spread[0], "the layer's edge strays %.2f pixels from the line, the cover's %.2f",
                 spread[1], spread[0]);
    free(l), free(cover);
}

Test(export, lists_are_parsed_and_bad_names_refused)
{
    int ex;
    char msg[256];
    cr_assert(peel_export_parse("obj,height", &ex, msg, sizeof msg));
    cr_expect_eq(ex, PEEL_EXPORT_OBJ | PEEL_EXPORT_HEIGHT);
    cr_assert(peel_export_parse("all", &ex, msg, sizeof msg));
    cr_expect_eq(ex, 511);
    cr_assert(peel_export_parse("lines", &ex, msg, sizeof msg));
    cr_expect_eq(ex, PEEL_EXPORT_LINES);
    cr_assert(!peel_export_parse("obj,heigth", &ex, msg, sizeof msg));
    cr_expect(strstr(msg, "'heigth' is none of"), "%s", msg);
    cr_assert(!peel_export_parse(",", &ex, msg, sizeof msg));
}

/* The lines map: 0 on every thin crack's middle (within the half pixel
 * diagonal its centre may be off), the distance to the nearest one
 * elsewhere, 65535 beyond PEEL_LINES_RANGE, and nothing of the cracks whose
 * paint curled or broke away (a line down the middle of a peel). */
Test(export, the_lines_map_is_the_distance_to_the_thin_cracks_middles)
{
    Run r;
    run_text("surfaces = ({ width = 0.4; height = 0.3; cell_size = 0.005; seed = 4; paint = { adhesion = 0.8; }; "
             "sim = { max_cracks = 25; cross_cracks = 10; fine_cracks = 30; }; mask = { width = 320; }; });",
             &r);
    int w = r.def.mask.width, h = r.def.mask.height;
    double px = r.def.width / w, range = PEEL_LINES_RANGE / px;
    uint16_t *l = peel_export_lines(&r.snap, w, h);
    cr_assert_not_null(l);
    int thin = 0, wide = 0, off = 0;
    for (int c = 0; c < r.snap.net.n; c++) {
        const PeelStations *sts = &r.snap.stations[c];
        for (int k = 0; k < sts->n; k++) {
            const PeelStation *s = &sts->st[k];
            double open = s->outer[0] + s->outer[1];
            PeelVec2 m = peel_v2_add(s->p, peel_v2_scale(s->n, 0.5 * (s->outer[0] - s->outer[1])));
            int i = (int)(m.x / px), j = (int)(h - m.y / px);
            if (i < 0 || j < 0 || i >= w || j >= h)
                continue;
            double d = l[(size_t)j * w + i] / 65535.0 * range; /* pixels */
            if (open <= PEEL_LINES_OPEN * px && !s->gone[0] && !s->gone[1] && k + 1 < sts->n) {
                thin++;
                off += d > 0.75;
            } else if (open > 8 * px) {
                /* the middle of a wide opening: no line through it, unless a
                 * thin crack passes near (a junction) */
                wide += d >= range - 1e-9;
            }
        }
    }
    cr_log_info("%d thin stations, %d off their line; %d wide middles with no line", thin, off, wide);
    cr_expect_gt(thin, 200, "thin stations %d", thin);
    cr_expect_eq(off, 0, "%d thin stations' pixels read more than 0.75 px from their line", off);
    cr_expect_gt(wide, 20, "no wide opening left without a line down its middle");
    /* the field is a distance: a pixel's neighbours differ by a pixel at most */
    int jumps = 0;
    for (int j = 0; j < h; j++)
        for (int i = 0; i + 1 < w; i++)
            jumps += fabs(l[(size_t)j * w + i] - (double)l[(size_t)j * w + i + 1]) / 65535.0 * range > 1.0001;
    cr_expect_eq(jumps, 0, "%d neighbours differ by more than a pixel", jumps);
    free(l);
    run_free(&r);
}

/* How wide the line of station s is drawn in lines map l (pixels): the
 * run along its normal, both ways from its middle, where the map reads
 * under a pixel. */
static double line_extent(const uint16_t *l, int w, int h, double px, double range, const PeelStation *s)
{
    PeelVec2 m = peel_v2_add(s->p, peel_v2_scale(s->n, 0.5 * (s->outer[0] - s->outer[1])));
    double run = 0;
    for (int side = -1; side <= 1; side += 2)
        for (double t = 0.25; t < 12; t += 0.25) {
            PeelVec2 q = peel_v2_add(m, peel_v2_scale(s->n, side * t * px));
            int i = (int)(q.x / px), j = (int)(h - q.y / px);
            if (i < 0 || j < 0 || i >= w || j >= h || l[(size_t)j * w + i] / 65535.0 * range >= 1)
                break;
            run += 0.25;
        }
    return run;
}

/* The line's weight (issue 30): the old, open cracks of the first two
 * generations draw wider lines than the closed hairlines of the third, as
 * the main cracks of old paint are darker and wider than the young ones
 * (before, every thin crack was one even line: the ratio below was 1). */
Test(export, the_open_cracks_lines_are_wider_than_the_hairlines)
{
    Run r;
    run_text("surfaces = ({ width = 0.4; height = 0.3; cell_size = 0.005; seed = 4; paint = { adhesion = 0.8; }; "
             "sim = { max_cracks = 25; cross_cracks = 10; fine_cracks = 60; }; mask = { width = 640; }; });",
             &r);
    int w = r.def.mask.width, h = r.def.mask.height;
    double px = r.def.width / w, range = PEEL_LINES_RANGE / px;
    uint16_t *l = peel_export_lines(&r.snap, w, h);
    cr_assert_not_null(l);
    static double open_run[100000], hair_run[100000];
    int n_open = 0, n_hair = 0;
    for (int c = 0; c < r.snap.net.n; c++) {
        const PeelStations *sts = &r.snap.stations[c];
        for (int k = 0; k + 1 < sts->n; k++) {
            const PeelStation *s = &sts->st[k];
            double open = s->outer[0] + s->outer[1];
            if (open > PEEL_LINES_OPEN * px || s->gone[0] || s->gone[1])
                continue;
            if (r.snap.net.cracks[c].fine && n_hair < 100000)
                hair_run[n_hair++] = line_extent(l, w, h, px, range, s);
            else if (!r.snap.net.cracks[c].fine && open >= 0.6e-3 && n_open < 100000)
                open_run[n_open++] = line_extent(l, w, h, px, range, s);
        }
    }
    double mo = doubles_median(open_run, n_open), mh = doubles_median(hair_run, n_hair);
    cr_log_info("%d stations of open cracks, lines %.2f px wide; %d of hairlines, %.2f px", n_open, mo, n_hair, mh);
    cr_assert_gt(n_open, 100, "%d stations of open thin cracks", n_open);
    cr_assert_gt(n_hair, 100, "%d stations of hairlines", n_hair);
    cr_expect_geq(mo, 1.5 * mh, "open cracks' lines %.2f px wide, hairlines' %.2f px", mo, mh);
    free(l);
    run_free(&r);
}

/* Mean |a - b| of two lines of n pixels, stride apart. */
static double line_diff(const uint16_t *a, const uint16_t *b, int n, int stride)
{
    double s = 0;
    for (int i = 0; i < n; i++)
        s += abs((int)a[(size_t)i * stride] - (int)b[(size_t)i * stride]);
    return s / n / 65535.0;
}

/* How the last column meets the first, against the neighbouring columns
 * inside: the 95th percentile of their differences. */
typedef struct {
    double edge_col, p95_col;
} Seam;

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static Seam seam_of(const uint16_t *px, int w, int h)
{
    Seam s;
    double *d = malloc(sizeof *d * (size_t)w);
    for (int i = 0; i + 1 < w; i++)
        d[i] = line_diff(px + i, px + i + 1, h, w);
    qsort(d, (size_t)w - 1, sizeof *d, cmp_d);
    s.p95_col = d[(int)(0.95 * (w - 2))];
    s.edge_col = line_diff(px, px + w - 1, h, w);
    free(d);
    return s;
}

/* How features run on across the last column into the first (the last row
 * into the first): of the pixel pairs across the seam where either is a
 * feature (off the picture's commonest value: base in a mask, a raised
 * curl in a height map), the share where both are; against the same for
 * neighbouring columns (rows) inside, the least of them. A mean difference
 * could not tell a seam from a feature's edge that happens to run along
 * the border (one of every twenty surfaces over the 95th percentile). */
typedef struct {
    double edge_col, min_col, edge_row, min_row;
} Onward;

static double onward_line(const uint16_t *a, const uint16_t *b, int n, int stride, int bg)
{
    int either = 0, both = 0;
    for (int i = 0; i < n; i++) {
        int fa = abs(a[(size_t)i * stride] - bg) > 655, fb = abs(b[(size_t)i * stride] - bg) > 655;
        either += fa || fb;
        both += fa && fb;
    }
    return either ? (double)both / either : 1;
}

static Onward onward_of(const uint16_t *px, int w, int h)
{
    int *hist = calloc(65536, sizeof *hist), bg = 0;
    for (size_t i = 0; i < (size_t)w * h; i++)
        if (++hist[px[i]] > hist[bg])
            bg = px[i];
    free(hist);
    Onward o = {onward_line(px, px + w - 1, h, w, bg), 1, onward_line(px, px + (size_t)(h - 1) * w, w, 1, bg), 1};
    for (int i = 0; i + 1 < w; i++)
        o.min_col = fmin(o.min_col, onward_line(px + i, px + i + 1, h, w, bg));
    for (int j = 0; j + 1 < h; j++)
        o.min_row = fmin(o.min_row, onward_line(px + (size_t)j * w, px + (size_t)(j + 1) * w, w, 1, bg));
    return o;
}

#define TILE_SCENE(tile)                                                                           \
    "surfaces = ({ width = 0.6; height = 0.4; cell_size = 0.004; seed = %d; " tile                 \
    " paint = { adhesion = 0.9; }; sim = { max_cracks = 80; }; mask = { width = 600; }; });"

/* The mask and height map of a surface, and its network's ends. */
static void tile_maps(const char *fmt, int seed, Run *r, uint16_t **mask, uint16_t **height)
{
    char text[512];
    snprintf(text, sizeof text, fmt, seed);
    run_text(text, r);
    const PeelSurfaceDef *d = &r->def;
    int w = d->mask.width, h = d->mask.height;
    PeelError err = {{0}};
    PeelHeightRaster ras;
    cr_assert_eq(peel_raster_init(&ras, w, h, d->width, d->height, &err), 0);
    ras.wrap[0] = d->wrap[0];
    ras.wrap[1] = d->wrap[1];
    long long faces;
    cr_assert_eq(peel_curl_stream(&r->snap, &d->curl, peel_raster_add, &ras, &faces, &err), 0, "%s", err.msg);
    *mask = malloc(sizeof **mask * (size_t)w * h);
    peel_mask_render_rows(&r->snap, &d->mask, *mask, 0, h);
    *height = peel_export_height(&ras, *mask, &d->curl);
    peel_raster_free(&ras);
}

Test(export, a_tiled_surface_wraps_and_its_mask_and_height_map_tile)
{
    for (int seed = 1; seed <= 3; seed++) {
        Run r, u;
        uint16_t *mask, *height, *umask, *uheight;
        tile_maps(TILE_SCENE("tile = true;"), seed, &r, &mask, &height);
        tile_maps(TILE_SCENE(""), seed, &u, &umask, &uheight);
        int w = r.def.mask.width, h = r.def.mask.height, crossing = 0;
        /* no border: no crack ends at one, and some run on past an edge */
        for (int c = 0; c < r.snap.net.n; c++) {
            const PeelCrack *k = &r.snap.net.cracks[c];
            for (int e = 0; e < 2; e++)
                cr_expect_neq(k->ends[e].kind, PEEL_END_BOUNDARY, "seed %d: crack %d ends at a border", seed, c);
            for (int p = 0; p < k->n; p++)
                crossing += k->pts[p].x < 0 || k->pts[p].x > r.def.width || k->pts[p].y < 0 || k->pts[p].y > r.def.height;
        }
        cr_expect_gt(crossing, 0, "seed %d: no crack crosses an edge", seed);
        Onward m = onward_of(mask, w, h), hm = onward_of(height, w, h), um = onward_of(umask, w, h);
        /* the opposite edges meet as neighbouring columns and rows inside do */
        cr_expect(m.edge_col >= m.min_col && m.edge_row >= m.min_row, "seed %d: mask seam %g / %g (inside %g / %g)",
                  seed, m.edge_col, m.edge_row, m.min_col, m.min_row);
        cr_expect(hm.edge_col >= hm.min_col && hm.edge_row >= hm.min_row,
                  "seed %d: height seam %g / %g (inside %g / %g)", seed, hm.edge_col, hm.edge_row, hm.min_col,
                  hm.min_row);
        /* and the same surface untiled does not: the mask's check can fail
         * (one of its seams is enough) */
        cr_expect(um.edge_col < um.min_col || um.edge_row < um.min_row, "seed %d: untiled seam %g / %g (inside %g / %g)",
                  seed, um.edge_col, um.edge_row, um.min_col, um.min_row);
        free(mask), free(height), free(umask), free(uheight);
        run_free(&r);
        run_free(&u);
    }
}

Test(export, a_cylinder_wraps_round_its_seam_and_its_curls_stay_outside_it)
{
    Run r;
    run_text("surfaces = ({ name = \"pipe\"; shape = { type = \"cylinder\"; radius = 0.05; height = 0.4; };"
             " cell_size = 0.003; seed = 7; paint = { adhesion = 0.85; relax_dist = 0.03;"
             " strength_break = { value = 0.85; noise = { scale = 0.08; amplitude = 0.2; }; }; };"
             " sim = { max_cracks = 60; }; mask = { width = 600; }; });",
             &r);
    const PeelSurfaceDef *d = &r.def;
    cr_assert_eq(d->shape, PEEL_SHAPE_CYLINDER);
    cr_expect(fabs(d->width - 2 * M_PI * 0.05) < 1e-12, "width %g", d->width);
    /* a whole number of cells round */
    double n = d->width / d->cell_size;
    cr_expect(fabs(n - floor(n + 0.5)) < 1e-9, "%g cells round", n);
    cr_expect(d->wrap[0] && !d->wrap[1]);
    /* cracks cross the seam (their path runs on past u = 0 or 2 pi r), and
     * still end at the top and bottom borders */
    int crossing = 0, border = 0;
    for (int c = 0; c < r.snap.net.n; c++) {
        const PeelCrack *k = &r.snap.net.cracks[c];
        int below = 0, above = 0;
        for (int p = 0; p < k->n; p++)
            below |= k->pts[p].x < 0, above |= k->pts[p].x > d->width;
        crossing += below || above;
        for (int e = 0; e < 2; e++)
            if (k->ends[e].kind == PEEL_END_BOUNDARY) {
                border++;
                double y = k->ends[e].at.y;
                cr_expect(y < 1e-9 || y > d->height - 1e-9, "a crack ends at the seam (v %g)", y);
            }
    }
    cr_expect_gt(crossing, 0, "no crack crosses the seam");
    cr_expect_gt(border, 0, "no crack reaches the top or the bottom");
    /* the mask has no seam round the pipe */
    int w = d->mask.width, h = d->mask.height;
    uint16_t *mask = malloc(sizeof *mask * (size_t)w * h);
    peel_mask_render_rows(&r.snap, &d->mask, mask, 0, h);
    Seam s = seam_of(mask, w, h);
    cr_expect(s.edge_col <= s.p95_col, "seam %g, neighbouring columns up to %g (p95)", s.edge_col, s.p95_col);
    /* nor has its paint: the break strength changes across the seam as
     * between two columns inside (it jumped 14 times as much when the
     * noise did not repeat round) */
    {
        const PeelGrid *g = r.grid;
        double *col = malloc(sizeof *col * (size_t)g->nx);
        for (int i = 0; i < g->nx; i++) {
            col[i] = 0;
            for (int j = 0; j < g->ny; j++)
                col[i] += fabs(g->cells[j * g->nx + i].sb0 - g->cells[j * g->nx + (i + 1) % g->nx].sb0) / g->ny;
        }
        double seam_sb = col[g->nx - 1];
        qsort(col, (size_t)g->nx - 1, sizeof *col, cmp_d);
        cr_expect_leq(seam_sb, col[(int)(0.95 * (g->nx - 2))], "strength across the seam %g, inside up to %g (p95)",
                      seam_sb, col[(int)(0.95 * (g->nx - 2))]);
        free(col);
    }
    /* the curls, wrapped round: none inside the pipe, none far from it */
    PeelError err = {{0}};
    Reach oc = reach_of(peel_map_cylinder(d->radius), 'y');
    long long faces;
    cr_assert_eq(peel_curl_stream(&r.snap, &d->curl, reach_sink, &oc, &faces, &err), 0, "%s", err.msg);
    cr_assert_gt(oc.nv, 100);
    cr_expect(oc.rmin >= d->radius - 1e-9, "a curl vertex %g inside the pipe of radius %g", oc.rmin, d->radius);
    cr_expect(oc.rmax <= d->radius + 2.5 * d->curl.radius + d->curl.offset + d->curl.thickness, "a curl reaches %g", oc.rmax);
    free(mask);
    run_free(&r);
}

Test(export, the_cylinder_map_puts_u_zero_facing_minus_z_and_height_outwards)
{
    PeelMap m = peel_map_cylinder(0.5);
    double p[3], n[3];
    peel_map_point(&m, (double[3]){0, 0.2, 0.1}, p);
    cr_expect(fabs(p[0]) < 1e-12 && fabs(p[1] - 0.2) < 1e-12 && fabs(p[2] + 0.6) < 1e-12, "%g %g %g", p[0], p[1], p[2]);
    /* a quarter round: +x */
    peel_map_point(&m, (double[3]){M_PI * 0.5 / 2, 0, 0}, p);
    cr_expect(fabs(p[0] - 0.5) < 1e-12 && fabs(p[2]) < 1e-12, "%g %g", p[0], p[2]);
    /* the normal of flat paint points out of the pipe */
    peel_map_normal(&m, (double[3]){M_PI * 0.5 / 2, 0, 0}, (double[3]){0, 0, 1}, n);
    cr_expect(fabs(n[0] - 1) < 1e-12 && fabs(n[2]) < 1e-12, "%g %g %g", n[0], n[1], n[2]);
}
