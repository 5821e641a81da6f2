/* Curls like paint chips (docs/model.md, "Curls like paint chips"): a
 * sheet's width and lift vary slowly and with no period along its crack,
 * its free edge is torn, it is cupped across its width, and a narrow strip
 * rolls at the paint's radius; seeded, the same bytes for the same seed,
 * the same on two cell sizes. */
#include "hand.h"
#include "strip/vary.h"

#define BIN 0.002 /* 2 mm bins along the crack */
#define NBIN 400  /* x from 0.1 to 0.9 */

/* The shipped defaults of the keys of this module, on the hand fixture
 * (which starts from a curl def of its own), and a curl like the door's. */
static void vary_on(void)
{
    PeelSurfaceDef d = peel_surface_def_default();
    H.def.curl.vary = d.curl.vary;
    H.def.curl.vary_scale = d.curl.vary_scale;
    H.def.curl.tear = d.curl.tear;
    H.def.curl.cup = d.curl.cup;
    H.def.curl.radius = 0.005;
    H.def.curl.min_width = 0.005;
    H.def.curl.sections = 4;
    H.def.curl.max_poly = 0.003;
    H.def.curl.taper = 0.02;
}

/* A straight crack along y = 0.25 from x 0.05 to 0.95, a point every 5 mm. */
static void straight_crack(double wc, double wa)
{
    static const PeelVec2 corner[2] = {{0.05, 0.25}, {0.95, 0.25}};
    hand_path(corner, 2, 180, wc, wa, PEEL_END_BOUNDARY);
}

/* Side 0's sheet (uv above the crack) in 2 mm bins along x: the width of
 * the paint it kept (hinge to free edge, by uv) and its height above the
 * lift; 0 where no sheet lies. */
static void side_profiles(const PeelMesh *m, double *kept, double *height)
{
    double lo[NBIN], hi[NBIN];
    for (int b = 0; b < NBIN; b++) {
        lo[b] = 1e300;
        hi[b] = -1e300;
        height[b] = 0;
    }
    for (int i = 0; i < m->nv; i++) {
        double u = m->uv[2 * i], v = m->uv[2 * i + 1];
        int b = (int)floor((u - 0.1) / BIN);
        if (b < 0 || b >= NBIN || v < 0.25)
            continue;
        lo[b] = fmin(lo[b], v);
        hi[b] = fmax(hi[b], v);
        height[b] = fmax(height[b], m->v[3 * i + 2] - H.def.curl.offset);
    }
    for (int b = 0; b < NBIN; b++)
        kept[b] = hi[b] > lo[b] ? hi[b] - lo[b] : 0;
}

/* The highest autocorrelation of x past its first dip under 0, up to a
 * quarter of its length: near 1 for a repeated motif (beads, teeth). */
static double acf_peak(const double *x, int n)
{
    double m = mean_of(x, n), v = 0;
    for (int i = 0; i < n; i++)
        v += (x[i] - m) * (x[i] - m);
    if (!(v > 0))
        return 1;
    double peak = -1;
    int dipped = 0;
    for (int L = 1; L <= n / 4; L++) {
        double c = 0;
        for (int i = 0; i + L < n; i++)
            c += (x[i] - m) * (x[i + L] - m);
        c /= v;
        dipped |= c < 0;
        if (dipped)
            peak = fmax(peak, c);
    }
    return dipped ? peak : 1;
}

Test(vary, a_sheets_torn_edge_and_lift_vary_along_its_crack_with_no_period, .init = hand_setup,
     .fini = hand_teardown)
{
    /* the shutters' rough path (its zigzag made a row of beads of the
     * sheet that followed it) on a straight crack with even widths */
    vary_on();
    H.def.rough.amplitude = 0.002;
    H.def.rough.scale = 0.005;
    H.def.rough.fine = 0.0022;
    H.def.curl.theta = 80;
    straight_crack(0.0005, 0.012);
    hand_build(1);
    double kept[NBIN], height[NBIN];
    side_profiles(&H.mesh, kept, height);
    double cvk = cv_of(kept, NBIN), cvh = cv_of(height, NBIN);
    double pk = acf_peak(kept, NBIN), ph = acf_peak(height, NBIN);
    cr_expect_gt(cvk, 0.15, "the kept width varies along the crack: coefficient of variation %g", cvk);
    cr_expect_gt(cvh, 0.15, "the lift varies along the crack: coefficient of variation %g", cvh);
    cr_expect_lt(pk, 0.5, "the kept width repeats: autocorrelation %g past its first dip", pk);
    cr_expect_lt(ph, 0.5, "the lift repeats: autocorrelation %g past its first dip", ph);
    /* and it is torn: from one 2 mm bin to the next the edge moves by
     * more than a smooth offset of the crack would (a tenth of a mm) in
     * a good share of the bins */
    int jumps = 0, both = 0;
    for (int b = 0; b + 1 < NBIN; b++) {
        if (!(kept[b] > 0 && kept[b + 1] > 0))
            continue;
        double d = fabs(kept[b + 1] - kept[b]);
        jumps += d > 1e-4;
        both++;
    }
    cr_expect_gt(jumps, both / 5, "%d of %d steps of the edge over 0.1 mm", jumps, both);
    /* some parts lie flat, still stuck, between sheets */
    int stuck = 0;
    for (int b = 0; b < NBIN; b++)
        stuck += height[b] <= 0;
    cr_expect_gt(stuck, 0, "no part of the crack keeps its paint");
    cr_expect_lt(stuck, NBIN / 2, "%d of %d bins keep their paint", stuck, NBIN);
}

/* The loose strips of side 0 of crack 0's stations, along it. */
static int strips_of(const PeelSnapshot *snap, double *w, int cap)
{
    const PeelStations *s = &snap->stations[0];
    int n = s->n < cap ? s->n : cap;
    for (int j = 0; j < n; j++)
        w[j] = s->st[j].outer[0] - s->st[j].wc[0];
    return n;
}

Test(vary, widths_vary_along_a_crack_and_from_seed_to_seed, .init = hand_setup, .fini = hand_teardown)
{
    vary_on();
    straight_crack(0.002, 0.03);
    double w[4][256];
    int n = 0;
    for (int k = 0; k < 4; k++) {
        H.def.seed = 1 + k;
        peel_snapshot_free(&H.snap);
        hand_build(0);
        n = strips_of(&H.snap, w[k], 256);
        cr_assert_gt(n, 150);
        double cv = cv_of(w[k], n);
        cr_expect_gt(cv, 0.1, "seed %d: the strip's width along the crack varies by %g", k + 1, cv);
        if (k == 0)
            continue;
        double diff = 0;
        for (int j = 0; j < n; j++)
            diff += fabs(w[k][j] - w[0][j]) / n;
        cr_expect_gt(diff, 0.1 * mean_of(w[0], n), "seeds 1 and %d: the same widths (%g apart)", k + 1, diff);
    }
}

Test(vary, the_same_seed_gives_the_same_bytes, .init = hand_setup, .fini = hand_teardown)
{
    vary_on();
    H.def.rough.amplitude = 0.002;
    straight_crack(0.001, 0.02);
    hand_build(1);
    PeelMesh a = H.mesh;
    memset(&H.mesh, 0, sizeof H.mesh);
    hand_rebuild();
    cr_assert_gt(a.nv, 100);
    cr_assert_eq(a.nv, H.mesh.nv);
    cr_assert_eq(a.nf, H.mesh.nf);
    cr_expect_eq(memcmp(a.v, H.mesh.v, sizeof(double) * 3 * (size_t)a.nv), 0);
    cr_expect_eq(memcmp(a.n, H.mesh.n, sizeof(double) * 3 * (size_t)a.nv), 0);
    cr_expect_eq(memcmp(a.uv, H.mesh.uv, sizeof(double) * 2 * (size_t)a.nv), 0);
    cr_expect_eq(memcmp(a.f, H.mesh.f, sizeof(int) * 3 * (size_t)a.nf), 0);
    peel_mesh_free(&a);
}

Test(vary, the_variation_is_in_metres_the_same_on_two_cell_sizes, .init = hand_setup, .fini = hand_teardown)
{
    vary_on();
    straight_crack(0.002, 0.03);
    hand_build(0);
    double w1[256], w2[256];
    int n1 = strips_of(&H.snap, w1, 256);
    /* the same network on cells half as large */
    PeelSurfaceDef d2 = H.def;
    d2.cell_size = 0.005;
    cr_assert_eq(peel_surface_def_resolve(&d2), 0);
    PeelGrid *g2 = NULL;
    PeelSnapshot s2;
    memset(&s2, 0, sizeof s2);
    PeelError err = {{0}};
    cr_assert_eq(peel_grid_create(&d2, &g2, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_snapshot_build(&d2, g2, &H.net, &s2, &err), 0, "%s", err.msg);
    int n2 = strips_of(&s2, w2, 256);
    cr_assert_eq(n1, n2);
    cr_expect_gt(cv_of(w1, n1), 0.1, "the widths vary");
    for (int j = 0; j < n1; j++)
        cr_expect_float_eq(w1[j], w2[j], 1e-9, "station %d: %g on 1 cm cells, %g on 5 mm", j, w1[j], w2[j]);
    peel_snapshot_free(&s2);
    peel_grid_destroy(g2);
}

Test(vary, a_loose_sheet_is_cupped_across_its_width, .init = hand_setup, .fini = hand_teardown)
{
    /* a 38 mm strip rolling its last R theta = 7.9 mm: 30 mm lie loose,
     * turning up evenly by curl.cup (8 degrees) over them, so the sheet's
     * middle is off the surface but below the line from its hinge to
     * where it rolls: cupped, its edges up more than its middle */
    vary_on();
    H.def.curl.vary = 0;
    H.def.curl.tear = 0;
    H.def.curl.theta = 90;
    straight_crack(0.002, 0.04);
    hand_build(1);
    double flat = 0.038 - 0.005 * M_PI / 2, hinge = 0.25 + 0.04;
    double zmid = 0, zend = 0, zhinge = 1e300;
    int mid = 0;
    for (int i = 0; i < H.mesh.nv; i++) {
        double u = H.mesh.uv[2 * i], a = hinge - H.mesh.uv[2 * i + 1], z = H.mesh.v[3 * i + 2] - H.def.curl.offset;
        if (fabs(u - 0.5) > 0.01 || a < -1e-9 || H.mesh.uv[2 * i + 1] < 0.25)
            continue;
        if (a < 1e-6)
            zhinge = fmin(zhinge, z);
        if (fabs(a - flat / 2) < 0.004)
            zmid = fmax(zmid, z), mid++;
        if (fabs(a - flat) < 0.002)
            zend = fmax(zend, z);
    }
    cr_assert_gt(mid, 0);
    /* expected: flat / cup (1 - cos(cup / 4)) = 0.53 mm at the middle */
    double cup = H.def.curl.cup * M_PI / 180;
    cr_expect_float_eq(zhinge, 0, 1e-9, "the hinge holds: %g", zhinge);
    cr_expect_gt(zmid, 0.6 * flat / cup * (1 - cos(cup / 4)), "the loose sheet's middle is %g up", zmid);
    cr_expect_lt(zmid, 0.5 * (zhinge + zend), "the middle (%g up) lies below the line from the hinge to %g", zmid,
                 zend);
}

Test(vary, a_strip_narrower_than_its_roll_rolls_at_the_paints_radius, .init = hand_setup, .fini = hand_teardown)
{
    /* 3 mm of loose paint, a radius of 5 mm: it turns by 3 / 5 of a
     * radian, not the whole theta (up as high as it was wide: along a
     * crack whose strip wandered with its rough edge, beads) */
    vary_on();
    H.def.curl.vary = 0;
    H.def.curl.tear = 0;
    H.def.curl.cup = 0;
    H.def.curl.min_width = 0.002;
    H.def.curl.theta = 90;
    straight_crack(0.002, 0.005);
    hand_build(1);
    double R = H.def.curl.radius, strip = 0.003;
    double top = mesh_height(&H.mesh) - H.def.curl.offset;
    cr_expect_gt(top, 0.5 * R * (1 - cos(strip / R)), "it rolls: %g up", top);
    cr_expect_lt(top, 1.15 * R * (1 - cos(strip / R)), "%g up: rolled tighter than the paint's radius", top);
}

Test(vary, the_noise_is_seeded_bounded_and_not_periodic)
{
    double first[64], again[64];
    for (int i = 0; i < 64; i++) {
        first[i] = peel_vary_noise(7, i * 0.37);
        again[i] = peel_vary_noise(7, i * 0.37);
        cr_expect(first[i] >= -1 && first[i] <= 1);
    }
    cr_expect_eq(memcmp(first, again, sizeof first), 0);
    /* from lattice step to lattice step the values differ (no period of one step) */
    int same = 0;
    for (int k = 0; k < 32; k++)
        same += fabs(peel_vary_noise(7, k) - peel_vary_noise(7, k + 1)) < 1e-3;
    cr_expect_lt(same, 4);
}

/* Side 0's sheet in 2 mm bins along x, as side_profiles, and the free
 * edge's reach in plan: how near the crack (y = 0.25) the sheet comes. */
static void side_reach(const PeelMesh *m, double *reach)
{
    for (int b = 0; b < NBIN; b++)
        reach[b] = 1e300;
    for (int i = 0; i < m->nv; i++) {
        int b = (int)floor((m->uv[2 * i] - 0.1) / BIN);
        if (b >= 0 && b < NBIN && m->uv[2 * i + 1] >= 0.25)
            reach[b] = fmin(reach[b], m->v[3 * i + 1]);
    }
}

Test(vary, a_torn_edge_moves_the_sheets_outline_not_its_rolls_height, .init = hand_setup, .fini = hand_teardown)
{
    /* a wide sheet (38 mm, its roll 7.9 mm) of even width: the tear is
     * all there is along the crack. The torn-off paint is gone before
     * the rest rolls, so the roll stands as high everywhere and its free
     * edge's outline in plan is torn; cut off the roll's tip instead, the
     * tear lowered the roll with each bite (the wall's curls 8 to 13 mm
     * high every 2 cm or so: a saw-toothed shadow under a low sun) while
     * the outline of a roll past 90 degrees hardly moved */
    vary_on();
    H.def.curl.vary = 0;
    H.def.curl.theta = 110;
    straight_crack(0.002, 0.04);
    hand_build(1);
    double kept[NBIN], height[NBIN], reach[NBIN];
    side_profiles(&H.mesh, kept, height);
    side_reach(&H.mesh, reach);
    /* away from the run's ends (theta fades over curl.taper there); the
     * rows are max_poly (3 mm) apart: bins with no row are skipped */
    int n = 0, last = -1;
    double hmin = 1e300, hmax = -1e300, steep = 0, rs[NBIN];
    for (int b = 50; b < NBIN - 50; b++) {
        if (!(height[b] > 0))
            continue;
        hmin = fmin(hmin, height[b]);
        hmax = fmax(hmax, height[b]);
        if (last >= 0)
            steep = fmax(steep, fabs(height[b] - height[last]) / (BIN * (b - last)));
        last = b;
        rs[n++] = reach[b];
    }
    cr_assert_gt(n, 100, "%d bins hold a row", n);
    double R = H.def.curl.radius, top = R * (1 - cos(110 * M_PI / 180));
    cr_expect_lt(hmax - hmin, 0.1 * top, "the roll's height %g ... %g m along the crack", hmin, hmax);
    /* (0.44 mm a cm, through the cup over a loose sheet the tear shortened;
     * 5.9 mm a cm, 3.2 mm in all, when the tear cut the roll's tip) */
    cr_expect_lt(steep, 0.08, "the roll's height changes by %g mm a cm", steep * 10);
    /* the outline keeps the tear: up to 0.35 of the 9.6 mm roll */
    double m = mean_of(rs, n), sd = 0;
    for (int i = 0; i < n; i++)
        sd += (rs[i] - m) * (rs[i] - m) / n;
    sd = sqrt(sd);
    /* (0.95 mm; 0.12 mm when the tear cut the roll's tip) */
    cr_expect_gt(sd, 0.0005, "the free edge's outline in plan varies by %g mm only", sd * 1e3);
}

/* The teeth along a profile x[0..n): rises and falls of more than thr
 * each, counted with hysteresis (a wiggle under thr is none). */
static int teeth_of(const double *x, int n, double thr)
{
    int teeth = 0, up = 1;
    double lo = x[0], hi = x[0];
    for (int i = 1; i < n; i++) {
        if (up) {
            hi = fmax(hi, x[i]);
            if (hi - x[i] > thr && hi - lo > thr) {
                teeth++;
                up = 0;
                lo = x[i];
            } else if (x[i] < lo) {
                lo = hi = x[i];
            }
        } else {
            lo = fmin(lo, x[i]);
            if (x[i] - lo > thr) {
                up = 1;
                hi = x[i];
            }
        }
    }
    return teeth;
}

Test(vary, the_wall_and_wallpaper_tears_have_no_teeth_finer_than_their_rows_carry)
{
    /* the curls' rows lie at most curl.max_poly apart along a crack: a
     * tear that moves the free edge back and forth over a few rows reads
     * as a saw of small teeth (wall_close: the octaves of 1 to 5 mm and
     * the notches, 1 to 4 mm wide, on rows 5.5 mm apart). On a straight
     * metre of crack of each shipped scene, stations half a millimetre
     * apart, eight seeds: a tooth (a rise and a fall of the tear over a
     * twentieth of its range) is 4 rows long at least, on the mean */
    const char *scenes[] = {"scenes/wall.scene", "scenes/wallpaper.scene"};
    enum { N = 2001 };
    static PeelStation st[N];
    static double tear[N];
    for (int k = 0; k < 2; k++) {
        PeelSceneOptions o = peel_scene_options_default();
        PeelError err = {{0}};
        PeelScene scene;
        cr_assert_eq(peel_scene_read(scenes[k], &o, &scene, &err), 0, "%s", err.msg);
        const PeelSurfaceDef *def = &scene.surfaces[0];
        cr_assert_gt(def->curl.tear, 0, "%s: no tear", scenes[k]);
        int teeth = 0;
        for (int id = 0; id < 8; id++) {
            memset(st, 0, sizeof st);
            for (int j = 0; j < N; j++) {
                st[j].p = (PeelVec2){0.0005 * j, 0.5};
                st[j].n = (PeelVec2){0, 1};
                st[j].s = 0.0005 * j;
                for (int sd = 0; sd < 2; sd++) {
                    st[j].wc[sd] = 0.001;
                    st[j].wa[sd] = st[j].outer[sd] = 0.05;
                }
            }
            PeelStations s = {N, st, {0, 0}};
            PeelCrack f;
            memset(&f, 0, sizeof f);
            f.id = id;
            cr_assert_eq(peel_vary_apply(def, &f, &s), 0);
            for (int sd = 0; sd < 2; sd++) {
                for (int j = 0; j < N; j++)
                    tear[j] = st[j].tear[sd];
                teeth += teeth_of(tear, N, 0.05 * def->curl.tear);
            }
        }
        double spacing = 16.0 / teeth; /* metres of edge a tooth */
        cr_expect_geq(spacing, 4 * def->curl.max_poly, "%s: a tooth every %.1f mm of the free edge, rows %.1f mm apart",
                      scenes[k], spacing * 1e3, def->curl.max_poly * 1e3);
        peel_scene_clear(&scene);
    }
}
