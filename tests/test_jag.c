/* The jag (rough.jag; docs/model.md, "Jagged fine paths"): under the
 * rough path's bends, straight pieces between seeded knots from
 * rough.jag_fine apart, each corner on a point of the path. It makes the
 * path longer at the finest rulers only, kinks it irregularly, stays
 * within its reach, is the same on a grid up to four times as fine, and
 * keeps the junctions exact and the paths apart; off (0), nothing
 * changes. */
#include <math.h>

#include "support.h"

/* 3 mm of jag from knots 1 mm apart: the setting measured in
 * docs/model.md, "Jagged fine paths" */
#define JAG 0.003
#define JAG_FINE 0.001

/* Surface which of the shipped door with the jag (jag 0: as shipped),
 * cell size times k, simulated into r. */
static void door_jag(int which, double k, double jag, Run *r)
{
    Run all;
    load_seeded("scenes/door.scene", 0, &all);
    cr_assert_lt(which, all.scene.n_surfaces);
    PeelSurfaceDef def = all.scene.surfaces[which];
    def.rough.jag = jag;
    def.rough.jag_fine = JAG_FINE;
    def.cell_size *= k;
    cr_assert_eq(peel_surface_def_resolve(&def), 0);
    memset(r, 0, sizeof *r);
    r->scene = all.scene; /* the def's textures: run_free frees it */
    run_def(&def, r);
}

/* The point at arc length s of crack c's stations (cum: their arc lengths). */
static PeelVec2 point_at(const PeelStations *c, const double *cum, double s)
{
    int i = 0;
    while (i + 2 < c->n && cum[i + 1] <= s)
        i++;
    double l = cum[i + 1] - cum[i];
    return peel_v2_lerp(c->st[i].p, c->st[i + 1].p, l > 0 ? (s - cum[i]) / l : 0);
}

/* The divider walk (chords of length r, searched in steps of r / 16) with
 * its last, shorter step counted, so a straight line reads its length at
 * every r: tools/roughness.py drops that step, and a straight crack 8 h
 * long reads a dimension of 1.17 there, 20 h long 1.05. -1: shorter than
 * 2 r. */
static double walk(const PeelStations *c, const double *cum, double r)
{
    double total = cum[c->n - 1], s = 0, len = 0;
    if (total < 2 * r)
        return -1;
    PeelVec2 cur = c->st[0].p;
    for (;;) {
        double s2 = s;
        while (s2 < total && peel_v2_len(peel_v2_sub(point_at(c, cum, s2), cur)) < r)
            s2 += r / 16;
        if (s2 >= total)
            break;
        cur = point_at(c, cum, s2), s = s2, len += r;
    }
    return len + peel_v2_len(peel_v2_sub(c->st[c->n - 1].p, cur));
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The median over the cracks 8 h long or more of the length walked with
 * a ruler of h / 8 over that with one of 4 h (h the cell given, so two
 * grids are measured alike): how much longer the path is at the finest
 * scale than the long chords say. */
static double finer_length(const PeelSnapshot *snap, double h)
{
    double *v = malloc(sizeof *v * (size_t)(snap->net.n + 1));
    cr_assert(v);
    int nv = 0;
    for (int c = 0; c < snap->net.n; c++) {
        const PeelStations *s = &snap->stations[c];
        if (s->n < 2)
            continue;
        double *cum = malloc(sizeof *cum * (size_t)s->n);
        cr_assert(cum);
        cum[0] = 0;
        for (int i = 1; i < s->n; i++)
            cum[i] = cum[i - 1] + peel_v2_len(peel_v2_sub(s->st[i].p, s->st[i - 1].p));
        double fine = walk(s, cum, h / 8), coarse = walk(s, cum, 4 * h);
        if (fine > 0 && coarse > 0)
            v[nv++] = fine / coarse;
        free(cum);
    }
    qsort(v, (size_t)nv, sizeof *v, by_value);
    double m = nv ? v[nv / 2] : 0;
    free(v);
    cr_assert_geq(nv, 5, "only %d cracks long enough", nv);
    return m;
}

/* Crack c's points where the path turns by more than deg, into *turns, of *points. */
static void count_turns(const PeelStations *c, double deg, long *turns, long *points)
{
    for (int i = 1; i + 1 < c->n; i++) {
        PeelVec2 u = peel_v2_sub(c->st[i].p, c->st[i - 1].p), v = peel_v2_sub(c->st[i + 1].p, c->st[i].p);
        *turns += fabs(atan2(peel_v2_cross(u, v), peel_v2_dot(u, v))) > deg * M_PI / 180;
        (*points)++;
    }
}

/* The turns over deg per metre of path (per metre: a finer grid cuts
 * the straight pieces into more points, which do not turn). */
static double turns_per_metre(const PeelSnapshot *snap, double deg)
{
    long turns = 0, points = 0;
    double length = 0;
    for (int c = 0; c < snap->net.n; c++) {
        const PeelStations *s = &snap->stations[c];
        count_turns(s, deg, &turns, &points);
        length += s->n ? s->st[s->n - 1].s : 0;
    }
    return length > 0 ? turns / length : 0;
}

/* The jag makes the path longer at the finest rulers (on the door's
 * first panel its gentle bends are 1.018 longer at h / 8 than at 4 h;
 * with the jag 1.083), kinks it (400 turns over 20 degrees a metre, 16
 * without), and the points it adds are its knots' (about one per 1.44
 * jag_fine: 0.51 a jag_fine), not a finer cut everywhere. */
Test(jag, the_jag_lengthens_the_path_at_the_finest_scale_and_kinks_it_at_its_knots)
{
    Run off, on;
    door_jag(0, 1, 0, &off);
    door_jag(0, 1, JAG, &on);
    double h = off.def.cell_size, lo = finer_length(&off.snap, h), hi = finer_length(&on.snap, h);
    cr_expect_lt(lo, 1.03, "without the jag the paths are %.3f longer at h / 8", lo);
    cr_expect_gt(hi, lo + 0.03, "with the jag %.3f longer at h / 8 (without %.3f)", hi, lo);
    double kinks_off = turns_per_metre(&off.snap, 20), kinks_on = turns_per_metre(&on.snap, 20);
    cr_expect_gt(kinks_on, 0.2 / JAG_FINE, "%.0f turns over 20 degrees a metre with the jag", kinks_on);
    cr_expect_gt(kinks_on, 5 * kinks_off, "%.0f turns over 20 degrees a metre with the jag, %.0f without", kinks_on,
                 kinks_off);
    long n_off = 0, n_on = 0;
    double length = 0;
    for (int c = 0; c < on.snap.net.n; c++) {
        const PeelStations *s = &on.snap.stations[c];
        n_on += s->n;
        n_off += off.snap.stations[c].n;
        length += s->n ? s->st[s->n - 1].s : 0;
    }
    double added = (double)(n_on - n_off) / (length / JAG_FINE);
    cr_expect(added > 0.4 && added < 0.8, "%.2f points added per jag_fine of path", added);
    run_free(&off), run_free(&on);
}

/* Within reach: no point moves farther off the simulated path than the
 * bends and the jag together allow (4.2 mm of 5), except where a joining
 * end goes to the path it meets; and the jag does move it (the bends
 * alone stay within rough.amplitude: no point past it without the jag,
 * 872 of 7738 with it). */
Test(jag, the_jag_moves_the_path_no_farther_than_its_reach)
{
    Run on;
    door_jag(0, 1, JAG, &on);
    double reach = on.def.rough.amplitude + JAG, T = on.def.rough.scale, far = 0;
    long beyond_bends = 0, points = 0;
    for (int c = 0; c < on.snap.net.n; c++) {
        const PeelStations *s = &on.snap.stations[c];
        const PeelCrack *k = &on.snap.net.cracks[c];
        double total = s->n ? s->st[s->n - 1].s : 0;
        for (int i = 0; i < s->n; i++) {
            int joining = (k->ends[0].kind == PEEL_END_JUNCTION && s->st[i].s < T) ||
                          (k->ends[1].kind == PEEL_END_JUNCTION && total - s->st[i].s < T);
            if (joining)
                continue;
            double d = path_dist(k, s->st[i].p);
            far = fmax(far, d);
            beyond_bends += d > on.def.rough.amplitude;
            points++;
        }
    }
    cr_expect_leq(far, reach * 1.001, "a point %.2f mm off the simulated path (reach %.2f mm)", far * 1e3, reach * 1e3);
    cr_expect_gt(beyond_bends, points / 100, "%ld of %ld points past the bends' amplitude", beyond_bends, points);
    run_free(&on);
}

/* The jag is laid in metres along the path from its first point: on a
 * grid twice and four times as fine the paths are as much longer at the
 * finest scale and kink as often (issue 11's limits: h ... h / 4; 1.083,
 * 1.081, 1.075 and 402, 419, 426 turns a metre). */
Test(jag, the_jag_is_the_same_on_a_grid_up_to_four_times_as_fine)
{
    Run r[3];
    double k[3] = {1, 0.5, 0.25}, len[3], kinks[3];
    for (int i = 0; i < 3; i++) {
        door_jag(0, k[i], JAG, &r[i]);
        len[i] = finer_length(&r[i].snap, r[0].def.cell_size);
        kinks[i] = turns_per_metre(&r[i].snap, 20);
    }
    for (int i = 1; i < 3; i++) {
        cr_expect_lt(fabs(len[i] - len[0]), 0.2 * (len[0] - 1), "h / %.0f: %.3f longer at h / 8, at h %.3f",
                     1 / k[i], len[i], len[0]);
        cr_expect_lt(fabs(kinks[i] - kinks[0]), 0.25 * kinks[0], "h / %.0f: %.0f turns over 20 degrees a metre, at h %.0f",
                     1 / k[i], kinks[i], kinks[0]);
    }
    for (int i = 0; i < 3; i++)
        run_free(&r[i]);
}

/* Which side of line ab c lies: -1, 0 (on it, within rounding: a
 * joining end lies on the path it meets) or 1. */
static int side_of(PeelVec2 a, PeelVec2 b, PeelVec2 c)
{
    double o = peel_v2_cross(peel_v2_sub(b, a), peel_v2_sub(c, a));
    return o > 1e-18 ? 1 : (o < -1e-18 ? -1 : 0);
}

/* Whether segments ab and cd cross properly (not merely touch). */
static int crosses(PeelVec2 a, PeelVec2 b, PeelVec2 c, PeelVec2 d)
{
    return side_of(a, b, c) * side_of(a, b, d) < 0 && side_of(c, d, a) * side_of(c, d, b) < 0;
}

/* On every panel of the door, with the jag: each joining end lies
 * exactly on the jagged path it meets, and no two paths cross (nor one
 * itself). */
Test(jag, with_the_jag_junctions_stay_exact_and_no_paths_cross_on_any_panel)
{
    for (int p = 0; p < 6; p++) {
        Run r;
        door_jag(p, 1, JAG, &r);
        const PeelSnapshot *snap = &r.snap;
        int joins = 0, crossings = 0;
        for (int c = 0; c < snap->net.n; c++)
            for (int e = 0; e < 2 && snap->stations[c].n >= 2; e++) {
                const PeelEnd *en = &snap->net.cracks[c].ends[e];
                if (en->kind != PEEL_END_JUNCTION)
                    continue;
                const PeelStations *s = &snap->stations[c];
                double d = stations_dist(&snap->stations[en->joins], s->st[e ? s->n - 1 : 0].p);
                cr_expect_lt(d, 1e-9, "panel %d: crack %d's end %d lies %g off crack %d", p + 1, c, e, d, en->joins);
                joins++;
            }
        for (int a = 0; a < snap->net.n; a++)
            for (int b = a; b < snap->net.n; b++) {
                const PeelStations *A = &snap->stations[a], *B = &snap->stations[b];
                for (int i = 0; i + 1 < A->n; i++)
                    for (int j = a == b ? i + 2 : 0; j + 1 < B->n; j++)
                        crossings += crosses(A->st[i].p, A->st[i + 1].p, B->st[j].p, B->st[j + 1].p);
            }
        cr_expect_geq(joins, 5, "panel %d: only %d junctions", p + 1, joins);
        cr_expect_eq(crossings, 0, "panel %d: %d crossings", p + 1, crossings);
        run_free(&r);
    }
}
