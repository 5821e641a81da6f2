/* A crack's rest across a seam of a chart (docs/model.md, "Seams") is of
 * the crack's own generation: a cross-crack's rest grows at the
 * cross-cracks' strength, a hairline's rest is a hairline that loosens no
 * paint (and stats.json's cracks and junctions stay the first two
 * generations'). The crate (a box: six faces on one chart, its edges seams) with
 * hairlines and cross-cracks on. */
#include <criterion/criterion.h>

#include "support.h"

typedef struct {
    int first, rests_fine, fine, junctions;
    long long detached;
} Count;

static void crate(int fine_cracks, int cross_cracks, Count *c)
{
    Run r;
    load_seeded("scenes/crate.scene", 0, &r);
    PeelSurfaceDef def = r.scene.surfaces[0];
    def.sim.max_cracks = 20; /* large cells: hairlines run far */
    def.sim.cross_cracks = cross_cracks;
    def.sim.cross_strength = 0.5;
    def.sim.fine_cracks = fine_cracks;
    def.sim.fine_strength = 0.15;
    def.sim.fine_width = 0.15;
    cr_assert_eq(peel_surface_def_resolve(&def), 0);
    run_def(&def, &r);
    *c = (Count){0, 0, 0, r.snap.sim.junctions, r.snap.sim.detached_cells};
    for (int i = 0; i < r.snap.net.n; i++) {
        const PeelCrack *k = &r.snap.net.cracks[i];
        if (!k->fine) {
            c->first++;
            continue;
        }
        c->fine++;
        /* a hairline starts at a junction on its parent (end 0); a rest
         * across a seam at the seam, a boundary end */
        c->rests_fine += k->ends[0].kind == PEEL_END_BOUNDARY;
    }
    run_free(&r);
}

Test(seams, a_hairlines_rest_across_a_seam_is_a_hairline_and_loosens_no_paint)
{
    Count on, off;
    crate(300, 20, &on);
    crate(0, 20, &off);
    cr_log_info("hairlines %d (%d of them rests across a seam); cracks %d / %d; detached %lld / %lld", on.fine, on.rests_fine, on.first,
                off.first, on.detached, off.detached);
    cr_assert_gt(on.rests_fine, 0, "no hairline went on across a seam");
    cr_expect_eq(on.first, off.first, "the hairlines' rests counted as %d cracks of the first two generations",
                 on.first - off.first);
    cr_expect_eq(on.detached, off.detached, "the hairlines' rests loosened %lld cells", on.detached - off.detached);
    /* stats.json's junctions are the first two generations', as its cracks are */
    cr_expect_eq(on.junctions, off.junctions, "the hairlines added %d junctions", on.junctions - off.junctions);
}
