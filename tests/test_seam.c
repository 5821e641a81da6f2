/* A chart's seams (chart.h; docs/model.md, "Seams"): the paint is one
 * film across them, so a crack's adhesion loss crosses them as its
 * relaxation does; and they are found through buckets over the chart and
 * paired through cells on the object, so that a mesh of many seams is
 * not slowed (issue 31). */
#include "support.h"

#include <time.h>

#include "core/rng.h"
#include "shape/chart.h"

/* ---- a box: adhesion crosses its seams ---- */

/* A box's cube face of a point of it (0 -x, 1 +x, 2 -y, 3 +y, 4 -z,
 * 5 +z: the side it lies nearest). */
static int box_face(const double p[3], const double size[3])
{
    int f = 0;
    double best = 1e300;
    for (int k = 0; k < 3; k++)
        for (int hi = 0; hi < 2; hi++) {
            double d = fabs(p[k] - (hi ? size[k] : 0));
            if (d < best)
                best = d, f = 2 * k + hi;
        }
    return f;
}

/* The cube's edges the chart does not join (chart.h: the four upright
 * edges and the front's top and bottom are joined): the top's and the
 * bottom's with the right, the back and the left. */
static int is_seam(int f, int g)
{
    int cap = f == 2 || f == 3 ? g : g == 2 || g == 3 ? f : -1;
    return cap >= 0 && cap != 4 && cap != 2 && cap != 3;
}

/* The detached cells of run r whose crack's nearest point on the object
 * lies on another face, across a seam (*across) or a joined edge
 * (*joined); returns the detached cells. */
static long long loose_across(const Run *r, const double size[3], long long *across, long long *joined)
{
    const PeelGrid *g = r->grid;
    const PeelChart *c = r->def.chart;
    long long loose = 0;
    for (int i = 0; i < g->nx * g->ny; i++) {
        int own = g->owner[i];
        if (g->cells[i].detached != PEEL_CELL_DETACHED || own == PEEL_NO_CRACK || own >= r->snap.net.n)
            continue;
        PeelVec2 m = peel_grid_cell_centre(g, i);
        double p[3], best = 1e300, q[3] = {0, 0, 0};
        peel_chart_point(c, (double[3]){m.x, m.y, 0}, p);
        const PeelCrack *k = &r->snap.net.cracks[own];
        for (int j = 0; j < k->n; j++) {
            double a[3];
            peel_chart_point(c, (double[3]){k->pts[j].x, k->pts[j].y, 0}, a);
            double d = (a[0] - p[0]) * (a[0] - p[0]) + (a[1] - p[1]) * (a[1] - p[1]) + (a[2] - p[2]) * (a[2] - p[2]);
            if (d < best)
                best = d, memcpy(q, a, sizeof q);
        }
        int f = box_face(p, size), o = box_face(q, size);
        loose++;
        if (f != o)
            *(is_seam(f, o) ? across : joined) += 1;
    }
    return loose;
}

Test(seam, a_crack_beside_a_boxs_seam_loosens_the_paint_across_it)
{
    /* the crate's paint with its adhesion low, so that strips are wide:
     * a detached cell whose crack's nearest point on the object lies on
     * the face across a seam came loose across it. Before (adhesion did
     * not cross a seam), none did. */
    const double size[3] = {0.2, 0.2, 0.2};
    long long across = 0, joined = 0, loose = 0;
    for (int seed = 0; seed < 3; seed++) {
        char text[1024];
        snprintf(text, sizeof text,
                 "surfaces = ({ name = \"box\"; shape = { type = \"box\"; size = [0.2, 0.2, 0.2]; }; cell_size = 0.002;"
                 " seed = %d; paint = { stress = 1.0; strength_break = { value = 0.85; noise = { scale = 0.08; amplitude = 0.2; }; };"
                 " relax_dist = 0.03; adhesion = { value = 0.8; noise = { scale = 0.1; amplitude = 0.1; }; }; };"
                 " sim = { max_cracks = 60; }; mask = { width = 64; }; });",
                 seed);
        Run r;
        run_text(text, &r);
        cr_assert(r.def.chart && r.def.chart->n_seams > 0);
        loose += loose_across(&r, size, &across, &joined);
        run_free(&r);
    }
    cr_assert_gt(loose, 1000, "%lld detached cells", loose);
    /* the paint across a seam comes loose as across a joined edge (the
     * chart's line of cells) does: 896 cells against 654 (before: 0
     * against 689) */
    cr_expect_gt(across, 0.5 * joined, "%lld cells came loose across a seam from their crack, %lld across a joined edge, of %lld",
                 across, joined, loose);
}

/* ---- many seams ---- */

/* A flat board in the plane x = 0, n x n quads of 1 cm, each row of quads
 * its own strip of uvs (half a quad apart) and `gap` from the next on the
 * object: every boundary edge's middle has x = 0, and without a gap every
 * edge between two rows is a seam (with one, they are all free borders,
 * as a shutter's slats). */
static void rows_chart(int n, double gap, PeelChart *c)
{
    int nv = (n + 1) * 2 * n, nt = 2 * n * n;
    double *pos = malloc(sizeof *pos * 3 * (size_t)nv), *uv = malloc(sizeof *uv * 2 * (size_t)nv);
    int *tri = malloc(sizeof *tri * 3 * (size_t)nt), t = 0;
    cr_assert(pos && uv && tri);
    for (int j = 0; j < n; j++)
        for (int jj = 0; jj < 2; jj++)
            for (int i = 0; i <= n; i++) {
                int v = (j * 2 + jj) * (n + 1) + i;
                pos[3 * v] = 0, pos[3 * v + 1] = 0.01 * (j + jj) + gap * j, pos[3 * v + 2] = 0.01 * i;
                uv[2 * v] = i, uv[2 * v + 1] = 1.5 * j + jj;
            }
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            int a = j * 2 * (n + 1) + i, b = a + 1, d = a + (n + 1), e = d + 1;
            int q[6] = {a, b, e, a, e, d};
            memcpy(&tri[3 * t], q, sizeof q);
            t += 2;
        }
    PeelError err = {{0}};
    cr_assert_eq(peel_chart_build(nv, pos, uv, NULL, nt, tri, c, &err), 0, "%s", err.msg);
    free(pos), free(uv), free(tri);
}

/* Seconds to build the rows' chart. */
static double rows_seconds(int n, double gap, PeelChart *c)
{
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    rows_chart(n, gap, c);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    return (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
}

Test(seam, many_boundary_edges_of_one_middle_x_are_paired_at_once)
{
    /* 120 rows: 2 x 119 x 120 seams among 29 040 boundary edges, all of
     * one middle x; and 120 slats apart, 29 040 free borders. Compared
     * each with each along x (the old way), the slats' edges took about
     * 0.4 G comparisons (6.0 s here against 0.10 s now); through cells on
     * the object, a few each */
    PeelChart c;
    double s = rows_seconds(120, 0, &c);
    cr_expect_eq(c.n_seams, 2 * 119 * 120, "%d seams", c.n_seams);
    for (int k = 0; k < c.n_seams; k++)
        cr_assert_eq(c.seam_to[2 * c.seam_to[2 * k]], k, "seam %d's partner's partner", k);
    cr_expect_lt(s, 1.0, "the rows' chart took %.2f s", s);
    peel_chart_free(&c);
    s = rows_seconds(120, 0.001, &c);
    cr_expect_eq(c.n_seams, 0, "%d seams between slats apart", c.n_seams);
    cr_expect_lt(s, 1.0, "the slats' chart took %.2f s", s);
    peel_chart_free(&c);
}

Test(seam, the_buckets_find_the_seam_a_scan_of_every_seam_finds)
{
    /* the same answer, to the bit, as the lookup over every seam (the
     * chart without its buckets), for points near and far from seams, on
     * the rows, a box and a sphere (charts whose u wraps round) */
    PeelChart charts[3];
    PeelError err = {{0}};
    rows_chart(30, 0, &charts[0]);
    cr_assert_eq(peel_chart_box((double[3]){0.3, 0.2, 0.25}, &charts[1], &err), 0, "%s", err.msg);
    cr_assert_eq(peel_chart_sphere(0.1, 12, -90, 90, &charts[2], &err), 0, "%s", err.msg);
    PeelRng rng;
    peel_rng_seed(&rng, 7);
    for (int k = 0; k < 3; k++) {
        PeelChart *c = &charts[k], bare = *c;
        cr_assert(c->n_seams > 0 && c->seam_bucket);
        bare.seam_bucket = NULL;
        int found = 0;
        for (int q = 0; q < 20000; q++) {
            PeelVec2 p = peel_v2(peel_rng_unit(&rng) * c->width, peel_rng_unit(&rng) * c->height);
            double a = 2 * M_PI * peel_rng_unit(&rng), tol = (q % 3 + 1) * 0.01 * fmax(c->width, c->height);
            PeelVec2 dir = peel_v2(cos(a), sin(a)), q1, d1, q2, d2;
            int r1 = peel_chart_cross_seam(c, p, dir, tol, &q1, &d1), r2 = peel_chart_cross_seam(&bare, p, dir, tol, &q2, &d2);
            cr_assert_eq(r1, r2, "chart %d, point %d: found %d against %d", k, q, r1, r2);
            if (r1)
                cr_assert(!memcmp(&q1, &q2, sizeof q1) && !memcmp(&d1, &d2, sizeof d1), "chart %d, point %d", k, q);
            found += r1;
        }
        cr_expect_gt(found, 1000, "chart %d: %d of the points near a seam", k, found);
        peel_chart_free(c);
    }
}
