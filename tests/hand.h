/* The hand-made networks of the geometry tests (merging, stations, curls,
 * the mask, the POV-Ray writer): one surface from the defaults, 1 x 0.5,
 * h = 0.01, smooth paths, no merging unless a test asks; a network drawn
 * by hand; its snapshot and curls when a test builds them. A test takes the fixture with
 * `.init = hand_setup, .fini = hand_teardown`. */
#ifndef PEEL_TEST_HAND_H
#define PEEL_TEST_HAND_H

#include <math.h>

#include "out/curl.h"
#include "out/pov.h"
#include "strip/own.h"
#include "strip/surface.h"
#include "support.h"

/* The fixture of the hand-made tests: one surface from the defaults, 1 x
 * 0.5, h = 0.01, no merging unless a test asks; a network drawn by hand;
 * its snapshot and curls when a test builds them. */
static struct {
    PeelSurfaceDef def;
    PeelGrid *grid;
    PeelNetwork net;
    PeelSnapshot snap;
    PeelMesh mesh;
} H;

static inline void hand_setup(void)
{
    memset(&H, 0, sizeof H);
    H.def = peel_surface_def_default();
    snprintf(H.def.name, sizeof H.def.name, "h");
    H.def.width = 1.0;
    H.def.height = 0.5;
    H.def.cell_size = 0.01;
    H.def.mask.width = 200;
    H.def.merge.levels = 0;
    /* a smooth path: these tests measure the geometry built on the path they
     * draw (stations, rows, strips, the mask), which a rough path moves
     * below the cell by design (the defaults' 1.5 mm; test_rough.c tests
     * that) */
    H.def.rough.amplitude = 0;
    H.def.curl = (PeelCurlDef){.theta = 90, .sections = 3, .max_poly = 0.004, .taper = 0.1, .radius = 0.05};
    cr_assert_eq(peel_surface_def_resolve(&H.def), 0);
    PeelError err = {{0}};
    cr_assert_eq(peel_grid_create(&H.def, &H.grid, &err), 0, "%s", err.msg);
    peel_network_init(&H.net);
}

static inline void hand_teardown(void)
{
    peel_mesh_free(&H.mesh);
    peel_snapshot_free(&H.snap);
    peel_network_free(&H.net);
    peel_grid_destroy(H.grid);
}

/* Adds a crack of n points to the hand-made network, the same widths on
 * every segment side; point(i, ctx) places point i. */
static inline void hand_add(int n, PeelVec2 (*point)(int i, const void *ctx), const void *ctx, double wc, double wa,
                     PeelEndKind ends)
{
    PeelCrack c;
    memset(&c, 0, sizeof c);
    c.n = n;
    c.pts = malloc(sizeof *c.pts * (size_t)n);
    c.segs = calloc((size_t)n - 1, sizeof *c.segs);
    c.split = calloc((size_t)n, 1);
    for (int i = 0; i < n; i++)
        c.pts[i] = point(i, ctx);
    for (int i = 0; i + 1 < n; i++)
        for (int s = 0; s < 2; s++) {
            c.segs[i].wc[s] = wc;
            c.segs[i].wa[s] = wa;
        }
    c.ends[0] = (PeelEnd){ends, -1, c.pts[0]};
    c.ends[1] = (PeelEnd){ends, -1, c.pts[n - 1]};
    cr_assert_eq(peel_network_add(&H.net, &c), 0);
}

typedef struct {
    double y, x0, x1;
    int n;
} Wavy;

static inline PeelVec2 wavy_point(int i, const void *ctx)
{
    const Wavy *w = ctx;
    return peel_v2(w->x0 + (w->x1 - w->x0) * i / (w->n - 1), w->y + 0.002 * sin(i * 1.7));
}

/* A horizontal crack at height y from x0 to x1, n points, widths given. */
static inline void hand_crack(double y, double x0, double x1, int n, double wc, double wa, PeelEndKind ends)
{
    Wavy w = {y, x0, x1, n};
    hand_add(n, wavy_point, &w, wc, wa, ends);
}

/* The snapshot of the hand-made network, and (with mesh) its curls. */
static inline void hand_build(int mesh)
{
    PeelError err = {{0}};
    cr_assert_eq(peel_snapshot_build(&H.def, H.grid, &H.net, &H.snap, &err), 0, "%s", err.msg);
    if (mesh)
        cr_assert_eq(peel_curl_build(&H.snap, &H.def.curl, &H.mesh, &err), 0, "%s", err.msg);
}

typedef struct {
    PeelMesh all;
    int chunks;
} Gather;

static inline int gather(void *ctx, const PeelMesh *c, PeelError *err)
{
    (void)err;
    Gather *g = ctx;
    PeelMesh *m = &g->all;
    m->v = realloc(m->v, sizeof(double) * 3 * (size_t)(m->nv + c->nv));
    m->n = realloc(m->n, sizeof(double) * 3 * (size_t)(m->nv + c->nv));
    m->uv = realloc(m->uv, sizeof(double) * 2 * (size_t)(m->nv + c->nv));
    m->f = realloc(m->f, sizeof(int) * 3 * (size_t)(m->nf + c->nf));
    memcpy(m->v + 3 * m->nv, c->v, sizeof(double) * 3 * (size_t)c->nv);
    memcpy(m->n + 3 * m->nv, c->n, sizeof(double) * 3 * (size_t)c->nv);
    memcpy(m->uv + 2 * m->nv, c->uv, sizeof(double) * 2 * (size_t)c->nv);
    for (int i = 0; i < 3 * c->nf; i++)
        m->f[3 * m->nf + i] = c->f[i] + m->nv;
    m->nv += c->nv;
    m->nf += c->nf;
    g->chunks++;
    return 0;
}

static inline int refuse(void *ctx, const PeelMesh *c, PeelError *err)
{
    (void)c;
    ++*(int *)ctx;
    peel_error_set(err, NULL, 0, "the sink says no");
    return -1;
}

/* NAME.inc and NAME_curls.inc text (one after the other) of one surface
 * whose curls arrive as the given chunks */
static inline void inc_text(const PeelScene *s, const PeelMesh *chunks, int n, const char *path)
{
    PeelError err = {{0}};
    PeelPovCurls c;
    PeelMap map = peel_map_plane();
    PeelScratch *store = peel_scratch_create(tmp_dir());
    cr_assert_eq(peel_pov_curls_open(&c, &map, store, &err), 0, "%s", err.msg);
    for (int i = 0; i < n; i++)
        cr_assert_eq(peel_pov_curls_add(&c, &chunks[i], &err), 0, "%s", err.msg);
    PeelWriter *w = malloc(sizeof *w);
    cr_assert_eq(peel_writer_open(w, path, &err), 0);
    PeelScene one = *s;
    one.n_surfaces = 1;
    PeelPovScene pov = {&one, &c, NULL};
    cr_assert_eq(peel_pov_write(w, &pov, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_pov_write_curls(w, &pov, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_writer_close(w, path, &err), 0);
    peel_pov_curls_close(&c);
    peel_scratch_destroy(store);
    free(w);
}

typedef struct {
    const PeelVec2 *corner;
    int nc, per;
} Polyline;

static inline PeelVec2 polyline_point(int i, const void *ctx)
{
    const Polyline *p = ctx;
    int k = i / p->per < p->nc - 1 ? i / p->per : p->nc - 2;
    return peel_v2_lerp(p->corner[k], p->corner[k + 1], (double)(i - k * p->per) / p->per);
}

/* A crack of points along a polyline through nc corners, per points a leg. */
static inline void hand_path(const PeelVec2 *corner, int nc, int per, double wc, double wa, PeelEndKind ends)
{
    Polyline pl = {corner, nc, per};
    hand_add((nc - 1) * per + 1, polyline_point, &pl, wc, wa, ends);
}

static inline double mesh_height(const PeelMesh *m)
{
    double h = 0;
    for (int i = 0; i < m->nv; i++)
        h = fmax(h, m->v[3 * i + 2]);
    return h;
}

/* Where side sd of station st lets go of the paint: its hinge. */
static inline PeelVec2 hinge_of(const PeelStation *st, int sd)
{
    return peel_v2_add(st->p, peel_v2_scale(st->n, sd ? -st->outer[sd] : st->outer[sd]));
}

/* The outer widths of side sd of crack c's stations, alone (a copy). */
static inline double *outer_copy(int c, int sd)
{
    const PeelStations *s = &H.snap.stations[c];
    double *o = malloc(sizeof *o * (size_t)s->n);
    cr_assert(o);
    for (int j = 0; j < s->n; j++)
        o[j] = s->st[j].outer[sd];
    return o;
}

/* The snapshot again, with the network as it is now. */
static inline void hand_rebuild(void)
{
    peel_mesh_free(&H.mesh);
    peel_snapshot_free(&H.snap);
    hand_build(1);
}

/* Connected pieces of a mesh (faces joined through shared vertices). */
static inline int mesh_pieces(const PeelMesh *m)
{
    int *up = malloc(sizeof *up * (size_t)(m->nv > 0 ? m->nv : 1)), pieces = 0;
    cr_assert(up);
    for (int i = 0; i < m->nv; i++)
        up[i] = i;
    for (int f = 0; f < m->nf; f++)
        for (int k = 1; k < 3; k++) {
            int a = m->f[3 * f], b = m->f[3 * f + k];
            while (up[a] != a)
                a = up[a];
            while (up[b] != b)
                b = up[b];
            up[b] = a;
        }
    char *used = calloc((size_t)(m->nv > 0 ? m->nv : 1), 1);
    cr_assert(used);
    for (int f = 0; f < m->nf; f++)
        used[m->f[3 * f]] = 1;
    for (int i = 0; i < m->nv; i++)
        pieces += used[i] && up[i] == i;
    free(used);
    free(up);
    return pieces;
}

/* Whether q lies in a curl triangle where its paint lay before it peeled
 * (the triangles' uvs, in surface coordinates). */
static inline int on_a_curl(const PeelMesh *m, PeelVec2 q)
{
    for (int f = 0; f < m->nf; f++) {
        const double *a = &m->uv[2 * (size_t)m->f[3 * f]], *b = &m->uv[2 * (size_t)m->f[3 * f + 1]],
                     *c = &m->uv[2 * (size_t)m->f[3 * f + 2]];
        double d1 = (b[0] - a[0]) * (q.y - a[1]) - (b[1] - a[1]) * (q.x - a[0]);
        double d2 = (c[0] - b[0]) * (q.y - b[1]) - (c[1] - b[1]) * (q.x - b[0]);
        double d3 = (a[0] - c[0]) * (q.y - c[1]) - (a[1] - c[1]) * (q.x - c[0]);
        double e = 1e-14;
        if ((d1 >= -e && d2 >= -e && d3 >= -e) || (d1 <= e && d2 <= e && d3 <= e))
            return 1;
    }
    return 0;
}

/* The smallest angle of triangle f, in degrees. */
static inline double min_angle(const PeelMesh *m, int f)
{
    double best = 180;
    for (int k = 0; k < 3; k++) {
        const double *a = &m->v[3 * (size_t)m->f[3 * f + k]], *b = &m->v[3 * (size_t)m->f[3 * f + (k + 1) % 3]],
                     *c = &m->v[3 * (size_t)m->f[3 * f + (k + 2) % 3]];
        double u[3], w[3];
        peel_v3_sub(b, a, u);
        peel_v3_sub(c, a, w);
        double l = sqrt(peel_v3_dot(u, u) * peel_v3_dot(w, w));
        if (l > 0)
            best = fmin(best, acos(fmax(-1, fmin(1, peel_v3_dot(u, w) / l))) * 180 / M_PI);
    }
    return best;
}

/* The curl triangles that lie flat on the surface (the loose sheet before
 * it rolls), in surface coordinates, each with the hand-over it came in
 * (a crack's curls come in one or more; two cracks' never in one). */
typedef struct {
    double *p; /* 6 a triangle: x, y of its corners */
    int *chunk;
    int n, cap, chunks;
    double z;  /* the flat sheet's height (curl.offset) */
} Flat;

static inline int keep_flat(void *ctx, const PeelMesh *m, PeelError *err)
{
    (void)err;
    Flat *t = ctx;
    for (int f = 0; f < m->nf; f++) {
        int flat = 1;
        for (int k = 0; k < 3; k++)
            flat &= m->v[3 * (size_t)m->f[3 * f + k] + 2] <= t->z + 1e-9;
        if (!flat)
            continue;
        if (t->n == t->cap) {
            t->cap = t->cap ? 2 * t->cap : 4096;
            t->p = realloc(t->p, sizeof *t->p * 6 * (size_t)t->cap);
            t->chunk = realloc(t->chunk, sizeof *t->chunk * (size_t)t->cap);
            cr_assert(t->p && t->chunk);
        }
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 2; c++)
                t->p[6 * (size_t)t->n + 2 * k + c] = m->v[3 * (size_t)m->f[3 * f + k] + c];
        t->chunk[t->n++] = t->chunks;
    }
    t->chunks++;
    return 0;
}

/* Whether two triangles' insides overlap by more than e (no edge of
 * either separates them with that margin). */
static inline int flat_overlap(const double *a, const double *b, double e)
{
    const double *t[2] = {a, b};
    for (int w = 0; w < 2; w++)
        for (int k = 0; k < 3; k++) {
            const double *p = &t[w][2 * k], *q = &t[w][2 * ((k + 1) % 3)], *r = &t[w][2 * ((k + 2) % 3)];
            double nx = q[1] - p[1], ny = p[0] - q[0], l = hypot(nx, ny);
            if (l < 1e-15)
                return 0;
            nx /= l, ny /= l;
            double side = (r[0] - p[0]) * nx + (r[1] - p[1]) * ny, sg = side < 0 ? -1 : 1;
            /* the other triangle on the far side of this edge (within e) */
            double hi = -1e300;
            for (int j = 0; j < 3; j++)
                hi = fmax(hi, sg * ((t[1 - w][2 * j] - p[0]) * nx + (t[1 - w][2 * j + 1] - p[1]) * ny));
            if (hi <= e)
                return 0;
        }
    return 1;
}

/* Pairs of flat triangles from different hand-overs that overlap. */
static inline long long flat_overlaps(const Flat *t, double e)
{
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300}, size = 0;
    for (int i = 0; i < t->n; i++)
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 2; c++) {
                double v = t->p[6 * (size_t)i + 2 * k + c];
                lo[c] = fmin(lo[c], v), hi[c] = fmax(hi[c], v);
                size = fmax(size, fabs(v - t->p[6 * (size_t)i + c]));
            }
    double b = fmax(size, 1e-9);
    int g[2];
    for (int c = 0; c < 2; c++)
        g[c] = (int)fmin(1024, floor((hi[c] - lo[c]) / b) + 1);
    /* each triangle in the bucket of its box's low corner; pairs looked up
     * in the neighbouring buckets (boxes are at most one bucket wide) */
    int *head = malloc(sizeof *head * (size_t)g[0] * g[1]), *next = malloc(sizeof *next * (size_t)(t->n + 1));
    cr_assert(head && next);
    for (long i = 0; i < (long)g[0] * g[1]; i++)
        head[i] = -1;
    int (*cell)[2] = malloc(sizeof *cell * (size_t)(t->n + 1));
    cr_assert(cell);
    for (int i = 0; i < t->n; i++) {
        for (int c = 0; c < 2; c++) {
            double mn = fmin(t->p[6 * (size_t)i + c], fmin(t->p[6 * (size_t)i + 2 + c], t->p[6 * (size_t)i + 4 + c]));
            cell[i][c] = (int)fmin(g[c] - 1, floor((mn - lo[c]) / b));
        }
        long k = (long)cell[i][1] * g[0] + cell[i][0];
        next[i] = head[k];
        head[k] = i;
    }
    long long pairs = 0;
    for (int i = 0; i < t->n; i++)
        for (int dy = -1; dy <= 1; dy++)
            for (int dx = -1; dx <= 1; dx++) {
                int x = cell[i][0] + dx, y = cell[i][1] + dy;
                if (x < 0 || y < 0 || x >= g[0] || y >= g[1])
                    continue;
                for (int j = head[(long)y * g[0] + x]; j >= 0; j = next[j])
                    if (j > i && t->chunk[j] != t->chunk[i] && flat_overlap(&t->p[6 * (size_t)i], &t->p[6 * (size_t)j], e))
                        pairs++;
            }
    free(head);
    free(next);
    free(cell);
    return pairs;
}

/* A copy of crack c's stations. */
static inline PeelStation *stations_copy(const PeelStations *s)
{
    PeelStation *c = malloc(sizeof *c * (size_t)(s->n > 0 ? s->n : 1));
    cr_assert(c);
    memcpy(c, s->st, sizeof *c * (size_t)s->n);
    return c;
}

#endif
