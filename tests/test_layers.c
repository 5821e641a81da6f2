/* Layers (scene `layers`, docs/model.md "Layers"): each layer below the top
 * cracks and comes loose only where the layers over it are open. */
#include <math.h>

#include "model/flake.h"
#include "support.h"

static const char *three =
    "name = \"l\";\n"
    "surfaces = ( { name = \"b\"; width = 0.3; height = 0.2; cell_size = 0.004; seed = 3;\n"
    "  paint = { stress = 1.0; strength_break = { value = 0.9; noise = { scale = 0.1; amplitude = 0.2; }; };\n"
    "            relax_dist = 0.04; adhesion = { value = 0.85; noise = { scale = 0.15; amplitude = 0.15; }; }; };\n"
    "  layers = ( { }, { stress = 1.2; adhesion = 0.7; relax_dist = 0.015; }, { stress = 1.3; adhesion = 0.6; relax_dist = 0.01; } );\n"
    "  sim = { max_cracks = 60; }; mask = { width = 128; }; } );\n";

/* Whether the top layer is open at cell (i, j) or a cell beside it: a
 * crack's cell, paint come loose, or paint gone. */
static int open_near(const Run *r, int i, int j)
{
    int nx, ny;
    peel_grid_dims(r->grid, &nx, &ny);
    for (int dj = -1; dj <= 1; dj++)
        for (int di = -1; di <= 1; di++) {
            int a = i + di, b = j + dj;
            if (a < 0 || b < 0 || a >= nx || b >= ny)
                continue;
            int c = b * nx + a;
            if (peel_grid_crack_of(r->grid, c) != PEEL_NO_CRACK || peel_grid_adhesion(r->grid, c) == PEEL_DETACHED ||
                (r->snap.flakes.cell && r->snap.flakes.cell[c] == PEEL_FLAKE_GONE))
                return 1;
        }
    return 0;
}

Test(layers, a_layer_cracks_only_where_the_one_above_is_open)
{
    Run r;
    run_text(three, &r);
    cr_assert_eq(r.snap.n_below, 2);
    const PeelSnapshot *l2 = &r.snap.below[0];
    cr_assert_gt(l2->net.n, 0, "the second layer cracks in the top one's openings");
    long long points = 0, outside = 0;
    double h = r.def.cell_size;
    for (int c = 0; c < l2->net.n; c++)
        for (int p = 0; p < l2->net.cracks[c].n; p++) {
            PeelVec2 q = l2->net.cracks[c].pts[p];
            points++;
            outside += !open_near(&r, (int)floor(q.x / h), (int)floor(q.y / h));
        }
    cr_expect_eq(outside, 0, "%lld of %lld points of layer 2's cracks lie under intact, holding paint", outside, points);
    /* and the third only where the second is open: fewer cracks still */
    cr_expect_leq(r.snap.below[1].net.n, l2->net.n);
    run_free(&r);
}

Test(layers, the_same_layer_alone_cracks_all_over)
{
    /* the second layer's paint as the only one: its cracks are not held to
     * the openings (so the rule above is the layers', not the paint's) */
    Run r;
    run_text("name = \"l\";\n"
             "surfaces = ( { name = \"b\"; width = 0.3; height = 0.2; cell_size = 0.004; seed = 3;\n"
             "  paint = { stress = 1.2; strength_break = { value = 0.9; noise = { scale = 0.1; amplitude = 0.2; }; };\n"
             "            relax_dist = 0.015; adhesion = 0.7; };\n"
             "  sim = { max_cracks = 60; }; mask = { width = 128; }; } );\n",
             &r);
    cr_expect_eq(r.snap.n_below, 0);
    cr_expect_eq(r.snap.net.n, 60, "alone it runs to its cap");
    run_free(&r);
}

Test(layers, a_stack_of_one_is_the_paint)
{
    Run a, b;
    run_text("name = \"l\"; surfaces = ( { name = \"b\"; width = 0.3; height = 0.2; cell_size = 0.004;\n"
             "  paint = { adhesion = 0.9; }; } );\n",
             &a);
    run_text("name = \"l\"; surfaces = ( { name = \"b\"; width = 0.3; height = 0.2; cell_size = 0.004;\n"
             "  layers = ( { adhesion = 0.9; } ); } );\n",
             &b);
    cr_expect_eq(b.snap.n_below, 0);
    cr_assert_eq(a.snap.net.n, b.snap.net.n);
    for (int c = 0; c < a.snap.net.n; c++) {
        cr_assert_eq(a.snap.net.cracks[c].n, b.snap.net.cracks[c].n);
        for (int p = 0; p < a.snap.net.cracks[c].n; p++) {
            cr_expect_eq(a.snap.net.cracks[c].pts[p].x, b.snap.net.cracks[c].pts[p].x);
            cr_expect_eq(a.snap.net.cracks[c].pts[p].y, b.snap.net.cracks[c].pts[p].y);
        }
    }
    run_free(&a);
    run_free(&b);
}

Test(layers, fresh_paint_has_nothing_below_yet)
{
    PeelScene sc;
    PeelError err = {{0}};
    cr_assert_eq(load_text(three, &sc, &err, NULL, 0), 0, "%s", err.msg);
    PeelSurface *s;
    cr_assert_eq(peel_surface_create(&sc.surfaces[0], &s, &err), 0, "%s", err.msg);
    PeelSnapshot snap;
    cr_assert_eq(peel_surface_snapshot(s, &snap, &err), 0, "%s", err.msg);
    cr_expect_eq(snap.net.n, 0);
    cr_assert_eq(snap.n_below, 2);
    cr_expect_eq(snap.below[0].net.n, 0);
    cr_expect_eq(snap.below[1].net.n, 0);
    peel_snapshot_free(&snap);
    peel_surface_destroy(s);
    peel_scene_clear(&sc);
}
