/* Rough paths (docs/model.md, "Rough paths"): the stations, which the
 * mask, the curls and cracks.json all follow, wander below the cell as
 * real cracks do, measured as tools/roughness.py measures them (the
 * divider dimension between h/8 and 4 h, the points' spacing), the same
 * on a finer grid; junctions stay exactly on the crack they meet, no two
 * cracks cross, and free ends fade to the simulated path. */
#include <math.h>

#include "support.h"

/* Panel p1 of the shipped door (its first surface), cell size times k,
 * its chips times c. */
static void door_panel_chipped(double k, double c, PeelSnapshot *out, PeelSurfaceDef *def);
static void door_panel(double k, PeelSnapshot *out, PeelSurfaceDef *def) { door_panel_chipped(k, 1, out, def); }
static void door_surface(int which, double k, double c, PeelSnapshot *out, PeelSurfaceDef *def);
/* The generator's own reach, apart from what a scene ships: a wander set
 * here replaces the door's rough.amplitude and rough.fine (0: the door's
 * own keys). Each test runs in a process of its own. */
static struct {
    double amplitude, fine;
} wander;
/* 4.5 mm from knots 2.25 mm apart: as rough as the bands go at the door's
 * cell (divider dimension 1.11), more than the door ships (it read as
 * worm-like waves up close) */
static void wander_far(void)
{
    wander.amplitude = 0.0045;
    wander.fine = 0.00225;
}
static void door_panel_chipped(double k, double c, PeelSnapshot *out, PeelSurfaceDef *def)
{
    door_surface(0, k, c, out, def);
}
/* Surface which of the shipped door, as door_panel_chipped. */
static void door_surface(int which, double k, double c, PeelSnapshot *out, PeelSurfaceDef *def)
{
    PeelScene scene;
    PeelError err = {{0}};
    PeelSceneOptions o = peel_scene_options_default();
    cr_assert_eq(peel_scene_read("scenes/door.scene", &o, &scene, &err), 0, "%s", err.msg);
    cr_assert_lt(which, scene.n_surfaces);
    *def = scene.surfaces[which];
    if (wander.amplitude > 0) {
        def->rough.amplitude = wander.amplitude;
        def->rough.fine = wander.fine;
    }
    def->cell_size *= k;
    def->rough.chips *= c;
    cr_assert_eq(peel_surface_def_resolve(def), 0);
    PeelSurface *s;
    cr_assert_eq(peel_surface_create(def, &s, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_surface_step(s, (PeelBudget){0}, &err), 1, "%s", err.msg);
    cr_assert_eq(peel_surface_snapshot(s, out, &err), 0, "%s", err.msg);
    peel_surface_destroy(s);
    /* the def's textures go with the scene: the tests read only its sizes */
    peel_scene_clear(&scene);
}

/* The point at arc length s of the polyline p[0..n) (cum its arc lengths). */
static PeelVec2 at_arc(const PeelVec2 *p, const double *cum, int n, double s)
{
    int i = 0;
    while (i + 2 < n && cum[i + 1] <= s)
        i++;
    double l = cum[i + 1] - cum[i], t = l > 0 ? (s - cum[i]) / l : 0;
    return peel_v2_lerp(p[i], p[i + 1], t);
}

/* Richardson's divider walk of roughness.py: chords of length r, the path
 * searched in steps of r / 8; the length walked, or -1 when the path is
 * shorter than 2 r. */
static double divider(const PeelVec2 *p, const double *cum, int n, double r)
{
    double total = cum[n - 1];
    if (total < 2 * r)
        return -1;
    PeelVec2 cur = p[0];
    double s = 0;
    int steps = 0;
    for (;;) {
        double s2 = s;
        while (s2 < total && peel_v2_len(peel_v2_sub(at_arc(p, cum, n, s2), cur)) < r)
            s2 += r / 8;
        if (s2 >= total)
            break;
        cur = at_arc(p, cum, n, s2), s = s2, steps++;
    }
    return steps * r;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n ? v[n / 2] : 0;
}

typedef struct {
    double dim;     /* the divider dimension's median over the cracks long enough */
    double spacing; /* the points' spacing's median, over h */
    int measured;
} Roughness;

/* Crack s's points as a polyline: *p and the arc lengths *cum (freed by
 * the caller); 0 (nothing allocated) under two points. */
static int polyline(const PeelStations *s, PeelVec2 **p, double **cum)
{
    if (s->n < 2)
        return 0;
    *p = malloc(sizeof **p * (size_t)s->n);
    *cum = malloc(sizeof **cum * (size_t)s->n);
    cr_assert(*p && *cum);
    for (int i = 0; i < s->n; i++) {
        (*p)[i] = s->st[i].p;
        (*cum)[i] = i ? (*cum)[i - 1] + peel_v2_len(peel_v2_sub((*p)[i], (*p)[i - 1])) : 0;
    }
    return 1;
}

/* As roughness.py: per crack the slope of log length against log r over
 * r = h/8 ... 4 h (a least-squares fit), 1 - slope its dimension, appended
 * to dims (room for every crack); the points' spacings over h to sp (room
 * for every station). Returns how many dimensions. */
static int crack_dims(const PeelSnapshot *snap, double h, double *dims, double *sp, int *ns)
{
    int nd = 0;
    for (int c = 0; c < snap->net.n; c++) {
        const PeelStations *s = &snap->stations[c];
        PeelVec2 *p;
        double *cum;
        if (!polyline(s, &p, &cum))
            continue;
        for (int i = 1; i < s->n && sp; i++)
            sp[(*ns)++] = (cum[i] - cum[i - 1]) / h;
        double x[6], y[6], mx = 0, my = 0;
        int ok = 1;
        for (int k = 0; k < 6 && ok; k++) {
            double r = h / 8 * pow(2, k), L = divider(p, cum, s->n, r);
            ok = L > 0;
            x[k] = log(r), y[k] = ok ? log(L) : 0;
            mx += x[k] / 6, my += y[k] / 6;
        }
        if (ok) {
            double sxy = 0, sxx = 0;
            for (int k = 0; k < 6; k++)
                sxy += (x[k] - mx) * (y[k] - my), sxx += (x[k] - mx) * (x[k] - mx);
            dims[nd++] = 1 - sxy / sxx;
        }
        free(p), free(cum);
    }
    return nd;
}

static Roughness roughness(const PeelSnapshot *snap, double h)
{
    Roughness out = {0, 0, 0};
    int ns = 0, cap = 0;
    for (int c = 0; c < snap->net.n; c++)
        cap += snap->stations[c].n;
    double *dims = malloc(sizeof *dims * (size_t)(snap->net.n + 1)), *sp = malloc(sizeof *sp * (size_t)(cap + 1));
    int nd = crack_dims(snap, h, dims, sp, &ns);
    out.measured = nd;
    out.dim = median(dims, nd);
    out.spacing = median(sp, ns);
    free(dims), free(sp);
    return out;
}

/* The divider dimension's median over every crack of a shipped scene,
 * as roughness.py reads its cracks.json. */
static double scene_dimension(const char *path)
{
    Run all;
    load_seeded(path, 0, &all);
    double *dims = NULL;
    int nd = 0;
    for (int i = 0; i < all.scene.n_surfaces; i++) {
        Run r;
        memset(&r, 0, sizeof r);
        run_def(&all.scene.surfaces[i], &r);
        dims = realloc(dims, sizeof *dims * (size_t)(nd + r.snap.net.n + 1));
        cr_assert(dims);
        nd += crack_dims(&r.snap, r.def.cell_size, dims + nd, NULL, NULL);
        run_free(&r);
    }
    peel_scene_clear(&all.scene);
    double m = median(dims, nd);
    free(dims);
    return m;
}

/* As rough as each scene should look (issue 29 asks a divider dimension
 * of 1.1 ... 1.3): the bands of smooth bends (docs/model.md, "Rough
 * paths") reach 1.11 on the door and the shutters (wander_far, below),
 * but up close those paths were even, worm-like waves, further from the
 * photographs of craquelure (smooth arcs between junctions) than the
 * straight runs of before: the door ships 2 mm of wander from knots 8 mm
 * apart (1.03), the shutters 1.5 mm from 6 mm (1.035), gentle arcs; the
 * wall 3 mm from 12 mm (1.02): at 5.8 mm from 6 mm (1.06) its hairlines
 * were an even zigzag, a sawtooth to a judge, where the photographs'
 * cracks are smooth arcs between junctions (1.002 ... 1.007) */
Test(rough, the_shipped_scenes_paths_are_as_rough_as_their_look_allows)
{
    const char *scenes[] = {"scenes/door.scene", "scenes/shutters.scene", "scenes/wall.scene"};
    const double least[] = {1.0, 1.0, 1.0}, most[] = {1.06, 1.06, 1.06};
    for (int i = 0; i < 3; i++) {
        double d = scene_dimension(scenes[i]);
        cr_expect(d >= least[i] && d <= most[i], "%s: divider dimension %.3f, not in %.3f ... %.3f", scenes[i], d,
                  least[i], most[i]);
    }
}

Test(rough, the_doors_paths_wandering_far_are_rough_at_every_scale_with_points_a_tenth_of_a_cell_apart)
{
    PeelSnapshot snap;
    PeelSurfaceDef def;
    wander_far();
    door_panel(1, &snap, &def);
    Roughness r = roughness(&snap, def.cell_size);
    cr_assert_geq(r.measured, 5, "only %d cracks long enough to measure", r.measured);
    /* the straight paths of rough.amplitude 0 read about 1.04; the
     * straight runs of before 1.08; the smooth bends at wander_far
     * 1.10 on this panel (1.11 on the whole door) */
    cr_expect(r.dim >= 1.1 && r.dim <= 1.3, "divider dimension %.3f, not in 1.1 ... 1.3", r.dim);
    cr_expect_leq(r.spacing, 0.1, "points %.3f h apart", r.spacing);
    peel_snapshot_free(&snap);
}

/* The path's regularity, per crack of 20 points or more, as medians: the
 * lag-1 autocorrelation of the turning angles at its points that turn (a sawtooth
 * turns left, right, left: near -0.5 or below), and the spread (standard
 * deviation over mean) of the distances between its kinks (turns over 8
 * degrees; a zigzag on a lattice: evenly spaced). */
typedef struct {
    double autocorr, spread;
} Regularity;

static Regularity regularity(const PeelSnapshot *snap)
{
    double *ac = malloc(sizeof *ac * (size_t)(snap->net.n + 1)), *cv = malloc(sizeof *cv * (size_t)(snap->net.n + 1));
    int na = 0, nc = 0;
    for (int c = 0; c < snap->net.n; c++) {
        const PeelStations *s = &snap->stations[c];
        if (s->n < 20)
            continue;
        double *turn = malloc(sizeof *turn * (size_t)s->n), *at = malloc(sizeof *at * (size_t)s->n);
        int nt = 0;
        double arc = 0, mean = 0;
        for (int i = 1; i + 1 < s->n; i++) {
            PeelVec2 u = peel_v2_sub(s->st[i].p, s->st[i - 1].p), v = peel_v2_sub(s->st[i + 1].p, s->st[i].p);
            arc += peel_v2_len(u);
            double tu = atan2(peel_v2_cross(u, v), peel_v2_dot(u, v));
            if (peel_v2_len(u) < 1e-9 || peel_v2_len(v) < 1e-9 || fabs(tu) < 1e-6)
                continue; /* a point within a straight run: no turn */
            at[nt] = arc;
            turn[nt++] = tu;
        }
        for (int i = 0; i < nt; i++)
            mean += turn[i] / nt;
        double num = 0, den = 0;
        for (int i = 0; i < nt; i++) {
            den += (turn[i] - mean) * (turn[i] - mean);
            if (i)
                num += (turn[i] - mean) * (turn[i - 1] - mean);
        }
        if (nt >= 10 && den > 0)
            ac[na++] = num / den;
        double last = -1, sum = 0, sum2 = 0;
        int gaps = 0;
        for (int i = 0; i < nt; i++) {
            if (fabs(turn[i]) <= 8 * M_PI / 180)
                continue;
            if (last >= 0) {
                double g = at[i] - last;
                sum += g, sum2 += g * g, gaps++;
            }
            last = at[i];
        }
        if (gaps >= 5) {
            double m = sum / gaps;
            cv[nc++] = sqrt(fmax(sum2 / gaps - m * m, 0)) / m;
        }
        free(turn), free(at);
    }
    Regularity r = {median(ac, na), median(cv, nc)};
    free(ac), free(cv);
    return r;
}

/* Not a sawtooth (issue 29): bends of varied length between turns of
 * varied angle, turning either way as it comes (the lattice profile
 * gave -0.32 and 0.47 on the door, a periodic zigzag: the autocorrelation
 * is what tells it; the bands of straight runs 0.48 on the spread; the
 * smooth bends, which turn a little at most points, 0.57 and 0.91) */
Test(rough, the_doors_paths_kink_irregularly_not_in_a_sawtooth)
{
    PeelSnapshot snap;
    PeelSurfaceDef def;
    door_panel(1, &snap, &def);
    Regularity r = regularity(&snap);
    cr_expect_gt(r.autocorr, -0.15, "turning angles' lag-1 autocorrelation %.3f: a zigzag", r.autocorr);
    cr_expect_gt(r.spread, 0.45, "kinks' spacing spread %.3f: too even", r.spread);
    peel_snapshot_free(&snap);
}

/* How a path bends, as the eye sees it up close: each crack of 24 points
 * or more resampled every h / 16 along its length (so the measure does
 * not depend on how the path's own points lie), the turning angle at
 * every resampled point. A staircase of straight runs turns at a few
 * points only, sharply, between stretches of none; a smooth bend turns
 * over several points in a row, the same way. */
typedef struct {
    double corner_share; /* of all the turning, the share at sharp corners
                          * (over 20 degrees and over twice either
                          * neighbour's turn) */
    double steep_share;  /* of the resampled points, the share turning
                          * over 45 degrees */
    double autocorr;     /* the median over cracks of the turns' lag-1
                          * autocorrelation (a bend: turns in a row alike) */
} Bending;

static Bending bending(const PeelSnapshot *snap, double h)
{
    double d = h / 16, turning = 0, at_corners = 0;
    long points = 0, steep = 0;
    double *ac = malloc(sizeof *ac * (size_t)(snap->net.n + 1));
    int na = 0;
    for (int c = 0; c < snap->net.n; c++) {
        PeelVec2 *p;
        double *cum;
        const PeelStations *s = &snap->stations[c];
        if (!polyline(s, &p, &cum))
            continue;
        int m = (int)floor(cum[s->n - 1] / d) + 1;
        if (m >= 24) {
            double *turn = malloc(sizeof *turn * (size_t)m);
            PeelVec2 a = at_arc(p, cum, s->n, 0), b = at_arc(p, cum, s->n, d);
            for (int k = 2; k < m; k++) {
                PeelVec2 q = at_arc(p, cum, s->n, k * d), u = peel_v2_sub(b, a), v = peel_v2_sub(q, b);
                turn[k - 2] = atan2(peel_v2_cross(u, v), peel_v2_dot(u, v)) * (180 / M_PI);
                a = b, b = q;
            }
            int nt = m - 2;
            double mean = 0, num = 0, den = 0;
            for (int k = 0; k < nt; k++) {
                double t = fabs(turn[k]);
                mean += turn[k] / nt;
                turning += t, points++, steep += t > 45;
                if (k > 0 && k + 1 < nt && t > 20 && t > 2 * fabs(turn[k - 1]) && t > 2 * fabs(turn[k + 1]))
                    at_corners += t;
            }
            for (int k = 0; k < nt; k++) {
                den += (turn[k] - mean) * (turn[k] - mean);
                if (k)
                    num += (turn[k] - mean) * (turn[k - 1] - mean);
            }
            if (den > 0)
                ac[na++] = num / den;
            free(turn);
        }
        free(p), free(cum);
    }
    Bending r = {turning > 0 ? at_corners / turning : 0, points ? (double)steep / points : 0, median(ac, na)};
    free(ac);
    return r;
}

/* Rough, yet smooth up close (issue 29; the photographs of craquelure:
 * gently curving cracks, no staircase of straight runs between sharp
 * kinks): the bands' knots joined by smooth curves (docs/model.md, "Rough
 * paths"). The straight runs of before read 0.46 of the turning at sharp
 * corners, 0.067 of the points over 45 degrees and an autocorrelation of
 * 0.25 (divider dimension 1.08); the curves at wander_far 0.08, 0.026
 * and 0.64 (1.10). */
Test(rough, the_doors_paths_bend_smoothly_not_in_a_staircase_of_sharp_corners)
{
    PeelSnapshot snap;
    PeelSurfaceDef def;
    wander_far();
    door_panel(1, &snap, &def);
    Roughness r = roughness(&snap, def.cell_size);
    Bending b = bending(&snap, def.cell_size);
    cr_expect_geq(r.dim, 1.1, "divider dimension %.3f: not rough", r.dim);
    cr_expect_leq(b.corner_share, 0.2, "%.3f of the turning at sharp corners: a staircase", b.corner_share);
    cr_expect_leq(b.steep_share, 0.04, "%.3f of the points turn over 45 degrees", b.steep_share);
    cr_expect_geq(b.autocorr, 0.45, "turns' lag-1 autocorrelation %.3f: not bending smoothly", b.autocorr);
    peel_snapshot_free(&snap);
}

Test(rough, a_grid_twice_as_fine_gives_the_same_roughness)
{
    PeelSnapshot a, b;
    PeelSurfaceDef da, db;
    wander_far();
    door_panel(1, &a, &da);
    door_panel(0.5, &b, &db);
    /* both measured over the same lengths in metres (the roughness is
     * defined in metres): h/8 ... 4 h of the coarser grid */
    Roughness ra = roughness(&a, da.cell_size), rb = roughness(&b, da.cell_size);
    cr_expect(ra.dim >= 1.05 && rb.dim >= 1.05, "dimensions %.3f (h) and %.3f (h / 2)", ra.dim, rb.dim);
    cr_expect_lt(fabs(rb.dim - ra.dim), 0.15 * (ra.dim - 1) + 0.01, "dimension %.3f at h, %.3f at h / 2", ra.dim,
                 rb.dim);
    /* and the points about a quarter of its own cell apart (the path
     * longer than the pieces it was cut into by its wander) */
    Roughness own = roughness(&b, db.cell_size);
    cr_expect_leq(own.spacing, 0.3, "points %.3f h apart at h / 2", own.spacing);
    peel_snapshot_free(&a);
    peel_snapshot_free(&b);
}

Test(rough, every_junction_end_lies_exactly_on_the_rough_path_it_meets)
{
    PeelSnapshot snap;
    PeelSurfaceDef def;
    door_panel(1, &snap, &def);
    int joins = 0, off_smooth = 0;
    for (int c = 0; c < snap.net.n; c++) {
        const PeelCrack *k = &snap.net.cracks[c];
        const PeelStations *s = &snap.stations[c];
        for (int e = 0; e < 2 && s->n >= 2; e++) {
            if (k->ends[e].kind != PEEL_END_JUNCTION)
                continue;
            PeelVec2 q = s->st[e ? s->n - 1 : 0].p;
            double d = stations_dist(&snap.stations[k->ends[e].joins], q);
            cr_expect_lt(d, 1e-9, "crack %d's end %d lies %g off crack %d", c, e, d, k->ends[e].joins);
            joins++;
            /* and the rough path is not the simulated one there */
            off_smooth += peel_v2_len(peel_v2_sub(q, k->ends[e].at)) > 1e-6;
        }
    }
    cr_assert_geq(joins, 5, "only %d junctions", joins);
    cr_expect_geq(off_smooth, joins / 4, "%d of %d junction ends moved with the rough path", off_smooth, joins);
    peel_snapshot_free(&snap);
}

/* Whether segments ab and cd cross properly (not merely touch). */
static int cross(PeelVec2 a, PeelVec2 b, PeelVec2 c, PeelVec2 d)
{
    double d1 = peel_v2_cross(peel_v2_sub(b, a), peel_v2_sub(c, a)), d2 = peel_v2_cross(peel_v2_sub(b, a), peel_v2_sub(d, a));
    double d3 = peel_v2_cross(peel_v2_sub(d, c), peel_v2_sub(a, c)), d4 = peel_v2_cross(peel_v2_sub(d, c), peel_v2_sub(b, c));
    double eps = 1e-18;
    return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

/* On every panel of the door (its exposure makes junctions dense at the
 * bottoms): a joining crack's approach, faded onto the path it meets,
 * never crosses it or another crack (p4 had one crossing when the fade
 * was not trimmed where the approach first meets the path). */
Test(rough, no_rough_paths_cross_on_any_panel_of_the_door)
{
    for (int p = 0; p < 6; p++) {
        PeelSnapshot snap;
        PeelSurfaceDef def;
        door_surface(p, 1, 1, &snap, &def);
        int crossings = 0;
        for (int a = 0; a < snap.net.n; a++)
            for (int b = a; b < snap.net.n; b++) {
                const PeelStations *A = &snap.stations[a], *B = &snap.stations[b];
                for (int i = 0; i + 1 < A->n; i++)
                    for (int j = a == b ? i + 2 : 0; j + 1 < B->n; j++)
                        crossings += cross(A->st[i].p, A->st[i + 1].p, B->st[j].p, B->st[j + 1].p);
            }
        cr_expect_eq(crossings, 0, "panel %d: %d crossings", p + 1, crossings);
        peel_snapshot_free(&snap);
    }
}

/* A board of nothing but a size (issue 34 item 5): gentle rough paths
 * at any size, where the defaults' paths were the simulated polyline:
 * the stations wander off it by a millimetre or so (RMS; rough.amplitude
 * 1.5 mm at most) with points a quarter of a cell apart or closer, and
 * the divider dimension stays that of gentle arcs (the door 1.03, the
 * shutters 1.035; the simulated paths themselves read 1.02 to 1.04 here,
 * their turns at the cell) */
Test(rough, the_defaults_paths_are_gently_rough_on_a_small_board_and_a_large_one)
{
    static const double size[][2] = {{0.6, 0.3}, {2.0, 1.5}};
    for (int i = 0; i < 2; i++) {
        char text[256];
        snprintf(text, sizeof text, "surfaces = ({ name = \"b\"; width = %g; height = %g; });", size[i][0], size[i][1]);
        Run r;
        run_text(text, &r);
        Roughness m = roughness(&r.snap, r.def.cell_size);
        double sum2 = 0;
        long long n = 0;
        for (int c = 0; c < r.snap.net.n; c++)
            for (int j = 0; j < r.snap.stations[c].n; j++, n++)
                sum2 += pow(path_dist(&r.snap.net.cracks[c], r.snap.stations[c].st[j].p), 2);
        double rms = sqrt(sum2 / fmax(n, 1));
        cr_expect(rms >= 0.0003 && rms <= 0.0015, "%g x %g m: the paths wander %.5f m (RMS) off the simulated ones",
                  size[i][0], size[i][1], rms);
        cr_expect_leq(m.spacing, 0.25, "%g x %g m: points %.3f h apart", size[i][0], size[i][1], m.spacing);
        cr_expect(m.dim >= 1.0 && m.dim <= 1.06, "%g x %g m: divider dimension %.4f, not 1.0 ... 1.06", size[i][0],
                  size[i][1], m.dim);
        run_free(&r);
    }
}

Test(rough, free_ends_have_no_roughness_in_their_last_piece)
{
    PeelSnapshot snap;
    PeelSurfaceDef def;
    door_panel(1, &snap, &def);
    int ends = 0, rough = 0, stations = 0;
    for (int c = 0; c < snap.net.n; c++) {
        const PeelCrack *k = &snap.net.cracks[c];
        const PeelStations *s = &snap.stations[c];
        if (s->n < 2)
            continue;
        for (int e = 0; e < 2; e++) {
            if (k->ends[e].kind != PEEL_END_FREE)
                continue;
            for (int q = 0; q < 2; q++) {
                PeelVec2 p = s->st[e ? s->n - 1 - q : q].p;
                cr_expect_lt(path_dist(k, p), 1e-9, "crack %d end %d: its last piece off the path", c, e);
            }
            ends++;
        }
        /* elsewhere it wanders */
        for (int i = 0; i < s->n; i++, stations++)
            rough += path_dist(k, s->st[i].p) > def.cell_size / 50;
    }
    cr_assert_geq(ends, 5, "only %d free ends", ends);
    cr_expect_gt(rough, stations / 3, "%d of %d stations off the simulated path", rough, stations);
    peel_snapshot_free(&snap);
}

/* Chips (docs/model.md, "Chips"): on the door the opening varies along a
 * crack, bites out of its edges here and there, never under half the
 * smooth opening; the path stays where it was. */
Test(rough, the_doors_openings_vary_along_a_crack_with_chips_out_of_their_edges)
{
    PeelSnapshot on, off;
    PeelSurfaceDef don, doff;
    door_panel_chipped(1, 1, &on, &don);
    door_panel_chipped(1, 0, &off, &doff);
    cr_assert_gt(don.rough.chips, 0, "the door's scene chips its openings");
    cr_assert_eq(on.net.n, off.net.n);
    long n = 0, chipped = 0;
    double least = 1e300;
    for (int i = 0; i < on.net.n; i++) {
        const PeelStations *a = &on.stations[i], *b = &off.stations[i];
        cr_assert_eq(a->n, b->n, "crack %d: %d stations chipped, %d not", i, a->n, b->n);
        for (int j = 0; j < a->n; j++) {
            cr_assert_eq(a->st[j].p.x, b->st[j].p.x, "crack %d station %d moved", i, j);
            cr_assert_eq(a->st[j].p.y, b->st[j].p.y, "crack %d station %d moved", i, j);
            for (int sd = 0; sd < 2; sd++) {
                double w0 = b->st[j].wc[sd], w1 = a->st[j].wc[sd];
                if (w0 < 1e-5)
                    continue; /* where the opening narrows to its end */
                n++;
                chipped += w1 > 1.3 * w0;
                least = fmin(least, w1 / w0);
            }
        }
    }
    cr_assert_gt(n, 1000);
    cr_expect(chipped > 0.05 * n && chipped < 0.5 * n, "%ld of %ld stations' sides in a chip", chipped, n);
    cr_expect_geq(least, 0.5, "an opening narrowed to %.3f of itself", least);
    peel_snapshot_free(&on);
    peel_snapshot_free(&off);
}

/* Free ends fade to a hairline (docs/model.md, "Hairline ends"): over
 * the last rough.scale before a free end the opening is a thin line, a
 * tenth or so of the crack's mean opening, as thin near the end as
 * farther back, not a wedge narrowing to a needle's point (the
 * simulated opening was still 0.5 to 1 times its mean there). */
Test(rough, free_ends_fade_to_a_hairline_not_a_needle)
{
    PeelSnapshot snap;
    PeelSurfaceDef def;
    door_panel(1, &snap, &def);
    double L = def.rough.scale, sp = fmin(def.cell_size / 4, def.rough.fine / 2); /* the points' spacing */
    int ends = 0, thin = 0, wide = 0, gone = 0, looked = 0;
    for (int c = 0; c < snap.net.n; c++) {
        const PeelCrack *k = &snap.net.cracks[c];
        const PeelStations *s = &snap.stations[c];
        if (s->n < 3 || s->st[s->n - 1].s - s->st[0].s < 4 * L)
            continue;
        double mean = 0, s0 = s->st[0].s, total = s->st[s->n - 1].s;
        for (int j = 0; j < s->n; j++)
            mean += (s->st[j].wc[0] + s->st[j].wc[1]) / s->n;
        for (int e = 0; e < 2; e++) {
            if (k->ends[e].kind != PEEL_END_FREE)
                continue;
            ends++;
            for (int j = 0; j < s->n; j++) {
                double d = e ? total - s->st[j].s : s->st[j].s - s0, w = s->st[j].wc[0] + s->st[j].wc[1];
                if (d < 1.01 * sp || d > 0.9 * L)
                    continue;
                looked++;
                thin += w <= 0.2 * mean;
                wide += w > 0.4 * mean;
                gone += w < 0.05 * mean;
            }
        }
    }
    cr_assert_geq(ends, 5, "only %d free ends", ends);
    cr_expect_geq(thin, 0.9 * looked, "%d of %d stations near a free end a hairline", thin, looked);
    cr_expect_eq(wide, 0, "%d stations near a free end wider than 0.4 of the mean", wide);
    cr_expect_eq(gone, 0, "%d stations near a free end under 0.05 of the mean (vanishing)", gone);
    peel_snapshot_free(&snap);
}
