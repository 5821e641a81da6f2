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

static inline double total_length(const PeelNetwork *net)
{
    double l = 0;
    for (int i = 0; i < net->n; i++)
        l += peel_crack_length(&net->cracks[i]);
    return l;
}

#endif
