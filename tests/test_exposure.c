/* Exposure (model/exposure.h; docs/model.md, "Exposure"): the weather's
 * parts from the surface's shape in 3D, and that each puts the damage
 * where it says: low on a door under gravity, at a box's edges, on the
 * side that faces the sun, where an exposure map is dark (issue 31). */
#include "support.h"

#include "model/exposure.h"
#include "shape/chart.h"

/* A door-like panel (scenes/door.scene's paint, without its texture),
 * with the exposure keys given (a scene fragment, may be empty). */
static void run_panel(int seed, const char *exposure, Run *r)
{
    char text[2048];
    snprintf(text, sizeof text,
             "surfaces = ({ name = \"panel\"; width = 0.7; height = 0.9; cell_size = 0.0085; seed = %d;"
             " paint = { stress = 0.95; strength_break = { value = 0.9; dir = [0.8, 0.95, 1.1, 0.95];"
             " noise = { scale = 0.12; octaves = 4; amplitude = 0.2; }; }; strength_crack_factor = 0.95;"
             " relax_dist = 0.05; adhesion = { value = 0.845; noise = { scale = 0.25; octaves = 2; amplitude = 0.12; seed = 3; }; }; };"
             " sim = { max_cracks = 30; width_scale = 0.09; }; mask = { width = 64; }; %s });",
             seed, exposure);
    run_text(text, r);
}

/* Crack length (surface lengths) of the segments whose middle lies in
 * [lo, hi) along axis (0 u, 1 v). */
static double crack_length_in(const PeelNetwork *net, int axis, double lo, double hi)
{
    double sum = 0;
    for (int k = 0; k < net->n; k++) {
        const PeelCrack *c = &net->cracks[k];
        for (int i = 0; i + 1 < c->n; i++) {
            PeelVec2 a = c->pts[i], b = c->pts[i + 1];
            double m = axis ? 0.5 * (a.y + b.y) : 0.5 * (a.x + b.x);
            if (m >= lo && m < hi)
                sum += hypot(b.x - a.x, b.y - a.y);
        }
    }
    return sum;
}

/* Detached cells whose centre lies in [lo, hi) along axis, and all cells there. */
static void detached_in(const PeelGrid *g, int axis, double lo, double hi, double *detached, double *cells)
{
    int nx, ny;
    peel_grid_dims(g, &nx, &ny);
    double h = peel_grid_cell_size(g);
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            double m = ((axis ? j : i) + 0.5) * h;
            if (m < lo || m >= hi)
                continue;
            *cells += 1;
            *detached += peel_grid_adhesion(g, j * nx + i) == PEEL_DETACHED;
        }
}

/* Over seeds, the panel's lowest quarter against its top quarter. */
static void panel_quarters(const char *exposure, double *len_ratio, double *det_ratio, double *det_low)
{
    double len[2] = {0}, det[2] = {0}, cells[2] = {0};
    for (int seed = 1; seed <= 3; seed++) {
        Run r;
        run_panel(seed, exposure, &r);
        len[0] += crack_length_in(&r.snap.net, 1, 0, 0.225);
        len[1] += crack_length_in(&r.snap.net, 1, 0.675, 0.9);
        detached_in(r.grid, 1, 0, 0.225, &det[0], &cells[0]);
        detached_in(r.grid, 1, 0.675, 0.9, &det[1], &cells[1]);
        run_free(&r);
    }
    *len_ratio = len[0] / fmax(len[1], 1e-9);
    *det_ratio = (det[0] / cells[0]) / fmax(det[1] / cells[1], 1e-9);
    *det_low = det[0] / cells[0];
}

Test(exposure, gravity_puts_a_doors_damage_low)
{
    double lr, dr, low;
    panel_quarters("exposure = { gravity = 2.0; };", &lr, &dr, &low);
    cr_expect(lr >= 2, "crack length, lowest quarter over top quarter: %.2f", lr);
    cr_expect(dr >= 2, "detached share, lowest quarter over top quarter: %.2f", dr);
    cr_expect(low > 0.02, "the lowest quarter peels: %.3f of its cells detached", low);
    /* the control: without it the panel is damaged about evenly */
    panel_quarters("", &lr, &dr, &low);
    cr_expect(lr < 2 && lr > 0.5, "without gravity, crack length low over top: %.2f", lr);
}

/* A small box (scenes/crate.scene's paint) with the exposure keys given. */
static void run_box(int seed, double stress, const char *exposure, Run *r)
{
    char text[2048];
    snprintf(text, sizeof text,
             "surfaces = ({ name = \"box\"; shape = { type = \"box\"; size = [0.2, 0.15, 0.16]; }; cell_size = 0.003;"
             " seed = %d; paint = { stress = %g; strength_break = { value = 0.85; noise = { scale = 0.08; amplitude = 0.2; }; };"
             " relax_dist = 0.03; adhesion = { value = 0.86; noise = { scale = 0.1; amplitude = 0.1; }; }; };"
             " sim = { max_cracks = 40; }; mask = { width = 64; }; %s });",
             seed, stress, exposure);
    run_text(text, r);
}

static const double BOX[3] = {0.2, 0.15, 0.16};

/* A point on the box's paint: its face (0 -x, 1 +x, 2 -y, 3 +y, 4 -z,
 * 5 +z), its distance to the nearest of the box's edges and (along, when
 * not NULL) the axis that edge runs along. */
static int box_face(const double p[3], double *to_edge, int *along)
{
    int face = 0;
    double best = 1e9;
    for (int k = 0; k < 3; k++)
        for (int s = 0; s < 2; s++) {
            double d = fabs(p[k] - s * BOX[k]);
            if (d < best)
                best = d, face = 2 * k + s;
        }
    *to_edge = 1e9;
    for (int k = 0; k < 3; k++)
        if (k != face / 2 && fmin(p[k], BOX[k] - p[k]) < *to_edge) {
            *to_edge = fmin(p[k], BOX[k] - p[k]);
            if (along)
                *along = 3 - face / 2 - k; /* the nearest edge runs along the third axis */
        }
    return face;
}

/* Crack length on the object by face, and within band of an edge: all
 * of it (near) and the part running within 30 degrees of that edge
 * (near_along, when not NULL). */
static void box_cracks(const Run *r, double band, double face[6], double *near, double *near_along)
{
    const PeelChart *c = r->def.chart;
    for (int k = 0; k < r->snap.net.n; k++) {
        const PeelCrack *cr = &r->snap.net.cracks[k];
        for (int i = 0; i + 1 < cr->n; i++) {
            double a[3], b[3], m[3], e;
            peel_chart_point(c, (double[3]){cr->pts[i].x, cr->pts[i].y, 0}, a);
            peel_chart_point(c, (double[3]){cr->pts[i + 1].x, cr->pts[i + 1].y, 0}, b);
            for (int q = 0; q < 3; q++)
                m[q] = 0.5 * (a[q] + b[q]);
            double d = sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
            if (d > 0.01)
                continue; /* across a seam's two images */
            int along;
            face[box_face(m, &e, &along)] += d;
            if (e < band)
                *near += d;
            if (e < band && near_along && fabs(a[along] - b[along]) > d * cos(M_PI / 6))
                *near_along += d;
        }
    }
}

/* The area of the box's paint within band of an edge, and all of it. */
static void box_areas(double band, double *near, double *all)
{
    *near = *all = 0;
    for (int k = 0; k < 3; k++) {
        double u = BOX[(k + 1) % 3], v = BOX[(k + 2) % 3];
        *all += 2 * u * v;
        *near += 2 * (u * v - (u - 2 * band) * (v - 2 * band));
    }
}

Test(exposure, a_boxs_edges_crack_more_than_its_faces_middles)
{
    const double band = 0.02;
    double ratio[2], share[2];
    for (int on = 0; on < 2; on++) {
        double near = 0, total = 0, along = 0;
        for (int seed = 1; seed <= 3; seed++) {
            double face[6] = {0};
            Run r;
            /* sound paint (stress 0.6, below S_c) weathered at its edges;
             * the control, an overstressed box that cracks all over */
            run_box(seed, on ? 0.6 : 1.0, on ? "exposure = { edges = 3.0; edge_dist = 0.02; };" : "", &r);
            box_cracks(&r, band, face, &near, &along);
            for (int f = 0; f < 6; f++)
                total += face[f];
            run_free(&r);
        }
        double a_near, a_all;
        box_areas(band, &a_near, &a_all);
        ratio[on] = (near / a_near) / fmax((total - near) / (a_all - a_near), 1e-9);
        share[on] = along / fmax(near, 1e-9);
    }
    /* within 30 degrees of a line: a third of cracks of no preferred way */
    cr_expect(share[1] > 0.5, "of the crack length by the edges, %.2f runs along them", share[1]);
    cr_expect(share[0] < 0.45, "without edge exposure, %.2f", share[0]);
    cr_expect(ratio[1] >= 2, "crack length per area within 2 cm of the edges over the faces' middles: %.2f", ratio[1]);
    cr_expect(ratio[0] < 1.5, "without edge exposure: %.2f", ratio[0]);
}

Test(exposure, the_sunny_side_of_a_box_cracks_more_than_the_shaded_one)
{
    double sunny = 0, shaded = 0, control[2] = {0};
    for (int seed = 1; seed <= 3; seed++)
        for (int on = 0; on < 2; on++) {
            double face[6] = {0}, near = 0;
            Run r;
            run_box(seed, 1.0, on ? "exposure = { sun = 2.0; sun_dir = [1.0, 0.2, 0.0]; };" : "", &r);
            box_cracks(&r, 0, face, &near, NULL);
            if (on)
                sunny += face[1], shaded += face[0];
            else
                control[0] += face[1], control[1] += face[0];
            run_free(&r);
        }
    cr_expect(sunny >= 1.5 * shaded, "crack length on the face towards the sun %.3f m, on the one away %.3f m", sunny,
              shaded);
    cr_expect(control[0] < 1.5 * control[1], "without sun: %.3f m and %.3f m", control[0], control[1]);
}

/* A square with an exposure map black on its left half, white on its right. */
static void run_mapped(int seed, int with_map, Run *r)
{
    uint16_t px[16 * 16];
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 16; i++)
            px[j * 16 + i] = i < 8 ? 0 : 65535;
    char path[512], msg[256], text[2048];
    snprintf(path, sizeof path, "%s/exposure_map.png", tmp_dir());
    cr_assert_eq(peel_image_write_gray16(path, 16, 16, px, msg, sizeof msg), 0, "%s", msg);
    snprintf(text, sizeof text,
             "surfaces = ({ name = \"sq\"; width = 0.4; height = 0.4; cell_size = 0.004; seed = %d;"
             " paint = { stress = 0.95; strength_break = { value = 0.9; noise = { scale = 0.08; amplitude = 0.2; }; };"
             " relax_dist = 0.04; adhesion = { value = 0.86; noise = { scale = 0.1; amplitude = 0.1; }; }; };"
             " sim = { max_cracks = 30; }; mask = { width = 64; };"
             " %s });",
             seed, with_map ? "exposure = { map = { texture = { file = \"exposure_map.png\"; min = 2.0; max = 1.0; }; }; };" : "");
    run_text(text, r);
}

Test(exposure, an_exposure_map_moves_the_damage_where_it_is_dark)
{
    double len[2][2] = {{0}}, det[2][2] = {{0}}, cells[2][2] = {{0}};
    for (int seed = 1; seed <= 3; seed++)
        for (int on = 0; on < 2; on++) {
            Run r;
            run_mapped(seed, on, &r);
            len[on][0] += crack_length_in(&r.snap.net, 0, 0, 0.2);
            len[on][1] += crack_length_in(&r.snap.net, 0, 0.2, 0.4);
            detached_in(r.grid, 0, 0, 0.2, &det[on][0], &cells[on][0]);
            detached_in(r.grid, 0, 0.2, 0.4, &det[on][1], &cells[on][1]);
            run_free(&r);
        }
    cr_expect(len[1][0] >= 1.5 * len[1][1], "crack length under the dark half %.3f m, the light half %.3f m", len[1][0],
              len[1][1]);
    cr_expect(det[1][0] >= 1.5 * det[1][1], "detached cells under the dark half %.0f, the light half %.0f", det[1][0],
              det[1][1]);
    cr_expect(len[0][0] < 1.5 * len[0][1] && len[0][1] < 1.5 * len[0][0], "without the map: %.3f m and %.3f m",
              len[0][0], len[0][1]);
}

/* A scene's first surface and its exposure's parts, cell by cell. */
typedef struct {
    PeelScene scene;
    const PeelSurfaceDef *def;
    int nx, ny;
    double *F;
    PeelExposureParts *pt;
} Parts;

static void parts_of(const char *text, Parts *x)
{
    PeelError err = {{0}};
    cr_assert_eq(load_text(text, &x->scene, &err, NULL, 0), 0, "%s", err.msg);
    x->def = &x->scene.surfaces[0];
    x->nx = (int)ceil(x->def->width / x->def->cell_size - 1e-9);
    x->ny = (int)ceil(x->def->height / x->def->cell_size - 1e-9);
    cr_assert_eq(peel_exposure_cells(x->def, x->nx, x->ny, x->def->cell_size, &x->F, &x->pt, &err), 0, "%s", err.msg);
}

static void parts_free(Parts *x)
{
    free(x->F);
    free(x->pt);
    peel_scene_clear(&x->scene);
}

/* Whether cell (i, j) lies on the chart's paint, and its centre on the
 * object p. */
static int parts_cell(const Parts *x, int i, int j, double p[3])
{
    double b[3], u = (i + 0.5) * x->def->cell_size, v = (j + 0.5) * x->def->cell_size;
    if (peel_chart_locate(x->def->chart, u, v, 1, b) < 0)
        return 0;
    peel_chart_point(x->def->chart, (double[3]){u, v, 0}, p);
    return 1;
}

/* The parts on a box's chart, by where each cell lies on the box: the
 * edge part near every one of its twelve edges (those the chart joins,
 * creases; those it does not, seams whose faces meet at 90 degrees) and
 * nowhere else; run-off just below the top's edges on the sides only. */
Test(exposure, a_boxs_parts_follow_its_edges_and_its_ledges)
{
    Parts x;
    parts_of("surfaces = ({ shape = { type = \"box\"; size = [0.2, 0.15, 0.16]; }; cell_size = 0.004;"
             " exposure = { edges = 1.0; edge_dist = 0.02; run_off = 1.0; reach = 0.05; }; });",
             &x);
    int bad_edge = 0, bad_mid = 0, bad_run = 0, n = 0;
    for (int j = 0; j < x.ny; j++)
        for (int i = 0; i < x.nx; i++) {
            double p[3], e;
            if (!parts_cell(&x, i, j, p))
                continue;
            int face = box_face(p, &e, NULL);
            const PeelExposureParts *q = &x.pt[j * x.nx + i];
            n++;
            bad_edge += e < 0.004 && q->edge < 0.7f;
            bad_mid += e > 0.025 && q->edge > 0;
            /* on a side, within the reach below the top's edge */
            int side = face != 2 && face != 3;
            if (e < 0.002)
                continue; /* on an edge: which face it is of is moot */
            double drop = BOX[1] - p[1];
            bad_run += side && drop < 0.03 && q->run < 0.3f;
            bad_run += (!side || drop > 0.055) && q->run > 0;
        }
    cr_expect(n > 1000);
    cr_expect(bad_edge < n / 200, "%d cells by an edge without its edge part", bad_edge);
    cr_expect(bad_mid == 0, "%d cells far from every edge with an edge part", bad_mid);
    cr_expect(bad_run < n / 200, "%d cells with the wrong run-off", bad_run);
    parts_free(&x);
}

/* --print-scene: the group and each field's response where exposure is
 * on, reading back the same; nothing of it where it is off (the shipped
 * scenes' printouts unchanged). */
Test(exposure, print_scene_shows_it_where_it_is_on_and_reads_back)
{
    PeelScene a, b, off;
    PeelError err = {{0}};
    cr_assert_eq(load_text("surfaces = ({ width = 0.3; height = 0.2; cell_size = 0.01;"
                           " paint = { adhesion = { value = 0.8; exposure = -0.7; }; };"
                           " exposure = { gravity = 1.5; down = [0.0, 0.0, 2.0]; sun = 0.5; edge_dist = 0.03; }; });",
                           &a, &err, NULL, 0),
                 0, "%s", err.msg);
    const PeelSurfaceDef *s = &a.surfaces[0];
    cr_expect_float_eq(s->exposure.down[2], 1.0, 1e-12, "down made unit");
    cr_expect_float_eq(s->paint.adhesion.exposure, -0.7, 1e-12);
    cr_expect_float_eq(s->paint.stress.exposure, 0.2, 1e-12, "the stress's default response");
    char *t1 = print_scene_text(&a);
    cr_expect(strstr(t1, "exposure = -0.7;") && strstr(t1, "gravity = 1.5;") && strstr(t1, "down = [0.0, 0.0, 1.0];"), "%s", t1);
    cr_assert_eq(load_text(t1, &b, &err, NULL, 0), 0, "%s\n%s", err.msg, t1);
    char *t2 = print_scene_text(&b);
    cr_expect_str_eq(t1, t2);
    cr_assert_eq(load_text("surfaces = ({ width = 0.3; height = 0.2; cell_size = 0.01; });", &off, &err, NULL, 0), 0);
    char *t3 = print_scene_text(&off);
    cr_expect(!strstr(t3, "exposure"), "%s", t3);
    free(t1), free(t2), free(t3);
    peel_scene_clear(&a), peel_scene_clear(&b), peel_scene_clear(&off);
}

/* Off (the defaults), no F at all; a map of 1 everywhere, on but every F
 * 1: the grid is the same bytes as without. */
Test(exposure, off_is_no_exposure_and_a_map_of_one_changes_no_cell)
{
    PeelSurfaceDef def = peel_surface_def_default();
    double *F = (double *)1;
    PeelError err = {{0}};
    cr_assert_eq(peel_exposure_cells(&def, 10, 10, def.cell_size, &F, NULL, &err), 0);
    cr_expect(F == NULL);
    PeelGrid *g0, *g1;
    cr_assert_eq(peel_grid_create(&def, &g0, &err), 0);
    def.exposure.map.noise.enabled = 1;
    def.exposure.map.noise.amplitude = 0; /* on, but 1 everywhere */
    cr_assert_eq(peel_exposure_cells(&def, 10, 10, def.cell_size, &F, NULL, &err), 0);
    for (int c = 0; F && c < 100 * PEEL_EXPOSURE_STRIDE; c++)
        cr_expect(F[c] == 1, "%d: %g", c, F[c]);
    cr_expect(F != NULL);
    free(F);
    cr_assert_eq(peel_grid_create(&def, &g1, &err), 0);
    size_t n = (size_t)g0->nx * g0->ny;
    cr_expect(memcmp(g0->cells, g1->cells, n * sizeof *g0->cells) == 0);
    peel_grid_destroy(g0);
    peel_grid_destroy(g1);
}

/* ---- corners, and run-off across a mesh's uv seam ---- */

Test(exposure, a_boxs_corners_are_weaker_than_its_edges)
{
    /* within edge_dist of two edges of a face (a corner), the edge part
     * is the two edges' together: over 1 where both lie within half of
     * it; beside one edge only, at most 1 (before: the nearest edge's
     * alone, at most 1 everywhere) */
    Parts x;
    parts_of("surfaces = ({ shape = { type = \"box\"; size = [0.2, 0.15, 0.16]; }; cell_size = 0.004;"
             " exposure = { edges = 1.0; edge_dist = 0.02; }; });",
             &x);
    int corner = 0, bad_corner = 0, side = 0, bad_side = 0;
    double corner_e = 0, side_e = 0;
    for (int j = 0; j < x.ny; j++)
        for (int i = 0; i < x.nx; i++) {
            double p[3], e;
            if (!parts_cell(&x, i, j, p))
                continue;
            int face = box_face(p, &e, NULL), k1 = (face / 2 + 1) % 3, k2 = (face / 2 + 2) % 3;
            double d1 = fmin(p[k1], BOX[k1] - p[k1]), d2 = fmin(p[k2], BOX[k2] - p[k2]);
            double near = fmin(d1, d2), far = fmax(d1, d2);
            const PeelExposureParts *q = &x.pt[j * x.nx + i];
            if (near > 0.002 && far < 0.008) {
                corner++, corner_e += q->edge;
                bad_corner += q->edge < 1.2f;
            } else if (near > 0.002 && near < 0.008 && far > 0.03) {
                side++, side_e += q->edge;
                bad_side += q->edge > 1.0f;
            }
        }
    cr_assert(corner > 50 && side > 500, "%d corner cells, %d side cells", corner, side);
    /* 0 of 58 under 1.2, their mean 1.55 (before: 58 of 58, 0.82) */
    cr_expect(bad_corner < corner / 20, "%d of %d corner cells with an edge part under 1.2 (mean %.2f)", bad_corner, corner,
              corner_e / corner);
    cr_expect(bad_side == 0, "%d of %d cells beside one edge with an edge part over 1 (mean %.2f)", bad_side, side,
              side_e / side);
    parts_free(&x);
}

/* An upright board 0.2 x 0.2 m (x right, y up) of 20 x 20 quads, as one
 * strip of uvs or (split) its lower and upper halves side by side in uv
 * (a seam across its middle, the faces either side one plane), written
 * to NAME. */
static void board_obj(const char *name, int split)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", tmp_dir(), name);
    FILE *f = fopen(path, "w");
    cr_assert(f);
    for (int j = 0; j <= 20; j++)
        for (int i = 0; i <= 20; i++)
            fprintf(f, "v %g %g 0\n", 0.01 * i, 0.01 * j);
    /* uvs of a row of vertices: j, and the upper half's own copy of row 10 */
    for (int j = 0; j <= 21; j++)
        for (int i = 0; i <= 20; i++) {
            int row = j <= 10 ? j : j - 1, upper = split && j > 10;
            fprintf(f, "vt %g %g\n", 0.01 * i + (upper ? 0.3 : 0), 0.01 * row - (upper ? 0.1 : 0));
        }
    for (int j = 0; j < 20; j++)
        for (int i = 0; i < 20; i++) {
            int v0 = j * 21 + i + 1, t0 = (j < 10 ? j : j + 1) * 21 + i + 1;
            fprintf(f, "f %d/%d %d/%d %d/%d %d/%d\n", v0, t0, v0 + 1, t0 + 1, v0 + 22, t0 + 22, v0 + 21, t0 + 21);
        }
    fclose(f);
}

/* The run-off part of every cell of the board on the paint against its
 * height (0.2 m less its drop below the top border, the ledge). */
static void board_run(const char *name, int split, double *bad, int *n)
{
    board_obj(name, split);
    char text[512];
    snprintf(text, sizeof text,
             "surfaces = ({ shape = { type = \"mesh\"; file = \"%s\"; }; cell_size = 0.004;"
             " exposure = { run_off = 1.0; reach = 0.15; down = [0.0, -1.0, 0.0]; }; });",
             name);
    Parts x;
    parts_of(text, &x);
    *bad = 0, *n = 0;
    for (int j = 0; j < x.ny; j++)
        for (int i = 0; i < x.nx; i++) {
            double p[3];
            if (!parts_cell(&x, i, j, p))
                continue;
            double drop = 0.2 - p[1], want = fmax(0, 1 - drop / 0.15);
            (*n)++;
            *bad += fabs(x.pt[j * x.nx + i].run - want) > 0.08; /* two cells of the reach */
        }
    parts_free(&x);
}

Test(exposure, run_off_goes_on_across_a_meshs_uv_seam)
{
    /* the rain from the top border runs down over a seam whose faces are
     * one as over a line of cells: the board split in two strips of uvs
     * has the run-off of the board as one (before: none below the seam,
     * 0.1 to 0.15 m below the top) */
    double bad[2];
    int n[2];
    board_run("board_one.obj", 0, &bad[0], &n[0]);
    board_run("board_two.obj", 1, &bad[1], &n[1]);
    cr_assert(n[0] > 2000 && n[1] > 2000, "%d and %d cells", n[0], n[1]);
    cr_expect(bad[0] < 0.01 * n[0], "one strip: %.0f of %d cells off the run-off of their drop", bad[0], n[0]);
    cr_expect(bad[1] < 0.01 * n[1], "split at a seam: %.0f of %d cells off the run-off of their drop", bad[1], n[1]);
}
