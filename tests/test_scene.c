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
    peel_scene_free(&s);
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
    peel_scene_free(&s);

    const char *bad[] = {"paint.nonsense=1"};
    cr_expect_eq(load_text(good, &s, &err, bad, 1), -1);
    cr_expect(strstr(err.msg, "--set") && strstr(err.msg, "nonsense"), "%s", err.msg);
    const char *nosurf[] = {"zz:paint.adhesion=1"};
    cr_expect_eq(load_text(good, &s, &err, nosurf, 1), -1);
    cr_expect(strstr(err.msg, "no surface named 'zz'"), "%s", err.msg);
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
    cr_assert_eq(peel_scene_load(path, &o, &b, &err), 0, "%s", err.msg);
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
    peel_scene_free(&a);
    peel_scene_free(&b);
}
