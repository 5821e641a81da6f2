/* Merging (4.6): coarse segments where peels are wide, the detail records
 * restoring the fine path. */
#include "hand.h"

Test(merge, merges_where_peels_are_wide_and_details_restore_the_path, .init = hand_setup, .fini = hand_teardown)
{
    H.def.merge = (PeelMergeDef){.levels = 4, .max_turn = 40, .adhesion_ratio = 0.5, .max_deviation = 0.75};
    H.def.curl.taper = 1e-9;
    /* detach a band so the recomputed adhesion widths stay wide */
    PeelGrid *g = H.grid;
    for (int i = 0; i < g->nx * g->ny; i++)
        if (fabs(peel_grid_cell_centre(g, i).y - 0.25) < 0.05)
            g->cells[i].detached = PEEL_CELL_DETACHED;
    hand_crack(0.25, 0.1, 0.9, 100, 0.001, 0.04, PEEL_END_BOUNDARY);
    hand_crack(0.4, 0.1, 0.9, 100, 0.001, 0.0, PEEL_END_BOUNDARY);
    hand_build(0);
    const PeelCoarse *c0 = &H.snap.merged.cracks[0], *c1 = &H.snap.merged.cracks[1];
    cr_expect_lt(c0->n, 100 / 4, "wide peels merge: %d of 100 vertices kept", c0->n);
    cr_expect_eq(c1->n, 100, "no peel, no merging");
    /* a merged-away vertex comes back as a station at its place (below),
     * one another crack joins too */
    cr_expect_eq(c0->idx[0], 0);
    cr_expect_eq(c0->idx[c0->n - 1], 99);
    /* details: every removed vertex, and the stations give back the fine path */
    cr_expect_eq(c0->dstart[c0->n - 1], 100 - c0->n);
    const PeelStation *st = H.snap.stations[0].st;
    int ns = H.snap.stations[0].n;
    cr_assert_eq(ns, 100);
    for (int i = 0; i < ns; i++) {
        cr_expect_lt(peel_v2_len(peel_v2_sub(st[i].p, H.net.cracks[0].pts[i])), 1e-12);
        cr_expect_float_eq(peel_v2_len(st[i].n), 1.0, 1e-9);
    }
}

Test(merge, a_segment_a_later_junction_split_keeps_the_cracks_own_widths, .init = hand_setup, .fini = hand_teardown)
{
    /* a crack whose own adhesion widths (4 mm, as peel_grid_adhesion_widths
     * hands them down, smoothed) differ from what one march across the
     * grid finds (the detached band: some 5 cm); a younger crack splits one
     * of its segments. The coarse segment over the split vertex is the
     * crack's own segment and keeps its widths; measured again on the grid
     * it widened over tenfold, so that a younger crack's T changed the older
     * one's merge, its peel directions and strips, and its curls sank
     * between aging frames */
    H.def.merge = (PeelMergeDef){.levels = 0, .max_turn = 40, .adhesion_ratio = 0.5, .max_deviation = 0.75};
    PeelGrid *g = H.grid;
    for (int i = 0; i < g->nx * g->ny; i++)
        if (fabs(peel_grid_cell_centre(g, i).y - 0.25) < 0.05)
            g->cells[i].detached = PEEL_CELL_DETACHED;
    hand_crack(0.25, 0.1, 0.9, 100, 0.001, 0.004, PEEL_END_BOUNDARY);
    PeelCrack *c = &H.net.cracks[0];
    cr_assert_eq(peel_crack_split(c, 61, 0.4), 62);
    hand_build(0);
    const PeelCoarse *co = &H.snap.merged.cracks[0];
    cr_assert_eq(co->n, 100, "the crack's own 100 vertices, the split one left out");
    cr_assert_eq(co->idx[61], 61);
    cr_assert_eq(co->idx[62], 63);
    for (int sd = 0; sd < 2; sd++)
        cr_expect_float_eq(co->segs[61].wa[sd], 0.004, 1e-12, "side %d: %g wide over the split vertex", sd,
                           co->segs[61].wa[sd]);
}
