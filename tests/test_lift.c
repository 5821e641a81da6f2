/* Cells let go whole (docs/model.md, "Cells let go whole"): with
 * curl.max_strip a flake's bare patch reaches the crack round it, the
 * paint across that crack lifts its edge, no more than max_strip of it;
 * slivers of paint beside a flake (flake.min_cells) go with it, and take
 * no other sliver with them; a sheet's lift grows with its length
 * (curl.lift_length) and varies from sheet to sheet (curl.lift_vary).
 * Each test also runs the old behaviour (the keys at 0), which fails it. */
#include "hand.h"
#include "model/flake.h"
#include "out/maps.h"

/* A square crack loop, counter-clockwise (its inside on side 0), through
 * the centres of the cells it marks: corners (LX0, LY0), (LX1, LY1). */
#define LX0 0.305
#define LY0 0.105
#define LX1 0.605
#define LY1 0.405
#define WC 0.002

/* How high a curl vertex stands off the surface (z in the surface's frame). */
static double rise_of(const PeelMesh *m, int v) { return m->v[3 * v + 2]; }

static PeelVec2 loop_corner(int k)
{
    static const double x[5] = {LX0, LX1, LX1, LX0, LX0}, y[5] = {LY0, LY0, LY1, LY1, LY0};
    return peel_v2(x[k], y[k]);
}

static PeelVec2 loop_point(int i, const void *ctx)
{
    (void)ctx;
    int k = i / 30;
    return k >= 4 ? loop_corner(4) : peel_v2_lerp(loop_corner(k), loop_corner(k + 1), (i % 30) / 30.0);
}

/* Distance from p to the loop's line (outside, the larger of the two
 * axes' distances: a row at a corner runs out along the bisector), and
 * whether p lies inside it. */
static double loop_distance(PeelVec2 p, int *in)
{
    *in = p.x > LX0 && p.x < LX1 && p.y > LY0 && p.y < LY1;
    double dx = fmax(LX0 - p.x, p.x - LX1), dy = fmax(LY0 - p.y, p.y - LY1);
    if (*in)
        return fmin(fmin(p.x - LX0, LX1 - p.x), fmin(p.y - LY0, LY1 - p.y));
    return fmax(dx, dy);
}

/* The loop as crack 0, its strips wa_in inside and wa_out outside, its
 * cells marked, every cell inside loose; brittle paint, so the inside
 * breaks off; max_strip and min_width as given. */
static void loop(double wa_in, double wa_out, double max_strip)
{
    H.def.curl.thickness = 0;
    H.def.curl.min_width = 0.004;
    H.def.curl.max_strip = max_strip;
    H.def.curl.radius = 0.003;
    H.def.curl.theta = 60;
    H.def.paint.brittleness.value = 0.1;
    H.def.rough.chips = 0; /* the opening WC wide all round */
    hand_add(121, loop_point, NULL, WC, wa_in, PEEL_END_FREE);
    PeelCrack *c = &H.net.cracks[0];
    for (int i = 0; i + 1 < c->n; i++)
        c->segs[i].wa[1] = wa_out;
    for (int i = 0; i + 1 < c->n; i++)
        for (int t = 0; t < 8; t++)
            H.grid->cells[peel_grid_cell_at(H.grid, peel_v2_lerp(c->pts[i], c->pts[i + 1], t / 8.0))].crack = 0;
    for (int cell = 0; cell < H.grid->nx * H.grid->ny; cell++) {
        int in;
        PeelVec2 p = peel_grid_cell_centre(H.grid, cell);
        loop_distance(p, &in);
        if (in && H.grid->cells[cell].crack == PEEL_NO_CRACK)
            H.grid->cells[cell].detached = PEEL_CELL_DETACHED;
    }
    hand_build(1);
}

static void relay(void)
{
    peel_mesh_free(&H.mesh);
    peel_snapshot_free(&H.snap);
    peel_network_free(&H.net);
    peel_network_init(&H.net);
    for (int cell = 0; cell < H.grid->nx * H.grid->ny; cell++)
        H.grid->cells[cell].crack = PEEL_NO_CRACK, H.grid->cells[cell].detached = PEEL_CELL_ATTACHED;
}

/* The mask's pixels: inside the loop farther than wc + 2 pixels from its
 * line that show paint (*paint_in), and the base region's boundary pixels
 * (base with a paint pixel beside it) farther than `within` from the line
 * (*far_edge), of *edge of them. */
static void patch_edges(double within, int *paint_in, int *far_edge, int *edge)
{
    const PeelMaskDef *m = &H.def.mask;
    uint16_t *px = malloc(sizeof *px * (size_t)m->width * m->height);
    cr_assert(px);
    peel_mask_render_rows(&H.snap, m, px, 0, m->height);
    double step = H.def.width / m->width;
    *paint_in = *far_edge = *edge = 0;
    for (int j = 1; j + 1 < m->height; j++)
        for (int i = 1; i + 1 < m->width; i++) {
            PeelVec2 q = peel_v2((i + 0.5) * step, H.def.height - (j + 0.5) * step);
            int in, base = px[(size_t)j * m->width + i] < 32768;
            double d = loop_distance(q, &in);
            if (in && d > WC + 2 * step && !base)
                ++*paint_in;
            if (!base || d > 0.05)
                continue;
            int beside = px[(size_t)j * m->width + i - 1] >= 32768 || px[(size_t)j * m->width + i + 1] >= 32768 ||
                         px[(size_t)(j - 1) * m->width + i] >= 32768 || px[(size_t)(j + 1) * m->width + i] >= 32768;
            if (beside) {
                ++*edge;
                *far_edge += d > within;
            }
        }
    free(px);
}

Test(lift, a_bare_patch_reaches_the_cracks_round_it, .init = hand_setup, .fini = hand_teardown)
{
    H.def.mask.width = 1000; /* 1 mm pixels */
    cr_assert_eq(peel_surface_def_resolve(&H.def), 0);
    /* a loose strip of 3 mm inside: the cells past the crack's own are
     * gone, the crack's cells (5 mm either way of the line) are not */
    int paint0, far0, edge0, paint1, far1, edge1;
    loop(0.003, 0.003, 0);
    cr_assert_eq(H.snap.flakes.n, 1, "the inside broke off");
    patch_edges(H.def.cell_size, &paint0, &far0, &edge0);
    relay();
    loop(0.003, 0.003, 0.003);
    cr_assert_eq(H.snap.flakes.n, 1);
    patch_edges(H.def.cell_size, &paint1, &far1, &edge1);
    cr_log_info("paint inside the loop past its opening: %d px at max_strip 0, %d at 3 mm; the bare patch's edge "
                "%d px (%d over a cell from the crack), %d px (%d)",
                paint0, paint1, edge0, far0, edge1, far1);
    /* before: a band of paint round the inside of the crack, where the
     * strip ended short of the gone cells' half-cell edge */
    cr_expect_gt(paint0, 500, "max_strip 0 left only %d px of paint inside", paint0);
    cr_expect_eq(paint1, 0, "%d px of paint inside the patch", paint1);
    /* the patch is bounded by the crack: its edge within a cell of it */
    cr_expect_gt(edge1, 1000);
    cr_expect_eq(far1, 0, "%d of the patch's edge pixels over a cell from its crack", far1);
}

Test(lift, the_paint_across_from_a_flake_lifts_its_edge_no_wider_than_max_strip, .init = hand_setup,
     .fini = hand_teardown)
{
    /* outside the loop the paint holds right at the crack (wa = wc) */
    loop(0.03, WC, 0);
    int out0 = 0;
    for (int v = 0; v < H.mesh.nv; v++) {
        int in;
        loop_distance(peel_v2(H.mesh.uv[2 * v], H.mesh.uv[2 * v + 1]), &in);
        out0 += !in;
    }
    relay();
    double cap = 0.003;
    loop(0.03, WC, cap);
    int out1 = 0, inside = 0, wide = 0;
    double widest = 0;
    for (int v = 0; v < H.mesh.nv; v++) {
        int in;
        double d = loop_distance(peel_v2(H.mesh.uv[2 * v], H.mesh.uv[2 * v + 1]), &in);
        if (in) {
            inside += d > 1e-3;
            continue;
        }
        out1++;
        widest = fmax(widest, d);
        wide += d > WC + cap + 5e-4;
    }
    cr_log_info("curl vertices outside the flake: %d at max_strip 0, %d at %g mm, reaching %.2f mm from the crack",
                out0, out1, 1e3 * cap, 1e3 * widest);
    cr_expect_eq(out0, 0, "held paint curled (%d vertices) at max_strip 0", out0);
    cr_expect_gt(out1, 200, "the edge across from the flake lifts: %d vertices", out1);
    cr_expect_eq(wide, 0, "%d vertices of paint from over %g mm past the opening", wide, 1e3 * cap);
    cr_expect_eq(inside, 0, "%d vertices of the flake's paint curl", inside);
    /* its sheets rise, a few millimetres at most */
    double top = 0;
    for (int v = 0; v < H.mesh.nv; v++)
        top = fmax(top, rise_of(&H.mesh, v));
    cr_expect_gt(top, 5e-4, "the lifted edge stands %.2f mm", 1e3 * top);
    cr_expect_lt(top, 0.004, "the lifted edge stands %.2f mm", 1e3 * top);
}

/* The raster of cells by hand: crack cells in a ring round (i0..i1,
 * j0..j1), the cells inside it loose when `loose`. */
static void ring(int i0, int j0, int i1, int j1, int loose)
{
    PeelGrid *g = H.grid;
    for (int j = j0 - 1; j <= j1 + 1; j++)
        for (int i = i0 - 1; i <= i1 + 1; i++) {
            PeelCell *c = &g->cells[j * g->nx + i];
            if (i < i0 || i > i1 || j < j0 || j > j1)
                c->crack = 0;
            else if (loose)
                c->detached = PEEL_CELL_DETACHED;
        }
}

static int gone_at(const PeelFlakes *f, int i, int j)
{
    return f->cell[j * f->nx + i] == PEEL_FLAKE_GONE;
}

Test(lift, a_sliver_beside_a_flake_goes_with_it_and_takes_no_other, .init = hand_setup, .fini = hand_teardown)
{
    H.def.paint.brittleness.value = 0.1;
    /* a loose region of 29 x 29 cells; beside it, across its crack, a
     * sliver of 2 cells, held (the loop's crack column 30 its side); and
     * beyond that one, across a crack of its own, another (cells 25, 26),
     * 5 cells from the flake */
    ring(31, 11, 59, 39, 1);
    ring(28, 20, 29, 20, 0);
    ring(25, 20, 26, 20, 0);
    int gone[3][3]; /* min_cells 0, 3, 2: the flake, the near sliver, the far one */
    int mins[3] = {0, 3, 2};
    for (int k = 0; k < 3; k++) {
        H.def.flake.min_cells = mins[k];
        PeelFlakes f;
        PeelError err = {{0}};
        cr_assert_eq(peel_flakes_find(&H.def, H.grid, NULL, &f, &err), 0, "%s", err.msg);
        cr_assert(f.cell);
        gone[k][0] = gone_at(&f, 45, 25);
        gone[k][1] = gone_at(&f, 28, 20) && gone_at(&f, 29, 20);
        gone[k][2] = gone_at(&f, 25, 20) || gone_at(&f, 26, 20);
        if (k == 1)
            cr_expect_eq(f.n, 2, "the flake and the sliver listed: %d", f.n);
        peel_flakes_free(&f);
    }
    for (int k = 0; k < 3; k++)
        cr_expect(gone[k][0], "the loose region broke off (min_cells %d)", mins[k]);
    cr_expect(!gone[0][1], "min_cells 0: the sliver stays");
    cr_expect(gone[1][1], "min_cells 3: the sliver of 2 cells goes with the flake");
    cr_expect(!gone[2][1], "min_cells 2: a sliver of 2 cells is not under it");
    cr_expect(!gone[1][2], "the far sliver goes with no sliver");
}

/* A straight crack along x at y 0.25, stations 1 cm apart, loose strips
 * of 2 cm on side 0 in runs: run r of runs[r] segments from seg[r], none
 * between them (wa = wc); square ends, stiff shells. */
static PeelVec2 line_point(int i, const void *ctx)
{
    (void)ctx;
    return peel_v2(0.05 + 0.01 * i, 0.25);
}

static void runs(const int *from, const int *len, int n, double lift_length, double lift_vary)
{
    H.def.curl.thickness = 0;
    H.def.curl.min_width = 0.01;
    H.def.curl.square = 1;
    H.def.curl.shell = 1;
    H.def.curl.sections = 6;
    H.def.curl.theta = 60;
    H.def.curl.radius = 0.004;
    H.def.curl.taper = 0.02;
    H.def.curl.vary = 0;
    H.def.curl.tear = 0;
    H.def.curl.lift_length = lift_length;
    H.def.curl.lift_vary = lift_vary;
    H.def.curl.vary_scale = 0.04; /* the wavelength of the sheets' rises */
    hand_add(91, line_point, NULL, 0.001, 0.001, PEEL_END_BOUNDARY);
    PeelCrack *c = &H.net.cracks[0];
    for (int r = 0; r < n; r++)
        for (int k = from[r]; k < from[r] + len[r]; k++)
            c->segs[k].wa[0] = 0.021;
    hand_build(1);
}

/* The tallest rise of the curls whose paint lay between x0 and x1, and
 * their extent along x in *len. */
static double sheet_rise(double x0, double x1, double *len)
{
    double top = 0, lo = 1e300, hi = -1e300;
    for (int v = 0; v < H.mesh.nv; v++) {
        double x = H.mesh.uv[2 * v];
        if (x < x0 || x > x1 || H.mesh.uv[2 * v + 1] < 0.25)
            continue;
        top = fmax(top, rise_of(&H.mesh, v));
        lo = fmin(lo, x), hi = fmax(hi, x);
    }
    *len = hi > lo ? hi - lo : 0;
    return top;
}

Test(lift, a_short_sheet_rises_less_than_a_long_one, .init = hand_setup, .fini = hand_teardown)
{
    /* a sheet of 2 segments (stations at 0.15 .. 0.17), one of 30 (0.35 .. 0.65) */
    int from[2] = {10, 30}, len[2] = {2, 30};
    double rs[2][2], ls[2][2];
    for (int k = 0; k < 2; k++) {
        if (k)
            relay();
        runs(from, len, 2, k ? 0.08 : 0, 0);
        rs[k][0] = sheet_rise(0.13, 0.2, &ls[k][0]);
        rs[k][1] = sheet_rise(0.33, 0.68, &ls[k][1]);
    }
    cr_log_info("lift_length 0: a %.1f cm sheet %.2f mm high, a %.1f cm one %.2f mm; 8 cm: %.2f and %.2f mm",
                1e2 * ls[0][0], 1e3 * rs[0][0], 1e2 * ls[0][1], 1e3 * rs[0][1], 1e3 * rs[1][0], 1e3 * rs[1][1]);
    cr_assert_gt(rs[0][1], 1e-3, "the long sheet rises");
    /* before: every sheet the whole theta, the short ones paper tents */
    cr_expect_gt(rs[0][0], 0.8 * rs[0][1], "at lift_length 0 the short sheet stood %.2f mm", 1e3 * rs[0][0]);
    cr_expect_lt(rs[1][0], 0.3 * rs[1][1], "the short sheet stands %.2f mm against %.2f", 1e3 * rs[1][0],
                 1e3 * rs[1][1]);
    cr_expect_gt(rs[1][1], 0.9 * rs[0][1], "the long sheet keeps its lift: %.2f mm", 1e3 * rs[1][1]);
    /* no sheet stands higher than a tenth of its length */
    for (int s = 0; s < 2; s++)
        cr_expect_lt(rs[1][s], 0.1 * ls[1][s], "a %.1f cm sheet %.2f mm high", 1e2 * ls[1][s], 1e3 * rs[1][s]);
    cr_expect_gt(rs[0][0], 0.1 * ls[0][0], "at lift_length 0 the short sheet stood over a tenth of its length");
}

Test(lift, sheets_rise_each_their_own, .init = hand_setup, .fini = hand_teardown)
{
    /* eight sheets of 6 segments, 4 apart */
    int from[8], len[8];
    for (int r = 0; r < 8; r++)
        from[r] = 4 + 10 * r, len[r] = 6;
    double lo[2], hi[2];
    for (int k = 0; k < 2; k++) {
        if (k)
            relay();
        runs(from, len, 8, 0, k ? 0.6 : 0);
        lo[k] = 1e300, hi[k] = 0;
        for (int r = 0; r < 8; r++) {
            double l, x0 = line_point(from[r], NULL).x - 0.002, x1 = line_point(from[r] + len[r], NULL).x + 0.008;
            double h = sheet_rise(x0, x1, &l);
            lo[k] = fmin(lo[k], h), hi[k] = fmax(hi[k], h);
        }
    }
    cr_log_info("the sheets' rises: %.2f .. %.2f mm at lift_vary 0, %.2f .. %.2f at 0.6", 1e3 * lo[0], 1e3 * hi[0],
                1e3 * lo[1], 1e3 * hi[1]);
    cr_assert_gt(lo[0], 1e-3);
    cr_expect_lt(hi[0], 1.05 * lo[0], "at lift_vary 0 equal sheets rise alike");
    cr_expect_gt(hi[1], 1.4 * lo[1], "at 0.6 they differ: %.2f .. %.2f mm", 1e3 * lo[1], 1e3 * hi[1]);
    cr_expect_leq(hi[1], hi[0] * 1.0001, "no sheet rises over theta");
}
