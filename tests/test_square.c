/* Square ends, cut at the cells (curl.square; docs/model.md, "Square
 * ends, cut at the cells"): a sheet ends square across, not in a point
 * (the lens of the paper's fade); the crack that meets a side cuts that
 * side's sheet where it meets; a sheet lifts most at its corners. Each
 * test builds the same hand-made network at square 0 (the paper's
 * fade, which it fails) and at 1. */
#include "hand.h"

/* How high a curl vertex stands off the surface (z, in the surface's
 * frame; the writer turns it towards the viewer). */
static double rise(const PeelMesh *m, int v) { return m->v[3 * v + 2]; }
static PeelVec2 lay(const PeelMesh *m, int v) { return peel_v2(m->uv[2 * v], m->uv[2 * v + 1]); }

/* The sheets' ends on side 0 of crack 0 (a crack along x at y0): for each
 * run of stations whose strip curls, the width (in y, from where its paint
 * lay) of the curl's paint within 1 mm of the run's last x; the least of
 * them, over ends away from the crack's own ends; their count in *ends. */
static double least_end_width(double y0, int *ends)
{
    const PeelStations *s = &H.snap.stations[0];
    double mw = H.def.curl.min_width, least = 1e300;
    *ends = 0;
    for (int j = 1; j + 1 < s->n; j++) {
        const PeelStation *a = &s->st[j], *b = &s->st[j + 1];
        if (!(a->outer[0] - a->wc[0] >= 0.05 * mw) || b->outer[0] - b->wc[0] > 1e-12)
            continue; /* not the last station of a run */
        double xmax = -1e300, w = 0;
        for (int pass = 0; pass < 2; pass++)
            for (int v = 0; v < H.mesh.nv; v++) {
                PeelVec2 q = lay(&H.mesh, v);
                if (q.x < s->st[j - 1].p.x || q.x > b->p.x || q.y < y0)
                    continue;
                if (!pass)
                    xmax = fmax(xmax, q.x);
                else if (q.x >= xmax - 0.001)
                    w = fmax(w, q.y - y0);
            }
        if (xmax < -1e299)
            continue;
        ++*ends;
        least = fmin(least, w);
    }
    return least;
}

/* 81 points 1 cm apart, straight along x at y 0.25 from 0.1 to 0.9 (a
 * wavy crack's rows lean, and a sheet's end with them). */
static PeelVec2 along_point(int i, const void *ctx)
{
    (void)ctx;
    return peel_v2(0.1 + 0.8 * i / 80.0, 0.25);
}

/* The shutters' arrowheads again (test_mask.c): a strip about min_width,
 * 8 cm under it between stretches over it, so its sheets end inside the
 * paint many times. */
static void narrow_and_wide(double square)
{
    H.def.curl.thickness = 0;
    H.def.curl.min_width = 0.02;
    H.def.curl.square = square;
    hand_add(81, along_point, NULL, 0.001, 0.05, PEEL_END_BOUNDARY);
    PeelCrack *c = &H.net.cracks[0];
    for (int k = 0; k < c->n - 1; k++)
        c->segs[k].wa[0] = 0.001 + ((k / 6) % 2 ? 1.5 : 0.6) * H.def.curl.min_width;
    hand_build(1);
}

static void rebuild(void)
{
    peel_mesh_free(&H.mesh);
    peel_snapshot_free(&H.snap);
    peel_network_free(&H.net);
    peel_network_init(&H.net);
}

Test(square, a_sheet_ends_square_across_not_in_a_point, .init = hand_setup, .fini = hand_teardown)
{
    int ends0, ends1;
    narrow_and_wide(0);
    double point = least_end_width(0.25, &ends0);
    rebuild();
    narrow_and_wide(1);
    double square = least_end_width(0.25, &ends1);
    cr_log_info("a sheet's end %g mm wide at square 0, %g mm at 1 (%d, %d ends)", 1e3 * point, 1e3 * square, ends0,
                ends1);
    cr_assert_geq(ends1, 3, "%d sheets end inside the paint", ends1);
    cr_expect_eq(ends0, ends1, "the same sheets: %d and %d ends", ends0, ends1);
    /* the paper's fade: a point, its last millimetre a millimetre or two wide */
    cr_expect_lt(point, 0.25 * H.def.curl.min_width, "at square 0 a sheet ends %g m wide", point);
    /* square: the whole strip's width, over min_width (the run's strip) */
    cr_expect_gt(square, 0.9 * H.def.curl.min_width, "at square 1 a sheet ends %g m wide", square);
}

/* Crack 0 along x (along_point) with a 3 cm strip both sides; crack 1 from
 * (0.5, 0.25) up to (0.5, 0.45), joining it on its side 0 (+y), loosening
 * no paint itself. */
static PeelVec2 up_point(int i, const void *ctx)
{
    (void)ctx;
    return peel_v2(0.5, 0.25 + 0.2 * i / 20.0);
}

static void tee(double square)
{
    H.def.curl.thickness = 0;
    H.def.curl.min_width = 0.01;
    H.def.curl.square = square;
    hand_add(81, along_point, NULL, 0.001, 0.031, PEEL_END_BOUNDARY);
    hand_add(21, up_point, NULL, 0.001, 0.001, PEEL_END_FREE);
    H.net.cracks[1].ends[0] = (PeelEnd){PEEL_END_JUNCTION, 0, H.net.cracks[1].pts[0]};
    hand_build(1);
}

/* Curl vertices of crack 0's side sd whose paint lay within dx of x = 0.5. */
static int near_the_junction(int sd, double dx)
{
    int k = 0;
    for (int v = 0; v < H.mesh.nv; v++) {
        PeelVec2 q = lay(&H.mesh, v);
        k += fabs(q.x - 0.5) < dx && (sd ? q.y < 0.25 - 0.002 : q.y > 0.25 + 0.002) && fabs(q.y - 0.25) < 0.05;
    }
    return k;
}

Test(square, the_crack_that_meets_a_side_cuts_its_sheet_there, .init = hand_setup, .fini = hand_teardown)
{
    /* the stations are 1 cm apart: a sheet ending square stops 3 mm short
     * of the station where the other crack meets */
    tee(0);
    int across0 = near_the_junction(0, 0.002), below0 = near_the_junction(1, 0.002);
    rebuild();
    tee(1);
    int across1 = near_the_junction(0, 0.002), below1 = near_the_junction(1, 0.002);
    cr_log_info("curl vertices within 2 mm of the junction: above %d -> %d, below %d -> %d", across0, across1, below0,
                below1);
    cr_expect_gt(across0, 0, "at square 0 the sheet runs on across the junction");
    cr_expect_eq(across1, 0, "at square 1 it is cut there: %d vertices", across1);
    /* the other side, where no crack meets, runs on */
    cr_expect_gt(below1, 0, "the side no crack meets is not cut");
    /* and both cells' sheets are there, up to the cut */
    int left = 0, right = 0;
    for (int v = 0; v < H.mesh.nv; v++) {
        PeelVec2 q = lay(&H.mesh, v);
        if (q.y > 0.252 && q.y < 0.3) {
            left += q.x > 0.48 && q.x < 0.5;
            right += q.x > 0.5 && q.x < 0.52;
        }
    }
    cr_expect(left > 0 && right > 0, "the sheets on either side of the cut: %d and %d vertices", left, right);
}

/* The highest the curl's paint stands whose paint lay in [x0, x1). */
static double top_between(double x0, double x1)
{
    double top = 0;
    for (int v = 0; v < H.mesh.nv; v++) {
        PeelVec2 q = lay(&H.mesh, v);
        if (q.x >= x0 && q.x < x1 && q.y > 0.25)
            top = fmax(top, rise(&H.mesh, v));
    }
    return top;
}

static void one_sheet(double square)
{
    H.def.curl.thickness = 0;
    H.def.curl.min_width = 0.01;
    H.def.curl.radius = 0.01; /* a roll of 1.6 cm on a 3 cm strip: it turns the whole theta */
    H.def.curl.theta = 60;
    H.def.curl.square = square;
    hand_add(81, along_point, NULL, 0.001, 0.031, PEEL_END_FREE);
    hand_build(1);
    cr_assert_gt(H.mesh.nf, 0);
}

Test(square, a_sheet_lifts_most_at_its_corners, .init = hand_setup, .fini = hand_teardown)
{
    /* the ends within the run's fade (radius theta, 1 cm), the middle a
     * stretch far from both */
    one_sheet(0);
    double end0 = fmax(top_between(0.1, 0.13), top_between(0.87, 0.9)), mid0 = top_between(0.45, 0.55);
    rebuild();
    one_sheet(1);
    double end1 = fmax(top_between(0.1, 0.13), top_between(0.87, 0.9)), mid1 = top_between(0.45, 0.55);
    cr_log_info("the top at the ends and mid-edge: %g and %g mm at square 0, %g and %g at 1", 1e3 * end0, 1e3 * mid0,
                1e3 * end1, 1e3 * mid1);
    cr_expect_lt(end0, mid0, "the paper's sheet sinks to its ends");
    cr_expect_float_eq(mid1, mid0, 1e-9, "mid-edge the same lift");
    cr_expect_gt(end1, 1.08 * mid1, "a square-ended sheet's corners stand %g against %g mid-edge", end1, mid1);
}
