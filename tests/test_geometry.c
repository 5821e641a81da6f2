/* Merging (4.6), curl geometry (5) and the shading mask, on networks made
 * by hand where the answer is known, and on a simulated surface. */
#include <math.h>

#include "out/curl.h"
#include "strip/surface.h"
#include "strip/own.h"
#include "out/pov.h"
#include "support.h"

/* The fixture of the hand-made tests: one surface from the defaults, 1 x
 * 0.5, h = 0.01, no merging unless a test asks; a network drawn by hand;
 * its snapshot and curls when a test builds them. */
static struct {
    PeelSurfaceDef def;
    PeelGrid *grid;
    PeelNetwork net;
    PeelSnapshot snap;
    PeelMesh mesh;
} H;

static void hand_setup(void)
{
    memset(&H, 0, sizeof H);
    H.def = peel_surface_def_default();
    snprintf(H.def.name, sizeof H.def.name, "h");
    H.def.width = 1.0;
    H.def.height = 0.5;
    H.def.cell_size = 0.01;
    H.def.mask.width = 200;
    H.def.merge.levels = 0;
    H.def.curl = (PeelCurlDef){.theta = 90, .sections = 3, .max_poly = 0.004, .taper = 0.1, .radius = 0.05};
    cr_assert_eq(peel_surface_def_resolve(&H.def), 0);
    PeelError err = {{0}};
    cr_assert_eq(peel_grid_create(&H.def, &H.grid, &err), 0, "%s", err.msg);
    peel_network_init(&H.net);
}

static void hand_teardown(void)
{
    peel_mesh_free(&H.mesh);
    peel_snapshot_free(&H.snap);
    peel_network_free(&H.net);
    peel_grid_destroy(H.grid);
}

TestSuite(hand, .init = hand_setup, .fini = hand_teardown);

/* Adds a crack of n points to the hand-made network, the same widths on
 * every segment side; point(i, ctx) places point i. */
static void hand_add(int n, PeelVec2 (*point)(int i, const void *ctx), const void *ctx, double wc, double wa,
                     PeelEndKind ends)
{
    PeelCrack c;
    memset(&c, 0, sizeof c);
    c.n = n;
    c.pts = malloc(sizeof *c.pts * (size_t)n);
    c.segs = calloc((size_t)n - 1, sizeof *c.segs);
    c.split = calloc((size_t)n, 1);
    for (int i = 0; i < n; i++)
        c.pts[i] = point(i, ctx);
    for (int i = 0; i + 1 < n; i++)
        for (int s = 0; s < 2; s++) {
            c.segs[i].wc[s] = wc;
            c.segs[i].wa[s] = wa;
        }
    c.ends[0] = (PeelEnd){ends, -1, c.pts[0]};
    c.ends[1] = (PeelEnd){ends, -1, c.pts[n - 1]};
    cr_assert_eq(peel_network_add(&H.net, &c), 0);
}

typedef struct {
    double y, x0, x1;
    int n;
} Wavy;

static PeelVec2 wavy_point(int i, const void *ctx)
{
    const Wavy *w = ctx;
    return peel_v2(w->x0 + (w->x1 - w->x0) * i / (w->n - 1), w->y + 0.002 * sin(i * 1.7));
}

/* A horizontal crack at height y from x0 to x1, n points, widths given. */
static void hand_crack(double y, double x0, double x1, int n, double wc, double wa, PeelEndKind ends)
{
    Wavy w = {y, x0, x1, n};
    hand_add(n, wavy_point, &w, wc, wa, ends);
}

/* The snapshot of the hand-made network, and (with mesh) its curls. */
static void hand_build(int mesh)
{
    PeelError err = {{0}};
    cr_assert_eq(peel_snapshot_build(&H.def, H.grid, &H.net, &H.snap, &err), 0, "%s", err.msg);
    if (mesh)
        cr_assert_eq(peel_curl_build(&H.snap, &H.def.curl, &H.mesh, &err), 0, "%s", err.msg);
}

Test(curl, section_angles_add_up_to_theta)
{
    /* Figure 7: theta 90, three sections at 15, 45, 90 */
    cr_expect_float_eq(peel_curl_section_angle(90, 3, 1), 15, 1e-12);
    cr_expect_float_eq(peel_curl_section_angle(90, 3, 2), 45, 1e-12);
    cr_expect_float_eq(peel_curl_section_angle(90, 3, 3), 90, 1e-12);
    for (int S = 1; S < 8; S++) {
        double phi = 70.0 / (S * (S + 1) / 2.0), sum = 0;
        for (int i = 1; i <= S; i++)
            sum += i * phi; /* section i turns by i phi */
        cr_expect_float_eq(sum, 70, 1e-9);
        cr_expect_float_eq(peel_curl_section_angle(70, S, S), 70, 1e-9);
    }
}

Test(hand, curl_geometry_is_sound)
{
    hand_crack(0.25, 0.1, 0.9, 60, 0.002, 0.03, PEEL_END_FREE);
    hand_build(1);
    const PeelSurfaceDef *d = &H.def;
    const PeelMesh mesh = H.mesh;
    cr_assert_gt(mesh.nf, 100);
    double hmax = 0;
    for (int i = 0; i < mesh.nv; i++) {
        const double *v = &mesh.v[3 * i], *n = &mesh.n[3 * i];
        cr_assert(isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]));
        /* in surface coordinates: no vertex under the base, all lifted by the offset */
        cr_expect_geq(v[2], d->curl.offset - 1e-12);
        hmax = fmax(hmax, v[2]);
        cr_expect_float_eq(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-9);
        /* theta <= 90: the painted side never faces the base */
        cr_expect_geq(n[2], -1e-9, "normal %d faces the base: %g", i, n[2]);
        cr_expect(mesh.uv[2 * i] >= 0 && mesh.uv[2 * i] <= 1 && mesh.uv[2 * i + 1] >= 0 && mesh.uv[2 * i + 1] <= 1);
    }
    /* the curls rise: a 3 cm strip at 90 degrees stands about 1.7 cm */
    cr_expect_gt(hmax, 0.01);
    /* micro-polygons no larger than max_poly (the diagonal of a quad:
     * sqrt(2) times, plus the bend of a crack) */
    for (int f = 0; f < mesh.nf; f++)
        for (int e = 0; e < 3; e++) {
            const double *a = &mesh.v[3 * mesh.f[3 * f + e]], *b = &mesh.v[3 * mesh.f[3 * f + (e + 1) % 3]];
            double l = sqrt(pow(a[0] - b[0], 2) + pow(a[1] - b[1], 2) + pow(a[2] - b[2], 2));
            cr_expect_leq(l, sqrt(2) * d->curl.max_poly * 1.1, "edge %g", l);
        }
}

Test(hand, curls_taper_to_nothing_at_free_ends_and_vanish_without_detachment)
{
    hand_crack(0.25, 0.1, 0.9, 60, 0.002, 0.03, PEEL_END_FREE);
    hand_crack(0.4, 0.1, 0.9, 30, 0.002, 0.0, PEEL_END_FREE); /* attached: no curl */
    hand_build(1);
    cr_assert_gt(H.mesh.nv, 0);
    for (int i = 0; i < H.mesh.nv; i++) {
        const double *v = &H.mesh.v[3 * i];
        cr_expect_lt(v[1], 0.33, "a vertex at y %g belongs to the attached crack", v[1]);
        /* near the free ends the strip is narrow and flat */
        double from_end = fmin(v[0] - 0.1, 0.9 - v[0]);
        if (from_end < 0.005)
            cr_expect_lt(v[2], 0.003, "vertex at x %g rises %g near an end", v[0], v[2]);
    }
}

Test(hand, merges_where_peels_are_wide_and_details_restore_the_path)
{
    H.def.merge = (PeelMergeDef){.levels = 4, .max_turn = 40, .adhesion_ratio = 0.5, .max_deviation = 0.75};
    H.def.curl.taper = 1e-9;
    /* detach a band so the recomputed adhesion widths stay wide */
    PeelGrid *g = H.grid;
    for (int i = 0; i < g->nx * g->ny; i++)
        if (fabs(peel_grid_cell_centre(g, i).y - 0.25) < 0.05)
            g->cells[i].detached = PEEL_CELL_DETACHED;
    hand_crack(0.25, 0.1, 0.9, 100, 0.001, 0.04, PEEL_END_BOUNDARY);
    hand_crack(0.4, 0.1, 0.9, 100, 0.001, 0.0, PEEL_END_BOUNDARY);
    hand_build(0);
    const PeelCoarse *c0 = &H.snap.merged.cracks[0], *c1 = &H.snap.merged.cracks[1];
    cr_expect_lt(c0->n, 100 / 4, "wide peels merge: %d of 100 vertices kept", c0->n);
    cr_expect_eq(c1->n, 100, "no peel, no merging");
    /* a merged-away vertex comes back as a station at its place (below),
     * one another crack joins too */
    cr_expect_eq(c0->idx[0], 0);
    cr_expect_eq(c0->idx[c0->n - 1], 99);
    /* details: every removed vertex, and the stations give back the fine path */
    cr_expect_eq(c0->dstart[c0->n - 1], 100 - c0->n);
    const PeelStation *st = H.snap.stations[0].st;
    int ns = H.snap.stations[0].n;
    cr_assert_eq(ns, 100);
    for (int i = 0; i < ns; i++) {
        cr_expect_lt(peel_v2_len(peel_v2_sub(st[i].p, H.net.cracks[0].pts[i])), 1e-12);
        cr_expect_float_eq(peel_v2_len(st[i].n), 1.0, 1e-9);
    }
}

Test(hand, mask_base_in_the_opening_paint_far_away_row_zero_on_top)
{
    /* a crack at y = 0.4 of a surface 0.5 high: near the top */
    hand_crack(0.4, 0.0, 1.0, 50, 0.01, 0.0, PEEL_END_BOUNDARY);
    hand_build(0);
    const PeelSurfaceDef *d = &H.def;
    uint16_t *px = malloc(sizeof *px * (size_t)d->mask.width * d->mask.height);
    /* in two pieces of rows, as the program may schedule them */
    peel_mask_render_rows(&H.snap, &d->mask, px, 0, 37);
    peel_mask_render_rows(&H.snap, &d->mask, px, 37, d->mask.height);
    int w = d->mask.width, h = d->mask.height;
    cr_assert_eq(h, 100);
    /* y = 0.4 of 0.5 is row 20 from the top */
    cr_expect_eq(px[20 * w + 100], 0, "inside the opening: base");
    cr_expect_eq(px[80 * w + 100], 65535, "far from the crack: paint");
    cr_expect_eq(px[5 * w + 100], 65535, "above the crack: paint");
    /* anti-aliased: some pixel at the edge lies strictly between */
    int between = 0;
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++)
            between += px[j * w + i] > 0 && px[j * w + i] < 65535;
    cr_expect_gt(between, 0);
    /* a 2 cm opening on a 0.5 m, 100-pixel-tall mask is about 4 rows */
    int base_rows = 0;
    for (int j = 0; j < h; j++)
        base_rows += px[j * w + 100] < 32768;
    cr_expect(base_rows >= 3 && base_rows <= 5, "rows of base: %d", base_rows);
    free(px);
}

Test(curl, a_simulated_surface_gives_finite_curls_over_its_mask)
{
    Run r;
    run_text("surfaces = ({ width = 0.5; height = 0.5; cell_size = 0.01; seed = 2; "
             "paint = { adhesion = 0.7; }; sim = { max_cracks = 20; }; mask = { width = 128; }; });",
             &r);
    PeelMesh mesh;
    PeelError err = {{0}};
    const PeelSurfaceDef *d = &r.def;
    cr_expect_leq(r.snap.merged.segments, r.snap.sim.segments);
    cr_assert_eq(peel_curl_build(&r.snap, &d->curl, &mesh, &err), 0);
    cr_expect_gt(mesh.nf, 0);
    uint16_t *px = malloc(sizeof *px * 128 * 128);
    peel_mask_render_rows(&r.snap, &d->mask, px, 0, d->mask.height);
    /* every curl vertex stands over base: the mask under it is below 0.5,
     * apart from the hinge, which is on the edge */
    int over_paint = 0;
    for (int i = 0; i < mesh.nv; i++) {
        const double *v = &mesh.v[3 * i];
        if (v[2] < 0.002)
            continue;
        int x = (int)(v[0] / 0.5 * 128), y = (int)((0.5 - v[1]) / 0.5 * 128);
        if (x >= 0 && x < 128 && y >= 0 && y < 128 && px[y * 128 + x] > 49152)
            over_paint++;
    }
    cr_expect_lt(over_paint, mesh.nv / 20, "%d of %d raised vertices over paint", over_paint, mesh.nv);
    free(px);
    peel_mesh_free(&mesh);
    run_free(&r);
}

typedef struct {
    PeelMesh all;
    int chunks;
} Gather;

static int gather(void *ctx, const PeelMesh *c, PeelError *err)
{
    (void)err;
    Gather *g = ctx;
    PeelMesh *m = &g->all;
    m->v = realloc(m->v, sizeof(double) * 3 * (size_t)(m->nv + c->nv));
    m->n = realloc(m->n, sizeof(double) * 3 * (size_t)(m->nv + c->nv));
    m->uv = realloc(m->uv, sizeof(double) * 2 * (size_t)(m->nv + c->nv));
    m->f = realloc(m->f, sizeof(int) * 3 * (size_t)(m->nf + c->nf));
    memcpy(m->v + 3 * m->nv, c->v, sizeof(double) * 3 * (size_t)c->nv);
    memcpy(m->n + 3 * m->nv, c->n, sizeof(double) * 3 * (size_t)c->nv);
    memcpy(m->uv + 2 * m->nv, c->uv, sizeof(double) * 2 * (size_t)c->nv);
    for (int i = 0; i < 3 * c->nf; i++)
        m->f[3 * m->nf + i] = c->f[i] + m->nv;
    m->nv += c->nv;
    m->nf += c->nf;
    g->chunks++;
    return 0;
}

static int refuse(void *ctx, const PeelMesh *c, PeelError *err)
{
    (void)c;
    ++*(int *)ctx;
    peel_error_set(err, NULL, 0, "the sink says no");
    return -1;
}

/* NAME.inc and NAME_curls.inc text (one after the other) of one surface
 * whose curls arrive as the given chunks */
static void inc_text(const PeelScene *s, const PeelMesh *chunks, int n, const char *path)
{
    PeelError err = {{0}};
    PeelPovCurls c;
    PeelMap map = peel_map_plane();
    PeelScratch *store = peel_scratch_create(tmp_dir());
    cr_assert_eq(peel_pov_curls_open(&c, &map, store, &err), 0, "%s", err.msg);
    for (int i = 0; i < n; i++)
        cr_assert_eq(peel_pov_curls_add(&c, &chunks[i], &err), 0, "%s", err.msg);
    PeelWriter *w = malloc(sizeof *w);
    cr_assert_eq(peel_writer_open(w, path, &err), 0);
    PeelScene one = *s;
    one.n_surfaces = 1;
    PeelPovScene pov = {&one, &c, NULL};
    cr_assert_eq(peel_pov_write(w, &pov, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_pov_write_curls(w, &pov, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_writer_close(w, path, &err), 0);
    peel_pov_curls_close(&c);
    peel_scratch_destroy(store);
    free(w);
}

Test(curl, streamed_a_crack_at_a_time_the_curls_and_their_mesh2_are_the_same)
{
    Run r;
    run_text("surfaces = ({ width = 0.5; height = 0.5; cell_size = 0.01; seed = 2; "
             "paint = { adhesion = 0.7; }; sim = { max_cracks = 20; }; });",
             &r);
    PeelMesh whole;
    PeelError err = {{0}};
    const PeelSurfaceDef *d = &r.def;
    cr_assert_eq(peel_curl_build(&r.snap, &d->curl, &whole, &err), 0);
    Gather g;
    memset(&g, 0, sizeof g);
    long long faces = -1;
    cr_assert_eq(peel_curl_stream(&r.snap, &d->curl, gather, &g, &faces, &err), 0, "%s", err.msg);
    cr_expect_gt(g.chunks, 3, "one chunk per crack with curls");
    cr_assert_eq(faces, whole.nf);
    cr_assert_eq(g.all.nv, whole.nv);
    cr_assert_eq(g.all.nf, whole.nf);
    cr_expect(!memcmp(g.all.v, whole.v, sizeof(double) * 3 * (size_t)whole.nv));
    cr_expect(!memcmp(g.all.n, whole.n, sizeof(double) * 3 * (size_t)whole.nv));
    cr_expect(!memcmp(g.all.uv, whole.uv, sizeof(double) * 2 * (size_t)whole.nv));
    cr_expect(!memcmp(g.all.f, whole.f, sizeof(int) * 3 * (size_t)whole.nf));

    /* the mesh2 text of the whole mesh at once and of the chunks joined */
    char a[512], b[512], cmd[1100];
    snprintf(a, sizeof a, "%s/whole.inc", tmp_dir());
    snprintf(b, sizeof b, "%s/chunks.inc", tmp_dir());
    inc_text(&r.scene, &whole, 1, a);
    PeelMesh halves[2] = {whole, whole};
    int cut = whole.nv / 2;
    while (cut < whole.nv) { /* a cut where no face crosses */
        int crosses = 0;
        for (int i = 0; i < 3 * whole.nf && !crosses; i += 3)
            crosses = (whole.f[i] < cut) != (whole.f[i + 1] < cut) || (whole.f[i] < cut) != (whole.f[i + 2] < cut);
        if (!crosses)
            break;
        cut++;
    }
    int fcut = 0;
    while (fcut < whole.nf && whole.f[3 * fcut] < cut)
        fcut++;
    halves[0].nv = cut;
    halves[0].nf = fcut;
    halves[1].v += 3 * cut, halves[1].n += 3 * cut, halves[1].uv += 2 * cut;
    halves[1].nv -= cut;
    halves[1].nf -= fcut;
    int *f2 = malloc(sizeof(int) * 3 * (size_t)halves[1].nf);
    for (int i = 0; i < 3 * halves[1].nf; i++)
        f2[i] = whole.f[3 * fcut + i] - cut;
    halves[1].f = f2;
    cr_assert(cut > 0 && cut < whole.nv);
    inc_text(&r.scene, halves, 2, b);
    snprintf(cmd, sizeof cmd, "cmp -s %s %s && grep -q 'vertex_vectors { %d,' %s", a, b, whole.nv, a);
    cr_expect_eq(system(cmd), 0, "the two .inc texts differ");
    free(f2);

    /* a sink that refuses stops the stream with its message */
    int calls = 0;
    cr_expect_eq(peel_curl_stream(&r.snap, &d->curl, refuse, &calls, &faces, &err), -1);
    cr_expect_eq(calls, 1);
    cr_expect_str_eq(err.msg, "the sink says no");

    peel_mesh_free(&g.all);
    peel_mesh_free(&whole);
    run_free(&r);
}

/* ---- curls that look like paint (the curl issue) ---- */

typedef struct {
    const PeelVec2 *corner;
    int nc, per;
} Polyline;

static PeelVec2 polyline_point(int i, const void *ctx)
{
    const Polyline *p = ctx;
    int k = i / p->per < p->nc - 1 ? i / p->per : p->nc - 2;
    return peel_v2_lerp(p->corner[k], p->corner[k + 1], (double)(i - k * p->per) / p->per);
}

/* A crack of points along a polyline through nc corners, per points a leg. */
static void hand_path(const PeelVec2 *corner, int nc, int per, double wc, double wa, PeelEndKind ends)
{
    Polyline pl = {corner, nc, per};
    hand_add((nc - 1) * per + 1, polyline_point, &pl, wc, wa, ends);
}

static double mesh_height(const PeelMesh *m)
{
    double h = 0;
    for (int i = 0; i < m->nv; i++)
        h = fmax(h, m->v[3 * i + 2]);
    return h;
}

Test(hand, paint_rolls_to_its_radius_not_to_the_strip_width)
{
    H.def.curl.radius = 0.004;
    hand_crack(0.25, 0.1, 0.9, 60, 0.002, 0.05, PEEL_END_BOUNDARY); /* a 5 cm strip */
    hand_build(1);
    double hmax = mesh_height(&H.mesh);
    cr_expect_leq(hmax, 2.5 * H.def.curl.radius, "a 4 mm radius curl stands %.1f mm", hmax * 1000);
    cr_expect_gt(hmax, 0.5 * H.def.curl.radius, "it still curls: %.1f mm", hmax * 1000);
    /* the same strip with a radius as large as the strip curls all of it */
    peel_mesh_free(&H.mesh);
    peel_snapshot_free(&H.snap);
    H.def.curl.radius = 0.05;
    hand_build(1);
    cr_expect_gt(mesh_height(&H.mesh), 4 * hmax, "a large radius lets the strip stand up");
}

Test(hand, povray_takes_a_flat_triangle_painted_side_up)
{
    /* a straight strip: every normal of a row the same, so POV-Ray makes
     * the triangles flat and takes (P3 - P1) x (P2 - P1) as their normal */
    PeelVec2 line[2] = {{0.1, 0.25}, {0.9, 0.25}};
    hand_path(line, 2, 40, 0.002, 0.02, PEEL_END_BOUNDARY);
    hand_build(1);
    PeelMap map = peel_map_plane();
    int faces = 0, wrong = 0;
    for (int f = 0; f < H.mesh.nf; f++) {
        double p[3][3], nrm[3] = {0, 0, 0};
        for (int k = 0; k < 3; k++) {
            int vi = H.mesh.f[3 * f + k];
            double n3[3];
            peel_map_point(&map, &H.mesh.v[3 * vi], p[k]);
            peel_map_normal(&map, &H.mesh.v[3 * vi], &H.mesh.n[3 * vi], n3);
            for (int q = 0; q < 3; q++)
                nrm[q] += n3[q];
        }
        double a[3], b[3], pov[3];
        peel_v3_sub(p[2], p[0], a);
        peel_v3_sub(p[1], p[0], b);
        peel_v3_cross(a, b, pov); /* (P3 - P1) x (P2 - P1) */
        double len = sqrt(pov[0] * pov[0] + pov[1] * pov[1] + pov[2] * pov[2]);
        if (len < 1e-14)
            continue;
        faces++;
        wrong += pov[0] * nrm[0] + pov[1] * nrm[1] + pov[2] * nrm[2] < 0;
    }
    cr_assert_gt(faces, 100);
    cr_expect_eq(wrong, 0, "%d of %d faces would show the underside on top", wrong, faces);
}

Test(hand, curl_uvs_are_where_the_paint_lay)
{
    H.def.curl.radius = 0.004;
    PeelVec2 line[2] = {{0.1, 0.25}, {0.9, 0.25}};
    hand_path(line, 2, 40, 0.002, 0.03, PEEL_END_BOUNDARY);
    hand_build(1);
    int flat = 0;
    for (int i = 0; i < H.mesh.nv; i++) {
        const double *v = &H.mesh.v[3 * i], *uv = &H.mesh.uv[2 * i];
        cr_assert(uv[0] >= 0 && uv[0] <= H.def.width && uv[1] >= 0 && uv[1] <= H.def.height);
        if (v[2] <= H.def.curl.offset + 1e-12) { /* paint still lying flat: not moved */
            flat++;
            cr_expect_lt(fabs(uv[0] - v[0]) + fabs(uv[1] - v[1]), 1e-9, "flat vertex %d moved", i);
        } else { /* curled paint came from between its hinge and the crack */
            cr_expect_leq(fabs(uv[1] - 0.25), 0.03 + 1e-9);
        }
    }
    cr_expect_gt(flat, 0);
}

Test(hand, curls_stay_on_the_surface)
{
    /* a crack along the bottom edge, its strips wider than the room left */
    PeelVec2 line[2] = {{0.1, 0.01}, {0.9, 0.012}};
    hand_path(line, 2, 40, 0.002, 0.04, PEEL_END_BOUNDARY);
    hand_build(1);
    cr_assert_gt(H.mesh.nv, 0);
    for (int i = 0; i < H.mesh.nv; i++) {
        const double *v = &H.mesh.v[3 * i];
        cr_expect(v[0] >= 0 && v[0] <= H.def.width && v[1] >= 0 && v[1] <= H.def.height,
                  "vertex %d at (%g, %g) off the surface", i, v[0], v[1]);
    }
}

Test(hand, a_curl_has_the_paints_thickness_at_its_free_edge)
{
    H.def.curl.radius = 0.004;
    PeelVec2 line[2] = {{0.1, 0.25}, {0.9, 0.25}};
    hand_path(line, 2, 40, 0.002, 0.03, PEEL_END_BOUNDARY);
    H.def.curl.thickness = 0;
    hand_build(1);
    int bare = H.mesh.nv, bare_f = H.mesh.nf;
    peel_mesh_free(&H.mesh);
    peel_snapshot_free(&H.snap);
    H.def.curl.thickness = 0.0005;
    hand_build(1);
    cr_expect_gt(H.mesh.nv, bare, "a rim adds vertices");
    cr_expect_gt(H.mesh.nf, bare_f, "and faces");
    /* every rim vertex below the top lies thickness from a vertex of the
     * strip's free edge */
    int pairs = 0, lower = 0;
    for (int i = 0; i < H.mesh.nv; i++) {
        const double *a = &H.mesh.v[3 * i];
        for (int j = 0; j < H.mesh.nv; j++) {
            const double *b = &H.mesh.v[3 * j];
            double d = sqrt(pow(a[0] - b[0], 2) + pow(a[1] - b[1], 2) + pow(a[2] - b[2], 2));
            /* (where the edge is lower than the thickness, the rim stops
             * at the surface) */
            int clamped = a[2] == 0 && b[2] > 0 && b[2] < H.def.curl.thickness && d <= H.def.curl.thickness + 1e-9;
            if ((fabs(d - H.def.curl.thickness) < 1e-9 && a[2] < b[2]) || clamped) {
                pairs++;
                break;
            }
        }
    }
    lower = (H.mesh.nv - bare) / 2;
    cr_expect_geq(pairs, lower, "%d rim vertices thickness below the edge, %d expected", pairs, lower);
}

/* ---- one owner for every piece of detached paint (own.h) ---- */

/* Where side sd of station st lets go of the paint: its hinge. */
static PeelVec2 hinge_of(const PeelStation *st, int sd)
{
    return peel_v2_add(st->p, peel_v2_scale(st->n, sd ? -st->outer[sd] : st->outer[sd]));
}

/* The outer widths of side sd of crack c's stations, alone (a copy). */
static double *outer_copy(int c, int sd)
{
    const PeelStations *s = &H.snap.stations[c];
    double *o = malloc(sizeof *o * (size_t)s->n);
    cr_assert(o);
    for (int j = 0; j < s->n; j++)
        o[j] = s->st[j].outer[sd];
    return o;
}

/* The snapshot again, with the network as it is now. */
static void hand_rebuild(void)
{
    peel_mesh_free(&H.mesh);
    peel_snapshot_free(&H.snap);
    hand_build(1);
}

Test(hand, a_younger_crack_curls_only_paint_the_older_one_does_not)
{
    /* 3 cm apart: the older crack with 2 cm of loose paint each side, the
     * younger with 5 cm, which without owners would curl a strip across
     * the older one's */
    hand_crack(0.23, 0.1, 0.9, 80, 0.001, 0.05, PEEL_END_BOUNDARY);
    hand_build(1);
    double *young_alone = outer_copy(0, 0);
    peel_network_free(&H.net);
    peel_network_init(&H.net);
    hand_crack(0.20, 0.1, 0.9, 80, 0.001, 0.02, PEEL_END_BOUNDARY);
    hand_rebuild();
    double *alone[2] = {outer_copy(0, 0), outer_copy(0, 1)};
    hand_crack(0.23, 0.1, 0.9, 80, 0.001, 0.05, PEEL_END_BOUNDARY);
    hand_rebuild();
    /* the older one keeps its peel, both sides */
    for (int j = 0; j < H.snap.stations[0].n; j++)
        for (int sd = 0; sd < 2; sd++)
            cr_expect_float_eq(H.snap.stations[0].st[j].outer[sd], alone[sd][j], 1e-12, "older crack's station %d cut", j);
    free(alone[0]);
    free(alone[1]);
    /* the younger one stops where the older one's strip begins (y = 0.22,
     * the cracks wave by 2 mm) and keeps its other side */
    const PeelStations *y = &H.snap.stations[1];
    int checked = 0;
    for (int j = 0; j < y->n; j++) {
        const PeelStation *st = &y->st[j];
        PeelVec2 down = hinge_of(st, 1);
        cr_expect_geq(down.y, 0.22 - 0.004, "the younger crack curls paint at y = %g, in the older one's strip", down.y);
        /* (where none of its strip curls, the hinge is on the opening) */
        cr_expect_geq(st->outer[1], st->wc[1] - 1e-12, "its hinge at %g, inside its opening", down.y);
        cr_expect_float_eq(st->outer[0], young_alone[j], 1e-12, "its other side cut to %g", st->outer[0]);
        checked++;
    }
    cr_expect_gt(checked, 50);
    free(young_alone);
}

Test(hand, a_crack_that_meets_an_older_one_curls_none_of_its_peel)
{
    /* an older crack along y = 0.25, a younger one coming down to it at
     * x = 0.5; both with 5 cm of loose paint each side. The older crack's
     * strip is as it was alone; the younger crack curls nothing inside it
     * and all its own strip beyond it. */
    hand_crack(0.25, 0.1, 0.9, 80, 0.001, 0.05, PEEL_END_BOUNDARY);
    hand_build(1);
    double *alone[2] = {outer_copy(0, 0), outer_copy(0, 1)};
    PeelVec2 down[2] = {{0.5, 0.45}, {0.5, 0.251}};
    hand_path(down, 2, 40, 0.001, 0.05, PEEL_END_BOUNDARY);
    hand_rebuild();
    const PeelStations *old = &H.snap.stations[0], *young = &H.snap.stations[1];
    for (int j = 0; j < old->n; j++)
        for (int sd = 0; sd < 2; sd++)
            cr_expect_float_eq(old->st[j].outer[sd], alone[sd][j], 1e-12, "the older crack cut at x = %g",
                               old->st[j].p.x);
    free(alone[0]);
    free(alone[1]);
    int inside = 0, beyond = 0;
    for (int j = 0; j < young->n; j++) {
        const PeelStation *st = &young->st[j];
        double dy = st->p.y - 0.25;
        for (int sd = 0; sd < 2; sd++) {
            /* its hinge above the older strip's edge there (the older one's
             * hinges, side 0, joined) */
            PeelVec2 hg = hinge_of(st, sd);
            for (int k = 0; k + 1 < old->n; k++) {
                PeelVec2 a = hinge_of(&old->st[k], 0), b = hinge_of(&old->st[k + 1], 0);
                if ((a.x - hg.x) * (b.x - hg.x) <= 0 && a.x != b.x && st->outer[sd] > st->wc[sd])
                    cr_expect_gt(hg.y, a.y + (b.y - a.y) * (hg.x - a.x) / (b.x - a.x), "the younger crack's hinge at (%g, %g) in the older strip", hg.x, hg.y);
            }
            /* the older strip is at least 3.4 cm wide (its concave bends
             * narrow it from 5): there the younger curls nothing */
            if (dy < 0.03) {
                cr_expect_leq(st->outer[sd], st->wc[sd] + 1e-12, "%g above the older crack the younger one curls %g", dy,
                              st->outer[sd]);
                inside++;
            }
            if (dy > 0.06) {
                /* widening again from the cut no faster than PEEL_STRIP_SLOPE */
                cr_expect_geq(st->outer[sd], fmin(0.05, PEEL_STRIP_SLOPE * (dy - 0.055)), "%g above the older crack its strip cut to %g", dy,
                              st->outer[sd]);
                beyond++;
            }
        }
    }
    cr_expect_gt(inside, 10);
    cr_expect_gt(beyond, 10);
}

/* Connected pieces of a mesh (faces joined through shared vertices). */
static int mesh_pieces(const PeelMesh *m)
{
    int *up = malloc(sizeof *up * (size_t)(m->nv > 0 ? m->nv : 1)), pieces = 0;
    cr_assert(up);
    for (int i = 0; i < m->nv; i++)
        up[i] = i;
    for (int f = 0; f < m->nf; f++)
        for (int k = 1; k < 3; k++) {
            int a = m->f[3 * f], b = m->f[3 * f + k];
            while (up[a] != a)
                a = up[a];
            while (up[b] != b)
                b = up[b];
            up[b] = a;
        }
    char *used = calloc((size_t)(m->nv > 0 ? m->nv : 1), 1);
    cr_assert(used);
    for (int f = 0; f < m->nf; f++)
        used[m->f[3 * f]] = 1;
    for (int i = 0; i < m->nv; i++)
        pieces += used[i] && up[i] == i;
    free(used);
    free(up);
    return pieces;
}

Test(hand, one_row_a_little_under_min_width_does_not_split_a_strip)
{
    /* 5 cm strips both sides; on one side one vertex's strip narrows to
     * 0.9 cell (min_width is one), the rows beside it still wider: two
     * strips meeting on that row would lie over each other there */
    H.def.curl.thickness = 0; /* no rims: a strip is one piece */
    hand_crack(0.25, 0.1, 0.9, 60, 0.001, 0.05, PEEL_END_BOUNDARY);
    PeelCrack *c = &H.net.cracks[0];
    c->segs[29].wa[0] = c->segs[30].wa[0] = 0.001 + 0.9 * H.def.cell_size;
    hand_build(1);
    cr_expect_eq(mesh_pieces(&H.mesh), 2, "%d strips for the two sides", mesh_pieces(&H.mesh));
    /* a real gap (two narrow vertices) still ends it */
    peel_mesh_free(&H.mesh);
    peel_snapshot_free(&H.snap);
    c->segs[28].wa[0] = c->segs[31].wa[0] = c->segs[29].wa[0];
    hand_build(1);
    cr_expect_eq(mesh_pieces(&H.mesh), 3, "%d strips: the narrow side in two", mesh_pieces(&H.mesh));
}

Test(hand, a_short_dip_of_loose_paint_does_not_split_a_strip)
{
    /* the shutters' barbs: a strip hovering about min_width curled as
     * short sheets, cut straight across at every dip and lying over the
     * bare base beside them. A dip no longer than 2 min_width where the
     * paint is still loose (here down to 0.03 min_width over 3 cm) is curled
     * through, narrower, as one sheet; a long one still ends it */
    H.def.curl.thickness = 0; /* no rims: a strip is one piece */
    H.def.curl.min_width = 0.02;
    hand_crack(0.25, 0.1, 0.9, 60, 0.001, 0.05, PEEL_END_BOUNDARY);
    PeelCrack *c = &H.net.cracks[0];
    c->segs[30].wa[0] = c->segs[31].wa[0] = 0.001 + 0.3 * H.def.curl.min_width;
    hand_build(1);
    cr_expect_eq(mesh_pieces(&H.mesh), 2, "%d strips for the two sides", mesh_pieces(&H.mesh));
    peel_mesh_free(&H.mesh);
    peel_snapshot_free(&H.snap);
    for (int k = 24; k <= 36; k++)
        c->segs[k].wa[0] = c->segs[30].wa[0];
    hand_build(1);
    cr_expect_eq(mesh_pieces(&H.mesh), 3, "%d strips: over 17 cm the narrow side in two", mesh_pieces(&H.mesh));
}

/* Whether q lies in a curl triangle where its paint lay before it peeled
 * (the triangles' uvs, in surface coordinates). */
static int on_a_curl(const PeelMesh *m, PeelVec2 q)
{
    for (int f = 0; f < m->nf; f++) {
        const double *a = &m->uv[2 * (size_t)m->f[3 * f]], *b = &m->uv[2 * (size_t)m->f[3 * f + 1]],
                     *c = &m->uv[2 * (size_t)m->f[3 * f + 2]];
        double d1 = (b[0] - a[0]) * (q.y - a[1]) - (b[1] - a[1]) * (q.x - a[0]);
        double d2 = (c[0] - b[0]) * (q.y - b[1]) - (c[1] - b[1]) * (q.x - b[0]);
        double d3 = (a[0] - c[0]) * (q.y - c[1]) - (a[1] - c[1]) * (q.x - c[0]);
        double e = 1e-14;
        if ((d1 >= -e && d2 >= -e && d3 >= -e) || (d1 <= e && d2 <= e && d3 <= e))
            return 1;
    }
    return 0;
}

Test(hand, loose_paint_shows_the_base_only_where_a_curl_took_it)
{
    /* the shutters' arrowheads: a strip hovering about min_width, 8 cm
     * stretches under it (too long to be a dip) between stretches over
     * it. The mask showed the base out to the loose strip everywhere (in
     * the narrow stretches too, fading), while curls lay only over the
     * wide ones, cut straight across: beside every sheet's end, bare base
     * that no sheet had come from, like a barb. Now paint too narrow to
     * curl stays where it lies, and a sheet narrows to a point where its
     * run ends: every place the mask shows bare base beside the opening is
     * where some curl's paint lay */
    H.def.curl.thickness = 0;
    H.def.curl.min_width = 0.02;
    hand_crack(0.25, 0.1, 0.9, 60, 0.001, 0.05, PEEL_END_BOUNDARY);
    PeelCrack *c = &H.net.cracks[0];
    for (int k = 0; k < c->n - 1; k++)
        c->segs[k].wa[0] = 0.001 + ((k / 6) % 2 ? 1.5 : 0.6) * H.def.curl.min_width;
    hand_build(1);
    const PeelStations *s = &H.snap.stations[0];
    int bare = 0, kept = 0;
    for (int j = 0; j < s->n; j++) {
        const PeelStation *st = &s->st[j];
        double strip = st->outer[0] - st->wc[0];
        /* the narrow stretches keep their paint, or the mask and the
         * curls would disagree there */
        kept += strip <= 1e-12;
        if (strip < 0.05 * H.def.curl.min_width)
            continue; /* (the last of a point, narrower than a sheet starts) */
        PeelVec2 q = peel_v2_add(st->p, peel_v2_scale(st->n, st->wc[0] + 0.5 * strip));
        bare++;
        cr_expect(on_a_curl(&H.mesh, q), "station %d: bare base at (%g, %g), %g beside the opening, under no curl's paint",
                  j, q.x, q.y, 0.5 * strip);
    }
    cr_expect_gt(bare, 10, "%d stations show bare base beside the opening", bare);
    cr_expect_gt(kept, 10, "%d stations keep their loose paint", kept);
    /* right into the point: half a row from a station that keeps its
     * paint, where the strip is still over 2 % of min_width, the bare base
     * is a curl's too (no nub of it where the sheet starts a row late) */
    int tips = 0;
    for (int j = 0; j + 1 < s->n; j++)
        for (int e = 0; e < 2; e++) {
            const PeelStation *z = &s->st[e ? j + 1 : j], *w = &s->st[e ? j : j + 1];
            double ez = z->outer[0] - z->wc[0], ew = w->outer[0] - w->wc[0];
            if (ez > 1e-12 || !(ew > 0))
                continue;
            double len = peel_v2_len(peel_v2_sub(w->p, z->p));
            double f = 0.5 / peel_station_pieces(z, w, H.def.curl.max_poly), strip = ew * f;
            if (strip < 0.02 * H.def.curl.min_width)
                continue;
            PeelVec2 p = peel_v2_lerp(z->p, w->p, f), n = peel_v2_norm(peel_v2_lerp(z->n, w->n, f));
            double wc = z->wc[0] + (w->wc[0] - z->wc[0]) * f;
            PeelVec2 q = peel_v2_add(p, peel_v2_scale(n, wc + 0.5 * strip));
            tips++;
            cr_expect(on_a_curl(&H.mesh, q), "bare base at (%g, %g), %g from the point's station, under no curl's paint",
                      q.x, q.y, f * len);
        }
    cr_expect_geq(tips, 2, "%d points where a sheet starts", tips);
    /* and a sheet ends in a point: no wider than PEEL_STRIP_SLOPE times its
     * distance from the last station that keeps its paint */
    for (int j = 0; j < s->n; j++)
        for (int k = 0; k < s->n; k++)
            if (s->st[k].outer[0] - s->st[k].wc[0] <= 1e-12)
                cr_expect_leq(s->st[j].outer[0] - s->st[j].wc[0],
                              PEEL_STRIP_SLOPE * fabs(s->st[j].s - s->st[k].s) + 1e-12,
                              "station %d: %g wide, %g from station %d that keeps its paint", j,
                              s->st[j].outer[0] - s->st[j].wc[0], fabs(s->st[j].s - s->st[k].s), k);
}

Test(hand, a_sharp_bend_keeps_its_hinges_moving_on_and_its_curls_apart)
{
    /* a V, its arms 0.33 long at 53 degrees to each other, 6 cm of loose
     * paint each side: inside the V the two arms' strips reach over each
     * other, and the rows at the corner turn through 127 degrees */
    PeelVec2 v[3] = {{0.2, 0.1}, {0.5, 0.25}, {0.2, 0.4}};
    H.def.curl.radius = 0.004; /* house paint's, the default */
    hand_path(v, 3, 40, 0.002, 0.06, PEEL_END_BOUNDARY);
    hand_build(1);
    /* no two curl triangles cut through each other */
    Tris t = {peel_map_plane(), NULL, 0, 0};
    PeelError err = {{0}};
    long long faces;
    cr_assert_eq(peel_curl_stream(&H.snap, &H.def.curl, keep_tris, &t, &faces, &err), 0, "%s", err.msg);
    cr_assert_gt(t.n, 1000);
    cr_expect_eq(crossing_pairs(&t), 0, "%lld pairs of curl triangles cut through each other", crossing_pairs(&t));
    free(t.p);
    /* the hinge row of every side, row by row as the curls lay it out,
     * never runs back along the path */
    const PeelStations *s = &H.snap.stations[0];
    int rows = 0;
    for (int sd = 0; sd < 2; sd++) {
        PeelVec2 prev = {0, 0}, prevp = {0, 0};
        for (int j = 0; j + 1 < s->n; j++) {
            const PeelStation *a = &s->st[j], *b = &s->st[j + 1];
            int pieces = peel_station_pieces(a, b, H.def.curl.max_poly);
            for (int k = 0; k < pieces; k++) {
                PeelStationRow row = peel_station_row(a, b, (double)k / pieces);
                PeelVec2 p = row.p, hg = peel_v2_add(p, peel_v2_scale(row.n, sd ? -row.outer[sd] : row.outer[sd]));
                if (rows++ && j + k > 0) {
                    PeelVec2 step = peel_v2_sub(p, prevp);
                    if (peel_v2_len(step) > 1e-9)
                        cr_expect_geq(peel_v2_dot(peel_v2_sub(hg, prev), step), -1e-9,
                                      "side %d: the hinge runs back at (%g, %g)", sd, hg.x, hg.y);
                }
                prev = hg, prevp = p;
            }
        }
    }
    cr_expect_gt(rows, 100);
}

/* The smallest angle of triangle f, in degrees. */
static double min_angle(const PeelMesh *m, int f)
{
    double best = 180;
    for (int k = 0; k < 3; k++) {
        const double *a = &m->v[3 * (size_t)m->f[3 * f + k]], *b = &m->v[3 * (size_t)m->f[3 * f + (k + 1) % 3]],
                     *c = &m->v[3 * (size_t)m->f[3 * f + (k + 2) % 3]];
        double u[3], w[3];
        peel_v3_sub(b, a, u);
        peel_v3_sub(c, a, w);
        double l = sqrt(peel_v3_dot(u, u) * peel_v3_dot(w, w));
        if (l > 0)
            best = fmin(best, acos(fmax(-1, fmin(1, peel_v3_dot(u, w) / l))) * 180 / M_PI);
    }
    return best;
}

Test(curl, the_walls_strips_have_next_to_no_slivers)
{
    /* the wall: wide peels, cut between their owners; its strips (without
     * the rims, a band curl.thickness thin by design) have triangles with
     * an angle under 5 degrees in no more than 0.5 % */
    PeelSceneOptions o = peel_scene_options_default();
    PeelError err = {{0}};
    Run r;
    memset(&r, 0, sizeof r);
    cr_assert_eq(peel_scene_read("scenes/wall.scene", &o, &r.scene, &err), 0, "%s", err.msg);
    run_def(&r.scene.surfaces[0], &r);
    PeelCurlDef def = r.def.curl;
    def.thickness = 0;
    PeelMesh mesh;
    cr_assert_eq(peel_curl_build(&r.snap, &def, &mesh, &err), 0, "%s", err.msg);
    cr_assert_gt(mesh.nf, 10000);
    int thin = 0;
    for (int f = 0; f < mesh.nf; f++)
        thin += min_angle(&mesh, f) < 5;
    cr_expect_leq(thin, 0.005 * mesh.nf, "%d of %d triangles with an angle under 5 degrees", thin, mesh.nf);
    peel_mesh_free(&mesh);
    run_free(&r);
}

Test(curl, a_crack_that_stops_a_hair_short_of_the_border_ends_on_it)
{
    /* the shutters with 2 added to their seeds: on slat r19 a step ended
     * 6e-8 m short of the border, the next made a segment of that length
     * to it, and the curls' rows at its two ends lay on one another (180
     * degree folds, 14 pairs of coplanar triangles over each other). An
     * end that comes within 0.05 cells of the border is put on it, so
     * every other vertex keeps that far off (9 vertices were nearer
     * before); and no curl triangles of a slat cut through each other
     * (crossing_pairs does not count coplanar ones like those, so this
     * half guards the rest) */
    PeelError err = {{0}};
    Run r;
    load_seeded("scenes/shutters.scene", 2, &r);
    int near = 0, vertices = 0, crossing = 0, tris = 0;
    for (int i = 0; i < r.scene.n_surfaces; i++) {
        run_def(&r.scene.surfaces[i], &r);
        double h = r.def.cell_size, W = r.def.width, H = r.def.height;
        for (int c = 0; c < r.snap.net.n; c++) {
            const PeelCrack *k = &r.snap.net.cracks[c];
            for (int v = 0; v < k->n; v++, vertices++) {
                double d = fmin(fmin(k->pts[v].x, W - k->pts[v].x), fmin(k->pts[v].y, H - k->pts[v].y));
                if (d > 1e-12 && d < 0.05 * h - 1e-12) {
                    near++;
                    cr_log_error("%s: crack %d's vertex %d is %g from the border", r.def.name, c, v, d);
                }
            }
        }
        Tris t = {peel_map_plane(), NULL, 0, 0};
        PeelCurlDef def = r.def.curl;
        def.thickness = 0; /* the strips themselves */
        long long faces;
        cr_assert_eq(peel_curl_stream(&r.snap, &def, keep_tris, &t, &faces, &err), 0, "%s", err.msg);
        long long x = crossing_pairs(&t);
        if (x)
            cr_log_error("%s: %lld pairs of curl triangles cut through each other", r.def.name, x);
        crossing += (int)x;
        tris += t.n;
        free(t.p);
        peel_snapshot_free(&r.snap);
        peel_surface_destroy(r.surf);
        r.surf = NULL;
        memset(&r.snap, 0, sizeof r.snap);
    }
    cr_expect_gt(vertices, 1000);
    cr_expect_gt(tris, 50000);
    cr_expect_eq(near, 0, "%d of %d crack vertices a hair from the border", near, vertices);
    cr_expect_eq(crossing, 0, "%d pairs of curl triangles cut through each other", crossing);
    peel_scene_clear(&r.scene);
}

Test(hand, a_later_junction_changes_none_of_an_older_cracks_stations)
{
    /* a crack with wide peels, merged; then a younger crack joins it at a
     * point it splits a segment at (as intersect.c's peel_sim_join does): the older
     * crack's stations (where its rows go, which way they peel, how wide)
     * are what they were. They came from a merge that kept every joined
     * vertex and laid a row at a split one, so its peel turned and its rows
     * moved when younger cracks met it, and a curl could sink as the paint
     * aged */
    H.def.merge = (PeelMergeDef){.levels = 4, .max_turn = 40, .adhesion_ratio = 0.5, .max_deviation = 0.75};
    PeelGrid *g = H.grid;
    for (int i = 0; i < g->nx * g->ny; i++)
        if (fabs(peel_grid_cell_centre(g, i).y - 0.25) < 0.05)
            g->cells[i].detached = PEEL_CELL_DETACHED;
    hand_crack(0.25, 0.1, 0.9, 100, 0.001, 0.04, PEEL_END_BOUNDARY);
    hand_build(1);
    PeelStations before = H.snap.stations[0];
    PeelStation *was = malloc(sizeof *was * (size_t)before.n);
    cr_assert(was);
    memcpy(was, before.st, sizeof *was * (size_t)before.n);
    int n = before.n;
    PeelCrack *c = &H.net.cracks[0];
    int v = peel_crack_split(c, 61, 0.4);
    cr_assert_geq(v, 0);
    hand_rebuild();
    const PeelStations *after = &H.snap.stations[0];
    cr_assert_eq(after->n, n, "%d stations after the junctions, %d before", after->n, n);
    for (int j = 0; j < n; j++) {
        const PeelStation *a = &was[j], *b = &after->st[j];
        cr_expect(peel_v2_len(peel_v2_sub(a->p, b->p)) < 1e-12, "station %d moved", j);
        cr_expect(peel_v2_len(peel_v2_sub(a->n, b->n)) < 1e-12, "station %d turned", j);
        for (int sd = 0; sd < 2; sd++)
            cr_expect_float_eq(a->outer[sd], b->outer[sd], 1e-12, "station %d's strip %g, was %g", j, b->outer[sd],
                               a->outer[sd]);
    }
    free(was);
}

Test(hand, a_short_peel_rises_no_steeper_than_45_degrees)
{
    /* along a crack a strip of 4.9 mm, just too narrow to curl, and over
     * 12 mm of it 29 mm (which the owners pass lets widen 4 mm a station,
     * stations 4 mm apart): a run of four rows between two flat ones. Its
     * theta (150 degrees, radius 8 mm) used to reach its whole within a
     * third of the run, so the row next to a flat one stood higher than
     * the row spacing (a fin, whose twisted quads and rim cut through each
     * other). It now fades over no less than the length the curl rolls
     * (radius x theta), so no point is higher than its distance along the
     * crack from the run's ends */
    H.def.curl = (PeelCurlDef){.theta = 150, .sections = 4, .max_poly = 0.004, .taper = 0.03, .radius = 0.008,
                               .min_width = 0.005};
    hand_crack(0.25, 0.1, 0.9, 201, 0.001, 0.0059, PEEL_END_BOUNDARY);
    PeelCrack *c = &H.net.cracks[0];
    for (int k = 100; k < 103; k++)
        c->segs[k].wa[0] = 0.03;
    hand_build(1);
    cr_assert_gt(H.mesh.nf, 20);
    double x0 = 1e300, x1 = -1e300, top = 0;
    for (int i = 0; i < H.mesh.nv; i++) {
        x0 = fmin(x0, H.mesh.v[3 * i]);
        x1 = fmax(x1, H.mesh.v[3 * i]);
    }
    for (int i = 0; i < H.mesh.nv; i++) {
        double x = H.mesh.v[3 * i], z = H.mesh.v[3 * i + 2] - H.def.curl.offset;
        cr_expect_leq(z, fmin(x - x0, x1 - x) + 1e-9, "a curl point %g high %g from the run's end", z,
                      fmin(x - x0, x1 - x));
        top = fmax(top, z);
    }
    /* (its 29 mm narrow to nothing at 45 degrees towards the flat rows,
     * and the sheet starts a station in from them) */
    cr_expect_gt(top, 0.001, "the short peel still curls (%g high)", top);
}

/* The curl triangles that lie flat on the surface (the loose sheet before
 * it rolls), in surface coordinates, each with the hand-over it came in
 * (a crack's curls come in one or more; two cracks' never in one). */
typedef struct {
    double *p; /* 6 a triangle: x, y of its corners */
    int *chunk;
    int n, cap, chunks;
    double z;  /* the flat sheet's height (curl.offset) */
} Flat;

static int keep_flat(void *ctx, const PeelMesh *m, PeelError *err)
{
    (void)err;
    Flat *t = ctx;
    for (int f = 0; f < m->nf; f++) {
        int flat = 1;
        for (int k = 0; k < 3; k++)
            flat &= m->v[3 * (size_t)m->f[3 * f + k] + 2] <= t->z + 1e-9;
        if (!flat)
            continue;
        if (t->n == t->cap) {
            t->cap = t->cap ? 2 * t->cap : 4096;
            t->p = realloc(t->p, sizeof *t->p * 6 * (size_t)t->cap);
            t->chunk = realloc(t->chunk, sizeof *t->chunk * (size_t)t->cap);
            cr_assert(t->p && t->chunk);
        }
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 2; c++)
                t->p[6 * (size_t)t->n + 2 * k + c] = m->v[3 * (size_t)m->f[3 * f + k] + c];
        t->chunk[t->n++] = t->chunks;
    }
    t->chunks++;
    return 0;
}

/* Whether two triangles' insides overlap by more than e (no edge of
 * either separates them with that margin). */
static int flat_overlap(const double *a, const double *b, double e)
{
    const double *t[2] = {a, b};
    for (int w = 0; w < 2; w++)
        for (int k = 0; k < 3; k++) {
            const double *p = &t[w][2 * k], *q = &t[w][2 * ((k + 1) % 3)], *r = &t[w][2 * ((k + 2) % 3)];
            double nx = q[1] - p[1], ny = p[0] - q[0], l = hypot(nx, ny);
            if (l < 1e-15)
                return 0;
            nx /= l, ny /= l;
            double side = (r[0] - p[0]) * nx + (r[1] - p[1]) * ny, sg = side < 0 ? -1 : 1;
            /* the other triangle on the far side of this edge (within e) */
            double hi = -1e300;
            for (int j = 0; j < 3; j++)
                hi = fmax(hi, sg * ((t[1 - w][2 * j] - p[0]) * nx + (t[1 - w][2 * j + 1] - p[1]) * ny));
            if (hi <= e)
                return 0;
        }
    return 1;
}

/* Pairs of flat triangles from different hand-overs that overlap. */
static long long flat_overlaps(const Flat *t, double e)
{
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300}, size = 0;
    for (int i = 0; i < t->n; i++)
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 2; c++) {
                double v = t->p[6 * (size_t)i + 2 * k + c];
                lo[c] = fmin(lo[c], v), hi[c] = fmax(hi[c], v);
                size = fmax(size, fabs(v - t->p[6 * (size_t)i + c]));
            }
    double b = fmax(size, 1e-9);
    int g[2];
    for (int c = 0; c < 2; c++)
        g[c] = (int)fmin(1024, floor((hi[c] - lo[c]) / b) + 1);
    /* each triangle in the bucket of its box's low corner; pairs looked up
     * in the neighbouring buckets (boxes are at most one bucket wide) */
    int *head = malloc(sizeof *head * (size_t)g[0] * g[1]), *next = malloc(sizeof *next * (size_t)(t->n + 1));
    cr_assert(head && next);
    for (long i = 0; i < (long)g[0] * g[1]; i++)
        head[i] = -1;
    int (*cell)[2] = malloc(sizeof *cell * (size_t)(t->n + 1));
    cr_assert(cell);
    for (int i = 0; i < t->n; i++) {
        for (int c = 0; c < 2; c++) {
            double mn = fmin(t->p[6 * (size_t)i + c], fmin(t->p[6 * (size_t)i + 2 + c], t->p[6 * (size_t)i + 4 + c]));
            cell[i][c] = (int)fmin(g[c] - 1, floor((mn - lo[c]) / b));
        }
        long k = (long)cell[i][1] * g[0] + cell[i][0];
        next[i] = head[k];
        head[k] = i;
    }
    long long pairs = 0;
    for (int i = 0; i < t->n; i++)
        for (int dy = -1; dy <= 1; dy++)
            for (int dx = -1; dx <= 1; dx++) {
                int x = cell[i][0] + dx, y = cell[i][1] + dy;
                if (x < 0 || y < 0 || x >= g[0] || y >= g[1])
                    continue;
                for (int j = head[(long)y * g[0] + x]; j >= 0; j = next[j])
                    if (j > i && t->chunk[j] != t->chunk[i] && flat_overlap(&t->p[6 * (size_t)i], &t->p[6 * (size_t)j], e))
                        pairs++;
            }
    free(head);
    free(next);
    free(cell);
    return pairs;
}

Test(curl, no_two_cracks_lay_their_loose_sheets_over_each_other)
{
    /* the wall with 4 added to its seeds: a younger crack runs through the
     * edge of an older one's wide peel, and where one of its rows was cut
     * at the older strip and the next was not, the quad between them lay
     * over the older sheet (11 pairs of flat triangles). The owners pass
     * now cuts the strip as the quads between rows lay it, too. With 1
     * added: at a T-junction the younger crack's opening lies under the
     * older one's strip, and rows towards the younger one's point, before
     * the first of the owners' cuts, laid paint there (66 pairs): where the
     * owners cut a station's strip the sheet starts at that cut. With 1
     * added and adhesion 0.66: a younger crack whose path crosses an older
     * one's strip edge where its own strip narrows to nothing, and the
     * curl's rows towards that point (curl.c) reached 0.5 mm over the older
     * sheet (90 pairs): a station without a strip whose opening reaches an
     * older strip counts as cut */
    static const int seeds[3] = {4, 1, 1};
    static const double adhesion[3] = {0, 0, 0.66};
    for (int k = 0; k < 3; k++) {
        PeelError err = {{0}};
        Run r;
        load_seeded("scenes/wall.scene", seeds[k], &r);
        if (adhesion[k] > 0)
            r.scene.surfaces[0].paint.adhesion.value = adhesion[k];
        run_def(&r.scene.surfaces[0], &r);
        PeelCurlDef def = r.def.curl;
        def.thickness = 0;
        Flat t = {.z = def.offset};
        long long faces;
        cr_assert_eq(peel_curl_stream(&r.snap, &def, keep_flat, &t, &faces, &err), 0, "%s", err.msg);
        cr_assert_gt(t.n, 10000, "%d flat triangles", t.n);
        long long x = flat_overlaps(&t, 1e-9);
        cr_expect_eq(x, 0, "seed +%d (adhesion %g): %lld pairs of flat curl triangles of two cracks over each other",
                     seeds[k], adhesion[k] > 0 ? adhesion[k] : r.scene.surfaces[0].paint.adhesion.value, x);
        free(t.p);
        free(t.chunk);
        run_free(&r);
    }
}

/* ---- the stations' passes (stations.h) and the owners' index (own.h) ---- */

/* A copy of crack c's stations. */
static PeelStation *stations_copy(const PeelStations *s)
{
    PeelStation *c = malloc(sizeof *c * (size_t)(s->n > 0 ? s->n : 1));
    cr_assert(c);
    memcpy(c, s->st, sizeof *c * (size_t)s->n);
    return c;
}

Test(hand, the_owners_index_cuts_a_row_at_an_older_strip_and_writes_no_station)
{
    /* an older crack with 2 cm of loose paint each side, a younger one 3
     * cm above it with 5 cm */
    hand_crack(0.20, 0.1, 0.9, 80, 0.001, 0.02, PEEL_END_BOUNDARY);
    hand_crack(0.23, 0.1, 0.9, 80, 0.001, 0.05, PEEL_END_BOUNDARY);
    hand_build(0);
    PeelStation *before[2] = {stations_copy(&H.snap.stations[0]), stations_copy(&H.snap.stations[1])};
    PeelMap map = peel_surface_map(&H.def);
    PeelOwners *o = NULL;
    cr_assert_eq(peel_owners_create(H.snap.stations, 2, &map, H.def.width, H.def.height, H.def.wrap, H.def.cell_size,
                                    H.def.curl.max_poly, &o), 0);
    cr_assert(o);
    const PeelStation *young = &H.snap.stations[1].st[H.snap.stations[1].n / 2];
    const PeelStation *old = &H.snap.stations[0].st[H.snap.stations[0].n / 2];
    /* the younger crack's row down stops short of the older strip (y 0.22,
     * less the gap; the cracks wave by 2 mm) */
    double t = peel_owners_row_clip(o, 1, young->s, young->p, peel_v2_scale(young->n, -1), 0.05);
    cr_expect(t > 0.004 && t < 0.014, "the younger crack's row cut at %g", t);
    /* the older crack's row up is whole: paint loose before the younger
     * crack came is not the younger one's */
    double u = peel_owners_row_clip(o, 0, old->s, old->p, old->n, 0.05);
    cr_expect_float_eq(u, 0.05, 1e-12, "the older crack's row cut at %g", u);
    peel_owners_destroy(o);
    for (int c = 0; c < 2; c++) {
        cr_expect_eq(memcmp(before[c], H.snap.stations[c].st, sizeof *before[c] * (size_t)H.snap.stations[c].n), 0,
                     "crack %d's stations written by the index", c);
        free(before[c]);
    }
    /* nothing to cut: no index */
    cr_expect_eq(peel_owners_create(H.snap.stations, 0, &map, H.def.width, H.def.height, H.def.wrap, H.def.cell_size,
                                    H.def.curl.max_poly, &o), 0);
    cr_expect_null(o);
}

Test(hand, stations_opened_part_way_are_the_same_strips_nearer_the_crack)
{
    hand_crack(0.25, 0.1, 0.9, 80, 0.002, 0.03, PEEL_END_FREE);
    hand_build(0);
    PeelMap map = peel_surface_map(&H.def);
    PeelStations *full = NULL, *half = NULL;
    cr_assert_eq(peel_stations_build(&H.def, &map, &H.snap.net, &H.snap.merged, &H.snap.flakes, 1, NULL, &full), 0);
    cr_assert_eq(peel_stations_build(&H.def, &map, &H.snap.net, &H.snap.merged, &H.snap.flakes, 0.5, NULL, &half), 0);
    /* opened all the way: the snapshot's own stations */
    cr_assert_eq(full[0].n, H.snap.stations[0].n);
    cr_expect_eq(memcmp(full[0].st, H.snap.stations[0].st, sizeof *full[0].st * (size_t)full[0].n), 0);
    cr_assert_eq(half[0].n, full[0].n);
    for (int j = 0; j < full[0].n; j++) {
        const PeelStation *a = &full[0].st[j], *b = &half[0].st[j];
        cr_expect(a->p.x == b->p.x && a->p.y == b->p.y && a->s == b->s, "station %d moved", j);
        for (int sd = 0; sd < 2; sd++) {
            cr_expect_float_eq(b->wc[sd], 0.5 * a->wc[sd], 1e-15, "station %d's opening", j);
            /* the hinge where it was, less the half of the opening not open yet */
            cr_expect_float_eq(b->outer[sd], a->outer[sd] - 0.5 * a->wc[sd], 1e-15, "station %d's strip", j);
        }
    }
    peel_stations_free(full, H.snap.net.n);
    peel_stations_free(half, H.snap.net.n);
}
