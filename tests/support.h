/* Helpers shared by the unit tests. */
#ifndef PEEL_TEST_SUPPORT_H
#define PEEL_TEST_SUPPORT_H

#include <criterion/criterion.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "peel/crack.h"
#include "peel/grid.h"
#include "peel/curl.h"
#include "peel/map.h"
#include "peel/merge.h"
#include "peel/scene.h"
#include "peel/sim.h"
#include "peel/surface.h"
#include "grid_impl.h" /* white-box: the cells (src/) */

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
    return peel_scene_load(write_tmp("t.scene", text), &o, scene, err);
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
        peel_scene_free(&r->scene);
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
    d.paint.adhesion.value = 0.98;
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

static inline double total_length(const PeelNetwork *net)
{
    double l = 0;
    for (int i = 0; i < net->n; i++)
        l += peel_crack_length(&net->cracks[i]);
    return l;
}

#endif
