/* The ball: a sphere laid out as a cube's six faces on one chart, four
 * sides in a row, the top and the bottom above and below the front, six
 * of the cube's edges joined on the chart and six seams (chart.h). The
 * paint is one film over all of it, so no face and no edge may crack
 * more than another (issue 31). */
#include "support.h"

#include "shape/chart.h"

/* A small ball (scenes/ball.scene's paint, radius 0.06: each face about
 * 3.5 D_r across, so the paint beside an edge is much of a face), run to
 * the end. */
static void run_ball(int seed, Run *r)
{
    char text[1024];
    snprintf(text, sizeof text,
             "surfaces = ({ name = \"ball\"; shape = { type = \"sphere\"; radius = 0.06; }; cell_size = 0.002;"
             " seed = %d; paint = { stress = 1.0;"
             " strength_break = { value = 0.85; noise = { scale = 0.08; amplitude = 0.2; }; };"
             " relax_dist = 0.025; adhesion = { value = 0.86; noise = { scale = 0.1; amplitude = 0.1; }; }; };"
             " sim = { max_cracks = 60; }; mask = { width = 64; }; });",
             seed);
    run_text(text, r);
}

/* Where a point of the sphere lies on the cube: its face (0 -x, 1 +x,
 * 2 -y, 3 +y, 4 -z, 5 +z), the face across its nearest edge, and how far
 * that edge is (as an angle from the face's centre, out of 45 degrees). */
typedef struct {
    int face, across;
    double to_edge;
} OnCube;

static OnCube on_cube(const double p[3])
{
    int a = 0;
    for (int k = 1; k < 3; k++)
        if (fabs(p[k]) > fabs(p[a]))
            a = k;
    OnCube o = {2 * a + (p[a] > 0), -1, 0};
    double most = -1;
    for (int k = 0; k < 3; k++) {
        if (k == a)
            continue;
        double ang = atan(fabs(p[k]) / fabs(p[a])); /* 0 ... 45 degrees */
        if (ang > most)
            most = ang, o.across = 2 * k + (p[k] > 0);
    }
    o.to_edge = M_PI / 4 - most;
    return o;
}

/* The cube's edges the chart does not join (its seams): the top's and the
 * bottom's with the right, the back and the left (chart.h: the four
 * upright edges and the front's top and bottom are joined). */
static int is_seam(int f, int g)
{
    int cap = f == 2 || f == 3 ? g : g == 2 || g == 3 ? f : -1;
    return cap >= 0 && cap != 4 && cap != 2 && cap != 3;
}

Test(ball, its_six_faces_and_its_seams_crack_as_much_as_its_joined_edges)
{
    /* crack length on the object per face, and within 13.5 degrees (0.3
     * of the way to the face's centre, about D_r / 2) of a seam or of a
     * joined edge: 6 of the 12 edges each, so the same area */
    const double band = 0.3 * M_PI / 4;
    double face[6] = {0}, seam = 0, joined = 0;
    for (int seed = 0; seed < 6; seed++) {
        Run r;
        run_ball(seed, &r);
        const PeelChart *c = r.def.chart;
        cr_assert(c && c->n_seams > 0);
        for (int k = 0; k < r.snap.net.n; k++) {
            const PeelCrack *cr = &r.snap.net.cracks[k];
            for (int i = 0; i + 1 < cr->n; i++) {
                double a[3], b[3], m[3];
                peel_chart_point(c, (double[3]){cr->pts[i].x, cr->pts[i].y, 0}, a);
                peel_chart_point(c, (double[3]){cr->pts[i + 1].x, cr->pts[i + 1].y, 0}, b);
                for (int q = 0; q < 3; q++)
                    m[q] = 0.5 * (a[q] + b[q]);
                double d = sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                (a[2] - b[2]) * (a[2] - b[2]));
                if (d > 0.01)
                    continue; /* a segment across the closing seam's two images */
                OnCube o = on_cube(m);
                face[o.face] += d;
                if (o.to_edge < band)
                    *(is_seam(o.face, o.across) ? &seam : &joined) += d;
            }
        }
        run_free(&r);
    }
    double mean = 0;
    for (int f = 0; f < 6; f++)
        mean += face[f] / 6;
    for (int f = 0; f < 6; f++)
        cr_expect(fabs(face[f] / mean - 1) < 0.25, "face %d: crack length %.3f m, the faces' mean %.3f m (%+.0f %%)",
                  f, face[f], mean, 100 * (face[f] / mean - 1));
    /* the paint beside a seam is relaxed from across it too: before, the
     * cracks of the far side left it its stress, new cracks started there
     * twice as often as beside a joined edge, and the seams' bands had
     * 1.2 to 1.3 times the joined edges' crack length */
    cr_expect(seam / joined > 0.88 && seam / joined < 1.12,
              "crack length beside the seams %.3f m, beside the joined edges %.3f m (ratio %.3f)", seam, joined,
              seam / joined);
}
