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

typedef struct {
    PeelScene scene;
    PeelGrid *grid;
    PeelNetwork net;
    PeelSimStats st;
} Run;

/* Loads and simulates the first surface of a scene given as text. */
static inline void run_text(const char *text, Run *r)
{
    PeelError err = {{0}};
    memset(r, 0, sizeof *r);
    int rc = load_text(text, &r->scene, &err, NULL, 0);
    cr_assert_eq(rc, 0, "scene: %s", err.msg);
    rc = peel_grid_create(&r->scene.surfaces[0], r->scene.path, &r->grid, &err);
    cr_assert_eq(rc, 0, "grid: %s", err.msg);
    peel_network_init(&r->net);
    rc = peel_sim_run(r->grid, &r->scene.surfaces[0], &r->net, &r->st, NULL, NULL, &err);
    cr_assert_eq(rc, 0, "sim: %s", err.msg);
}

static inline void run_free(Run *r)
{
    peel_network_free(&r->net);
    peel_grid_destroy(r->grid);
    peel_scene_free(&r->scene);
}

static inline double total_length(const PeelNetwork *net)
{
    double l = 0;
    for (int i = 0; i < net->n; i++)
        l += peel_crack_length(&net->cracks[i]);
    return l;
}

#endif
