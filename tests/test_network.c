/* The crack network as real paint makes it (docs/model.md, "Networks"):
 * no stubs, open T-junctions met at about right angles, closed cells,
 * peeling that grows smoothly as adhesion weakens, and the same network on
 * a finer grid. Measured on the flat panel of tests/scenes/flat.scene (the
 * door's first panel without texture, grain or crack cap), built here from
 * the defaults, medians over three seeds. */
#include <math.h>

#include "support.h"

#define SEEDS 3

/* The flat panel, at cell size h (0.0085 as shipped). */
static PeelSurfaceDef flat(int seed, double h) { return flat_panel(seed, h); }

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    if (n == 0)
        return NAN;
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static double opening(const PeelCrack *c, int seg) { return c->segs[seg].wc[0] + c->segs[seg].wc[1]; }

static double median_opening(const PeelCrack *c)
{
    double *v = malloc(sizeof *v * (size_t)(c->n > 1 ? c->n - 1 : 1));
    for (int i = 0; i + 1 < c->n; i++)
        v[i] = opening(c, i);
    double m = median(v, c->n - 1);
    free(v);
    return m;
}

/* The segment of c nearest p. */
static int nearest_segment(const PeelCrack *c, PeelVec2 p)
{
    int best = 0;
    double bd = 1e300;
    for (int i = 0; i + 1 < c->n; i++) {
        double d = peel_seg_dist(p, c->pts[i], c->pts[i + 1], NULL);
        if (d < bd)
            bd = d, best = i;
    }
    return best;
}

/* The point of c at arc length s back from end e. */
static PeelVec2 back_along(const PeelCrack *c, int e, double s)
{
    for (int k = 0; k + 1 < c->n; k++) {
        int i = e ? c->n - 1 - k : k, j = e ? i - 1 : i + 1;
        double l = peel_v2_len(peel_v2_sub(c->pts[j], c->pts[i]));
        if (l >= s)
            return peel_v2_lerp(c->pts[i], c->pts[j], s / l);
        s -= l;
    }
    return c->pts[e ? 0 : c->n - 1];
}

typedef struct {
    double stubs;          /* share of cracks shorter than 2 cells */
    double approach;       /* share of junctions met within 90 +- 30 deg over the last 2 cells */
    double joining, joined; /* median opening ratios at junctions */
    int junctions, square;  /* junctions, those met within 90 +- 30 deg */
} Net;

/* Every junction of some snapshots: the joining crack's opening at its
 * junction over its median, the met crack's there over its median (NAN
 * where a median is 0), and how many were met within 90 +- 30 degrees
 * over the last two cells. */
typedef struct {
    double *joining, *joined;
    int n, cap, square;
} Junctions;

static void junctions_add(Junctions *j, const PeelSnapshot *s)
{
    double h = s->cell_size;
    for (int i = 0; i < s->net.n; i++) {
        const PeelCrack *c = &s->net.cracks[i];
        for (int e = 0; e < 2; e++) {
            const PeelEnd *en = &c->ends[e];
            if (en->kind != PEEL_END_JUNCTION || en->joins == c->id || c->n < 2)
                continue;
            const PeelCrack *b = &s->net.cracks[en->joins];
            PeelVec2 tip = c->pts[e ? c->n - 1 : 0];
            PeelVec2 approach = peel_v2_norm(peel_v2_sub(tip, back_along(c, e, 2 * h)));
            int bs = nearest_segment(b, en->at);
            PeelVec2 along = peel_v2_norm(peel_v2_sub(b->pts[bs + 1], b->pts[bs]));
            j->square += fabs(peel_v2_dot(approach, along)) <= 0.5; /* within 90 +- 30 */
            if (j->n == j->cap) {
                j->cap = j->cap ? 2 * j->cap : 64;
                j->joining = realloc(j->joining, sizeof(double) * (size_t)j->cap);
                j->joined = realloc(j->joined, sizeof(double) * (size_t)j->cap);
                cr_assert(j->joining && j->joined);
            }
            double mc = median_opening(c), mb = median_opening(b);
            j->joining[j->n] = mc > 0 ? opening(c, e ? c->n - 2 : 0) / mc : NAN;
            j->joined[j->n] = mb > 0 ? opening(b, bs) / mb : NAN;
            j->n++;
        }
    }
}

/* The median of the ratios that are numbers (v is reordered). */
static double median_of_numbers(double *v, int n)
{
    int k = 0;
    for (int i = 0; i < n; i++)
        if (!isnan(v[i]))
            v[k++] = v[i];
    return median(v, k);
}

static void junctions_free(Junctions *j)
{
    free(j->joining);
    free(j->joined);
}

static Net measure(const PeelSnapshot *s)
{
    Net m = {0, 0, 0, 0, 0, 0};
    int stubs = 0, n = s->net.n;
    for (int i = 0; i < n; i++)
        stubs += peel_crack_length(&s->net.cracks[i]) < 2 * s->cell_size;
    Junctions j = {0};
    junctions_add(&j, s);
    m.stubs = n ? (double)stubs / n : 0;
    m.approach = j.n ? (double)j.square / j.n : NAN;
    m.joining = median_of_numbers(j.joining, j.n);
    m.joined = median_of_numbers(j.joined, j.n);
    m.junctions = j.n;
    m.square = j.square;
    junctions_free(&j);
    return m;
}

static void simulate(const PeelSurfaceDef *def, Run *r)
{
    memset(r, 0, sizeof *r);
    run_def(def, r);
}

Test(network, no_stubs_open_junctions_met_at_right_angles)
{
    double stubs[SEEDS], approach[SEEDS], joining[SEEDS], joined[SEEDS];
    for (int s = 0; s < SEEDS; s++) {
        PeelSurfaceDef d = flat(s, 0.0085);
        Run r;
        simulate(&d, &r);
        Net m = measure(&r.snap);
        cr_assert_gt(m.junctions, 20, "seed %d: %d junctions", s, m.junctions);
        stubs[s] = m.stubs, approach[s] = m.approach, joining[s] = m.joining, joined[s] = m.joined;
        run_free(&r);
    }
    double st = median(stubs, SEEDS), ap = median(approach, SEEDS);
    double jg = median(joining, SEEDS), jd = median(joined, SEEDS);
    cr_expect_leq(st, 0.05, "stubs (cracks under 2 cells): %.3f", st);
    cr_expect_geq(ap, 0.85, "junctions met within 90 +- 30 degrees over the last 2 cells: %.3f", ap);
    cr_expect_geq(jg, 0.7, "joining crack's opening at its junction / its median: %.3f", jg);
    cr_expect_geq(jd, 1.0, "met crack's opening there / its median: %.3f", jd);
}

/* A shipped scene, all its surfaces together, with seed added to its
 * seeds (as --seed does): the share of its junctions met within 90 +- 30
 * degrees over the last two cells, and the median opening ratios at them. */
static Net scene_junctions(const char *path, int seed)
{
    Run all;
    load_seeded(path, seed, &all);
    Junctions j = {0};
    for (int i = 0; i < all.scene.n_surfaces; i++) {
        Run r;
        memset(&r, 0, sizeof r);
        run_def(&all.scene.surfaces[i], &r);
        junctions_add(&j, &r.snap);
        run_free(&r);
    }
    peel_scene_clear(&all.scene);
    Net m = {0, j.n ? (double)j.square / j.n : NAN, 0, 0, j.n, j.square};
    m.joining = median_of_numbers(j.joining, j.n);
    m.joined = median_of_numbers(j.joined, j.n);
    junctions_free(&j);
    return m;
}

Test(network, the_shipped_scenes_meet_their_cracks_at_about_right_angles_and_open)
{
    /* a younger crack drawn into the paint beyond an older crack's free
     * tip met the tip end on (junctions within 90 +- 30: door 0.71-0.97,
     * shutters 0.25-0.60 before the tips relaxed the paint beyond them);
     * and a met crack opened only on the side it was met from, so on the
     * shutters its opening there was 0.87-0.99 of its median. The issue asks,
     * medians of 3 seeds: >= 0.85 on the door and the wall, >= 0.7 on the
     * shutters' narrow slats; the joining crack's opening >= 0.7 of its
     * median, the met crack's >= its median */
    static const struct { const char *path; double least; int junctions; } sc[] = {
        {"scenes/door.scene", 0.85, 15}, {"scenes/shutters.scene", 0.7, 3}, {"scenes/wall.scene", 0.85, 10}};
    for (int k = 0; k < 3; k++) {
        double ap[SEEDS], jg[SEEDS], jd[SEEDS];
        for (int s = 0; s < SEEDS; s++) {
            Net m = scene_junctions(sc[k].path, s);
            cr_assert_geq(m.junctions, sc[k].junctions, "%s, seed %d: %d junctions", sc[k].path, s, m.junctions);
            ap[s] = m.approach, jg[s] = m.joining, jd[s] = m.joined;
        }
        double a = median(ap, SEEDS), g = median(jg, SEEDS), d = median(jd, SEEDS);
        cr_expect_geq(a, sc[k].least, "%s: junctions met within 90 +- 30 degrees: median %.3f", sc[k].path, a);
        cr_expect_geq(g, 0.7, "%s: the joining crack's opening at its junction / its median: %.3f", sc[k].path, g);
        cr_expect_geq(d, 1.0 - 1e-9, "%s: the met crack's opening there / its median: %.3f", sc[k].path, d);
    }
}

/* ---- closed cells: the network rasterised, the regions between cracks
 * that touch no border are closed cells ---- */
enum { RW = 700, RH = 900 }; /* a millimetre a pixel */

static void raster_line(uint8_t *px, PeelVec2 a, PeelVec2 b, double sx, double sy)
{
    int n = (int)ceil(fmax(fabs(b.x - a.x) * sx, fabs(b.y - a.y) * sy) * 2) + 1;
    for (int k = 0; k <= n; k++) {
        PeelVec2 p = peel_v2_lerp(a, b, (double)k / n);
        int i = (int)(p.x * sx), j = (int)(p.y * sy);
        for (int dj = 0; dj <= 1; dj++)
            for (int di = 0; di <= 1; di++)
                if (i + di < RW && j + dj < RH)
                    px[(j + dj) * RW + i + di] = 1;
    }
}

/* The regions between s's cracks rasterised over RW x RH: px 1 on a crack,
 * label[q] a pixel's region (-1 on a crack), open[l] 1 for a region that
 * touches the border; the count of regions. */
typedef struct {
    uint8_t *px, *open;
    int *label;
    int n;
} Regions;

static Regions regions_of(const PeelSnapshot *s)
{
    Regions g = {calloc(RW * RH, 1), malloc(RW * RH / 4 + 1), malloc(sizeof(int) * RW * RH), 0};
    int *stack = malloc(sizeof(int) * RW * RH);
    cr_assert(g.px && g.open && g.label && stack, "no memory");
    uint8_t *px = g.px, *open = g.open;
    int *label = g.label;
    double sx = RW / s->width, sy = RH / s->height;
    for (int c = 0; c < s->net.n; c++)
        for (int i = 0; i + 1 < s->net.cracks[c].n; i++)
            raster_line(px, s->net.cracks[c].pts[i], s->net.cracks[c].pts[i + 1], sx, sy);
    /* flood-fill the regions; a region touching the border is open */
    int nl = 0;
    for (int q = 0; q < RW * RH; q++)
        label[q] = -1;
    for (int q = 0; q < RW * RH; q++) {
        if (px[q] || label[q] >= 0)
            continue;
        int sp = 0, l = nl++;
        open[l] = 0;
        stack[sp++] = q;
        label[q] = l;
        while (sp) {
            int v = stack[--sp], x = v % RW, y = v / RW;
            if (x == 0 || y == 0 || x == RW - 1 || y == RH - 1)
                open[l] = 1;
            int nb[4] = {x > 0 ? v - 1 : -1, x < RW - 1 ? v + 1 : -1, y > 0 ? v - RW : -1, y < RH - 1 ? v + RW : -1};
            for (int k = 0; k < 4; k++)
                if (nb[k] >= 0 && !px[nb[k]] && label[nb[k]] < 0)
                    label[nb[k]] = l, stack[sp++] = nb[k];
        }
        cr_assert_lt(nl, RW * RH / 4, "too many regions");
    }
    free(stack);
    g.n = nl;
    return g;
}

static void regions_free(Regions *g)
{
    free(g->px);
    free(g->open);
    free(g->label);
}

/* The crack length with a closed region on at least one side; *total:
 * all of it. */
static double closed_length(const PeelSnapshot *s, double *total)
{
    Regions g = regions_of(s);
    const int *label = g.label;
    const uint8_t *open = g.open;
    double sx = RW / s->width, sy = RH / s->height;
    double closed = 0, all = 0;
    for (int c = 0; c < s->net.n; c++) {
        const PeelCrack *k = &s->net.cracks[c];
        for (int i = 0; i + 1 < k->n; i++) {
            PeelVec2 a = k->pts[i], b = k->pts[i + 1], m = peel_v2_lerp(a, b, 0.5);
            PeelVec2 nrm = peel_v2_left(peel_v2_norm(peel_v2_sub(b, a)));
            double l = peel_v2_len(peel_v2_sub(b, a));
            int side_closed = 0;
            for (int sd = -1; sd <= 1; sd += 2) {
                PeelVec2 p = peel_v2_add(m, peel_v2_scale(nrm, sd * 4.0 / sx)); /* 4 pixels off */
                int x = (int)(p.x * sx), y = (int)(p.y * sy);
                if (x >= 0 && y >= 0 && x < RW && y < RH && label[y * RW + x] >= 0 && !open[label[y * RW + x]])
                    side_closed = 1;
            }
            all += l;
            closed += side_closed ? l : 0;
        }
    }
    regions_free(&g);
    *total = all;
    return closed;
}

/* The largest region between the cracks, as a share of the surface. */
static double largest_region_share(const PeelSnapshot *s)
{
    Regions g = regions_of(s);
    int *area = calloc((size_t)g.n + 1, sizeof *area), big = 0;
    cr_assert(area, "no memory");
    for (int q = 0; q < RW * RH; q++)
        if (g.label[q] >= 0)
            if (++area[g.label[q]] > big)
                big = area[g.label[q]];
    free(area);
    regions_free(&g);
    return (double)big / (RW * RH);
}

/* Share of crack length with a closed region on at least one side. */
static double closed_length_share(const PeelSnapshot *s)
{
    double all, closed = closed_length(s, &all);
    return all > 0 ? closed / all : 0;
}

Test(network, run_to_exhaustion_the_cracks_close_into_cells)
{
    double share[SEEDS];
    for (int s = 0; s < SEEDS; s++) {
        PeelSurfaceDef d = flat(s, 0.0085);
        Run r;
        simulate(&d, &r);
        share[s] = closed_length_share(&r.snap);
        run_free(&r);
    }
    double m = median(share, SEEDS);
    cr_expect_geq(m, 0.7, "share of crack length bounding a closed cell: %.3f", m);
}

/* The door's six panels with seed added to theirs: the share of the crack
 * length bounding a closed cell, and the free ends per junction. */
static void door_cells(int seed, double *closed_share, double *free_per_junction)
{
    Run all;
    load_seeded("scenes/door.scene", seed, &all);
    double closed = 0, total = 0;
    int free_ends = 0, junctions = 0;
    for (int i = 0; i < all.scene.n_surfaces; i++) {
        Run r;
        memset(&r, 0, sizeof r);
        run_def(&all.scene.surfaces[i], &r);
        double t;
        closed += closed_length(&r.snap, &t);
        total += t;
        for (int c = 0; c < r.snap.net.n; c++)
            for (int e = 0; e < 2; e++) {
                free_ends += r.snap.net.cracks[c].ends[e].kind == PEEL_END_FREE;
                junctions += r.snap.net.cracks[c].ends[e].kind == PEEL_END_JUNCTION;
            }
        run_free(&r);
    }
    peel_scene_clear(&all.scene);
    *closed_share = total > 0 ? closed / total : 0;
    *free_per_junction = junctions ? (double)free_ends / junctions : INFINITY;
}

Test(network, the_door_s_cross_cracks_join_its_long_cracks_into_cells)
{
    /* long cracks along the grain that never met: closed share 0.00, 5.0
     * free ends a junction (medians of seeds 0 to 2); with the
     * cross-cracks between them (the second generation, docs/model.md
     * "Cross-cracks") 0.38 and 0.50; with the tips that run out of drive
     * beside an older crack turned into it ("Hooks") 0.53 and 0.23. Real
     * craquelure on an oak panel: 0.74-0.84 and 0.3 (the issue asks >= 0.5) */
    double share[SEEDS], fpj[SEEDS];
    for (int s = 0; s < SEEDS; s++)
        door_cells(s, &share[s], &fpj[s]);
    double m = median(share, SEEDS), f = median(fpj, SEEDS);
    cr_expect_geq(m, 0.5, "door: share of crack length bounding a closed cell: median %.3f", m);
    cr_expect_leq(f, 0.3, "door: free ends a junction: median %.3f", f);
}

Test(network, the_walls_cracks_are_one_network_over_the_wall_and_most_stay_stuck)
{
    /* the wall (the paper's Figure 10, wide peels) had 22 first cracks and
     * 8 cross-cracks in its damp patches only: the largest region between
     * its cracks 0.69 of the wall (networkstats), a quarter of it peeling,
     * every crack a lifted slit. A network over the whole wall, most of its
     * cracks stuck, a few peeling (medians of seeds 0 to 2) */
    double big[SEEDS], loose[SEEDS];
    for (int s = 0; s < SEEDS; s++) {
        Run r;
        load_seeded("scenes/wall.scene", s, &r);
        run_def(&r.scene.surfaces[0], &r);
        big[s] = largest_region_share(&r.snap);
        loose[s] = peel_network_loose_area(&r.snap.net) / (r.snap.width * r.snap.height);
        run_free(&r);
    }
    double b = median(big, SEEDS), l = median(loose, SEEDS);
    cr_expect_leq(b, 0.3, "the largest region between the wall's cracks: %.3f of the wall", b);
    cr_expect(l >= 0.03 && l <= 0.15, "the wall's loose paint: %.3f of the wall", l);
}

/* The flat panel with the door's grain (weakest across it, so the cracks
 * run along it), its first generation capped as the door's, and n
 * cross-cracks. */
static PeelSurfaceDef grained(int seed, int n)
{
    PeelSurfaceDef d = flat(seed, 0.012);
    static const double grain[PEEL_DIRS] = {0.8, 0.95, 1.1, 0.95};
    memcpy(d.paint.strength_break.dir, grain, sizeof grain);
    d.paint.strength_crack_factor = 0.95;
    d.sim.max_cracks = 15;
    d.sim.cross_cracks = n;
    d.sim.cross_strength = 0.5;
    cr_assert_eq(peel_surface_def_resolve(&d), 0);
    return d;
}

/* The angle (degrees, 0 to 90) between the lines along a and b. */
static double line_angle(PeelVec2 a, PeelVec2 b)
{
    double c = fabs(peel_v2_dot(peel_v2_norm(a), peel_v2_norm(b)));
    return acos(fmin(1, c)) * 180 / M_PI;
}

Test(network, a_cross_crack_starts_in_a_t_on_an_older_crack_and_closes_cells)
{
    /* the second generation (docs/model.md, "Cross-cracks"): off, the
     * panel's long cracks along the grain close 0 to 0.09 of their length
     * into cells, with 20 cross-cracks 0.29 to 0.31 */
    double share_on[SEEDS], share_off[SEEDS];
    for (int s = 0; s < SEEDS; s++) {
        PeelSurfaceDef off = grained(s, 0), on = grained(s, 20);
        Run a, b;
        simulate(&off, &a);
        simulate(&on, &b);
        int n1 = a.snap.net.n, square = 0, n2 = b.snap.net.n - n1;
        cr_assert_geq(n2, 15, "seed %d: %d cross-cracks of 20", s, n2);
        /* the first generation is the same cracks, end to end */
        for (int c = 0; c < n1; c++) {
            const PeelCrack *x = &a.snap.net.cracks[c], *y = &b.snap.net.cracks[c];
            cr_assert(peel_v2_len(peel_v2_sub(x->pts[0], y->pts[0])) < 1e-12 &&
                          peel_v2_len(peel_v2_sub(x->pts[x->n - 1], y->pts[y->n - 1])) < 1e-12,
                      "seed %d: first crack %d differs", s, c);
        }
        for (int c = n1; c < b.snap.net.n; c++) {
            const PeelCrack *k = &b.snap.net.cracks[c];
            /* it starts joined to an older crack, across it */
            cr_assert_eq(k->ends[0].kind, PEEL_END_JUNCTION, "seed %d: cross-crack %d starts free", s, c);
            cr_assert_lt(k->ends[0].joins, c, "seed %d: cross-crack %d joins a younger crack", s, c);
            const PeelCrack *par = &b.snap.net.cracks[k->ends[0].joins];
            int m = nearest_segment(par, k->ends[0].at);
            PeelVec2 own = peel_v2_sub(back_along(k, 0, 2 * 0.012), k->ends[0].at);
            square += fabs(line_angle(own, peel_v2_sub(par->pts[m + 1], par->pts[m])) - 90) <= 30;
        }
        share_on[s] = closed_length_share(&b.snap), share_off[s] = closed_length_share(&a.snap);
        cr_expect_geq((double)square / n2, 0.85, "seed %d: cross-cracks starting within 90 +- 30 degrees of their parent: %d of %d",
                      s, square, n2);
        cr_expect_geq(share_on[s], share_off[s] + 0.1, "seed %d: closed share %.3f with the cross-cracks, %.3f without", s,
                      share_on[s], share_off[s]);
        run_free(&a);
        run_free(&b);
    }
    double mon = median(share_on, SEEDS), moff = median(share_off, SEEDS);
    cr_expect_geq(mon, moff + 0.25, "closed share: median %.3f with the cross-cracks, %.3f without", mon, moff);
}

Test(network, peeling_grows_smoothly_as_adhesion_weakens)
{
    /* adhesion 1.2, 1.1, ..., 0.4 over the same panel; the detached share is
     * the loose strips' area (stats.json's detached_share). With a loose
     * strip wholly of null size to the release that loosened it, 0.9 -> 0.8
     * added 0.26 - 0.27 (docs/model.md, "Adhesion") */
    for (int s = 0; s < SEEDS; s++) {
        double prev = -1;
        for (int k = 0; k <= 8; k++) {
            PeelSurfaceDef d = flat(s, 0.0085);
            d.paint.adhesion.value = 1.2 - 0.1 * k;
            Run r;
            simulate(&d, &r);
            double share = peel_network_loose_area(&r.snap.net) / (d.width * d.height);
            run_free(&r);
            if (k == 0)
                cr_expect_lt(share, 0.01, "seed %d: adhesion 1.2 above the stress peels %.3f", s, share);
            else {
                cr_expect_geq(share, prev, "seed %d: adhesion %.1f peels less than %.1f", s, d.paint.adhesion.value,
                              d.paint.adhesion.value + 0.1);
                cr_expect_leq(share - prev, 0.25, "seed %d: adhesion %.1f -> %.1f adds %.3f of the surface", s,
                              d.paint.adhesion.value + 0.1, d.paint.adhesion.value, share - prev);
            }
            prev = share;
        }
        cr_expect_gt(prev, 0.5, "seed %d: adhesion 0.4 peels most of the panel (%.3f)", s, prev);
    }
}

typedef struct {
    double length_per_area, long_cracks, opening, detached;
} Scale;

/* Total crack length per area, cracks longer than 5 mm, length-weighted
 * mean opening, detached share. */
static Scale scale_of(const PeelSnapshot *s)
{
    Scale m = {0, 0, 0, peel_network_loose_area(&s->net) / (s->width * s->height)};
    double ol = 0, len = 0;
    for (int c = 0; c < s->net.n; c++) {
        const PeelCrack *k = &s->net.cracks[c];
        double l = peel_crack_length(k);
        len += l;
        m.long_cracks += l > 0.005;
        for (int i = 0; i + 1 < k->n; i++) {
            double sl = peel_v2_len(peel_v2_sub(k->pts[i + 1], k->pts[i]));
            ol += opening(k, i) * sl;
        }
    }
    m.length_per_area = len / (s->width * s->height);
    m.opening = len > 0 ? ol / len : 0;
    return m;
}

Test(network, a_finer_grid_gives_the_same_network)
{
    /* h, h/2 and h/4 (h = 8.5 mm): the grid discretises the paint, so the
     * network converges as it is refined. At h against h/4 the opening was
     * 32 % wider when a march summed only the cells it met first, and there
     * were 25 % fewer cracks when the cells by the crack were released as
     * if they lay on it and cracks were born up to a cell from the border,
     * and 190 % more paint came loose when whole cells detached wherever any
     * of their paint did (docs/model.md, "Networks, measured") */
    double v[3][4][SEEDS];
    for (int f = 0; f < 3; f++)
        for (int s = 0; s < SEEDS; s++) {
            PeelSurfaceDef d = flat(s, 0.0085 / (1 << f));
            Run r;
            simulate(&d, &r);
            Scale m = scale_of(&r.snap);
            v[f][0][s] = m.length_per_area, v[f][1][s] = m.long_cracks, v[f][2][s] = m.opening, v[f][3][s] = m.detached;
            run_free(&r);
        }
    static const char *what[4] = {"crack length per area", "cracks longer than 5 mm", "mean opening", "detached share"};
    for (int q = 0; q < 4; q++) {
        double fine = median(v[2][q], SEEDS);
        for (int f = 0; f < 2; f++) {
            double coarse = median(v[f][q], SEEDS);
            cr_expect_leq(fabs(coarse / fine - 1), 0.15, "%s: %.4g at h/%d, %.4g at h/4", what[q], coarse, 1 << f, fine);
        }
    }
}
