/* Flakes (flake.h): paint that lost its hold everywhere between cracks
 * breaks off; on a region drawn by hand, where the answer is known, and on
 * the simulated flat panel. */
#include <math.h>

#include "out/curl.h"
#include "out/maps.h"
#include "model/flake.h"
#include "strip/surface.h"
#include "support.h"

/* A square crack loop, counter-clockwise, its line through the centres of
 * the cells it marks: corners (X0, Y0) and (X1, Y1), h = 0.01. */
#define X0 0.305
#define Y0 0.105
#define X1 0.605
#define Y1 0.405
#define SIDE (X1 - X0)

static struct {
    PeelSurfaceDef def;
    PeelGrid *grid;
    PeelNetwork net;
    PeelSnapshot snap;
} F;

static void square_setup(void)
{
    memset(&F, 0, sizeof F);
    F.def = peel_surface_def_default();
    snprintf(F.def.name, sizeof F.def.name, "sq");
    F.def.width = 1.0;
    F.def.height = 0.5;
    F.def.cell_size = 0.01;
    F.def.mask.width = 400;
    F.def.merge.levels = 0;
    F.def.rough.amplitude = 0; /* the loop as drawn: a smooth path (as tests/hand.h) */
    F.def.curl = (PeelCurlDef){.theta = 90, .sections = 3, .max_poly = 0.004, .taper = 0.02, .radius = 0.01};
    cr_assert_eq(peel_surface_def_resolve(&F.def), 0);
    PeelError err = {{0}};
    cr_assert_eq(peel_grid_create(&F.def, &F.grid, &err), 0, "%s", err.msg);
    peel_network_init(&F.net);
}

static void square_teardown(void)
{
    peel_snapshot_free(&F.snap);
    peel_network_free(&F.net);
    peel_grid_destroy(F.grid);
}

TestSuite(flake, .init = square_setup, .fini = square_teardown);

static PeelVec2 corner(int k)
{
    static const double x[5] = {X0, X1, X1, X0, X0}, y[5] = {Y0, Y0, Y1, Y1, Y0};
    return peel_v2(x[k], y[k]);
}

/* A crack of n points into F.net, free at both ends, widths wc and wa on
 * every segment side. */
static void add_crack(const PeelVec2 *pts, int n, double wc, double wa)
{
    PeelCrack c;
    memset(&c, 0, sizeof c);
    c.n = n;
    c.pts = malloc(sizeof *c.pts * (size_t)n);
    c.segs = calloc((size_t)n - 1, sizeof *c.segs);
    c.split = calloc((size_t)n, 1);
    memcpy(c.pts, pts, sizeof *pts * (size_t)n);
    for (int i = 0; i + 1 < n; i++)
        for (int s = 0; s < 2; s++)
            c.segs[i].wc[s] = wc, c.segs[i].wa[s] = wa;
    c.ends[0] = (PeelEnd){PEEL_END_FREE, -1, c.pts[0]};
    c.ends[1] = (PeelEnd){PEEL_END_FREE, -1, c.pts[n - 1]};
    cr_assert_eq(peel_network_add(&F.net, &c), 0);
}

/* The loop as crack 0 (strips of width wa on both sides), its cells
 * marked; the cells inside detached but `attached` of them, spread. */
static void square(double wa, int attached)
{
    int per = 30, n = 4 * per + 1;
    PeelVec2 pts[4 * 30 + 1];
    for (int i = 0; i < n; i++) {
        int k = i / per;
        pts[i] = k >= 4 ? corner(4) : peel_v2_lerp(corner(k), corner(k + 1), (double)(i % per) / per);
    }
    add_crack(pts, n, 0.002, wa);
    PeelGrid *g = F.grid;
    for (int i = 0; i + 1 < n; i++)
        for (int t = 0; t < 8; t++) {
            int cell = peel_grid_cell_at(g, peel_v2_lerp(F.net.cracks[0].pts[i], F.net.cracks[0].pts[i + 1], t / 8.0));
            g->cells[cell].crack = 0;
        }
    int k = 0;
    for (int cell = 0; cell < g->nx * g->ny; cell++) {
        PeelVec2 p = peel_grid_cell_centre(g, cell);
        if (p.x > X0 + 0.006 && p.x < X1 - 0.006 && p.y > Y0 + 0.006 && p.y < Y1 - 0.006)
            g->cells[cell].detached = k++ % 10 < 10 - attached ? PEEL_CELL_DETACHED : PEEL_CELL_ATTACHED;
    }
}

static void build(void)
{
    PeelError err = {{0}};
    cr_assert_eq(peel_snapshot_build(&F.def, F.grid, &F.net, &F.snap, &err), 0, "%s", err.msg);
}

static double polygon_area(const PeelVec2 *p, int n)
{
    double a = 0;
    for (int i = 0; i < n; i++)
        a += peel_v2_cross(p[i], p[(i + 1) % n]);
    return 0.5 * a;
}

static int inside(PeelVec2 p, double margin)
{
    return p.x > X0 + margin && p.x < X1 - margin && p.y > Y0 + margin && p.y < Y1 - margin;
}

Test(flake, a_loose_region_inside_a_crack_loop_is_one_flake_of_its_area)
{
    square(0.03, 0);
    F.def.paint.brittleness.value = 0.1;
    build();
    const PeelFlakes *f = &F.snap.flakes;
    cr_assert_eq(f->n, 1, "one flake, not %d", f->n);
    const PeelFlake *k = &f->f[0];
    double area = SIDE * SIDE;
    cr_expect_lt(fabs(k->area - area) / area, 0.05, "area %.5f against the loop's %.5f", k->area, area);
    cr_assert_geq(k->n, 4);
    double pa = polygon_area(k->outline, k->n);
    cr_expect_gt(pa, 0, "the outline runs counter-clockwise");
    cr_expect_lt(fabs(pa - area) / area, 0.05, "outline's area %.5f against the loop's %.5f", pa, area);
    for (int i = 0; i < k->n; i++)
        cr_expect(!inside(k->outline[i], 0.011) && inside(k->outline[i], -0.011),
                  "outline point (%.4f, %.4f) on the loop, within a cell", k->outline[i].x, k->outline[i].y);
    cr_expect_eq(k->n_cracks, 1);
    cr_expect_eq(k->cracks[0], 0);
    /* the raster: the cells inside gone, the rest not */
    for (int cell = 0; cell < F.grid->nx * F.grid->ny; cell++) {
        PeelVec2 p = peel_grid_cell_centre(F.grid, cell);
        int c = peel_flakes_at(f, p);
        if (inside(p, 0.006))
            cr_expect_eq(c, PEEL_FLAKE_GONE, "cell at (%.3f, %.3f) inside is gone", p.x, p.y);
        else
            cr_expect_neq(c, PEEL_FLAKE_GONE, "cell at (%.3f, %.3f) outside is not gone", p.x, p.y);
    }
}

Test(flake, no_curl_over_a_flake_and_the_base_shows_all_over_it)
{
    square(0.03, 0);
    F.def.paint.brittleness.value = 0.1;
    build();
    /* the inner side's stations are gone, the outer side's are not (but
     * for the two at the corner where the loop begins and ends: what lies
     * straight ahead of them inside is the crack's own cells) */
    const PeelStations *st = &F.snap.stations[0];
    int in_gone = 0, out_gone = 0;
    for (int i = 1; i + 1 < st->n; i++)
        in_gone += st->st[i].gone[0], out_gone += st->st[i].gone[1];
    cr_expect_eq(in_gone, st->n - 2, "every station's inner side gone (%d of %d)", in_gone, st->n - 2);
    cr_expect_eq(out_gone, 0);
    PeelMesh mesh;
    PeelError err = {{0}};
    cr_assert_eq(peel_curl_build(&F.snap, &F.def.curl, &mesh, &err), 0, "%s", err.msg);
    cr_assert_gt(mesh.nf, 100, "the outer side still curls");
    for (int i = 0; i < mesh.nv; i++) {
        PeelVec2 uv = peel_v2(mesh.uv[2 * i], mesh.uv[2 * i + 1]);
        cr_expect(!inside(uv, 0.001), "curl vertex of paint from (%.4f, %.4f), inside the flake", uv.x, uv.y);
    }
    peel_mesh_free(&mesh);
    const PeelMaskDef *m = &F.def.mask;
    uint16_t *px = malloc(sizeof *px * (size_t)m->width * m->height);
    cr_assert(px);
    peel_mask_render_rows(&F.snap, m, px, 0, m->height);
    int paint_in = 0, base_out = 0, in = 0;
    for (int j = 0; j < m->height; j++)
        for (int i = 0; i < m->width; i++) {
            PeelVec2 q = peel_v2((i + 0.5) * F.def.width / m->width, F.def.height - (j + 0.5) * F.def.height / m->height);
            uint16_t v = px[(size_t)j * m->width + i];
            if (inside(q, 0.002))
                in++, paint_in += v >= 32768;
            else if (!inside(q, -0.04))
                base_out += v < 32768;
        }
    cr_expect_eq(paint_in, 0, "%d of %d pixels inside the loop show paint", paint_in, in);
    cr_expect_eq(base_out, 0, "%d pixels well outside show the base", base_out);
    /* the state map says so */
    uint16_t *state = peel_export_state(&F.snap, m, px);
    cr_assert(state);
    int flaked = 0, wrong = 0;
    for (int j = 0; j < m->height; j++)
        for (int i = 0; i < m->width; i++) {
            PeelVec2 q = peel_v2((i + 0.5) * F.def.width / m->width, F.def.height - (j + 0.5) * F.def.height / m->height);
            uint16_t s = state[(size_t)j * m->width + i];
            if (inside(q, 0.006))
                flaked += s == 65535, wrong += s != 65535;
            else if (!inside(q, -0.006))
                wrong += s == 65535;
        }
    cr_expect_gt(flaked, 1000);
    cr_expect_eq(wrong, 0, "%d pixels of the state map misread", wrong);
    free(state);
    free(px);
}

Test(flake, tough_paint_never_breaks_off)
{
    /* brittleness 0, the default: loose all over, it stays (and the
     * outputs are what they were before flakes: no raster at all) */
    square(0.03, 0);
    build();
    cr_expect_eq(F.snap.flakes.n, 0);
    cr_expect_null(F.snap.flakes.cell);
    for (int i = 0; i < F.snap.stations[0].n; i++)
        cr_expect(!F.snap.stations[0].st[i].gone[0] && !F.snap.stations[0].st[i].gone[1]);
}

Test(flake, paint_that_still_holds_somewhere_stays_unless_brittle)
{
    /* a tenth of the cells inside still attached */
    square(0.03, 1);
    F.def.paint.brittleness.value = 0.1; /* 0.9 loose < 1 - 0.1 / 2 */
    build();
    cr_expect_eq(F.snap.flakes.n, 0, "paint holding by a tenth stays");
    peel_snapshot_free(&F.snap);
    /* brittle paint (loose share 0.9 >= 1 - 0.5 / 2) breaks off all the same */
    F.def.paint.brittleness.value = 0.5;
    build();
    cr_expect_eq(F.snap.flakes.n, 1);
}

Test(flake, the_loop_breaks_into_chips_of_its_paint)
{
    square(0.03, 0);
    F.def.paint.brittleness.value = 0.1;
    build();
    PeelFlakeDef fd = {.size = 0.012, .ground = -0.05, .fallen = 1};
    PeelPieces p;
    cr_assert_eq(peel_flakes_pieces(&F.snap.flakes, &fd, 0.0005, 7, &p), 0);
    /* one to three chips a size squared (where a square of the lattice
     * shattered, several smaller ones: flake_pieces.c's seeds), each from
     * the paint inside the loop (to the middle of its crack), their areas
     * the flake's less the tears */
    double area = 0;
    for (int k = 0; k < p.n; k++) {
        area += p.p[k].area;
        for (int i = 0; i < p.p[k].n; i++)
            cr_expect(inside(p.p[k].outline[i], -0.004), "chip %d reaches (%.4f, %.4f), outside the loop", k,
                      p.p[k].outline[i].x, p.p[k].outline[i].y);
    }
    double loop = SIDE * SIDE;
    cr_expect(p.n > 0.5 * loop / (fd.size * fd.size) && p.n < 3 * loop / (fd.size * fd.size), "%d chips", p.n);
    cr_expect(area > 0.7 * loop && area < loop, "the chips' %.5f of the loop's %.5f", area, loop);
    peel_pieces_free(&p);
}

/* A straight crack across the middle, strips of wa on both sides. */
static void line_crack(double wa)
{
    int n = 61;
    PeelVec2 pts[61];
    for (int i = 0; i < n; i++)
        pts[i] = peel_v2(0.2 + 0.6 * i / (n - 1), 0.25);
    add_crack(pts, n, 0.002, wa);
}

typedef struct {
    double area, top, angle; /* the curls' area, their highest point, the largest roll */
    int nf;
} Curled;

static Curled curled(double brittleness)
{
    F.def.paint.brittleness.value = brittleness;
    build();
    PeelMesh m;
    PeelError err = {{0}};
    cr_assert_eq(peel_curl_build(&F.snap, &F.def.curl, &m, &err), 0, "%s", err.msg);
    Curled c = {0, 0, 0, m.nf};
    for (int i = 0; i < m.nv; i++)
        c.top = fmax(c.top, m.v[3 * i + 2]);
    for (int k = 0; k < m.nf; k++) {
        const double *p1 = &m.v[3 * m.f[3 * k]], *p2 = &m.v[3 * m.f[3 * k + 1]], *p3 = &m.v[3 * m.f[3 * k + 2]];
        double a[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]}, b[3] = {p3[0] - p1[0], p3[1] - p1[1], p3[2] - p1[2]};
        double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
        double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        c.area += 0.5 * l;
    }
    /* the strip's roll: how far the painted side has turned from facing
     * up, by the vertex normals (past 90 degrees it faces down) */
    for (int i = 0; i < m.nv; i++)
        c.angle = fmax(c.angle, acos(fmax(-1, fmin(1, m.n[3 * i + 2]))));
    peel_mesh_free(&m);
    peel_snapshot_free(&F.snap);
    return c;
}

Test(flake, brittle_curls_break_where_they_roll_too_far)
{
    line_crack(0.03);
    F.def.curl.theta = 150;
    F.def.curl.thickness = 0; /* no rim: the roll is the strip's own */
    Curled tough = curled(0), bit = curled(0.1), half = curled(0.6), brittle = curled(1);
    /* 0.1: the break angle (171 degrees) is past the roll (150): nothing breaks */
    cr_expect_eq(bit.nf, tough.nf);
    cr_expect_float_eq(bit.area, tough.area, 1e-12);
    /* more brittle, less curl left: monotone, and the roll stays within
     * the break angle, (1 - b / 2) 180 degrees */
    cr_expect_lt(half.area, tough.area, "brittleness 0.6 breaks some curl off (%.6f of %.6f)", half.area, tough.area);
    cr_expect_lt(brittle.area, half.area, "brittleness 1 breaks off more (%.6f of %.6f)", brittle.area, half.area);
    cr_expect_leq(brittle.top, half.top + 1e-12);
    cr_expect_leq(half.top, tough.top + 1e-12);
    cr_expect_gt(tough.angle, 140 * M_PI / 180, "the tough curl rolls to %.1f degrees", tough.angle * 180 / M_PI);
    cr_expect_leq(half.angle, (1 - 0.3) * M_PI + 1e-6, "brittleness 0.6 rolls to %.1f degrees", half.angle * 180 / M_PI);
    cr_expect_leq(brittle.angle, 0.5 * M_PI + 1e-6, "brittleness 1 rolls to %.1f degrees", brittle.angle * 180 / M_PI);
}

/* ---- on the simulated flat panel ---- */

/* The flat panel of tests/scenes/flat.scene (as test_network.c makes it),
 * with a weaker adhesion so that a good part of it comes loose. */
static PeelSurfaceDef panel(double brittleness)
{
    PeelSurfaceDef d = flat_panel(0, 0.0085);
    /* 0.9 before the loose strips were found finer than a cell (docs/model.md,
     * "Adhesion"): too few cells then came loose to break off */
    d.paint.adhesion.value = 0.85;
    d.paint.brittleness.value = brittleness;
    return d;
}

static double flaked_area(const PeelSnapshot *s)
{
    double a = 0;
    for (int i = 0; i < s->flakes.n; i++)
        a += s->flakes.f[i].area;
    return a;
}

Test(flake_panel, flaked_area_grows_with_brittleness_and_nothing_curls_over_it)
{
    double prev = -1, first = 0;
    for (int k = 0; k <= 4; k++) {
        PeelSurfaceDef d = panel(0.25 * k);
        Run r;
        memset(&r, 0, sizeof r);
        run_def(&d, &r);
        double a = flaked_area(&r.snap);
        cr_expect_geq(a, prev, "brittleness %.2f breaks off less (%.5f) than %.2f (%.5f)", 0.25 * k, a,
                      0.25 * (k - 1), prev);
        if (k == 0) {
            first = a;
            cr_expect_eq(a, 0, "paint of brittleness 0 never breaks off");
        }
        prev = a;
        /* the flakes' cracks exist, and every gone cell is in a flake */
        long long cells = 0;
        for (int i = 0; i < r.snap.flakes.n; i++)
            for (int c = 0; c < r.snap.flakes.f[i].n_cracks; c++)
                cr_expect_lt(r.snap.flakes.f[i].cracks[c], r.snap.net.n);
        for (int c = 0; c < r.grid->nx * r.grid->ny; c++)
            cells += r.snap.flakes.cell && r.snap.flakes.cell[c] == PEEL_FLAKE_GONE;
        cr_expect_eq(cells, r.snap.flakes.gone_cells);
        /* no curl of paint that broke off: a vertex's paint lay at its uv,
         * which is in no gone cell (to within half a cell of the edge) */
        PeelMesh mesh;
        PeelError err = {{0}};
        cr_assert_eq(peel_curl_build(&r.snap, &r.def.curl, &mesh, &err), 0, "%s", err.msg);
        int over = 0;
        double hh = 0.5 * r.def.cell_size;
        for (int i = 0; i < mesh.nv; i++) {
            PeelVec2 uv = peel_v2(mesh.uv[2 * i], mesh.uv[2 * i + 1]);
            int all = 1;
            for (int s = 0; s < 4; s++)
                all &= peel_flakes_at(&r.snap.flakes, peel_v2(uv.x + (s & 1 ? hh : -hh), uv.y + (s & 2 ? hh : -hh))) ==
                       PEEL_FLAKE_GONE;
            over += all;
        }
        cr_expect_eq(over, 0, "brittleness %.2f: %d curl vertices over paint that broke off", 0.25 * k, over);
        peel_mesh_free(&mesh);
        run_free(&r);
    }
    cr_expect_gt(prev, first, "brittle paint breaks off more (%.5f) than tough paint (%.5f)", prev, first);
    cr_expect_gt(prev, 0, "the panel has flakes");
}

Test(flake_panel, paint_that_broke_off_stays_off_as_the_surface_ages)
{
    PeelSurfaceDef d = panel(0.5);
    PeelSurface *s;
    PeelError err = {{0}};
    cr_assert_eq(peel_surface_create(&d, &s, &err), 0, "%s", err.msg);
    uint8_t *before = NULL;
    long long gone_before = 0;
    for (int f = 1; f <= 4; f++) {
        peel_surface_step(s, (PeelBudget){.until = f / 4.0}, &err);
        PeelSnapshot snap;
        cr_assert_eq(peel_surface_snapshot(s, &snap, &err), 0, "%s", err.msg);
        size_t n = (size_t)snap.flakes.nx * snap.flakes.ny;
        if (before)
            for (size_t c = 0; c < n; c++)
                /* (a later crack may run through it: then no paint is
                 * round that crack cell either) */
                cr_expect(before[c] != PEEL_FLAKE_GONE ||
                              (snap.flakes.cell && (snap.flakes.cell[c] == PEEL_FLAKE_GONE ||
                                                    snap.flakes.cell[c] == PEEL_FLAKE_CRACK_GONE)),
                          "frame %d: cell %zu broke off before and is back", f, c);
        cr_expect_geq(snap.flakes.gone_cells, gone_before);
        gone_before = snap.flakes.gone_cells;
        free(before);
        before = calloc(n, 1);
        cr_assert(before);
        if (snap.flakes.cell)
            memcpy(before, snap.flakes.cell, n);
        peel_snapshot_free(&snap);
    }
    cr_expect_gt(gone_before, 0);
    free(before);
    peel_surface_destroy(s);
}
