/* The hairlines' site search (src/model/cross.c, fine_site): each 8 x 8
 * block keeps its best site, looked at again only where a crack marked a
 * cell, or a release changed one, in it or beside it; it must find, at
 * every hairline, the cell a scan of the whole grid finds (the highest
 * ratio, the lower cell index among equal ones), so that the outputs are
 * those of the whole scan byte for byte. */
#include <criterion/criterion.h>

#include "model/sim_impl.h"
#include "support.h"

/* Runs a surface crack by crack; once the hairlines' search has begun
 * (its blocks kept), compares its site with the whole scan's before each
 * crack. Returns the hairlines compared; *mismatch counts the sites that
 * differ. */
static int compare_sites(int tile, double grain, double contrast, int *mismatch)
{
    PeelSurfaceDef def = peel_surface_def_default();
    def.width = 0.4;
    def.height = 0.3;
    def.cell_size = 0.006;
    def.tile = tile;
    def.sim.max_cracks = 20;
    def.sim.cross_cracks = 10;
    def.sim.cross_strength = 0.5;
    def.sim.fine_cracks = 150;
    def.sim.fine_strength = 0.15;
    def.sim.fine_grain = grain;
    def.sim.fine_contrast = contrast;
    def.paint.strength_break.dir[0] = 0.8; /* a grain: weak across x */
    def.paint.strength_break.dir[2] = 1.1;
    cr_assert_eq(peel_surface_def_resolve(&def), 0);
    PeelError err = {{0}};
    PeelGrid *g;
    PeelSim *ps;
    cr_assert_eq(peel_grid_create(&def, &g, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_sim_create(g, &def.sim, 7, &ps, &err), 0, "%s", err.msg);
    Sim *s = &ps->s;
    int compared = 0;
    *mismatch = 0;
    for (int guard = 0; guard < 10000; guard++) {
        if (g->fine_dirty && s->n_fine < def.sim.fine_cracks) {
            int c0, p0, c1, p1;
            double r0 = peel_sim_fine_site_scan(s, &c0, &p0);
            double r1 = peel_sim_cross_site(s, 1, &c1, &p1);
            compared++;
            *mismatch += c0 != c1 || p0 != p1 || r0 != r1;
        }
        int rc = peel_sim_step(ps, 1, 1.0, &err);
        cr_assert_geq(rc, 0, "%s", err.msg);
        if (rc == 1)
            break;
    }
    cr_log_info("tile %d, grain %g, contrast %g: %d hairline sites compared, %d differ, %d hairlines", tile, grain,
                contrast, compared, *mismatch, s->n_fine);
    peel_sim_destroy(ps);
    peel_grid_destroy(g);
    return compared;
}

Test(fine_site, the_block_search_finds_the_whole_scans_site_at_every_hairline)
{
    int mismatch;
    cr_expect_gt(compare_sites(0, 0, 0, &mismatch), 100);
    cr_expect_eq(mismatch, 0, "%d sites differ on a plain surface", mismatch);
    cr_expect_gt(compare_sites(0, 16, 4, &mismatch), 100);
    cr_expect_eq(mismatch, 0, "%d sites differ with a grain and a contrast", mismatch);
    cr_expect_gt(compare_sites(1, 16, 0, &mismatch), 100);
    cr_expect_eq(mismatch, 0, "%d sites differ on a tiled surface (its blocks wrap)", mismatch);
}
