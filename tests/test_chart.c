/* The mesh shape: the OBJ reader, the chart laid out from the uvs, the
 * simulation on it with each triangle's scale, the curls mapped back. */
#include "support.h"

#include "shape/chart.h"
#include "out/curl.h"
#include "shape/map.h"

/* ---- meshes made here ---- */

typedef struct {
    int nv, nt;
    double *pos, *uv;
    int *tri;
} Mesh;

static void mesh_alloc(Mesh *m, int nv, int nt)
{
    m->nv = nv, m->nt = nt;
    m->pos = calloc((size_t)nv * 3, sizeof *m->pos);
    m->uv = calloc((size_t)nv * 2, sizeof *m->uv);
    m->tri = calloc((size_t)nt * 3, sizeof *m->tri);
    cr_assert(m->pos && m->uv && m->tri);
}

static void mesh_free(Mesh *m)
{
    free(m->pos);
    free(m->uv);
    free(m->tri);
}

/* A grid of (ns + 1) x (nt + 1) vertices over s, t in [0, 1], each quad
 * two triangles counter-clockwise in (s, t) (clockwise with flip); place()
 * gives the point and the uv. The charts take their normals from the
 * winding (counter-clockwise outwards). */
typedef void (*Place)(double s, double t, const void *arg, double p[3], double uv[2]);

static void mesh_grid(Mesh *m, int ns, int nt, int flip, Place place, const void *arg)
{
    mesh_alloc(m, (ns + 1) * (nt + 1), 2 * ns * nt);
    for (int j = 0; j <= nt; j++)
        for (int i = 0; i <= ns; i++) {
            int v = j * (ns + 1) + i;
            place((double)i / ns, (double)j / nt, arg, &m->pos[3 * v], &m->uv[2 * v]);
        }
    for (int j = 0, f = 0; j < nt; j++)
        for (int i = 0; i < ns; i++) {
            int a = j * (ns + 1) + i, b = a + 1, c = a + ns + 1, d = c + 1;
            int q[6] = {a, b, d, a, d, c};
            if (flip)
                q[1] = d, q[2] = b, q[4] = c, q[5] = d;
            memcpy(&m->tri[3 * f], q, sizeof q);
            f += 2;
        }
}

/* flat paint in the x-y plane: x = s W, y = t H, uv the same */
static void place_flat(double s, double t, const void *arg, double p[3], double uv[2])
{
    const double *wh = arg;
    p[0] = s * wh[0], p[1] = t * wh[1], p[2] = 0;
    uv[0] = p[0], uv[1] = p[1];
}

/* flat paint as place_flat, its uvs squeezed: v = y / 3 */
static void place_squeezed(double s, double t, const void *arg, double p[3], double uv[2])
{
    place_flat(s, t, arg, p, uv);
    uv[1] /= 3;
}

/* a flat annulus sector r in [r0, r1], angle in [0, pi / 2], its uvs
 * log-polar (u = angle, v = ln r): conformal, lengths on it r times the
 * chart's, so the chart is stretched 4 x one end to the other */
static void place_annulus(double s, double t, const void *arg, double p[3], double uv[2])
{
    const double *rr = arg;
    double a = s * M_PI / 2, lr = log(rr[0]) + t * (log(rr[1]) - log(rr[0])), r = exp(lr);
    p[0] = -r * sin(a), p[1] = r * cos(a), p[2] = 0;
    uv[0] = a, uv[1] = lr;
}

/* a cylinder of radius r and height h about y, u round from -z towards +x
 * (the cylinder shape's frame), uvs conformal (u = angle r, v = y); with
 * mirror the uvs run the other way round (v down) */
typedef struct {
    double r, h;
    int mirror;
} Tube;

static void place_tube(double s, double t, const void *arg, double p[3], double uv[2])
{
    const Tube *tb = arg;
    double a = 2 * M_PI * s;
    p[0] = tb->r * sin(a), p[1] = t * tb->h, p[2] = -tb->r * cos(a);
    uv[0] = a * tb->r, uv[1] = (tb->mirror ? 1 - t : t) * tb->h;
}

static void chart_of(const Mesh *m, PeelChart *c)
{
    PeelError err = {{0}};
    cr_assert_eq(peel_chart_build(m->nv, m->pos, m->uv, NULL, m->nt, m->tri, c, &err), 0, "%s", err.msg);
}

/* The chart of an ns x nt grid placed by place (the chart keeps copies). */
static void chart_of_grid(PeelChart *c, int ns, int nt, Place place, const void *arg)
{
    Mesh m;
    mesh_grid(&m, ns, nt, 0, place, arg);
    chart_of(&m, c);
    mesh_free(&m);
}

/* A surface def on the chart: the flat panel's paint. */
static PeelSurfaceDef mesh_def(PeelChart *c, int seed, double h)
{
    PeelSurfaceDef d = flat_panel(seed, h);
    d.shape = PEEL_SHAPE_MESH;
    d.chart = c;
    d.width = c->width;
    d.height = c->height;
    d.cell_size = h;
    cr_assert_eq(peel_surface_def_resolve(&d), 0);
    return d;
}

/* Segment a-b of a crack, its ends mapped onto the object (into pa, pb):
 * its length there. */
static double object_segment(const PeelChart *c, PeelVec2 a, PeelVec2 b, double pa[3], double pb[3])
{
    double d[3];
    peel_chart_point(c, (double[3]){a.x, a.y, 0}, pa);
    peel_chart_point(c, (double[3]){b.x, b.y, 0}, pb);
    peel_v3_sub(pa, pb, d);
    return sqrt(peel_v3_dot(d, d));
}

/* The cracks' length on the object, and in along[k] the sum over their
 * segments of |the change in coordinate k| there. */
static double object_lengths(const PeelNetwork *net, const PeelChart *c, double along[3])
{
    double len = 0;
    along[0] = along[1] = along[2] = 0;
    for (int i = 0; i < net->n; i++)
        for (int p = 0; p + 1 < net->cracks[i].n; p++) {
            double a[3], b[3];
            len += object_segment(c, net->cracks[i].pts[p], net->cracks[i].pts[p + 1], a, b);
            for (int k = 0; k < 3; k++)
                along[k] += fabs(a[k] - b[k]);
        }
    return len;
}

/* Crack length on the object per square metre of it, where the chart's
 * scale is below split (part 0) and where it is not (part 1): each
 * segment's surface length times the scale at its middle, over the area of
 * the triangles of that part. */
static void object_density(const PeelNetwork *net, const PeelChart *c, double split, double out[2])
{
    double len[2] = {0, 0}, area[2] = {0, 0};
    for (int i = 0; i < net->n; i++) {
        const PeelCrack *k = &net->cracks[i];
        for (int p = 0; p + 1 < k->n; p++) {
            PeelVec2 mid = peel_v2_lerp(k->pts[p], k->pts[p + 1], 0.5);
            double s = peel_chart_scale_at(c, mid.x, mid.y);
            len[s >= split] += peel_v2_len(peel_v2_sub(k->pts[p + 1], k->pts[p])) * s;
        }
    }
    for (int t = 0; t < c->nt; t++) {
        const int *v = &c->tri[3 * t];
        double e1[3], e2[3];
        for (int q = 0; q < 3; q++)
            e1[q] = c->pos[3 * v[1] + q] - c->pos[3 * v[0] + q], e2[q] = c->pos[3 * v[2] + q] - c->pos[3 * v[0] + q];
        double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
        area[c->tscale[t] >= split] += 0.5 * sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    }
    for (int k = 0; k < 2; k++)
        out[k] = area[k] > 0 ? len[k] / area[k] : 0;
}

/* ---- the reader ---- */

Test(chart, reads_an_obj_of_quads_with_negative_indices_and_normals)
{
    const char *obj = "# two quads, 2 x 1 m, paint towards -z\n"
                      "o board\nv 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
                      "vt 0 0\nvt 0.5 0\nvt 1 0\nvt 0 0.5\nvt 0.5 0.5\nvt 1 0.5\nvn 0 0 -1\n"
                      "usemtl paint\ns off\nf 1/1/1 2/2/1 5/5/1 4/4/1\nf -5/-5/-1 -4/-4/-1 -1/-1/-1 -2/-2/-1\n";
    PeelChart c;
    PeelError err = {{0}};
    cr_assert_eq(peel_chart_read_obj(write_tmp("quads.obj", obj), 1, &c, &err), 0, "%s", err.msg);
    cr_expect_eq(c.nt, 4);
    cr_expect_eq(c.nv, 6, "corners of the same v/vt/vn are one vertex: %d", c.nv);
    cr_expect(fabs(c.area - 2) < 1e-12, "area %g", c.area);
    /* uvs over half the box's height: the chart is laid out at the object's size */
    cr_expect(fabs(c.width - 2) < 1e-12 && fabs(c.height - 1) < 1e-12, "%g x %g", c.width, c.height);
    cr_expect(fabs(c.scale_min - 1) < 1e-12 && fabs(c.scale_max - 1) < 1e-12);
    cr_expect(!c.wrap && !c.mirrored && c.anisotropic == 0);
    peel_chart_free(&c);
    /* the same with the paint towards +z: the uvs run the other way round */
    char flipped[1024];
    snprintf(flipped, sizeof flipped, "%s", obj);
    char *n = strstr(flipped, "vn 0 0 -1");
    n[7] = ' ', n[8] = '1';
    cr_assert_eq(peel_chart_read_obj(write_tmp("quads2.obj", flipped), 1, &c, &err), 0, "%s", err.msg);
    cr_expect(c.mirrored);
    peel_chart_free(&c);
    /* in millimetres, the positions are scaled into metres */
    cr_assert_eq(peel_chart_read_obj(write_tmp("quads.obj", obj), 0.001, &c, &err), 0, "%s", err.msg);
    cr_expect(fabs(c.width - 0.002) < 1e-15, "%g", c.width);
    peel_chart_free(&c);
}

Test(chart, a_bad_obj_is_refused_with_its_line)
{
    static const struct {
        const char *text, *want;
    } bad[] = {
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", ":4: a face without uvs"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 4/1\n", ":5: a face refers to a vertex not given before it"},
        {"v 0 0 0\nv 1 x 0\n", ":2: 'v ' needs 3 finite numbers"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nf 1/1 2/2\n", ":6: a face needs at least three corners"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n", "no area in its uvs"},
        {"v 0 0 0\nvt 0 0\n", "the mesh has no faces"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1/x 3/1\n", ":5: a face corner must be v/vt or v/vt/vn"},
        /* indices past what a long holds (strtol gives LONG_MIN / LONG_MAX) */
        {"v 0 0 0\nvt 0 0\nf -9223372036854775809/1 1/1 1/1\n", ":3: a face refers to a vertex not given before it"},
        {"v 0 0 0\nvt 0 0\nf 1/1 1/99999999999999999999 1/1\n", ":3: a face refers to a uv not given before it"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        PeelChart c;
        PeelError err = {{0}};
        const char *path = write_tmp("bad.obj", bad[i].text);
        cr_expect_eq(peel_chart_read_obj(path, 1, &c, &err), -1, "case %zu read", i);
        cr_expect(strstr(err.msg, bad[i].want) && strstr(err.msg, path), "case %zu: '%s'", i, err.msg);
    }
    PeelChart c;
    PeelError err = {{0}};
    cr_expect_eq(peel_chart_read_obj("/nonexistent/x.obj", 1, &c, &err), -1);
    cr_expect(strstr(err.msg, "/nonexistent/x.obj: cannot open the mesh"), "%s", err.msg);
}

Test(chart, locates_a_point_on_its_triangle_and_off_the_chart_on_the_nearest)
{
    /* a triangle of a square: the other half of the box is off the chart */
    double pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, uv[6] = {0, 0, 1, 0, 0, 1};
    int tri[3] = {0, 1, 2};
    PeelChart c;
    PeelError err = {{0}};
    cr_assert_eq(peel_chart_build(3, pos, uv, NULL, 1, tri, &c, &err), 0, "%s", err.msg);
    double b[3];
    cr_expect_eq(peel_chart_locate(&c, 0.2 * c.width, 0.3 * c.height, 1, b), 0);
    cr_expect(fabs(b[1] - 0.2) < 1e-12 && fabs(b[2] - 0.3) < 1e-12, "%g %g", b[1], b[2]);
    cr_expect_eq(peel_chart_locate(&c, 0.8 * c.width, 0.8 * c.height, 1, b), -1, "off the chart");
    cr_expect_eq(peel_chart_locate(&c, 0.8 * c.width, 0.8 * c.height, 0, b), 0, "the nearest");
    double p[3];
    peel_chart_point(&c, (double[3]){0.25 * c.width, 0.25 * c.height, 0.01}, p);
    /* the face normal of a counter-clockwise triangle in x-y is +z */
    cr_expect(fabs(p[0] - 0.25) < 1e-12 && fabs(p[1] - 0.25) < 1e-12 && fabs(p[2] - 0.01) < 1e-12, "%g %g %g", p[0], p[1], p[2]);
    peel_chart_free(&c);
}

/* ---- the simulation on a chart ---- */

Test(chart, cracks_are_as_dense_on_a_strongly_stretched_chart_as_on_an_undistorted_one)
{
    /* the flat panel's paint on a flat square with uvs = positions, and on
     * a flat annulus sector whose log-polar chart stretches lengths 4 x
     * from its inner edge to its outer (16 x in area): the crack length per
     * square metre of the object, on the least stretched half of the
     * annulus and on the most, each within 20 % of the square's (without
     * the scale, the cracks would lie as densely on the chart everywhere,
     * so twice as densely on the object at the inner edge as at the outer) */
    double wh[2] = {0.6, 0.6}, rr[2] = {0.15, 0.6};
    PeelChart cf, cr;
    chart_of_grid(&cf, 24, 24, place_flat, wh);
    chart_of_grid(&cr, 48, 32, place_annulus, rr);
    cr_expect(cr.scale_max / cr.scale_min > 3.5, "the annulus's chart is stretched %g x", cr.scale_max / cr.scale_min);
    cr_expect(cr.anisotropic < 0.01, "log-polar is conformal: %g anisotropic", cr.anisotropic);
    double split = sqrt(cr.scale_min * cr.scale_max), flat_d = 0, ring_d[2] = {0, 0};
    int seeds = 3;
    for (int s = 0; s < seeds; s++) {
        PeelSurfaceDef d = mesh_def(&cf, s, 0.004);
        Run r;
        memset(&r, 0, sizeof r);
        run_def(&d, &r);
        double fd[2];
        object_density(&r.snap.net, &cf, 0, fd);
        flat_d += fd[1] / seeds;
        run_free(&r);
        d = mesh_def(&cr, s, 0.004);
        memset(&r, 0, sizeof r);
        run_def(&d, &r);
        double rd[2];
        object_density(&r.snap.net, &cr, split, rd);
        ring_d[0] += rd[0] / seeds, ring_d[1] += rd[1] / seeds;
        run_free(&r);
    }
    for (int k = 0; k < 2; k++) {
        cr_expect(ring_d[k] > 0.8 * flat_d && ring_d[k] < 1.2 * flat_d,
                  "crack length per m2 on the annulus's %s stretched half %g, on the square %g (ratio %g)",
                  k ? "most" : "least", ring_d[k], flat_d, ring_d[k] / flat_d);
    }
    peel_chart_free(&cf);
    peel_chart_free(&cr);
}

Test(chart, a_tube_mesh_closes_round_and_its_curls_lie_outside_it_painted_side_up)
{
    for (int mirror = 0; mirror < 2; mirror++) {
        Tube tb = {0.05, 0.4, mirror};
        int na = 40;
        Mesh m;
        mesh_grid(&m, na, 8, 1, place_tube, &tb); /* outwards */
        PeelChart c;
        chart_of(&m, &c);
        cr_expect(c.wrap, "the tube's chart closes round");
        cr_expect_eq(c.mirrored, mirror);
        PeelSurfaceDef d = mesh_def(&c, 7, 0.003);
        d.paint.relax_dist.value = 0.03;
        d.paint.adhesion.value = 0.85;
        d.sim.max_cracks = 60;
        /* smooth paths: the rough wander (the default) is laid on the
         * object's own metric, which the 40 facets' chart gives a little
         * differently from the true cylinder's, so the curls compared
         * face for face below would differ by that alone */
        d.rough.amplitude = 0;
        cr_assert_eq(peel_surface_def_resolve(&d), 0);
        cr_expect(d.wrap[0] && !d.wrap[1], "u wraps");
        double n = d.width / d.cell_size;
        cr_expect(fabs(n - floor(n + 0.5)) < 1e-9, "%g cells round", n);
        Run r;
        memset(&r, 0, sizeof r);
        run_def(&d, &r);
        /* a crack crosses the seam: one crack whose path runs past u = 0 or W */
        int crossing = 0;
        for (int k = 0; k < r.snap.net.n; k++)
            for (int p = 0; p < r.snap.net.cracks[k].n; p++)
                if (r.snap.net.cracks[k].pts[p].x < 0 || r.snap.net.cracks[k].pts[p].x > d.width) {
                    crossing++;
                    break;
                }
        cr_expect_gt(crossing, 0, "no crack crosses the seam");
        Reach o = reach_of(peel_map_mesh(&c), 'y');
        PeelError err = {{0}};
        long long faces;
        cr_assert_eq(peel_curl_stream(&r.snap, &d.curl, reach_sink, &o, &faces, &err), 0, "%s", err.msg);
        cr_assert_gt(o.nv, 100, "curls: %lld vertices", o.nv);
        /* the mesh's facets are a polygon round the circle: the nearest
         * the object comes to the axis is the middle of a facet */
        double inner = tb.r * cos(M_PI / na);
        cr_expect(o.rmin >= inner - 1e-9, "a curl vertex at %g inside the tube (%g)", o.rmin, inner);
        /* the underside shows only where it does on the cylinder shape of
         * the same size and paint (a strip that folds over: issue 12) */
        PeelSurfaceDef dc = d;
        dc.shape = PEEL_SHAPE_CYLINDER, dc.chart = NULL, dc.radius = tb.r;
        cr_assert_eq(peel_surface_def_resolve(&dc), 0);
        Run rc;
        memset(&rc, 0, sizeof rc);
        run_def(&dc, &rc);
        Reach oc = reach_of(peel_map_cylinder(tb.r), 'y');
        cr_assert_eq(peel_curl_stream(&rc.snap, &dc.curl, reach_sink, &oc, &faces, &err), 0, "%s", err.msg);
        cr_expect_eq(o.faces, oc.faces, "the same curls as on the cylinder shape");
        cr_expect(o.wrong <= oc.wrong + o.faces / 2000, "mirror %d: %lld of %lld faces would show the underside on top (%lld on the cylinder)",
                  mirror, o.wrong, o.faces, oc.wrong);
        run_free(&rc);
        run_free(&r);
        peel_chart_free(&c);
        mesh_free(&m);
    }
}

/* ---- in a scene ---- */

Test(chart, a_scene_reads_its_mesh_beside_it_and_sizes_the_surface_by_it)
{
    double wh[2] = {0.3, 0.2};
    Mesh m;
    mesh_grid(&m, 3, 2, 0, place_flat, wh);
    char path[512];
    snprintf(path, sizeof path, "%s/board.obj", tmp_dir());
    FILE *f = fopen(path, "w");
    cr_assert(f);
    for (int i = 0; i < m.nv; i++)
        fprintf(f, "v %.9g %.9g %.9g\nvt %.9g %.9g\n", m.pos[3 * i], m.pos[3 * i + 1], m.pos[3 * i + 2], m.uv[2 * i] / 0.3,
                m.uv[2 * i + 1] / 0.3);
    for (int t = 0; t < m.nt; t++)
        fprintf(f, "f %d/%d %d/%d %d/%d\n", m.tri[3 * t] + 1, m.tri[3 * t] + 1, m.tri[3 * t + 1] + 1, m.tri[3 * t + 1] + 1,
                m.tri[3 * t + 2] + 1, m.tri[3 * t + 2] + 1);
    fclose(f);
    mesh_free(&m);
    PeelScene sc;
    PeelError err = {{0}};
    cr_assert_eq(load_text("surfaces = ({ name = \"b\"; shape = { type = \"mesh\"; file = \"board.obj\"; }; cell_size = 0.01; });",
                           &sc, &err, NULL, 0),
                 0, "%s", err.msg);
    const PeelSurfaceDef *d = &sc.surfaces[0];
    cr_expect_eq(d->shape, PEEL_SHAPE_MESH);
    cr_expect(fabs(d->width - 0.3) < 1e-9 && fabs(d->height - 0.2) < 1e-9, "%g x %g", d->width, d->height);
    cr_expect(!d->wrap[0] && !d->wrap[1]);
    char *text = print_scene_text(&sc);
    cr_expect(strstr(text, "shape = { type = \"mesh\"; file = \"board.obj\"; };"), "%s", text);
    cr_expect(!strstr(text, "\n    width =") && !strstr(text, "\n    height ="), "a mesh's size is not printed: %s", text);
    free(text);
    peel_scene_clear(&sc);
    /* uvs squeezed 4 x in v: a warning that the cells are long one way */
    snprintf(path, sizeof path, "%s/squeezed.obj", tmp_dir());
    f = fopen(path, "w");
    cr_assert(f);
    fputs("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 0.25\nvt 0 0.25\nf 1/1 2/2 3/3 4/4\n", f);
    fclose(f);
    cr_assert_eq(load_text("surfaces = ({ name = \"q\"; shape = { type = \"mesh\"; file = \"squeezed.obj\"; }; cell_size = 0.05;"
                           " paint = { relax_dist = 0.05; }; });",
                           &sc, &err, NULL, 0),
                 0, "%s", err.msg);
    cr_expect_eq(sc.n_warnings, 1);
    cr_expect(strstr(sc.warnings[0], "surface 'q': the uvs of 'squeezed.obj' stretch 100 % of its area over 3 x"), "%s", sc.warnings[0]);
    peel_scene_clear(&sc);
    /* a size of its own is refused, and so is a file that is not there */
    cr_expect_eq(load_text("surfaces = ({ shape = { type = \"mesh\"; file = \"board.obj\"; }; width = 1.0; });", &sc, &err, NULL, 0), -1);
    cr_expect(strstr(err.msg, ":1: a mesh's size is its uv chart's"), "%s", err.msg);
    cr_expect_eq(load_text("surfaces = ({ name = \"s\";\n shape = { type = \"mesh\"; file = \"none.obj\"; }; });", &sc, &err, NULL, 0), -1);
    cr_expect(strstr(err.msg, ":2: 'shape.file' (surface 's'): ") && strstr(err.msg, "none.obj: cannot open the mesh"), "%s", err.msg);
}

/* ---- the box and the sphere ---- */

/* The scene text of a shape with the flat panel's kind of paint. */
static void run_shape(const char *shape, double h, double dr, int seed, Run *r)
{
    char text[1024];
    snprintf(text, sizeof text,
             "surfaces = ({ name = \"s\"; shape = %s; cell_size = %g; seed = %d;"
             " paint = { stress = 1.0; strength_break = { value = 0.85; noise = { scale = 0.08; amplitude = 0.2; }; };"
             " relax_dist = %g; adhesion = { value = 0.9; noise = { scale = 0.1; amplitude = 0.1; }; }; };"
             " sim = { max_cracks = 100000; }; mask = { width = 64; }; });",
             shape, h, seed, dr);
    run_text(text, r);
}

Test(chart, a_sphere_has_cells_of_one_size_and_cracks_as_dense_at_the_poles_as_at_the_equator)
{
    PeelError err_of_run = {{0}};
    double R = 0.2, len[2] = {0, 0};
    for (int seed = 1; seed <= 2; seed++) {
        Run r;
        run_shape("{ type = \"sphere\"; radius = 0.2; }", 0.003, 0.03, seed, &r);
        const PeelChart *c = r.def.chart;
        cr_assert(c && r.def.shape == PEEL_SHAPE_SPHERE && r.def.wrap[0]);
        cr_expect(fabs(c->area - 4 * M_PI * R * R) / (4 * M_PI * R * R) < 0.01, "area %g", c->area);
        if (seed == 1) {
            /* a cell's area on the sphere: h^2 times its triangle's scale squared */
            double amin = 1e300, amax = 0;
            int nx, ny;
            peel_grid_dims(r.grid, &nx, &ny);
            for (int cell = 0; cell < nx * ny; cell++) {
                PeelVec2 q = peel_grid_cell_centre(r.grid, cell);
                double b[3];
                int t = peel_chart_locate(c, q.x, q.y, 1, b);
                cr_expect_eq(t < 0, peel_grid_off_chart(r.grid, cell), "cell %d: on the chart %d", cell, t >= 0);
                if (t < 0)
                    continue;
                double a = r.def.cell_size * r.def.cell_size * c->tscale[t] * c->tscale[t];
                amin = fmin(amin, a), amax = fmax(amax, a);
            }
            cr_expect(amax <= 2 * amin, "cells from %g to %g m2 on the sphere", amin, amax);
        }
        /* the curls lie on the sphere, none inside it (beyond the facets'
         * depth under it, 24 to a quarter round) and none floating off */
        Reach os = reach_of(peel_map_mesh(c), 'o');
        long long faces;
        cr_assert_eq(peel_curl_stream(&r.snap, &r.def.curl, reach_sink, &os, &faces, &err_of_run), 0, "%s", err_of_run.msg);
        /* a facet's depth under the sphere: half a quad's diagonal, the
         * quad as large as the chart's scale makes it (and a tenth more) */
        double sag = R * (1 - cos(M_PI / 2 / PEEL_SPHERE_QUADS * sqrt(0.5) * c->scale_max * 1.1));
        cr_expect_gt(os.nv, 100);
        cr_expect(os.rmin >= R - sag, "a curl vertex at %g from the centre of a sphere of %g", os.rmin, R);
        cr_expect(os.rmax <= R + 2.5 * r.def.curl.radius + r.def.curl.offset + r.def.curl.thickness, "a curl reaches %g", os.rmax);
        /* crack length on the sphere in the caps past 60 degrees of
         * latitude, and in the band within 30 degrees of the equator */
        for (int k = 0; k < r.snap.net.n; k++) {
            const PeelCrack *cr = &r.snap.net.cracks[k];
            for (int p = 0; p + 1 < cr->n; p++) {
                double a[3], b[3], d = object_segment(c, cr->pts[p], cr->pts[p + 1], a, b);
                double lat = asin(fmin(1, fabs(a[1] + b[1]) / 2 / R)) * 180 / M_PI;
                if (d > 0.02)
                    continue; /* a segment across the seam's two images */
                if (lat > 60)
                    len[0] += d;
                else if (lat < 30)
                    len[1] += d;
            }
        }
        run_free(&r);
    }
    double caps = 2 * 2 * M_PI * R * R * (1 - sin(M_PI / 3)), band = 2 * 2 * M_PI * R * R * sin(M_PI / 6);
    double ratio = (len[0] / caps) / (len[1] / band);
    cr_expect(ratio > 0.8 && ratio < 1.2, "crack length per m2: caps %g, equator %g (ratio %g)", len[0] / caps,
              len[1] / band, ratio);
}

Test(chart, a_boxs_cracks_run_on_round_its_edges_and_its_corners_show_no_board)
{
    Run r;
    run_shape("{ type = \"box\"; size = [0.3, 0.2, 0.25]; }", 0.003, 0.03, 3, &r);
    const PeelChart *c = r.def.chart;
    cr_assert(c && r.def.shape == PEEL_SHAPE_BOX);
    cr_expect(fabs(r.def.width - 1.1) < 1e-9 && fabs(r.def.height - 0.7) < 1e-9, "%g x %g", r.def.width, r.def.height);
    cr_expect(r.def.wrap[0] && !r.def.wrap[1], "the four sides close round");
    cr_expect(fabs(c->scale_min - 1) < 1e-9 && fabs(c->scale_max - 1) < 1e-9, "a box's faces are flat and unstretched");
    /* a crack with points on two faces: over an edge of the box */
    int across = 0;
    for (int k = 0; k < r.snap.net.n; k++) {
        const PeelCrack *cr = &r.snap.net.cracks[k];
        int face0 = -1;
        for (int p = 0; p < cr->n; p++) {
            double n[3], eu[3], ev[3];
            peel_chart_frame(c, cr->pts[p].x, cr->pts[p].y, eu, ev, n);
            int face = (int)floor(n[0] + 0.5) + 3 * (int)floor(n[1] + 0.5) + 9 * (int)floor(n[2] + 0.5);
            if (face0 == -1)
                face0 = face + 100;
            else if (face + 100 != face0) {
                across++;
                break;
            }
        }
    }
    cr_expect_gt(across, 0, "no crack runs over an edge of the box");
    /* a closed box has no border: every boundary end lies at a seam (an
     * edge the chart does not join), and a crack goes on across it, so
     * another crack's end is at the same place on the box (bar the rest
     * that found the other side cracked already) */
    cr_expect_eq(c->n_seams, 12, "the six edges the chart does not join, both sides: %d", c->n_seams);
    int ends = 0, at_seam = 0, paired = 0, met_there = 0;
    for (int k = 0; k < r.snap.net.n; k++)
        for (int e = 0; e < 2; e++) {
            const PeelEnd *en = &r.snap.net.cracks[k].ends[e];
            if (en->kind != PEEL_END_BOUNDARY)
                continue;
            ends++;
            PeelVec2 q, qd;
            int seam = 0, met = 0;
            for (int a = 0; a < 16; a++)
                if (peel_chart_cross_seam(c, en->at, peel_v2(cos(a * M_PI / 8), sin(a * M_PI / 8)), 1.5 * r.def.cell_size, &q, &qd)) {
                    seam = 1;
                    /* across the seam, a crack there already (in the first
                     * cells on the chart, where the rest would start) */
                    for (int d = 0; d <= 4; d++) {
                        int cell = peel_grid_cell_at(r.grid, peel_v2_add(q, peel_v2_scale(qd, 0.5 * d * r.def.cell_size)));
                        met |= cell >= 0 && peel_grid_crack_of(r.grid, cell) != PEEL_NO_CRACK &&
                               peel_grid_crack_of(r.grid, cell) != k;
                    }
                }
            at_seam += seam;
            double p0[3], p1[3];
            peel_chart_point(c, (double[3]){en->at.x, en->at.y, 0}, p0);
            int found = 0;
            for (int k2 = 0; k2 < r.snap.net.n && !found; k2++)
                for (int e2 = 0; e2 < 2 && !found; e2++) {
                    const PeelEnd *o = &r.snap.net.cracks[k2].ends[e2];
                    if ((k2 == k && e2 == e) || o->kind != PEEL_END_BOUNDARY)
                        continue;
                    peel_chart_point(c, (double[3]){o->at.x, o->at.y, 0}, p1);
                    found = hypot(hypot(p0[0] - p1[0], p0[1] - p1[1]), p0[2] - p1[2]) < 3.5 * r.def.cell_size;
                }
            paired += found;
            met_there += !found && met;
        }
    cr_expect_gt(ends, 10);
    cr_expect_eq(at_seam, ends, "%d of %d boundary ends at a seam", at_seam, ends);
    cr_expect_gt(paired, ends / 2);
    cr_expect_eq(paired + met_there, ends, "%d of %d ends at a seam have the crack going on across it, %d meet a crack there",
                 paired, ends, met_there);
    /* the box's outside is all paint: its body is its six faces, nothing
     * behind them (a plane has a board of Peel_Depth, base at its sides) */
    PeelMap map = peel_map_mesh(c);
    double p[3];
    peel_map_point(&map, (double[3]){0.01, 0.3, 0}, p);
    cr_expect(fabs(p[2]) < 1e-12 && fabs(p[0] - 0.01) < 1e-12 && fabs(p[1] - 0.05) < 1e-12, "front at %g %g %g", p[0], p[1], p[2]);
    run_free(&r);
}

/* Crack length on the object per square metre and the mean |cos| of its
 * direction against x on the object (2 / pi for no favoured direction). */
static void object_pattern(const PeelNetwork *net, const PeelChart *c, double *density, double *cosx)
{
    double along[3], len = object_lengths(net, c, along);
    *density = len / c->area;
    *cosx = len > 0 ? along[0] / len : 0;
}

Test(chart, cracks_on_a_chart_squeezed_one_way_are_as_dense_and_as_undirected_as_on_an_undistorted_one)
{
    /* the flat square's uvs squeezed 3 x in v: each triangle's map stretches
     * one way 3 x more than the other; with the metric (grid_impl.h) the
     * pattern on the object is the undistorted one's: crack length per m2
     * within 20 %, and no favoured direction (mean |cos| against x within
     * 0.06 of the undistorted's) */
    double wh[2] = {0.6, 0.6};
    PeelChart cf, cs;
    chart_of_grid(&cf, 24, 24, place_flat, wh);
    chart_of_grid(&cs, 24, 24, place_squeezed, wh);
    cr_expect(fabs(cs.stretch_max - 3) < 1e-9, "stretch %g", cs.stretch_max);
    double dens[2] = {0, 0}, cosx[2] = {0, 0};
    int seeds = 3;
    for (int seed = 0; seed < seeds; seed++) {
        PeelChart *ch[2] = {&cf, &cs};
        for (int k = 0; k < 2; k++) {
            PeelSurfaceDef d = mesh_def(ch[k], seed, k ? 0.0025 : 0.004);
            Run r;
            memset(&r, 0, sizeof r);
            run_def(&d, &r);
            double de, cx;
            object_pattern(&r.snap.net, ch[k], &de, &cx);
            dens[k] += de / seeds, cosx[k] += cx / seeds;
            if (k == 1 && seed == 0) {
                /* its curls on the board (the paint faces +z here): none
                 * under it, none taller than the paint's radius allows */
                Reach o = reach_of(peel_map_mesh(ch[k]), 'z');
                PeelError err = {{0}};
                long long faces;
                cr_assert_eq(peel_curl_stream(&r.snap, &d.curl, reach_sink, &o, &faces, &err), 0, "%s", err.msg);
                cr_expect_gt(o.nv, 100);
                cr_expect(o.rmin >= -1e-9 && o.rmax <= 2.5 * d.curl.radius + d.curl.offset + d.curl.thickness,
                          "curls from %g to %g off the board (radius %g)", o.rmin, o.rmax, d.curl.radius);
            }
            run_free(&r);
        }
    }
    cr_expect(dens[1] > 0.8 * dens[0] && dens[1] < 1.2 * dens[0], "crack length per m2: squeezed %g, undistorted %g (ratio %g)",
              dens[1], dens[0], dens[1] / dens[0]);
    cr_expect(fabs(cosx[1] - cosx[0]) < 0.06, "mean |cos| against x: squeezed %g, undistorted %g", cosx[1], cosx[0]);
    peel_chart_free(&cf);
    peel_chart_free(&cs);
}

Test(chart, a_sphere_cut_to_a_band_of_latitudes_is_that_band_and_cracks_on_it)
{
    double R = 0.2, lo = 20;
    Run r;
    run_shape("{ type = \"sphere\"; radius = 0.2; latitude = [20.0, 90.0]; }", 0.003, 0.03, 2, &r);
    const PeelChart *c = r.def.chart;
    cr_assert(c && r.def.latitude[0] == 20 && r.def.latitude[1] == 90);
    /* the dome's area, within its facets' depth under the sphere */
    double want = 2 * M_PI * R * R * (1 - sin(lo * M_PI / 180));
    cr_expect(fabs(c->area - want) / want < 0.01, "area %g, the band's %g", c->area, want);
    double ymin = 1e300;
    for (int i = 0; i < c->nv; i++) {
        const double *p = &c->pos[3 * i];
        ymin = fmin(ymin, p[1]);
        cr_expect(fabs(sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - R) < 1e-9, "vertex %d off the sphere", i);
    }
    cr_expect(fabs(ymin - R * sin(lo * M_PI / 180)) < 1e-9, "the rim at y %g", ymin);
    cr_expect(r.def.wrap[0], "the band closes round");
    cr_expect_gt(r.snap.net.n, 10);
    /* the cracks and the curls on the band */
    for (int k = 0; k < r.snap.net.n; k++)
        for (int p = 0; p < r.snap.net.cracks[k].n; p++) {
            double q[3];
            peel_chart_point(c, (double[3]){r.snap.net.cracks[k].pts[p].x, r.snap.net.cracks[k].pts[p].y, 0}, q);
            cr_expect(q[1] >= R * sin(lo * M_PI / 180) - r.def.cell_size, "a crack at y %g below the band", q[1]);
        }
    Reach o = reach_of(peel_map_mesh(c), 'o');
    PeelError err = {{0}};
    long long faces;
    cr_assert_eq(peel_curl_stream(&r.snap, &r.def.curl, reach_sink, &o, &faces, &err), 0, "%s", err.msg);
    double sag = R * (1 - cos(M_PI / 2 / PEEL_SPHERE_QUADS * sqrt(0.5) * c->scale_max * 1.1));
    cr_expect(o.rmin >= R - sag, "a curl vertex at %g inside the sphere", o.rmin);
    run_free(&r);
}

Test(chart, a_part_of_a_cylinder_is_that_arc_with_borders_at_its_sides)
{
    double R = 0.05;
    Run r;
    run_shape("{ type = \"cylinder\"; radius = 0.05; height = 0.3; angle = [-90.0, 90.0]; }", 0.003, 0.03, 4, &r);
    const PeelChart *c = r.def.chart;
    cr_assert(c && r.def.shape == PEEL_SHAPE_CYLINDER, "a part of the way round is a chart");
    cr_expect(!r.def.wrap[0] && !r.def.wrap[1], "an arc does not close round");
    cr_expect(fabs(r.def.width - M_PI * R) / (M_PI * R) < 1e-3 && fabs(r.def.height - 0.3) < 1e-3, "%g x %g", r.def.width,
              r.def.height);
    /* u = 0 at -90 degrees: -x; the middle faces -z, as the cylinder's u = 0 */
    double p[3];
    peel_chart_point(c, (double[3]){0.5 * r.def.width, 0.1, 0}, p);
    cr_expect(fabs(p[0]) < 1e-3 && fabs(p[2] + R) < 1e-4, "the middle at %g %g %g", p[0], p[1], p[2]);
    int sides = 0;
    for (int k = 0; k < r.snap.net.n; k++)
        for (int e = 0; e < 2; e++) {
            const PeelEnd *en = &r.snap.net.cracks[k].ends[e];
            sides += en->kind == PEEL_END_BOUNDARY && (en->at.x < 1e-9 || en->at.x > r.def.width - 1e-9);
        }
    cr_expect_gt(sides, 0, "no crack ends at the arc's sides");
    Reach o = reach_of(peel_map_mesh(c), 'y');
    PeelError err = {{0}};
    long long faces;
    cr_assert_eq(peel_curl_stream(&r.snap, &r.def.curl, reach_sink, &o, &faces, &err), 0, "%s", err.msg);
    cr_expect_gt(o.nv, 100);
    cr_expect(o.rmin >= R * cos(3.75 / 2 * M_PI / 180) - 1e-9, "a curl vertex at %g inside the cylinder", o.rmin);
    run_free(&r);
}

/* ---- curls that do not cut through each other, on every shape ---- */

Test(chart, mapping_curls_onto_any_shape_makes_no_triangles_cross)
{
    /* no two curl triangles cut through each other, on the object or on
     * the flat surface they were built on. On the whole cylinder a crack
     * that comes round to itself shares its paint with itself at the
     * midline (own.h): 47 crossing pairs against 10 flat before. On the
     * sphere strips reached into the chart's gaps at the cube's corners
     * and were mapped over their neighbours' paint: 28 pairs against 3
     * flat before; now they stop where the chart does. The pairs left
     * then (arc 2, box 8, cylinder 9, sphere 3, the same flat) were rims
     * where a short run stood up within a row (docs/model.md, "A short
     * run") */
    static const char *shapes[] = {
        "{ type = \"cylinder\"; radius = 0.05; height = 0.3; angle = [-90.0, 90.0]; }",
        "{ type = \"box\"; size = [0.2, 0.15, 0.1]; }",
        "{ type = \"cylinder\"; radius = 0.05; height = 0.3; }",
        "{ type = \"sphere\"; radius = 0.08; }",
    };
    for (size_t i = 0; i < sizeof shapes / sizeof shapes[0]; i++) {
        Run r;
        char text[1024];
        snprintf(text, sizeof text,
                 "surfaces = ({ name = \"s\"; shape = %s; cell_size = 0.003; seed = 5;"
                 " paint = { stress = 1.0; strength_break = { value = 0.85; noise = { scale = 0.08; amplitude = 0.2; }; };"
                 " relax_dist = 0.03; adhesion = { value = 0.9; noise = { scale = 0.1; amplitude = 0.1; }; }; };"
                 " sim = { max_cracks = 40; }; mask = { width = 64; }; });",
                 shapes[i]);
        run_text(text, &r);
        Tris t = {r.def.chart ? peel_map_mesh(r.def.chart) : peel_map_cylinder(r.def.radius), NULL, 0, 0},
             flat = {peel_map_plane(), NULL, 0, 0};
        PeelError err = {{0}};
        long long faces;
        cr_assert_eq(peel_curl_stream(&r.snap, &r.def.curl, keep_tris, &t, &faces, &err), 0, "%s", err.msg);
        cr_assert_eq(peel_curl_stream(&r.snap, &r.def.curl, keep_tris, &flat, &faces, &err), 0, "%s", err.msg);
        long long x = crossing_pairs(&t), xf = crossing_pairs(&flat);
        cr_expect_gt(t.n, 500, "shape %zu: %d curl triangles", i, t.n);
        cr_expect(x == 0 && xf == 0, "shape %zu: %lld pairs of curl triangles cross on the object, %lld flat", i, x,
                  xf);
        free(t.p);
        free(flat.p);
        run_free(&r);
    }
}

Test(chart, the_shipped_shapes_curls_do_not_cut_through_each_other)
{
    /* the pipe, the vase, the crate and the ball as shipped, every surface */
    static const char *scenes[] = {"scenes/pipe.scene", "scenes/vase.scene", "scenes/crate.scene", "scenes/ball.scene"};
    for (size_t i = 0; i < sizeof scenes / sizeof scenes[0]; i++) {
        PeelSceneOptions o = peel_scene_options_default();
        PeelError err = {{0}};
        Run r;
        memset(&r, 0, sizeof r);
        cr_assert_eq(peel_scene_read(scenes[i], &o, &r.scene, &err), 0, "%s", err.msg);
        for (int k = 0; k < r.scene.n_surfaces; k++) {
            run_def(&r.scene.surfaces[k], &r);
            Tris t = {peel_surface_map(&r.def), NULL, 0, 0};
            long long faces;
            cr_assert_eq(peel_curl_stream(&r.snap, &r.def.curl, keep_tris, &t, &faces, &err), 0, "%s", err.msg);
            long long x = crossing_pairs(&t);
            cr_expect_gt(t.n, 500, "%s %s: %d curl triangles", scenes[i], r.def.name, t.n);
            cr_expect_eq(x, 0, "%s %s: %lld pairs of curl triangles cross", scenes[i], r.def.name, x);
            free(t.p);
            peel_snapshot_free(&r.snap);
            peel_surface_destroy(r.surf);
            r.surf = NULL;
            memset(&r.snap, 0, sizeof r.snap);
        }
        peel_scene_clear(&r.scene);
    }
}

/* a lathe about y, r(t) = 0.06 + 0.03 sin(pi t) for y = 0.3 t, u round
 * (from -z towards +x, as the cylinder's); its uvs conformal (v the
 * integral of dy / r, approximated by the midpoint r of the row; with
 * naive: v = y, u the angle times 0.07: a modeller's cylindrical unwrap,
 * stretched one way more than the other where r is not 0.07) */
typedef struct {
    int naive;
    double *vrow; /* the conformal v of each row */
} Lathe;

static double lathe_r(double t) { return 0.06 + 0.03 * sin(M_PI * t); }

static void place_lathe(double s, double t, const void *arg, double p[3], double uv[2])
{
    const Lathe *l = arg;
    double a = 2 * M_PI * s, r = lathe_r(t);
    p[0] = r * sin(a), p[1] = 0.3 * t, p[2] = -r * cos(a);
    if (l->naive)
        uv[0] = a * 0.07, uv[1] = 0.3 * t;
    else
        uv[0] = a, uv[1] = l->vrow[(int)floor(t * 40 + 0.5)];
}

Test(chart, a_lathe_with_a_cylindrical_unwrap_cracks_as_one_with_conformal_uvs)
{
    /* the same vase-like lathe twice: conformal uvs, and the unwrap a
     * modeller gives (u round, v up), which stretches by r / 0.07 one way:
     * crack length per m2 on the object within 20 % of each other */
    double vrow[41];
    vrow[0] = 0;
    for (int j = 1; j <= 40; j++) {
        double t0 = (j - 1) / 40.0, t1 = j / 40.0, dr = lathe_r(t1) - lathe_r(t0), dy = 0.3 / 40;
        vrow[j] = vrow[j - 1] + sqrt(dr * dr + dy * dy) / lathe_r(0.5 * (t0 + t1));
    }
    double dens[2] = {0, 0}, cosx[2] = {0, 0};
    for (int naive = 0; naive < 2; naive++) {
        Lathe l = {naive, vrow};
        Mesh m;
        mesh_grid(&m, 64, 40, 1, place_lathe, &l); /* outwards */
        PeelChart c;
        chart_of(&m, &c);
        cr_expect(c.wrap, "the lathe closes round");
        if (naive)
            cr_expect(c.stretch_max > 1.25, "the unwrap stretches %g x", c.stretch_max);
        else
            cr_expect(c.stretch_max < 1.1, "conformal: %g", c.stretch_max);
        for (int seed = 0; seed < 3; seed++) {
            PeelSurfaceDef d = mesh_def(&c, seed, 0.002);
            d.paint.relax_dist.value = 0.025;
            cr_assert_eq(peel_surface_def_resolve(&d), 0);
            Run r;
            memset(&r, 0, sizeof r);
            run_def(&d, &r);
            double de, cx;
            object_pattern(&r.snap.net, &c, &de, &cx);
            dens[naive] += de / 3;
            /* the share of the crack length that runs up the lathe */
            double along[3], len = object_lengths(&r.snap.net, &c, along);
            cosx[naive] += along[1] / len / 3;
            run_free(&r);
        }
        peel_chart_free(&c);
        mesh_free(&m);
    }
    cr_expect(dens[1] > 0.8 * dens[0] && dens[1] < 1.2 * dens[0], "crack length per m2: unwrapped %g, conformal %g (ratio %g)",
              dens[1], dens[0], dens[1] / dens[0]);
    /* and they run the same ways: the share of their length that runs up
     * the lathe within 0.03 (0.613 and 0.628 now; 0.583 without the
     * metric) */
    cr_expect(fabs(cosx[1] - cosx[0]) < 0.03, "share running up: unwrapped %g, conformal %g", cosx[1], cosx[0]);
}

/* ---- which side is painted, and normals across seams ---- */

/* A tetrahedron, each face its own triangle of uvs (a chart of four
 * islands, twelve vertices at four places), its faces counter-clockwise
 * seen from outside, or inwards (in: the other way round); faces: how many
 * of its four (3: open, one face left out). */
static void mesh_tetra(Mesh *m, int in, int faces)
{
    static const double corner[4][3] = {{0, 0, 0}, {0.2, 0, 0}, {0, 0.2, 0}, {0, 0, 0.2}};
    /* outwards, counter-clockwise (the right-hand rule) */
    static const int face[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    mesh_alloc(m, 3 * faces, faces);
    for (int f = 0; f < faces; f++)
        for (int q = 0; q < 3; q++) {
            int v = 3 * f + q;
            memcpy(&m->pos[3 * v], corner[face[f][q]], sizeof corner[0]);
            m->uv[2 * v] = 0.3 * f + (q == 1 ? 0.2 : 0), m->uv[2 * v + 1] = q == 2 ? 0.2 : 0;
            m->tri[3 * f + q] = 3 * f + (in && q ? 3 - q : q);
        }
}

/* The least, over the vertices, of the normal's component away from p0 */
static double least_outwards(const PeelChart *c, const double p0[3])
{
    double least = 1;
    for (int i = 0; i < c->nv; i++) {
        double d[3];
        peel_v3_sub(&c->pos[3 * i], p0, d);
        peel_v3_norm(d);
        least = fmin(least, peel_v3_dot(d, &c->nrm[3 * i]));
    }
    return least;
}

Test(chart, a_closed_mesh_is_painted_outside_however_it_is_wound)
{
    const double mid[3] = {0.05, 0.05, 0.05};
    double nrm[2][36];
    for (int in = 0; in < 2; in++) {
        Mesh m;
        mesh_tetra(&m, in, 4);
        PeelChart c;
        chart_of(&m, &c);
        cr_expect_eq(c.turned, in, "wound %s: turned %d", in ? "inwards" : "outwards", c.turned);
        cr_expect(least_outwards(&c, mid) > 0.3, "wound %s: a normal points in (%g)", in ? "inwards" : "outwards",
                  least_outwards(&c, mid));
        memcpy(nrm[in], c.nrm, sizeof nrm[0]);
        peel_chart_free(&c);
        /* normals given inwards are turned out too */
        double *vn = malloc(sizeof *vn * 3 * (size_t)m.nv);
        cr_assert(vn);
        for (int i = 0; i < m.nv; i++)
            for (int k = 0; k < 3; k++)
                vn[3 * i + k] = mid[k] - m.pos[3 * i + k];
        PeelError err = {{0}};
        cr_assert_eq(peel_chart_build(m.nv, m.pos, m.uv, vn, m.nt, m.tri, &c, &err), 0, "%s", err.msg);
        cr_expect(c.turned && least_outwards(&c, mid) > 0.3, "vn given inwards: turned %d", c.turned);
        peel_chart_free(&c);
        free(vn);
        mesh_free(&m);
        /* open (a face left out): painted where its winding says */
        mesh_tetra(&m, in, 3);
        chart_of(&m, &c);
        cr_expect(!c.turned, "an open mesh is not turned");
        double least = least_outwards(&c, mid);
        cr_expect(in ? least < -0.3 : least > 0.3, "open, wound %s: the least outward normal %g", in ? "inwards" : "outwards",
                  least);
        peel_chart_free(&c);
        mesh_free(&m);
    }
    for (int k = 0; k < 36; k++)
        cr_expect(fabs(nrm[0][k] - nrm[1][k]) < 1e-12, "normal %d: %g against %g", k / 3, nrm[0][k], nrm[1][k]);
    /* the closed shapes peel makes face out as they are */
    PeelChart b;
    PeelError err = {{0}};
    cr_assert_eq(peel_chart_box((double[3]){0.3, 0.2, 0.1}, &b, &err), 0, "%s", err.msg);
    cr_expect(!b.turned && least_outwards(&b, (double[3]){0.15, 0.1, 0.05}) > 0);
    peel_chart_free(&b);
    cr_assert_eq(peel_chart_sphere(0.1, 6, -90, 90, &b, &err), 0, "%s", err.msg);
    cr_expect(!b.turned && least_outwards(&b, (double[3]){0, 0, 0}) > 0.9);
    peel_chart_free(&b);
}

Test(chart, computed_normals_are_one_across_a_seam)
{
    /* a lathe without vn: its chart's twins at u = 0 and u = W (one place
     * on the object) get one normal, so no shading seam */
    double vrow[41];
    for (int j = 0; j <= 40; j++)
        vrow[j] = 0.3 * j / 40 / 0.07;
    Lathe l = {0, vrow};
    Mesh m;
    mesh_grid(&m, 24, 40, 1, place_lathe, &l);
    PeelChart c;
    chart_of(&m, &c);
    cr_assert(c.wrap);
    int twins = 0;
    double worst = 0;
    for (int j = 0; j <= 40; j++) {
        const double *a = &c.nrm[3 * (j * 25)], *b = &c.nrm[3 * (j * 25 + 24)];
        for (int k = 0; k < 3; k++)
            worst = fmax(worst, fabs(a[k] - b[k]));
        twins++;
    }
    cr_expect(worst < 1e-6, "twins' normals %g apart", worst);
    /* and they are the mean of both sides: radial at u = 0 (towards -z) */
    cr_expect(fabs(c.nrm[3 * (20 * 25)]) < 1e-9, "x of the normal at the seam %g", c.nrm[3 * (20 * 25)]);
    cr_expect_eq(twins, 41);
    peel_chart_free(&c);
    mesh_free(&m);
}

Test(chart, the_ball_with_rough_paths_curls_do_not_cut_through_each_other)
{
    /* the shipped ball at rough.amplitude 3 mm: one pair crossed where a
     * crack zigzags over an edge between two cube faces of its chart */
    const char *sets[] = {"rough.amplitude=0.003"};
    PeelSceneOptions o = peel_scene_options_default();
    o.sets = sets, o.n_sets = 1;
    PeelError err = {{0}};
    Run r;
    memset(&r, 0, sizeof r);
    cr_assert_eq(peel_scene_read("scenes/ball.scene", &o, &r.scene, &err), 0, "%s", err.msg);
    run_def(&r.scene.surfaces[0], &r);
    Tris t = {peel_surface_map(&r.def), NULL, 0, 0}, flat = {peel_map_plane(), NULL, 0, 0};
    long long faces;
    cr_assert_eq(peel_curl_stream(&r.snap, &r.def.curl, keep_tris, &t, &faces, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_curl_stream(&r.snap, &r.def.curl, keep_tris, &flat, &faces, &err), 0, "%s", err.msg);
    long long x = crossing_pairs(&t), xf = crossing_pairs(&flat);
    cr_expect_gt(t.n, 500);
    cr_expect(x == 0 && xf == 0, "%lld pairs of curl triangles cross on the ball, %lld flat", x, xf);
    free(t.p);
    free(flat.p);
    run_free(&r);
}
