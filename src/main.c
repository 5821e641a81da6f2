/* build/peel: reads the arguments, schedules the surfaces' work on the
 * processors and commits the outputs; everything else is library calls. */
#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "peel/curl.h"
#include "peel/debug.h"
#include "peel/image.h"
#include "peel/mask.h"
#include "peel/pov.h"
#include "peel/report.h"
#include "peel/surface.h"
#include "alloc.h"

static volatile sig_atomic_t interrupted;
static void on_signal(int sig) { (void)sig, interrupted = 1; }
/* the workers share the output list, the progress line and the queue */
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;

static const char usage_text[] =
    "usage: peel SCENE [options]\n"
    "Simulates paint cracking and peeling on the surfaces of SCENE and writes\n"
    "POV-Ray declarations, crack masks and reports.\n\n"
    "options:\n"
    "  --out DIR          write into DIR (default build/NAME)\n"
    "  --seed N           add N to every surface's seed\n"
    "  --set KEY=VALUE    override a scene parameter on every surface\n"
    "  --set SURFACE:KEY=VALUE   ... or on one surface (repeatable)\n"
    "  --print-scene      print the scene as read, every default filled in, and exit\n"
    "  --check            read and validate the scene (and its textures), write nothing\n"
    "  --debug            also write pictures of the fields (NAME_SURFACE_*.png)\n"
    "  --max-memory MB    refuse surfaces needing more (default 8192)\n"
    "  --threads N        threads at most (default: the processors)\n"
    "  --quiet            no progress line\n"
    "  --help, --version\n\n"
    "writes into DIR: NAME.inc, NAME_SURFACE_mask.png, stats.json, cracks.json,\n"
    "cracks.svg. Exit status: 0 done, 1 bad input or failure, 2 bad usage.\n";

typedef struct {
    const char *scene_path, *out_dir;
    int quiet, print_scene, check, debug, finished; /* finished: --help or --version */
    long threads;
    PeelSceneOptions scene;
} Options;

static int bad_usage(const char *msg, const char *arg)
{
    fprintf(stderr, "peel: %s%s%s\n", msg, arg ? arg : "", arg ? "' (see peel --help)" : "");
    return 2;
}

/* Fills o from the command line; 0, or 2 (bad usage, message printed). */
static int parse_args(int argc, char **argv, Options *o, const char **sets)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        char *end = NULL;
        errno = 0;
        if (!strcmp(a, "--help") || !strcmp(a, "-h") || !strcmp(a, "--version")) {
            if (!strcmp(a, "--version"))
                printf("peel %s\n", PEEL_VERSION);
            else
                fputs(usage_text, stdout);
            o->finished = 1;
            return 0;
        } else if (!strcmp(a, "--out") && v) {
            o->out_dir = argv[++i];
        } else if (!strcmp(a, "--seed") && v) {
            long long s = strtoll(argv[++i], &end, 10);
            if (*end || errno || s < 0 || s > 4294967295LL)
                return fprintf(stderr, "peel: --seed wants a whole number from 0 to 4294967295, not '%s'\n", v), 2;
            o->scene.seed = s;
            o->scene.has_seed = 1;
        } else if (!strcmp(a, "--set") && v) {
            sets[o->scene.n_sets++] = argv[++i];
        } else if (!strcmp(a, "--max-memory") && v) {
            o->scene.max_memory_mb = strtod(argv[++i], &end);
            if (*end || !(o->scene.max_memory_mb > 0))
                return bad_usage("--max-memory wants a positive number of MB", NULL);
        } else if (!strcmp(a, "--threads") && v) {
            o->threads = strtol(argv[++i], &end, 10);
            if (*end || o->threads < 1 || o->threads > 64)
                return bad_usage("--threads wants a number from 1 to 64", NULL);
        } else if (!strcmp(a, "--quiet") || !strcmp(a, "-q") || !strcmp(a, "--print-scene") ||
                   !strcmp(a, "--check") || !strcmp(a, "--debug")) {
            int *flag[] = {&o->quiet, &o->quiet, &o->print_scene, &o->check, &o->debug};
            const char *names[] = {"--quiet", "-q", "--print-scene", "--check", "--debug"};
            for (int k = 0; k < 5; k++)
                *flag[k] |= !strcmp(a, names[k]);
        } else if (a[0] == '-' && a[1]) {
            return bad_usage("unknown option or missing value: '", a);
        } else if (o->scene_path) {
            return fprintf(stderr, "peel: one scene at a time ('%s' and '%s')\n", o->scene_path, a), 2;
        } else {
            o->scene_path = a;
        }
    }
    if (!o->scene_path)
        return fputs(usage_text, stderr), 2;
    o->scene.load_textures = !o->print_scene;
    return 0;
}

/* ---- the work of a run, in pieces scheduled on at most N threads ---- */
typedef struct {
    const Options *o;
    const PeelScene *scene;
    const char *dir;
    PeelOutputs outs;
    PeelSurfaceResult *res;
    PeelPovCurls *curls;
    PeelError *errs;     /* per surface: the first failure in scene order is told */
    int *failed;
    uint16_t **mask;     /* per surface, while its rows are rendered */
    int *rows_left;      /* pieces of a mask not yet rendered */
    int pieces;          /* a mask is rendered in this many pieces of rows */
    int next, stop, done, tty;
    struct timespec last;
} Work;

static void progress(Work *w, const char *surface, int cracks, int max_cracks)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    pthread_mutex_lock(&lock);
    if ((t.tv_sec - w->last.tv_sec) + (t.tv_nsec - w->last.tv_nsec) * 1e-9 >= 0.1) {
        w->last = t;
        fprintf(stderr, "\rpeel: %d/%d surfaces done; %s: %d cracks (at most %d)   ", w->done,
                w->scene->n_surfaces, surface, cracks, max_cracks);
    }
    pthread_mutex_unlock(&lock);
}

/* Registers a picture as an output and writes it under its temporary name:
 * 16-bit grey (channels 1) or 8-bit RGB (3). */
static int write_picture(Work *w, int i, const char *kind, int pw, int ph, int channels, const void *px)
{
    char final[4096], tmp[4096], msg[512];
    peel_output_path(final, sizeof final, w->dir, w->scene->name, w->scene->surfaces[i].name, kind);
    pthread_mutex_lock(&lock);
    int added = peel_outputs_add(&w->outs, final, tmp, sizeof tmp);
    pthread_mutex_unlock(&lock);
    int rc = added ? (snprintf(msg, sizeof msg, "out of memory"), -1)
             : channels == 1 ? peel_image_write_gray16(tmp, pw, ph, px, msg, sizeof msg)
                             : peel_image_write_rgb8(tmp, pw, ph, px, msg, sizeof msg);
    if (rc)
        peel_error_set(&w->errs[i], NULL, 0, "%s", msg);
    return rc;
}

/* The field pictures of --debug, from the grid at the end (and the ratio
 * kept before the run). */
static int write_debug(Work *w, int i, const PeelGrid *g, const float *ratio)
{
    static const char *kinds[] = {"ratio", "deformation", "shear", "detached"};
    int nx, ny, pw, ph, rc = 0;
    peel_grid_dims(g, &nx, &ny);
    int scale = (int)fmax(1, ceil(512.0 / fmax(nx, ny)));
    for (int k = 0; k < 4 && !rc; k++) {
        uint8_t *px = k == 0 ? peel_debug_ratio_picture(g, ratio, scale, &pw, &ph)
                             : peel_debug_picture(g, (PeelDebugKind)k, scale, &pw, &ph);
        rc = px ? write_picture(w, i, kinds[k], pw, ph, 3, px)
                : (peel_error_set(&w->errs[i], NULL, 0, "out of memory for a debug picture"), -1);
        free(px);
    }
    return rc;
}

/* Surface i: simulated a crack at a time (so a progress line and Ctrl-C
 * are heard), its snapshot taken, its curls streamed to the .inc's parts. */
static int run_surface(Work *w, int i)
{
    const PeelSurfaceDef *def = &w->scene->surfaces[i];
    PeelSurfaceResult *r = &w->res[i];
    PeelError *err = &w->errs[i];
    PeelSurface *s = NULL;
    float *ratio = NULL;
    int rc = -1, step = 0;
    r->def = def;
    if (peel_surface_create(def, &s, err))
        return -1;
    if (w->o->debug && !(ratio = peel_debug_ratio_snapshot(peel_surface_grid(s)))) {
        peel_error_set(err, NULL, 0, "out of memory");
        goto done;
    }
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    while (!interrupted && (step = peel_surface_step(s, (PeelBudget){1}, err)) == 0)
        if (w->tty)
            progress(w, def->name, peel_surface_cracks(s), def->sim.max_cracks);
    if (step <= 0) {
        if (step == 0)
            peel_error_set(err, NULL, 0, "interrupted");
        goto done;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    r->sim_seconds = (t1.tv_sec - t0.tv_sec) + (t1.tv_nsec - t0.tv_nsec) * 1e-9;
    if (peel_surface_snapshot(s, &r->snap, err) || (w->o->debug && write_debug(w, i, peel_surface_grid(s), ratio)))
        goto done;
    peel_surface_destroy(s); /* what follows needs only the snapshot: a lower peak */
    s = NULL;
    PeelMap map = peel_map_plane();
    rc = peel_pov_curls_open(&w->curls[i], &map, w->dir, err) ||
                 peel_curl_stream(&r->snap, &def->curl, peel_pov_curls_add, &w->curls[i], &r->polygons, err)
             ? -1 : 0;
done:
    free(ratio);
    peel_surface_destroy(s);
    return rc;
}

/* Piece p of surface i's mask; whoever renders the last piece writes it. */
static int run_mask_piece(Work *w, int i, int p)
{
    const PeelMaskDef *m = &w->scene->surfaces[i].mask;
    pthread_mutex_lock(&lock);
    if (!w->mask[i] && !(w->mask[i] = malloc(sizeof(uint16_t) * (size_t)m->width * m->height)))
        w->rows_left[i] = -1;
    int no_memory = w->rows_left[i] < 0;
    pthread_mutex_unlock(&lock);
    if (no_memory)
        return peel_error_set(&w->errs[i], NULL, 0, "out of memory for a mask of %d x %d", m->width, m->height), -1;
    peel_mask_render_rows(&w->res[i].snap, m, w->mask[i], m->height * p / w->pieces, m->height * (p + 1) / w->pieces);
    pthread_mutex_lock(&lock);
    int last = --w->rows_left[i] == 0;
    pthread_mutex_unlock(&lock);
    if (!last)
        return 0;
    int rc = write_picture(w, i, "mask", m->width, m->height, 1, w->mask[i]);
    free(w->mask[i]);
    w->mask[i] = NULL;
    pthread_mutex_lock(&lock);
    w->done++;
    pthread_mutex_unlock(&lock);
    return rc;
}

/* Phase 0: the surfaces; phase 1: the pieces of their masks. */
typedef struct {
    Work *w;
    int phase;
} Pool;

static void *worker(void *arg)
{
    Pool *pl = arg;
    Work *w = pl->w;
    int jobs = w->scene->n_surfaces * (pl->phase ? w->pieces : 1);
    for (;;) {
        pthread_mutex_lock(&lock);
        int j = w->stop ? jobs : w->next++;
        pthread_mutex_unlock(&lock);
        if (j >= jobs)
            return NULL;
        int i = pl->phase ? j / w->pieces : j;
        if (pl->phase ? run_mask_piece(w, i, j % w->pieces) : run_surface(w, i)) {
            pthread_mutex_lock(&lock);
            w->failed[i] = w->stop = 1;
            pthread_mutex_unlock(&lock);
        }
    }
}

static int run_phase(Work *w, int phase, int threads)
{
    Pool pl = {w, phase};
    pthread_t tid[64];
    int started = 0;
    w->next = 0;
    for (int t = 1; t < threads && t < 64; t++)
        started += pthread_create(&tid[started], NULL, worker, &pl) == 0;
    worker(&pl);
    for (int t = 0; t < started; t++)
        pthread_join(tid[t], NULL);
    return w->stop ? -1 : 0;
}

/* Simulates every surface, renders the masks, writes and commits the rest. */
static int run(Work *w, int threads, PeelError *err)
{
    int n = w->scene->n_surfaces;
    long long px = 0;
    for (int i = 0; i < n; i++)
        px = fmax(px, (double)w->scene->surfaces[i].mask.width * w->scene->surfaces[i].mask.height);
    w->pieces = px < 512 * 512 ? 1 : threads; /* a small mask is not worth a thread */
    for (int i = 0; i < n; i++)
        w->rows_left[i] = w->pieces;
    if (run_phase(w, 0, threads < n ? threads : n) || run_phase(w, 1, threads)) {
        for (int i = 0; i < n; i++)
            if (w->failed[i])
                return *err = w->errs[i], -1;
    }
    char path[4096];
    PeelPovScene pov = {w->scene, w->curls};
    PeelReport rep = {w->scene, w->res};
    const char *files[] = {"inc", "cracks.json", "cracks.svg", "stats.json"};
    PeelWriteFn fns[] = {peel_pov_write, peel_report_cracks, peel_report_svg, peel_report_stats};
    for (int k = 0; k < 4; k++) {
        peel_output_path(path, sizeof path, w->dir, k ? NULL : w->scene->name, NULL, files[k]);
        if (peel_outputs_write(&w->outs, path, fns[k], k ? (const void *)&rep : &pov, err))
            return -1;
    }
    if (interrupted)
        return peel_error_set(err, NULL, 0, "interrupted"), -1;
    return peel_outputs_commit(&w->outs, err);
}

int main(int argc, char **argv)
{
    Options o = {.threads = sysconf(_SC_NPROCESSORS_ONLN), .scene = peel_scene_options_default()};
    const char **sets = calloc((size_t)argc, sizeof *sets);
    if (!sets)
        return fprintf(stderr, "peel: out of memory\n"), 1;
    o.scene.sets = sets;
    o.threads = o.threads < 1 ? 1 : o.threads;
    int rc = parse_args(argc, argv, &o, sets);
    PeelScene scene;
    PeelError err = {{0}};
    if (rc || o.finished || peel_scene_load(o.scene_path, &o.scene, &scene, &err)) {
        free(sets);
        return rc || o.finished ? rc : (fprintf(stderr, "peel: %s\n", err.msg), 1);
    }
    free(sets);
    if (o.print_scene || o.check) {
        if (o.print_scene)
            peel_scene_print(&scene, stdout);
        return peel_scene_free(&scene), 0;
    }
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    /* a surface whose curls pass PEEL_SCRATCH_MEMORY keeps four scratch
     * files open until NAME.inc is written: allow what the system allows */
    struct rlimit files;
    if (getrlimit(RLIMIT_NOFILE, &files) == 0 && files.rlim_cur < files.rlim_max) {
        files.rlim_cur = files.rlim_max;
        setrlimit(RLIMIT_NOFILE, &files);
    }
    char dir[4096];
    snprintf(dir, sizeof dir, o.out_dir ? "%s" : "build/%s", o.out_dir ? o.out_dir : scene.name);
    int n = scene.n_surfaces;
    Work w = {.o = &o, .scene = &scene, .dir = dir, .tty = isatty(2) && !o.quiet};
    w.res = calloc((size_t)n, sizeof *w.res);
    w.curls = calloc((size_t)n, sizeof *w.curls);
    w.errs = calloc((size_t)n, sizeof *w.errs);
    w.failed = calloc((size_t)n, sizeof *w.failed);
    w.mask = calloc((size_t)n, sizeof *w.mask);
    w.rows_left = calloc((size_t)n, sizeof *w.rows_left);
    rc = 1;
    if (!w.res || !w.curls || !w.errs || !w.failed || !w.mask || !w.rows_left)
        peel_error_set(&err, NULL, 0, "out of memory");
    else if (!peel_make_dirs(dir, &err) && !run(&w, (int)o.threads, &err))
        rc = 0;
    if (w.tty)
        fprintf(stderr, "\r\033[K");
    long long cracks = 0, polys = 0;
    for (int i = 0; w.res && w.curls && i < n; i++) {
        cracks += w.res[i].snap.net.n;
        polys += w.res[i].polygons;
        peel_snapshot_free(&w.res[i].snap);
        peel_pov_curls_close(&w.curls[i]);
        free(w.mask ? w.mask[i] : NULL);
    }
    if (rc)
        peel_outputs_abort(&w.outs), fprintf(stderr, "peel: %s\n", err.msg);
    else if (!o.quiet)
        fprintf(stderr, "peel: %s: %d surface(s), %lld cracks, %lld curl triangles -> %s/\n", scene.name, n,
                cracks, polys, dir);
    free(w.res), free(w.curls), free(w.errs), free(w.failed), free(w.mask), free(w.rows_left);
    peel_scene_free(&scene);
    return rc;
}
