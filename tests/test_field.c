/* Fields: constants, directional factors, noise, textures and their
 * placement; the grid's sampling of them. */
#include <math.h>

#include "scene/field.h"
#include "io/image.h"
#include "support.h"

Test(field, constant_and_direction_interpolation)
{
    PeelFieldDef f = peel_field_def_constant(2.5);
    cr_expect_float_eq(peel_field_eval(&f, 0.3, 0.7, 1, 1, NULL, 1), 2.5, 1e-12);
    double v[4] = {1, 2, 3, 4};
    cr_expect_float_eq(peel_dir_value(v, 0), 1, 1e-12);
    cr_expect_float_eq(peel_dir_value(v, M_PI / 4), 2, 1e-12);
    cr_expect_float_eq(peel_dir_value(v, M_PI / 8), 1.5, 1e-12);  /* halfway */
    cr_expect_float_eq(peel_dir_value(v, M_PI), 1, 1e-12);         /* symmetric mod 180 */
    cr_expect_float_eq(peel_dir_value(v, 7 * M_PI / 8), 2.5, 1e-12); /* between 135 and 180=0 */
    cr_expect_float_eq(peel_dir_value(v, -M_PI / 4), 4, 1e-12);
}

Test(field, noise_is_seeded_bounded_and_varied)
{
    double mn = 1e9, mx = -1e9;
    for (int i = 0; i < 2000; i++) {
        double x = i * 0.173, y = i * 0.071;
        double a = peel_noise_fbm(x, y, 4, 7), b = peel_noise_fbm(x, y, 4, 7);
        cr_assert_eq(a, b);
        cr_assert(a >= -1 && a <= 1);
        mn = fmin(mn, a);
        mx = fmax(mx, a);
    }
    cr_expect_gt(mx - mn, 0.8);
    cr_expect_neq(peel_noise_fbm(1.3, 2.1, 4, 7), peel_noise_fbm(1.3, 2.1, 4, 8));
}

Test(field, noise_repeats_round_a_wrapped_axis_so_the_paint_has_no_seam)
{
    /* a cylinder's paint, 2 pi 5 cm round: along u (wrapped) the noise
     * repeats with the surface, its scale rounded to a whole number of
     * cells round; along v (a border) it does not. Before, the strength
     * jumped across the seam 14 times as much as between two cells inside
     * (the test pipe), and the paint detached unevenly there */
    PeelFieldDef f = peel_field_def_constant(1.0);
    f.noise = (PeelNoiseDef){1, 0.08, 4, 0.3, 0};
    double w = 2 * M_PI * 0.05, h = 0.4, e = 1e-5;
    const int wrap[2] = {1, 0};
    double seam = 0, unwrapped = 0;
    for (int k = 0; k < 200; k++) {
        double y = h * (k + 0.5) / 200;
        cr_assert_float_eq(peel_field_eval(&f, 0.1, y, w, h, wrap, 5), peel_field_eval(&f, 0.1 + w, y, w, h, wrap, 5),
                           1e-12, "not periodic at v %g", y);
        seam = fmax(seam, fabs(peel_field_eval(&f, w - e, y, w, h, wrap, 5) - peel_field_eval(&f, e, y, w, h, wrap, 5)));
        unwrapped = fmax(unwrapped, fabs(peel_field_eval(&f, w - e, y, w, h, NULL, 5) - peel_field_eval(&f, e, y, w, h, NULL, 5)));
    }
    cr_expect_lt(seam, 1e-3, "the wrapped field jumps %g across the seam", seam);
    cr_expect_gt(unwrapped, 0.05, "the unwrapped field should not repeat (jump %g)", unwrapped);
    /* along v nothing repeats: the field at the bottom and the top differ */
    double ends = 0;
    for (int k = 0; k < 50; k++)
        ends = fmax(ends, fabs(peel_field_eval(&f, w * k / 50, e, w, h, wrap, 5) -
                               peel_field_eval(&f, w * k / 50, h - e, w, h, wrap, 5)));
    cr_expect_gt(ends, 0.05);
    /* away from the seam the rounded scale changes the field only a little:
     * the same mean and spread as the unwrapped one */
    double m[2] = {0, 0}, v2[2] = {0, 0};
    int n = 4000;
    for (int k = 0; k < n; k++) {
        double x = w * ((k * 0.618034) - floor(k * 0.618034)), y = h * (k + 0.5) / n;
        for (int q = 0; q < 2; q++) {
            double a = peel_field_eval(&f, x, y, w, h, q ? wrap : NULL, 5);
            m[q] += a / n, v2[q] += a * a / n;
        }
    }
    for (int q = 0; q < 2; q++)
        v2[q] = sqrt(fmax(0, v2[q] - m[q] * m[q]));
    cr_expect(fabs(m[1] - m[0]) < 0.03 && fabs(v2[1] / v2[0] - 1) < 0.25, "mean %g / %g, spread %g / %g", m[1], m[0],
              v2[1], v2[0]);
}

Test(field, texture_maps_min_max_and_row_zero_is_the_top)
{
    /* 2 x 2 texture: top row black, bottom row white */
    uint16_t px[4] = {0, 0, 65535, 65535};
    char path[512], msg[256];
    snprintf(path, sizeof path, "%s/tex.png", tmp_dir());
    cr_assert_eq(peel_image_write_gray16(path, 2, 2, px, msg, sizeof msg), 0, "%s", msg);
    PeelFieldDef f = peel_field_def_constant(2.0);
    f.texture.file = strdup(path);
    f.texture.min = 0.5;
    f.texture.max = 1.5;
    PeelError err = {{0}};
    cr_assert_eq(peel_field_load(&f, NULL, PEEL_IMAGE_MAX_MB, &err), 0, "%s", err.msg);
    /* surface 4 x 2: y near the top reads the top row */
    cr_expect_float_eq(peel_field_eval(&f, 1.0, 1.9, 4, 2, NULL, 0), 2.0 * 0.5, 1e-3);
    cr_expect_float_eq(peel_field_eval(&f, 1.0, 0.1, 4, 2, NULL, 0), 2.0 * 1.5, 1e-3);
    cr_expect_float_eq(peel_field_eval(&f, 1.0, 1.0, 4, 2, NULL, 0), 2.0, 1e-3); /* bilinear between */
    peel_field_release(&f);
}

Test(field, unreadable_textures_are_named)
{
    PeelFieldDef f = peel_field_def_constant(1.0);
    f.texture.file = strdup(write_tmp("not-an-image.png", "this is text"));
    PeelError err = {{0}};
    cr_expect_eq(peel_field_load(&f, NULL, PEEL_IMAGE_MAX_MB, &err), -1);
    cr_expect(strstr(err.msg, "not-an-image.png") != NULL, "%s", err.msg);
    peel_field_release(&f);
}

Test(grid, bilinear_sampling_and_max_ratio)
{
    PeelScene s;
    PeelError err = {{0}};
    cr_assert_eq(load_text("surfaces = ({ width = 0.4; height = 0.3; cell_size = 0.1; "
                           "paint = { stress = { value = 1.0; noise = { scale = 0.05; amplitude = 0.5; }; }; }; });",
                           &s, &err, NULL, 0), 0, "%s", err.msg);
    PeelGrid *g;
    cr_assert_eq(peel_grid_create(&s.surfaces[0], &g, &err), 0);
    cr_assert_eq(g->nx, 4);
    cr_assert_eq(g->ny, 3);
    double v[4];
    /* at a cell centre, the cell's own value */
    peel_grid_sample(g, PEEL_SIGMA, peel_grid_cell_centre(g, 5), v);
    cr_expect_float_eq(v[0], g->cells[5].sigma[0], 1e-6);
    /* halfway between two centres, their mean */
    PeelVec2 mid = peel_v2_lerp(peel_grid_cell_centre(g, 5), peel_grid_cell_centre(g, 6), 0.5);
    peel_grid_sample(g, PEEL_SIGMA, mid, v);
    cr_expect_float_eq(v[0], 0.5 * (g->cells[5].sigma[0] + g->cells[6].sigma[0]), 1e-6);
    /* the tournament tree finds the same cell as a scan */
    int best = -1, cell;
    double br = -1;
    for (int i = 0; i < g->nx * g->ny; i++)
        if (peel_grid_ratio(g, i) > br) {
            br = peel_grid_ratio(g, i);
            best = i;
        }
    cr_expect_float_eq(peel_grid_max_ratio(g, &cell), br, 1e-6);
    cr_expect_eq(cell, best);
    g->cells[best].crack = 0;
    peel_grid_touch(g, best);
    peel_grid_max_ratio(g, &cell);
    cr_expect_neq(cell, best); /* a cracked cell never starts another crack */
    peel_grid_destroy(g);
    peel_scene_clear(&s);
}
