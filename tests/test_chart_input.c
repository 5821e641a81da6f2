/* The mesh shape against hostile input (docs/robustness.md): copies of a
 * triangle, faces that name a vertex twice, triangles laid over one
 * another, sizes that do not fit a double, over-long lines and meshes
 * over the memory limit. */
#include "support.h"

#include "shape/chart.h"

/* Three vertices, one unit triangle, then copies of it and faces that
 * name a vertex twice: the chart has the one triangle. */
Test(chart_input, copies_of_a_triangle_and_faces_naming_a_vertex_twice_are_left_out)
{
    double pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, uv[6] = {0, 0, 1, 0, 0, 1};
    int n = 4097 + 20000;
    int *tri = malloc(sizeof *tri * 3 * (size_t)n);
    cr_assert(tri);
    for (int t = 0; t < n; t++) {
        int copy[3] = {0, 1, 2}, twice[3] = {0, 1, 0};
        /* the copies in every order of the three, the first as given */
        if (t < 4097 && t % 3)
            copy[0] = t % 3, copy[t % 3] = 0;
        memcpy(&tri[3 * t], t < 4097 ? copy : twice, sizeof copy);
    }
    PeelChart c;
    PeelError err = {{0}};
    cr_assert_eq(peel_chart_build(3, pos, uv, NULL, n, tri, &c, &err), 0, "%s", err.msg);
    cr_expect_eq(c.nt, 1);
    cr_expect(c.tri[0] == 0 && c.tri[1] == 1 && c.tri[2] == 2, "the first copy kept as given");
    cr_expect(fabs(c.area - 0.5) < 1e-12, "the area counted once: %g", c.area);
    peel_chart_free(&c);
    for (int t = 0; t < n; t++)
        tri[3 * t + 2] = tri[3 * t];
    cr_expect_eq(peel_chart_build(3, pos, uv, NULL, n, tri, &c, &err), -1);
    cr_expect(strstr(err.msg, "no triangles"), "%s", err.msg);
    free(tri);
}

/* 20000 distinct triangles over one place of the uvs: refused at once
 * (the lookup would cost the square of them), not built slowly. */
Test(chart_input, triangles_laid_over_one_another_are_refused)
{
    int n = 20000;
    double *pos = malloc(sizeof *pos * 9 * (size_t)n), *uv = malloc(sizeof *uv * 6 * (size_t)n);
    int *tri = malloc(sizeof *tri * 3 * (size_t)n);
    cr_assert(pos && uv && tri);
    for (int t = 0; t < n; t++) {
        double x = 1e-5 * t, p[9] = {x, 0, 0, 1 + x, 0, 0, x, 1, 0}, u[6] = {x, 0, 1 + x, 0, x, 1};
        memcpy(&pos[9 * t], p, sizeof p);
        memcpy(&uv[6 * t], u, sizeof u);
        for (int k = 0; k < 3; k++)
            tri[3 * t + k] = 3 * t + k;
    }
    PeelChart c;
    PeelError err = {{0}};
    cr_expect_eq(peel_chart_build(3 * n, pos, uv, NULL, n, tri, &c, &err), -1);
    cr_expect(strstr(err.msg, "lie over one another in its uvs"), "%s", err.msg);
    free(pos);
    free(uv);
    free(tri);
}

/* Finite numbers whose products are not: each size is checked where it is
 * made (the chart's area and box, the grid's dimensions). */
Test(chart_input, sizes_that_do_not_fit_a_number_are_refused_where_they_are_made)
{
    double pos[9] = {0, 0, 0, 1e100, 0, 0, 1e100, 1e100, 0}, uv[6] = {0, 0, 1, 0, 1, 1};
    int tri[3] = {0, 1, 2};
    PeelChart c;
    PeelError err = {{0}};
    cr_expect_eq(peel_chart_build(3, pos, uv, NULL, 1, tri, &c, &err), -1);
    cr_expect(strstr(err.msg, "does not fit a number"), "%s", err.msg);
    double pos1[9] = {0, 0, 0, 1, 0, 0, 1, 1, 0}, uv1[6] = {0, 0, 1e200, 0, 1e200, 1e200};
    cr_expect_eq(peel_chart_build(3, pos1, uv1, NULL, 1, tri, &c, &err), -1);
    cr_expect(strstr(err.msg, "does not fit a number"), "%s", err.msg);
    double bad_cells[] = {NAN, 0, 1e-300};
    for (int k = 0; k < 3; k++) {
        PeelSurfaceDef def = peel_surface_def_default();
        def.cell_size = bad_cells[k];
        PeelGrid *g = NULL;
        cr_expect_eq(peel_grid_create(&def, &g, &err), -1, "cell_size %g", bad_cells[k]);
        cr_expect(!g && strstr(err.msg, "cannot be made"), "%s", err.msg);
    }
}

/* Surfaces on one OBJ in one unit share its one chart (freed once, by the
 * scene); another unit reads it again. */
Test(chart_input, surfaces_on_one_obj_share_its_chart)
{
    write_tmp("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n");
    PeelScene s;
    PeelError err = {{0}};
    cr_assert_eq(load_text("surfaces = ({ name = \"a\"; cells = 8; shape = { type = \"mesh\"; file = \"tri.obj\"; }; },\n"
                           "  { name = \"b\"; cells = 8; shape = { type = \"mesh\"; file = \"tri.obj\"; }; },\n"
                           "  { name = \"c\"; cells = 8; shape = { type = \"mesh\"; file = \"tri.obj\"; }; });",
                           &s, &err, NULL, 0),
                 0, "%s", err.msg);
    cr_expect(s.surfaces[0].chart && !s.surfaces[0].chart_borrowed);
    for (int i = 1; i < 3; i++) {
        cr_expect_eq(s.surfaces[i].chart, s.surfaces[0].chart, "surface %d", i);
        cr_expect(s.surfaces[i].chart_borrowed && s.surfaces[i].width == s.surfaces[0].width);
    }
    double one = peel_chart_bytes(s.surfaces[0].chart);
    cr_expect(one > 0 && peel_scene_chart_bytes(&s) == one, "counted once: %g of %g", peel_scene_chart_bytes(&s), one);
    peel_scene_clear(&s);
}

/* The reader holds at most a line of 1 MB and what max_mb allows. */
Test(chart_input, the_obj_reader_is_bounded_in_line_length_and_memory)
{
    size_t n = (1 << 20) + 10;
    char *text = malloc(n + 64);
    cr_assert(text);
    strcpy(text, "v 0 0 0\n#");
    memset(text + 9, 'x', n);
    strcpy(text + 9 + n, "\nvt 0 0\n");
    PeelChart c;
    PeelError err = {{0}};
    const char *path = write_tmp("long.obj", text);
    free(text);
    cr_expect_eq(peel_chart_read_obj(path, 1, &c, &err), -1);
    cr_expect(strstr(err.msg, "long.obj:2: a line longer than 1048576 bytes"), "%s", err.msg);
    FILE *f = fopen(path, "w");
    cr_assert(f);
    for (int i = 0; i < 100000; i++)
        fprintf(f, "v %d 0 0\nvt %d 0\n", i, i);
    fclose(f);
    cr_expect_eq(peel_chart_read_obj_within(path, 1, 2, &c, &err), -1);
    cr_expect(strstr(err.msg, "the mesh needs more than 2 MB to read") && strstr(err.msg, "long.obj:"), "%s", err.msg);
}
