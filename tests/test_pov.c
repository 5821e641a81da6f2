/* The POV-Ray writer: the mesh2 streamed a crack at a time is the mesh
 * built whole, and POV-Ray's flat-triangle normal is the painted side's. */
#include "hand.h"

Test(pov, streamed_a_crack_at_a_time_the_curls_and_their_mesh2_are_the_same)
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

Test(pov, povray_takes_a_flat_triangle_painted_side_up, .init = hand_setup, .fini = hand_teardown)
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
