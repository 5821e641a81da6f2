/* The shading mask (5): the base in the openings and where a curl took the
 * paint, paint elsewhere, row 0 on top. */
#include "hand.h"

Test(mask, mask_base_in_the_opening_paint_far_away_row_zero_on_top, .init = hand_setup, .fini = hand_teardown)
{
    /* a crack at y = 0.4 of a surface 0.5 high: near the top */
    hand_crack(0.4, 0.0, 1.0, 50, 0.01, 0.0, PEEL_END_BOUNDARY);
    hand_build(0);
    const PeelSurfaceDef *d = &H.def;
    uint16_t *px = malloc(sizeof *px * (size_t)d->mask.width * d->mask.height);
    /* in two pieces of rows, as the program may schedule them */
    peel_mask_render_rows(&H.snap, &d->mask, px, 0, 37);
    peel_mask_render_rows(&H.snap, &d->mask, px, 37, d->mask.height);
    int w = d->mask.width, h = d->mask.height;
    cr_assert_eq(h, 100);
    /* y = 0.4 of 0.5 is row 20 from the top */
    cr_expect_eq(px[20 * w + 100], 0, "inside the opening: base");
    cr_expect_eq(px[80 * w + 100], 65535, "far from the crack: paint");
    cr_expect_eq(px[5 * w + 100], 65535, "above the crack: paint");
    /* anti-aliased: some pixel at the edge lies strictly between */
    int between = 0;
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++)
            between += px[j * w + i] > 0 && px[j * w + i] < 65535;
    cr_expect_gt(between, 0);
    /* a 2 cm opening on a 0.5 m, 100-pixel-tall mask is about 4 rows */
    int base_rows = 0;
    for (int j = 0; j < h; j++)
        base_rows += px[j * w + 100] < 32768;
    cr_expect(base_rows >= 3 && base_rows <= 5, "rows of base: %d", base_rows);
    free(px);
}

Test(mask, loose_paint_shows_the_base_only_where_a_curl_took_it, .init = hand_setup, .fini = hand_teardown)
{
    /* the shutters' arrowheads: a strip hovering about min_width, 8 cm
     * stretches under it (too long to be a dip) between stretches over
     * it. The mask showed the base out to the loose strip everywhere (in
     * the narrow stretches too, fading), while curls lay only over the
     * wide ones, cut straight across: beside every sheet's end, bare base
     * that no sheet had come from, like a barb. Now paint too narrow to
     * curl stays where it lies, and a sheet narrows to a point where its
     * run ends: every place the mask shows bare base beside the opening is
     * where some curl's paint lay */
    H.def.curl.thickness = 0;
    H.def.curl.min_width = 0.02;
    hand_crack(0.25, 0.1, 0.9, 60, 0.001, 0.05, PEEL_END_BOUNDARY);
    PeelCrack *c = &H.net.cracks[0];
    for (int k = 0; k < c->n - 1; k++)
        c->segs[k].wa[0] = 0.001 + ((k / 6) % 2 ? 1.5 : 0.6) * H.def.curl.min_width;
    hand_build(1);
    const PeelStations *s = &H.snap.stations[0];
    int bare = 0, kept = 0;
    for (int j = 0; j < s->n; j++) {
        const PeelStation *st = &s->st[j];
        double strip = st->outer[0] - st->wc[0];
        /* the narrow stretches keep their paint, or the mask and the
         * curls would disagree there */
        kept += strip <= 1e-12;
        if (strip < 0.05 * H.def.curl.min_width)
            continue; /* (the last of a point, narrower than a sheet starts) */
        PeelVec2 q = peel_v2_add(st->p, peel_v2_scale(st->n, st->wc[0] + 0.5 * strip));
        bare++;
        cr_expect(on_a_curl(&H.mesh, q), "station %d: bare base at (%g, %g), %g beside the opening, under no curl's paint",
                  j, q.x, q.y, 0.5 * strip);
    }
    cr_expect_gt(bare, 10, "%d stations show bare base beside the opening", bare);
    cr_expect_gt(kept, 10, "%d stations keep their loose paint", kept);
    /* right into the point: half a row from a station that keeps its
     * paint, where the strip is still over 2 % of min_width, the bare base
     * is a curl's too (no nub of it where the sheet starts a row late) */
    int tips = 0;
    for (int j = 0; j + 1 < s->n; j++)
        for (int e = 0; e < 2; e++) {
            const PeelStation *z = &s->st[e ? j + 1 : j], *w = &s->st[e ? j : j + 1];
            double ez = z->outer[0] - z->wc[0], ew = w->outer[0] - w->wc[0];
            if (ez > 1e-12 || !(ew > 0))
                continue;
            double len = peel_v2_len(peel_v2_sub(w->p, z->p));
            double f = 0.5 / peel_station_pieces(z, w, H.def.curl.max_poly), strip = ew * f;
            if (strip < 0.02 * H.def.curl.min_width)
                continue;
            PeelVec2 p = peel_v2_lerp(z->p, w->p, f), n = peel_v2_norm(peel_v2_lerp(z->n, w->n, f));
            double wc = z->wc[0] + (w->wc[0] - z->wc[0]) * f;
            PeelVec2 q = peel_v2_add(p, peel_v2_scale(n, wc + 0.5 * strip));
            tips++;
            cr_expect(on_a_curl(&H.mesh, q), "bare base at (%g, %g), %g from the point's station, under no curl's paint",
                      q.x, q.y, f * len);
        }
    cr_expect_geq(tips, 2, "%d points where a sheet starts", tips);
    /* and a sheet ends in a point: no wider than PEEL_STRIP_SLOPE times its
     * distance from the last station that keeps its paint */
    for (int j = 0; j < s->n; j++)
        for (int k = 0; k < s->n; k++)
            if (s->st[k].outer[0] - s->st[k].wc[0] <= 1e-12)
                cr_expect_leq(s->st[j].outer[0] - s->st[j].wc[0],
                              PEEL_STRIP_SLOPE * fabs(s->st[j].s - s->st[k].s) + 1e-12,
                              "station %d: %g wide, %g from station %d that keeps its paint", j,
                              s->st[j].outer[0] - s->st[j].wc[0], fabs(s->st[j].s - s->st[k].s), k);
}
