/* Hairlines inside the cells (docs/model.md, "Hairlines inside the
 * cells"): on the door a third generation of cracks, from one crack's
 * edge across to the next, subdivides the cells the first two made; they
 * barely open and take no paint with them. */
#include <criterion/criterion.h>
#include <math.h>
#include <stdlib.h>

#include "support.h"

/* A raster of a panel's cracks, PX metres a pixel. */
#define PX 0.0015
typedef struct {
    int nx, ny;
    unsigned char *on; /* 1: a crack passes */
    int *label;        /* the region (cell) of each free pixel, -1 on a crack */
} Raster;

static void draw(Raster *r, const PeelCrack *k)
{
    for (int i = 0; i + 1 < k->n; i++) {
        PeelVec2 a = k->pts[i], b = k->pts[i + 1];
        int steps = 1 + (int)(peel_v2_len(peel_v2_sub(b, a)) / (0.3 * PX));
        for (int t = 0; t <= steps; t++) {
            PeelVec2 q = peel_v2_lerp(a, b, (double)t / steps);
            int x = (int)(q.x / PX), y = (int)(q.y / PX);
            if (x >= 0 && y >= 0 && x < r->nx && y < r->ny)
                r->on[y * r->nx + x] = 1;
        }
    }
}

/* Labels the free pixels' 4-connected regions; returns how many hold at
 * least min_px pixels (the rest are slivers at junctions). */
static int regions(Raster *r, int min_px)
{
    int n = r->nx * r->ny, big = 0, next = 0;
    int *stack = malloc(sizeof *stack * (size_t)n);
    cr_assert_not_null(stack);
    for (int i = 0; i < n; i++)
        r->label[i] = r->on[i] ? -1 : -2;
    for (int i = 0; i < n; i++) {
        if (r->label[i] != -2)
            continue;
        int top = 0, size = 0;
        stack[top++] = i;
        r->label[i] = next;
        while (top) {
            int c = stack[--top], x = c % r->nx, y = c / r->nx;
            size++;
            int nb[4] = {x > 0 ? c - 1 : -1, x + 1 < r->nx ? c + 1 : -1, y > 0 ? c - r->nx : -1,
                         y + 1 < r->ny ? c + r->nx : -1};
            for (int k = 0; k < 4; k++)
                if (nb[k] >= 0 && r->label[nb[k]] == -2)
                    r->label[nb[k]] = next, stack[top++] = nb[k];
        }
        big += size >= min_px;
        next++;
    }
    free(stack);
    return big;
}

typedef struct {
    int cells, cells_fine, split, big_cells, fine, n_first;
    double first_open[512], fine_open_max, fine_open_sum, fine_loose;
    long long detached;
} Cells;

static double mean_open(const PeelCrack *k)
{
    double w = 0, len = 0;
    for (int i = 0; i + 1 < k->n; i++) {
        double l = peel_v2_len(peel_v2_sub(k->pts[i + 1], k->pts[i]));
        w += (k->segs[i].wc[0] + k->segs[i].wc[1]) * l, len += l;
    }
    return len > 0 ? w / len : 0;
}

/* An empty raster of def's surface. */
static Raster raster_of(const PeelSurfaceDef *def)
{
    Raster r = {(int)(def->width / PX), (int)(def->height / PX), NULL, NULL};
    size_t n = (size_t)r.nx * r.ny;
    r.on = calloc(n, 1);
    r.label = malloc(sizeof *r.label * n);
    cr_assert(r.on && r.label);
    return r;
}

static void read_cells(const PeelSnapshot *snap, const PeelSurfaceDef *def, void *acc)
{
    Cells *c = acc;
    Raster r = raster_of(def);
    size_t n = (size_t)r.nx * r.ny;
    c->detached += snap->sim.detached_cells;
    for (int i = 0; i < snap->net.n; i++) {
        const PeelCrack *k = &snap->net.cracks[i];
        if (!k->fine) {
            draw(&r, k);
            if (c->n_first < 512)
                c->first_open[c->n_first++] = mean_open(k);
            continue;
        }
        c->fine++;
        c->fine_open_max = fmax(c->fine_open_max, mean_open(k));
        c->fine_open_sum += mean_open(k);
        for (int j = 0; j + 1 < k->n; j++)
            c->fine_loose += k->segs[j].wa[0] + k->segs[j].wa[1];
    }
    int min_px = (int)(1e-4 / (PX * PX)); /* a square centimetre */
    c->cells += regions(&r, min_px);
    /* which of the first two generations' cells a hairline passes through */
    int *coarse = malloc(sizeof *coarse * n), nl = 0;
    cr_assert_not_null(coarse);
    for (size_t i = 0; i < n; i++) {
        coarse[i] = r.label[i];
        nl = coarse[i] + 1 > nl ? coarse[i] + 1 : nl;
    }
    int *size = calloc((size_t)nl + 1, sizeof *size), *hit = calloc((size_t)nl + 1, sizeof *hit);
    cr_assert(size && hit);
    for (size_t i = 0; i < n; i++)
        if (coarse[i] >= 0)
            size[coarse[i]]++;
    for (int i = 0; i < snap->net.n; i++)
        if (snap->net.cracks[i].fine)
            draw(&r, &snap->net.cracks[i]);
    for (size_t i = 0; i < n; i++)
        if (coarse[i] >= 0 && r.on[i])
            hit[coarse[i]]++;
    /* a cell is split where a hairline crosses it over more than a few pixels */
    int cells_big = 0, split = 0;
    for (int l = 0; l < nl; l++)
        if (size[l] >= 4 * min_px)
            cells_big++, split += hit[l] >= 10;
    c->big_cells += cells_big;
    c->split += split;
    c->cells_fine += regions(&r, min_px);
    free(size);
    free(hit);
    free(coarse);
    free(r.on);
    free(r.label);
}

Test(fine, hairlines_subdivide_the_doors_cells_barely_open_and_loosen_no_paint)
{
    static Cells on, off;
    door_panels(1, 1, read_cells, &on);
    door_panels(1, 0, read_cells, &off);
    cr_assert_gt(on.fine, 60, "only %d hairlines on the door", on.fine);
    cr_assert_eq(off.fine, 0);
    double med = doubles_median(on.first_open, on.n_first);
    double fine_mean = on.fine_open_sum / on.fine;
    cr_log_info("%d hairlines; cells %d -> %d; %d of %d cells of 4 cm^2 split; hairlines open %.4f mm (the widest "
                "%.4f mm), the median crack %.3f mm; detached %lld / %lld",
                on.fine, on.cells, on.cells_fine, on.split, on.big_cells, 1e3 * fine_mean, 1e3 * on.fine_open_max,
                1e3 * med, on.detached, off.detached);
    cr_expect_geq(on.cells_fine, 1.5 * on.cells, "cells %d with the hairlines, %d without", on.cells_fine, on.cells);
    cr_expect_geq(on.split, 0.4 * on.big_cells, "%d of %d cells split by a hairline", on.split, on.big_cells);
    cr_expect_leq(fine_mean, 0.15 * med, "the hairlines open %.4f mm, the median crack %.4f mm", 1e3 * fine_mean,
                  1e3 * med);
    /* the widest of 1500 hairlines (250 a panel) under half the median
     * crack (0.39 of it on the weathered door; 0.35 was the bound at 60 a
     * panel): the tail of many, the mean above is the claim */
    cr_expect_leq(on.fine_open_max, 0.5 * med, "a hairline opens %.4f mm, the median crack %.4f mm",
                  1e3 * on.fine_open_max, 1e3 * med);
    cr_expect_eq(on.fine_loose, 0, "paint loose along the hairlines");
    cr_expect_eq(on.detached, off.detached, "the hairlines detached %lld cells", on.detached - off.detached);
}

/* The cells a surface's whole network makes: how many of a square
 * centimetre or more, and their areas (m^2), for a median. */
typedef struct {
    int surfaces, cells;
    double area[4096];
    int n_area;
    double along[4096]; /* each cell's height over its width (second moments) */
    int n_along;
    int hairlines, free_hairlines; /* hairlines, and those with an end inside a cell */
} Network;

static void read_network(const PeelSnapshot *snap, const PeelSurfaceDef *def, void *acc)
{
    Network *w = acc;
    Raster r = raster_of(def);
    size_t n = (size_t)r.nx * r.ny;
    for (int i = 0; i < snap->net.n; i++) {
        const PeelCrack *k = &snap->net.cracks[i];
        draw(&r, k);
        w->hairlines += k->fine;
        w->free_hairlines += k->fine && (k->ends[0].kind == PEEL_END_FREE || k->ends[1].kind == PEEL_END_FREE);
    }
    int min_px = (int)(1e-4 / (PX * PX)); /* a square centimetre */
    w->cells += regions(&r, min_px);
    w->surfaces++;
    int nl = 0;
    for (size_t i = 0; i < n; i++)
        nl = r.label[i] + 1 > nl ? r.label[i] + 1 : nl;
    /* per region: pixels, sums of x, y, x^2, y^2 */
    double *m = calloc((size_t)nl * 5 + 1, sizeof *m);
    cr_assert_not_null(m);
    for (size_t i = 0; i < n; i++) {
        int l = r.label[i];
        if (l < 0)
            continue;
        double x = (double)(i % r.nx), y = (double)(i / r.nx);
        m[5 * l] += 1, m[5 * l + 1] += x, m[5 * l + 2] += y, m[5 * l + 3] += x * x, m[5 * l + 4] += y * y;
    }
    for (int l = 0; l < nl; l++) {
        double c = m[5 * l];
        if (c < min_px)
            continue;
        double vx = m[5 * l + 3] / c - pow(m[5 * l + 1] / c, 2), vy = m[5 * l + 4] / c - pow(m[5 * l + 2] / c, 2);
        if (w->n_area < 4096)
            w->area[w->n_area++] = c * PX * PX;
        if (w->n_along < 4096 && vx > 0)
            w->along[w->n_along++] = sqrt(vy / vx);
    }
    free(m);
    free(r.on);
    free(r.label);
}

/* The photographs of old paint show hundreds of cells a panel; the first
 * two generations alone left the door some 90 a panel (a median of 40
 * cm^2), the wall 41 (180 cm^2), the plain board 91 (30 cm^2). */
static void expect_cells(const char *path, double hairlines, int per_surface, double median_cm2)
{
    static Network w;
    memset(&w, 0, sizeof w);
    scene_panels(path, 1, hairlines, read_network, &w);
    double per = (double)w.cells / w.surfaces, med = 1e4 * doubles_median(w.area, w.n_area);
    double along = doubles_median(w.along, w.n_along);
    cr_log_info("%s%s: %.0f cells a surface, median %.1f cm^2, height over width %.2f", path,
                hairlines > 0 ? "" : " without hairlines", per, med, along);
    cr_expect_geq(per, per_surface, "%s: %.0f cells a surface", path, per);
    cr_expect_leq(med, median_cm2, "%s: the median cell %.1f cm^2", path, med);
}

Test(fine, the_door_the_wall_and_the_board_have_hundreds_of_small_cells)
{
    expect_cells("scenes/door.scene", 1, 200, 30);
    expect_cells("scenes/wall.scene", 1, 300, 110);
    expect_cells("scenes/plain.scene", 1, 250, 25);
}

/* The q-quantile of v[0..n) (sorted in place). */
static double quantile(double *v, int n, double q)
{
    qsort(v, (size_t)n, sizeof *v, doubles_cmp);
    return n ? v[(int)fmin(n - 1, floor(q * n))] : 0;
}

/* The structure of a network (issue 30): on the door's wood the hairlines
 * follow the grain (sim.fine_grain) and its cells are long along it, not
 * square (height over width 1.03-1.08 a panel before); the cells come in
 * more than one size (the ratio of the 90th to the 10th percentile of
 * their areas 3.5-4.4 a panel before); some hairlines end inside a cell
 * (none of 1500 did: every tip hooked into a crack). The wall's plaster
 * has no direction, but its hairlines gather in its weak patches
 * (sim.fine_contrast): cells of several sizes (the ratio 4.7 before). */
static Network *structure(const char *path)
{
    static Network w;
    memset(&w, 0, sizeof w);
    scene_panels(path, 1, 1, read_network, &w);
    double along = doubles_median(w.along, w.n_along);
    double p10 = quantile(w.area, w.n_area, 0.1), p90 = quantile(w.area, w.n_area, 0.9);
    cr_log_info("%s: %d cells, height over width %.2f, areas p10 %.1f p90 %.1f cm^2 (x %.2f), %d of %d hairlines "
                "end inside a cell",
                path, w.n_area, along, 1e4 * p10, 1e4 * p90, p90 / p10, w.free_hairlines, w.hairlines);
    return &w;
}

Test(fine, the_doors_cells_are_long_along_its_grain_of_several_sizes_and_some_hairlines_end_inside)
{
    Network *w = structure("scenes/door.scene");
    double along = doubles_median(w->along, w->n_along);
    double spread = quantile(w->area, w->n_area, 0.9) / quantile(w->area, w->n_area, 0.1);
    cr_expect_geq(along, 1.35, "the door's cells: height over width %.2f", along);
    cr_expect_geq(spread, 4.6, "the door's cell areas: p90 over p10 %.2f", spread);
    cr_expect_geq(w->free_hairlines, 0.02 * w->hairlines, "%d of %d hairlines end inside a cell", w->free_hairlines,
                  w->hairlines);
    /* and the ends that stop free are no stubs: every hairline runs two
     * cells before it may stop (tests/test_network.c's stubs) */
    cr_expect_leq(w->free_hairlines, 0.3 * w->hairlines, "%d of %d hairlines end free", w->free_hairlines,
                  w->hairlines);
}

Test(fine, the_walls_cells_have_no_direction_but_several_sizes)
{
    Network *w = structure("scenes/wall.scene");
    double along = doubles_median(w->along, w->n_along);
    double spread = quantile(w->area, w->n_area, 0.9) / quantile(w->area, w->n_area, 0.1);
    cr_expect(along > 0.85 && along < 1.2, "the wall's cells: height over width %.2f", along);
    cr_expect_geq(spread, 5.2, "the wall's cell areas: p90 over p10 %.2f", spread);
}
