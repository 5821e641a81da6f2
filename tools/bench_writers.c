/* bench_writers: times the output writers alone, in process, RUNS times
 * after a warm-up, and prints one line per case:
 *   NAME median min max (seconds)
 * mask: a simulated 1 x 1 surface's mask at 4096 x 4096, rasterised and
 * written as 16-bit PNG; mesh: a 400 k-triangle mesh2 written to OUT_DIR. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "out/curl.h"
#include "strip/merge.h"
#include "out/pov.h"
#include "scene/scene.h"
#include "run/load.h"
#include "model/sim.h"
#include "strip/surface.h"
#include "io/writer.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static void report(const char *name, double *t, int n)
{
    qsort(t, (size_t)n, sizeof *t, cmp);
    printf("%s %.4f %.4f %.4f\n", name, t[n / 2], t[0], t[n - 1]);
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: bench_writers SCENE OUT_DIR RUNS\n");
        return 2;
    }
    const char *dir = argv[2];
    int runs = atoi(argv[3]);
    if (runs < 1 || runs > 100)
        runs = 5;
    PeelScene scene;
    PeelError err = {{0}};
    PeelSceneOptions opt = peel_scene_options_default();
    if (peel_scene_read(argv[1], &opt, &scene, &err)) {
        fprintf(stderr, "bench_writers: %s\n", err.msg);
        return 1;
    }
    PeelSurfaceDef *def = &scene.surfaces[0];
    def->mask.width = 4096;
    def->mask.height = (int)(4096 * def->height / def->width + 0.5);
    PeelSurface *surf;
    PeelSnapshot snap;
    if (peel_surface_create(def, &surf, &err) || peel_surface_step(surf, (PeelBudget){0}, &err) < 0 ||
        peel_surface_snapshot(surf, &snap, &err)) {
        fprintf(stderr, "bench_writers: %s\n", err.msg);
        return 1;
    }
    peel_surface_destroy(surf);
    uint16_t *px = malloc(sizeof *px * (size_t)def->mask.width * def->mask.height);
    double t[101];
    char path[4096], msg[512];
    snprintf(path, sizeof path, "%s/bench_mask.png", dir);
    for (int r = -1; r < runs; r++) {
        double t0 = now();
        peel_mask_render_rows(&snap, &def->mask, px, 0, def->mask.height);
        peel_image_write_gray16(path, def->mask.width, def->mask.height, px, msg, sizeof msg);
        if (r >= 0)
            t[r] = now() - t0;
    }
    report("mask_4096", t, runs);

    /* a 400 k-triangle mesh: a strip of 200 x 1000 quads */
    PeelMesh mesh;
    memset(&mesh, 0, sizeof mesh);
    int nu = 1001, nv = 201;
    mesh.nv = nu * nv;
    mesh.nf = 2 * (nu - 1) * (nv - 1);
    mesh.v = malloc(sizeof(double) * 3 * (size_t)mesh.nv);
    mesh.n = malloc(sizeof(double) * 3 * (size_t)mesh.nv);
    mesh.uv = malloc(sizeof(double) * 2 * (size_t)mesh.nv);
    mesh.f = malloc(sizeof(int) * 3 * (size_t)mesh.nf);
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            size_t k = (size_t)j * nu + i;
            double a = j * 0.01;
            mesh.v[3 * k] = i * 0.001;
            mesh.v[3 * k + 1] = 0.5 + 0.05 * sin(a);
            mesh.v[3 * k + 2] = 0.0002 + 0.05 * (1 - cos(a)); /* height above the surface */
            mesh.n[3 * k] = 0;
            mesh.n[3 * k + 1] = -sin(a);
            mesh.n[3 * k + 2] = cos(a);
            mesh.uv[2 * k] = (double)i / (nu - 1);
            mesh.uv[2 * k + 1] = (double)j / (nv - 1);
        }
    int f = 0;
    for (int j = 0; j + 1 < nv; j++)
        for (int i = 0; i + 1 < nu; i++) {
            int a = j * nu + i, b = a + 1, c = a + nu + 1, d = a + nu;
            int tri[6] = {a, b, c, a, c, d};
            memcpy(&mesh.f[3 * f], tri, sizeof tri);
            f += 2;
        }
    snprintf(path, sizeof path, "%s/bench.inc", dir);
    char curls_path[4096];
    snprintf(curls_path, sizeof curls_path, "%s/bench_curls.inc", dir);
    PeelWriter *w = malloc(sizeof *w);
    snprintf(scene.name, sizeof scene.name, "bench");
    snprintf(def->name, sizeof def->name, "mesh");
    for (int r = -1; r < runs; r++) {
        double t0 = now();
        /* as build/peel does it: formatted into scratch writers, then
         * copied into the .inc */
        PeelPovCurls curls;
        PeelMap map = peel_map_plane();
        PeelScratch *store = peel_scratch_create(dir);
        if (!store || peel_pov_curls_open(&curls, &map, store, &err) || peel_pov_curls_add(&curls, &mesh, &err) ||
            peel_writer_open(w, path, &err)) {
            fprintf(stderr, "bench_writers: %s\n", err.msg);
            return 1;
        }
        PeelScene one = scene;
        one.n_surfaces = 1;
        PeelPovScene pov = {&one, &curls, NULL};
        int bad = peel_pov_write(w, &pov, &err);
        bad |= peel_writer_close(w, path, &err);
        /* and the mesh2 itself, into bench_curls.inc, which bench.inc includes */
        bad |= peel_writer_open(w, curls_path, &err) || peel_pov_write_curls(w, &pov, &err) ||
               peel_writer_close(w, curls_path, &err);
        peel_pov_curls_close(&curls);
        peel_scratch_destroy(store);
        if (bad) {
            fprintf(stderr, "bench_writers: %s\n", err.msg);
            return 1;
        }
        if (r >= 0)
            t[r] = now() - t0;
    }
    report("mesh2_400k", t, runs);
    free(w);
    free(px);
    peel_mesh_free(&mesh);
    peel_snapshot_free(&snap);
    peel_scene_clear(&scene);
    return 0;
}
