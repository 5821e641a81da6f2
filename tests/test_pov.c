/* The POV-Ray writer: the mesh2 streamed a crack at a time is the mesh
 * built whole, and POV-Ray's flat-triangle normal is the painted side's. */
#include "hand.h"

/* the bound of the_curls_mesh2_numbers_are_short...: bytes of mesh2 text a
 * curl vertex */
#define BYTES_A_VERTEX 106.0 /* short: 94 on the flat curls, 100.3 on the cupped,
                              * torn ones (curl.cup, curl.tear); the fixed format
                              * 111 on the flat ones, and the door's text is 1.2x
                              * longer in it */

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

/* The curls' mesh2 in short numbers (writer.h, peel_writer_short): no
 * number with a trailing zero or a zero before its point, every one read
 * back within half its last decimal of the mesh's (vertices to 0.01 um,
 * normals to 1e-4, pov.h), and the text per vertex (its four blocks, faces
 * included) under a bound the fixed format was over (docs/performance.md). */
Test(pov, the_curls_mesh2_numbers_are_short_and_read_back_within_their_precision)
{
    Run r;
    run_text("surfaces = ({ width = 0.5; height = 0.5; cell_size = 0.01; seed = 2; "
             "paint = { adhesion = 0.7; }; sim = { max_cracks = 20; }; });",
             &r);
    PeelMesh m;
    PeelError err = {{0}};
    cr_assert_eq(peel_curl_build(&r.snap, &r.def.curl, &m, &err), 0);
    cr_assert_gt(m.nv, 1000);
    char path[512];
    snprintf(path, sizeof path, "%s/short.inc", tmp_dir());
    inc_text(&r.scene, &m, 1, path);
    FILE *f = fopen(path, "r");
    cr_assert(f);
    char line[4096];
    int block = -1; /* 0 vertices, 1 normals, 2 uvs, 3 faces */
    long long k = 0, bytes = 0;
    const char *names[] = {"vertex_vectors", "normal_vectors", "uv_vectors", "face_indices"};
    while (fgets(line, sizeof line, f)) {
        for (int b = 0; b < 4; b++)
            if (strstr(line, names[b]))
                block = b, k = 0;
        if (block < 0 || line[0] == '/')
            continue;
        bytes += (long long)strlen(line);
        if (block == 3 || !strchr(line, '<'))
            continue;
        for (char *p = line; *p; p++) {
            if (!(*p == '<' || *p == ','))
                continue;
            char *end;
            double x = strtod(p + 1, &end);
            if (end == p + 1)
                continue;
            const char *num = p + 1;
            size_t n = (size_t)(end - num);
            cr_expect(num[0] != '0' || n == 1, "%.*s: a zero before the point", (int)n, num);
            cr_expect(strncmp(num, "-0", 2), "%.*s: a zero before the point", (int)n, num);
            cr_expect(!memchr(num, '.', n) || num[n - 1] != '0', "%.*s: a trailing zero", (int)n, num);
            int nk = block == 2 ? 2 : 3;
            long long vi = k / nk;
            cr_assert_lt(vi, m.nv);
            /* the plane's map: the vertex and normal as built, uvs the
             * surface coordinates */
            PeelMap map = peel_map_plane();
            double p3[3], n3[3];
            peel_map_point(&map, &m.v[3 * vi], p3);
            peel_map_normal(&map, &m.v[3 * vi], &m.n[3 * vi], n3);
            double want = block == 0 ? p3[k % 3] : block == 1 ? n3[k % 3] : m.uv[2 * vi + k % 2];
            double tol = 0.5 * (block == 0 ? 1e-8 : block == 1 ? 1e-4 : 1e-5) * (1 + 1e-6);
            cr_expect(fabs(x - want) <= tol, "%s %lld: %.*s for %.17g", names[block], k, (int)n, num, want);
            k++;
        }
    }
    fclose(f);
    double per = (double)bytes / m.nv;
    cr_log_info("the curls' mesh2: %.1f bytes a vertex (%d vertices, %d faces)", per, m.nv, m.nf);
    cr_expect_lt(per, BYTES_A_VERTEX, "%.1f bytes a vertex", per);
    peel_mesh_free(&m);
    run_free(&r);
}
