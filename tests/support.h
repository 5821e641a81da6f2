/* Helpers shared by the unit tests. */
#ifndef PEEL_TEST_SUPPORT_H
#define PEEL_TEST_SUPPORT_H

#include <criterion/criterion.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "model/crack.h"
#include "model/grid.h"
#include "out/curl.h"
#include "shape/map.h"
#include "strip/merge.h"
#include "scene/scene.h"
#include "run/load.h"
#include "model/sim.h"
#include "strip/surface.h"
#include "model/grid_impl.h" /* white-box: the cells (src/) */

/* A scratch folder per test process. */
static inline const char *tmp_dir(void)
{
    static char dir[256];
    if (!dir[0]) {
        snprintf(dir, sizeof dir, "/tmp/peel-test-%ld", (long)getpid());
        char cmd[300];
        snprintf(cmd, sizeof cmd, "mkdir -p %s", dir);
        cr_assert(system(cmd) == 0);
    }
    return dir;
}

/* Writes text to DIR/name and returns the path (static buffer). */
static inline const char *write_tmp(const char *name, const char *text)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/%s", tmp_dir(), name);
    FILE *f = fopen(path, "w");
    cr_assert(f);
    fputs(text, f);
    fclose(f);
    return path;
}

/* Loads a scene from text; returns 0 or -1 with err filled. */
static inline int load_text(const char *text, PeelScene *scene, PeelError *err,
                            const char **sets, int n_sets)
{
    PeelSceneOptions o = peel_scene_options_default();
    o.sets = sets;
    o.n_sets = n_sets;
    return peel_scene_read(write_tmp("t.scene", text), &o, scene, err);
}

/* The scene as --print-scene prints it, in a string to free. */
static inline char *print_scene_text(const PeelScene *scene)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    cr_assert(f);
    peel_scene_print(scene, f);
    fclose(f);
    return text;
}

/* A surface simulated to the end, and its snapshot. */
typedef struct {
    PeelScene scene;       /* when it came from scene text */
    PeelSurfaceDef def;
    PeelSurface *surf;
    const PeelGrid *grid;  /* the surface's, for white-box looks */
    PeelSnapshot snap;
} Run;

/* Simulates def (copied; its textures must outlive the run) to the end. */
static inline void run_def(const PeelSurfaceDef *def, Run *r)
{
    PeelError err = {{0}};
    PeelScene keep = r->scene;
    memset(r, 0, sizeof *r);
    r->scene = keep;
    r->def = *def;
    cr_assert_eq(peel_surface_create(&r->def, &r->surf, &err), 0, "surface: %s", err.msg);
    cr_assert_eq(peel_surface_step(r->surf, (PeelBudget){0}, &err), 1, "step: %s", err.msg);
    cr_assert_eq(peel_surface_snapshot(r->surf, &r->snap, &err), 0, "snapshot: %s", err.msg);
    r->grid = peel_surface_grid(r->surf);
}

/* Loads and simulates the first surface of a scene given as text. */
static inline void run_text(const char *text, Run *r)
{
    PeelError err = {{0}};
    memset(r, 0, sizeof *r);
    int rc = load_text(text, &r->scene, &err, NULL, 0);
    cr_assert_eq(rc, 0, "scene: %s", err.msg);
    run_def(&r->scene.surfaces[0], r);
}

static inline void run_free(Run *r)
{
    peel_snapshot_free(&r->snap);
    peel_surface_destroy(r->surf);
    if (r->scene.surfaces)
        peel_scene_clear(&r->scene);
}

/* A shipped scene read with `seed` added to its surfaces' seeds (as
 * --seed does), into r's scene, not yet simulated. */
static inline void load_seeded(const char *path, long long seed, Run *r)
{
    PeelSceneOptions o = peel_scene_options_default();
    o.seed = seed;
    o.has_seed = 1;
    PeelError err = {{0}};
    memset(r, 0, sizeof *r);
    cr_assert_eq(peel_scene_read(path, &o, &r->scene, &err), 0, "%s", err.msg);
}

/* The flat panel of tests/scenes/flat.scene (the door's first panel as
 * flat paint: no texture, no directional factors, no crack cap), seed
 * 11 + seed, cell size h. */
static inline PeelSurfaceDef flat_panel(int seed, double h)
{
    PeelSurfaceDef d = peel_surface_def_default();
    snprintf(d.name, sizeof d.name, "p1");
    d.width = 0.7;
    d.height = 0.9;
    d.cell_size = h;
    d.seed = 11 + seed;
    d.paint.stress.value = 1.0;
    d.paint.strength_break.value = 1.0;
    d.paint.strength_break.noise = (PeelNoiseDef){1, 0.12, 4, 0.2, 0};
    d.paint.strength_crack_factor = 0.85;
    d.paint.relax_dist.value = 0.05;
    d.paint.adhesion.value = 0.89;
    d.paint.adhesion.noise = (PeelNoiseDef){1, 0.25, 2, 0.12, 3};
    d.sim.max_cracks = 100000;
    d.sim.width_scale = 0.45;
    d.merge.adhesion_ratio = 0.1;
    d.merge.max_turn = 45;
    d.mask.width = 64;
    cr_assert_eq(peel_surface_def_resolve(&d), 0);
    return d;
}

/* A curl sink for shaped surfaces: each vertex mapped to 3D by map, its
 * distance from the y axis (about = 'y'), from the origin ('o') or its z
 * ('z') kept as
 * the nearest and farthest; and POV-Ray's flat-triangle normal
 * (P3 - P1) x (P2 - P1) of each face (turned back on a mirrored map, as the
 * writers do) against its mapped vertex normals: how many show the
 * underside on top. */
typedef struct {
    PeelMap map;
    char about;
    double rmin, rmax;
    long long nv, faces, wrong;
} Reach;

static inline Reach reach_of(PeelMap map, char about) { return (Reach){map, about, 1e300, 0, 0, 0, 0}; }

static inline int reach_sink(void *ctx, const PeelMesh *m, PeelError *err)
{
    (void)err;
    Reach *o = ctx;
    for (int i = 0; i < m->nv; i++) {
        double p[3];
        peel_map_point(&o->map, &m->v[3 * (size_t)i], p);
        /* about 'z': the height off the x-y plane (signed) */
        double r = o->about == 'z' ? p[2] : sqrt(p[0] * p[0] + (o->about == 'o' ? p[1] * p[1] : 0) + p[2] * p[2]);
        o->rmin = fmin(o->rmin, r), o->rmax = fmax(o->rmax, r);
    }
    o->nv += m->nv;
    int mir = peel_map_mirrored(&o->map);
    for (int f = 0; f < m->nf; f++) {
        int idx[3] = {m->f[3 * f], m->f[3 * f + (mir ? 2 : 1)], m->f[3 * f + (mir ? 1 : 2)]};
        double p[3][3], nrm[3] = {0, 0, 0};
        for (int k = 0; k < 3; k++) {
            double n3[3];
            peel_map_point(&o->map, &m->v[3 * (size_t)idx[k]], p[k]);
            peel_map_normal(&o->map, &m->v[3 * (size_t)idx[k]], &m->n[3 * (size_t)idx[k]], n3);
            for (int q = 0; q < 3; q++)
                nrm[q] += n3[q];
        }
        double a[3], b[3], pov[3];
        peel_v3_sub(p[2], p[0], a);
        peel_v3_sub(p[1], p[0], b);
        peel_v3_cross(a, b, pov);
        if (sqrt(peel_v3_dot(pov, pov)) < 1e-14)
            continue;
        o->faces++;
        o->wrong += peel_v3_dot(pov, nrm) < 0;
    }
    return 0;
}

/* The distance from q to crack c's simulated path (its polyline). */
static inline double path_dist(const PeelCrack *c, PeelVec2 q)
{
    double d = 1e300;
    for (int i = 0; i + 1 < c->n; i++)
        d = fmin(d, peel_seg_dist(q, c->pts[i], c->pts[i + 1], NULL));
    return d;
}

/* The distance from q to a crack's rough path, its stations s. */
static inline double stations_dist(const PeelStations *s, PeelVec2 q)
{
    double d = 1e300;
    for (int i = 0; i + 1 < s->n; i++)
        d = fmin(d, peel_seg_dist(q, s->st[i].p, s->st[i + 1].p, NULL));
    return d;
}

/* The mean of x[0..n) and its coefficient of variation (0 when the mean
 * is not above 0). */
static inline double mean_of(const double *x, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++)
        m += x[i] / n;
    return m;
}

static inline double cv_of(const double *x, int n)
{
    double m = mean_of(x, n), v = 0;
    for (int i = 0; i < n; i++)
        v += (x[i] - m) * (x[i] - m) / n;
    return m > 0 ? sqrt(v) / m : 0;
}

static inline double total_length(const PeelNetwork *net)
{
    double l = 0;
    for (int i = 0; i < net->n; i++)
        l += peel_crack_length(&net->cracks[i]);
    return l;
}

/* ---- curls that do not cut through each other ---- */

/* Every curl triangle mapped to 3D, kept. */
typedef struct {
    PeelMap map;
    double *p; /* 9 a triangle */
    int n, cap;
} Tris;

static inline int keep_tris(void *ctx, const PeelMesh *m, PeelError *err)
{
    (void)err;
    Tris *t = ctx;
    for (int f = 0; f < m->nf; f++) {
        if (t->n == t->cap) {
            t->cap = t->cap ? 2 * t->cap : 4096;
            t->p = realloc(t->p, sizeof *t->p * 9 * (size_t)t->cap);
            cr_assert(t->p);
        }
        for (int k = 0; k < 3; k++)
            peel_map_point(&t->map, &m->v[3 * (size_t)m->f[3 * f + k]], &t->p[9 * (size_t)t->n + 3 * k]);
        t->n++;
    }
    return 0;
}

/* Whether segment p-q passes through the inside of triangle t (Moller and
 * Trumbore's test, a margin of e in the barycentric weights and along the
 * segment, so that touching is not crossing). */
static inline int seg_hits(const double *p, const double *q, const double *t, double e)
{
    double d[3], e1[3], e2[3], h[3], s[3], qv[3];
    peel_v3_sub(q, p, d);
    peel_v3_sub(&t[3], &t[0], e1);
    peel_v3_sub(&t[6], &t[0], e2);
    peel_v3_cross(d, e2, h);
    double a = peel_v3_dot(e1, h);
    if (fabs(a) < 1e-24)
        return 0;
    double f = 1 / a;
    peel_v3_sub(p, &t[0], s);
    double u = f * peel_v3_dot(s, h);
    if (u < e || u > 1 - e)
        return 0;
    peel_v3_cross(s, e1, qv);
    double v = f * peel_v3_dot(d, qv);
    if (v < e || u + v > 1 - e)
        return 0;
    double w = f * peel_v3_dot(e2, qv);
    return w > e && w < 1 - e;
}

/* Pairs of triangles that cut through each other, sharing no corner
 * (triangles of one strip meet at their corners), found through a grid of
 * buckets over their boxes. */
static inline long long crossing_pairs(const Tris *t)
{
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, size = 0;
    for (int i = 0; i < t->n; i++)
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 3; c++) {
                lo[c] = fmin(lo[c], t->p[9 * (size_t)i + 3 * k + c]), hi[c] = fmax(hi[c], t->p[9 * (size_t)i + 3 * k + c]);
                if (k)
                    size = fmax(size, fabs(t->p[9 * (size_t)i + 3 * k + c] - t->p[9 * (size_t)i + c]));
            }
    double b = fmax(size, 1e-9);
    int g[3];
    for (int c = 0; c < 3; c++)
        g[c] = (int)fmin(256, floor((hi[c] - lo[c]) / b) + 1);
    size_t nb = (size_t)g[0] * g[1] * g[2];
    int *count = calloc(nb + 1, sizeof *count), *items = NULL;
    cr_assert(count);
    for (int pass = 0; pass < 2; pass++) {
        for (int i = 0; i < t->n; i++) {
            int i0[3], i1[3];
            for (int c = 0; c < 3; c++) {
                double mn = 1e300, mx = -1e300;
                for (int k = 0; k < 3; k++)
                    mn = fmin(mn, t->p[9 * (size_t)i + 3 * k + c]), mx = fmax(mx, t->p[9 * (size_t)i + 3 * k + c]);
                i0[c] = (int)fmin(g[c] - 1, floor((mn - lo[c]) / b)), i1[c] = (int)fmin(g[c] - 1, floor((mx - lo[c]) / b));
            }
            for (int x = i0[0]; x <= i1[0]; x++)
                for (int y = i0[1]; y <= i1[1]; y++)
                    for (int z = i0[2]; z <= i1[2]; z++) {
                        size_t k = ((size_t)z * g[1] + y) * g[0] + x;
                        if (pass == 0)
                            count[k + 1]++;
                        else
                            items[count[k]++] = i;
                    }
        }
        if (pass == 0) {
            for (size_t k = 0; k < nb; k++)
                count[k + 1] += count[k];
            items = malloc(sizeof *items * (size_t)(count[nb] ? count[nb] : 1));
            cr_assert(items);
        } else {
            memmove(count + 1, count, sizeof *count * nb);
            count[0] = 0;
        }
    }
    long long pairs = 0;
    double eps = 1e-9 * b;
    for (size_t k = 0; k < nb; k++)
        for (int a = count[k]; a < count[k + 1]; a++)
            for (int c = a + 1; c < count[k + 1]; c++) {
                const double *A = &t->p[9 * (size_t)items[a]], *B = &t->p[9 * (size_t)items[c]];
                int shared = 0;
                for (int i = 0; i < 3 && !shared; i++)
                    for (int j = 0; j < 3 && !shared; j++) {
                        double d[3];
                        peel_v3_sub(&A[3 * i], &B[3 * j], d);
                        shared = sqrt(peel_v3_dot(d, d)) <= eps;
                    }
                if (shared)
                    continue;
                int hit = 0;
                for (int i = 0; i < 3 && !hit; i++)
                    hit = seg_hits(&A[3 * i], &A[3 * ((i + 1) % 3)], B, 1e-9) || seg_hits(&B[3 * i], &B[3 * ((i + 1) % 3)], A, 1e-9);
                /* a pair in several buckets is counted in one: the first
                 * bucket both lie in (the lowest index holding both) */
                if (hit) {
                    int first = 1;
                    for (size_t k2 = 0; k2 < k && first; k2++) {
                        int ha = 0, hb = 0;
                        for (int q = count[k2]; q < count[k2 + 1]; q++)
                            ha |= items[q] == items[a], hb |= items[q] == items[c];
                        first = !(ha && hb);
                    }
                    pairs += first;
                }
            }
    free(count);
    free(items);
    return pairs;
}

/* The median of v[0..n) (sorted in place; 0 when empty). */
static inline int doubles_cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}
static inline double doubles_median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, doubles_cmp);
    return n ? v[n / 2] : 0;
}

/* Every surface of the shipped scene at path (door_panels: the door's
 * panels), its rough.width_vary times k and sim.fine_cracks times f,
 * through visit (the snapshot freed after). */
typedef void (*PanelVisit)(const PeelSnapshot *snap, const PeelSurfaceDef *def, void *acc);
static inline void scene_panels(const char *path, double k, double f, PanelVisit visit, void *acc)
{
    PeelScene scene;
    PeelError err = {{0}};
    PeelSceneOptions o = peel_scene_options_default();
    cr_assert_eq(peel_scene_read(path, &o, &scene, &err), 0, "%s", err.msg);
    for (int p = 0; p < scene.n_surfaces; p++) {
        PeelSurfaceDef def = scene.surfaces[p];
        def.rough.width_vary *= k;
        def.sim.fine_cracks = (int)(def.sim.fine_cracks * f);
        cr_assert_eq(peel_surface_def_resolve(&def), 0);
        PeelSurface *s;
        PeelSnapshot snap;
        cr_assert_eq(peel_surface_create(&def, &s, &err), 0, "%s", err.msg);
        cr_assert_eq(peel_surface_step(s, (PeelBudget){0}, &err), 1, "%s", err.msg);
        cr_assert_eq(peel_surface_snapshot(s, &snap, &err), 0, "%s", err.msg);
        visit(&snap, &def, acc);
        peel_snapshot_free(&snap);
        peel_surface_destroy(s);
    }
    peel_scene_clear(&scene);
}
static inline void door_panels(double k, double f, PanelVisit visit, void *acc)
{
    scene_panels("scenes/door.scene", k, f, visit, acc);
}

#endif
