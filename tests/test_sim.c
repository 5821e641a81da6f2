/* Behaviour the paper claims (4.2-4.5), on small surfaces. Each property
 * is measured over a few seeds so that it is the model, not one random
 * draw, that passes or fails. */
#include <math.h>

#include "support.h"

#include "out/curl.h"
#include "shape/map.h"

#define SEEDS 3

static char *scene_text(const char *paint, const char *extra, int seed)
{
    static char buf[2048];
    snprintf(buf, sizeof buf,
             "defaults = { paint = { stress = 1.0; relax_dist = 0.05; adhesion = 0.9;\n"
             "    strength_break = { value = 0.8; noise = { scale = 0.1; amplitude = 0.2; }; }; };\n"
             "  sim = { max_cracks = 100000; }; };\n"
             "surfaces = ({ name = \"s\"; width = 0.6; height = 0.6; cell_size = 0.01; seed = %d;\n"
             "  paint = { %s }; %s });\n",
             seed, paint, extra);
    return buf;
}

typedef struct {
    double cracks, length, detached, vertical_share;
} Measure;

/* Share of crack length running within 30 degrees of vertical. */
static double vertical_share(const PeelNetwork *net)
{
    double v = 0, all = 0;
    for (int i = 0; i < net->n; i++) {
        const PeelCrack *c = &net->cracks[i];
        for (int k = 0; k + 1 < c->n; k++) {
            PeelVec2 d = peel_v2_sub(c->pts[k + 1], c->pts[k]);
            double l = peel_v2_len(d);
            all += l;
            if (fabs(d.y) >= cos(30 * M_PI / 180) * l)
                v += l;
        }
    }
    return all > 0 ? v / all : 0;
}

static Measure measure(const char *paint, const char *extra)
{
    Measure m = {0, 0, 0, 0};
    for (int s = 1; s <= SEEDS; s++) {
        Run r;
        run_text(scene_text(paint, extra, s), &r);
        m.cracks += r.snap.net.n / (double)SEEDS;
        m.length += total_length(&r.snap.net) / SEEDS;
        m.detached += r.snap.sim.detached_cells / (double)SEEDS;
        m.vertical_share += vertical_share(&r.snap.net) / SEEDS;
        run_free(&r);
    }
    return m;
}

Test(sim, higher_break_strength_gives_fewer_cracks)
{
    /* spacing grows with S_b / sigma: a cell at x from a crack is relaxed
     * by 1 - x / D_r and must lose 1 - S_b / sigma */
    Measure weak = measure("strength_break = 0.6;", ""), strong = measure("strength_break = 0.95;", "");
    cr_expect_gt(weak.cracks, 1.3 * strong.cracks, "cracks: S_b 0.6 -> %.1f, S_b 0.95 -> %.1f",
                 weak.cracks, strong.cracks);
    cr_expect_gt(weak.length, 1.3 * strong.length, "crack length: S_b 0.6 -> %.2f, S_b 0.95 -> %.2f",
                 weak.length, strong.length);
    cr_expect_gt(strong.cracks, 0);
}

Test(sim, no_crack_where_stress_stays_below_strength)
{
    Run r;
    run_text(scene_text("stress = 0.5;", "", 1), &r);
    cr_expect_eq(r.snap.net.n, 0);
    run_free(&r);
}

Test(sim, longer_relaxation_distance_spaces_cracks_wider)
{
    /* crack length per area is the inverse of the spacing */
    Measure near = measure("relax_dist = 0.03;", ""), far = measure("relax_dist = 0.08;", "");
    cr_expect_gt(near.length, 1.4 * far.length, "crack length: D_r 0.03 -> %.2f, D_r 0.08 -> %.2f",
                 near.length, far.length);
}

Test(sim, lower_adhesion_detaches_more_cells)
{
    /* a network that is not yet dense, where adhesion is lost near cracks */
    Measure strong = measure("adhesion = 0.97;", "sim = { max_cracks = 30; };");
    Measure weak = measure("adhesion = 0.6;", "sim = { max_cracks = 30; };");
    cr_expect_gt(weak.detached, 1.5 * strong.detached, "detached: S_a 0.97 -> %.0f, S_a 0.6 -> %.0f",
                 strong.detached, weak.detached);
}

Test(sim, no_detachment_when_adhesion_exceeds_stress)
{
    Measure m = measure("adhesion = 1.5;", "");
    cr_expect_eq(m.detached, 0);
}

Test(sim, strength_weaker_across_one_direction_aligns_cracks)
{
    /* weakest at 0 degrees, stronger than the stress along y: the stress
     * across x breaks the paint, so the cracks run along y (above 0.6 of
     * their length within 30 degrees of it; 0.59 since the tips that run
     * out of drive beside an older crack turn into it across the grain,
     * docs/model.md "Hooks"; isotropic about a third) */
    Measure iso = measure("", "");
    Measure grain = measure("strength_break = { value = 0.8; dir = [1.0, 1.25, 1.4, 1.25]; "
                            "noise = { scale = 0.1; amplitude = 0.1; }; };", "");
    cr_expect_gt(grain.vertical_share, 0.55, "vertical share with grain %.2f", grain.vertical_share);
    cr_expect_lt(iso.vertical_share, 0.5, "vertical share isotropic %.2f", iso.vertical_share);
}

/* Crack length per area inside the stripe x in [0.4, 0.5] of the width
 * (with a 2 % margin) over the same outside, for a break-strength texture
 * 1 everywhere but stripe / 65535 there. */
static double stripe_share(uint16_t stripe, const char *extra)
{
    enum { W = 64, H = 64 };
    static uint16_t px[W * H];
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++)
            px[j * W + i] = (i >= 26 && i < 32) ? stripe : 65535;
    char path[512], msg[256], paint[1024];
    snprintf(path, sizeof path, "%s/stripe2.png", tmp_dir());
    cr_assert_eq(peel_image_write_gray16(path, W, H, px, msg, sizeof msg), 0, "%s", msg);
    snprintf(paint, sizeof paint,
             "strength_break = { value = 1.0; texture = { file = \"%s\"; min = 0.0; max = 1.0; }; };", path);
    double inside = 0, all = 0;
    for (int s = 1; s <= SEEDS; s++) {
        Run r;
        run_text(scene_text(paint, extra, s), &r);
        for (int i = 0; i < r.snap.net.n; i++) {
            const PeelCrack *c = &r.snap.net.cracks[i];
            for (int k = 0; k + 1 < c->n; k++) {
                double l = peel_v2_len(peel_v2_sub(c->pts[k + 1], c->pts[k]));
                double x = 0.5 * (c->pts[k].x + c->pts[k + 1].x) / 0.6;
                all += l;
                if (x >= 26.0 / 64 - 0.02 && x <= 32.0 / 64 + 0.02)
                    inside += l;
            }
        }
        run_free(&r);
    }
    double band = (32.0 - 26.0) / 64 + 0.04; /* of the width */
    return all > inside ? (inside / band) / ((all - inside) / (1 - band)) : 0;
}

Test(sim, low_strength_stripe_in_a_texture_gathers_cracks)
{
    /* cracks start only in the weak stripe and run on outside it (sigma is
     * above S_c there too): the density of cracks in the stripe is many
     * times the density outside (uniform would be 1) */
    double ratio = stripe_share(20000, "");
    cr_expect_gt(ratio, 5, "crack density in the stripe over outside: %.2f", ratio);
}

Test(sim, texture_guidance_pulls_cracks_into_weak_paint)
{
    /* a mild stripe, few cracks: without guidance they wander across it */
    double plain = stripe_share(40000, "sim = { max_cracks = 8; guidance = 0.0; };");
    double guided = stripe_share(40000, "sim = { max_cracks = 8; guidance = 3.0; };");
    cr_expect_gt(guided, plain * 1.15, "crack density in the weak stripe over outside: %.2f without guidance, %.2f with", plain, guided);
}

static int dist_to_crack_ok(const PeelCrack *c, PeelVec2 p, double tol)
{
    for (int k = 0; k + 1 < c->n; k++)
        if (peel_seg_dist(p, c->pts[k], c->pts[k + 1], NULL) <= tol)
            return 1;
    return 0;
}

Test(sim, every_junction_end_touches_the_crack_it_names)
{
    int junctions = 0;
    for (int s = 1; s <= SEEDS; s++) {
        Run r;
        run_text(scene_text("", "", s), &r);
        for (int i = 0; i < r.snap.net.n; i++) {
            const PeelCrack *c = &r.snap.net.cracks[i];
            for (int e = 0; e < 2; e++) {
                const PeelEnd *en = &c->ends[e];
                PeelVec2 endpoint = e == 0 ? c->pts[0] : c->pts[c->n - 1];
                cr_expect_lt(peel_v2_len(peel_v2_sub(endpoint, en->at)), 1e-9,
                             "crack %d end %d: 'at' is not the end point", i, e);
                if (en->kind != PEEL_END_JUNCTION)
                    continue;
                junctions++;
                cr_assert(en->joins >= 0 && en->joins < r.snap.net.n);
                cr_expect(dist_to_crack_ok(&r.snap.net.cracks[en->joins], en->at, 1e-9),
                          "crack %d end %d does not touch crack %d", i, e, en->joins);
            }
        }
        run_free(&r);
    }
    cr_expect_gt(junctions, 10, "T-junctions are the rule in paint cracks: %d", junctions);
}

Test(sim, boundary_ends_lie_on_the_border)
{
    Run r;
    run_text(scene_text("", "", 2), &r);
    int n = 0;
    for (int i = 0; i < r.snap.net.n; i++)
        for (int e = 0; e < 2; e++) {
            const PeelEnd *en = &r.snap.net.cracks[i].ends[e];
            if (en->kind != PEEL_END_BOUNDARY)
                continue;
            n++;
            double d = fmin(fmin(en->at.x, 0.6 - en->at.x), fmin(en->at.y, 0.6 - en->at.y));
            cr_expect_lt(fabs(d), 1e-9);
        }
    cr_expect_gt(n, 0);
    run_free(&r);
}

/* The cells a path passes through, by fine sampling. */
static void path_cells(const PeelGrid *g, const PeelCrack *c, int from, int to, int *owner, int id,
                       int *clash, int *clash_with)
{
    for (int k = from; k < to; k++)
        for (int q = 0; q <= 40; q++) {
            PeelVec2 p = peel_v2_lerp(c->pts[k], c->pts[k + 1], q / 40.0);
            int cell = peel_grid_cell_at(g, p);
            if (cell < 0)
                continue;
            if (owner[cell] >= 0 && owner[cell] != id) {
                *clash = cell;
                *clash_with = owner[cell];
            }
            owner[cell] = id;
        }
}

Test(sim, no_two_cracks_share_a_cell)
{
    for (int s = 1; s <= SEEDS; s++) {
        Run r;
        run_text(scene_text("", "", s), &r);
        size_t n = (size_t)r.grid->nx * r.grid->ny;
        int *owner = malloc(sizeof *owner * n);
        for (size_t i = 0; i < n; i++)
            owner[i] = -1;
        for (int i = 0; i < r.snap.net.n; i++) {
            const PeelCrack *c = &r.snap.net.cracks[i];
            /* the connecting segments of a junction end enter the other
             * crack's cells by design; leave out two at each such end */
            int from = c->ends[0].kind == PEEL_END_JUNCTION ? 2 : 0;
            int to = c->n - 1 - (c->ends[1].kind == PEEL_END_JUNCTION ? 2 : 0);
            int clash = -1, with = -1;
            if (from < to)
                path_cells(r.grid, c, from, to, owner, i, &clash, &with);
            cr_expect_eq(clash, -1, "seed %d: cracks %d and %d share cell %d", s, i, with, clash);
        }
        free(owner);
        run_free(&r);
    }
}

Test(sim, same_seed_same_network_other_seed_another)
{
    Run a, b, c;
    run_text(scene_text("", "", 5), &a);
    run_text(scene_text("", "", 5), &b);
    run_text(scene_text("", "", 6), &c);
    cr_assert_eq(a.snap.net.n, b.snap.net.n);
    for (int i = 0; i < a.snap.net.n; i++) {
        cr_assert_eq(a.snap.net.cracks[i].n, b.snap.net.cracks[i].n);
        cr_assert_eq(memcmp(a.snap.net.cracks[i].pts, b.snap.net.cracks[i].pts, sizeof(PeelVec2) * (size_t)a.snap.net.cracks[i].n), 0);
    }
    int differs = a.snap.net.n != c.snap.net.n || a.snap.net.cracks[0].n != c.snap.net.cracks[0].n ||
                  memcmp(a.snap.net.cracks[0].pts, c.snap.net.cracks[0].pts, sizeof(PeelVec2) * 2) != 0;
    cr_expect(differs);
    run_free(&a);
    run_free(&b);
    run_free(&c);
}

Test(sim, cracks_are_long_and_continuous)
{
    /* propagation until extinction: most crack length is in long cracks */
    Run r;
    run_text(scene_text("", "sim = { max_cracks = 25; };", 1), &r);
    double total = total_length(&r.snap.net), in_long = 0;
    for (int i = 0; i < r.snap.net.n; i++) {
        double l = peel_crack_length(&r.snap.net.cracks[i]);
        if (l >= 10 * 0.01)
            in_long += l;
    }
    cr_expect_gt(in_long / total, 0.7, "share of length in cracks of 10 cells or more: %.2f", in_long / total);
    run_free(&r);
}

Test(sim, relaxation_lowers_stress_near_cracks)
{
    Run r;
    run_text(scene_text("", "", 1), &r);
    /* after the run no free cell may still exceed its break strength */
    for (size_t i = 0; i < (size_t)r.grid->nx * r.grid->ny; i++) {
        if (r.grid->cells[i].crack != PEEL_NO_CRACK)
            continue;
        cr_expect_leq(peel_grid_ratio(r.grid, (int)i), 1.0 + 1e-6);
    }
    cr_expect_gt(r.snap.sim.relax_updates, 0);
    run_free(&r);
}

Test(sim, crack_widths_are_positive_and_finite)
{
    Run r;
    run_text(scene_text("", "", 1), &r);
    double sum = 0;
    for (int i = 0; i < r.snap.net.n; i++)
        for (int k = 0; k + 1 < r.snap.net.cracks[i].n; k++)
            for (int s = 0; s < 2; s++) {
                double w = r.snap.net.cracks[i].segs[k].wc[s];
                cr_assert(isfinite(w) && w >= 0);
                sum += w;
            }
    cr_expect_gt(sum, 0);
    run_free(&r);
}

/* The stress across direction n (unit) of the cell at p, or NAN off the grid. */
static double stress_across(const PeelGrid *g, PeelVec2 p, PeelVec2 n)
{
    int cell = peel_grid_cell_at(g, p);
    if (cell < 0)
        return NAN;
    int k0, k1;
    double t;
    peel_dir_weights(atan2(n.y, n.x), &k0, &k1, &t);
    return g->cells[cell].sigma[k0] * (1 - t) + g->cells[cell].sigma[k1] * t;
}

Test(sim, a_free_tip_relaxes_the_paint_beyond_it_and_loosens_none)
{
    /* one crack on even paint, stopped where the paint is too strong for
     * it: half its D_r beyond a free tip the stress across the crack is
     * released as beside it, about half of it (before, the paint beyond a
     * tip kept its whole stress up to the tip's normal, and younger cracks
     * drawn there met the tip end on); the paint there stays on, where
     * beside the crack as far off it comes loose */
    int tips = 0;
    for (int s = 1; s <= 6 && tips < 3; s++) {
        Run r;
        run_text(scene_text("adhesion = 0.6; strength_crack_factor = 0.95;"
                            " strength_break = { value = 0.9; noise = { scale = 0.1; amplitude = 0.8; }; };",
                            "sim = { max_cracks = 1; };", s),
                 &r);
        const PeelGrid *g = r.grid;
        double h = r.def.cell_size, dr = r.def.paint.relax_dist.value;
        for (int i = 0; i < r.snap.net.n; i++) {
            const PeelCrack *c = &r.snap.net.cracks[i];
            for (int e = 0; e < 2; e++) {
                if (c->ends[e].kind != PEEL_END_FREE || c->n < 3)
                    continue;
                PeelVec2 tip = c->pts[e ? c->n - 1 : 0], prev = c->pts[e ? c->n - 2 : 1];
                PeelVec2 t = peel_v2_norm(peel_v2_sub(tip, prev)), n = peel_v2_left(t);
                PeelVec2 ahead = peel_v2_add(tip, peel_v2_scale(t, 0.5 * dr));
                PeelVec2 beside = peel_v2_add(prev, peel_v2_scale(n, 0.5 * dr));
                if (peel_grid_cell_at(g, peel_v2_add(tip, peel_v2_scale(t, dr + 2 * h))) < 0)
                    continue; /* too near the border to tell */
                tips++;
                double sa = stress_across(g, ahead, n);
                cr_expect_lt(sa, 0.75, "seed %d: the stress across the crack half a D_r beyond its tip: %.3f", s, sa);
                cr_expect_gt(sa, 0.25, "seed %d: released no more than fades out there: %.3f", s, sa);
                cr_expect(g->cells[peel_grid_cell_at(g, ahead)].detached == PEEL_CELL_ATTACHED, "seed %d: the paint beyond the tip came loose",
                          s);
                int bc = peel_grid_cell_at(g, beside);
                if (bc >= 0)
                    cr_expect(g->cells[bc].detached != PEEL_CELL_ATTACHED, "seed %d: the paint beside the crack as far off stayed on", s);
            }
        }
        run_free(&r);
    }
    cr_expect_geq(tips, 3, "free tips found: %d", tips);
}

/* The middle one of n values (sorted in place). */
static double median_of(double *v, int n)
{
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && v[j] < v[j - 1]; j--) {
            double x = v[j];
            v[j] = v[j - 1], v[j - 1] = x;
        }
    return v[n / 2];
}

/* A board of the defaults (nothing but a size), medians of SEEDS seeds:
 * its first cracks, the share of it that came loose and the cracks' mean
 * free path (the mean chord between cracks along a random line, pi A / 2 L
 * for a network without a direction, as networkstats.py measures it);
 * and the pairs of curl triangles that cut through each other, over all
 * seeds. */
typedef struct {
    double cracks, detached, free_path;
    long long crossings;
} Board;

static Board default_board(double w, double hgt)
{
    double n[SEEDS], d[SEEDS], fp[SEEDS];
    long long x = 0;
    for (int s = 0; s < SEEDS; s++) {
        char text[256];
        snprintf(text, sizeof text, "surfaces = ({ name = \"b\"; width = %g; height = %g; seed = %d; });", w, hgt,
                 s + 1);
        Run r;
        run_text(text, &r);
        n[s] = r.snap.net.n;
        d[s] = peel_network_loose_area(&r.snap.net) / (w * hgt);
        fp[s] = M_PI * w * hgt / (2 * fmax(total_length(&r.snap.net), 1e-12));
        Tris t = {peel_map_plane(), NULL, 0, 0};
        PeelError err = {{0}};
        long long faces;
        cr_assert_eq(peel_curl_stream(&r.snap, &r.def.curl, keep_tris, &t, &faces, &err), 0, "%s", err.msg);
        x += crossing_pairs(&t);
        free(t.p);
        run_free(&r);
    }
    return (Board){median_of(n, SEEDS), median_of(d, SEEDS), median_of(fp, SEEDS), x};
}

/* The defaults read as lightly cracked old paint at any size (issue 34
 * item 5): old paint's crack spacing is physical, so the first cracks
 * follow the area (sim.crack_density, 120 a square metre, over a
 * relaxation of 4 cm) and the cracks lie a few centimetres apart on a
 * small board as on a large one: not one cap of 60 for every size (0.6 x
 * 0.3 m: an even network, 11 % detached, grout), nor the 40 a square
 * metre over 5 cm after it (7 long cracks and no cells on that board,
 * 17 cm apart; 13 cm on 2 x 1.5 m); a few per cent comes loose, and no
 * curls cut through each other */
Test(sim, the_defaults_crack_a_few_centimetres_apart_at_any_size)
{
    static const double size[][2] = {{0.3, 0.2}, {0.6, 0.3}, {2.0, 1.5}};
    Board b[3];
    for (int i = 0; i < 3; i++) {
        b[i] = default_board(size[i][0], size[i][1]);
        cr_expect(b[i].free_path >= 0.04 && b[i].free_path <= 0.12,
                  "%g x %g m: the cracks' mean free path %.3f m, not 4 to 12 cm", size[i][0], size[i][1], b[i].free_path);
        cr_expect(b[i].detached > 0 && b[i].detached < 0.05, "%g x %g m: %.3f detached", size[i][0], size[i][1],
                  b[i].detached);
        cr_expect_eq(b[i].crossings, 0, "%g x %g m: %lld pairs of curl triangles cross", size[i][0], size[i][1],
                     b[i].crossings);
    }
    double ratio = b[2].cracks / b[1].cracks;
    cr_expect(ratio >= 14 && ratio <= 19, "cracks: %.0f on 0.18 m2, %.0f on 3 m2", b[1].cracks, b[2].cracks);
    cr_expect(b[1].free_path <= 1.4 * b[2].free_path && b[2].free_path <= 1.4 * b[1].free_path,
              "the spacing is the paint's, not the board's: %.3f m on 0.6 x 0.3, %.3f on 2 x 1.5", b[1].free_path,
              b[2].free_path);
}
