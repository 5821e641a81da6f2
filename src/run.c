/* A run of a scene, in pieces: each surface is created, stepped a crack at
 * a time (so that the program's stop and progress are heard), snapshot and
 * freed; its curls go to the .inc's scratch parts as they are made; its
 * mask is rendered band by band and written by whoever finishes the last
 * band. All outputs go to temporary names and are renamed at commit. */
#include "peel/run.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "peel/curl.h"
#include "peel/debug.h"
#include "peel/mask.h"
#include "peel/pov.h"
#include "peel/report.h"
#include "peel/surface.h"
#include "peel/writer.h"
#include "alloc.h"

typedef struct {
    PeelError err;
    int failed;
    uint16_t *mask;  /* while its bands are rendered */
    int bands_left;  /* -1: no memory for the mask */
} Job;

struct PeelRun {
    PeelRunDef def;
    PeelOutputs outs;
    pthread_mutex_t mutex;
    int failed, done;
    Job *job;                /* per surface, as are: */
    PeelSurfaceResult *res;
    PeelPovCurls *curls;
    int lock;                /* the output folder's lock */
};

/* Bands a mask is cut into: one for a small mask (not worth a thread). */
static int bands(const PeelRun *r)
{
    double px = 0;
    for (int i = 0; i < r->def.scene->n_surfaces; i++)
        px = fmax(px, (double)r->def.scene->surfaces[i].mask.width * r->def.scene->surfaces[i].mask.height);
    return px < 512 * 512 ? 1 : r->def.bands;
}

int peel_run_create(const PeelRunDef *def, PeelRun **out, PeelError *err)
{
    *out = NULL;
    if (peel_make_dirs(def->dir, err))
        return -1;
    /* one run at a time into a folder: two would mix their outputs */
    int lock = peel_dir_lock(def->dir, err);
    if (lock < 0)
        return -1;
    peel_outputs_sweep(def->dir); /* what killed runs left behind */
    size_t n = (size_t)def->scene->n_surfaces;
    PeelRun *r = calloc(1, sizeof *r);
    if (r) {
        r->job = calloc(n, sizeof *r->job);
        r->res = calloc(n, sizeof *r->res);
        r->curls = calloc(n, sizeof *r->curls);
    }
    if (!r || !r->job || !r->res || !r->curls) {
        if (r)
            free(r->job), free(r->res), free(r->curls);
        free(r);
        close(lock);
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    r->def = *def;
    r->lock = lock;
    if (r->def.bands < 1)
        r->def.bands = 1;
    peel_outputs_init(&r->outs);
    pthread_mutex_init(&r->mutex, NULL);
    for (size_t i = 0; i < n; i++)
        r->job[i].bands_left = bands(r);
    *out = r;
    return 0;
}

int peel_run_pieces(const PeelRun *r, int phase)
{
    return r->def.scene->n_surfaces * (phase ? bands(r) : 1);
}

/* Surface i's picture of a kind into the outputs. */
static int write_picture(PeelRun *r, int i, const char *kind, int w, int h, int channels, const void *px)
{
    char path[4096];
    peel_output_path(path, sizeof path, r->def.dir, r->def.scene->name, r->def.scene->surfaces[i].name, kind);
    return peel_outputs_picture(&r->outs, path, w, h, channels, px, &r->job[i].err);
}

/* The field pictures of --debug, from the grid at the end (the ratio as
 * kept before the run). */
static int write_debug(PeelRun *r, int i, const PeelGrid *g, const float *ratio)
{
    int w, h, rc = 0;
    for (int k = 0; k < 4 && !rc; k++) {
        uint8_t *px = peel_debug_render(g, (PeelDebugKind)k, ratio, &w, &h);
        rc = px ? write_picture(r, i, peel_debug_names[k], w, h, 3, px)
                : (peel_error_set(&r->job[i].err, NULL, 0, "out of memory for a debug picture"), -1);
        free(px);
    }
    return rc;
}

/* The curls' sink: the .inc's parts, a crack at a time, stopping when the
 * program asks (Ctrl-C is heard while a heavy surface's curls are built). */
typedef struct {
    PeelRun *run;
    PeelPovCurls *curls;
} CurlSink;

static int add_curls(void *ctx, const PeelMesh *chunk, PeelError *err)
{
    CurlSink *cs = ctx;
    if (cs->run->def.stop && cs->run->def.stop(cs->run->def.user)) {
        peel_error_set(err, NULL, 0, "interrupted");
        return -1;
    }
    return peel_pov_curls_add(cs->curls, chunk, err);
}

static int run_surface(PeelRun *r, int i)
{
    const PeelSurfaceDef *def = &r->def.scene->surfaces[i];
    PeelSurfaceResult *res = &r->res[i];
    PeelError *err = &r->job[i].err;
    PeelSurface *s = NULL;
    float *ratio = NULL;
    int rc = -1, step = 0;
    res->def = def;
    if (peel_surface_create(def, &s, err))
        return -1;
    if (r->def.debug && !(ratio = peel_debug_ratio_snapshot(peel_surface_grid(s)))) {
        peel_error_set(err, NULL, 0, "out of memory");
        goto done;
    }
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    while (!(r->def.stop && r->def.stop(r->def.user)) &&
           (step = peel_surface_step(s, (PeelBudget){1}, err)) == 0)
        if (r->def.progress)
            r->def.progress(r->def.user, def->name, peel_surface_cracks(s), def->sim.max_cracks, r->done,
                            r->def.scene->n_surfaces);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    res->sim_seconds = (t1.tv_sec - t0.tv_sec) + (t1.tv_nsec - t0.tv_nsec) * 1e-9;
    if (step == 0)
        peel_error_set(err, NULL, 0, "interrupted");
    /* the last snapshot frees the grid: what follows needs only it */
    if (step <= 0 || (r->def.debug && write_debug(r, i, peel_surface_grid(s), ratio)) ||
        peel_surface_finish(s, &res->snap, err))
        goto done;
    PeelMap map = peel_map_plane();
    CurlSink sink = {r, &r->curls[i]};
    rc = peel_pov_curls_open(&r->curls[i], &map, r->def.dir, err) ||
                 peel_curl_stream(&res->snap, &def->curl, add_curls, &sink, &res->polygons, err)
             ? -1 : 0;
done:
    free(ratio);
    peel_surface_destroy(s);
    return rc;
}

/* Band b of surface i's mask; whoever renders the last band writes it. */
static int run_mask_band(PeelRun *r, int i, int b, int nb)
{
    const PeelMaskDef *m = &r->def.scene->surfaces[i].mask;
    Job *j = &r->job[i];
    pthread_mutex_lock(&r->mutex);
    if (!j->mask && !(j->mask = malloc(sizeof(uint16_t) * (size_t)m->width * m->height)))
        j->bands_left = -1;
    int no_memory = j->bands_left < 0;
    pthread_mutex_unlock(&r->mutex);
    if (no_memory) {
        peel_error_set(&j->err, NULL, 0, "out of memory for a mask of %d x %d", m->width, m->height);
        return -1;
    }
    peel_mask_render_rows(&r->res[i].snap, m, j->mask, m->height * b / nb, m->height * (b + 1) / nb);
    pthread_mutex_lock(&r->mutex);
    int last = --j->bands_left == 0;
    r->done += last;
    pthread_mutex_unlock(&r->mutex);
    if (!last)
        return 0;
    int rc = write_picture(r, i, "mask", m->width, m->height, 1, j->mask);
    free(j->mask);
    j->mask = NULL;
    return rc;
}

int peel_run_piece(PeelRun *r, int phase, int k)
{
    int nb = bands(r), i = phase ? k / nb : k;
    if (!(phase ? run_mask_band(r, i, k % nb, nb) : run_surface(r, i)))
        return 0;
    pthread_mutex_lock(&r->mutex);
    r->job[i].failed = r->failed = 1;
    pthread_mutex_unlock(&r->mutex);
    return -1;
}

int peel_run_commit(PeelRun *r, PeelError *err)
{
    const PeelScene *scene = r->def.scene;
    for (int i = 0; r->failed && i < scene->n_surfaces; i++)
        if (r->job[i].failed) {
            *err = r->job[i].err;
            return -1;
        }
    PeelPovScene pov = {scene, r->curls};
    PeelReport rep = {scene, r->res};
    const char *files[] = {"inc", "cracks.json", "cracks.svg", "stats.json"};
    PeelWriteFn fns[] = {peel_pov_write, peel_report_cracks, peel_report_svg, peel_report_stats};
    char path[4096];
    for (int k = 0; k < 4; k++) {
        peel_output_path(path, sizeof path, r->def.dir, k ? NULL : scene->name, NULL, files[k]);
        if (peel_outputs_write(&r->outs, path, fns[k], k ? (const void *)&rep : &pov, err))
            return -1;
    }
    if (r->def.stop && r->def.stop(r->def.user)) {
        peel_error_set(err, NULL, 0, "interrupted");
        return -1;
    }
    return peel_outputs_commit(&r->outs, err);
}

void peel_run_totals(const PeelRun *r, long long *cracks, long long *triangles)
{
    *cracks = *triangles = 0;
    for (int i = 0; i < r->def.scene->n_surfaces; i++) {
        *cracks += r->res[i].snap.net.n;
        *triangles += r->res[i].polygons;
    }
}

void peel_run_destroy(PeelRun *r)
{
    if (!r)
        return;
    peel_outputs_abort(&r->outs); /* nothing left after a commit */
    for (int i = 0; i < r->def.scene->n_surfaces; i++) {
        peel_snapshot_free(&r->res[i].snap);
        peel_pov_curls_close(&r->curls[i]);
        free(r->job[i].mask);
    }
    peel_outputs_destroy(&r->outs);
    pthread_mutex_destroy(&r->mutex);
    close(r->lock);
    free(r->job), free(r->res), free(r->curls);
    free(r);
}
