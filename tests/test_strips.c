/* The curls' strips at the door's tight bends (docs/model.md, "Rough
 * paths"): a rough path turns its strip's rows sharply, and no strip may
 * pass through itself there (meshstats' xself counts the same, as every
 * pair of one strip's triangles that meet other than by a shared edge). */
#include <math.h>

#include "support.h"

/* Whether segment pq passes through triangle t strictly inside both, at
 * an angle over half a degree to its plane: a segment along the plane
 * (the edges of a flat strip's row, seen from the triangle beside it)
 * meets it where rounding says, and touching is not crossing. */
static int pierces(const double *p, const double *q, const double *t0, const double *t1, const double *t2)
{
    double e1[3], e2[3], nv[3], d[3], a[3], x[3];
    peel_v3_sub(t1, t0, e1);
    peel_v3_sub(t2, t0, e2);
    peel_v3_cross(e1, e2, nv);
    peel_v3_sub(q, p, d);
    double ln = sqrt(peel_v3_dot(nv, nv)), ld = sqrt(peel_v3_dot(d, d));
    if (!(ln > 0) || !(ld > 0))
        return 0;
    peel_v3_sub(p, t0, a);
    double dp = peel_v3_dot(nv, a) / ln, dq = dp + peel_v3_dot(nv, d) / ln, tol = 1e-9;
    if (!((dp > tol && dq < -tol) || (dp < -tol && dq > tol)) || fabs(dp - dq) < 0.0087 * ld)
        return 0;
    double at = dp / (dp - dq);
    for (int k = 0; k < 3; k++)
        x[k] = p[k] + d[k] * at;
    const double *c[3] = {t0, t1, t2};
    for (int e = 0; e < 3; e++) {
        double u[3], w[3], cr[3];
        peel_v3_sub(c[(e + 1) % 3], c[e], u);
        peel_v3_sub(x, c[e], w);
        peel_v3_cross(u, w, cr);
        if (peel_v3_dot(cr, nv) / (ln * ln) < 1e-6)
            return 0;
    }
    return 1;
}

/* Whether triangles a and b of m (no corner in common) cross: an edge of
 * one through the other (two triangles that are not coplanar cross
 * exactly so). */
static int faces_cross(const PeelMesh *m, int a, int b)
{
    const int *fa = &m->f[3 * a], *fb = &m->f[3 * b];
    for (int q = 0; q < 2; q++) {
        const int *x = q ? fb : fa, *y = q ? fa : fb;
        for (int e = 0; e < 3; e++)
            if (pierces(&m->v[3 * x[e]], &m->v[3 * x[(e + 1) % 3]], &m->v[3 * y[0]], &m->v[3 * y[1]], &m->v[3 * y[2]]))
                return 1;
    }
    return 0;
}

static int find_root(int *up, int i)
{
    while (up[i] != i)
        i = up[i] = up[up[i]];
    return i;
}

/* Pairs of triangles of one strip (faces joined by shared vertices) with
 * no corner in common that cross, each pair counted in every 1 mm bucket
 * both their boxes reach (so 0 only when there are none). */
static int strip_self_crossings(const PeelMesh *m, double width, double height)
{
    int *up = malloc(sizeof *up * (size_t)m->nv);
    cr_assert(up);
    for (int i = 0; i < m->nv; i++)
        up[i] = i;
    for (int f = 0; f < m->nf; f++)
        for (int c = 1; c < 3; c++) {
            int a = find_root(up, m->f[3 * f]), b = find_root(up, m->f[3 * f + c]);
            up[a > b ? a : b] = a < b ? a : b;
        }
    double cell = 0.001;
    int nx = (int)ceil(width / cell) + 1, ny = (int)ceil(height / cell) + 1, cross_pairs = 0;
    int *head = malloc(sizeof *head * (size_t)nx * ny), *next = NULL, *face = NULL, ne = 0, cap = 0;
    cr_assert(head);
    for (int b = 0; b < nx * ny; b++)
        head[b] = -1;
    for (int f = 0; f < m->nf; f++) {
        double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
        for (int c = 0; c < 3; c++)
            for (int a = 0; a < 2; a++)
                lo[a] = fmin(lo[a], m->v[3 * m->f[3 * f + c] + a]), hi[a] = fmax(hi[a], m->v[3 * m->f[3 * f + c] + a]);
        for (int y = (int)fmax(0, floor(lo[1] / cell)); y <= (int)fmin(ny - 1, floor(hi[1] / cell)); y++)
            for (int x = (int)fmax(0, floor(lo[0] / cell)); x <= (int)fmin(nx - 1, floor(hi[0] / cell)); x++) {
                if (ne == cap) {
                    cap = cap ? 2 * cap : 4096;
                    next = realloc(next, sizeof *next * (size_t)cap), face = realloc(face, sizeof *face * (size_t)cap);
                    cr_assert(next && face);
                }
                for (int e = head[y * nx + x]; e >= 0; e = next[e]) {
                    int g = face[e], shared = 0;
                    if (find_root(up, m->f[3 * g]) != find_root(up, m->f[3 * f]))
                        continue;
                    for (int i = 0; i < 3; i++)
                        for (int j = 0; j < 3; j++)
                            shared |= m->f[3 * g + i] == m->f[3 * f + j];
                    cross_pairs += !shared && faces_cross(m, f, g);
                }
                face[ne] = f, next[ne] = head[y * nx + x], head[y * nx + x] = ne++;
            }
    }
    free(up), free(head), free(next), free(face);
    return cross_pairs;
}

/* On every panel, no strip of the door's curls passes through itself,
 * nor where its rough paths bend tightly (a radius of a few mm, the
 * bands' slopes adding up to 60 degrees off the simulated path: the
 * crack's edge runs almost along a row there, and the rows of a narrow
 * strip shift along themselves by as much as they lie apart).
 * meshstats.py counts one crossing within a strip on p2 and one on p3
 * there: two nearly coplanar triangles (1.3 degrees apart) on either side
 * of one row, whose corners within its 1.1 um tolerance of the other's
 * plane it takes as on it, so the intervals it overlaps are not the
 * triangles'; neither has an edge through the other (this exact test). */
Test(strips, the_doors_strips_never_pass_through_themselves_at_tight_bends)
{
    Run all;
    load_seeded("scenes/door.scene", 0, &all);
    cr_assert_geq(all.scene.n_surfaces, 6);
    for (int p = 0; p < 6; p++) {
        Run r;
        memset(&r, 0, sizeof r);
        run_def(&all.scene.surfaces[p], &r);
        PeelMesh mesh;
        PeelError err = {{0}};
        cr_assert_eq(peel_curl_build(&r.snap, &r.def.curl, &mesh, &err), 0, "%s", err.msg);
        int n = strip_self_crossings(&mesh, r.snap.width, r.snap.height);
        cr_expect_eq(n, 0, "panel %d: %d crossing pairs of triangles within one strip", p + 1, n);
        peel_mesh_free(&mesh);
        run_free(&r);
    }
    peel_scene_clear(&all.scene);
}
