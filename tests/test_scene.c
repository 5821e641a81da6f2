/* Scene files: defaults, validation with file and line, --set, printing. */
#include <math.h>

#include "support.h"

static const char *good =
    "name = \"demo\";\n"
    "defaults = { paint = { adhesion = 0.5; }; };\n"
    "surfaces = (\n"
    "  { name = \"a\"; width = 2.0; height = 1.0; cells = 100; seed = 4; },\n"
    "  { name = \"b\"; width = 1.0; height = 1.0; cell_size = 0.02;\n"
    "    paint = { adhesion = 0.7; stress = { value = 2.0; dir = [1.0, 0.5, 1.0, 0.5]; }; }; }\n"
    ");\n";

Test(scene, reads_surfaces_defaults_and_derived_values)
{
    PeelScene s;
    PeelError err = {{0}};
    cr_assert_eq(load_text(good, &s, &err, NULL, 0), 0, "%s", err.msg);
    cr_assert_eq(s.n_surfaces, 2);
    cr_expect_str_eq(s.name, "demo");
    cr_expect_str_eq(s.surfaces[0].name, "a");
    cr_expect_float_eq(s.surfaces[0].cell_size, 0.02, 1e-12); /* 2.0 / 100 */
    cr_expect_float_eq(s.surfaces[0].paint.adhesion.value, 0.5, 1e-12); /* from defaults */
    cr_expect_float_eq(s.surfaces[1].paint.adhesion.value, 0.7, 1e-12); /* own value wins */
    cr_expect_float_eq(s.surfaces[1].paint.stress.value, 2.0, 1e-12);
    cr_expect_float_eq(s.surfaces[1].paint.stress.dir[1], 0.5, 1e-12);
    cr_expect_float_eq(s.surfaces[0].paint.strength_crack_factor, 2.0 / 3.0, 1e-12); /* S_b = 1.5 S_c */
    cr_expect_eq(s.surfaces[0].mask.height, 512); /* 1024 wide, half as tall */
    cr_expect_eq(s.surfaces[0].seed, 4);
    peel_scene_clear(&s);
}

static void expect_error(const char *text, const char *needle, int line)
{
    PeelScene s;
    PeelError err = {{0}};
    cr_assert_eq(load_text(text, &s, &err, NULL, 0), -1, "accepted: %s", text);
    cr_expect(strstr(err.msg, needle) != NULL, "message '%s' lacks '%s'", err.msg, needle);
    if (line > 0) {
        char at[32];
        snprintf(at, sizeof at, "t.scene:%d:", line);
        cr_expect(strstr(err.msg, at) != NULL, "message '%s' lacks line %d", err.msg, line);
    }
}

Test(scene, refuses_bad_input_with_file_and_line)
{
    expect_error("surfaces = ({ width = 1.0; }\n", "syntax error", 2);
    expect_error("surfaces = ({\n width = 1.0;\n colour = 3; });\n", "unknown key 'colour'", 3);
    expect_error("surfaces = ({\n paint = { stres = 1.0; }; });\n", "unknown key 'paint.stres'", 2);
    expect_error("surfaces = ({\n width = -1.0; });\n", "out of range", 2);
    expect_error("surfaces = ({\n width = \"wide\"; });\n", "must be a number", 2);
    expect_error("surfaces = ({\n sim = { max_cracks = 2.5; }; });\n", "whole number", 2);
    expect_error("surfaces = ();\n", "needs 'surfaces'", 0);
    expect_error("surfaces = ({ name = \"a b\"; });\n", "identifier", 1);
    expect_error("surfaces = ({ name = \"a\"; }, { name = \"a\"; });\n", "two surfaces", 1);
    expect_error("surfaces = ({\n paint = { strength_break = 0.5;\n strength_crack = 0.6; }; });\n",
                 "above strength_break", 3);
    expect_error("surfaces = ({ width = 100.0; height = 100.0; cell_size = 0.002; });\n",
                 "would need", 1);
    expect_error("surfaces = ({\n paint = { stress = { texture = { file = \"nope.png\"; }; }; }; });\n",
                 "nope.png", 0);
}

Test(scene, set_overrides_every_surface_or_one)
{
    PeelScene s;
    PeelError err = {{0}};
    const char *sets[] = {"paint.adhesion=0.25", "b:paint.stress.value=3", "sim.max_cracks=7"};
    cr_assert_eq(load_text(good, &s, &err, sets, 3), 0, "%s", err.msg);
    cr_expect_float_eq(s.surfaces[0].paint.adhesion.value, 0.25, 1e-12);
    cr_expect_float_eq(s.surfaces[1].paint.adhesion.value, 0.25, 1e-12);
    cr_expect_float_eq(s.surfaces[0].paint.stress.value, 1.0, 1e-12);
    cr_expect_float_eq(s.surfaces[1].paint.stress.value, 3.0, 1e-12);
    cr_expect_float_eq(s.surfaces[1].paint.stress.dir[1], 0.5, 1e-12); /* the rest of the field stays */
    cr_expect_eq(s.surfaces[0].sim.max_cracks, 7);
    peel_scene_clear(&s);

    const char *bad[] = {"paint.nonsense=1"};
    cr_expect_eq(load_text(good, &s, &err, bad, 1), -1);
    cr_expect(strstr(err.msg, "--set") && strstr(err.msg, "nonsense"), "%s", err.msg);
    const char *nosurf[] = {"zz:paint.adhesion=1"};
    cr_expect_eq(load_text(good, &s, &err, nosurf, 1), -1);
    cr_expect(strstr(err.msg, "no surface named 'zz'"), "%s", err.msg);
}

Test(scene, set_reaches_a_layer_and_keeps_what_it_inherits)
{
    /* layers from the defaults; layer 2 names its adhesion with noise and
     * inherits strength_break (with noise) from the paint */
    static const char *text =
        "name = \"l\";\n"
        "defaults = { width = 0.3; height = 0.2; cell_size = 0.01;\n"
        "  paint = { strength_break = { value = 0.9; noise = { scale = 0.1; amplitude = 0.2; }; }; };\n"
        "  layers = ( { }, { adhesion = { value = 0.6; noise = { scale = 0.2; amplitude = 0.3; }; }; } ); };\n"
        "surfaces = ( { name = \"a\"; }, { name = \"b\"; } );\n";
    PeelScene s;
    PeelError err = {{0}};
    const char *sets[] = {"layers.2.adhesion=0.4", "b:layers.2.strength_break=0.7", "a:layers.1.stress=1.3"};
    cr_assert_eq(load_text(text, &s, &err, sets, 3), 0, "%s", err.msg);
    for (int i = 0; i < 2; i++) {
        const PeelPaintDef *l2 = &s.surfaces[i].below[0];
        cr_assert_eq(s.surfaces[i].layers, 2);
        cr_expect_float_eq(l2->adhesion.value, 0.4, 1e-12);
        cr_expect(l2->adhesion.noise.enabled && fabs(l2->adhesion.noise.amplitude - 0.3) < 1e-12,
                  "the layer's adhesion keeps its noise");
        cr_expect_float_eq(l2->strength_break.value, i ? 0.7 : 0.9, 1e-12);
        cr_expect(l2->strength_break.noise.enabled && fabs(l2->strength_break.noise.amplitude - 0.2) < 1e-12,
                  "surface %d: the inherited strength keeps its noise", i);
    }
    cr_expect_float_eq(s.surfaces[0].paint.stress.value, 1.3, 1e-12); /* layer 1 is the top */
    cr_expect_float_eq(s.surfaces[1].paint.stress.value, 1.0, 1e-12);
    peel_scene_clear(&s);
    const char *bad[] = {"layers.3.adhesion=0.5"};
    cr_expect_eq(load_text(text, &s, &err, bad, 1), -1);
    cr_expect(strstr(err.msg, "has 2 layers"), "%s", err.msg);
}

Test(scene, printed_scene_reads_back_the_same)
{
    PeelScene a, b;
    PeelError err = {{0}};
    cr_assert_eq(load_text(good, &a, &err, NULL, 0), 0, "%s", err.msg);
    char path[512];
    snprintf(path, sizeof path, "%s/printed.scene", tmp_dir());
    FILE *f = fopen(path, "w");
    peel_scene_print(&a, f);
    fclose(f);
    PeelSceneOptions o = peel_scene_options_default();
    cr_assert_eq(peel_scene_read(path, &o, &b, &err), 0, "%s", err.msg);
    cr_assert_eq(a.n_surfaces, b.n_surfaces);
    for (int i = 0; i < a.n_surfaces; i++) {
        const PeelSurfaceDef *x = &a.surfaces[i], *y = &b.surfaces[i];
        cr_expect_str_eq(x->name, y->name);
        cr_expect_float_eq(x->cell_size, y->cell_size, 1e-9);
        cr_expect_float_eq(x->paint.adhesion.value, y->paint.adhesion.value, 1e-9);
        cr_expect_float_eq(x->paint.stress.dir[1], y->paint.stress.dir[1], 1e-9);
        cr_expect_float_eq(x->curl.max_poly, y->curl.max_poly, 1e-9);
        cr_expect_eq(x->mask.width, y->mask.width);
        cr_expect_eq(x->sim.max_cracks, y->sim.max_cracks);
    }
    peel_scene_clear(&a);
    peel_scene_clear(&b);
}

/* A sign with every length given: in metres, and the same in millimetres
 * with units = "mm" (the numbers typed times 1000). */
#define SIGN_M                                                                                     \
    "surfaces = ({ name = \"board\"; width = 0.6; height = 0.4; cell_size = 0.004; seed = 3;"     \
    " paint = { strength_break = { value = 0.8; noise = { scale = 0.1; amplitude = 0.2; }; };"    \
    " relax_dist = 0.05; adhesion = { value = 0.95; noise = { scale = 0.2; amplitude = 0.1; }; }; };" \
    " sim = { max_cracks = 40; };"                                                                \
    " curl = { max_poly = 0.003; offset = 0.00008; taper = 0.024; min_width = 0.004; radius = 0.004; thickness = 0.0003; }; });"
#define SIGN_MM                                                                                    \
    "units = \"mm\";"                                                                              \
    "surfaces = ({ name = \"board\"; width = 600.0; height = 400.0; cell_size = 4.0; seed = 3;"   \
    " paint = { strength_break = { value = 0.8; noise = { scale = 100.0; amplitude = 0.2; }; };"  \
    " relax_dist = 50.0; adhesion = { value = 0.95; noise = { scale = 200.0; amplitude = 0.1; }; }; };" \
    " sim = { max_cracks = 40; };"                                                                \
    " curl = { max_poly = 3.0; offset = 0.08; taper = 24.0; min_width = 4.0; radius = 4.0; thickness = 0.3; }; });"

Test(scene, units_mm_reads_as_the_same_metres_and_simulates_the_same)
{
    Run m, mm;
    run_text(SIGN_M, &m);
    run_text(SIGN_MM, &mm);
    cr_assert_str_eq(mm.scene.unit.name, "mm");
    /* every length the same double in metres */
    cr_assert_eq(mm.def.width, m.def.width);
    cr_assert_eq(mm.def.cell_size, m.def.cell_size);
    cr_assert_eq(mm.def.paint.relax_dist.value, m.def.paint.relax_dist.value);
    cr_assert_eq(mm.def.paint.adhesion.noise.scale, m.def.paint.adhesion.noise.scale);
    cr_assert_eq(mm.def.curl.offset, m.def.curl.offset);
    cr_assert_eq(mm.def.curl.thickness, m.def.curl.thickness);
    /* so the network is the same, point for point */
    cr_assert_gt(m.snap.net.n, 5);
    cr_assert_eq(mm.snap.net.n, m.snap.net.n);
    for (int c = 0; c < m.snap.net.n; c++) {
        const PeelCrack *a = &m.snap.net.cracks[c], *b = &mm.snap.net.cracks[c];
        cr_assert_eq(a->n, b->n);
        cr_assert(!memcmp(a->pts, b->pts, sizeof *a->pts * (size_t)a->n), "crack %d moved", c);
    }
    run_free(&m);
    run_free(&mm);
}

Test(scene, units_are_printed_and_checked_in_the_scene_unit)
{
    PeelScene s;
    PeelError err = {{0}};
    cr_assert_eq(load_text(SIGN_MM, &s, &err, NULL, 0), 0, "%s", err.msg);
    char *buf = print_scene_text(&s);
    cr_expect(strstr(buf, "units = \"mm\";"), "%s", buf);
    cr_expect(strstr(buf, "width = 600.0;"), "%s", buf);
    cr_expect(strstr(buf, "relax_dist = { value = 50.0;"), "%s", buf);
    cr_expect(strstr(buf, "noise = { scale = 200.0;"), "%s", buf);
    cr_expect(strstr(buf, "thickness = 0.3;"), "%s", buf);
    free(buf);
    peel_scene_clear(&s);
    /* a range in the scene's unit: a width of 2000 km is too wide */
    cr_assert_neq(load_text("units = \"mm\"; surfaces = ({ width = 2e9; height = 100.0; cells = 10; });", &s, &err, NULL, 0), 0);
    cr_expect(strstr(err.msg, "'width' = 2000000000 is out of range [0.001, 1000000000]"), "%s", err.msg);
    cr_assert_neq(load_text("units = \"furlong\"; surfaces = ({ width = 1.0; });", &s, &err, NULL, 0), 0);
    cr_expect(strstr(err.msg, "'units' must be \"m\", \"cm\", \"mm\" or \"in\""), "%s", err.msg);
}

/* the detached share (stats.json's detached_share) of a simulated def */
static double detached_of(const PeelSurfaceDef *def, int *cracks)
{
    Run r;
    memset(&r, 0, sizeof r);
    run_def(def, &r);
    double d = peel_network_loose_area(&r.snap.net) / (def->width * def->height);
    *cracks = r.snap.net.n;
    run_free(&r);
    return d;
}

Test(scene, coverage_is_one_dial_from_fresh_paint_to_heavy_peeling)
{
    static const double cv[] = {0, 0.1, 0.25, 0.5, 0.75, 1};
    int last_cracks = -1;
    double last_det = -1;
    for (int k = 0; k < 6; k++) {
        char text[256];
        snprintf(text, sizeof text, "surfaces = ({ name = \"board\"; width = 1.0; height = 0.75; coverage = %g; });", cv[k]);
        PeelScene s;
        PeelError err = {{0}};
        cr_assert_eq(load_text(text, &s, &err, NULL, 0), 0, "%s", err.msg);
        cr_expect_eq(s.surfaces[0].coverage, 0.5, "coverage is folded in when read");
        int cracks;
        double det = detached_of(&s.surfaces[0], &cracks);
        cr_expect(cracks >= last_cracks && det >= last_det, "coverage %g: %d cracks, %.3f detached, after %d, %.3f", cv[k],
                  cracks, det, last_cracks, last_det);
        if (cv[k] == 0)
            cr_expect_eq(cracks, 0, "fresh paint");
        /* (a fifth of the age: about a fifth of the 90 first cracks at one
         * half, as many a square metre as the defaults give any board) */
        if (cv[k] == 0.1)
            cr_expect(cracks > 0 && cracks <= 25 && det < 0.05, "a few cracks: %d, %.3f detached", cracks, det);
        if (cv[k] == 1)
            cr_expect(det > 0.25, "heavy peeling: %.3f detached", det);
        last_cracks = cracks, last_det = det;
        peel_scene_clear(&s);
    }
    /* one half is the scene as it is: the same definition as without it */
    PeelScene a, b;
    PeelError err = {{0}};
    cr_assert_eq(load_text("surfaces = ({ width = 0.5; height = 0.5; coverage = 0.5; });", &a, &err, NULL, 0), 0);
    cr_assert_eq(load_text("surfaces = ({ width = 0.5; height = 0.5; });", &b, &err, NULL, 0), 0);
    cr_expect(!memcmp(&a.surfaces[0], &b.surfaces[0], sizeof a.surfaces[0]));
    peel_scene_clear(&a);
    peel_scene_clear(&b);
}

/* Text written to DIR/name and read by the scene stage alone (no limits,
 * no textures) into s: the file's path (write_tmp's buffer). */
static const char *parse_tmp(const char *name, const char *text, PeelScene *s)
{
    const char *path = write_tmp(name, text);
    PeelSceneOptions o = peel_scene_options_default();
    PeelError err = {{0}};
    cr_assert_eq(peel_scene_parse(path, &o, s, &err), 0, "%s", err.msg);
    return path;
}

/* The scene stage reads what it can alone; the grid's limits are the
 * model's (model/limits.h), and peel_scene_read (run/load.h) applies them
 * before any texture loads, at the place the defs keep. */
Test(scene, limits_come_after_reading_and_before_textures)
{
    const char *huge = "surfaces = ({ name = \"a\";\n"
                       "  width = 100.0; height = 100.0; cell_size = 0.002;\n"
                       "  paint = { stress = { texture = { file = \"missing.png\"; }; }; }; });\n";
    PeelScene s;
    const char *path = parse_tmp("huge.scene", huge, &s);
    cr_expect_eq(s.n_surfaces, 1);
    cr_expect_eq(s.surfaces[0].at.width, 2);
    cr_expect_eq(s.surfaces[0].at.group, 1);
    cr_expect_null(s.surfaces[0].paint.stress.texture.image.pixels, "no texture loaded by the reader");
    peel_scene_clear(&s);
    PeelSceneOptions o = peel_scene_options_default();
    PeelError err = {{0}};
    cr_assert_eq(peel_scene_read(path, &o, &s, &err), -1);
    cr_expect(strstr(err.msg, "huge.scene:2: surface 'a' would need") != NULL, "%s", err.msg);
}

Test(scene, a_limit_broken_by_set_names_the_option)
{
    const char *sets[] = {"width=1000.0", "cell_size=0.001"};
    PeelScene s;
    PeelError err = {{0}};
    cr_assert_eq(load_text("surfaces = ({ name = \"a\"; });\n", &s, &err, sets, 2), -1);
    cr_expect(!strncmp(err.msg, "--set: surface 'a' would need", 29), "%s", err.msg);
    const char *tile[] = {"tile=true", "width=0.21"};
    cr_assert_eq(load_text("surfaces = ({ name = \"a\";\n height = 0.2; cell_size = 0.02; });\n", &s, &err, tile, 2), -1);
    cr_expect(!strncmp(err.msg, "--set: surface 'a': a tiled surface", 35), "%s", err.msg);
}

Test(scene, the_run_memory_points_at_the_surfaces)
{
    const char *two = "name = \"two\";\n"
                      "surfaces = (\n"
                      "  { name = \"a\"; mask = { width = 16; }; },\n"
                      "  { name = \"b\"; mask = { width = 16; }; });\n";
    PeelScene s;
    const char *path = parse_tmp("two.scene", two, &s);
    const PeelSurfaceDef *d = &s.surfaces[0];
    double mb = (peel_grid_bytes(d) + (double)d->mask.width * d->mask.height * 2.0) / (1024.0 * 1024.0);
    peel_scene_clear(&s);
    /* one surface fits, two at a time do not */
    PeelSceneOptions o = peel_scene_options_default();
    o.max_memory_mb = 1.5 * mb;
    o.threads = 2;
    PeelError err = {{0}};
    cr_assert_eq(peel_scene_read(path, &o, &s, &err), -1);
    cr_expect(strstr(err.msg, "two.scene:2: the run would need") != NULL, "%s", err.msg);
    o.threads = 1;
    cr_assert_eq(peel_scene_read(path, &o, &s, &err), 0, "%s", err.msg);
    peel_scene_clear(&s);
}
