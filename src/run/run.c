/* A run of a scene, in rounds of pieces: one round, or one per frame of
 * --frames. In a round each surface is stepped a crack at a time to the
 * round's age (so that the program's stop and progress are heard) and
 * snapshot (the last round frees it); its curls go to the .inc's scratch
 * parts as they are made; its mask is rendered band by band and written by
 * whoever finishes the last band; then the round's four files are written,
 * and the next round steps the same surfaces on. All outputs go to
 * temporary names and are renamed at commit. */
#include "core/base.h"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <time.h>
#include <unistd.h>

#include "out/curl.h"
#include "out/debug.h"
#include "out/maps.h"
#include "out/obj.h"
#include "out/raster.h"
#include "out/pov.h"
#include "out/pov_frames.h"
#include "out/report.h"
#include "strip/surface.h"
#include "io/dirs.h"
#include "io/lock.h"
#include "io/output_path.h"
#include "io/outputs.h"
#include "io/writer.h"
#include "run/stale.h"
#include "core/alloc.h"

typedef struct {
    PeelError err;
    int failed;
    PeelHeightRaster raster; /* RASTER_EXPORTS (height, normal, the cover's): the curls from above */
    uint16_t *mask;  /* while its bands are rendered */
    int bands_left;  /* -1: no memory for the mask */
} Job;

/* The files of a round (FILES of them, into the round's folder; the last
 * frame's into the output folder too), and with --frames frames.inc. */
#define FILES 4
static const char *const file_kinds[FILES] = {"inc", "cracks.json", "cracks.svg", "stats.json"};

struct PeelRun {
    PeelRunDef def;
    PeelOutputs outs;
    pthread_mutex_t mutex;
    int failed, done;
    int rounds;              /* frames, or 1 */
    Job *job;                /* per surface, as are: */
    PeelSurface **surf;      /* kept from round to round */
    float **ratio;           /* the ratio before the run, for --debug */
    double *first_ratio;     /* the fresh paint's largest ratio, per surface */
    PeelSurfaceResult *res;  /* of the current round */
    PeelPovCurls *curls;
    PeelScratch *scratch;    /* the curls' text, shared budget and file */
    PeelError file_err[FILES + 1];
    int file_failed[FILES + 1];
    int lock;                /* the output folder's lock */
    double max_output;       /* bytes the run's outputs (all frames'), its scratch file
                              * and the curls' text still to copy may take of the disk */
    char made[4096];         /* the shallowest folder of DIR this run made ("": none) */
    int committed;
};

/* Round f's folder and names: the output folder and the scene's name, or
 * DIR/frames/KKKK and NAME_fKKKK (the last frame keeps the scene's names,
 * so that it is byte for byte the normal output). */
static void round_dir(const PeelRun *r, int f, char *buf, size_t n)
{
    if (r->def.frames > 0)
        snprintf(buf, n, "%s/frames/%04d", r->def.dir, f + 1);
    else
        snprintf(buf, n, "%s", r->def.dir);
}

static void round_prefix(const PeelRun *r, int f, char *buf, size_t n)
{
    peel_pov_frame_prefix(r->def.scene->name, f, r->rounds, buf, n);
}

/* The round the pieces of phase p belong to, and their kind. */
enum { SIMULATE, MASKS, WRITE, KINDS };
static int round_of(int phase) { return phase / KINDS; }
static int kind_of(int phase) { return phase % KINDS; }

/* Bands a mask is cut into: one for a small mask (not worth a thread). */
static int bands(const PeelRun *r)
{
    double px = 0;
    for (int i = 0; i < r->def.scene->n_surfaces; i++)
        px = fmax(px, (double)r->def.scene->surfaces[i].mask.width * r->def.scene->surfaces[i].mask.height);
    return px < 512 * 512 ? 1 : r->def.bands;
}

/* Removes DIR/frames and its first n folders where they are empty (after
 * a failure: a committed frame folder holds its outputs, so it stays). */
static void remove_frame_dirs(const char *dir, int n)
{
    char path[4096];
    for (int f = n - 1; f >= 0; f--) {
        snprintf(path, sizeof path, "%s/frames/%04d", dir, f + 1);
        rmdir(path);
    }
    snprintf(path, sizeof path, "%s/frames", dir);
    rmdir(path);
}

int peel_run_create(const PeelRunDef *def, PeelRun **out, PeelError *err)
{
    *out = NULL;
    char made[4096];
    if (peel_make_dirs(def->dir, made, sizeof made, err))
        return -1;
    /* one run at a time into a folder: two would mix their outputs */
    int lock = peel_dir_lock(def->dir, err);
    if (lock < 0)
        return -1;
    peel_outputs_sweep(def->dir); /* what killed runs left behind */
    char path[4096];
    for (int f = 0; f < def->frames; f++) {
        snprintf(path, sizeof path, "%s/frames/%04d", def->dir, f + 1);
        if (peel_make_dirs(path, NULL, 0, err)) {
            remove_frame_dirs(def->dir, f);
            close(lock);
            peel_remove_made_dirs(def->dir, made);
            return -1;
        }
        peel_outputs_sweep(path);
    }
    size_t n = (size_t)def->scene->n_surfaces;
    PeelRun *r = calloc(1, sizeof *r);
    if (r) {
        r->job = calloc(n, sizeof *r->job);
        r->res = calloc(n, sizeof *r->res);
        r->curls = calloc(n, sizeof *r->curls);
        r->surf = calloc(n, sizeof *r->surf);
        r->ratio = calloc(n, sizeof *r->ratio);
        r->first_ratio = calloc(n, sizeof *r->first_ratio);
        r->scratch = peel_scratch_create(def->dir);
    }
    if (!r || !r->job || !r->res || !r->curls || !r->surf || !r->ratio || !r->first_ratio || !r->scratch) {
        if (r)
            free(r->job), free(r->res), free(r->curls), free(r->surf), free(r->ratio), free(r->first_ratio),
                peel_scratch_destroy(r->scratch);
        free(r);
        remove_frame_dirs(def->dir, def->frames);
        close(lock);
        peel_remove_made_dirs(def->dir, made);
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    r->def = *def;
    r->lock = lock;
    snprintf(r->made, sizeof r->made, "%s", made);
    r->rounds = def->frames > 0 ? def->frames : 1;
    struct statvfs fs;
    r->max_output = def->max_output_mb > 0 ? def->max_output_mb * 1048576.0
                    : statvfs(def->dir, &fs) == 0 ? (double)fs.f_bavail * fs.f_frsize : 1e300;
    if (r->def.bands < 1)
        r->def.bands = 1;
    peel_outputs_init(&r->outs);
    pthread_mutex_init(&r->mutex, NULL);
    for (size_t i = 0; i < n; i++)
        r->job[i].bands_left = bands(r);
    *out = r;
    return 0;
}

int peel_run_phases(const PeelRun *r) { return KINDS * r->rounds; }

int peel_run_pieces(const PeelRun *r, int phase)
{
    int n = r->def.scene->n_surfaces, last = round_of(phase) + 1 == r->rounds;
    switch (kind_of(phase)) {
    case SIMULATE: return n;
    case MASKS: return bands(r) > 1 ? n * bands(r) : 0; /* small masks: with their surface */
    default: return r->def.frames > 0 && last ? FILES + 1 : FILES;
    }
}

/* The bound of the run's disk use, in a message's words. */
static void limit_words(const PeelRun *r, char *buf, size_t n)
{
    double mb = r->max_output / 1048576.0;
    char frames[48] = "";
    if (r->def.frames > 0)
        snprintf(frames, sizeof frames, ", all %d frames together", r->def.frames);
    if (r->def.max_output_mb > 0)
        snprintf(buf, n, mb == floor(mb) ? "more than %.0f MB of disk (--max-output)%s"
                                         : "more than %g MB of disk (--max-output)%s", mb, frames);
    else
        snprintf(buf, n, "more than %.0f MB of disk (the free space of the output folder)%s", mb, frames);
}

/* The run's outputs so far (every round's) and its scratch (the text not
 * yet copied into them) within --max-output or the free disk: 0, or -1
 * with a message. Asked after every output is written, so a run that would
 * not fit stops then, its temporaries removed (all or none). */
static int output_room(PeelRun *r, PeelError *err)
{
    if (peel_outputs_bytes(&r->outs) + peel_scratch_bytes(r->scratch) <= r->max_output)
        return 0;
    char words[160];
    limit_words(r, words, sizeof words);
    peel_error_set(err, NULL, 0, "the outputs need %s; stopped before filling it", words);
    return -1;
}

/* Registers final_path and writes it with fn, within the run's bound. */
static int write_output(PeelRun *r, const char *path, PeelWriteFn fn, const void *ctx, PeelError *err)
{
    return peel_outputs_write(&r->outs, path, fn, ctx, err) || output_room(r, err) ? -1 : 0;
}

/* Surface i's picture of a kind into the outputs, in round f's folder (f
 * < 0: the output folder, with the scene's names). */
static int write_picture(PeelRun *r, int f, int i, const char *kind, int w, int h, int channels,
                         const void *px)
{
    char dir[4096], prefix[128], path[4096];
    if (f < 0)
        snprintf(dir, sizeof dir, "%s", r->def.dir), snprintf(prefix, sizeof prefix, "%s", r->def.scene->name);
    else
        round_dir(r, f, dir, sizeof dir), round_prefix(r, f, prefix, sizeof prefix);
    peel_output_path(path, sizeof path, dir, prefix, r->def.scene->surfaces[i].name, kind);
    return peel_outputs_picture(&r->outs, path, w, h, channels, px, &r->job[i].err) ||
                   output_room(r, &r->job[i].err)
               ? -1
               : 0;
}

/* The field pictures of --debug, from the grid at the end (the ratio as
 * kept before the run). */
static int write_debug(PeelRun *r, int i, const PeelGrid *g, const float *ratio)
{
    int w, h, rc = 0;
    for (int k = 0; k < 4 && !rc; k++) {
        uint8_t *px = peel_debug_render(g, (PeelDebugKind)k, ratio, &w, &h);
        rc = px ? write_picture(r, -1, i, peel_debug_names[k], w, h, 3, px)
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
    PeelHeightRaster *raster; /* or NULL */
    PeelObjCurls *obj;        /* or NULL */
} CurlSink;

static int add_curls(void *ctx, const PeelMesh *chunk, PeelError *err)
{
    CurlSink *cs = ctx;
    PeelRun *r = cs->run;
    if (r->def.stop && r->def.stop(r->def.user)) {
        peel_error_set(err, NULL, 0, "interrupted");
        return -1;
    }
    /* the curls' text is written twice (scratch, then NAME_curls.inc),
     * beside the outputs written so far (every frame's): stop before it
     * would not fit, instead of filling the disk */
    if (peel_outputs_bytes(&r->outs) + 2 * peel_scratch_bytes(r->scratch) > r->max_output) {
        char words[160];
        limit_words(r, words, sizeof words);
        peel_error_set(err, NULL, 0, "the curls need %s; stopped before filling it", words);
        return -1;
    }
    return peel_pov_curls_add(cs->curls, chunk, err) || (cs->raster && peel_raster_add(cs->raster, chunk, err)) ||
           (cs->obj && peel_obj_add(cs->obj, chunk, err));
}

/* --export obj: the curls streamed into obj, then NAME_SURFACE_curls.obj */
static int write_obj(PeelRun *r, int i, PeelObjCurls *obj)
{
    char path[4096];
    peel_output_path(path, sizeof path, r->def.dir, r->def.scene->name, r->def.scene->surfaces[i].name, "curls.obj");
    peel_writer_settle(obj->part);
    return write_output(r, path, peel_obj_write, obj, &r->job[i].err);
}

/* The exports made from the cover (the curls seen from above over the
 * mask), and all those that need the curls' raster: one list, so that an
 * export alone gets the raster it reads (--export layer alone once read a
 * raster never made). */
#define COVER_EXPORTS (PEEL_EXPORT_COVER | PEEL_EXPORT_CREVICE | PEEL_EXPORT_LAYER)
#define RASTER_EXPORTS (PEEL_EXPORT_HEIGHT | PEEL_EXPORT_NORMAL | COVER_EXPORTS)

/* --export's pictures of surface i, from its mask (and its curls' raster). */
static int write_exports(PeelRun *r, int i, const uint16_t *mask)
{
    const PeelSurfaceDef *d = &r->def.scene->surfaces[i];
    int w = d->mask.width, h = d->mask.height, ex = r->def.exports, rc = 0;
    PeelError *err = &r->job[i].err;
    uint16_t *height = NULL;
    if (ex & (PEEL_EXPORT_HEIGHT | PEEL_EXPORT_NORMAL)) {
        if (!(height = peel_export_height(&r->job[i].raster, mask, &d->curl)))
            goto oom;
        if (ex & PEEL_EXPORT_HEIGHT)
            rc = write_picture(r, -1, i, "height", w, h, 1, height);
        if (!rc && (ex & PEEL_EXPORT_NORMAL)) {
            uint8_t *n = peel_export_normal(height, w, h, d->width, d->height, peel_export_height_max(&d->curl));
            if (!n)
                goto oom;
            rc = write_picture(r, -1, i, "normal", w, h, 3, n);
            free(n);
        }
    }
    if (!rc && (ex & COVER_EXPORTS)) {
        /* the crevice map is the cover's edge's distance, the layer the
         * cover with its hairlines closed */
        uint16_t *c = peel_export_cover(&r->job[i].raster, mask, &d->curl), *cv = NULL;
        if (!c)
            goto oom;
        if (ex & PEEL_EXPORT_COVER)
            rc = write_picture(r, -1, i, "cover", w, h, 1, c);
        for (int k = 0; k < 2 && !rc; k++) {
            if (!(ex & (k ? PEEL_EXPORT_LAYER : PEEL_EXPORT_CREVICE)))
                continue;
            if (!(cv = k ? peel_export_layer(c, w, h) : peel_export_crevice(c, w, h, d->width))) {
                free(c);
                goto oom;
            }
            rc = write_picture(r, -1, i, k ? "layer" : "crevice", w, h, 1, cv);
            free(cv);
        }
        free(c);
    }
    if (!rc && (ex & PEEL_EXPORT_LINES)) {
        uint16_t *ln = peel_export_lines(&r->res[i].snap, w, h);
        if (!ln)
            goto oom;
        rc = write_picture(r, -1, i, "lines", w, h, 1, ln);
        free(ln);
    }
    for (int k = 0; k < 2 && !rc; k++) {
        int kind = k ? PEEL_EXPORT_STATE : PEEL_EXPORT_DISTANCE;
        if (!(ex & kind))
            continue;
        uint16_t *px = k ? peel_export_state(&r->res[i].snap, &d->mask, mask)
                         : peel_export_distance(mask, w, h, d->width, d->paint.relax_dist.value);
        if (!px)
            goto oom;
        rc = write_picture(r, -1, i, k ? "state" : "distance", w, h, 1, px);
        free(px);
    }
    free(height);
    return rc;
oom:
    free(height);
    peel_error_set(err, NULL, 0, "out of memory for the exported maps of %d x %d", w, h);
    return -1;
}

/* A round's result of a surface, emptied. */
static void result_free(PeelSurfaceResult *res)
{
    peel_snapshot_free(&res->snap);
    for (int k = 0; k < 2; k++) {
        if (res->part[k])
            peel_writer_discard(res->part[k]);
        free(res->part[k]);
    }
    memset(res, 0, sizeof *res);
}

/* Surface i is done in this round: its shares of cracks.json and
 * cracks.svg are formatted into scratch writers of the run's store (its
 * budget, then its file) and its paths freed, so a scene of many surfaces
 * holds in memory only what the store allows. */
static int stream_reports(PeelRun *r, int i)
{
    PeelSurfaceResult *res = &r->res[i];
    for (int k = 0; k < 2; k++) {
        if (!(res->part[k] = malloc(sizeof *res->part[k])) ||
            peel_writer_open_scratch(res->part[k], r->scratch, &r->job[i].err)) {
            free(res->part[k]);
            res->part[k] = NULL;
            peel_error_set(&r->job[i].err, NULL, 0, "out of memory");
            return -1;
        }
        (k ? peel_report_svg_part : peel_report_cracks_part)(res->part[k], r->def.scene, res, i);
        peel_writer_settle(res->part[k]);
    }
    peel_snapshot_free_paths(&res->snap);
    return 0;
}

static int run_mask_band(PeelRun *r, int f, int i, int b, int nb);

/* Surface i's curls, from its snapshot, into the .inc's scratch parts and
 * (exports, of the final state) the height raster and the OBJ; and (last,
 * the round whose NAME.inc goes into the output folder) their draft's
 * for NAME_draft.inc. */
static int build_curls(PeelRun *r, int i, int ex, int last, PeelError *err)
{
    const PeelSurfaceDef *def = &r->def.scene->surfaces[i];
    PeelSurfaceResult *res = &r->res[i];
    PeelMap map = peel_surface_map(def);
    PeelObjCurls obj = {0};
    CurlSink sink = {r, &r->curls[i], NULL, NULL};
    if (peel_pov_curls_open(&r->curls[i], &map, r->scratch, err))
        return -1;
    r->curls[i].unit = def->unit;
    if (last && peel_pov_curls_open_draft(&r->curls[i], r->scratch, err))
        return -1;
    if (ex & RASTER_EXPORTS) {
        if (peel_raster_init(&r->job[i].raster, def->mask.width, def->mask.height, def->width, def->height, err))
            return -1;
        r->job[i].raster.wrap[0] = def->wrap[0];
        r->job[i].raster.wrap[1] = def->wrap[1];
        sink.raster = &r->job[i].raster;
    }
    if (ex & PEEL_EXPORT_OBJ) {
        if (peel_obj_open(&obj, &map, &def->unit, def->width, def->height, def->shape == PEEL_SHAPE_MESH, r->scratch, err))
            return -1;
        sink.obj = &obj;
    }
    int rc = peel_curl_stream_draft(&res->snap, &def->curl, add_curls, &sink, last ? peel_pov_curls_add : NULL,
                                    r->curls[i].draft, &res->polygons, err);
    /* the pieces that broke off, on a ground in front of a flat surface
     * (a shape's or a tiled surface's have nowhere to fall: none) */
    if (!rc && res->snap.flakes.n > 0 && def->shape == PEEL_SHAPE_PLANE && !def->wrap[0] && !def->wrap[1]) {
        PeelPieces pieces;
        if (peel_flakes_pieces(&res->snap.flakes, &def->flake, def->curl.thickness, (uint64_t)def->seed, &pieces)) {
            peel_error_set(err, NULL, 0, "out of memory for the flakes of surface '%s'", def->name);
            rc = -1;
        } else {
            rc = peel_pov_flakes_add(&r->curls[i], &pieces, r->scratch, err);
            peel_pieces_free(&pieces);
        }
    }
    if (!rc && sink.obj)
        rc = write_obj(r, i, &obj);
    peel_obj_close(&obj);
    return rc ? -1 : 0;
}

/* Surface i stepped on to round f's age and snapshot, its curls built. */
static int run_surface(PeelRun *r, int f, int i)
{
    const PeelSurfaceDef *def = &r->def.scene->surfaces[i];
    PeelSurfaceResult *res = &r->res[i];
    PeelError *err = &r->job[i].err;
    int last = f + 1 == r->rounds, step = 0;
    double seconds = res->sim_seconds;
    result_free(res);
    peel_pov_curls_close(&r->curls[i]);
    res->def = def;
    if (!r->surf[i]) {
        if (peel_surface_create(def, &r->surf[i], err))
            return -1;
        peel_surface_set_stop(r->surf[i], (PeelStop){r->def.stop, r->def.user});
        if (r->def.debug && !(r->ratio[i] = peel_debug_ratio_snapshot(peel_surface_grid(r->surf[i])))) {
            peel_error_set(err, NULL, 0, "out of memory");
            return -1;
        }
    }
    PeelSurface *s = r->surf[i];
    PeelBudget budget = {.cracks = 1, .until = (double)(f + 1) / r->rounds};
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    while (!(r->def.stop && r->def.stop(r->def.user)) && (step = peel_surface_step(s, budget, err)) == 0)
        if (r->def.progress)
            r->def.progress(r->def.user, def->name, peel_surface_cracks(s),
                            peel_sim_def_first_cracks(&def->sim, peel_surface_def_area(def)), r->done,
                            r->def.scene->n_surfaces, f + 1, r->def.frames);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    r->first_ratio[i] = peel_surface_first_ratio(s);
    res->sim_seconds = seconds + (t1.tv_sec - t0.tv_sec) + (t1.tv_nsec - t0.tv_nsec) * 1e-9;
    if (step == 0)
        peel_error_set(err, NULL, 0, "interrupted");
    if (step <= 0)
        return -1;
    if (!last) {
        if (peel_surface_snapshot(s, &res->snap, err))
            return -1;
    } else {
        /* the last snapshot frees the grid: what follows needs only it */
        int rc = (r->def.debug && write_debug(r, i, peel_surface_grid(s), r->ratio[i])) ||
                 peel_surface_finish(s, &res->snap, err);
        peel_surface_destroy(s);
        r->surf[i] = NULL;
        if (rc)
            return -1;
    }
    peel_report_count(&res->snap, res);
    res->loose_area = peel_network_loose_area(&res->snap.net);
    if (build_curls(r, i, last ? r->def.exports : 0, last, err))
        return -1;
    /* complete: the curls' writers keep only their text */
    peel_pov_curls_settle(&r->curls[i]);
    /* a small mask is rendered here, in one band, and the surface's
     * reports formatted and its paths freed at once: a scene of many
     * surfaces never holds all their snapshots */
    return bands(r) > 1 ? 0 : run_mask_band(r, f, i, 0, 1);
}

/* Band b of surface i's mask in round f; whoever renders the last band
 * writes it (the last frame's into the output folder too). */
static int run_mask_band(PeelRun *r, int f, int i, int b, int nb)
{
    const PeelMaskDef *m = &r->def.scene->surfaces[i].mask;
    Job *j = &r->job[i];
    pthread_mutex_lock(&r->mutex);
    if (j->bands_left == 0)
        j->bands_left = nb; /* a new round */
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
    int rc = write_picture(r, f, i, "mask", m->width, m->height, 1, j->mask) ||
             (r->def.frames > 0 && f + 1 == r->rounds &&
              write_picture(r, -1, i, "mask", m->width, m->height, 1, j->mask)) ||
             (r->def.exports && f + 1 == r->rounds && write_exports(r, i, j->mask));
    /* the layers below, a mask each (NAME_SURFACE_mask_K.png, K >= 2),
     * in the buffer the top one is done with */
    const PeelSnapshot *top = &r->res[i].snap;
    for (int k = 0; k < top->n_below && !rc; k++) {
        char kind[16];
        peel_mask_kind(kind, sizeof kind, k + 2);
        peel_mask_render_rows(&top->below[k], m, j->mask, 0, m->height);
        rc = write_picture(r, f, i, kind, m->width, m->height, 1, j->mask) ||
             (r->def.frames > 0 && f + 1 == r->rounds && write_picture(r, -1, i, kind, m->width, m->height, 1, j->mask));
    }
    peel_raster_free(&j->raster);
    free(j->mask);
    j->mask = NULL;
    return rc || stream_reports(r, i);
}

/* File k of round f: one of its four files (the last frame's also into the
 * output folder: in the same piece, as the .inc's copies read the curls'
 * scratch parts), or k == FILES, frames.inc. */
static int run_file(PeelRun *r, int f, int k)
{
    const PeelScene *scene = r->def.scene;
    char dir[4096], prefix[128], path[4096];
    round_dir(r, f, dir, sizeof dir);
    round_prefix(r, f, prefix, sizeof prefix);
    if (r->def.stop && r->def.stop(r->def.user)) {
        peel_error_set(&r->file_err[k], NULL, 0, "interrupted");
        return -1;
    }
    if (k == FILES) {
        peel_output_path(path, sizeof path, r->def.dir, NULL, NULL, "frames.inc");
        PeelPovFrames frames = {scene, r->rounds};
        return write_output(r, path, peel_pov_write_frames, &frames, &r->file_err[k]);
    }
    PeelPovScene pov = {scene, r->curls, prefix};
    PeelReport rep = {scene, r->res};
    PeelWriteFn fns[FILES] = {peel_pov_write, peel_report_cracks, peel_report_svg, peel_report_stats};
    const void *ctx = k ? (const void *)&rep : &pov;
    /* the last frame's files also go into the output folder */
    for (int copy = 0; copy < 1 + (r->def.frames > 0 && f + 1 == r->rounds); copy++) {
        const char *d = copy ? r->def.dir : dir;
        peel_output_path(path, sizeof path, d, k ? NULL : scene->name, NULL, file_kinds[k]);
        if (write_output(r, path, fns[k], ctx, &r->file_err[k]))
            return -1;
        /* NAME.inc's curls: PREFIX_curls.inc beside it */
        if (k == 0) {
            peel_output_path(path, sizeof path, d, prefix, NULL, "_curls.inc");
            if (write_output(r, path, peel_pov_write_curls, ctx, &r->file_err[k]))
                return -1;
        }
        /* and, in the output folder, the draft's NAME_draft.inc */
        if (k == 0 && (copy || r->def.frames == 0)) {
            peel_output_path(path, sizeof path, d, scene->name, NULL, "_draft.inc");
            if (write_output(r, path, peel_pov_write_draft, ctx, &r->file_err[k]))
                return -1;
        }
    }
    return 0;
}

int peel_run_piece(PeelRun *r, int phase, int k)
{
    int nb = bands(r), f = round_of(phase), kind = kind_of(phase), i = kind == MASKS ? k / nb : k;
    if (kind == WRITE) {
        if (!run_file(r, f, k))
            return 0;
        pthread_mutex_lock(&r->mutex);
        r->file_failed[k] = r->failed = 1;
        pthread_mutex_unlock(&r->mutex);
        return -1;
    }
    if (kind == SIMULATE && k == 0)
        r->done = 0;
    if (!(kind == MASKS ? run_mask_band(r, f, i, k % nb, nb) : run_surface(r, f, i)))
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
    for (int k = 0; r->failed && k < FILES + 1; k++)
        if (r->file_failed[k]) {
            *err = r->file_err[k];
            return -1;
        }
    if (r->failed) {
        peel_error_set(err, NULL, 0, "interrupted");
        return -1;
    }
    if (r->def.stop && r->def.stop(r->def.user)) {
        peel_error_set(err, NULL, 0, "interrupted");
        return -1;
    }
    if (peel_stale_frames_remove(&r->outs, r->def.dir, r->def.frames, err)) {
        peel_outputs_abort(&r->outs);
        return -1;
    }
    if (peel_outputs_commit(&r->outs, err))
        return -1;
    r->committed = 1;
    return 0;
}

int peel_run_uncracked(const PeelRun *r, int i, double *ratio)
{
    const PeelSurfaceDef *d = &r->def.scene->surfaces[i];
    *ratio = r->first_ratio[i];
    return r->res[i].cracks == 0 && d->age > 0 && peel_sim_def_first_cracks(&d->sim, peel_surface_def_area(d)) > 0 &&
           *ratio <= 1;
}

void peel_run_totals(const PeelRun *r, long long *cracks, long long *triangles)
{
    *cracks = *triangles = 0;
    for (int i = 0; i < r->def.scene->n_surfaces; i++) {
        *cracks += r->res[i].cracks;
        *triangles += r->res[i].polygons;
    }
}

void peel_run_destroy(PeelRun *r)
{
    if (!r)
        return;
    peel_outputs_abort(&r->outs); /* nothing left after a commit */
    for (int i = 0; i < r->def.scene->n_surfaces; i++) {
        result_free(&r->res[i]);
        peel_pov_curls_close(&r->curls[i]);
        peel_surface_destroy(r->surf[i]);
        free(r->ratio[i]);
        free(r->job[i].mask);
        peel_raster_free(&r->job[i].raster);
    }
    peel_outputs_destroy(&r->outs);
    /* a run that failed leaves no frame folders it made (they are empty:
     * its outputs are gone) */
    if (!r->committed)
        remove_frame_dirs(r->def.dir, r->def.frames);
    pthread_mutex_destroy(&r->mutex);
    close(r->lock);
    /* nor the output folder, if it made it and nothing is in it */
    if (!r->committed)
        peel_remove_made_dirs(r->def.dir, r->made);
    free(r->job), free(r->res), free(r->curls), free(r->surf), free(r->ratio), free(r->first_ratio);
    peel_scratch_destroy(r->scratch);
    free(r);
}
