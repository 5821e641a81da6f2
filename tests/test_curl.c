/* Curl geometry (5): the spiral sections, the strips rolled to their
 * radius, tapered, on the surface, with the paint's thickness; on networks
 * made by hand and on simulated surfaces. */
#include "hand.h"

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

Test(curl, curl_geometry_is_sound, .init = hand_setup, .fini = hand_teardown)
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
    /* the curls rise: a 2.8 cm strip rolls at the paint's radius (5 cm)
     * part of the way, by 0.56 of a radian, and stands about 7.6 mm */
    cr_expect_gt(hmax, 0.006);
    cr_expect_lt(hmax, 0.009);
    /* micro-polygons no larger than max_poly (the diagonal of a quad:
     * sqrt(2) times, plus the bend of a crack) */
    for (int f = 0; f < mesh.nf; f++)
        for (int e = 0; e < 3; e++) {
            const double *a = &mesh.v[3 * mesh.f[3 * f + e]], *b = &mesh.v[3 * mesh.f[3 * f + (e + 1) % 3]];
            double l = sqrt(pow(a[0] - b[0], 2) + pow(a[1] - b[1], 2) + pow(a[2] - b[2], 2));
            cr_expect_leq(l, sqrt(2) * d->curl.max_poly * 1.1, "edge %g", l);
        }
}

Test(curl, curls_taper_to_nothing_at_free_ends_and_vanish_without_detachment, .init = hand_setup, .fini = hand_teardown)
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

Test(curl, paint_rolls_to_its_radius_not_to_the_strip_width, .init = hand_setup, .fini = hand_teardown)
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

Test(curl, curl_uvs_are_where_the_paint_lay, .init = hand_setup, .fini = hand_teardown)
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

Test(curl, curls_stay_on_the_surface, .init = hand_setup, .fini = hand_teardown)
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

Test(curl, a_curl_has_the_paints_thickness_at_its_free_edge, .init = hand_setup, .fini = hand_teardown)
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

Test(curl, a_sharp_bend_keeps_its_hinges_moving_on_and_its_curls_apart, .init = hand_setup, .fini = hand_teardown)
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

Test(curl, a_short_peel_rises_no_steeper_than_45_degrees, .init = hand_setup, .fini = hand_teardown)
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

static int cmp_xyz(const void *x, const void *y)
{
    const double *a = x, *b = y;
    for (int k = 0; k < 3; k++)
        if (a[k] != b[k])
            return a[k] < b[k] ? -1 : 1;
    return 0;
}

Test(curl, a_drafts_curls_are_fewer_faces_over_the_curls_own_vertices_painted_side_up)
{
    Run r;
    run_text("surfaces = ({ width = 0.5; height = 0.5; cell_size = 0.01; seed = 2; "
             "paint = { adhesion = 0.7; }; sim = { max_cracks = 20; }; });",
             &r);
    const PeelSurfaceDef *d = &r.def;
    Gather g, dr;
    memset(&g, 0, sizeof g);
    memset(&dr, 0, sizeof dr);
    PeelError err = {{0}};
    long long faces = -1;
    cr_assert_eq(peel_curl_stream_draft(&r.snap, &d->curl, gather, &g, gather, &dr, &faces, &err), 0, "%s", err.msg);
    /* the curls themselves as without a draft */
    cr_assert_eq(faces, g.all.nf);
    cr_expect_gt(dr.all.nf, 0);
    cr_expect_lt(dr.all.nf * 4, g.all.nf, "%d draft faces of %d", dr.all.nf, g.all.nf);
    cr_expect_eq(dr.chunks, g.chunks, "a draft chunk with every chunk");
    /* every draft vertex is one of the curls' (on them, not a new shape) */
    double *sorted = malloc(sizeof *sorted * 3 * (size_t)g.all.nv);
    cr_assert(sorted);
    memcpy(sorted, g.all.v, sizeof *sorted * 3 * (size_t)g.all.nv);
    qsort(sorted, (size_t)g.all.nv, 3 * sizeof *sorted, cmp_xyz);
    int off = 0;
    for (int i = 0; i < dr.all.nv; i++)
        off += !bsearch(&dr.all.v[3 * (size_t)i], sorted, (size_t)g.all.nv, 3 * sizeof *sorted, cmp_xyz);
    cr_expect_eq(off, 0, "%d of %d draft vertices are not the curls'", off, dr.all.nv);
    /* POV-Ray's flat-triangle normal (P3 - P1) x (P2 - P1) on the
     * painted side, the one the vertices' unit normals take */
    PeelMap map = peel_map_plane();
    int wrong = 0, seen = 0;
    for (int f = 0; f < dr.all.nf; f++) {
        double p[3][3], nrm[3] = {0, 0, 0}, a[3], b[3], pov[3];
        for (int k = 0; k < 3; k++) {
            int vi = dr.all.f[3 * f + k];
            double n3[3];
            cr_assert(vi >= 0 && vi < dr.all.nv);
            peel_map_point(&map, &dr.all.v[3 * vi], p[k]);
            peel_map_normal(&map, &dr.all.v[3 * vi], &dr.all.n[3 * vi], n3);
            for (int q = 0; q < 3; q++)
                nrm[q] += n3[q];
        }
        peel_v3_sub(p[2], p[0], a);
        peel_v3_sub(p[1], p[0], b);
        peel_v3_cross(a, b, pov);
        if (sqrt(pov[0] * pov[0] + pov[1] * pov[1] + pov[2] * pov[2]) < 1e-14)
            continue;
        seen++;
        wrong += pov[0] * nrm[0] + pov[1] * nrm[1] + pov[2] * nrm[2] < 0;
    }
    cr_expect_gt(seen, 0);
    cr_expect_eq(wrong, 0, "%d of %d draft faces would show the underside on top", wrong, seen);
    free(sorted);
    peel_mesh_free(&g.all);
    peel_mesh_free(&dr.all);
    run_free(&r);
}

/* ---- stiff shells (curl.shell) ---- */

/* The +y side's cross-section of a straight crack along x at y 0.25 (the
 * row nearest x 0.5), from the hinge to the free edge: its segments'
 * angles up from the surface (degrees), into ang[0..); the count. */
static int shell_profile(double shell, double *ang, int cap)
{
    H.def.curl = (PeelCurlDef){.theta = 60, .sections = 6, .max_poly = 0.0002, .taper = 0.004, .radius = 0.004,
                               .min_width = 0.001, .shell = shell};
    PeelVec2 line[2] = {{0.4, 0.25}, {0.6, 0.25}};
    hand_path(line, 2, 20, 0.002, 0.008, PEEL_END_BOUNDARY);
    hand_build(1);
    double x0 = 1e300;
    for (int i = 0; i < H.mesh.nv; i++)
        if (fabs(H.mesh.v[3 * i] - 0.5) < fabs(x0 - 0.5))
            x0 = H.mesh.v[3 * i];
    double y[512]; /* where the row's vertices lay (uv): the hinge furthest out */
    int n = 0;
    for (int i = 0; i < H.mesh.nv && n < 512; i++)
        if (fabs(H.mesh.v[3 * i] - x0) < 1e-12 && H.mesh.uv[2 * i + 1] > 0.25)
            y[n++] = H.mesh.uv[2 * i + 1];
    /* in order from the hinge */
    for (int a = 0; a < n; a++)
        for (int b = a + 1; b < n; b++)
            if (y[b] > y[a]) {
                double t = y[a];
                y[a] = y[b], y[b] = t;
            }
    int m = 0;
    double py = 0, pz = 0;
    for (int a = 0; a < n; a++) {
        /* the vertex itself, in 3D: the one with this uv */
        for (int i = 0; i < H.mesh.nv; i++)
            if (fabs(H.mesh.v[3 * i] - x0) < 1e-12 && H.mesh.uv[2 * i + 1] == y[a]) {
                double vy = H.mesh.v[3 * i + 1], vz = H.mesh.v[3 * i + 2];
                if (a > 0 && m < cap)
                    ang[m++] = atan2(vz - pz, py - vy) * 180 / M_PI;
                py = vy, pz = vz;
                break;
            }
    }
    peel_mesh_free(&H.mesh);
    peel_snapshot_free(&H.snap);
    peel_network_free(&H.net);
    peel_network_init(&H.net);
    return m;
}

Test(curl, a_stiff_shell_turns_least_at_its_free_edge_and_no_faster_at_its_hinge, .init = hand_setup,
     .fini = hand_teardown)
{
    /* the roll's sections 0.7 mm (R theta / S), the columns 0.2 mm apart:
     * a section's last columns' angle is its own */
    double spiral[512], shell[512];
    int ns = shell_profile(0, spiral, 512), nh = shell_profile(1, shell, 512);
    cr_assert_gt(ns, 20);
    cr_assert_eq(ns, nh, "the same columns: %d and %d", ns, nh);
    double mean = 60.0 / 6;
    /* the free edge: the last segment against the one a section (0.7 mm,
     * about 4 columns) before it */
    int back = 4;
    double tip_spiral = spiral[ns - 1] - spiral[ns - 1 - back], tip_shell = shell[nh - 1] - shell[nh - 1 - back];
    cr_expect_float_eq(spiral[ns - 1], 60, 0.5, "the spiral reaches theta: %g", spiral[ns - 1]);
    cr_expect_float_eq(shell[nh - 1], 60, 0.5, "the shell reaches theta: %g", shell[nh - 1]);
    /* the spiral rolls its free edge over fastest (a bead): 2 S / (S + 1) of the mean */
    cr_expect_gt(tip_spiral, 1.5 * mean, "the spiral's free edge turns %g degrees", tip_spiral);
    cr_expect_lt(tip_shell, 0.6 * mean, "the shell's free edge turns %g degrees", tip_shell);
    cr_log_info("free edge's last section: spiral %g, shell %g degrees", tip_spiral, tip_shell);
    /* and at its hinge the shell leaves the surface no steeper than
     * twice the spiral's first section (1 / 21 of theta) */
    double first_spiral = 1e300, first_shell = 1e300;
    for (int a = 0; a < ns; a++) {
        if (spiral[a] > 1e-6 && first_spiral > 1e299)
            first_spiral = spiral[a];
        if (shell[a] > 1e-6 && first_shell > 1e299)
            first_shell = shell[a];
    }
    cr_expect_leq(first_shell, 2 * first_spiral + 1e-9, "the shell's first turn %g, the spiral's %g", first_shell,
                  first_spiral);
    /* shell 0 is the paper's spiral, exactly */
    for (int i = 0; i <= 6; i++)
        cr_expect_eq(peel_curl_shell_angle(60, 6, i, 0), peel_curl_section_angle(60, 6, i));
}
