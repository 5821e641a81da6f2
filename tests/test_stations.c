/* The stations (strip/stations.c) and their owners (strip/own.c): which
 * crack curls which paint, strips cut at older cracks' strips, runs too
 * narrow to curl, the border, stations opened part way. */
#include "hand.h"

Test(stations, a_younger_crack_curls_only_paint_the_older_one_does_not, .init = hand_setup, .fini = hand_teardown)
{
    /* 3 cm apart: the older crack with 2 cm of loose paint each side, the
     * younger with 5 cm, which without owners would curl a strip across
     * the older one's */
    hand_crack(0.23, 0.1, 0.9, 80, 0.001, 0.05, PEEL_END_BOUNDARY);
    hand_build(1);
    double *young_alone = outer_copy(0, 0);
    peel_network_free(&H.net);
    peel_network_init(&H.net);
    hand_crack(0.20, 0.1, 0.9, 80, 0.001, 0.02, PEEL_END_BOUNDARY);
    hand_rebuild();
    double *alone[2] = {outer_copy(0, 0), outer_copy(0, 1)};
    hand_crack(0.23, 0.1, 0.9, 80, 0.001, 0.05, PEEL_END_BOUNDARY);
    hand_rebuild();
    /* the older one keeps its peel, both sides */
    for (int j = 0; j < H.snap.stations[0].n; j++)
        for (int sd = 0; sd < 2; sd++)
            cr_expect_float_eq(H.snap.stations[0].st[j].outer[sd], alone[sd][j], 1e-12, "older crack's station %d cut", j);
    free(alone[0]);
    free(alone[1]);
    /* the younger one stops where the older one's strip begins (y = 0.22,
     * the cracks wave by 2 mm) and keeps its other side */
    const PeelStations *y = &H.snap.stations[1];
    int checked = 0;
    for (int j = 0; j < y->n; j++) {
        const PeelStation *st = &y->st[j];
        PeelVec2 down = hinge_of(st, 1);
        cr_expect_geq(down.y, 0.22 - 0.004, "the younger crack curls paint at y = %g, in the older one's strip", down.y);
        /* (where none of its strip curls, the hinge is on the opening) */
        cr_expect_geq(st->outer[1], st->wc[1] - 1e-12, "its hinge at %g, inside its opening", down.y);
        cr_expect_float_eq(st->outer[0], young_alone[j], 1e-12, "its other side cut to %g", st->outer[0]);
        checked++;
    }
    cr_expect_gt(checked, 50);
    free(young_alone);
}

Test(stations, a_crack_that_meets_an_older_one_curls_none_of_its_peel, .init = hand_setup, .fini = hand_teardown)
{
    /* an older crack along y = 0.25, a younger one coming down to it at
     * x = 0.5; both with 5 cm of loose paint each side. The older crack's
     * strip is as it was alone; the younger crack curls nothing inside it
     * and all its own strip beyond it. */
    hand_crack(0.25, 0.1, 0.9, 80, 0.001, 0.05, PEEL_END_BOUNDARY);
    hand_build(1);
    double *alone[2] = {outer_copy(0, 0), outer_copy(0, 1)};
    PeelVec2 down[2] = {{0.5, 0.45}, {0.5, 0.251}};
    hand_path(down, 2, 40, 0.001, 0.05, PEEL_END_BOUNDARY);
    hand_rebuild();
    const PeelStations *old = &H.snap.stations[0], *young = &H.snap.stations[1];
    for (int j = 0; j < old->n; j++)
        for (int sd = 0; sd < 2; sd++)
            cr_expect_float_eq(old->st[j].outer[sd], alone[sd][j], 1e-12, "the older crack cut at x = %g",
                               old->st[j].p.x);
    free(alone[0]);
    free(alone[1]);
    int inside = 0, beyond = 0;
    for (int j = 0; j < young->n; j++) {
        const PeelStation *st = &young->st[j];
        double dy = st->p.y - 0.25;
        for (int sd = 0; sd < 2; sd++) {
            /* its hinge above the older strip's edge there (the older one's
             * hinges, side 0, joined) */
            PeelVec2 hg = hinge_of(st, sd);
            for (int k = 0; k + 1 < old->n; k++) {
                PeelVec2 a = hinge_of(&old->st[k], 0), b = hinge_of(&old->st[k + 1], 0);
                if ((a.x - hg.x) * (b.x - hg.x) <= 0 && a.x != b.x && st->outer[sd] > st->wc[sd])
                    cr_expect_gt(hg.y, a.y + (b.y - a.y) * (hg.x - a.x) / (b.x - a.x), "the younger crack's hinge at (%g, %g) in the older strip", hg.x, hg.y);
            }
            /* the older strip is at least 3.4 cm wide (its concave bends
             * narrow it from 5): there the younger curls nothing */
            if (dy < 0.03) {
                cr_expect_leq(st->outer[sd], st->wc[sd] + 1e-12, "%g above the older crack the younger one curls %g", dy,
                              st->outer[sd]);
                inside++;
            }
            if (dy > 0.06) {
                /* widening again from the cut no faster than PEEL_STRIP_SLOPE */
                cr_expect_geq(st->outer[sd], fmin(0.05, PEEL_STRIP_SLOPE * (dy - 0.055)), "%g above the older crack its strip cut to %g", dy,
                              st->outer[sd]);
                beyond++;
            }
        }
    }
    cr_expect_gt(inside, 10);
    cr_expect_gt(beyond, 10);
}

Test(stations, one_row_a_little_under_min_width_does_not_split_a_strip, .init = hand_setup, .fini = hand_teardown)
{
    /* 5 cm strips both sides; on one side one vertex's strip narrows to
     * 0.9 cell (min_width is one), the rows beside it still wider: two
     * strips meeting on that row would lie over each other there */
    H.def.curl.thickness = 0; /* no rims: a strip is one piece */
    hand_crack(0.25, 0.1, 0.9, 60, 0.001, 0.05, PEEL_END_BOUNDARY);
    PeelCrack *c = &H.net.cracks[0];
    c->segs[29].wa[0] = c->segs[30].wa[0] = 0.001 + 0.9 * H.def.cell_size;
    hand_build(1);
    cr_expect_eq(mesh_pieces(&H.mesh), 2, "%d strips for the two sides", mesh_pieces(&H.mesh));
    /* a real gap (two narrow vertices) still ends it */
    peel_mesh_free(&H.mesh);
    peel_snapshot_free(&H.snap);
    c->segs[28].wa[0] = c->segs[31].wa[0] = c->segs[29].wa[0];
    hand_build(1);
    cr_expect_eq(mesh_pieces(&H.mesh), 3, "%d strips: the narrow side in two", mesh_pieces(&H.mesh));
}

Test(stations, a_short_dip_of_loose_paint_does_not_split_a_strip, .init = hand_setup, .fini = hand_teardown)
{
    /* the shutters' barbs: a strip hovering about min_width curled as
     * short sheets, cut straight across at every dip and lying over the
     * bare base beside them. A dip no longer than 2 min_width where the
     * paint is still loose (here down to 0.03 min_width over 3 cm) is curled
     * through, narrower, as one sheet; a long one still ends it */
    H.def.curl.thickness = 0; /* no rims: a strip is one piece */
    H.def.curl.min_width = 0.02;
    hand_crack(0.25, 0.1, 0.9, 60, 0.001, 0.05, PEEL_END_BOUNDARY);
    PeelCrack *c = &H.net.cracks[0];
    c->segs[30].wa[0] = c->segs[31].wa[0] = 0.001 + 0.3 * H.def.curl.min_width;
    hand_build(1);
    cr_expect_eq(mesh_pieces(&H.mesh), 2, "%d strips for the two sides", mesh_pieces(&H.mesh));
    peel_mesh_free(&H.mesh);
    peel_snapshot_free(&H.snap);
    for (int k = 24; k <= 36; k++)
        c->segs[k].wa[0] = c->segs[30].wa[0];
    hand_build(1);
    cr_expect_eq(mesh_pieces(&H.mesh), 3, "%d strips: over 17 cm the narrow side in two", mesh_pieces(&H.mesh));
}

Test(stations, a_crack_that_stops_a_hair_short_of_the_border_ends_on_it)
{
    /* the shutters with 2 added to their seeds: on slat r19 a step ended
     * 6e-8 m short of the border, the next made a segment of that length
     * to it, and the curls' rows at its two ends lay on one another (180
     * degree folds, 14 pairs of coplanar triangles over each other). An
     * end that comes within 0.05 cells of the border is put on it, so
     * every other vertex keeps that far off (9 vertices were nearer
     * before); and no curl triangles of a slat cut through each other
     * (crossing_pairs does not count coplanar ones like those, so this
     * half guards the rest) */
    PeelError err = {{0}};
    Run r;
    load_seeded("scenes/shutters.scene", 2, &r);
    int near = 0, vertices = 0, crossing = 0, tris = 0;
    for (int i = 0; i < r.scene.n_surfaces; i++) {
        run_def(&r.scene.surfaces[i], &r);
        double h = r.def.cell_size, W = r.def.width, H = r.def.height;
        for (int c = 0; c < r.snap.net.n; c++) {
            const PeelCrack *k = &r.snap.net.cracks[c];
            for (int v = 0; v < k->n; v++, vertices++) {
                double d = fmin(fmin(k->pts[v].x, W - k->pts[v].x), fmin(k->pts[v].y, H - k->pts[v].y));
                if (d > 1e-12 && d < 0.05 * h - 1e-12) {
                    near++;
                    cr_log_error("%s: crack %d's vertex %d is %g from the border", r.def.name, c, v, d);
                }
            }
        }
        Tris t = {peel_map_plane(), NULL, 0, 0};
        PeelCurlDef def = r.def.curl;
        def.thickness = 0; /* the strips themselves */
        long long faces;
        cr_assert_eq(peel_curl_stream(&r.snap, &def, keep_tris, &t, &faces, &err), 0, "%s", err.msg);
        long long x = crossing_pairs(&t);
        if (x)
            cr_log_error("%s: %lld pairs of curl triangles cut through each other", r.def.name, x);
        crossing += (int)x;
        tris += t.n;
        free(t.p);
        peel_snapshot_free(&r.snap);
        peel_surface_destroy(r.surf);
        r.surf = NULL;
        memset(&r.snap, 0, sizeof r.snap);
    }
    cr_expect_gt(vertices, 1000);
    cr_expect_gt(tris, 50000);
    cr_expect_eq(near, 0, "%d of %d crack vertices a hair from the border", near, vertices);
    cr_expect_eq(crossing, 0, "%d pairs of curl triangles cut through each other", crossing);
    peel_scene_clear(&r.scene);
}

Test(stations, a_later_junction_changes_none_of_an_older_cracks_stations, .init = hand_setup, .fini = hand_teardown)
{
    /* a crack with wide peels, merged; then a younger crack joins it at a
     * point it splits a segment at (as intersect.c's peel_sim_join does): the older
     * crack's stations (where its rows go, which way they peel, how wide)
     * are what they were. They came from a merge that kept every joined
     * vertex and laid a row at a split one, so its peel turned and its rows
     * moved when younger cracks met it, and a curl could sink as the paint
     * aged */
    H.def.merge = (PeelMergeDef){.levels = 4, .max_turn = 40, .adhesion_ratio = 0.5, .max_deviation = 0.75};
    PeelGrid *g = H.grid;
    for (int i = 0; i < g->nx * g->ny; i++)
        if (fabs(peel_grid_cell_centre(g, i).y - 0.25) < 0.05)
            g->cells[i].detached = PEEL_CELL_DETACHED;
    hand_crack(0.25, 0.1, 0.9, 100, 0.001, 0.04, PEEL_END_BOUNDARY);
    hand_build(1);
    PeelStations before = H.snap.stations[0];
    PeelStation *was = malloc(sizeof *was * (size_t)before.n);
    cr_assert(was);
    memcpy(was, before.st, sizeof *was * (size_t)before.n);
    int n = before.n;
    PeelCrack *c = &H.net.cracks[0];
    int v = peel_crack_split(c, 61, 0.4);
    cr_assert_geq(v, 0);
    hand_rebuild();
    const PeelStations *after = &H.snap.stations[0];
    cr_assert_eq(after->n, n, "%d stations after the junctions, %d before", after->n, n);
    for (int j = 0; j < n; j++) {
        const PeelStation *a = &was[j], *b = &after->st[j];
        cr_expect(peel_v2_len(peel_v2_sub(a->p, b->p)) < 1e-12, "station %d moved", j);
        cr_expect(peel_v2_len(peel_v2_sub(a->n, b->n)) < 1e-12, "station %d turned", j);
        for (int sd = 0; sd < 2; sd++)
            cr_expect_float_eq(a->outer[sd], b->outer[sd], 1e-12, "station %d's strip %g, was %g", j, b->outer[sd],
                               a->outer[sd]);
    }
    free(was);
}

Test(stations, no_two_cracks_lay_their_loose_sheets_over_each_other)
{
    /* the wall with 4 added to its seeds: a younger crack runs through the
     * edge of an older one's wide peel, and where one of its rows was cut
     * at the older strip and the next was not, the quad between them lay
     * over the older sheet (11 pairs of flat triangles). The owners pass
     * now cuts the strip as the quads between rows lay it, too. With 1
     * added: at a T-junction the younger crack's opening lies under the
     * older one's strip, and rows towards the younger one's point, before
     * the first of the owners' cuts, laid paint there (66 pairs): where the
     * owners cut a station's strip the sheet starts at that cut. With 1
     * added and adhesion 0.66: a younger crack whose path crosses an older
     * one's strip edge where its own strip narrows to nothing, and the
     * curl's rows towards that point (curl.c) reached 0.5 mm over the older
     * sheet (90 pairs): a station without a strip whose opening reaches an
     * older strip counts as cut */
    static const int seeds[3] = {4, 1, 1};
    /* at the adhesion the wall had then (0.68; it ships 0.9 since, a
     * tenth of it peeling): wide peels that meet */
    static const double adhesion[3] = {0.68, 0.68, 0.66};
    for (int k = 0; k < 3; k++) {
        PeelError err = {{0}};
        Run r;
        load_seeded("scenes/wall.scene", seeds[k], &r);
        if (adhesion[k] > 0)
            r.scene.surfaces[0].paint.adhesion.value = adhesion[k];
        /* and its wide peels whole, as then: no cells breaking off, no
         * sheet cut to its edge (docs/model.md, "Cells let go whole") */
        r.scene.surfaces[0].paint.brittleness.value = 0;
        r.scene.surfaces[0].curl.max_strip = 0;
        run_def(&r.scene.surfaces[0], &r);
        PeelCurlDef def = r.def.curl;
        def.thickness = 0;
        def.cup = 0; /* the loose sheets flat, where they lie over each other */
        Flat t = {.z = def.offset};
        long long faces;
        cr_assert_eq(peel_curl_stream(&r.snap, &def, keep_flat, &t, &faces, &err), 0, "%s", err.msg);
        cr_assert_gt(t.n, 10000, "%d flat triangles", t.n);
        long long x = flat_overlaps(&t, 1e-9);
        cr_expect_eq(x, 0, "seed +%d (adhesion %g): %lld pairs of flat curl triangles of two cracks over each other",
                     seeds[k], adhesion[k] > 0 ? adhesion[k] : r.scene.surfaces[0].paint.adhesion.value, x);
        free(t.p);
        free(t.chunk);
        run_free(&r);
    }
}

/* ---- the stations' passes (stations.h) and the owners' index (own.h) ---- */

Test(stations, the_owners_index_cuts_a_row_at_an_older_strip_and_writes_no_station, .init = hand_setup, .fini = hand_teardown)
{
    /* an older crack with 2 cm of loose paint each side, a younger one 3
     * cm above it with 5 cm */
    hand_crack(0.20, 0.1, 0.9, 80, 0.001, 0.02, PEEL_END_BOUNDARY);
    hand_crack(0.23, 0.1, 0.9, 80, 0.001, 0.05, PEEL_END_BOUNDARY);
    hand_build(0);
    PeelStation *before[2] = {stations_copy(&H.snap.stations[0]), stations_copy(&H.snap.stations[1])};
    PeelMap map = peel_surface_map(&H.def);
    PeelOwners *o = NULL;
    cr_assert_eq(peel_owners_create(H.snap.stations, 2, &map, H.def.width, H.def.height, H.def.wrap, H.def.cell_size,
                                    H.def.curl.max_poly, &o), 0);
    cr_assert(o);
    const PeelStation *young = &H.snap.stations[1].st[H.snap.stations[1].n / 2];
    const PeelStation *old = &H.snap.stations[0].st[H.snap.stations[0].n / 2];
    /* the younger crack's row down stops short of the older strip (y 0.22,
     * less the gap; the cracks wave by 2 mm) */
    double t = peel_owners_row_clip(o, 1, young->s, young->p, peel_v2_scale(young->n, -1), 0.05);
    cr_expect(t > 0.004 && t < 0.014, "the younger crack's row cut at %g", t);
    /* the older crack's row up is whole: paint loose before the younger
     * crack came is not the younger one's */
    double u = peel_owners_row_clip(o, 0, old->s, old->p, old->n, 0.05);
    cr_expect_float_eq(u, 0.05, 1e-12, "the older crack's row cut at %g", u);
    peel_owners_destroy(o);
    for (int c = 0; c < 2; c++) {
        cr_expect_eq(memcmp(before[c], H.snap.stations[c].st, sizeof *before[c] * (size_t)H.snap.stations[c].n), 0,
                     "crack %d's stations written by the index", c);
        free(before[c]);
    }
    /* nothing to cut: no index */
    cr_expect_eq(peel_owners_create(H.snap.stations, 0, &map, H.def.width, H.def.height, H.def.wrap, H.def.cell_size,
                                    H.def.curl.max_poly, &o), 0);
    cr_expect_null(o);
}

Test(stations, stations_opened_part_way_are_the_same_strips_nearer_the_crack, .init = hand_setup, .fini = hand_teardown)
{
    hand_crack(0.25, 0.1, 0.9, 80, 0.002, 0.03, PEEL_END_FREE);
    hand_build(0);
    PeelMap map = peel_surface_map(&H.def);
    PeelStations *full = NULL, *half = NULL;
    cr_assert_eq(peel_stations_build(&H.def, &map, &H.snap.net, &H.snap.merged, &H.snap.flakes, 1, 1, NULL, &full), 0);
    cr_assert_eq(peel_stations_build(&H.def, &map, &H.snap.net, &H.snap.merged, &H.snap.flakes, 0.5, 1, NULL, &half), 0);
    /* opened all the way: the snapshot's own stations */
    cr_assert_eq(full[0].n, H.snap.stations[0].n);
    cr_expect_eq(memcmp(full[0].st, H.snap.stations[0].st, sizeof *full[0].st * (size_t)full[0].n), 0);
    cr_assert_eq(half[0].n, full[0].n);
    for (int j = 0; j < full[0].n; j++) {
        const PeelStation *a = &full[0].st[j], *b = &half[0].st[j];
        cr_expect(a->p.x == b->p.x && a->p.y == b->p.y && a->s == b->s, "station %d moved", j);
        for (int sd = 0; sd < 2; sd++) {
            cr_expect_float_eq(b->wc[sd], 0.5 * a->wc[sd], 1e-15, "station %d's opening", j);
            /* the hinge where it was, less the half of the opening not open yet */
            cr_expect_float_eq(b->outer[sd], a->outer[sd] - 0.5 * a->wc[sd], 1e-15, "station %d's strip", j);
        }
    }
    peel_stations_free(full, H.snap.net.n);
    peel_stations_free(half, H.snap.net.n);
}
