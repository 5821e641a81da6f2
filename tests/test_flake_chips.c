/* The chips a flake breaks into (flake.h, peel_flakes_pieces; docs/model.md,
 * "Flakes"), on the shipped flakes scene: chip sizes in metres whatever
 * the cell, torn outlines, the paint's thickness, lying either side up on
 * the ground (or on each other), scattered wider the higher they fell. */
#include <math.h>
#include <stdlib.h>

#include "model/flake.h"
#include "support.h"

/* scenes/flakes.scene's board, its cell size times k, simulated, and its
 * chips (all of them falling when all_fall). */
typedef struct {
    Run r;
    PeelSurfaceDef def;
    PeelPieces p;
} Chips;

static void chips_of(double k, int all_fall, Chips *c)
{
    memset(c, 0, sizeof *c);
    PeelSceneOptions o = peel_scene_options_default();
    PeelError err = {{0}};
    cr_assert_eq(peel_scene_read("scenes/flakes.scene", &o, &c->r.scene, &err), 0, "%s", err.msg);
    c->def = c->r.scene.surfaces[0];
    c->def.cell_size *= k;
    if (all_fall)
        c->def.flake.fallen = 1;
    cr_assert_eq(peel_surface_def_resolve(&c->def), 0);
    run_def(&c->def, &c->r);
    cr_assert_gt(c->r.snap.flakes.n, 0, "the flakes scene has flakes");
    cr_assert_eq(peel_flakes_pieces(&c->r.snap.flakes, &c->def.flake, c->def.curl.thickness, (uint64_t)c->def.seed,
                                    &c->p),
                 0);
}

static void chips_free(Chips *c)
{
    peel_pieces_free(&c->p);
    run_free(&c->r);
}

static int dbl_cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* the largest distance across the outline */
static double across(const PeelPiece *p)
{
    double d = 0;
    for (int i = 0; i < p->n; i++)
        for (int j = i + 1; j < p->n; j++)
            d = fmax(d, peel_v2_len(peel_v2_sub(p->outline[i], p->outline[j])));
    return d;
}

/* The q-quantile of the chips' sizes across. */
static double size_quantile(const PeelPieces *ps, double q)
{
    double *s = malloc(sizeof *s * (size_t)ps->n);
    cr_assert(s);
    for (int i = 0; i < ps->n; i++)
        s[i] = across(&ps->p[i]);
    qsort(s, (size_t)ps->n, sizeof *s, dbl_cmp);
    double v = s[(int)fmin(ps->n - 1, floor(q * ps->n))];
    free(s);
    return v;
}

Test(chips, are_a_centimetre_or_so_across_on_any_cell_size)
{
    Chips a, b;
    chips_of(1, 1, &a);
    chips_of(2.0 / 3, 1, &b);
    double med = size_quantile(&a.p, 0.5), p95 = size_quantile(&a.p, 0.95), medb = size_quantile(&b.p, 0.5);
    cr_expect_gt(a.p.n, 100, "%d chips", a.p.n);
    cr_expect(med > 0.008 && med < 0.02, "median chip %.4f m across", med);
    cr_expect_lt(p95, 0.035, "95th percentile %.4f m across: chips, not strips", p95);
    cr_expect_lt(size_quantile(&b.p, 0.95), 0.035);
    cr_expect_lt(fabs(medb - med), 0.15 * med, "median %.4f m on a cell of %.4f, %.4f on %.4f", med, a.def.cell_size,
                 medb, b.def.cell_size);
    chips_free(&a);
    chips_free(&b);
}

/* perimeter of the convex hull of p[0..n) (gift wrapping; n small) */
static double hull_perimeter(const PeelVec2 *p, int n)
{
    int start = 0;
    for (int i = 1; i < n; i++)
        if (p[i].x < p[start].x || (p[i].x == p[start].x && p[i].y < p[start].y))
            start = i;
    double len = 0;
    int cur = start;
    for (int guard = 0; guard <= n; guard++) {
        int next = (cur + 1) % n;
        for (int i = 0; i < n; i++)
            if (peel_v2_cross(peel_v2_sub(p[next], p[cur]), peel_v2_sub(p[i], p[cur])) < 0)
                next = i;
        len += peel_v2_len(peel_v2_sub(p[next], p[cur]));
        cur = next;
        if (cur == start)
            break;
    }
    return len;
}

Test(chips, outlines_are_torn_not_the_cells_staircase)
{
    Chips c;
    chips_of(1, 0, &c);
    long long edges = 0, axis = 0;
    int concave = 0;
    double *ratio = malloc(sizeof *ratio * (size_t)c.p.n);
    cr_assert(ratio);
    for (int k = 0; k < c.p.n; k++) {
        const PeelPiece *p = &c.p.p[k];
        double per = 0;
        int dents = 0;
        for (int i = 0; i < p->n; i++) {
            PeelVec2 a = p->outline[(i + p->n - 1) % p->n], b = p->outline[i], d = p->outline[(i + 1) % p->n];
            PeelVec2 e = peel_v2_sub(d, b);
            per += peel_v2_len(e);
            edges++;
            axis += fabs(e.x) < 1e-9 || fabs(e.y) < 1e-9;
            dents += peel_v2_cross(peel_v2_sub(b, a), e) < 0;
        }
        ratio[k] = per / hull_perimeter(p->outline, p->n);
        concave += dents >= 3;
        cr_expect_gt(p->area, 0, "chip %d wound clockwise or empty", k);
    }
    qsort(ratio, (size_t)c.p.n, sizeof *ratio, dbl_cmp);
    cr_expect_lt(axis, edges / 20, "%lld of %lld outline edges along the cells' axes", axis, edges);
    cr_expect_gt(ratio[c.p.n / 2], 1.04, "median perimeter %.3f times its hull's: torn, not smooth", ratio[c.p.n / 2]);
    cr_expect_gt(concave, c.p.n * 3 / 4, "%d of %d chips with three dents or more", concave, c.p.n);
    free(ratio);
    chips_free(&c);
}

/* Vertex i of mesh m of chip p on the ground. */
static void on_ground(const PeelPiece *p, const PeelMesh *m, int i, double w[3])
{
    const double *v = &m->v[3 * i];
    for (int d = 0; d < 3; d++)
        w[d] = p->m[d] * v[0] + p->m[3 + d] * v[1] + p->m[6 + d] * v[2] + p->m[9 + d];
}

/* Where chip p's middle landed (x, z) and its lowest and highest points. */
typedef struct {
    double x, z, low, high, r;
} Landed;

static Landed landed(const PeelPiece *p)
{
    const double *m = p->m;
    Landed l = {m[9] + m[0] * p->at.x + m[3] * p->at.y, m[11] + m[2] * p->at.x + m[5] * p->at.y, INFINITY, -INFINITY, 0};
    const PeelMesh *ms[3] = {&p->paint, &p->under, &p->edge};
    for (int q = 0; q < 3; q++)
        for (int i = 0; i < ms[q]->nv; i++) {
            double w[3];
            on_ground(p, ms[q], i, w);
            l.low = fmin(l.low, w[1]), l.high = fmax(l.high, w[1]);
            cr_expect_lt(w[2], 0, "a chip reaches behind the board's face (z %g)", w[2]);
        }
    for (int q = 0; q < p->n; q++)
        l.r = fmax(l.r, peel_v2_len(peel_v2_sub(p->outline[q], p->at)));
    return l;
}

Test(chips, lie_on_the_ground_or_on_each_other_either_side_up)
{
    Chips c, all;
    chips_of(1, 0, &c);
    chips_of(1, 1, &all);
    double g = c.def.flake.ground;
    cr_expect_lt(g, 0, "the scene sets the ground below the board");
    int up = 0, n = c.p.n, on_others = 0;
    Landed *l = malloc(sizeof *l * (size_t)n);
    cr_assert(l);
    for (int k = 0; k < n; k++) {
        const PeelPiece *p = &c.p.p[k];
        l[k] = landed(p);
        /* its paint faces up when the surface's -z goes up */
        cr_expect_eq(p->paint_up, -p->m[7] > 0, "chip %d: paint_up says %d, its matrix the other", k, p->paint_up);
        up += p->paint_up;
        /* on the ground, or on the highest of the earlier chips it meets:
         * never in one */
        double on = g;
        for (int j = 0; j < k; j++)
            if (hypot(l[k].x - l[j].x, l[k].z - l[j].z) < l[k].r + l[j].r + 0.0005)
                on = fmax(on, l[j].high);
        cr_expect_lt(fabs(l[k].low - on), 1e-9, "chip %d rests at %g, on %g (the ground %g)", k, l[k].low, on, g);
        on_others += on > g;
    }
    cr_expect(up > n * 0.35 && up < n * 0.65, "%d of %d chips paint side up", up, n);
    /* heaped at the foot, many lie on others (before the heap, when a
     * chip that met others moved out until clear: under a quarter); a
     * share lies clear on the ground */
    cr_expect(on_others > n / 4 && on_others < 0.7 * n, "%d of %d chips lie on others", on_others, n);
    /* flake.fallen of them lie there */
    double share = (double)n / all.p.n;
    cr_expect(fabs(share - c.def.flake.fallen) < 0.1, "%.2f of the chips fell, fallen = %.2f", share, c.def.flake.fallen);
    free(l);
    chips_free(&c);
    chips_free(&all);
}

/* The deviation of v[0..n) */
static double deviation(const double *v, int n)
{
    double s = 0, ss = 0;
    for (int i = 0; i < n; i++)
        s += v[i], ss += v[i] * v[i];
    return sqrt(fmax(0, ss / n - (s / n) * (s / n)));
}

Test(chips, scatter_wider_the_higher_they_fell_not_in_clumps_under_the_flakes)
{
    Chips c;
    chips_of(1, 0, &c);
    int n = c.p.n, nl = 0, nh = 0, far = 0;
    double g = c.def.flake.ground, w = c.def.width;
    double *lo = malloc(sizeof *lo * 2 * (size_t)n), *hi = lo + n, fall_hi = 0;
    int bins[12] = {0}, lay[12] = {0};
    cr_assert(lo);
    for (int k = 0; k < n; k++) {
        const PeelPiece *p = &c.p.p[k];
        Landed l = landed(p);
        double fall = p->at.y - g, dx = l.x - p->at.x;
        if (fall < 0.35)
            lo[nl++] = dx;
        else if (fall > 0.55)
            hi[nh++] = dx, fall_hi += fall;
        far += hypot(dx, l.z) > 0.8 * fall + 0.02;
        int b = (int)floor(l.x / w * 12), a = (int)floor(p->at.x / w * 12);
        bins[b < 0 ? 0 : b > 11 ? 11 : b]++;
        lay[a < 0 ? 0 : a > 11 ? 11 : a]++;
    }
    cr_assert(nl > 20 && nh > 20, "%d chips from low down, %d from high up", nl, nh);
    double sl = deviation(lo, nl), sh = deviation(hi, nh);
    fall_hi /= nh;
    /* drifted across by a spread that grows with the fall */
    cr_expect_gt(sh, 0.2 * fall_hi, "the chips from high up drift %.3f m across, falling %.3f m", sh, fall_hi);
    cr_expect_gt(sh, 1.5 * sl, "drift %.3f m from high up, %.3f m from low down", sh, sl);
    /* a few skitter far */
    cr_expect(far > n / 20 && far < n / 4, "%d of %d chips farther than 0.8 of their fall and 2 cm", far, n);
    /* across the board's width in twelfths: where the paint lay it
     * clumps (a twelfth holds none); where it landed the inner twelfths
     * (the outer two also hold what drifted past the board's ends) do not
     * follow it: the heap lies in clumps of its own along the foot
     * (heap_in_clumps_and_gaps_along_the_foot), so the twelfths' counts
     * may differ, but not as the paint above them did (this asked for
     * even twelfths, the emptiest 0.4 of the fullest, before the heap had
     * clumps; chips dropped in front of where they lay were 0.14 of it) */
    int empty_lay = 0;
    for (int b = 0; b < 12; b++)
        empty_lay += lay[b] == 0;
    double tl = 0, sb = 0, slb = 0, sll = 0, sbb = 0;
    for (int b = 1; b < 11; b++)
        tl += lay[b], sb += bins[b], slb += (double)lay[b] * bins[b], sll += (double)lay[b] * lay[b],
            sbb += (double)bins[b] * bins[b];
    double cov = slb / 10 - tl * sb / 100, corr = cov / sqrt((sll / 10 - tl * tl / 100) * (sbb / 10 - sb * sb / 100));
    cr_expect_gt(empty_lay, 0, "the flakes scene's flakes cover every twelfth of the board");
    cr_expect_lt(corr, 0.6, "the chips on the ground follow where the paint lay (correlation %.2f across twelfths)",
                 corr);
    free(lo);
    chips_free(&c);
}

/* The chips heap at the wall's foot and thin out in front of it: most fall
 * close (a flake drops, it does not fly), the density out from the foot
 * falls band by band, a few lie far. */
Test(chips, heap_at_the_foot_and_thin_out_away_from_it)
{
    Chips c;
    chips_of(1, 0, &c);
    int n = c.p.n, near = 0, band[4] = {0};
    /* bands out from the foot, in metres: 0-3, 3-6, 6-12, 12-24 cm */
    static const double edge[5] = {0, 0.03, 0.06, 0.12, 0.24};
    for (int k = 0; k < n; k++) {
        Landed l = landed(&c.p.p[k]);
        double out = -l.z;
        near += out < 0.05;
        /* a heap, not a tower: no higher than its slope (1.4 cm at the
         * foot, 4 mm 5 cm out) */
        cr_expect_lt(l.low - c.def.flake.ground, 0.002 + fmax(0, 0.012 - 0.2 * out) + 1e-9,
                     "chip %d rests %.4f m up, %.3f m out", k, l.low - c.def.flake.ground, out);
        for (int b = 0; b < 4; b++)
            band[b] += out >= edge[b] && out < edge[b + 1];
    }
    cr_expect_gt(near, 0.5 * n, "%d of %d chips within 5 cm of the foot", near, n);
    for (int b = 0; b + 1 < 4; b++) {
        double d0 = band[b] / (edge[b + 1] - edge[b]), d1 = band[b + 1] / (edge[b + 2] - edge[b + 1]);
        cr_expect_gt(d0, 1.3 * d1, "%.0f chips a metre out at %.2f m, %.0f at %.2f m: not thinning out", d0, edge[b],
                     d1, edge[b + 1]);
    }
    cr_expect_gt(band[3], 0, "none lie farther than 12 cm");
    chips_free(&c);
}

/* Each chip a slab of 0.6 to 1.4 of the paint's thickness (one thickness
 * for every chip read as punched from one sheet), and no slab of one
 * thickness either: across a chip it varies by a tenth or more (the
 * paint's runs and brush ridges; every chip one even slab, before); its
 * broken edge all round, as high as the faces stand apart there. */
Test(chips, have_the_paint_s_thickness_varied_and_a_broken_edge)
{
    Chips c;
    chips_of(1, 0, &c);
    double t = c.def.curl.thickness;
    cr_assert_gt(t, 0);
    double *tk = malloc(sizeof *tk * (size_t)c.p.n);
    cr_assert(tk);
    int uneven = 0;
    for (int k = 0; k < c.p.n; k++) {
        const PeelPiece *p = &c.p.p[k];
        cr_assert_eq(p->paint.nv, p->under.nv);
        double lo = INFINITY, hi = 0, sum = 0;
        for (int i = 0; i < p->paint.nv; i++) {
            const double *a = &p->paint.v[3 * i], *b = &p->under.v[3 * i];
            double d = b[2] - a[2];
            cr_expect(a[0] == b[0] && a[1] == b[1], "chip %d: its faces' vertices not over each other", k);
            cr_expect(d > 0.6 * 0.65 * t && d < 1.4 * 1.35 * t, "chip %d %g thick at a vertex, the paint %g", k, d, t);
            lo = fmin(lo, d), hi = fmax(hi, d), sum += d;
            cr_expect_lt(p->paint.n[3 * i + 2], 0, "chip %d: its paint faces the surface's -z", k);
            cr_expect_gt(p->under.n[3 * i + 2], 0);
        }
        tk[k] = sum / p->paint.nv;
        cr_expect(tk[k] > 0.6 * 0.8 * t && tk[k] < 1.4 * 1.2 * t, "chip %d %g thick, the paint %g", k, tk[k], t);
        uneven += hi - lo > 0.1 * tk[k];
        /* the rim: a band all round the outline (the faces' last n
         * vertices), as high as the faces stand apart there */
        cr_expect_eq(p->edge.nf, 2 * p->n);
        cr_assert_eq(p->edge.nv, 2 * p->n);
        for (int i = 0; i < p->n; i++) {
            int f = p->paint.nv - p->n + i;
            cr_expect_lt(fabs(p->edge.v[6 * i + 2] - p->paint.v[3 * f + 2]), 1e-12, "chip %d: its rim off its paint", k);
            cr_expect_lt(fabs(p->edge.v[6 * i + 5] - p->under.v[3 * f + 2]), 1e-12, "chip %d: its rim off its back", k);
        }
    }
    cr_expect_gt(deviation(tk, c.p.n), 0.15 * t, "the chips' thicknesses spread %g, the paint %g",
                 deviation(tk, c.p.n), t);
    cr_expect_gt(uneven, 0.9 * c.p.n, "%d of %d chips of one even thickness", c.p.n - uneven, c.p.n);
    free(tk);
    chips_free(&c);
}

/* A chip's broken edge ragged at two scales: over 60 points round it (36
 * before: straight breaks a millimetre long between them read as cut
 * polygons up close), and between its torn rays it leaves the straight
 * line: the points between two rays stand off the chord between them by
 * over 5 % of its length at most of them, now in, now out. */
Test(chips, edges_are_ragged_between_their_rays)
{
    Chips c;
    chips_of(1, 0, &c);
    long long off = 0, in = 0, out = 0, all = 0;
    for (int k = 0; k < c.p.n; k++) {
        const PeelPiece *p = &c.p.p[k];
        cr_assert_gt(p->n, 60, "chip %d has %d points round it", k, p->n);
        for (int i = 1; i < p->n; i += 2) {
            PeelVec2 a = p->outline[i - 1], b = p->outline[i], d = p->outline[(i + 1) % p->n];
            PeelVec2 e = peel_v2_sub(d, a);
            double l = peel_v2_len(e), h = peel_v2_cross(e, peel_v2_sub(b, a)) / l;
            all++;
            off += fabs(h) > 0.05 * l;
            out += h < -0.05 * l, in += h > 0.05 * l;
        }
    }
    cr_expect_gt(off, all / 2, "%lld of %lld points between two rays on their chord", all - off, all);
    cr_expect(in > off / 5 && out > off / 5, "teeth %lld out, %lld in", out, in);
    chips_free(&c);
}

/* A chip's faces never fold over themselves: seen along the surface's
 * normal, every triangle of its paint face turns one way (clockwise: its
 * paint faces -z), every one of its underside the other, none empty. */
Test(chips, faces_do_not_fold)
{
    Chips c;
    chips_of(1, 0, &c);
    long long folded = 0, all = 0;
    for (int k = 0; k < c.p.n; k++) {
        const PeelPiece *p = &c.p.p[k];
        const PeelMesh *ms[2] = {&p->paint, &p->under};
        for (int q = 0; q < 2; q++)
            for (int f = 0; f < ms[q]->nf; f++) {
                const int *t = &ms[q]->f[3 * f];
                const double *a = &ms[q]->v[3 * t[0]], *b = &ms[q]->v[3 * t[1]], *d = &ms[q]->v[3 * t[2]];
                double cz = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
                all++;
                folded += q == 0 ? cz <= 0 : cz >= 0;
            }
    }
    cr_expect_eq(folded, 0, "%lld of %lld face triangles folded", folded, all);
    chips_free(&c);
}

/* Old chips warp, not only cup round like a dish: the rim's rise over its
 * radius squared goes up and down round a chip that is not curled (a
 * twist), by over a third between its highest and lowest at most chips
 * (every such chip a dish of one curvature, before). */
Test(chips, warp_not_only_cup)
{
    Chips c;
    chips_of(1, 0, &c);
    int warped = 0, n = 0;
    for (int k = 0; k < c.p.n; k++) {
        const PeelPiece *p = &c.p.p[k];
        double lo = INFINITY, hi = 0, z0 = p->under.v[2];
        for (int i = p->under.nv - p->n; i < p->under.nv; i++) {
            const double *v = &p->under.v[3 * i];
            double rho2 = (v[0] - p->at.x) * (v[0] - p->at.x) + (v[1] - p->at.y) * (v[1] - p->at.y);
            lo = fmin(lo, (z0 - v[2]) / rho2), hi = fmax(hi, (z0 - v[2]) / rho2);
        }
        if (hi > 3 * lo) /* curled (some_are_curled_not_only_cupped) */
            continue;
        n++;
        warped += hi > 1.33 * lo;
    }
    cr_assert_gt(n, c.p.n / 2);
    cr_expect_gt(warped, 0.6 * n, "%d of %d chips cupped alike all round", n - warped, n);
    chips_free(&c);
}

/* Most chips cup a little (their rim rising under a tenth of their
 * radius); some curled, their ends rising 15 % of it or more along one
 * way, not all round. */
Test(chips, some_are_curled_not_only_cupped)
{
    Chips c;
    chips_of(1, 0, &c);
    int curled = 0, n = c.p.n;
    for (int k = 0; k < n; k++) {
        const PeelPiece *p = &c.p.p[k];
        /* the underside's middle (vertex 0) and its outline's vertices
         * (the last RAYS): the rise over the radius, its most and least */
        double lo = INFINITY, hi = 0;
        for (int i = p->under.nv - p->n; i < p->under.nv; i++) {
            const double *v = &p->under.v[3 * i];
            double rho = hypot(v[0] - p->at.x, v[1] - p->at.y), rise = (p->under.v[2] - v[2]) / rho;
            lo = fmin(lo, rise), hi = fmax(hi, rise);
        }
        cr_expect_gt(lo, 0, "chip %d: its rim below its middle", k);
        curled += hi > 0.15 && hi > 2 * lo;
    }
    cr_expect(curled > 0.15 * n && curled < 0.35 * n, "%d of %d chips curled", curled, n);
    chips_free(&c);
}

Test(chips, are_the_same_for_a_seed)
{
    Chips c;
    chips_of(1, 0, &c);
    PeelPieces again, other;
    cr_assert_eq(peel_flakes_pieces(&c.r.snap.flakes, &c.def.flake, c.def.curl.thickness, (uint64_t)c.def.seed, &again), 0);
    cr_assert_eq(peel_flakes_pieces(&c.r.snap.flakes, &c.def.flake, c.def.curl.thickness, (uint64_t)c.def.seed + 1, &other),
                 0);
    cr_assert_eq(again.n, c.p.n);
    int same = 1;
    for (int k = 0; k < c.p.n; k++)
        same &= memcmp(again.p[k].m, c.p.p[k].m, sizeof again.p[k].m) == 0 && again.p[k].n == c.p.p[k].n &&
                memcmp(again.p[k].outline, c.p.p[k].outline, sizeof *again.p[k].outline * (size_t)again.p[k].n) == 0;
    cr_expect(same, "the same seed gives other chips");
    cr_expect(other.n != c.p.n || memcmp(other.p[0].m, c.p.p[0].m, sizeof other.p[0].m) != 0,
              "another seed gives the same chips");
    peel_pieces_free(&again);
    peel_pieces_free(&other);
    chips_free(&c);
}

/* The chips' sizes spread (the 90th percentile across over 2.3 times the
 * 10th; 1.8 when every chip was a lattice square's): some broken smaller,
 * some left whole, as the photographs' heaps hold chips of a few
 * millimetres beside ones of two centimetres; and the chips shed crumbs,
 * about one a chip, of 1 to 5 mm, lying in front of the foot among them. */
Test(chips, sizes_spread_and_crumbs_lie_among_them)
{
    Chips c;
    chips_of(1, 0, &c);
    double p10 = size_quantile(&c.p, 0.1), p90 = size_quantile(&c.p, 0.9);
    cr_expect_gt(p90, 2.3 * p10, "chips %.4f to %.4f m across (10th, 90th percentiles): one size", p10, p90);
    int n = c.p.n, nc = c.p.n_crumbs;
    cr_expect(nc > 0.7 * n && nc < 4 * n, "%d crumbs for %d chips", nc, n);
    for (int k = 0; k < nc; k++) {
        const PeelPiece *p = &c.p.crumbs[k];
        double a = across(p);
        cr_expect(a > 0.0004 && a < 0.0055, "crumb %d %.4f m across", k, a);
        Landed l = landed(p);
        cr_expect_lt(l.z, 0, "crumb %d behind the foot", k);
        cr_expect_geq(l.low, c.def.flake.ground - 1e-9, "crumb %d under the ground", k);
    }
    chips_free(&c);
}

/* The heap along the foot is no even band: within 5 cm of the foot, in
 * stretches of 4 cm across the board's inner part, the counts vary (their
 * deviation over their mean above 0.35: clumps and gaps; an even band of
 * chips dropped at random, 0.3). */
Test(chips, heap_in_clumps_and_gaps_along_the_foot)
{
    Chips c;
    chips_of(1, 0, &c);
    enum { B = 25 };
    double bins[B] = {0}, w = c.def.width, x0 = 0.1, x1 = w - 0.1;
    for (int k = 0; k < c.p.n; k++) {
        Landed l = landed(&c.p.p[k]);
        int b = (int)floor((l.x - x0) / (x1 - x0) * B);
        if (-l.z < 0.05 && b >= 0 && b < B)
            bins[b]++;
    }
    double s = 0, ss = 0;
    for (int b = 0; b < B; b++)
        s += bins[b], ss += bins[b] * bins[b];
    double mean = s / B, cv = sqrt(fmax(0, ss / B - mean * mean)) / mean;
    cr_expect_gt(cv, 0.35, "%.0f chips a 4 cm stretch of the foot, varying %.2f of it: an even band", mean, cv);
    chips_free(&c);
}
